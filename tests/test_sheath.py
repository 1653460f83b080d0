"""Yield surfaces mapped onto the swimmer (figure 6), with synthetic yield radii."""

import numpy as np
import pytest

from vpswim._checks import ParameterError
from vpswim.kinematics import slope_angle
from vpswim.sheath import yield_surfaces
from vpswim.waveforms import make_waveform

THETA = np.linspace(0.0, np.pi, 33)
LAMBDA_R = 40.0


def lopsided(delta, n, Bi):
    """Yielded further ahead (theta = 0, the side the segment moves towards) than behind.

    Axisymmetric for axial motion (delta = 0), as the cylinder flow is.
    """
    delta = np.asarray(delta)[:, None]
    assert np.all((delta >= 0) & (delta <= np.pi / 2))
    width = 1.0 + 2.0 / (1.0 + np.asarray(Bi)[:, None])
    return 1.0 + width * (1.0 + np.sin(delta) * (0.3 + 0.8 * np.cos(THETA)))


def constant(delta, n, Bi):
    return np.full((np.size(delta), THETA.size), 3.0)


def test_constant_radius_gives_parallel_curves():
    w = make_waveform("sine", 0.1)
    ys = yield_surfaces(w, 1.0, 1.0, 0.2, constant, LAMBDA_R)
    Phi = slope_angle(w, ys.zeta)
    tangent = np.array([np.sin(Phi), np.cos(Phi)])
    for curve in (ys.plus, ys.minus):
        offset = curve - ys.body
        np.testing.assert_allclose(np.hypot(*offset), 3.0 / LAMBDA_R, rtol=1e-13)
        np.testing.assert_allclose(np.sum(offset * tangent, axis=0), 0.0, atol=1e-15)
    np.testing.assert_allclose(ys.out_of_plane[0], 3.0 / LAMBDA_R)
    np.testing.assert_allclose(ys.body[0], w.X(ys.zeta))


@pytest.mark.parametrize("W_s", [0.3, 0.95, 1.4])
def test_the_wider_side_is_the_side_the_segment_moves_towards(W_s):
    w = make_waveform("sine", 0.15)
    ys = yield_surfaces(w, 1.0, 10.0, W_s, lopsided, LAMBDA_R)
    Phi = slope_angle(w, ys.zeta)
    sideways = (1.0 - W_s) * np.sin(Phi)  # V sin delta along x_hat (2.16)
    gap = np.hypot(*(ys.plus - ys.body)) - np.hypot(*(ys.minus - ys.body))
    moving = np.abs(sideways) > 1e-9
    np.testing.assert_array_equal(np.sign(gap[moving]), np.sign(sideways[moving]))


def test_half_wavelength_shift_mirrors_the_picture():
    # X(zeta + 1/2) = -X(zeta): the segment half a wave on is the mirror image (X -> -X),
    # so the +x_hat surface at zeta maps onto the -x_hat surface at zeta + 1/2.
    w = make_waveform("square", 0.12, sharpness=2.0)
    ys = yield_surfaces(w, 0.5, 30.0, 0.6, lopsided, LAMBDA_R, points=201)
    half = slice(0, 101), slice(100, 201)
    np.testing.assert_allclose(ys.plus[0, half[0]], -ys.minus[0, half[1]], atol=1e-14)
    np.testing.assert_allclose(ys.plus[1, half[0]], ys.minus[1, half[1]] - 0.5, atol=1e-14)
    np.testing.assert_allclose(ys.out_of_plane[0, half[0]], ys.out_of_plane[0, half[1]])
    assert np.ptp(ys.out_of_plane[0]) > 0


def test_bad_r_yield_shape_and_scale():
    w = make_waveform("sine", 0.1)
    with pytest.raises(ParameterError):
        yield_surfaces(w, 1.0, 1.0, 0.2, lambda d, n, Bi: np.ones((np.size(d), 32)), LAMBDA_R)
    with pytest.raises(ParameterError):
        yield_surfaces(w, 1.0, 1.0, 0.2, constant, 0.0)


@pytest.mark.parametrize("radius", [3.0, 12.0])
def test_folded_where_the_yield_radius_exceeds_the_radius_of_curvature(radius):
    # x_hat turns as the slope angle Phi: d(body + r x_hat)/dzeta = (s - r Phi') t with
    # s = |d body/d zeta|, so the +x_hat surface runs backwards where r Phi'/s >= 1,
    # Phi' = X''/(1 + X'^2) (and the -x_hat one where -r Phi'/s >= 1).
    a, r = 0.1, radius / LAMBDA_R
    w = make_waveform("sine", a)
    ys = yield_surfaces(w, 1.0, 1.0, 0.2, lambda d, n, Bi: np.full((np.size(d), 33), radius),
                        LAMBDA_R, points=2001)
    z = 2.0 * np.pi * ys.zeta
    X1, X2 = 2.0 * np.pi * a * np.cos(z), -(2.0 * np.pi) ** 2 * a * np.sin(z)
    kappa = X2 / (1.0 + X1**2) ** 1.5  # curvature towards x_hat
    clear = np.abs(np.abs(r * kappa) - 1.0) > 0.02  # away from the fold's ends
    np.testing.assert_array_equal(ys.plus_folded[clear], (r * kappa >= 1.0)[clear])
    np.testing.assert_array_equal(ys.minus_folded[clear], (-r * kappa >= 1.0)[clear])
    assert ys.plus_folded.any() == (r * np.max(np.abs(kappa)) > 1.0)


def test_a_span_of_two_wavelengths_repeats_the_one_wavelength_surfaces():
    w = make_waveform("sine", 0.1)
    one = yield_surfaces(w, 1.0, 10.0, 0.5, lopsided, LAMBDA_R, points=101)
    two = yield_surfaces(w, 1.0, 10.0, 0.5, lopsided, LAMBDA_R, points=201, span=2.0)
    middle = slice(50, 151)
    np.testing.assert_allclose(two.zeta[middle], one.zeta, atol=1e-15)
    for name in ("plus", "minus", "out_of_plane"):
        np.testing.assert_allclose(getattr(two, name)[:, middle], getattr(one, name),
                                   atol=1e-12)
    np.testing.assert_allclose(two.plus[:, :101] + [[0.0], [1.0]], two.plus[:, 100:],
                               atol=1e-12)
