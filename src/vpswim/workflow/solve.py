"""The solve rule's work: a row of the force table over a verified per-point cache.

:func:`solve_point` solves one (n, Bi, delta) point, retrying once one preset finer;
:func:`solve_row` solves an (n, Bi) row at every delta, each point's record cached on
its own. Every record is verified when it is read (:func:`read_record`): readable, in
the table schema, holding exactly the (n, Bi, delta) asked for, written with the
current solver settings (:func:`settings_key`, which holds the solver's source
revision). A point record that fails is logged and re-solved, never tabulated; a row
file file that is damaged is set aside before the DAG is built (:mod:`vpswim.workflow.heal`),
and one of other deltas or settings is solved again through Snakemake's params (both are
params of rule solve); the gather refuses any that remain.
"""

from __future__ import annotations

import json
import logging
import os
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from vpswim._checks import ParameterError
from vpswim.cylinder.solution import CylinderSolution
from vpswim.workflow.grids import point_path

#: Resolution presets from coarse to fine; a failed point is retried at the next one.
PRESETS = ("coarse", "default", "paper")
_log = logging.getLogger(__name__)


class RecordError(ParameterError):
    """A point or row record is not the one asked for (one-line reason)."""


def finer_resolution(resolution: str | int) -> str | int | None:
    """The next finer setting after ``resolution`` (None after the finest preset)."""
    if isinstance(resolution, int):
        return 2 * resolution
    i = PRESETS.index(resolution)
    return PRESETS[i + 1] if i + 1 < len(PRESETS) else None


def settings_key(method: str, resolution: str | int) -> str:
    """The cache key of a record: :func:`vpswim.cylinder.solver_settings` as sorted JSON.

    It holds the method, the resolution, the preset's grid and constants and the
    solver's source revision, so a record made by other solver code is not reused.
    """
    from vpswim.cylinder import solver_settings

    return json.dumps(solver_settings(method, resolution), sort_keys=True)


def read_record(path: str | os.PathLike, n: float, Bi: float,
                deltas: Sequence[float] | None = None, settings: str | None = None) -> Any:
    """Read a point or row record and check that it is the one asked for.

    Raises
    ------
    RecordError
        If ``path`` is unreadable, breaks the table schema, holds other (n, Bi) or, if
        ``deltas`` is given, other deltas (compared exactly), or, if ``settings`` is
        given, was solved with other settings (:func:`settings_key`).
    """
    from vpswim.io import read_netcdf
    from vpswim.table import validate_table

    try:
        rec = read_netcdf(path)
        validate_table(rec)
    except ParameterError as exc:
        raise RecordError(str(exc)) from None
    wanted = [("n", [n]), ("Bi", [Bi])] + ([] if deltas is None else [("delta", list(deltas))])
    for name, want in wanted:
        got = rec[name].values
        if got.shape != (len(want),) or not np.array_equal(got, np.asarray(want, float)):
            raise RecordError(f"{path} holds {name} = {_short(got)}, not {_short(want)}")
    if settings is not None and rec.attrs.get("solver_settings") != settings:
        raise RecordError(f"{path} was solved with other solver settings (other code, "
                          "preset or method)")
    return rec


def _short(values: Iterable[float]) -> str:
    values = [float(v) for v in values]
    text = ", ".join(f"{v:.10g}" for v in values[:4])
    return f"[{text}{', ...' if len(values) > 4 else ''}] ({len(values)} values)"


def solve_point(
    n: float,
    Bi: float,
    delta: float,
    *,
    method: str,
    resolution: str | int,
    solver: Callable[..., CylinderSolution] | None = None,
) -> CylinderSolution:
    """Solve one table point; if it did not converge, retry once at :func:`finer_resolution`.

    The result may still have ``converged = False``: the gather then refuses it,
    naming its (n, Bi, delta), rather than tabulating it silently.
    """
    if solver is None:
        from vpswim.cylinder import solve_cylinder as solver
    sol = solver(n, Bi, delta, method=method, resolution=resolution)
    _log.info("n=%g Bi=%g delta=%g resolution=%s: %s", n, Bi, delta, resolution, sol.summary())
    finer = finer_resolution(resolution)
    if not sol.converged and finer is not None:
        _log.warning("not converged (%s); retrying at resolution %s", sol.reason, finer)
        sol = solver(n, Bi, delta, method=method, resolution=finer)
        _log.info("resolution=%s: %s", finer, sol.summary())
    if not sol.converged:
        _log.error("n=%g Bi=%g delta=%g did not converge: %s", n, Bi, delta, sol.reason)
    return sol


def solve_row(
    n: float,
    Bi: float,
    deltas: Iterable[float],
    *,
    method: str,
    resolution: str | int,
    solver: Callable[..., CylinderSolution] | None = None,
) -> Any:
    """Solve the (n, Bi) row of the table at every delta, reusing cached point records.

    Each point's record (:func:`vpswim.table.point_record`) is cached in
    :func:`~vpswim.workflow.grids.point_path` (relative to the working directory),
    written atomically as soon as it is solved, so a job killed mid-row keeps its
    finished points and a row that gains a delta solves only that one. A cached record
    is reused if :func:`read_record` accepts it (readable, this point, the current
    :func:`settings_key`) and it converged; otherwise the reason is logged and the
    point solved again. Delete ``results/points/<method>-<resolution>`` to re-solve
    everything.

    Returns
    -------
    xarray.Dataset
        The row in the table schema (length-1 ``n`` and ``Bi``), unconverged points
        included (the gather names them), with the ``solver_settings`` attribute.
    """
    import xarray as xr

    from vpswim.io import write_netcdf_atomic
    from vpswim.table import point_record

    settings = settings_key(method, resolution)
    deltas = list(deltas)
    records, solved = [], 0
    for i, delta in enumerate(deltas, 1):
        path = Path(point_path(n, Bi, delta, method, resolution))
        rec = _cached(path, n, Bi, delta, settings)
        if rec is not None:
            _log.info("[%d/%d] delta=%g: cached in %s", i, len(deltas), delta, path)
        else:
            sol = solve_point(n, Bi, delta, method=method, resolution=resolution, solver=solver)
            rec = point_record(sol)
            rec.attrs["solver_settings"] = settings
            write_netcdf_atomic(rec, path)
            solved += 1
            _log.info("[%d/%d] delta=%g: solved in %.1f s", i, len(deltas), delta, sol.seconds)
        records.append(rec)
    _log.info("n=%g Bi=%g: %d of %d points solved, %d cached", n, Bi, solved, len(deltas),
              len(deltas) - solved)
    row = xr.concat(records, dim="delta", data_vars="minimal", coords="minimal",
                    compat="override", combine_attrs="drop_conflicts")
    row.attrs["solver_settings"] = settings
    return row


def _cached(path: Path, n: float, Bi: float, delta: float, settings: str) -> Any:
    """The verified, converged record cached at ``path``, or None (the reason logged)."""
    if not path.exists():
        return None
    try:
        rec = read_record(path, n, Bi, [delta], settings)
    except RecordError as exc:
        _log.warning("re-solving n=%g Bi=%g delta=%g: %s", n, Bi, delta, exc)
        return None
    if int(rec["converged"].min()) != 1:
        _log.info("re-solving n=%g Bi=%g delta=%g: the cached record did not converge",
                  n, Bi, delta)
        return None
    return rec
