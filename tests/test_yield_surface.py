"""Yield surfaces located from a strain-rate field."""

import numpy as np
import pytest

from vpswim.cylinder.axial import axial_solution
from vpswim.cylinder.yield_surface import (
    THETA_TABLE,
    inner_plug_mask,
    outer_yield_radius,
    plug_mask,
    resample,
    yield_radius_on_table,
)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_axial_yield_radius_recovered_to_second_order(n):
    sol = axial_solution(n, 5.0)
    errors = []
    for m in (20, 40):
        r = np.linspace(1.0, 1.0 + 2.0 * (sol.r_p - 1.0), m + 1) + 0.37 / m
        theta = np.linspace(0.0, np.pi, 9)
        gd = np.repeat(sol.gammadot(r)[:, None], len(theta), axis=1)
        r_y = outer_yield_radius(r, gd, n)
        errors.append(np.max(np.abs(r_y - sol.r_p)))
    assert errors[1] < 0.3 * errors[0]
    assert errors[1] < 2e-3


def test_yielded_zone_reaching_the_edge_is_nan():
    r = np.linspace(1.0, 2.0, 11)
    gd = np.ones((11, 5))
    gd[6:, :2] = 0.0
    r_y = outer_yield_radius(r, gd)
    assert np.all(np.isnan(r_y[2:]))
    assert np.all((r_y[:2] >= r[5]) & (r_y[:2] <= r[6]))


def test_inner_plug_and_resampling():
    r = np.linspace(1.0, 3.0, 21)
    theta = np.linspace(0.0, np.pi, 17)
    gd = np.where(r[:, None] < 2.0, 1.0, 0.0) * np.ones((1, 17))
    gd[3:5, 8] = 0.0  # an island plug in the yielded zone
    inner = inner_plug_mask(r, theta, gd)
    assert inner.sum() == 2 and inner[3, 8] and inner[4, 8]
    assert plug_mask(gd).sum() == inner.sum() + 11 * 17
    table = yield_radius_on_table(r, theta, gd)
    assert table.shape == THETA_TABLE.shape
    np.testing.assert_allclose(table, table[0])
    np.testing.assert_allclose(resample(theta, np.cos(theta)), np.cos(THETA_TABLE), atol=0.01)
