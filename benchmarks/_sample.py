"""What the sampling benchmarks share: the force table's grid from a config, snapping a
target to it, and a JSON-lines log of finished points that lets an interrupted run resume."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from vpswim.workflow.config import check_config
from vpswim.workflow.grids import bi_values, delta_values

Key = tuple[float, float, float]


def table_grid(path: str | Path) -> tuple[dict, list[float], list[float], list[float]]:
    """(checked config, n values, Bi values, delta values) of the config file ``path``."""
    with open(path) as fh:
        config = check_config(yaml.safe_load(fh))
    grid = config["grid"]
    return (config, [float(n) for n in grid["n"]], bi_values(grid["Bi"]),
            delta_values(grid["delta"]))


def snap(grid: np.ndarray, target: float) -> float:
    """The value of the positive ``grid`` nearest ``target`` in log."""
    return float(grid[np.argmin(abs(np.log(grid / target)))])


class PointLog:
    """Finished points, one JSON record a line, keyed by their (n, Bi, delta).

    Records are appended as each point finishes (one write a line); a last line cut short
    by a crash is ignored on reading, so the point is solved again.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.done: dict[Key, dict] = {}
        if self.path.is_file():
            text = self.path.read_text()
            if text and not text.endswith("\n"):  # cut short: end it, so appends start afresh
                with self.path.open("a") as fh:
                    fh.write("\n")
            for line in text.splitlines():
                try:
                    rec = json.loads(line)
                except json.JSONDecodeError:
                    continue
                self.done[(rec["n"], rec["Bi"], rec["delta"])] = rec

    def get(self, key: Key) -> dict | None:
        """The finished record of ``key``, or None."""
        return self.done.get(key)

    def append(self, rec: dict) -> None:
        """Record a finished point (a line of its own, flushed at once)."""
        with self.path.open("a") as fh:
            fh.write(json.dumps(rec) + "\n")
        self.done[(rec["n"], rec["Bi"], rec["delta"])] = rec
