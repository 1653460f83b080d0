"""The force table shipped with vpswim, and the command that ships a new one.

The table the workflow builds at the default method and resolution ships as package data,
``vpswim/data/table.nc`` (the schema of :mod:`vpswim.table`, zlib-compressed), so the swimmer
(2.19)-(2.21) runs right after ``pip install`` without the cylinder solves of §2.1.
:func:`ship` writes it from a finished run's ``results/table.nc``, refusing a table with an
uncertified point, and records what made it: the solver's source revision and settings
(:func:`vpswim.cylinder.solver_revision`, :func:`vpswim.cylinder.solver_settings`), so
that a solver edit cannot leave a stale shipped table unnoticed (tests/test_shipped.py).
"""

from __future__ import annotations

import json
import os
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from vpswim._checks import ParameterError
from vpswim.asymptotics.cylinder import BETA_WINDOW, window_coordinate
from vpswim.table import ForceTable, TableError, validate_table

if TYPE_CHECKING:
    import xarray as xr

#: Where the shipped table lives inside the package.
SHIPPED = Path(__file__).resolve().parent / "data" / "table.nc"
#: How to make one, for the error raised when none is shipped.
HOW_TO_SHIP = ("build one with `snakemake -j2` and ship it with "
               "`vpswim table ship results/table.nc`")
#: NetCDF compression of every variable of the shipped table (lossless).
COMPRESSION = {"zlib": True, "complevel": 9, "shuffle": True}
#: Cheap points that :func:`ship` re-solves before it records the solver's revision, the
#: seed of their sample, and the agreement required where a force has no error bar.
VERIFY, SAMPLE_SEED, FLOOR = 3, 20220048, 1e-6
#: The three regimes of §2.1 over which the provenance reports the largest error bar.
REGIMES = ("viscous (Bi < 1)", "reorientation window (Bi >= 1, s <= beta)",
           "plastic (Bi >= 1, s > beta)")


class NoShippedTable(ParameterError):
    """This installation ships no force table (one-line message saying how to make one)."""


def shipped_path() -> Path:
    """The shipped table's path, which may not exist: :data:`SHIPPED`, or the file that the
    environment variable ``VPSWIM_SHIPPED_TABLE`` names (a test's table, or one kept
    outside the package)."""
    return Path(os.environ.get("VPSWIM_SHIPPED_TABLE", SHIPPED))


def require_shipped(context: str = "") -> Path:
    """:func:`shipped_path`, checked to exist.

    Raises
    ------
    NoShippedTable
        If there is none: one line, ``context`` first, saying how to build and ship one.
    """
    path = shipped_path()
    if not path.is_file():
        lead = f"{context}, but " if context else ""
        raise NoShippedTable(f"{lead}no force table is shipped at {path}; {HOW_TO_SHIP}")
    return path


def load_shipped() -> xr.Dataset:
    """The shipped table as a Dataset (:class:`NoShippedTable` if there is none)."""
    from vpswim.io import read_netcdf

    return read_netcdf(require_shipped())


def default_table() -> ForceTable:
    """The force law of the shipped table (:class:`vpswim.table.ForceTable`), read without
    xarray (:meth:`~vpswim.table.ForceTable.from_netcdf`)."""
    return ForceTable.from_netcdf(require_shipped())


def solver_resolution(ds: xr.Dataset) -> str | int:
    """The table's ``resolution`` attribute as the solver takes it (a preset or an integer)."""
    text = str(ds.attrs.get("resolution", ""))
    return int(text) if text.isdigit() else text


def sample_points(ds: xr.Dataset, count: int, seed: int = SAMPLE_SEED) -> list[tuple[int, ...]]:
    """``count`` indices (i_n, i_Bi, i_delta) drawn with ``seed`` from the cheap points, those
    whose recorded solve time is at most the median: the same sample for the same table."""
    seconds = ds["seconds"].values
    cheap = np.argwhere(seconds <= np.median(seconds))
    picked = cheap[np.random.default_rng(seed).permutation(len(cheap))[:count]]
    return [tuple(int(x) for x in p) for p in picked]


def disagreements(ds: xr.Dataset, points: list[tuple[int, ...]]) -> list[str]:
    """Re-solve ``points`` of ``ds`` at its method and resolution; one line per force that
    differs from the table by more than its error bar (``F_error``; none: FLOOR |F|)."""
    from vpswim.cylinder import solve_cylinder

    method, resolution = str(ds.attrs["method"]), solver_resolution(ds)
    out = []
    for idx in points:
        n, Bi, delta = (float(ds[c].values[i]) for c, i in zip(("n", "Bi", "delta"), idx,
                                                                strict=True))
        sol = solve_cylinder(n, Bi, delta, method=method, resolution=resolution)
        for name in ("Fx", "Fz"):
            stored, bar = float(ds[name].values[idx]), float(ds[f"{name}_error"].values[idx])
            bar = abs(bar) if np.isfinite(bar) else 0.0
            value = float(getattr(sol, name))
            if not sol.converged or abs(value - stored) > bar + FLOOR * abs(stored):
                out.append(f"{name} at (n, Bi, delta) = ({n:g}, {Bi:g}, {delta:.6g}): "
                           f"re-solved {value:.8g} ({sol.reason}), table {stored:.8g} +- "
                           f"{bar:.3g}")
    return out


def ship(source: str | os.PathLike, dest: str | os.PathLike | None = None, *,
         verify: int = VERIFY) -> xr.Dataset:
    """Write the table ``source`` (a finished run's results/table.nc) as the shipped table.

    ``verify`` cheap points (:func:`sample_points`) are re-solved first by the installed
    solver, which must reproduce them within their error bars (:func:`disagreements`), so
    that the revision recorded is that of the solver that made the table. The copy is
    compressed (:data:`COMPRESSION`, lossless) and gains the attributes
    ``solver_revision``, ``solver_settings`` (JSON) and ``shipped`` (UTC time); it is written
    atomically to ``dest`` (default :func:`shipped_path`).

    Raises
    ------
    TableError
        If ``source`` breaks the schema, has a point with ``converged == 0`` (naming how
        many and the first), lacks the ``method`` and ``resolution`` of a cylinder solver,
        or is not reproduced by the installed solver.
    """
    from vpswim.cylinder import METHODS, solver_revision, solver_settings
    from vpswim.io import read_netcdf, write_netcdf_atomic

    ds = read_netcdf(source)
    validate_table(ds)
    bad = np.argwhere(ds["converged"].values != 1)
    if bad.size:
        first = tuple(float(ds[c].values[i]) for c, i in zip(("n", "Bi", "delta"), bad[0],
                                                            strict=True))
        raise TableError(f"{source}: {len(bad)} of {ds['converged'].size} points are not "
                         f"certified (converged != 1), the first at (n, Bi, delta) = "
                         f"({', '.join(f'{x:.10g}' for x in first)}); only a fully certified "
                         "table can be shipped")
    method, resolution = str(ds.attrs.get("method", "")), solver_resolution(ds)
    if method not in METHODS or resolution == "":
        raise TableError(f"{source}: attribute method must be one of {', '.join(METHODS)} and "
                         f"resolution set; got method={method!r}, resolution={resolution!r}")
    differ = disagreements(ds, sample_points(ds, verify))
    if differ:
        raise TableError(f"{source}: the installed {method} solver does not reproduce "
                         f"{len(differ)} sampled forces (first: {differ[0]}); rebuild the table "
                         "with this vpswim before shipping it")
    ds.attrs.update(solver_revision=solver_revision(method),
                    solver_settings=json.dumps(solver_settings(method, resolution),
                                               sort_keys=True, default=str),
                    shipped=datetime.now(UTC).isoformat(timespec="seconds"))
    for var in ds.variables.values():
        var.encoding = {"dtype": var.dtype, **COMPRESSION}
    write_netcdf_atomic(ds, dest or shipped_path())
    return ds


def largest_error_bars(ds: xr.Dataset) -> dict[str, tuple[float, tuple[float, float, float]]]:
    """Per regime of :data:`REGIMES`: the largest error bar of F_x or F_z relative to |F|,
    and where.

    The error bar is ``max(Fx_error, Fz_error) / |F|`` (NaN: no estimate), the scale of the
    accuracy goal (a component's bar relative to the component itself is large wherever the
    component vanishes: F_x as delta -> 0, F_z as delta -> pi/2). The window coordinate is
    s = alpha_n Bi^(2/(n+1)) delta (A.2) and beta = BETA_WINDOW (3.18). A regime without
    points or estimates maps to (NaN, (NaN, NaN, NaN)).
    """
    n, Bi, delta = np.meshgrid(ds["n"].values, ds["Bi"].values, ds["delta"].values,
                               indexing="ij")
    rel = (np.fmax(np.abs(ds["Fx_error"].values), np.abs(ds["Fz_error"].values))
           / np.hypot(ds["Fx"].values, ds["Fz"].values))
    s = window_coordinate(delta, n, Bi)
    masks = (Bi < 1, (Bi >= 1) & (s <= BETA_WINDOW), (Bi >= 1) & (s > BETA_WINDOW))
    out = {}
    for name, mask in zip(REGIMES, masks, strict=True):
        values = np.where(mask & np.isfinite(rel), rel, -np.inf)
        k = np.unravel_index(np.argmax(values), values.shape)
        found = np.isfinite(values[k])
        out[name] = ((float(values[k]), (float(n[k]), float(Bi[k]), float(delta[k])))
                     if found else (np.nan, (np.nan,) * 3))
    return out


def provenance_summary(ds: xr.Dataset) -> dict[str, str]:
    """What made a force table, as text: method, resolution, version, solve time, error bars."""
    attrs = ds.attrs
    seconds = float(np.nansum(ds["seconds"].values))
    out = {
        "method": str(attrs.get("method", "")),
        "resolution": str(attrs.get("resolution", "")),
        "vpswim version": str(attrs.get("vpswim_version", "")),
        "git revision": str(attrs.get("git_hash", "")),
        "built": str(attrs.get("created", "")),
        "shipped": str(attrs.get("shipped", "not shipped")),
        "solver revision": str(attrs.get("solver_revision", "not recorded")),
        "points": (f"{ds['converged'].size} ({ds.sizes['n']} n x {ds.sizes['Bi']} Bi x "
                   f"{ds.sizes['delta']} delta), {int((ds['converged'] == 1).sum())} certified"),
        "solve time": f"{seconds:.0f} s in all, {seconds / max(ds['seconds'].size, 1):.2f} s "
                      "per point",
    }
    for regime, (rel, (n, Bi, delta)) in largest_error_bars(ds).items():
        out[f"largest error bar / |F|, {regime}"] = (
            "no estimate" if np.isnan(rel) else
            f"{100 * rel:.3g} % at (n, Bi, delta) = ({n:g}, {Bi:g}, {delta:.4g})")
    return out


__all__ = ["COMPRESSION", "FLOOR", "HOW_TO_SHIP", "NoShippedTable", "REGIMES", "SHIPPED",
           "default_table", "disagreements", "largest_error_bars", "load_shipped",
           "provenance_summary", "require_shipped", "sample_points", "ship", "shipped_path",
           "solver_resolution"]
