"""The deep reorientation window by its own equation: Fx = delta L(n, Bi) (App. A.2).

Deep in the window (s = alpha_n Bi^(2/(n+1)) delta << 1) the transverse force is
a tiny share of |F| and an optimisation of the whole flow resolves it poorly: the
interior-point iterate's Fx drifts by ~1 % at duality gaps of 1e-13. There the
in-plane flow is the linear response of the exact axial flow (A7)-(A8)
(:func:`vpswim.cylinder.axial.linear_response`, a 1D Ritz problem), so

    Fx = delta L(n, Bi) + O(delta^3),   Fz = -2 pi r_p Bi + O(delta^2).

The O(delta^2) relative corrections are measured, not assumed: one full solve at
the overlap angle delta_c (:func:`overlap_angle`) gives the relative departures
e_x = |Fx(delta_c) / (delta_c L) - 1| and e_z = |Fz(delta_c) / Fz(0) - 1|,
each plus the full solve's own error estimate, and below delta_c the error bars
are e |F| (delta / delta_c)^2: they bound the correction wherever it is quadratic,
which ``benchmarks/linear_window.py`` checks against full solves it was not
fitted on.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from functools import cache

import numpy as np

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder.axial import axial_solution, linear_response
from vpswim.cylinder.solution import CylinderSolution
from vpswim.cylinder.yield_surface import THETA_TABLE

#: The overlap's window coordinate: the full solve is accurate there (sigma ~ s^2 / 4 is
#: not tiny) and the linear response is within ~1 % (benchmarks/linear_window.py).
S_OVERLAP = 0.1
#: The largest overlap angle: below it the geometric O(delta^2) terms (sin delta vs
#: delta) stay below 1e-4 where S_OVERLAP / (alpha_n Bi^(2/(n+1))) is larger (small Bi).
DELTA_OVERLAP = 0.02
#: Ritz degree of the production response; half of it gives its error estimate.
DEGREE = 32


def overlap_angle(n: float, Bi: float) -> float:
    """delta_c = min(S_OVERLAP / (alpha_n Bi^(2/(n+1))), DELTA_OVERLAP): the linear
    response serves 0 <= delta < delta_c, the full solve at delta_c measures its error."""
    return min(S_OVERLAP / float(window_coordinate(1.0, n, Bi)), DELTA_OVERLAP)


@cache
def _response(n: float, Bi: float) -> tuple[float, float, Callable, Callable, float]:
    """(L, its Ritz error estimate, f, f', r_p) at (n, Bi), computed once per process."""
    fine, half = linear_response(n, Bi, DEGREE), linear_response(n, Bi, DEGREE // 2)
    return fine.L, abs(fine.L - half.L), fine.f, fine.df, fine.r_p


def solve(n: float, Bi: float, delta: float, overlap: CylinderSolution) -> CylinderSolution:
    """Flow and drag at 0 <= delta < delta_c from the linear response (App. A.2); at
    delta = 0 it is the exact axial solution (A7)-(A8), with zero error bars.

    Parameters
    ----------
    n, Bi, delta
        Power-law index, Bingham number (2.6) and motion angle, delta < overlap.delta.
    overlap
        A full solve at delta_c = ``overlap_angle(n, Bi)`` (its converged flag and
        error estimates carry over).

    Returns
    -------
    CylinderSolution
        Fx = delta L, Fz = -2 pi r_p Bi, D = -(Fx sin delta + Fz cos delta) (so
        ``energy_gap`` is 0 by construction), the fields u = delta f cos(theta)/r,
        v = -delta f' sin(theta) and the axial w, gammadot, tau of (A8) on
        1 <= r <= R (the overlap's outer radius), r_yield = r_p, and Fx_error, Fz_error
        as in the module docstring.
    """
    t0 = time.perf_counter()
    L, L_error, f, df, r_p = _response(n, Bi)
    axial = axial_solution(n, Bi)
    d_c = overlap.delta
    e_x = abs(overlap.Fx / (d_c * L) - 1.0) + _relative(overlap.Fx_error, overlap.Fx)
    e_z = abs(overlap.Fz / axial.Fz - 1.0) + _relative(overlap.Fz_error, overlap.Fz)
    q = (delta / d_c) ** 2
    Fx, Fz = delta * L, axial.Fz
    R = float(overlap.grid.get("R", r_p))
    r = np.linspace(1.0, R, 97)
    theta = THETA_TABLE
    inside = r[:, None] < r_p
    u = delta * (f(r) / r)[:, None] * np.cos(theta)
    v = -delta * df(r)[:, None] * np.sin(theta)
    w = np.broadcast_to(axial.w(r)[:, None], u.shape).copy()
    gammadot = np.where(inside, axial.gammadot(r)[:, None], 0.0) * np.ones_like(theta)
    tau = axial.tau(r)[:, None] * np.ones_like(theta)
    return CylinderSolution(
        n=n, Bi=Bi, delta=delta, Fx=Fx, Fz=Fz,
        D=-(Fx * math.sin(delta) + Fz * math.cos(delta)), energy_gap=0.0, residual=0.0,
        iterations=0, seconds=time.perf_counter() - t0, converged=overlap.converged,
        reason=f"linear response (App. A.2), overlap at delta_c = {d_c:.3e}: {overlap.reason}",
        method=overlap.method, r=r, theta=theta, u=u, v=v, w=w, gammadot=gammadot, tau=tau,
        r_yield=np.full(THETA_TABLE.size, r_p),
        grid={"linear_response": True, "R": R, "degree": DEGREE, "L": L,
              "delta_overlap": d_c, "overlap_Fx": overlap.Fx, "overlap_Fz": overlap.Fz,
              "overlap_Fx_error": overlap.Fx_error, "overlap_Fz_error": overlap.Fz_error,
              "e_x": e_x, "e_z": e_z},
        Fx_error=abs(Fx) * e_x * q + delta * L_error,
        Fz_error=abs(Fz) * e_z * q,
    )


def _relative(error: float, value: float) -> float:
    """|error / value|, or 0 where the method gives no estimate (NaN)."""
    return abs(error / value) if math.isfinite(error) and value != 0.0 else 0.0


__all__ = ["DEGREE", "DELTA_OVERLAP", "S_OVERLAP", "overlap_angle", "solve"]
