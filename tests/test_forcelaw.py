"""Force laws: the symmetry extension to all delta and the Newtonian law (2.7)."""

import numpy as np
import pytest

from vpswim._checks import ParameterError
from vpswim.asymptotics.cylinder import A_FZ, FX_PLASTIC
from vpswim.forcelaw import NewtonianLaw, extend

DELTA = np.linspace(-2 * np.pi, 2 * np.pi, 721)


def reflection_symmetric(delta, n, Bi):
    """A nonlinear drag defined on the whole circle from the velocity (sin d, cos d).

    F = -(g sin d, h cos d) with g, h > 0 functions of |sin d| and |cos d| only:
    reflecting x or z reverses the matching velocity and force components, as
    for the cylinder, so restricting to [0, pi/2] and extending must give it back.
    """
    s, c = np.sin(delta), np.cos(delta)
    g = Bi * (3.0 + np.abs(c) ** n) / (0.1 + np.abs(s)) ** 0.3
    h = Bi * (1.0 + 2.0 * np.abs(s)) * np.exp(-np.abs(c))
    return -g * s, -h * c


def quarter_only(delta, n, Bi):
    delta = np.asarray(delta)
    assert np.all((delta >= 0) & (delta <= np.pi / 2)), "extend must reduce the angle"
    return reflection_symmetric(delta, n, Bi)


def test_extension_reproduces_a_reflection_symmetric_law():
    Fx, Fz = extend(quarter_only, DELTA, 0.7, 3.0)
    ex, ez = reflection_symmetric(DELTA, 0.7, 3.0)
    np.testing.assert_allclose(Fx, ex, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(Fz, ez, rtol=1e-10, atol=1e-12)


def test_extension_symmetries_and_drag_opposes_motion():
    Fx, Fz = extend(quarter_only, DELTA, 1.3, 0.5)
    Fx_m, Fz_m = extend(quarter_only, -DELTA, 1.3, 0.5)
    Fx_p, Fz_p = extend(quarter_only, np.pi - DELTA, 1.3, 0.5)
    np.testing.assert_allclose(Fx_m, -Fx, atol=1e-12)
    np.testing.assert_allclose(Fz_m, Fz, atol=1e-12)
    np.testing.assert_allclose(Fx_p, Fx, atol=1e-12)
    np.testing.assert_allclose(Fz_p, -Fz, atol=1e-12)
    # dissipation D = -F.U >= 0 at every angle
    assert np.all(-(Fx * np.sin(DELTA) + Fz * np.cos(DELTA)) >= 0)


def test_extension_broadcasts():
    Bi = np.array([[0.1], [1.0], [10.0]])
    Fx, Fz = extend(quarter_only, DELTA, 1.0, Bi)
    assert Fx.shape == Fz.shape == (3, DELTA.size)


def test_extension_of_the_plastic_law_matches_3_6():
    # (3.6): Fx ~ -Bi f_x(|delta|) sgn(delta), Fz ~ -Bi f_z(|delta|) sgn(cos delta), |delta| <= pi/2
    def f_x(d):
        return FX_PLASTIC * np.sin(d)

    def f_z(d):
        return A_FZ * (np.pi / 2 - d)

    def law(delta, n, Bi):
        return -Bi * f_x(delta), -Bi * f_z(delta)

    d = np.linspace(-np.pi / 2, np.pi / 2, 181)
    Fx, Fz = extend(law, d, 1.0, 7.0)
    np.testing.assert_allclose(Fx, -7.0 * f_x(np.abs(d)) * np.sign(d), atol=1e-12)
    np.testing.assert_allclose(Fz, -7.0 * f_z(np.abs(d)), atol=1e-12)


def test_newtonian_law_is_2_7_at_every_angle():
    law = NewtonianLaw()
    Fx, Fz = extend(law, DELTA, 1.0, 0.3)
    # default Bi_log: the prefactor 2 pi / log(1/Bi) is 1
    np.testing.assert_allclose(Fx, -2 * np.sin(DELTA), atol=1e-14)
    np.testing.assert_allclose(Fz, -np.cos(DELTA), atol=1e-14)
    local = NewtonianLaw(Bi_log=None)
    Bi = np.array([1e-3, 1e-6])
    Fx, Fz = local(np.pi / 3, 1.0, Bi)
    np.testing.assert_allclose(Fz, -2 * np.pi / np.log(1 / Bi) * 0.5)
    np.testing.assert_allclose(Fx / Fz, 2 * np.tan(np.pi / 3))


def test_newtonian_law_needs_n_1():
    with pytest.raises(ParameterError):
        NewtonianLaw()(0.1, 0.5, 0.01)
