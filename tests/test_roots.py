"""The vectorised Chandrupatla root finder against closed-form roots and scipy's brentq."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from vpswim.roots import find_root


def test_polynomial_roots_in_one_call():
    # x^2 - c: sqrt(c); x^3 - 2x - 5: Wallis's cubic, 2.0945514815423265...
    c = np.array([0.25, 2.0, 9.0, 1e6])
    r = find_root(lambda x, c: x**2 - c, 0.0, 2e3, args=(c,), xatol=0.0, xrtol=1e-15)
    assert r.converged.all()
    np.testing.assert_allclose(r.x, np.sqrt(c), rtol=4e-15)
    cubic = find_root(lambda x: x**3 - 2 * x - 5, 2.0, 3.0)
    assert cubic.converged and cubic.x == pytest.approx(2.0945514815423265, rel=1e-15)


def test_transcendental_roots_with_closed_forms():
    # e^x = k: log k; tan x = 1 on (0, pi/2): pi/4; x e^x = 1: the omega constant W(1)
    k = np.geomspace(1e-3, 1e3, 7)
    r = find_root(lambda x, k: np.exp(x) - k, -10.0, 10.0, args=(k,))
    np.testing.assert_allclose(r.x, np.log(k), rtol=1e-15, atol=1e-15)
    assert find_root(lambda x: np.tan(x) - 1, 0.1, 1.5).x == pytest.approx(math.pi / 4,
                                                                           rel=1e-15)
    omega = find_root(lambda x: x * np.exp(x) - 1, 0.0, 1.0).x
    assert omega == pytest.approx(0.5671432904097838, rel=1e-15)


def test_tolerances_and_evaluation_counts():
    def f(x):
        return np.cos(x) - x

    loose = find_root(f, 0.0, 1.0, xatol=1e-3, xrtol=0.0)
    tight = find_root(f, 0.0, 1.0, xatol=1e-14, xrtol=1e-13)
    exact = 0.7390851332151607
    assert abs(loose.x - exact) < 1e-3 and abs(tight.x - exact) < 1e-13
    assert 2 < loose.evaluations < tight.evaluations < 20
    known = find_root(f, 0.0, 1.0, f_lo=f(0.0), f_hi=f(1.0), xatol=1e-14, xrtol=1e-13)
    assert known.x == tight.x and known.evaluations == tight.evaluations - 2
    calls = []
    r = find_root(lambda x: calls.append(x.size) or x - 0.3, 0.0, 1.0)
    assert r.evaluations == sum(calls) and calls[:2] == [1, 1]


def test_mixed_brackets_either_way_round_and_an_exact_zero():
    lo = np.array([[0.0, 3.0], [-2.0, math.sqrt(2.0) - 1.0]])
    hi = np.array([[2.0, 1.0], [0.0, 5.0]])
    r = find_root(lambda x: x**2 - 2, lo, hi, xatol=1e-14, xrtol=1e-13)
    assert r.x.shape == (2, 2) and r.converged.all()
    np.testing.assert_allclose(r.x, [[2**0.5, 2**0.5], [-(2**0.5), 2**0.5]], rtol=1e-13)
    at_end = find_root(lambda x: x - 1.0, 1.0, 4.0)
    assert at_end.converged and at_end.x == 1.0 and at_end.evaluations == 2


def test_an_entry_without_a_sign_change_is_not_converged():
    lo, hi = np.array([0.0, 2.0, 0.0]), np.array([2.0, 3.0, 1.0])
    r = find_root(lambda x: x**2 - 2, lo, hi)
    assert list(r.converged) == [True, False, False]
    assert r.x[0] == pytest.approx(2**0.5, rel=1e-15) and np.isnan(r.x[1:]).all()
    assert list(r.evaluations[1:]) == [2, 2]  # the rest were never evaluated again
    nan = find_root(lambda x: np.full_like(x, np.nan), 0.0, 1.0)
    assert not nan.converged and np.isnan(nan.x)


def test_a_triple_root_and_the_iteration_limit():
    # interpolation is slow at a multiple root; bisection still closes in
    def f(x):
        return (x - 0.7) ** 3

    r = find_root(f, 0.0, 2.0, xatol=1e-14, xrtol=1e-13)
    assert r.converged and r.x == pytest.approx(0.7, abs=1e-13)
    short = find_root(f, 0.0, 2.0, xatol=1e-14, xrtol=1e-13, maxiter=5)
    assert not short.converged and short.evaluations == 7 and 0.0 < short.x < 2.0


def test_agrees_with_brentq():
    # an independent reference: scipy's Brent's method on functions with awkward roots
    cases = [
        (lambda x: np.log(x) + x - 3, 0.1, 10.0),
        (lambda x: x**5 - x - 1, 0.5, 2.0),
        (lambda x: np.sin(x) - 0.5 * x, 1.0, 3.0),
        (lambda x: np.arctan(50 * (x - 0.2)), -1.0, 4.0),  # nearly a step
        (lambda x: 1e-12 * (np.exp(x) - 5), 0.0, 3.0),  # tiny function values
    ]
    for f, a, b in cases:
        ours = find_root(f, a, b, xatol=1e-14, xrtol=1e-13)
        ref = brentq(f, a, b, xtol=1e-14, rtol=1e-13)
        assert ours.converged
        assert ours.x == pytest.approx(ref, abs=5e-14, rel=5e-13)
