"""The exact axial solution (A7)-(A8) and the n = 1 linear tilt response."""

import math

import numpy as np
import pytest

from vpswim.asymptotics import alpha_n, axial_plug_radius_thin_gap, powerlaw_axial_force
from vpswim.cylinder.axial import axial_solution, plug_radius, transverse_linear_response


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


def test_linear_response_converged_in_degree():
    for Bi in (0.1, 10.0):
        assert transverse_linear_response(Bi, 24) == pytest.approx(
            transverse_linear_response(Bi, 40), rel=1e-6)


def test_linear_response_tends_to_window_limit():
    # (2.9a)/(A16): Fx/delta -> -alpha_1 pi Bi^2 as Bi -> oo, alpha_1 = 9
    ratios = [transverse_linear_response(Bi) / (-alpha_n(1.0) * math.pi * Bi**2)
              for Bi in (10.0, 100.0, 1e3, 1e4)]
    assert all(a > b > 1.0 for a, b in zip(ratios, ratios[1:], strict=False))
    assert ratios[-1] < 1.03
