"""The force table: its NetCDF schema (docs/architecture.md) and :class:`ForceTable`.

A table holds the cylinder drag (2.5) Fx, Fz over a rectangular grid of
(n, Bi, delta), with the solver's evidence of convergence and the outer yield
radius r_y(theta) on :data:`THETA_Y`. The workflow writes one
:func:`point_record` per solve and combines them with :func:`assemble_table`.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Iterable, Mapping

import numpy as np
import xarray as xr

from vpswim._checks import ParameterError
from vpswim.asymptotics.cylinder import window_coordinate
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
    "Fx_error": (_GRID, "solver's estimate of the discretisation error of F_x (NaN: none)", "1"),
    "Fz_error": (_GRID, "solver's estimate of the discretisation error of F_z (NaN: none)", "1"),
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
    Fx_error: np.ndarray | float = np.nan,
    Fz_error: np.ndarray | float = np.nan,
    attrs: Mapping[str, str] | None = None,
) -> xr.Dataset:
    """Build a schema-conforming Dataset from arrays of shape (n, Bi, delta[, theta]).

    ``Fx_error``, ``Fz_error`` default to NaN (no estimate). ``attrs`` are added
    to the global attributes ``title`` and ``Conventions``.
    """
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
        arrays = {k: rec.variables[k].values for k in _DATA}
        coords = [rec.variables[c].values for c in _GRID]
        for idx in np.ndindex(*(c.size for c in coords)):
            key = tuple(float(c[i]) for c, i in zip(coords, idx, strict=True))
            if key in points:
                raise TableError(f"point (n, Bi, delta) = {_fmt(key)} given twice")
            points[key] = (arrays, idx)
    if not points:
        raise TableError("no point records to assemble")
    axes = [sorted({k[i] for k in points}) for i in range(3)]
    shape = tuple(len(a) for a in axes)
    out = {k: np.empty(shape + ((THETA_Y.size,) if k == "r_yield" else ()),
                       dtype=np.int64 if k in ("converged", "iterations") else float)
           for k in _DATA}
    for idx in np.ndindex(shape):
        key = tuple(axes[i][idx[i]] for i in range(3))
        if key not in points:
            raise TableError(f"point (n, Bi, delta) = {_fmt(key)} is missing")
        arrays, local = points[key]
        if int(arrays["converged"][local]) != 1:
            raise TableError(f"point (n, Bi, delta) = {_fmt(key)} did not converge")
        for k in _DATA:
            out[k][idx] = arrays[k][local]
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
    var = ds.variables
    for name, (dims, _, _) in SCHEMA.items():
        if name not in var:
            raise TableError(f"force table lacks the variable {name!r}")
        if tuple(var[name].dims) != dims:
            raise TableError(
                f"force-table variable {name!r} has dims {tuple(var[name].dims)}, expected {dims}"
            )
    coords = {name: np.asarray(var[name].values, float) for name in ("n", "Bi", "delta", "theta")}
    for name in _GRID:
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


# --------------------------------------------------------------------------- interpolation

#: Saturation scale of the window model beyond Bi_max: delta_f ~ atan(s/2) (figure 8) levels
#: off near pi/3 (A.3) at s = 2 tan(pi/3).
S_PLATEAU = 2.0 * np.sqrt(3.0)
_MIRRORED = 3  # nodes reflected across delta = 0 and delta = pi/2
#: Angle below which interpolation across Bi follows the window (ForceTable._interp).
DELTA_SHEAR = 0.2


class ForceTable:
    """The force law ``law(delta, n, Bi) -> (Fx, Fz)`` (0 <= delta <= pi/2) over a force table.

    Interpolation (per tabulated n). Fx and Fz are written as
    Fx = -sin(delta) exp(Q_x), Fz = -cos(delta) exp(Q_z): Q_x and Q_z are even about
    delta = 0 and pi/2 (the symmetries of :func:`vpswim.forcelaw.extend`), so the
    nodes nearest each end are reflected across it; at the 0/0 ends (Fx at 0, Fz at
    pi/2), never read from the table, Q is extrapolated as an even quadratic. Q_x, Q_z
    are interpolated by PCHIP (monotone cubic) in eta = asinh(delta/delta_0),
    delta_0 the smallest positive tabulated delta, along each Bi row, then by PCHIP
    in log Bi. In (log Bi, log delta) the reorientation
    window delta ~ Bi^(-2/(n+1)) (2.9) is a straight band of O(1) width across which
    Q_x bends from slope 0 (Fx proportional to delta) to slope -1 (Fx ~ Bi f_x): a
    delta grid log-spaced through the window (a few nodes per factor e) resolves it.
    Across Bi the rows are read along curves of constant s = alpha_n Bi^(2/(n+1))
    delta at small delta, turning to delta = const for delta >> DELTA_SHEAR (see
    ``_interp``), so the window is not smeared between tabulated Bi.

    n: a tabulated n is used exactly; between tabulated values the forces are
    linear in n (which blends two windows rather than moving one: tabulate the n
    you need). Outside [n_min, n_max]: :class:`ParameterError`.

    Extrapolation in Bi (§2.1), continuous at the table's edges. Below Bi_min the
    edge values are scaled by phi(Bi)/phi(Bi_min) with phi = 1/log(1/Bi) for n = 1
    (2.7; needs Bi_min < 1), 1 for n < 1 (a finite limit) and Bi^(1-1/n) for n > 1.
    Above Bi_max, Fz is proportional to Bi, and Fx to Bi M(s)/M(s_max), where
    s = alpha_n Bi^(2/(n+1)) delta, s_max its value at Bi_max and
    M(s) = s/sqrt(s^2 + S_PLATEAU^2): Fx ~ Bi outside the window and Fx grows as
    Bi^((n+3)/(n+1)) delta inside it, as in (2.9a).

    Parameters
    ----------
    ds
        A table in the schema of :func:`validate_table`.
    mask_unconverged
        If False (default) a point with ``converged == 0`` raises
        :class:`TableError`. If True such points are dropped and their values
        re-interpolated along delta from the converged neighbours (with a warning).
    """

    def __init__(self, ds: xr.Dataset, *, mask_unconverged: bool = False) -> None:
        validate_table(ds)
        self.ds = ds
        self.n_values = np.asarray(ds["n"].values, float)
        Bi = np.asarray(ds["Bi"].values, float)
        self.bi_range = (float(Bi[0]), float(Bi[-1]))
        self._log_Bi = np.log(Bi)
        delta = np.asarray(ds["delta"].values, float)
        if not np.any(delta > 0) or delta.size < 2:
            raise TableError("force table needs at least two delta values, one of them > 0")
        self._delta0 = float(delta[delta > 0][0])
        good = ds["converged"].values == 1
        if not good.all():
            self._report_unconverged(good, mask_unconverged)
        with np.errstate(divide="ignore", invalid="ignore"):
            q_x = np.log(-ds["Fx"].values / np.sin(delta))
            q_z = np.log(-ds["Fz"].values / np.cos(delta))
            q_r = np.log(ds["r_yield"].values)
        on_x, on_z = delta > 0, delta < np.pi / 2 - 1e-12
        self._check_finite(q_x[..., on_x], good[..., on_x], "Fx", "< 0 for delta > 0")
        self._check_finite(q_z[..., on_z], good[..., on_z], "Fz", "< 0 for delta < pi/2")
        # Both node sets are {0} + delta + {pi/2} and their reflections (_mirrored_nodes
        # adds the ends either lacks), so Q_x and Q_z share them and are interpolated
        # together, on a trailing axis of length 2.
        self._eta_f, q_x = _mirrored_nodes(delta, self._delta0, q_x, on_x, good)
        _, q_z = _mirrored_nodes(delta, self._delta0, q_z, on_z, good)
        self._q_f = np.stack([q_x, q_z], axis=-1)
        self._eta_r = self._eta(delta)
        self._q_r = _fill_rows(self._eta_r, q_r, good)
        self._c_f, self._c_r = (_pchip_coefficients(e, q, _pchip_slopes(e, q)) for e, q in
                                ((self._eta_f, self._q_f), (self._eta_r, self._q_r)))
        self._h_Bi = _stencil_steps(self._log_Bi)

    @classmethod
    def from_netcdf(cls, path, *, mask_unconverged: bool = False) -> ForceTable:
        """Read a table with :func:`vpswim.io.read_netcdf` (ParameterError if unreadable)."""
        from vpswim.io import read_netcdf

        return cls(read_netcdf(path), mask_unconverged=mask_unconverged)

    # ----------------------------------------------------------------- public evaluation

    def __call__(
        self, delta: np.typing.ArrayLike, n: np.typing.ArrayLike, Bi: np.typing.ArrayLike
    ) -> tuple[np.ndarray, np.ndarray]:
        """Drag (Fx, Fz) at 0 <= delta <= pi/2, Bi >= 0 (finite), n in the table's range."""
        delta, n, Bi = self._check_query(delta, n, Bi)
        return tuple(self._over_n(delta, n, Bi, self._forces))

    def r_yield(
        self, delta: np.typing.ArrayLike, n: np.typing.ArrayLike, Bi: np.typing.ArrayLike
    ) -> np.ndarray:
        """Outer yield radius on :data:`THETA_Y`, shape ``broadcast(delta, n, Bi).shape + (33,)``.

        log r_y is interpolated as the forces are; NaN (yielded up to R) spreads to the
        interpolation stencil. Bi must lie in the table's range (no extrapolation).
        """
        delta, n, Bi = self._check_query(delta, n, Bi)
        lo, hi = self.bi_range
        if np.any((Bi < lo) | (Bi > hi)):
            raise ParameterError(f"Bi must lie in the table's range [{lo:g}, {hi:g}] for r_yield")
        (out,) = self._over_n(delta, n, Bi, lambda i, d, b: (self._r_yield(i, d, b),))
        return out

    # ----------------------------------------------------------------- internals

    def _eta(self, delta: np.ndarray) -> np.ndarray:
        return np.arcsinh(delta / self._delta0)

    def _check_query(self, delta, n, Bi) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        delta, n, Bi = (np.asarray(x, float) for x in (delta, n, Bi))
        if not (n.ndim == 0 and delta.shape == Bi.shape):  # else one n, as from a swimmer
            delta, n, Bi = np.broadcast_arrays(delta, n, Bi)
        if not np.all((delta >= -1e-12) & (delta <= np.pi / 2 + 1e-12)):
            raise ParameterError("delta must lie in [0, pi/2] (forcelaw.extend gives other angles)")
        if not np.all((Bi >= 0) & (Bi < np.inf)):
            raise ParameterError("Bi must be finite and >= 0")
        lo, hi = self.n_values[0], self.n_values[-1]
        if n.size and not (n.min() >= lo * (1 - 1e-12) and n.max() <= hi * (1 + 1e-12)):
            raise ParameterError(f"n must lie in the table's range [{lo:g}, {hi:g}]")
        return np.minimum(np.maximum(delta, 0.0), np.pi / 2), n, Bi

    def _over_n(self, delta: np.ndarray, n: np.ndarray, Bi: np.ndarray, evaluate
                ) -> list[np.ndarray]:
        """``evaluate(i, delta, Bi)`` (1-D arguments) blended in n, for every distinct n.

        ``n`` is a scalar or has the shape of ``delta`` and ``Bi``. Returns arrays of
        shape ``delta.shape + trailing``; a query with a single n (a swimmer's) takes
        one pass.
        """
        shape, d, b, nf = delta.shape, delta.ravel(), Bi.ravel(), n.ravel()
        if n.ndim == 0 or nf.size == 0 or nf.min() == nf.max():
            groups = [(float(nf[0]) if nf.size else float(self.n_values[0]), slice(None))]
        else:
            groups = [(float(nv), nf == nv) for nv in np.unique(nf)]
        outs: list[np.ndarray] = []
        for nv, sel in groups:
            vals = self._blend_n(nv, lambda i, sel=sel: evaluate(i, d[sel], b[sel]))
            if not outs:
                outs = [np.empty(d.shape + v.shape[1:]) for v in vals]
            for out, v in zip(outs, vals, strict=True):
                out[sel] = v
        return [out.reshape(shape + out.shape[1:]) for out in outs]

    def _blend_n(self, n: float, at) -> tuple[np.ndarray, ...]:
        """``at(i)`` for tabulated n_i, linear in n between neighbouring tabulated values."""
        k = int(np.searchsorted(self.n_values, n))
        for i in (k - 1, k):
            if 0 <= i < self.n_values.size and abs(self.n_values[i] - n) <= 1e-12 * n:
                return at(i)
        t = (n - self.n_values[k - 1]) / (self.n_values[k] - self.n_values[k - 1])
        return tuple((1 - t) * a + t * b for a, b in zip(at(k - 1), at(k), strict=True))

    def _forces(self, i: int, delta: np.ndarray, Bi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n = float(self.n_values[i])
        lo, hi = self.bi_range
        with np.errstate(divide="ignore"):
            b = np.minimum(np.maximum(np.log(Bi), self._log_Bi[0]), self._log_Bi[-1])
        (q_f,) = self._interp(i, delta, b, (self._eta_f, self._c_f))
        Fx, Fz = -np.sin(delta) * np.exp(q_f[:, 0]), -np.cos(delta) * np.exp(q_f[:, 1])
        low, high = Bi < lo, Bi > hi
        if np.any(low):
            scale = self._low_bi_scale(n, Bi[low])
            Fx[low] *= scale
            Fz[low] *= scale
        if np.any(high):
            ratio = Bi[high] / hi
            r = ratio ** (2.0 / (n + 1.0))
            s_max = window_coordinate(delta[high], n, hi)
            Fx[high] *= ratio * r * np.hypot(s_max, S_PLATEAU) / np.hypot(r * s_max, S_PLATEAU)
            Fz[high] *= ratio
        return Fx, Fz

    def _low_bi_scale(self, n: float, Bi: np.ndarray) -> np.ndarray:
        """phi(Bi)/phi(Bi_min) for the low-Bi limits of §2.1 (class docstring)."""
        lo = self.bi_range[0]
        if abs(n - 1.0) <= 1e-12:
            if lo >= 1.0:
                raise ParameterError(
                    f"Bi must be >= {lo:g} for n = 1: the low-Bi limit (2.7) needs a table "
                    "reaching Bi < 1"
                )
            with np.errstate(divide="ignore"):
                return np.log(1.0 / lo) / np.log(1.0 / Bi)
        if n < 1.0:
            return np.ones_like(Bi)
        return (Bi / lo) ** (1.0 - 1.0 / n)

    def _r_yield(self, i: int, delta: np.ndarray, Bi: np.ndarray) -> np.ndarray:
        (q,) = self._interp(i, delta, np.log(Bi), (self._eta_r, self._c_r))
        return np.exp(q)

    def _interp(self, i: int, delta, b, *tables) -> list[np.ndarray]:
        """Tensor-product PCHIP for tabulated n_i: along eta in each Bi row, then along log Bi.

        Each table is ``(nodes, c)``: eta-nodes and the PCHIP coefficients of
        :func:`_pchip_coefficients`, shape (eta - 1, n, Bi, ..., 4). Row j is read at
        delta_j = delta (Bi/Bi_j)^(p W(delta)),
        p = 2/(n+1), W = cos^2(delta) / (1 + (delta/DELTA_SHEAR)^2): near delta = 0 the
        curves followed across Bi are those of constant s = alpha_n Bi^(2/(n+1)) delta,
        along which the window (2.9) does not move; for delta >> DELTA_SHEAR they are
        delta = const. Returns one array of shape ``delta.shape + q.shape[2:]`` per table.
        """
        x = self._log_Bi
        k = np.maximum(np.minimum(np.searchsorted(x, b, side="right") - 1, x.size - 2), 0)
        rows = _stencil(k, x.size)
        p = 2.0 / (self.n_values[i] + 1.0)
        W = np.cos(delta) ** 2 / (1.0 + (delta / DELTA_SHEAR) ** 2)
        delta_j = delta[:, None] * np.exp(p * W[:, None] * (b[:, None] - x[rows]))
        eta = self._eta(np.minimum(delta_j, np.pi / 2))
        return [_local_pchip(x, k, _pchip_eval(nodes, c[:, i], eta, rows), b, self._h_Bi[k])
                for nodes, c in tables]

    def _report_unconverged(self, good: np.ndarray, mask: bool) -> None:
        bad = np.argwhere(~good)
        where = ", ".join(
            _fmt(tuple(float(self.ds[c].values[j]) for c, j in zip(_GRID, idx, strict=True)))
            for idx in bad[:10]
        ) + (", ..." if len(bad) > 10 else "")
        if not mask:
            raise TableError(
                f"force table has {len(bad)} unconverged point(s) (n, Bi, delta) = {where}; "
                "re-solve them or pass mask_unconverged=True"
            )
        warnings.warn(
            f"ForceTable: masked {len(bad)} unconverged point(s), re-interpolated along delta "
            f"from converged neighbours: (n, Bi, delta) = {where}",
            stacklevel=3,
        )

    def _check_finite(self, q: np.ndarray, good: np.ndarray, name: str, rule: str) -> None:
        bad = np.argwhere(good & ~np.isfinite(q))
        if bad.size:
            i, j, _ = bad[0]
            raise TableError(
                f"force table: {name} must be finite and {rule}; fails at "
                f"n = {self.n_values[i]:g}, Bi = {np.exp(self._log_Bi[j]):g}"
            )


def _fill_rows(eta: np.ndarray, q: np.ndarray, good: np.ndarray) -> np.ndarray:
    """Move delta to the front and re-interpolate (PCHIP in eta) the points not ``good``.

    ``q`` has shape (n, Bi, delta, ...); returns shape (delta, n, Bi, ...). A row with
    fewer than two good points raises :class:`TableError` naming its (n, Bi) indices.
    """
    q = np.moveaxis(np.array(q, float), 2, 0)
    good = np.moveaxis(good, 2, 0)
    for i, j in zip(*np.nonzero(~good.all(axis=0)), strict=True):
        ok = good[:, i, j]
        if ok.sum() < 2:
            raise TableError(
                f"force table: fewer than two usable delta values at (n, Bi) index ({i}, {j})"
            )
        e, known = eta[ok], q[ok, i, j][:, None]
        fill = _pchip_eval(e, _pchip_coefficients(e, known, _pchip_slopes(e, known)),
                           eta[~ok][:, None])
        q[~ok, i, j] = fill[:, 0]
    return q


def _mirrored_nodes(
    delta: np.ndarray, delta0: float, q: np.ndarray, on: np.ndarray, good: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """eta-nodes where Q is defined (``on``), both ends, and reflections across them.

    Q is even about delta = 0 and pi/2 (see :class:`ForceTable`). A missing end value
    (the 0/0 ends) is extrapolated as Q_end + c (delta - delta_end)^2 through the two
    nearest nodes; then the nodes nearest each end are reflected (delta -> -delta,
    delta -> pi - delta), so PCHIP has zero slope at both ends. Returns the ascending
    nodes eta = asinh(delta/delta0) and the values, delta moved to the front.
    """
    d = delta[on]
    q = _fill_rows(np.arcsinh(d / delta0), q[:, :, on], good[:, :, on])
    if d[0] > 0:
        d, q = np.concatenate([[0.0], d]), np.concatenate([_even_end(0.0, d, q)[None], q])
    if d[-1] < np.pi / 2:
        top = _even_end(np.pi / 2, d[::-1], q[::-1])
        d, q = np.concatenate([d, [np.pi / 2]]), np.concatenate([q, top[None]])
    m = min(_MIRRORED, d.size - 1)
    lo, hi = np.arange(1, m + 1), np.arange(d.size - 1 - m, d.size - 1)
    nodes = np.concatenate([-d[lo][::-1], d, np.pi - d[hi][::-1]])
    return np.arcsinh(nodes / delta0), np.concatenate([q[lo][::-1], q, q[hi][::-1]])


def _even_end(end: float, d: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Value at ``end`` of the even quadratic through the first two nodes (d[0], d[1])."""
    if d.size < 2:
        return q[0].copy()
    ea, eb = (d[0] - end) ** 2, (d[1] - end) ** 2
    return (q[0] * eb - q[1] * ea) / (eb - ea)


def _pchip_slopes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Fritsch-Carlson/Butland node slopes of the monotone cubic (as scipy's PCHIP) along axis 0.

    A NaN value gives zero slopes at its neighbours, so it only spoils the intervals
    that touch it.
    """
    y = np.asarray(y, float)
    if x.size == 1:
        return np.zeros_like(y)
    h = np.diff(x).reshape((-1,) + (1,) * (y.ndim - 1))
    m = np.diff(y, axis=0) / h
    if x.size == 2:
        return np.concatenate([m, m])
    d = np.empty_like(y)
    d[1:-1] = _inner_slope(h[:-1], h[1:], m[:-1], m[1:])
    d[0] = _edge_slope(h[0], h[1], m[0], m[1])
    d[-1] = _edge_slope(h[-1], h[-2], m[-1], m[-2])
    return d


def _inner_slope(h0, h1, m0, m1) -> np.ndarray:
    """Weighted harmonic mean of the secants m0, m1 (0 at an extremum)."""
    w1, w2 = 2 * h1 + h0, h1 + 2 * h0
    same = m0 * m1 > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(same, (w1 + w2) / (w1 / m0 + w2 / m1), 0.0)


def _edge_slope(h0, h1, m0, m1) -> np.ndarray:
    """One-sided three-point end slope, limited to keep the cubic monotone (scipy's rule)."""
    d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    d = np.where(np.sign(d) != np.sign(m0), 0.0, d)
    return np.where((np.sign(m0) != np.sign(m1)) & (np.abs(d) > 3 * np.abs(m0)), 3 * m0, d)


def _hermite(x0, h, y0, y1, d0, d1, xq) -> np.ndarray:
    """Cubic Hermite on [x0, x0 + h] with end values y0, y1 and end slopes d0, d1."""
    t = (xq - x0) / h
    return ((1 + 2 * t) * (1 - t) ** 2 * y0 + t * (1 - t) ** 2 * h * d0
            + t**2 * (3 - 2 * t) * y1 + t**2 * (t - 1) * h * d1)


def _pchip_coefficients(x: np.ndarray, y: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Per-interval cubic coefficients of the Hermite interpolant with node values y, slopes d.

    On [x_k, x_k+1] the cubic is c0 + s (c1 + s (c2 + s c3)), s = x - x_k; returns
    c of shape (N - 1, ..., 4) (for a single node, its value as a constant).
    """
    if x.size == 1:
        return np.stack([y] + [np.zeros_like(y)] * 3, axis=-1)
    h = np.diff(x).reshape((-1,) + (1,) * (y.ndim - 1))
    m = np.diff(y, axis=0) / h
    d0, d1 = d[:-1], d[1:]
    return np.stack([y[:-1], d0, (3 * m - 2 * d0 - d1) / h, (d0 + d1 - 2 * m) / h**2], axis=-1)


def _pchip_eval(
    x: np.ndarray, c: np.ndarray, xq: np.ndarray, cols: np.ndarray | None = None
) -> np.ndarray:
    """Columns ``cols`` of a piecewise cubic (coefficients ``c``, shape (N-1, R, ..., 4)) at ``xq``.

    ``xq`` (clipped to [x[0], x[-1]]) and ``cols`` (default: every column) have shape
    (M, C); returns (M, C, ...).
    """
    cols = np.arange(c.shape[1])[None, :] if cols is None else cols
    ext = (...,) + (None,) * (c.ndim - 3)
    if x.size == 1:
        return c[0][cols][..., 0] + 0.0 * xq[ext]
    xq = np.minimum(np.maximum(xq, x[0]), x[-1])
    k = np.minimum(np.searchsorted(x, xq, side="right") - 1, x.size - 2)
    s = (xq - x[k])[ext]
    ck = c[k, cols]
    return ck[..., 0] + s * (ck[..., 1] + s * (ck[..., 2] + s * ck[..., 3]))


def _stencil(k: np.ndarray, size: int) -> np.ndarray:
    """The rows k-1 ... k+2 (clipped to the table) around interval k, shape (M, 4)."""
    return np.minimum(np.maximum(k[:, None] + np.arange(-1, 3), 0), size - 1)


def _stencil_steps(x: np.ndarray) -> np.ndarray:
    """Node spacings (M, 3) across the stencil of each interval k (:func:`_stencil`)."""
    k = np.arange(max(x.size - 1, 1))
    return np.diff(x[_stencil(k, x.size)], axis=1)


def _local_pchip(x: np.ndarray, k: np.ndarray, ys: np.ndarray, xq: np.ndarray,
                 h: np.ndarray | None = None) -> np.ndarray:
    """PCHIP at ``xq`` in interval k of the nodes x, from the values on the stencil rows.

    ``ys`` (shape (M, 4, ...)) holds the values at rows clip(k-1 ... k+2) (:func:`_stencil`)
    and ``h`` their spacings (default ``_stencil_steps(x)[k]``); the slopes at
    rows k and k+1 are those of :func:`_pchip_slopes` on the full column, so the result
    equals full-column PCHIP. Returns (M, ...).
    """
    if x.size == 1:
        return ys[:, 0]
    xq = np.minimum(np.maximum(xq, x[0]), x[-1])
    ext = (...,) + (None,) * (ys.ndim - 2)
    h = (_stencil_steps(x)[k] if h is None else h)[(slice(None), slice(None), *ext[1:])]
    with np.errstate(divide="ignore", invalid="ignore"):
        m = np.diff(ys, axis=1) / h
    if x.size == 2:
        d0 = d1 = m[:, 1]
    else:
        d = _inner_slope(h[:, :2], h[:, 1:], m[:, :2], m[:, 1:])  # at rows k and k + 1
        d0, d1 = d[:, 0], d[:, 1]
        first, last = k == 0, k + 1 == x.size - 1
        if first.any():
            d0[first] = _edge_slope(h[first, 1], h[first, 2], m[first, 1], m[first, 2])
        if last.any():
            d1[last] = _edge_slope(h[last, 1], h[last, 0], m[last, 1], m[last, 0])
    return _hermite(x[k][ext], h[:, 1], ys[:, 1], ys[:, 2], d0, d1, xq[ext])
