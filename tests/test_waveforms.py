"""Waveforms (2.4), (3.13), (3.14): normalisation, symmetries, derivatives."""

import math

import numpy as np
import pytest

from vpswim._checks import ParameterError
from vpswim.waveforms import make_waveform, shape, waveform_params, with_amplitude

ZETA = np.linspace(-0.5, 0.5, 401)
CASES = [
    ("sine", {}),
    ("sawtooth", {}),
    ("sawtooth", {"terms": 3}),
    ("square", {"sharpness": 0.01}),
    ("square", {"sharpness": 2.75}),
    ("square", {"sharpness": 6.0}),
    ("fourier", {"coefficients": [1.0, -0.1, 0.02]}),
]


@pytest.fixture(params=CASES, ids=lambda c: f"{c[0]}{c[1]}")
def waveform(request):
    name, params = request.param
    return make_waveform(name, 0.13, **params)


def test_extrema_zeros_and_period(waveform):
    assert waveform.X(0.25) == pytest.approx(0.13, rel=1e-14)
    assert waveform.X(-0.25) == pytest.approx(-0.13, rel=1e-14)
    np.testing.assert_allclose(waveform.X([0.0, 0.5, -0.5]), 0.0, atol=1e-15)
    np.testing.assert_allclose(waveform.X(ZETA + 1.0), waveform.X(ZETA), atol=1e-13)
    assert np.max(np.abs(waveform.X(ZETA))) == pytest.approx(0.13, rel=1e-12)


def test_odd_and_symmetric_about_extrema(waveform):
    np.testing.assert_allclose(waveform.X(-ZETA), -waveform.X(ZETA), atol=1e-15)
    np.testing.assert_allclose(waveform.X(0.5 - ZETA), waveform.X(ZETA), atol=1e-14)
    np.testing.assert_allclose(waveform.dX(0.25), 0.0, atol=1e-12)


def test_derivatives_by_complex_step(waveform):
    h = 1e-20
    z = ZETA + 1j * h
    np.testing.assert_allclose(waveform.dX(ZETA), waveform.X(z).imag / h, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(waveform.d2X(ZETA), waveform.dX(z).imag / h, rtol=1e-12,
                               atol=1e-10)


def test_sine_is_2_4_and_the_quarter_symmetry_is_a_misprint():
    w = make_waveform("sine", 0.2)
    np.testing.assert_allclose(w.X(ZETA), 0.2 * np.sin(2 * np.pi * ZETA), atol=1e-15)
    # The text's X(zeta) = X(1/4 - zeta) fails (it is a cosine); X(1/2 - zeta) holds.
    assert np.max(np.abs(w.X(0.25 - ZETA) - w.X(ZETA))) > 0.2
    np.testing.assert_allclose(w.X(0.5 - ZETA), w.X(ZETA), atol=1e-15)


def test_sawtooth_approaches_the_triangle_wave():
    w = make_waveform("sawtooth", 1.0)
    triangle = np.where(np.abs(ZETA) <= 0.25, 4 * ZETA, np.sign(ZETA) * 2 - 4 * ZETA)
    # With S_m = sum_{j<=m} (2j-1)^-2 and S = pi^2/8, the error is at most
    # (S - S_16)/S (the tail) plus the same again from normalising by S_16: < 0.026.
    assert np.max(np.abs(w.X(ZETA) - triangle)) < 0.026
    # The normalisation replaces the printed 1/(8 pi^2) by 1/sum_{j<=16} (2j-1)^-2 ~ 8/pi^2.
    b1 = 1.0 / sum(1.0 / (2 * j - 1) ** 2 for j in range(1, 17))
    assert b1 == pytest.approx(8 / math.pi**2, rel=0.015)  # S/S_16 = 1.013


def test_square_wave_limits():
    soft = make_waveform("square", 1.0, sharpness=1e-4)
    np.testing.assert_allclose(soft.X(ZETA), np.sin(2 * np.pi * ZETA), atol=1e-8)
    sharp = make_waveform("square", 1.0, sharpness=60.0)
    away = np.abs(np.sin(2 * np.pi * ZETA)) > 0.1
    np.testing.assert_allclose(sharp.X(ZETA[away]), np.sign(np.sin(2 * np.pi * ZETA[away])),
                               rtol=0, atol=2e-5)  # 1 - tanh(6) = 1.2e-5


def test_amplitude_scaling(waveform):
    unit = shape(waveform)
    np.testing.assert_allclose(waveform.dX(ZETA), 0.13 * unit.dX(ZETA), rtol=1e-13, atol=1e-15)
    assert with_amplitude(waveform, 0.4).X(0.25) == pytest.approx(0.4)
    name = type(waveform).name
    rebuilt = make_waveform(name, 0.13, **waveform_params(waveform))
    np.testing.assert_array_equal(rebuilt.X(ZETA), waveform.X(ZETA))


@pytest.mark.parametrize(
    "name, a, params",
    [
        ("triangle", 0.1, {}),
        ("sine", 0.0, {}),
        ("sine", -1.0, {}),
        ("sine", 0.1, {"sharpness": 2.0}),
        ("square", 0.1, {"sharpness": 0.0}),
        ("sawtooth", 0.1, {"terms": 2.5}),
        ("fourier", 0.1, {"coefficients": [1.0, 1.0]}),
        ("fourier", 0.1, {"coefficients": []}),
        ("fourier", 0.1, {}),
    ],
)
def test_bad_input_raises_parameter_error(name, a, params):
    with pytest.raises(ParameterError) as err:
        make_waveform(name, a, **params)
    assert "\n" not in str(err.value)
