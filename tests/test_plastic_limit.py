"""The plastic limit of the conic program against the two limits the paper states (3.6), A.3."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vpswim.cylinder.axial import plug_radius
from vpswim.cylinder.plastic_limit import BI_LIMIT, extrapolate, limit_forces

#: Coarse grids uniform in log r, refined by 2, finest first; R = 6 holds the mechanism.
GRIDS = ((40, 80), (20, 40), (10, 20))
R = 6.0


@pytest.mark.parametrize(("delta", "component", "exact"), [
    (0.5 * math.pi, "f_x", 4.0 * (math.pi + 2.0 * math.sqrt(2.0))),  # Randolph & Houlsby
    (0.0, "f_z", 2.0 * math.pi),  # a slip at the wall: tau = Bi on r = 1
])
def test_the_plastic_limit_is_the_papers_within_its_estimate(delta: float, component: str,
                                                              exact: float) -> None:
    """Extrapolated over three grids, the limit lies within its own error estimate of the
    exact plastic drag, and the mechanism lies inside R (tau < Bi on the outer ring)."""
    levels = [limit_forces(delta, nr, nt, R) for nr, nt in GRIDS]
    assert all(tau_R < 1.0 for *_, tau_R in levels)
    value, error = extrapolate(np.array([lv[:2] for lv in levels]))[component]
    assert abs(value - exact) <= error, (value, error, exact)
    assert error < 0.05 * exact  # the estimate itself is small: the test can fail


def test_graded_grids_resolve_the_viscous_wall_layer_left_at_bi_limit() -> None:
    """At delta = 0 on grids graded to the wall, the program at BI_LIMIT converges to the
    exact axial drag of that Bi, 2 pi r_p with r_p - 1 ~ (2 / Bi)^(1/2) of (A8), not to its
    limit 2 pi: the estimate tells the two apart (they differ by six of it)."""
    levels = [limit_forces(0.0, nr, 8, R, slope=0.2) for nr in (160, 80, 40)]
    value, error = extrapolate(np.array([lv[:2] for lv in levels]))["f_z"]
    exact = 2.0 * math.pi * plug_radius(1.0, BI_LIMIT)
    assert abs(value - exact) <= error, (value, error, exact)
    assert abs(value - 2.0 * math.pi) > 3.0 * error
