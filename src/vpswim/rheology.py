"""Herschel-Bulkley law (A4) and the pointwise ALG2 projection.

Strain rates follow (A5) (twice the usual rate of strain), so that the
invariant is gdot = |G| for the vector G = (g_rr, g_rtheta, g_rz, g_thetaz)
and the stress is tau = (gdot^(n-1) + Bi / gdot) G where gdot > 0. The flow
minimises int Phi(gdot) dA with the potential Phi = gdot^(n+1)/(n+1) + Bi gdot,
whose dissipation density is gdot Phi'(gdot) = gdot^(n+1) + Bi gdot.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

_NEWTON_STEPS = 60


def potential(gammadot: ArrayLike, n: float, Bi: float) -> np.ndarray:
    """Phi(gdot) = gdot^(n+1)/(n+1) + Bi gdot, the integrand the flow minimises."""
    g = np.asarray(gammadot, dtype=float)
    return g ** (n + 1) / (n + 1) + Bi * g


def dissipation(gammadot: ArrayLike, n: float, Bi: float) -> np.ndarray:
    """Dissipation density tau gdot = gdot^(n+1) + Bi gdot."""
    g = np.asarray(gammadot, dtype=float)
    return g ** (n + 1) + Bi * g


def stress_invariant(gammadot: ArrayLike, n: float, Bi: float) -> np.ndarray:
    """tau = gdot^n + Bi in yielded fluid (A4); meaningless in plugs (tau <= Bi there)."""
    return np.asarray(gammadot, dtype=float) ** n + Bi


def stress(G: ArrayLike, n: float, Bi: float, axis: int = 0) -> np.ndarray:
    """Herschel-Bulkley stress (A4), tau_ij = (gdot^(n-1) + Bi/gdot) gdot_ij, for gdot > 0.

    ``G`` holds the strain-rate components along ``axis``; points with gdot = 0
    (plugs, where the stress is indeterminate) get tau = 0.
    """
    G = np.asarray(G, dtype=float)
    g = np.sqrt(np.sum(G * G, axis=axis, keepdims=True))
    safe = np.where(g > 0, g, 1.0)
    return np.where(g > 0, (safe ** (n - 1) + Bi / safe) * G, 0.0)


def shrink(q_norm: ArrayLike, n: float, Bi: float, penalty: float) -> np.ndarray:
    """Magnitude s of argmin_gamma Phi(|gamma|) + (penalty/2) |gamma - q|^2.

    s = 0 where penalty |q| <= Bi; otherwise s^n + penalty s = penalty |q| - Bi,
    in closed form for n = 1 and by monotone Newton iteration otherwise (in s
    for n > 1, in t = s^n for n < 1, so that the function is convex and the
    iteration started from an upper bound decreases to the root).
    """
    q_norm = np.asarray(q_norm, dtype=float)
    c = penalty * q_norm - Bi
    s = np.zeros_like(q_norm)
    active = c > 0
    c = c[active]
    if n == 1.0:
        s[active] = c / (1.0 + penalty)
        return s
    if n > 1.0:
        x = np.minimum(c / penalty, c ** (1.0 / n))
        for _ in range(_NEWTON_STEPS):
            step = (x**n + penalty * x - c) / (n * x ** (n - 1) + penalty)
            x = x - step
            if np.all(np.abs(step) <= 1e-15 * x):
                break
        s[active] = x
    else:
        m = 1.0 / n
        t = np.minimum(c, (c / penalty) ** n)
        for _ in range(_NEWTON_STEPS):
            step = (t + penalty * t**m - c) / (1.0 + penalty * m * t ** (m - 1))
            t = t - step
            if np.all(np.abs(step) <= 1e-15 * t):
                break
        s[active] = t**m
    return s


def project(q: ArrayLike, n: float, Bi: float, penalty: float, axis: int = 0) -> np.ndarray:
    """The ALG2 strain-rate update: argmin_gamma Phi(|gamma|) + (penalty/2)|gamma - q|^2.

    ``q`` holds the components along ``axis`` (vectorised over the rest).
    Returns gamma = s q/|q| with s from :func:`shrink`; gamma = 0 exactly where
    penalty |q| <= Bi (rigid plug).
    """
    q = np.asarray(q, dtype=float)
    q_norm = np.sqrt(np.sum(q * q, axis=axis, keepdims=True))
    s = shrink(q_norm, n, Bi, penalty)
    return np.where(s > 0, s / np.where(q_norm > 0, q_norm, 1.0), 0.0) * q


__all__ = ["dissipation", "potential", "project", "shrink", "stress", "stress_invariant"]
