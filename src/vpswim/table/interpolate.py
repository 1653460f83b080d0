"""Vectorised monotone piecewise-cubic (PCHIP) interpolation for the force table.

The slopes are scipy's (Fritsch-Carlson/Butland, the same as
:class:`scipy.interpolate.PchipInterpolator`, to rounding), but the evaluation does what
scipy's does not: :func:`pchip_eval` reads each query in its own column (a different Bi
row of the table per query and stencil point), and :func:`local_pchip` interpolates each
query through its own four node values (the row values just read), as
:class:`~vpswim.table.forcetable.ForceTable` needs. With scipy the
first would evaluate every column at every query and the second would build one
interpolator per query. ``python benchmarks/pchip.py`` measures that route: equal to 1e-14,
and 400 to 1000 times slower for 100 to 10,000 queries.
"""

from __future__ import annotations

import numpy as np


def pchip_slopes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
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


def pchip_coefficients(x: np.ndarray, y: np.ndarray, d: np.ndarray) -> np.ndarray:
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


def pchip_eval(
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


def stencil(k: np.ndarray, size: int) -> np.ndarray:
    """The rows k-1 ... k+2 (clipped to the table) around interval k, shape (M, 4)."""
    return np.minimum(np.maximum(k[:, None] + np.arange(-1, 3), 0), size - 1)


def stencil_steps(x: np.ndarray) -> np.ndarray:
    """Node spacings (M, 3) across the stencil of each interval k (:func:`stencil`)."""
    k = np.arange(max(x.size - 1, 1))
    return np.diff(x[stencil(k, x.size)], axis=1)


def local_pchip(x: np.ndarray, k: np.ndarray, ys: np.ndarray, xq: np.ndarray,
                 h: np.ndarray | None = None) -> np.ndarray:
    """PCHIP at ``xq`` in interval k of the nodes x, from the values on the stencil rows.

    ``ys`` (shape (M, 4, ...)) holds the values at rows clip(k-1 ... k+2) (:func:`stencil`)
    and ``h`` their spacings (default ``stencil_steps(x)[k]``); the slopes at
    rows k and k+1 are those of :func:`pchip_slopes` on the full column, so the result
    equals full-column PCHIP. Returns (M, ...).
    """
    if x.size == 1:
        return ys[:, 0]
    xq = np.minimum(np.maximum(xq, x[0]), x[-1])
    ext = (...,) + (None,) * (ys.ndim - 2)
    h = (stencil_steps(x)[k] if h is None else h)[(slice(None), slice(None), *ext[1:])]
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
