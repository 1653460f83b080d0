"""Kinematics of the waving filament (§2.2): Phi, Q, V, delta, Bi along the body.

Speeds are scaled by the wave speed c and lengths by the wavelength. The body
moves along its centreline at speed Q in the wave frame; in the laboratory
frame each segment moves with velocity (2.15), at speed V (2.17) and at angle
delta (2.18) to its own axis.

Quadratures over one period use :func:`quarter_period_rule`: for a symmetric
waveform every integrand of §2.2 depends on zeta only through Phi(zeta), and
is even in Phi, so the period integral is four times the integral over
[0, 1/4]. The rule is graded geometrically towards the extremum zeta = 1/4,
where Phi -> 0 and, at small amplitude, V = O(a^2) over a region of width O(a)
(§3.2), inside which the motion angle sweeps through the force-reorientation
window.
"""

from __future__ import annotations

import functools

import numpy as np
from numpy.typing import ArrayLike

from vpswim.waveforms import Waveform


@functools.cache
def quarter_period_rule(
    points: int = 10, uniform: int = 8, ratio: float = 0.25, s_min: float = 1e-11
) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights for integrals over 0 <= zeta <= 1/4, graded towards 1/4.

    In s = 1/4 - zeta, equal panels of width h = 1/(4 uniform) cover
    h <= s <= 1/4; below h the panels [h ratio^k, h ratio^(k-1)], k = 1, 2, ...,
    shrink geometrically until h ratio^k < ``s_min``, and a last panel reaches
    s = 0. Each panel carries a ``points``-point Gauss-Legendre rule, so no node
    lies on zeta = 1/4. With ``s_min >= h`` the rule is uniform. The result is
    read-only and cached.
    """
    s0 = 0.25 / uniform
    geometric = s0 * ratio ** np.arange(1, int(np.ceil(np.log(s_min / s0) / np.log(ratio))) + 1)
    edges = np.concatenate([np.linspace(0.25, s0, uniform), geometric, [0.0]])
    x, w = np.polynomial.legendre.leggauss(points)
    lo, hi = edges[1:, None], edges[:-1, None]
    s = (0.5 * (hi - lo) * x + 0.5 * (hi + lo)).ravel()
    weights = (0.5 * (hi - lo) * w).ravel()
    zeta = 0.25 - s
    zeta.flags.writeable = False
    weights.flags.writeable = False
    return zeta, weights


def period_integral(values: ArrayLike, weights: np.ndarray) -> np.ndarray:
    """Integral over a period, 4 x the quarter-period sum over the last axis of ``values``."""
    return 4.0 * np.asarray(values) @ weights


def slope_angle(waveform: Waveform, zeta: ArrayLike) -> np.ndarray:
    """The centreline angle Phi to the Z axis (2.14): tan Phi = dX/dzeta."""
    return np.arctan(waveform.dX(zeta))


def arclength(waveform: Waveform) -> float:
    """Q (2.13): the arclength per wavelength, the body's speed along itself in the wave frame."""
    zeta, w = quarter_period_rule()
    return float(period_integral(1.0 / np.cos(slope_angle(waveform, zeta)), w))


def body_velocity(Phi: ArrayLike, Q: ArrayLike, W_s: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Laboratory-frame body velocity (U, W) (2.15): (Q sin Phi, Q cos Phi - 1 + W_s)."""
    Phi = np.asarray(Phi, dtype=float)
    return Q * np.sin(Phi), Q * np.cos(Phi) - 1.0 + np.asarray(W_s)


def axial_and_normal_speed(
    Phi: ArrayLike, Q: ArrayLike, W_s: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """(V cos delta, V sin delta) of (2.16), the velocity along and normal to the body.

    V cos delta = Q - (1 - W_s) cos Phi is evaluated as
    (Q - 1 + W_s) + 2 (1 - W_s) sin^2(Phi/2), which avoids cancellation near
    the extrema when a is small.
    """
    Phi = np.asarray(Phi, dtype=float)
    drift = 1.0 - np.asarray(W_s, dtype=float)
    axial = (np.asarray(Q) - drift) + 2.0 * drift * np.sin(0.5 * Phi) ** 2
    return axial, drift * np.sin(Phi)


def segment_speed(Phi: ArrayLike, Q: ArrayLike, W_s: ArrayLike) -> np.ndarray:
    """V (2.17): sqrt((W_s - 1)^2 + 2 Q (W_s - 1) cos Phi + Q^2)."""
    return np.hypot(*axial_and_normal_speed(Phi, Q, W_s))


def motion_angle(Phi: ArrayLike, Q: ArrayLike, W_s: ArrayLike) -> np.ndarray:
    """delta (2.18), the angle of each segment's motion to its axis, in (-pi, pi].

    Taken with atan2 on (2.16), so the quadrant is right for any W_s (delta
    passes pi/2 where the segment moves backwards along itself).
    """
    axial, normal = axial_and_normal_speed(Phi, Q, W_s)
    return np.arctan2(normal, axial)


def local_bingham(B_s: ArrayLike, V: ArrayLike, n: ArrayLike) -> np.ndarray:
    """Bi(zeta) = B_s / V^n (2.12)."""
    with np.errstate(divide="ignore"):
        return np.asarray(B_s, dtype=float) / np.asarray(V, dtype=float) ** n


__all__ = [
    "quarter_period_rule",
    "period_integral",
    "slope_angle",
    "arclength",
    "body_velocity",
    "axial_and_normal_speed",
    "segment_speed",
    "motion_angle",
    "local_bingham",
]
