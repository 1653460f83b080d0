"""Herschel-Bulkley law (A4) and the ALG2 projection."""

import numpy as np
import pytest
from scipy import optimize

from vpswim.rheology import dissipation, potential, project, shrink, stress, stress_invariant


@pytest.mark.parametrize("n", [0.3, 0.5, 1.0, 2.0, 3.0])
def test_stress_invariant_and_dissipation(n):
    rng = np.random.default_rng(1)
    G = rng.normal(size=(4, 50))
    Bi = 2.5
    tau = stress(G, n, Bi)
    gd = np.linalg.norm(G, axis=0)
    np.testing.assert_allclose(np.linalg.norm(tau, axis=0), stress_invariant(gd, n, Bi))
    np.testing.assert_allclose(np.sum(tau * G, axis=0), dissipation(gd, n, Bi))
    assert np.all(stress(np.zeros((4, 3)), n, Bi) == 0.0)


@pytest.mark.parametrize("n", [0.3, 0.5, 1.0, 2.0, 3.0])
@pytest.mark.parametrize("penalty", [0.1, 10.0, 1e4])
def test_projection_minimises_scalar_problem(n, penalty):
    Bi = 3.0
    q = np.geomspace(1e-4, 1e4, 41) * Bi / penalty
    s = shrink(q, n, Bi, penalty)
    for qi, si in zip(q, s, strict=True):
        def f(x, qi=qi):
            return potential(x, n, Bi) + 0.5 * penalty * (x - qi) ** 2
        ref = optimize.minimize_scalar(f, bounds=(0.0, qi), method="bounded",
                                       options={"xatol": 1e-14 * max(qi, 1e-300)}).x
        assert f(si) <= f(ref) + 1e-12 * abs(f(ref))
        if penalty * qi <= Bi:
            assert si == 0.0
        else:
            assert si**n + Bi + penalty * si == pytest.approx(penalty * qi, rel=1e-12)


def test_projection_bingham_closed_form_and_direction():
    rng = np.random.default_rng(2)
    q = rng.normal(size=(4, 200))
    Bi, penalty = 1.5, 2.0
    gamma = project(q, 1.0, Bi, penalty)
    qn = np.linalg.norm(q, axis=0)
    expected = np.clip(penalty * qn - Bi, 0.0, None) / (1.0 + penalty)
    np.testing.assert_allclose(np.linalg.norm(gamma, axis=0), expected, atol=1e-15)
    yielded = expected > 0
    g = gamma[:, yielded]
    np.testing.assert_allclose(g / np.linalg.norm(g, axis=0), (q / qn)[:, yielded])
    assert np.all(gamma[:, ~yielded] == 0.0)
