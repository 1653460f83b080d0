"""Yield surfaces from a strain-rate field on an (r, theta) grid (figures 6 and 9).

The plug is where gdot = 0 exactly (tau <= Bi). The outer yield radius r_y(theta)
is the radius beyond which the fluid is rigid and at rest; it is located between
the last yielded node and the first plug node along each ray by extrapolating
gdot^n, which vanishes linearly at a yield surface (tau - Bi = gdot^n).
"""

from __future__ import annotations

import numpy as np

#: Azimuths of the tabulated yield radius (the table schema's ``theta``).
THETA_TABLE = np.linspace(0.0, np.pi, 33)


def plug_mask(gammadot: np.ndarray, threshold: float = 0.0) -> np.ndarray:
    """True where the fluid is unyielded (gdot <= threshold)."""
    return np.asarray(gammadot) <= threshold


def outer_yield_radius(
    r: np.ndarray, gammadot: np.ndarray, n: float = 1.0, threshold: float = 0.0
) -> np.ndarray:
    """Outer yield radius r_y on each column of ``gammadot`` (shape (len(r), n_theta)).

    NaN where the yielded zone reaches ``r[-1]`` (the domain is too small), and
    ``r[0]`` where no point is yielded.
    """
    yielded = ~plug_mask(gammadot, threshold)
    return _radius_past(np.asarray(r, dtype=float), np.asarray(gammadot), n, _last(yielded))


def dissipation_yield_radius(
    r: np.ndarray, density: np.ndarray, tail: np.ndarray, gammadot: np.ndarray, n: float = 1.0
) -> np.ndarray:
    """Outer yield radius beyond which a column dissipates at most ``tail`` (per column).

    ``density`` is the dissipation of (A6) gathered onto the nodes (shape (len(r),
    n_theta)); on column j the last yielded node is the outermost one from which the
    outward sum of ``density`` still exceeds ``tail[j]``, and r_y lies between it and the
    next node (extrapolating ``gammadot``^n). A sum moves with the solution continuously, so
    a node that flips with the last bits of an iterate moves r_y only if it carries a
    share of ``tail``. NaN where the last node is yielded, ``r[0]`` where none is.
    """
    outward = np.cumsum(np.asarray(density)[::-1], axis=0)[::-1]
    above = outward > np.asarray(tail)[None, :]
    return _radius_past(np.asarray(r, dtype=float), np.asarray(gammadot), n, _last(above))


def _last(mask: np.ndarray) -> np.ndarray:
    """Index of the last True row of each column of ``mask`` (-1 where there is none)."""
    return np.where(mask.any(axis=0), mask.shape[0] - 1 - np.argmax(mask[::-1], axis=0), -1)


def _radius_past(r: np.ndarray, gammadot: np.ndarray, n: float, last: np.ndarray) -> np.ndarray:
    """r_y on each column past its last yielded node ``last`` (-1: none)."""
    out = np.full(len(last), np.nan)
    for j, i in enumerate(last):
        if i < 0:
            out[j] = r[0]
        elif i < len(r) - 1:
            out[j] = _zero_crossing(r, gammadot[:, j] ** n, i)
    return out


def _zero_crossing(r: np.ndarray, f: np.ndarray, i: int) -> float:
    """Root of the line through (r[i-1], f[i-1]), (r[i], f[i]), clipped to [r[i], r[i+1]]."""
    if i == 0 or f[i - 1] <= f[i]:
        return 0.5 * (r[i] + r[i + 1])
    root = r[i] + f[i] * (r[i] - r[i - 1]) / (f[i - 1] - f[i])
    return float(np.clip(root, r[i], r[i + 1]))


def resample(theta: np.ndarray, r_y: np.ndarray, theta_out: np.ndarray = THETA_TABLE) -> np.ndarray:
    """Linear interpolation of r_y(theta) onto ``theta_out`` (both in [0, pi]).

    Any NaN neighbour makes the interpolated value NaN.
    """
    return np.interp(theta_out, np.asarray(theta, dtype=float), np.asarray(r_y, dtype=float))


def yield_radius_on_table(
    r: np.ndarray, theta: np.ndarray, gammadot: np.ndarray, n: float = 1.0
) -> np.ndarray:
    """Outer yield radius resampled onto :data:`THETA_TABLE` (the ``r_yield`` variable)."""
    return resample(theta, outer_yield_radius(r, gammadot, n))


def inner_plug_mask(r: np.ndarray, theta: np.ndarray, gammadot: np.ndarray, n: float = 1.0
                    ) -> np.ndarray:
    """Plugs inside the yielded zone (r < r_y(theta)): rigid regions that move or rotate."""
    r_y = outer_yield_radius(r, gammadot, n)
    inside = np.asarray(r, dtype=float)[:, None] < np.where(np.isnan(r_y), np.inf, r_y)[None, :]
    return plug_mask(gammadot) & inside


__all__ = ["THETA_TABLE", "dissipation_yield_radius", "inner_plug_mask", "outer_yield_radius",
           "plug_mask", "resample", "yield_radius_on_table"]
