"""The exact axial solution (A7)-(A8) and the n = 1 linear tilt response."""

import math

import numpy as np
import pytest

from vpswim.asymptotics import alpha_n, axial_plug_radius_thin_gap, powerlaw_axial_force
from vpswim.cylinder.axial import (
    axial_solution,
    linear_response,
    plug_radius,
    transverse_linear_response,
)


@pytest.mark.parametrize("Bi", [1e-3, 0.1, 1.0, 30.0, 1e3])
def test_bingham_plug_radius_closed_form(Bi):
    # n = 1: int_1^rp (rp - r) Bi / r dr = Bi (rp ln rp - rp + 1) = 1
    r_p = plug_radius(1.0, Bi)
    assert Bi * (r_p * math.log(r_p) - r_p + 1.0) == pytest.approx(1.0, rel=1e-12)


def test_bingham_unit_bingham_number_gives_e():
    assert plug_radius(1.0, 1.0) == pytest.approx(math.e, rel=1e-13)


def test_bingham_velocity_profile_closed_form():
    sol = axial_solution(1.0, 2.0)
    r = np.linspace(1.0, sol.r_p, 7)
    exact = 1.0 - sol.Bi * (sol.r_p * np.log(r) - (r - 1.0))
    np.testing.assert_allclose(sol.w(r), exact, atol=1e-12)
    assert sol.w(np.array([sol.r_p + 1.0]))[0] == 0.0


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("Bi", [1e-2, 1.0, 100.0])
def test_energy_identity_and_stress(n, Bi):
    sol = axial_solution(n, Bi)
    assert sol.D == pytest.approx(-sol.Fz, rel=1e-9)
    # (A7): |tau_rz| = gdot^n + Bi = r_p Bi / r in the yielded annulus
    r = np.linspace(1.0, sol.r_p, 9)[:-1]
    np.testing.assert_allclose(sol.gammadot(r) ** n + Bi, sol.tau(r), rtol=1e-12)
    assert sol.w(np.array([1.0]))[0] == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_thin_gap_limit_A9(n):
    errors = [abs(plug_radius(n, Bi) - axial_plug_radius_thin_gap(n, Bi)) / (plug_radius(n, Bi) - 1)
              for Bi in (1e2, 1e4, 1e6)]
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.01


def test_power_law_limit_2_8():
    n = 0.5
    gaps = [abs(axial_solution(n, Bi).Fz / powerlaw_axial_force(n) - 1)
            for Bi in (1e-2, 1e-4, 1e-6)]
    assert gaps[0] > gaps[1] > gaps[2]
    assert gaps[2] < 1e-4


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_linear_response_converged_in_degree(n):
    """The Ritz space (1 - x)^(2+1/n) x polynomials carries the sheath's endpoint
    behaviour: spectral convergence at every n."""
    for Bi in (0.1, 10.0, 1000.0):
        assert transverse_linear_response(n, Bi, 24) == pytest.approx(
            transverse_linear_response(n, Bi, 40), rel=1e-8)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_linear_response_tends_to_window_limit(n):
    """(2.9a)/(A16): Fx/delta -> -alpha_n pi Bi^((n+3)/(n+1)), from above, with the thin-gap
    expansion's first correction O(Bi^(-1/(n+1))) (r = 1 + Bi^(-1/(n+1)) xi, (A9))."""
    Bi = np.array([1e2, 1e3, 1e4, 1e5])
    limit = -alpha_n(n) * math.pi * Bi ** ((n + 3) / (n + 1))
    excess = np.array([transverse_linear_response(n, b) for b in Bi]) / limit - 1.0
    assert np.all(excess > 0) and np.all(np.diff(excess) < 0)
    slopes = np.diff(np.log(excess)) / np.diff(np.log(Bi))
    assert slopes[-1] == pytest.approx(-1.0 / (n + 1.0), abs=0.03)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_linear_response_fields_meet_the_wall_and_the_plug(n):
    """psi = delta f sin(theta): u = delta cos(theta), v = -delta sin(theta) at r = 1 (App. A.1),
    and the in-plane flow vanishes at the plug r_p."""
    lr = linear_response(n, 30.0)
    assert lr.f(np.array([1.0]))[0] == pytest.approx(1.0, abs=1e-9)
    assert lr.df(np.array([1.0]))[0] == pytest.approx(1.0, abs=1e-6)
    assert abs(lr.f(np.array([lr.r_p]))[0]) < 1e-12
    assert abs(lr.df(np.array([lr.r_p]))[0]) < 1e-12
