"""The paper's quantitative claims as checks: force table and swimmer sweeps in,
a list of :class:`Check` out, rendered as Markdown and CSV (``results/validation.*``).

Groups: ``cylinder`` (§2.1, App. A: the force table against exact and asymptotic
results), ``swimmer`` (§3, with ``ForceTable(table)`` or the Newtonian law (2.7), and
the sweeps where they hold the point needed) and ``consistency`` (energy identity,
symmetries, convergence of the table). The optimiser's checks (``checks_optimise``, in
the ``swimmer`` group) read the optimal gaits ``results/optimise/*.nc``.
docs/validation.md explains every choice and every disagreement with the paper.
"""

from __future__ import annotations

from collections.abc import Mapping

import xarray as xr

from vpswim.validation import checks_consistency, checks_cylinder, checks_optimise, checks_swimmer
from vpswim.validation.check import Check, Claim, Inputs, NotChecked
from vpswim.validation.report import render_csv, render_markdown, summary, write_text_atomic

#: Every check function, in report order.
CHECKS = checks_cylinder.CHECKS + checks_swimmer.CHECKS + checks_consistency.CHECKS


def run_checks(table: xr.Dataset | None, sweeps: Mapping[str, xr.Dataset],
               optimised: Mapping[str, xr.Dataset] | None = None) -> list[Check]:
    """Evaluate every claim of the paper on the force table and the swimmer sweeps.

    Parameters
    ----------
    table
        The force table (docs/architecture.md); None reports its checks as not checked.
    sweeps
        Swimmer sweeps by name (``results/sweeps/{name}.nc``); a point they lack is solved
        with ``ForceTable(table)``.
    optimised
        Optimal gaits by name (``results/optimise/{name}.nc``); None reports their checks
        as not checked.
    """
    inp = Inputs(table, sweeps)
    return [c for check in CHECKS for c in check(inp)] + checks_optimise.run(optimised)


__all__ = ["Check", "Claim", "NotChecked", "CHECKS", "run_checks", "render_markdown",
           "render_csv", "summary", "write_text_atomic"]
