"""F_z in the window to second order in delta (vpswim.cylinder.window_axial), against the
conic program on a fixed grid and against the large-Bi limit of the linear response (A16)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vpswim.cylinder import conic
from vpswim.cylinder.conic_discrete import build
from vpswim.cylinder.conic_program import solve_program
from vpswim.cylinder.window_axial import (
    axial_force,
    log_slope,
    response_exponent,
    second_order_term,
)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_second_order_term_holds_on_a_grid(n: float) -> None:
    """The discrete program is homogeneous like (A6), so on one grid F_z(delta) minus the
    grid's axial F_z at wall speed cos(delta) is the delta^2 term built from that grid's
    own L and a. The term is 1e-5 to 1e-4 of |F_z| here; solved to a duality gap of 1e-13,
    the forces leave it 0.1-0.5 % off at delta = 1e-3 (falling as delta^2 at n = 1, at the
    interior point's accuracy for n = 1/2, 2, over delta = 5e-4 ... 2e-3), inside 2 %. The
    term without a is 67 % off or more; with (n - 1) of the other sign, 66 % or more at n != 1."""
    Bi, delta = 10.0, 1e-3
    r = conic.radii(32, 3.0, math.log1p(conic.wall_layer(n, Bi)) / conic.WALL_FRACTION)
    disc = build(r, np.linspace(0.0, math.pi, 33), conic.QUADRATURE)

    def force(U: tuple[float, float], bingham: float) -> np.ndarray:
        return solve_program(disc, n, bingham, U, 1e-9, 1e-13, True).F

    tilt = math.sin(delta)
    L = force((tilt, 1.0), Bi)[0] / tilt
    a = log_slope(lambda bingham: force((tilt, 1.0), bingham)[0], Bi)
    change = force((tilt, math.cos(delta)), Bi)[1] - force((0.0, math.cos(delta)), Bi)[1]
    assert change > 0.0  # the tilt lowers |F_z|
    assert change == pytest.approx(second_order_term(n, L, a, delta), rel=0.02)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_response_exponent_tends_to_the_plastic_one(n: float) -> None:
    """L ~ -alpha_n pi Bi^((n+3)/(n+1)) as Bi -> oo (A16): a rises to (n+3)/(n+1), its
    deficit falling as the sheath's relative thickness Bi^(-1/(n+1))."""
    limit = (n + 3.0) / (n + 1.0)
    deficit = [limit - response_exponent(n, Bi)[1] for Bi in (1e4, 1e5)]
    assert all(d > 0.0 for d in deficit)
    assert deficit[0] / deficit[1] == pytest.approx(10.0 ** (1.0 / (n + 1.0)), rel=0.1)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_axial_force_reduces_to_the_exact_axial_drag(n: float) -> None:
    """At delta = 0 the second-order F_z is (A8) itself, and its delta^2 term is
    -F_x delta times ((n - 1) - n a) / 2 with F_x = L delta."""
    from vpswim.cylinder.axial import axial_solution

    Bi = 100.0
    Fz, term = axial_force(n, Bi, 0.0)
    assert term == 0.0 and Fz == axial_solution(n, Bi).Fz
    delta = 1e-4
    L, a = response_exponent(n, Bi)
    _, term = axial_force(n, Bi, delta)
    assert term == pytest.approx(0.5 * (L * delta) * delta * ((n - 1.0) - n * a), rel=1e-7)
