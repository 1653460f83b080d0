"""The records the workflow writes: one solve (:func:`point_record`), the table assembled
from them (:func:`assemble_table`) and the full fields of one solve (:func:`fields_record`)."""

from __future__ import annotations

import json
from collections.abc import Iterable
from typing import TYPE_CHECKING

import numpy as np

from vpswim.cylinder.solution import CylinderSolution
from vpswim.io import provenance
from vpswim.table.schema import (
    DATA_VARS,
    FIELDS_SCHEMA,
    GRID,
    THETA_Y,
    TableError,
    format_point,
    make_table,
    validate_table,
)

if TYPE_CHECKING:
    import xarray as xr


def point_record(sol: CylinderSolution) -> xr.Dataset:
    """One solve as a table with length-1 ``n``, ``Bi``, ``delta`` dims.

    ``sol.r_yield`` is sampled on :data:`THETA_Y` (the CylinderSolution convention).
    Attributes: provenance, ``method``, the solver's stop ``reason`` and ``grid``.
    """
    r_y = _r_yield_on_theta_y(sol)

    def cell(x: float) -> np.ndarray:
        return np.full((1, 1, 1), x)

    attrs = {**provenance(None), "method": sol.method, "reason": sol.reason,
             "grid": json.dumps(sol.grid, sort_keys=True, default=str)}
    return make_table(
        [sol.n], [sol.Bi], [sol.delta],
        Fx=cell(sol.Fx), Fz=cell(sol.Fz), D=cell(sol.D), energy_gap=cell(sol.energy_gap),
        converged=cell(int(bool(sol.converged))), iterations=cell(sol.iterations),
        seconds=cell(sol.seconds), r_yield=r_y.reshape(1, 1, 1, -1),
        R_outer=cell(float(sol.grid.get("R", np.asarray(sol.r)[-1]))), Fx_error=cell(sol.Fx_error),
        Fz_error=cell(sol.Fz_error), attrs=attrs,
    )


def _r_yield_on_theta_y(sol: CylinderSolution) -> np.ndarray:
    """``sol.r_yield`` checked to lie on :data:`THETA_Y`."""
    r_y = np.asarray(sol.r_yield, float)
    if r_y.shape != THETA_Y.shape:
        raise TableError(f"r_yield must be sampled on THETA_Y ({THETA_Y.size} azimuths); "
                         f"got shape {r_y.shape} from method {sol.method!r}")
    return r_y


def fields_record(sol: CylinderSolution) -> xr.Dataset:
    """The full fields of one solve (figure 9; docs/architecture.md "Field files").

    Variables u, v, w, gammadot, tau on (r, theta) and r_yield on theta_y = THETA_Y, as in
    :class:`~vpswim.cylinder.solution.CylinderSolution`; attributes n, Bi, delta, Fx,
    Fz, D, energy_gap, converged (0/1), method, reason and provenance.
    """
    import xarray as xr

    data = {k: (dims, np.asarray(getattr(sol, k), float))
            for k, (dims, _, _) in FIELDS_SCHEMA.items()
            if k not in ("r", "theta", "theta_y", "r_yield")}
    data["r_yield"] = (("theta_y",), _r_yield_on_theta_y(sol))
    ds = xr.Dataset(data, coords={"r": np.asarray(sol.r, float),
                                  "theta": np.asarray(sol.theta, float), "theta_y": THETA_Y})
    for name, (_, long_name, units) in FIELDS_SCHEMA.items():
        ds[name].attrs.update(long_name=long_name, units=units)
    ds.attrs.update(
        title="vpswim cylinder flow fields (Hewitt & Balmforth 2022, App. A)",
        Conventions="CF-1.10", **provenance(None),
        **{k: float(getattr(sol, k)) for k in ("n", "Bi", "delta", "Fx", "Fz", "D",
                                               "energy_gap")},
        converged=int(bool(sol.converged)), method=sol.method, reason=sol.reason,
    )
    return ds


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
    points: dict[tuple[float, float, float], tuple[dict[str, np.ndarray], tuple]] = {}
    methods: set[str] = set()
    for rec in records:
        validate_table(rec)
        methods.add(str(rec.attrs.get("method", "")))
        arrays = {k: rec.variables[k].values for k in DATA_VARS}
        coords = [rec.variables[c].values for c in GRID]
        for idx in np.ndindex(*(c.size for c in coords)):
            key = tuple(float(c[i]) for c, i in zip(coords, idx, strict=True))
            if key in points:
                raise TableError(f"point (n, Bi, delta) = {format_point(key)} given twice")
            points[key] = (arrays, idx)
    if not points:
        raise TableError("no point records to assemble")
    axes = [sorted({k[i] for k in points}) for i in range(3)]
    shape = tuple(len(a) for a in axes)
    out = {k: np.empty(shape + ((THETA_Y.size,) if k == "r_yield" else ()),
                       dtype=np.int64 if k in ("converged", "iterations") else float)
           for k in DATA_VARS}
    for idx in np.ndindex(shape):
        key = tuple(axes[i][idx[i]] for i in range(3))
        if key not in points:
            raise TableError(f"point (n, Bi, delta) = {format_point(key)} is missing")
        arrays, local = points[key]
        if int(arrays["converged"][local]) != 1:
            raise TableError(f"point (n, Bi, delta) = {format_point(key)} did not converge")
        for k in DATA_VARS:
            out[k][idx] = arrays[k][local]
    if not method and len(methods) == 1:
        method = methods.pop()
    attrs = {**provenance(config), "method": method, "resolution": str(resolution)}
    ds = make_table(*axes, **out, attrs=attrs)
    validate_table(ds)
    return ds
