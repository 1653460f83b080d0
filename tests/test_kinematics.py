"""Kinematics (2.13)-(2.18): identities, quadrants, arclength, the graded rule."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import ellipe

from vpswim.kinematics import (
    arclength,
    axial_and_normal_speed,
    body_velocity,
    local_bingham,
    motion_angle,
    period_integral,
    quarter_period_rule,
    segment_speed,
    slope_angle,
)
from vpswim.waveforms import make_waveform

PHI = np.linspace(-1.3, 1.3, 53)
W_VALUES = [-2.0, -0.4, 0.0, 0.3, 0.999, 1.0, 1.6]


@pytest.mark.parametrize("W_s", W_VALUES)
def test_2_16_against_2_17_and_2_18(W_s):
    Q = 1.21
    V = segment_speed(PHI, Q, W_s)
    delta = motion_angle(PHI, Q, W_s)
    # (2.17) as printed
    np.testing.assert_allclose(
        V, np.sqrt((W_s - 1) ** 2 + 2 * Q * (W_s - 1) * np.cos(PHI) + Q**2), rtol=1e-13
    )
    # (2.16) as printed
    np.testing.assert_allclose(V * np.cos(delta), Q - (1 - W_s) * np.cos(PHI), atol=1e-13)
    np.testing.assert_allclose(V * np.sin(delta), (1 - W_s) * np.sin(PHI), atol=1e-13)
    # (2.18) as printed, where its denominator is not small
    den = (W_s - 1) * np.cos(PHI) + Q
    ok = np.abs(den) > 1e-3
    np.testing.assert_allclose(
        np.tan(delta[ok]), -(W_s - 1) * np.sin(PHI[ok]) / den[ok], rtol=1e-11, atol=1e-13
    )


@pytest.mark.parametrize("W_s", W_VALUES)
def test_lab_velocity_2_15_projects_onto_the_body_frame(W_s):
    Q = 1.05
    U, W = body_velocity(PHI, Q, W_s)
    along, normal = axial_and_normal_speed(PHI, Q, W_s)
    # tangent (sin Phi, cos Phi) and in-plane normal x = (cos Phi, -sin Phi) in (X, Z)
    np.testing.assert_allclose(U * np.sin(PHI) + W * np.cos(PHI), along, atol=1e-14)
    np.testing.assert_allclose(U * np.cos(PHI) - W * np.sin(PHI), normal, atol=1e-14)
    np.testing.assert_allclose(np.hypot(U, W), segment_speed(PHI, Q, W_s), rtol=1e-13)


def test_motion_angle_quadrants():
    Q, Phi = 1.1, 0.3
    assert 0 < motion_angle(Phi, Q, 0.2) < np.pi / 2  # forward drift, moving with +x
    assert -np.pi / 2 < motion_angle(Phi, Q, 1.5) < 0  # W_s > 1: transverse motion reverses
    assert np.pi / 2 < motion_angle(Phi, Q, -3.0) < np.pi  # moving backwards along itself
    assert motion_angle(0.0, Q, 0.2) == 0.0


def test_axial_speed_free_of_cancellation_at_small_amplitude():
    # Near an extremum with a = 1e-4: Q - 1 + W_s ~ 1e-8 and Phi ~ 1e-8.
    Q, W_s, Phi = 1.0 + 1e-8, -0.99e-8, 1e-8
    along, _ = axial_and_normal_speed(Phi, Q, W_s)
    exact = (1e-8 - 0.99e-8) + (1 + 0.99e-8) * 2 * np.sin(Phi / 2) ** 2
    assert along == pytest.approx(exact, rel=1e-6)


def test_quarter_period_rule_is_exact_for_polynomials_and_graded():
    zeta, w = quarter_period_rule()
    assert w.sum() == pytest.approx(0.25, rel=1e-14)
    for k in (1, 5, 19):
        assert np.dot(w, zeta**k) == pytest.approx(0.25 ** (k + 1) / (k + 1), rel=1e-13)
    # log-singular integrand at the extremum: int_0^{1/4} log(1/4 - zeta) = (log(1/4) - 1) / 4
    assert np.dot(w, np.log(0.25 - zeta)) == pytest.approx((np.log(0.25) - 1) / 4, rel=1e-9)
    assert (0.25 - zeta).min() < 1e-11
    assert period_integral(np.ones((3, zeta.size)), w) == pytest.approx([1.0, 1.0, 1.0])


@pytest.mark.parametrize("a", [1e-3, 0.05, 0.12, 0.3, 0.8])
def test_arclength_of_the_sinusoid_is_an_elliptic_integral(a):
    # Q = int sqrt(1 + 4 pi^2 a^2 cos^2 2 pi zeta) = (2/pi) E(m = -4 pi^2 a^2)
    assert arclength(make_waveform("sine", a)) == pytest.approx(
        2 / np.pi * ellipe(-((2 * np.pi * a) ** 2)), rel=1e-14
    )


@pytest.mark.parametrize(
    "name, params", [("sawtooth", {}), ("square", {"sharpness": 6.0}), ("square", {})]
)
def test_arclength_of_sharper_waveforms(name, params):
    w = make_waveform(name, 0.2, **params)
    exact = 4 * quad(lambda z: np.hypot(1.0, w.dX(z)), 0, 0.25, epsabs=1e-14, limit=400)[0]
    assert arclength(w) == pytest.approx(exact, rel=1e-12)


def test_slope_and_local_bingham():
    w = make_waveform("sine", 0.1)
    assert slope_angle(w, 0.0) == pytest.approx(np.arctan(0.2 * np.pi))
    np.testing.assert_allclose(local_bingham(2.0, np.array([0.5, 2.0]), 0.5), [2 * 2**0.5, 2**0.5])
    assert local_bingham(1.0, 0.0, 1.0) == np.inf
