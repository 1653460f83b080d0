"""The default preset's error bars against a refinement of its own levels (§2.1, App. A.1)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vpswim.cylinder import conic, nesting


@pytest.mark.parametrize(("n", "Bi", "delta"), [(1.0, 1.0, 0.7), (0.5, 16.0, 1.2),
                                                (2.0, 100.0, 0.4)])
def test_a_refined_level_lies_within_the_default_bars(n: float, Bi: float,
                                                      delta: float) -> None:
    """The default's three levels (40, 20, 10 cells) refined once (80, 40, 20, same R and
    mapping): the refined extrapolation lies within the two bars of the default's, and no
    refined level is refuted by the coarser ones (vpswim.cylinder.nesting), so it is a
    solution of its program. Points fixed beforehand, one each of low Bi, moderate and
    plastic."""
    sol = conic.solve(n, Bi, delta)
    assert sol.converged, sol.reason
    U = (math.sin(delta), math.cos(delta))
    tols = tuple(sol.grid["clarabel_tol"])
    nr, ntheta = 2 * sol.grid["nr"], 2 * sol.grid["ntheta"]
    levels = [conic._run(n, Bi, U, sol.grid["R"], {**conic.PRESETS["default"],
                                                   "nr": nr // k, "ntheta": ntheta // k},
                         tols) for k in (1, 2, 4)]
    for k, level in enumerate(levels[:-1]):
        coarser = [(lv.disc, lv.res.y) for lv in levels[k + 1:]]
        assert nesting.excess(level.disc, level.res.y, coarser, n, Bi, U) <= level.res.gap
    for c, (F, bar) in enumerate(((sol.Fx, sol.Fx_error), (sol.Fz, sol.Fz_error))):
        refined, _, refined_bar = conic.richardson(np.array([lv.res.F[c] for lv in levels]))
        assert abs(F - refined) <= bar + refined_bar, (c, F, bar, refined, refined_bar)
