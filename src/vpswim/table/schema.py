"""The NetCDF schemas of the force table and of a field file (docs/architecture.md).

A table holds the cylinder drag (2.5) Fx, Fz over a rectangular grid of (n, Bi, delta),
with the solver's evidence of convergence and the outer yield radius r_y(theta) on
:data:`THETA_Y`; :func:`make_table` builds one and :func:`validate_table` checks one.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING

import numpy as np

from vpswim._checks import ParameterError
from vpswim.cylinder.yield_surface import THETA_TABLE as THETA_Y  # theta = 0 is +x

if TYPE_CHECKING:
    import xarray as xr

    from vpswim.io import Variables

GRID = ("n", "Bi", "delta")
#: name -> (dims, long_name, units): the schema of docs/architecture.md.
SCHEMA: dict[str, tuple[tuple[str, ...], str, str]] = {
    "n": (("n",), "power-law index", "1"),
    "Bi": (("Bi",), "Bingham number (2.6)", "1"),
    "delta": (("delta",), "angle between the motion and the cylinder axis", "rad"),
    "theta": (("theta",), "azimuth of the yield-radius samples from the +x direction", "rad"),
    "Fx": (GRID, "transverse drag component F_x (2.5)", "1"),
    "Fz": (GRID, "axial drag component F_z (2.5)", "1"),
    "D": (GRID, "dissipation rate per unit length", "1"),
    "energy_gap": (GRID, "relative energy-identity gap |D + F.U|/D", "1"),
    "converged": (GRID, "convergence flag (1 = certified)", "1"),
    "iterations": (GRID, "solver iterations", "1"),
    "seconds": (GRID, "wall time of the solve", "s"),
    "r_yield": ((*GRID, "theta"), "outer yield radius r_y(theta) / cylinder radius", "1"),
    "R_outer": (GRID, "outer radius of the computational domain / cylinder radius", "1"),
    "Fx_error": (GRID, "solver's estimate of the discretisation error of F_x (NaN: none)", "1"),
    "Fz_error": (GRID, "solver's estimate of the discretisation error of F_z (NaN: none)", "1"),
}
DATA_VARS = tuple(k for k in SCHEMA if k not in ("n", "Bi", "delta", "theta"))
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
    Fx_error: np.ndarray | float = np.nan,
    Fz_error: np.ndarray | float = np.nan,
    attrs: Mapping[str, str] | None = None,
) -> xr.Dataset:
    """Build a schema-conforming Dataset from arrays of shape (n, Bi, delta[, theta]).

    ``Fx_error``, ``Fz_error`` default to NaN (no estimate). ``attrs`` are added
    to the global attributes ``title`` and ``Conventions``.
    """
    import xarray as xr

    coords = {"n": np.asarray(n, float), "Bi": np.asarray(Bi, float),
              "delta": np.asarray(delta, float), "theta": THETA_Y}
    values = {"Fx": Fx, "Fz": Fz, "D": D, "energy_gap": energy_gap, "converged": converged,
              "iterations": iterations, "seconds": seconds, "r_yield": r_yield,
              "R_outer": R_outer}
    shape = np.shape(Fx)
    values["Fx_error"] = np.broadcast_to(np.asarray(Fx_error, float), shape)
    values["Fz_error"] = np.broadcast_to(np.asarray(Fz_error, float), shape)
    dtypes = {"converged": np.int8, "iterations": np.int64}
    data_vars = {
        k: (SCHEMA[k][0], np.asarray(v, dtype=dtypes.get(k, float))) for k, v in values.items()
    }
    ds = xr.Dataset(data_vars, coords=coords)
    for name, (_, long_name, units) in SCHEMA.items():
        ds[name].attrs.update(long_name=long_name, units=units)
    ds.attrs.update(title=TITLE, Conventions="CF-1.10", **dict(attrs or {}))
    return ds


#: Field-file schema (figure 9): name -> (dims, long_name, units).
FIELDS_SCHEMA: dict[str, tuple[tuple[str, ...], str, str]] = {
    "r": (("r",), "radius / cylinder radius", "1"),
    "theta": (("theta",), "azimuth from the +x direction", "rad"),
    "u": (("r", "theta"), "radial velocity", "1"),
    "v": (("r", "theta"), "azimuthal velocity", "1"),
    "w": (("r", "theta"), "axial velocity", "1"),
    "gammadot": (("r", "theta"), "strain-rate invariant (2.2b)", "1"),
    "tau": (("r", "theta"), "stress invariant", "1"),
    "theta_y": (("theta_y",), "azimuth of the yield-radius samples from the +x direction", "rad"),
    "r_yield": (("theta_y",), "outer yield radius r_y(theta) / cylinder radius", "1"),
}


def format_point(key: tuple[float, float, float]) -> str:
    return "(" + ", ".join(f"{x:.10g}" for x in key) + ")"


def validate_table(ds: xr.Dataset | Variables) -> None:
    """Check ``ds`` against the schema; raise :class:`TableError` with a one-line message.

    ``ds`` is a Dataset or the :class:`vpswim.io.Variables` of a table file.

    Checks every variable of :data:`SCHEMA` is present with its dims, the
    coordinates are strictly ascending, n > 0, Bi > 0, 0 <= delta <= pi/2 and
    theta equals :data:`THETA_Y`.
    """
    var = ds.variables
    for name, (dims, _, _) in SCHEMA.items():
        if name not in var:
            raise TableError(f"force table lacks the variable {name!r}")
        if tuple(var[name].dims) != dims:
            raise TableError(
                f"force-table variable {name!r} has dims {tuple(var[name].dims)}, expected {dims}"
            )
    coords = {name: np.asarray(var[name].values, float) for name in ("n", "Bi", "delta", "theta")}
    for name in GRID:
        x = coords[name]
        if x.size == 0 or not np.all(np.isfinite(x)) or np.any(np.diff(x) <= 0):
            raise TableError(
                f"force-table coordinate {name!r} must be finite and strictly ascending"
            )
    if coords["n"][0] <= 0 or coords["Bi"][0] <= 0:
        raise TableError("force-table coordinates n and Bi must be positive")
    delta = coords["delta"]
    if delta[0] < 0 or delta[-1] > np.pi / 2 + 1e-12:
        raise TableError(
            f"force-table delta must lie in [0, pi/2]; got [{delta[0]:.6g}, {delta[-1]:.6g}]"
        )
    theta = coords["theta"]
    if theta.shape != THETA_Y.shape or not np.allclose(theta, THETA_Y, atol=1e-9):
        raise TableError("force-table theta must be linspace(0, pi, 33)")
