"""The force law over a force table: :class:`ForceTable` interpolates (PCHIP in delta and
log Bi, along the reorientation window) and extrapolates in Bi by the limits of §2.1."""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

import numpy as np

from vpswim._checks import ParameterError
from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.table.interpolate import (
    local_pchip,
    pchip_coefficients,
    pchip_eval,
    pchip_slopes,
    stencil,
    stencil_steps,
)
from vpswim.table.schema import GRID, TableError, format_point, validate_table

if TYPE_CHECKING:
    import xarray as xr

    from vpswim.io import Variables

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
        A table in the schema of :func:`validate_table`: a Dataset, or the
        :class:`vpswim.io.Variables` of a table file (:meth:`from_netcdf`).
    mask_unconverged
        If False (default) a point with ``converged == 0`` raises
        :class:`TableError`. If True such points are dropped and their values
        re-interpolated along delta from the converged neighbours (with a warning).
    """

    def __init__(self, ds: xr.Dataset | Variables, *, mask_unconverged: bool = False
                 ) -> None:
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
        self._c_f, self._c_r = (pchip_coefficients(e, q, pchip_slopes(e, q)) for e, q in
                                ((self._eta_f, self._q_f), (self._eta_r, self._q_r)))
        self._h_Bi = stencil_steps(self._log_Bi)

    @classmethod
    def from_netcdf(cls, path, *, mask_unconverged: bool = False) -> ForceTable:
        """Read a table with :func:`vpswim.io.read_netcdf_variables` (no xarray;
        ParameterError if unreadable)."""
        from vpswim.io import read_netcdf_variables

        return cls(read_netcdf_variables(path), mask_unconverged=mask_unconverged)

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
        :func:`pchip_coefficients`, shape (eta - 1, n, Bi, ..., 4). Row j is read at
        delta_j = delta (Bi/Bi_j)^(p W(delta)),
        p = 2/(n+1), W = cos^2(delta) / (1 + (delta/DELTA_SHEAR)^2): near delta = 0 the
        curves followed across Bi are those of constant s = alpha_n Bi^(2/(n+1)) delta,
        along which the window (2.9) does not move; for delta >> DELTA_SHEAR they are
        delta = const. Returns one array of shape ``delta.shape + q.shape[2:]`` per table.
        """
        x = self._log_Bi
        k = np.maximum(np.minimum(np.searchsorted(x, b, side="right") - 1, x.size - 2), 0)
        rows = stencil(k, x.size)
        p = 2.0 / (self.n_values[i] + 1.0)
        W = np.cos(delta) ** 2 / (1.0 + (delta / DELTA_SHEAR) ** 2)
        delta_j = delta[:, None] * np.exp(p * W[:, None] * (b[:, None] - x[rows]))
        eta = self._eta(np.minimum(delta_j, np.pi / 2))
        return [local_pchip(x, k, pchip_eval(nodes, c[:, i], eta, rows), b, self._h_Bi[k])
                for nodes, c in tables]

    def _report_unconverged(self, good: np.ndarray, mask: bool) -> None:
        bad = np.argwhere(~good)
        where = ", ".join(
            format_point(tuple(float(self.ds[c].values[j]) for c, j in zip(GRID, idx, strict=True)))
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
        fill = pchip_eval(e, pchip_coefficients(e, known, pchip_slopes(e, known)),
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
