"""The ALG2 cylinder solver against exact solutions, identities and limits (§2.1, App. A)."""

import math

import numpy as np
import pytest

from vpswim.asymptotics import FX_PLASTIC, alpha_n
from vpswim.cylinder import alg2, solve_cylinder
from vpswim.cylinder.axial import axial_solution, transverse_linear_response
from vpswim.cylinder.yield_surface import THETA_TABLE


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("Bi", [0.5, 5.0, 50.0])
def test_axial_motion_matches_exact_solution(n, Bi):
    """(A7)-(A8): drag, dissipation, velocity profile and yield radius for delta = 0."""
    exact = axial_solution(n, Bi)
    sol = alg2.solve(n, Bi, 0.0, resolution=64, tol=1e-6)
    assert sol.converged
    assert sol.Fx == 0.0
    assert sol.Fz == pytest.approx(exact.Fz, rel=1e-4)
    assert sol.D == pytest.approx(exact.D, rel=1e-4)
    every = slice(None, None, max(1, len(sol.r) // 25))
    # w ~ (r_p - r)^(1 + 1/n) is least smooth for n = 2: 2e-4 there
    np.testing.assert_allclose(sol.w[every, 0], exact.w(sol.r[every]), atol=2e-4 if n > 1 else 1e-4)
    np.testing.assert_allclose(sol.w, sol.w[:, :1] * np.ones_like(sol.w), atol=1e-12)
    i = np.searchsorted(sol.r, exact.r_p)
    np.testing.assert_allclose(sol.r_yield, exact.r_p, atol=sol.r[i] - sol.r[i - 1])
    assert sol.r_yield.shape == THETA_TABLE.shape


def test_power_law_limit_of_axial_drag():
    """(2.8): for n < 1 the drag at Bi -> 0 tends to -2 pi (1/n - 1)^n."""
    n = 0.5
    limit = -2.0 * math.pi * (1.0 / n - 1.0) ** n
    gaps = []
    for Bi in (1e-1, 1e-3):
        sol = alg2.solve(n, Bi, 0.0, resolution="coarse")
        assert sol.Fz == pytest.approx(axial_solution(n, Bi).Fz, rel=1e-4)
        gaps.append(abs(sol.Fz / limit - 1.0))
    assert gaps[1] < 0.1 * gaps[0]
    assert gaps[1] < 0.01


def test_energy_identity_and_plug_at_rest():
    """D = -F.U (virtual power with the discrete lifting); the outer plug is at rest."""
    delta = 0.7
    sol = alg2.solve(1.0, 2.0, delta, resolution="coarse", tol=1e-5)
    assert sol.converged, sol.reason
    power = sol.Fx * math.sin(delta) + sol.Fz * math.cos(delta)
    assert sol.D == pytest.approx(-power, rel=1e-5)
    assert sol.Fx < 0 and sol.Fz < 0
    outside = sol.r[:, None] > np.nanmax(sol.r_yield) + 0.5
    speed = np.sqrt(sol.u**2 + sol.v**2 + sol.w**2)
    assert np.max(speed[np.broadcast_to(outside, speed.shape)]) < 1e-3
    assert np.all(sol.gammadot[np.broadcast_to(outside, speed.shape)] == 0.0)


def test_symmetries_through_dispatcher():
    """Fx(-delta) = -Fx(delta), Fz(pi - delta) = -Fz(delta) and mirrored fields."""
    delta = 0.6
    base, mirrored, reversed_ = (solve_cylinder(1.0, 1.0, d, method="alg2", resolution="coarse")
                                 for d in (delta, -delta, math.pi - delta))
    assert base.method == "alg2"
    assert mirrored.Fx == -base.Fx and mirrored.Fz == base.Fz
    # pi - delta reduces to delta up to rounding
    assert reversed_.Fx == pytest.approx(base.Fx, rel=1e-8)
    assert reversed_.Fz == pytest.approx(-base.Fz, rel=1e-8)
    np.testing.assert_array_equal(mirrored.gammadot, base.gammadot[:, ::-1])
    np.testing.assert_array_equal(mirrored.u, base.u[:, ::-1])


def test_transverse_motion_has_no_axial_force():
    sol = alg2.solve(1.0, 3.0, math.pi / 2, resolution="coarse")
    assert abs(sol.Fz) < 1e-6 * abs(sol.Fx)
    # x -> -x maps the flow onto minus itself: u odd and v even about theta = pi/2
    np.testing.assert_allclose(sol.u, -sol.u[:, ::-1], atol=1e-3)
    np.testing.assert_allclose(sol.v, sol.v[:, ::-1], atol=1e-3)
    np.testing.assert_allclose(sol.w, 0.0, atol=1e-12)


@pytest.mark.slow
def test_second_order_grid_convergence():
    """Observed order of (Fx, Fz) on an oblique case, grids refined in r and theta at fixed R."""
    sols = [alg2.solve(1.0, 2.0, math.pi / 4, resolution=N, tol=1e-5, R=14.0) for N in (8, 16, 32)]
    assert all(s.grid["R"] == 14.0 for s in sols)  # no growth: the same domain
    for F in ([s.Fx for s in sols], [s.Fz for s in sols]):
        order = math.log2(abs(F[0] - F[1]) / abs(F[1] - F[2]))
        assert order > 1.8


@pytest.mark.slow
def test_large_bingham_tends_to_plastic_limit():
    """|Fx|/Bi at delta = pi/2 decreases towards 4 (pi + 2 sqrt 2) (Randolph & Houlsby)."""
    ratios, warm = [], None
    for Bi in (10.0, 100.0, 1000.0):
        warm = alg2.solve(1.0, Bi, math.pi / 2, resolution="coarse", warm_start=warm)
        assert warm.converged, warm.reason
        ratios.append(-warm.Fx / Bi)
    assert ratios[0] > ratios[1] > ratios[2] > FX_PLASTIC  # the plastic drag is a lower bound
    assert ratios[2] < 1.03 * FX_PLASTIC


@pytest.mark.parametrize("Bi", [10.0, 100.0])
def test_window_matches_linear_response(Bi):
    """n = 1, delta -> 0: the 2D solver against the 1D Stokes problem of axial.py."""
    delta = 1e-5
    sol = alg2.solve(1.0, Bi, delta, resolution="coarse")
    assert sol.Fx / delta == pytest.approx(transverse_linear_response(1.0, Bi), rel=2e-3)
    assert sol.Fz == pytest.approx(axial_solution(1.0, Bi).Fz, rel=1e-4)


@pytest.mark.parametrize("n", [1.0, 2.0])
def test_window_force_approaches_2_9(n):
    """(2.9a): Fx/delta -> -alpha_n pi Bi^((n+3)/(n+1)) from above in magnitude as Bi grows."""
    delta = 1e-5
    ratios = []
    for Bi in (10.0, 100.0):
        sol = alg2.solve(n, Bi, delta, resolution="coarse")
        ratios.append(sol.Fx / delta / (-alpha_n(n) * math.pi * Bi ** ((n + 3) / (n + 1))))
    assert ratios[0] > ratios[1] > 1.0
    assert ratios[1] - 1.0 < 0.7 * (ratios[0] - 1.0)


@pytest.mark.slow
def test_forces_do_not_move_when_R_grows():
    """Near the window (delta Bi = 5) the outer zone yields weakly; R = 4 suffices."""
    small, large = (alg2.solve(1.0, 100.0, 0.05, resolution="coarse", R=R) for R in (4.0, 7.0))
    assert np.nanmax(small.r_yield) < 4.0
    assert small.Fx == pytest.approx(large.Fx, rel=3e-4)
    assert small.Fz == pytest.approx(large.Fz, rel=3e-4)
