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


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_dissipation_yield_radius_of_the_axial_flow_ignores_plug_noise(n):
    """The exact axial flow (A7)-(A8): the radius past which the outward dissipation is below
    a share 1e-9 of the total lies within a cell of r_p; noise in the plug (gdot ~ tol at
    every node out to 10 r_p, as an interior-point iterate leaves it) moves it by nothing
    while the noise's sum stays below the tail, however far the noise extends."""
    from vpswim.cylinder.yield_surface import dissipation_yield_radius
    from vpswim.rheology import dissipation

    Bi = 5.0
    sol = axial_solution(n, Bi)
    r = np.geomspace(1.0, 10.0 * sol.r_p, 401)
    gd = sol.gammadot(r)
    density = dissipation(gd, n, Bi) * r * np.gradient(r)
    tail = np.array([1e-9 * density.sum()])
    exact = dissipation_yield_radius(r, density[:, None], tail, gd[:, None], n)[0]
    i = np.searchsorted(r, sol.r_p)
    assert r[i - 1] <= exact <= r[i + 1]
    plug = r > sol.r_p
    noise = np.where(plug, 0.5 * tail[0] / plug.sum(), 0.0)
    noisy = dissipation_yield_radius(r, (density + noise)[:, None], tail,
                                     (gd + plug * 1e-8)[:, None], n)[0]
    assert noisy == pytest.approx(exact, abs=1e-12)
    loud = dissipation_yield_radius(r, (density + 4.0 * noise)[:, None], tail, gd[:, None], n)
    assert loud[0] > sol.r_p * 1.5  # the same noise above the tail is a yielded zone
