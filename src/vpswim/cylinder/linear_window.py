"""The deep reorientation window by its own equation: Fx = delta L(n, Bi) (App. A.2).

Deep in the window (s = alpha_n Bi^(2/(n+1)) delta << 1) the transverse force is
a tiny share of |F| and an optimisation of the whole flow resolves it poorly: the
interior-point iterate's Fx drifts by ~1 % at duality gaps of 1e-13. There the
in-plane flow is the linear response of the exact axial flow (A7)-(A8)
(:func:`vpswim.cylinder.axial.linear_response`, a 1D Ritz problem), so

    Fx = delta L(n, Bi) + O(delta^3),
    Fz = F_z0(cos delta) + L ((n - 1) - n a) sin^2(delta) / 2 + O(delta^4),

the second from the homogeneity of (A6) (:mod:`vpswim.cylinder.window_axial`,
a = d ln|L| / d ln Bi). The remainders are measured, not assumed: one full solve at
the overlap angle delta_c gives the relative departures
e_x = |Fx(delta_c) / (delta_c L) - 1| and e_z = |Fz(delta_c) / Fz_2(delta_c) - 1|
(Fz_2 the second-order value), each plus the full solve's own error estimate, and
below delta_c the error bars are e |F| (delta / delta_c)^2, plus the Ritz error of L and
of the delta^2 term (the solve at half the degree). Fz is even in U_x, so its remainder
would be O(delta^4) where the expansion holds; but at n = 2 and small Bi the converged
full solve's delta^2 term departs from the second-order one by 12 % at s = 0.006
(``benchmarks/error_bars.py``, deep window), so the bar allows a delta^2 departure.
``benchmarks/linear_window.py`` checks both bars against full solves they were not
fitted on. delta_c is chosen per (n, Bi) from the solution: the candidate angle at
s = S_CANDIDATE, where the full solve there cannot tell the linear response from its own
value (:func:`accepts`; between the two angles the full solve's F_x is off by 1-3 % at
n = 2 and at large Bi, where delta L is closer to finer references:
``benchmarks/overlap_rule.py``), else the angle at s = S_OVERLAP (at Bi ~ 1 the response
has departed by 5 % at s = 0.26); :func:`overlap_angle` gives both.
"""

from __future__ import annotations

import math
import time
from functools import cache

import numpy as np

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder.axial import LinearResponse, axial_solution, linear_response
from vpswim.cylinder.solution import CylinderSolution
from vpswim.cylinder.window_axial import (
    exponent,
    leading_force,
    response_exponent,
    second_order_term,
)
from vpswim.cylinder.yield_surface import THETA_TABLE

#: The overlap's window coordinate: the full solve is accurate there (sigma ~ s^2 / 4 is
#: not tiny) and the linear response is within ~1 % (benchmarks/linear_window.py).
S_OVERLAP = 0.1
#: The candidate overlap's window coordinate: a row's full solve there is its overlap
#: where the solve cannot tell the linear response from its own value (:func:`accepts`),
#: else the one at S_OVERLAP is (benchmarks/overlap_rule.py).
S_CANDIDATE = 0.3
#: The largest overlap angle: below it the geometric O(delta^2) terms (sin delta vs
#: delta) stay below 1e-4 where S_OVERLAP / (alpha_n Bi^(2/(n+1))) is larger (small Bi).
DELTA_OVERLAP = 0.02
#: Ritz degree of the production response; half of it gives its error estimate.
DEGREE = 32


def overlap_angle(n: float, Bi: float, s: float = S_OVERLAP) -> float:
    """min(s / (alpha_n Bi^(2/(n+1))), DELTA_OVERLAP): at ``s`` = S_OVERLAP the overlap
    angle delta_c, at S_CANDIDATE the candidate one (:func:`accepts`). The linear
    response serves 0 <= delta < delta_c, the full solve at delta_c measures its error."""
    return min(s / float(window_coordinate(1.0, n, Bi)), DELTA_OVERLAP)


def departures(n: float, Bi: float, sol: CylinderSolution) -> tuple[float, float]:
    """|Fx / (delta L) - 1| and |Fz / Fz_2 - 1| of a full solve (Fz_2 the second-order
    value): the linear response's departures, as that solve sees them."""
    L = _response(n, Bi)[0].L
    return (abs(sol.Fx / (sol.delta * L) - 1.0),
            abs(sol.Fz / axial_force(n, Bi, sol.delta)[0] - 1.0))


def accepts(n: float, Bi: float, sol: CylinderSolution) -> bool:
    """Whether a converged full solve at the candidate angle may be the overlap: both of its
    :func:`departures` lie within its own relative error estimates, so it cannot tell the
    linear response from its own value there."""
    d_x, d_z = departures(n, Bi, sol)
    return bool(sol.converged and d_x <= _relative(sol.Fx_error, sol.Fx)
                and d_z <= _relative(sol.Fz_error, sol.Fz))


@cache
def _response(n: float, Bi: float) -> tuple[LinearResponse, float, tuple[float, float]]:
    """(the response at DEGREE, its a = d ln|L| / d ln Bi, (L, a) at DEGREE // 2) at
    (n, Bi), computed once per process."""
    fine = linear_response(n, Bi, DEGREE)
    return fine, exponent(n, Bi, DEGREE), response_exponent(n, Bi, DEGREE // 2)


def axial_force(n: float, Bi: float, delta: float) -> tuple[float, float]:
    """(Fz to second order in delta, its Ritz error): the module doc's Fz, with the
    delta^2 term at DEGREE and its change from DEGREE // 2 as the error."""
    fine, a, half = _response(n, Bi)
    term = second_order_term(n, fine.L, a, delta)
    return leading_force(n, Bi, delta) + term, abs(term - second_order_term(n, *half, delta))


def solve(n: float, Bi: float, delta: float, overlap: CylinderSolution) -> CylinderSolution:
    """Flow and drag below the row's overlap angle from the linear response (App. A.2); at
    delta = 0 it is the exact axial solution (A7)-(A8), with zero error bars.

    Parameters
    ----------
    n, Bi, delta
        Power-law index, Bingham number (2.6) and motion angle, delta < overlap.delta.
    overlap
        The row's overlap: a full solve at the candidate angle where :func:`accepts` takes
        it, else at delta_c = ``overlap_angle(n, Bi)`` (its converged flag and error
        estimates carry over; its angle is the module docstring's delta_c).

    Returns
    -------
    CylinderSolution
        Fx = delta L, Fz to second order (module doc), D = -(Fx sin delta + Fz cos delta) (so
        ``energy_gap`` is 0 by construction), the fields u = delta f cos(theta)/r,
        v = -delta f' sin(theta) and the axial w, gammadot, tau of (A8) on
        1 <= r <= R (the overlap's outer radius), r_yield = r_p, and Fx_error, Fz_error
        as in the module docstring.
    """
    t0 = time.perf_counter()
    response, _, (L_half, _) = _response(n, Bi)
    L, f, df, r_p = response.L, response.f, response.df, response.r_p
    axial = axial_solution(n, Bi)
    d_c = overlap.delta
    d_x, d_z = departures(n, Bi, overlap)
    e_x = d_x + _relative(overlap.Fx_error, overlap.Fx)
    e_z = d_z + _relative(overlap.Fz_error, overlap.Fz)
    q = (delta / d_c) ** 2
    Fx = delta * L
    Fz, Fz_ritz = axial_force(n, Bi, delta)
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
        Fx_error=abs(Fx) * e_x * q + delta * abs(L - L_half),
        Fz_error=abs(Fz) * e_z * q + Fz_ritz,
    )


def _relative(error: float, value: float) -> float:
    """|error / value|, or 0 where the method gives no estimate (NaN)."""
    return abs(error / value) if math.isfinite(error) and value != 0.0 else 0.0


__all__ = ["DEGREE", "DELTA_OVERLAP", "S_CANDIDATE", "S_OVERLAP", "accepts", "axial_force",
           "departures", "overlap_angle", "solve"]
