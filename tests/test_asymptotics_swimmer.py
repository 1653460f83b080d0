"""Swimmer asymptotics (3.1)-(3.18), checked against closed forms and the full swimmer."""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import ellipe, ellipk, lambertw

from vpswim.asymptotics import (
    A_FZ,
    FX_PLASTIC,
    Q2,
    J_integral,
    burrowing_criterion,
    burrowing_deficit,
    burrowing_efficiency,
    burrowing_I,
    burrowing_power,
    burrowing_threshold,
    hancock_speed,
    low_amplitude_plastic_efficiency,
    low_amplitude_plastic_speed,
    newtonian_speed,
    plastic_power_low_amplitude,
    regime_hints,
    small_amplitude_W2,
    window_coordinate,
)
from vpswim.kinematics import arclength
from vpswim.swimmer import W_TOL, swim
from vpswim.waveforms import make_waveform, with_amplitude

SINE = make_waveform("sine", 0.1)


def plastic_law(delta, n, Bi):
    """The plastic limit (3.6)-(3.7): F = -Bi f(delta), f_x(pi/2) = 4(pi + 2 sqrt 2)."""
    Bi = np.asarray(Bi)
    return -Bi * FX_PLASTIC * np.sin(delta), -Bi * A_FZ * (0.5 * np.pi - np.asarray(delta))


def window_law(delta, n, Bi):
    """Synthetic high-Bi law: (2.9) in the window, saturating to FX_PLASTIC Bi outside it."""
    s = window_coordinate(delta, n, Bi)
    Bi = np.asarray(Bi)
    Fx = -Bi * np.pi * s / (1.0 + (np.pi * s / FX_PLASTIC) ** 4) ** 0.25
    return Fx, -2.0 * np.pi * Bi * np.cos(delta)


@pytest.mark.parametrize("a", [1e-3, 0.1, 0.5])
def test_hancock_closed_form_against_the_printed_integrals(a):
    k2 = (2 * np.pi * a) ** 2

    def num(z):
        return np.sqrt(1 + k2 * np.cos(2 * np.pi * z) ** 2)

    def den(z):
        return (1 + 2 * k2 * np.cos(2 * np.pi * z) ** 2) / num(z)

    W = 1 - quad(num, -0.5, 0.5, epsabs=1e-15)[0] / quad(den, -0.5, 0.5, epsabs=1e-15)[0]
    assert hancock_speed(a) == pytest.approx(W, rel=1e-12, abs=1e-15)
    assert newtonian_speed(make_waveform("sine", a)) == pytest.approx(W, rel=1e-12, abs=1e-15)


def test_small_amplitude_W2_and_Q2():
    assert small_amplitude_W2(SINE) == pytest.approx(2 * np.pi**2, rel=1e-13)
    assert Q2(SINE) == pytest.approx(np.pi**2, rel=1e-13)
    # general odd series: int X_1'^2 = sum (2 pi k b_k)^2 / 2, b normalised by sum b_j (-1)^(j-1)
    b = np.array([1.0, -0.1, 0.02])
    k = np.array([1, 3, 5])
    b1 = b / (b @ [1, -1, 1])
    w = make_waveform("fourier", 0.3, coefficients=list(b))
    assert small_amplitude_W2(w) == pytest.approx(np.sum((2 * np.pi * k * b1) ** 2) / 2, rel=1e-12)
    # (3.3) is the a -> 0 limit of (3.1); the correction is O((a max X_1')^2) ~ 2e-6
    sq = make_waveform("square", 1e-4, sharpness=2.0)
    assert newtonian_speed(sq) / 1e-8 == pytest.approx(small_amplitude_W2(sq), rel=1e-5)


def test_J_for_the_sinusoid_closed_form():
    # c = 4 pi^2, X_1' = 2 pi cos 2 pi zeta: c int_0^{1/4-eps} dzeta / X_1' = log cot(pi eps)
    # = log(1/eps) - log(pi) + O(eps^2), so J = 1 - log(pi) = -0.1447 (the paper quotes 1.24,
    # which is 1 + log(4/pi): as if log(1/(4 eps)) had been taken for log(1/eps)).
    assert J_integral(SINE) == pytest.approx(1 - math.log(math.pi), abs=1e-12)
    assert J_integral(make_waveform("square", 0.1, sharpness=1e-3)) == pytest.approx(
        1 - math.log(math.pi), abs=1e-6
    )


@pytest.mark.parametrize(
    "name, params", [("square", {"sharpness": 2.0}), ("sawtooth", {"terms": 4})]
)
def test_J_against_its_definition_3_12(name, params):
    unit = make_waveform(name, 1.0, **params)
    c = abs(float(unit.d2X(0.25)))
    eps = 1e-5
    inner = quad(lambda z: 1.0 / unit.dX(z), 0.0, 0.25 - eps, epsabs=1e-13, limit=200)[0]
    assert J_integral(unit) == pytest.approx(c * inner - math.log(1 / eps) + 1, abs=1e-6)


@pytest.mark.parametrize("name, params", [("sine", {}), ("square", {"sharpness": 2.0})])
def test_low_amplitude_plastic_speed_against_the_full_swimmer(name, params):
    # The full solve with the plastic law (3.6)-(3.7) must approach (3.11) as a -> 0;
    # W_s and P do not depend on n or B_s for F proportional to Bi. The error counted is
    # the part beyond the root finder's absolute tolerance W_TOL, which at a = 1e-5
    # (W_s ~ 6e-10) is 2e-5 of W_s, more than the error of (3.11) there.
    errors = []
    for a in (1e-5, 1e-4, 1e-3):
        w = make_waveform(name, a, **params)
        r = swim(w, 1.0, 2.0, plastic_law)
        W = low_amplitude_plastic_speed(w)
        errors.append(max(abs(r.W_s - W) - W_TOL, 0.0) / abs(W))
        assert r.P == pytest.approx(plastic_power_low_amplitude(a, 2.0), rel=10 * a)
    assert errors[0] < errors[1] < errors[2] < 1e-3
    assert errors[0] < 1e-6


def test_low_amplitude_plastic_efficiency_against_the_full_swimmer():
    # With A = 4 the plastic law's axial drag f_z(0) = A pi/2 = 2 pi, as (2.9b) has it.
    def law(delta, n, Bi):
        Bi = np.asarray(Bi)
        return -Bi * FX_PLASTIC * np.sin(delta), -Bi * 4.0 * (0.5 * np.pi - np.asarray(delta))

    for a in (1e-4, 1e-3):
        w = make_waveform("sine", a)
        r = swim(w, 1.0, 5.0, law)
        assert r.eta == pytest.approx(low_amplitude_plastic_efficiency(w, A=4.0), rel=2e-4)


def test_low_amplitude_plastic_speed_solves_3_11_and_reverses_below_1e_minus_7():
    for a in (1e-6, 1e-3):
        w = make_waveform("sine", a)
        y = low_amplitude_plastic_speed(w) / a**2 + np.pi**2  # Q_2 + W_2
        lhs = y * (J_integral(w) + math.log(4 * np.pi**2 / (a * y)))
        assert lhs == pytest.approx((FX_PLASTIC - A_FZ / 2) / A_FZ * 4 * np.pi**2, rel=1e-12)
    # §3.2: the sinusoidal swimmer reverses only for a < 1e-7
    assert low_amplitude_plastic_speed(make_waveform("sine", 1e-7)) > 0
    assert low_amplitude_plastic_speed(make_waveform("sine", 1e-9)) < 0


def test_low_amplitude_plastic_speed_is_the_lambert_w_branch():
    # t = -W_{-1}(-K e^-B) of (3.11), here by scipy's Lambert W as the reference
    c = 4 * np.pi**2  # |X_1''(1/4)| of the sinusoid
    K = c * (FX_PLASTIC - A_FZ / 2) / A_FZ
    for a in (1e-6, 1e-3, 0.02):
        w = make_waveform("sine", a)
        t = -lambertw(-K * math.exp(-J_integral(w) - math.log(c / a)), -1).real
        assert low_amplitude_plastic_speed(w) == pytest.approx(a**2 * (K / t - Q2(w)),
                                                               rel=1e-13)
    assert math.isnan(low_amplitude_plastic_speed(make_waveform("sine", 0.12)))


def test_burrowing_I_closed_form():
    # I = int sin Phi tan Phi = Q - int cos Phi = (2/pi) (E(m) - K(m)), m = -(2 pi a)^2
    for a in (0.05, 0.12, 0.4):
        m = -((2 * np.pi * a) ** 2)
        assert burrowing_I(make_waveform("sine", a)) == pytest.approx(
            2 / np.pi * (ellipe(m) - ellipk(m)), rel=1e-12
        )


def test_burrowing_threshold_and_efficiency_of_the_sinusoid():
    a_star = burrowing_threshold(SINE)
    assert 0.115 < a_star < 0.125  # (3.18): a >~ 0.12
    eta = burrowing_efficiency(arclength(with_amplitude(SINE, a_star)))
    assert eta == pytest.approx(0.88, abs=0.01)  # §3.3: eta(0.12) ~ 88%
    assert burrowing_criterion(make_waveform("sine", 0.2))
    assert not burrowing_criterion(make_waveform("sine", 0.1))
    # small-a estimate of the threshold: 2 pi a = (5/2) 2 pi^2 a^2 -> a = 2/(5 pi)
    assert burrowing_threshold(SINE, beta=50.0) == pytest.approx(2 / (50 * np.pi), rel=0.02)


def test_burrowing_threshold_is_insensitive_to_the_gait():
    # §3.3: a ~ 0.11-0.12 for the sinusoid, sawtooth and smoothed square waves; eta(sawtooth) ~ 90%
    for w in (make_waveform("sawtooth", 0.1), make_waveform("square", 0.1, sharpness=2.0)):
        assert 0.105 < burrowing_threshold(w) < 0.13
    saw = make_waveform("sawtooth", 0.12)
    assert burrowing_efficiency(arclength(saw)) == pytest.approx(0.90, abs=0.01)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_burrowing_limit_against_the_full_swimmer(n):
    # Inside the window (a = 0.3 > a*) and at large B_s: 1 - W_s -> E (3.17),
    # P -> 2 pi Q^2 B_s and eta -> 1/Q, the last two with relative errors O(E).
    w = make_waveform("sine", 0.3)
    B_s = 1e4
    r = swim(w, n, B_s, window_law)
    E = burrowing_deficit(w, n, B_s)
    assert E < 2e-3
    assert (1 - r.W_s) / E == pytest.approx(1.0, abs=0.01)
    assert r.P == pytest.approx(burrowing_power(r.Q, B_s), rel=E)
    assert r.eta == pytest.approx(burrowing_efficiency(r.Q), rel=1.1 * E)


def test_regime_hints():
    hints = regime_hints(make_waveform("sine", 0.2), 1.0, 100.0)
    assert hints["burrowing_criterion"] is True
    assert hints["W_s_newtonian"] == pytest.approx(hancock_speed(0.2))
    assert 0.9 < hints["W_s_burrowing"] < 1.0
    assert math.isnan(hints["W_s_low_amplitude"])  # (3.11) has no root at this amplitude
    small = regime_hints(make_waveform("sine", 1e-3), 1.0, 0.0)
    assert small["W_s_low_amplitude"] > 0 and math.isnan(small["W_s_burrowing"])
