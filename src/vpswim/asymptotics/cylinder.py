"""Asymptotic limits of the cylinder drag (§2.1, App. A.2–A.3).

Conventions as in :mod:`vpswim.forcelaw`: a cylinder moving with velocity
(sin delta, 0, cos delta) feels the drag ``Fx x + Fz z`` with Fx, Fz <= 0 for
0 <= delta <= pi/2.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

#: Transverse plastic drag f_x(pi/2) = 4(pi + 2 sqrt 2) (Randolph & Houlsby 1984; §3.2).
FX_PLASTIC = 4.0 * (np.pi + 2.0 * np.sqrt(2.0))
#: Slope A of the linear fit f_z(|delta|) = A (pi/2 - |delta|) quoted in (3.7).
A_FZ = 4.4
#: Width of the reorientation window in alpha_n Bi^(2/(n+1)) delta (figure 8, (3.18)).
BETA_WINDOW = 5.0


def newtonian_forces(delta: ArrayLike, Bi: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Low-Bi Bingham limit (2.7): (Fx, Fz) ~ -2 pi / log(1/Bi) (2 sin delta, cos delta).

    Valid for n = 1 and Bi << 1.
    """
    delta = np.asarray(delta, dtype=float)
    scale = -2.0 * np.pi / np.log(1.0 / np.asarray(Bi, dtype=float))
    return scale * 2.0 * np.sin(delta), scale * np.cos(delta)


def powerlaw_axial_force(n: ArrayLike) -> np.ndarray:
    """Axial drag in a power-law fluid (2.8), magnitude 2 pi (1/n - 1)^n, for n < 1.

    Returned with the drag sign convention: Fz(0, n, Bi -> 0) = -2 pi (1/n - 1)^n.
    (The paper writes F_z(pi/2, n, 0); with delta measured from the axis the axial
    motion is delta = 0.)
    """
    n = np.asarray(n, dtype=float)
    return -2.0 * np.pi * (1.0 / n - 1.0) ** n


def alpha_n(n: ArrayLike) -> np.ndarray:
    """Window coefficient (2.10): (2n+1)^2 (3n+1) / [n^2 (n+1)^(3n+1)]^(1/(n+1))."""
    n = np.asarray(n, dtype=float)
    return (2 * n + 1) ** 2 * (3 * n + 1) / (n**2 * (n + 1) ** (3 * n + 1)) ** (1.0 / (n + 1))


def window_coordinate(delta: ArrayLike, n: ArrayLike, Bi: ArrayLike) -> np.ndarray:
    """The rescaled angle s = alpha_n Bi^(2/(n+1)) delta of figure 8 (A.2)."""
    n = np.asarray(n, dtype=float)
    return alpha_n(n) * np.asarray(Bi, dtype=float) ** (2.0 / (n + 1)) * np.asarray(delta, float)


def window_forces(delta: ArrayLike, n: ArrayLike, Bi: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Reorientation-window limit (2.9): Fx ~ -alpha_n pi Bi^((n+3)/(n+1)) delta, Fz ~ -2 pi Bi.

    Valid for Bi >> 1 and delta << Bi^(-2/(n+1)).
    """
    n = np.asarray(n, dtype=float)
    Bi = np.asarray(Bi, dtype=float)
    delta = np.asarray(delta, dtype=float)
    Fx = -alpha_n(n) * np.pi * Bi ** ((n + 3) / (n + 1)) * delta
    return Fx, np.broadcast_to(-2.0 * np.pi * Bi, np.broadcast(Fx, Bi).shape).copy()


def window_force_angle(delta: ArrayLike, n: ArrayLike, Bi: ArrayLike) -> np.ndarray:
    """Force direction in the window (A.2, figure 8): delta_f ~ atan(s/2).

    Here s = alpha_n Bi^(2/(n+1)) delta and delta_f = atan(Fx/Fz) is the force's angle
    to the axis, which falls to 0 as delta -> 0 (the text's "tan^-1(F_z/F_x)" below
    (2.6) would give pi/2 there; the ratio (2.9a)/(2.9b) fixes the convention).
    """
    return np.arctan(0.5 * window_coordinate(delta, n, Bi))


def plastic_forces(delta: ArrayLike, Bi: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Plastic limit (3.6)–(3.7) with the linear fit for f_z and f_x = FX_PLASTIC sin(delta)^(1/2).

    Only f_x(pi/2) and f_z = A (pi/2 - |delta|) are from the paper; the sin^(1/2) shape
    of f_x away from pi/2 is a crude interpolant (used for synthetic laws in tests and
    benchmarks, never for results).
    """
    delta = np.abs(np.asarray(delta, dtype=float))
    Bi = np.asarray(Bi, dtype=float)
    return -Bi * FX_PLASTIC * np.sqrt(np.sin(delta)), -Bi * A_FZ * (0.5 * np.pi - delta)


def axial_plug_radius_thin_gap(n: ArrayLike, Bi: ArrayLike) -> np.ndarray:
    """Yield radius for axial motion at Bi >> 1 (A9).

    r_p ~ 1 + xi_p Bi^(-1/(n+1)) with xi_p = (1 + 1/n)^(n/(n+1)).
    """
    n = np.asarray(n, dtype=float)
    xi_p = (1.0 + 1.0 / n) ** (n / (n + 1))
    return 1.0 + xi_p * np.asarray(Bi, dtype=float) ** (-1.0 / (n + 1))
