"""Rendering of the checks: a Markdown report and a CSV table, written atomically."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping, Sequence

from vpswim.io import write_text_atomic
from vpswim.validation.check import GROUPS, Check

__all__ = ["COLUMNS", "render_csv", "render_markdown", "summary", "write_text_atomic"]

#: CSV columns, in order.
COLUMNS = ("id", "group", "source", "statement", "ours", "paper", "tolerance", "status", "note")


def _number(x: float) -> str:
    return "" if math.isnan(x) else f"{x:.6g}"


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def summary(checks: Sequence[Check]) -> dict[str, int]:
    """Counts of ``pass``, ``FAIL`` and ``not checked``."""
    return {s: sum(c.status == s for c in checks) for s in ("pass", "FAIL", "not checked")}


def render_markdown(checks: Sequence[Check], provenance: Mapping[str, str] | None = None) -> str:
    """The report: a summary, then one table per group (cylinder, swimmer, consistency).

    ``provenance`` (e.g. the table's git hash, method, resolution) is listed under the title.
    """
    counts = summary(checks)
    lines = ["# Validation against Hewitt & Balmforth (2022)", ""]
    lines += [f"- {k}: {v}" for k, v in (provenance or {}).items()]
    lines += ["", "**" + ", ".join(f"{v} {k}" for k, v in counts.items()) + "** "
              f"of {len(checks)} checks. Every disagreement is discussed in docs/validation.md.",
              ""]
    failed = [c for c in checks if c.status == "FAIL"]
    if failed:
        lines += ["Failed: " + ", ".join(f"`{c.id}`" for c in failed), ""]
    for group in GROUPS:
        rows = [c for c in checks if c.group == group]
        if not rows:
            continue
        lines += [f"## {group}", "",
                  "| id | source | statement | ours | paper | tolerance | status | note |",
                  "|---|---|---|---|---|---|---|---|"]
        lines += ["| " + " | ".join(_cell(x) for x in (
            f"`{c.id}`", c.source, c.statement, _number(c.ours), _number(c.paper), c.tolerance,
            c.status if c.status != "FAIL" else "**FAIL**", c.note)) + " |" for c in rows]
        lines.append("")
    return "\n".join(lines)


def render_csv(checks: Sequence[Check]) -> str:
    """One row per check with the columns :data:`COLUMNS` (numbers in full precision)."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(COLUMNS)
    for c in checks:
        writer.writerow([c.id, c.group, c.source, c.statement,
                         "" if math.isnan(c.ours) else repr(c.ours),
                         "" if math.isnan(c.paper) else repr(c.paper),
                         c.tolerance, c.status, c.note])
    return buf.getvalue()
