"""The axial drag in the reorientation window to second order in delta, by homogeneity (App. A.2).

The Herschel-Bulkley dissipation is homogeneous: scaling the wall velocity by lambda
scales the minimum of (A6) as J*(lambda U; Bi) = lambda^(n+1) J*(U; Bi lambda^(-n)),
and the forces F = -dJ*/dU as F(lambda U; Bi) = lambda^n F(U; Bi lambda^(-n)). Deep in
the window J* = J_0(U_z) - L(U_z) U_x^2 / 2 + O(U_x^4), with L = F_x / delta the linear
response (:func:`vpswim.cylinder.axial.linear_response`, negative). Homogeneity gives
L(U_z; Bi) = U_z^(n-1) L(1; Bi U_z^(-n)), so d L / d U_z = L ((n - 1) - n a) at U_z = 1,
a = d ln|L| / d ln Bi, and for U = (sin delta, cos delta)

    F_z = F_z0(cos delta) + L ((n - 1) - n a) sin^2(delta) / 2 + O(delta^4),

where F_z0(lambda) = lambda^n F_z0(1; Bi lambda^(-n)) is the exact axial drag (A8). The
delta^2 term is about -F_x delta, far below |F_z|, but a solve whose F_z does not carry
it is wrong by that much. The discrete programs of the conic solver are homogeneous in
the same way, so the identity holds on any grid with that grid's own L and a
(``tests/test_window_axial.py``). :mod:`vpswim.cylinder.linear_window` carries it below
the overlap angle; ``benchmarks/window_fz.py`` checks the table's F_z against it above.
:func:`grid_error` is a grid's own error in the axial drag, which
:func:`vpswim.cylinder.conic.axial_defect` takes out of the full solve's F_z.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from vpswim.cylinder.axial import axial_solution, linear_response
from vpswim.cylinder.conic_discrete import Discretisation
from vpswim.cylinder.conic_program import solve_program

#: Relative step in Bi of the central difference for a = d ln|L| / d ln Bi; its O(step^2)
#: truncation is far below the Ritz error of L.
LOG_STEP = 1e-3


def second_order_term(n: float, L: float, a: float, delta: float) -> float:
    """The delta^2 term of F_z, L ((n - 1) - n a) sin^2(delta) / 2 (module doc)."""
    return 0.5 * L * ((n - 1.0) - n * a) * math.sin(delta) ** 2


def log_slope(L: Callable[[float], float], Bi: float) -> float:
    """a = d ln|L| / d ln Bi at ``Bi``: the central difference of step LOG_STEP in ln Bi."""
    up, down = (L(Bi * math.exp(s * LOG_STEP)) for s in (1.0, -1.0))
    return math.log(up / down) / (2.0 * LOG_STEP)


def exponent(n: float, Bi: float, degree: int = 32) -> float:
    """a = d ln|L| / d ln Bi (:func:`log_slope`) of the Ritz solve of that ``degree``."""
    return log_slope(lambda b: linear_response(n, b, degree).L, Bi)


def response_exponent(n: float, Bi: float, degree: int = 32) -> tuple[float, float]:
    """(L, a): the linear response L(n, Bi) and its :func:`exponent`, both from the Ritz
    solve of that ``degree``."""
    return linear_response(n, Bi, degree).L, exponent(n, Bi, degree)


def leading_force(n: float, Bi: float, delta: float) -> float:
    """F_z0(cos delta) = cos^n(delta) F_z0(1; Bi cos^(-n)(delta)): the exact axial drag (A8)
    at wall speed cos(delta), by homogeneity (module doc)."""
    c = math.cos(delta)
    return c**n * axial_solution(n, Bi * c ** (-n)).Fz


def grid_error(disc: Discretisation, n: float, Bi: float, delta: float, tol: float) -> float:
    """A grid's error in the axial drag at wall speed cos(delta): the w-only program on
    ``disc`` (restricted to the axial motion, :func:`~vpswim.cylinder.conic_discrete.restrict`)
    at U = (0, cos delta), less the exact (A8) there (:func:`leading_force`)."""
    return (solve_program(disc, n, Bi, (0.0, math.cos(delta)), tol).F[1]
            - leading_force(n, Bi, delta))


def axial_force(n: float, Bi: float, delta: float) -> tuple[float, float]:
    """(F_z, its delta^2 term) at angle ``delta`` deep in the window (module doc).

    The error is O(delta^4): relative to the delta^2 term, O(s^2) in the window
    coordinate s = alpha_n Bi^(2/(n+1)) delta of (2.10).
    """
    term = second_order_term(n, *response_exponent(n, Bi), delta)
    return leading_force(n, Bi, delta) + term, term
