"""The force table: its NetCDF schema (docs/architecture.md) and :class:`ForceTable`.

A table holds the cylinder drag (2.5) Fx, Fz over a rectangular grid of
(n, Bi, delta), with the solver's evidence of convergence and the outer yield
radius r_y(theta) on :data:`THETA_Y`. The workflow writes one
:func:`point_record` per solve and combines them with :func:`assemble_table`.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping

import numpy as np
import xarray as xr

from vpswim._checks import ParameterError
from vpswim.cylinder.solution import CylinderSolution
from vpswim.io import provenance

#: Azimuths of the yield-radius samples; theta = 0 is the +x direction.
THETA_Y = np.linspace(0.0, np.pi, 33)

_GRID = ("n", "Bi", "delta")
#: name -> (dims, long_name, units): the schema of docs/architecture.md.
SCHEMA: dict[str, tuple[tuple[str, ...], str, str]] = {
    "n": (("n",), "power-law index", "1"),
    "Bi": (("Bi",), "Bingham number (2.6)", "1"),
    "delta": (("delta",), "angle between the motion and the cylinder axis", "rad"),
    "theta": (("theta",), "azimuth of the yield-radius samples from the +x direction", "rad"),
    "Fx": (_GRID, "transverse drag component F_x (2.5)", "1"),
    "Fz": (_GRID, "axial drag component F_z (2.5)", "1"),
    "D": (_GRID, "dissipation rate per unit length", "1"),
    "energy_gap": (_GRID, "relative energy-identity gap |D + F.U|/D", "1"),
    "converged": (_GRID, "convergence flag (1 = certified)", "1"),
    "iterations": (_GRID, "solver iterations", "1"),
    "seconds": (_GRID, "wall time of the solve", "s"),
    "r_yield": ((*_GRID, "theta"), "outer yield radius r_y(theta) / cylinder radius", "1"),
    "R_outer": (_GRID, "outer radius of the computational domain / cylinder radius", "1"),
}
_DATA = tuple(k for k in SCHEMA if k not in ("n", "Bi", "delta", "theta"))
TITLE = "vpswim cylinder force table (Hewitt & Balmforth 2022, section 2.1)"


class TableError(ParameterError):
    """A force table (or a set of point records) breaks the schema; one-line message."""


def make_table(
    n: Iterable[float],
    Bi: Iterable[float],
    delta: Iterable[float],
    *,
    Fx: np.ndarray,
    Fz: np.ndarray,
    D: np.ndarray,
    energy_gap: np.ndarray,
    converged: np.ndarray,
    iterations: np.ndarray,
    seconds: np.ndarray,
    r_yield: np.ndarray,
    R_outer: np.ndarray,
    attrs: Mapping[str, str] | None = None,
) -> xr.Dataset:
    """Build a schema-conforming Dataset from arrays of shape (n, Bi, delta[, theta]).

    ``attrs`` are added to the global attributes ``title`` and ``Conventions``.
    """
    coords = {"n": np.asarray(n, float), "Bi": np.asarray(Bi, float),
              "delta": np.asarray(delta, float), "theta": THETA_Y}
    values = {"Fx": Fx, "Fz": Fz, "D": D, "energy_gap": energy_gap, "converged": converged,
              "iterations": iterations, "seconds": seconds, "r_yield": r_yield,
              "R_outer": R_outer}
    dtypes = {"converged": np.int8, "iterations": np.int64}
    data_vars = {
        k: (SCHEMA[k][0], np.asarray(v, dtype=dtypes.get(k, float))) for k, v in values.items()
    }
    ds = xr.Dataset(data_vars, coords=coords)
    for name, (_, long_name, units) in SCHEMA.items():
        ds[name].attrs.update(long_name=long_name, units=units)
    ds.attrs.update(title=TITLE, Conventions="CF-1.10", **dict(attrs or {}))
    return ds


def point_record(sol: CylinderSolution) -> xr.Dataset:
    """One solve as a table with length-1 ``n``, ``Bi``, ``delta`` dims.

    ``r_yield`` is resampled linearly onto :data:`THETA_Y` when ``sol.theta``
    differs (NaN, "yielded up to R", propagates to the neighbouring samples).
    Attributes: provenance, ``method``, the solver's stop ``reason`` and ``grid``.
    """
    theta = np.asarray(sol.theta, float)
    r_y = np.asarray(sol.r_yield, float)
    if theta.shape != THETA_Y.shape or not np.allclose(theta, THETA_Y, atol=1e-12):
        r_y = np.interp(THETA_Y, theta, r_y)

    def cell(x: float) -> np.ndarray:
        return np.full((1, 1, 1), x)

    attrs = {**provenance(None), "method": sol.method, "reason": sol.reason,
             "grid": json.dumps(sol.grid, sort_keys=True, default=str)}
    return make_table(
        [sol.n], [sol.Bi], [sol.delta],
        Fx=cell(sol.Fx), Fz=cell(sol.Fz), D=cell(sol.D), energy_gap=cell(sol.energy_gap),
        converged=cell(int(bool(sol.converged))), iterations=cell(sol.iterations),
        seconds=cell(sol.seconds), r_yield=r_y.reshape(1, 1, 1, -1),
        R_outer=cell(float(np.asarray(sol.r)[-1])), attrs=attrs,
    )


def assemble_table(
    records: Iterable[xr.Dataset],
    *,
    config: dict | None = None,
    method: str = "",
    resolution: str = "",
) -> xr.Dataset:
    """Combine per-point records into the rectangular table over their (n, Bi, delta) values.

    The grid is the set of distinct coordinate values present (exact float
    equality). ``method`` defaults to the records' common ``method`` attribute.

    Raises
    ------
    TableError
        Naming (n, Bi, delta) of a grid point that is missing, given twice or
        flagged ``converged == 0``.
    """
    points: dict[tuple[float, float, float], xr.Dataset] = {}
    methods: set[str] = set()
    for rec in records:
        validate_table(rec)
        methods.add(str(rec.attrs.get("method", "")))
        for n in rec["n"].values:
            for Bi in rec["Bi"].values:
                for delta in rec["delta"].values:
                    key = (float(n), float(Bi), float(delta))
                    if key in points:
                        raise TableError(f"point (n, Bi, delta) = {_fmt(key)} given twice")
                    points[key] = rec.sel(n=[n], Bi=[Bi], delta=[delta])
    if not points:
        raise TableError("no point records to assemble")
    axes = [sorted({k[i] for k in points}) for i in range(3)]
    shape = tuple(len(a) for a in axes)
    out = {k: np.empty(shape + ((THETA_Y.size,) if k == "r_yield" else ()),
                       dtype=np.int64 if k in ("converged", "iterations") else float)
           for k in _DATA}
    for idx in np.ndindex(shape):
        key = tuple(axes[i][idx[i]] for i in range(3))
        rec = points.get(key)
        if rec is None:
            raise TableError(f"point (n, Bi, delta) = {_fmt(key)} is missing")
        if int(rec["converged"].values.ravel()[0]) != 1:
            raise TableError(f"point (n, Bi, delta) = {_fmt(key)} did not converge")
        for k in _DATA:
            out[k][idx] = rec[k].values[0, 0, 0]
    if not method and len(methods) == 1:
        method = methods.pop()
    attrs = {**provenance(config), "method": method, "resolution": str(resolution)}
    ds = make_table(*axes, **out, attrs=attrs)
    validate_table(ds)
    return ds


def _fmt(key: tuple[float, float, float]) -> str:
    return "(" + ", ".join(f"{x:.10g}" for x in key) + ")"


def validate_table(ds: xr.Dataset) -> None:
    """Check ``ds`` against the schema; raise :class:`TableError` with a one-line message.

    Checks every variable of :data:`SCHEMA` is present with its dims, the
    coordinates are strictly ascending, n > 0, Bi > 0, 0 <= delta <= pi/2 and
    theta equals :data:`THETA_Y`.
    """
    for name, (dims, _, _) in SCHEMA.items():
        if name not in ds.variables:
            raise TableError(f"force table lacks the variable {name!r}")
        if tuple(ds[name].dims) != dims:
            raise TableError(
                f"force-table variable {name!r} has dims {tuple(ds[name].dims)}, expected {dims}"
            )
    for name in ("n", "Bi", "delta"):
        x = np.asarray(ds[name].values, float)
        if x.size == 0 or not np.all(np.isfinite(x)) or np.any(np.diff(x) <= 0):
            raise TableError(
                f"force-table coordinate {name!r} must be finite and strictly ascending"
            )
    if ds["n"].values[0] <= 0 or ds["Bi"].values[0] <= 0:
        raise TableError("force-table coordinates n and Bi must be positive")
    delta = ds["delta"].values
    if delta[0] < 0 or delta[-1] > np.pi / 2 + 1e-12:
        raise TableError(
            f"force-table delta must lie in [0, pi/2]; got [{delta[0]:.6g}, {delta[-1]:.6g}]"
        )
    theta = ds["theta"].values
    if theta.shape != THETA_Y.shape or not np.allclose(theta, THETA_Y, atol=1e-9):
        raise TableError("force-table theta must be linspace(0, pi, 33)")
