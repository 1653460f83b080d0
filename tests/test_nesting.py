"""The nested-grid bound of vpswim.cylinder.nesting: what the discrete minimum principle fixes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vpswim.cylinder import conic, nesting
from vpswim.cylinder.conic_program import SOLVED, solve_program


def _level(n: float, Bi: float, delta: float, nr: int, ntheta: int, R: float = 4.0):
    U = (1.0, 0.0) if delta == 0.5 * math.pi else (math.sin(delta), math.cos(delta))
    spec = {**conic.PRESETS["default"], "nr": nr, "ntheta": ntheta}
    return U, conic._run(n, Bi, U, R, spec, (1e-9, None, None))


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_objective_is_the_programs_objective(n: float) -> None:
    """J_h of the solver's unknowns is the solver's primal objective (to its gap)."""
    U, lv = _level(n, 10.0, 0.7, 12, 12)
    J = nesting.objective(lv.disc, lv.res.y, n, 10.0, U)
    assert J == pytest.approx(lv.res.objective, rel=max(10 * lv.res.gap, 1e-8))


@pytest.mark.parametrize("delta", [0.0, 0.7, 0.5 * math.pi])
def test_prolong_keeps_the_coarse_nodes(delta: float) -> None:
    """On a grid that contains the coarse nodes the interpolant equals the coarse field
    there; onto the same grid it is the identity (axial, oblique and fore-aft grids)."""
    U, coarse = _level(1.0, 5.0, delta, 8, 8)
    fine = conic.discretise(1.0, 5.0, coarse.disc.r[-1], {**conic.PRESETS["default"],
                                                          "nr": 16, "ntheta": 16}, U)
    y = nesting.prolong(coarse.disc, coarse.res.y, fine, U)
    psi_c, w_c = nesting.psi_w(coarse.disc, coarse.res.y, U)
    psi_f, w_f = nesting.psi_w(fine, y, U)
    np.testing.assert_allclose(psi_f[::2, ::2], psi_c, atol=1e-14)
    np.testing.assert_allclose(w_f[::2, ::2], w_c, atol=1e-14)
    same = nesting.prolong(coarse.disc, coarse.res.y, coarse.disc, U)
    np.testing.assert_allclose(same, coarse.res.y, atol=1e-14)


@pytest.mark.parametrize(("n", "Bi", "delta"), [(1.0, 1.0, 0.5), (0.5, 50.0, 0.2),
                                                (2.0, 20.0, 0.5 * math.pi)])
def test_a_solved_fine_grid_is_below_the_prolonged_coarse_one(n: float, Bi: float,
                                                              delta: float) -> None:
    """J_fine(y_fine) <= J_fine* + gap J <= J_fine(P y_coarse) + gap J: the excess of a
    solve that reached its gap is at most that gap."""
    U, coarse = _level(n, Bi, delta, 8, 8)
    _, fine = _level(n, Bi, delta, 16, 8)
    assert fine.res.status in SOLVED
    ex = nesting.excess(fine.disc, fine.res.y, [(coarse.disc, coarse.res.y)], n, Bi, U)
    assert ex <= fine.res.gap + 1e-12


@pytest.mark.parametrize("n", [1.0, 2.0])
def test_the_axial_minimum_is_the_axisymmetric_one(n: float) -> None:
    """Axial motion under the "quarter" rule: J_h is convex and invariant under a rotation
    by one azimuthal cell, so its minimum on nr x ntheta cells is that of an axisymmetric w,
    which has the same J_h on nr x 4 cells. The two solves' J_h agree within their gaps
    (benchmarks/axial_symmetry.py: on fine grids an unrefined solve misses this by far).
    Not at n = 1/2: there the rotated-cone solves end AlmostSolved with J_h above the
    minimum by more than their gap even on these grids (4e-9 against 6e-10), which is the
    solver's limit the window's edge meets (docs/validation.md, "Known limits")."""
    Bi, R, U = 100.0, 1.5, (0.0, 1.0)
    solves = []
    for ntheta in (4, 16):
        disc = conic.discretise(n, Bi, R, {**conic.PRESETS["default"], "nr": 12,
                                           "ntheta": ntheta, "quadrature": "quarter"}, U)
        solves.append((disc, solve_program(disc, n, Bi, U, 1e-11, refine=True)))
    (ring, a), (full, b) = solves
    assert a.status in SOLVED and b.status in SOLVED
    excess = nesting.excess(full, b.y, [(ring, a.y)], n, Bi, U)
    assert abs(excess) <= max(a.gap, b.gap) + 1e-12


def test_excess_sees_a_point_that_is_not_the_minimiser() -> None:
    """Any perturbation of a minimiser raises J_h above the minimiser's (beyond the gap):
    the excess of the perturbed point over the minimiser is positive, and the other way
    round negative."""
    n, Bi = 1.0, 10.0
    U, lv = _level(n, Bi, 0.7, 12, 12)
    rng = np.random.default_rng(1)
    bumped = lv.res.y + 1e-2 * np.max(np.abs(lv.res.y)) * rng.standard_normal(lv.res.y.size)
    assert nesting.excess(lv.disc, bumped, [(lv.disc, lv.res.y)], n, Bi, U) > 10 * lv.res.gap
    assert nesting.excess(lv.disc, lv.res.y, [(lv.disc, bumped)], n, Bi, U) < 0.0


def test_prolong_refuses_grids_of_different_extent() -> None:
    U, lv = _level(1.0, 5.0, 0.7, 8, 8)
    other = conic.discretise(1.0, 5.0, 2.0 * lv.disc.r[-1], conic.PRESETS["coarse"], U)
    with pytest.raises(ValueError, match="same R"):
        nesting.prolong(lv.disc, lv.res.y, other, U)

