"""What the sampling benchmarks share: the force table's grid from a config, a built table
(or the shipped one), the regimes its points are stratified by, snapping a target to it, and
a JSON-lines log of finished points that lets an interrupted run resume."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder import linear_window
from vpswim.io import read_netcdf
from vpswim.shipped import load_shipped
from vpswim.workflow.config import check_config
from vpswim.workflow.grids import bi_values, delta_values

REGIMES = ("low-Bi", "moderate", "plastic", "near-pi/2", "window", "edge", "past-edge", "deep")
#: Bi from which the plastic regimes (and the window's edge) are told apart.
BI_PLASTIC = 64.0


def table_grid(path: str | Path) -> tuple[dict, list[float], list[float], list[float]]:
    """(checked config, n values, Bi values, delta values) of the config file ``path``."""
    with open(path) as fh:
        config = check_config(yaml.safe_load(fh))
    grid = config["grid"]
    return (config, [float(n) for n in grid["n"]], bi_values(grid["Bi"]),
            delta_values(grid["delta"]))


def load_table(path: str | None) -> xr.Dataset:
    """The force table at ``path``, or the shipped one if ``path`` is None."""
    return load_shipped() if path is None else read_netcdf(path)


def regime(n: float, Bi: float, delta: float) -> str | None:
    """The stratum of a table point, None at delta = 0.

    ``deep``: delta below the linear response's overlap angle delta_c (App. A.2), any Bi;
    ``low-Bi`` (Bi <= 1) and ``moderate`` (1 < Bi < BI_PLASTIC), every other delta; for
    Bi >= BI_PLASTIC, with s = alpha_n Bi^(2/(n+1)) delta (2.10): ``window`` (s < 1,
    delta < 0.3), ``edge`` (1 <= s <= 30), ``past-edge`` (s > 30, delta < 0.3),
    ``plastic`` (0.3 <= delta < 1.3) and ``near-pi/2`` (delta >= 1.3).
    """
    if delta <= 0.0:
        return None
    if delta < linear_window.overlap_angle(n, Bi):
        return "deep"
    if Bi <= 1.0:
        return "low-Bi"
    if Bi < BI_PLASTIC:
        return "moderate"
    s = float(window_coordinate(delta, n, Bi))
    if s < 1.0 and delta < 0.3:
        return "window"
    if 1.0 <= s <= 30.0:
        return "edge"
    if delta < 0.3:
        return "past-edge"
    return "plastic" if delta < 1.3 else "near-pi/2"


def floats(text: str) -> list[float]:
    """A comma-separated list of numbers, as the benchmarks' options take them."""
    return [float(x) for x in text.split(",")]


def snap(grid: np.ndarray, target: float) -> float:
    """The value of the positive ``grid`` nearest ``target`` in log."""
    return float(grid[np.argmin(abs(np.log(grid / target)))])


class PointLog:
    """Finished points, one JSON record a line, keyed by the record's ``fields``
    (default its (n, Bi, delta)).

    Records are appended as each point finishes (one write a line); a last line cut short
    by a crash is ignored on reading, so the point is solved again.
    """

    def __init__(self, path: str | Path, fields: tuple[str, ...] = ("n", "Bi", "delta")) -> None:
        self.path = Path(path)
        self.fields = fields
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.done: dict[tuple, dict] = {}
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
                self.done[self.key(rec)] = rec

    def key(self, rec: dict) -> tuple:
        """The record's values of ``fields``."""
        return tuple(rec[name] for name in self.fields)

    def get(self, key: tuple) -> dict | None:
        """The finished record of ``key``, or None."""
        return self.done.get(key)

    def append(self, rec: dict) -> None:
        """Record a finished point (a line of its own, flushed at once)."""
        with self.path.open("a") as fh:
            fh.write(json.dumps(rec) + "\n")
        self.done[self.key(rec)] = rec
