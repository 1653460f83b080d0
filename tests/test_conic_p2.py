"""The P2 element of the conic solver (vpswim.cylinder.conic_p2) against exact solutions,
its own constraints and the staggered grid (App. A.1)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vpswim import solve_cylinder
from vpswim.cylinder import axial, conic, conic_p2
from vpswim.cylinder.conic_program import solve_program


def _plain(n: float, Bi: float, R: float, cells: int, U: tuple[float, float], tol: float):
    """A plain P2 grid of cells x cells on radius R: its discretisation and solve."""
    disc = conic.discretise(n, Bi, R, {**conic.PRESETS["p2"], "nr": cells, "ntheta": cells}, U)
    return disc, solve_program(disc, n, Bi, U, tol)


@pytest.mark.parametrize(("U", "exact"), [
    ((1.0, 0.0), -4.0 * math.pi / (math.log(5.0) - 24.0 / 26.0)),
    ((0.0, 1.0), -2.0 * math.pi / math.log(5.0)),
])
def test_newtonian_annulus_converges_at_second_order(U, exact) -> None:
    """Bi -> 0, n = 1, a fixed outer cylinder at R = 5: the Stokes drag of a cylinder
    translating across (4 pi / (log R - (R^2 - 1)/(R^2 + 1))) and along (2 pi / log R) its
    axis. The polygonal wall and the vertex rule are second order: the error falls by a
    factor of about 4 per halving of the cells (measured 4.1-4.4 on 8, 16, 32)."""
    F = [_plain(1.0, 1e-9, 5.0, k, U, 1e-10)[1].F[0 if U[0] else 1] for k in (8, 16)]
    errors = [abs(f / exact - 1.0) for f in F]
    assert errors[1] < 0.012
    assert 1.8 <= math.log2(errors[0] / errors[1]) <= 2.4, (F, exact)


@pytest.mark.parametrize("n", [0.5, 2.0])
def test_axial_flow_against_the_exact_solution(n: float) -> None:
    """delta = 0, Bi = 1: the rotated-cone programs reproduce (A8) (R = 1 + 2 (r_p - 1)),
    converging under refinement (errors 5.7e-4 and 6.6e-5 at n = 1/2, 4.5e-3 and 1.3e-3 at
    n = 2 on 8^2 and 16^2)."""
    exact = axial.axial_solution(n, 1.0)
    R = 1.0 + 2.0 * (exact.r_p - 1.0)
    errors = [abs(_plain(n, 1.0, R, k, (0.0, 1.0), 1e-9)[1].F[1] / exact.Fz - 1.0)
              for k in (8, 16)]
    assert errors[1] < 2e-3
    assert errors[1] < errors[0] / 2.8, errors


def test_solution_is_divergence_free_and_plugs_rigid() -> None:
    """At an oblique yield-stress point the solution meets its Taylor-Hood constraints
    E y + Ec U = 0 to the solver's tolerance, and the fluid is at rest on r = R."""
    U = (math.sin(0.6), math.cos(0.6))
    disc, res = _plain(1.0, 10.0, 4.0, 12, U, 1e-8)
    residual = disc.E @ res.y + disc.Ec @ np.asarray(U)
    assert np.abs(residual).max() <= 1e-6 * np.abs(disc.Ec @ np.asarray(U)).max()
    fields = disc.nodal_fields(res.y, U)
    assert np.allclose(fields["w"][0], U[1]) and np.allclose(fields["u"][-1], 0.0)
    assert np.allclose(fields["u"][0], U[0] * np.cos(disc.theta))


def test_triangulation_is_mirror_symmetric_about_the_normal() -> None:
    """For even M the chequerboard of diagonals maps onto itself under theta -> pi - theta,
    so the element carries no fore-aft bias (the staggered grid's "diagonal" rule does)."""
    N, M = 3, 6
    T = conic_p2.triangles(N, M)
    i, j = np.divmod(T, M + 1)
    mirrored = i * (M + 1) + (M - j)
    as_sets = {frozenset(t) for t in T.tolist()}
    assert {frozenset(t) for t in mirrored.tolist()} == as_sets
    assert len(as_sets) == 2 * N * M


def test_preset_agrees_with_the_staggered_grid_within_their_bars() -> None:
    """n = 1, Bi = 10, delta = 0.6: the p2 preset and the default (staggered) preset, two
    discretisations of one problem, agree within their combined error bars, and the p2
    solution is certified with D = -F.U to its energy gap."""
    delta = 0.6
    p2 = solve_cylinder(1.0, 10.0, delta, method="conic", resolution="p2")
    fd = solve_cylinder(1.0, 10.0, delta, method="conic", resolution="default")
    assert p2.converged, p2.reason
    assert p2.grid["quadrature"] == "vertex" and p2.grid["refutation"] == -math.inf
    for c in ("Fx", "Fz"):
        gap = abs(getattr(p2, c) - getattr(fd, c))
        assert gap <= getattr(p2, f"{c}_error") + getattr(fd, f"{c}_error"), c
    fine_D = p2.grid["levels"][0][3]
    fine_F = (p2.grid["Fx_unextrapolated"], p2.grid["Fz_unextrapolated"])
    U = (math.sin(delta), math.cos(delta))
    assert abs(fine_D + fine_F[0] * U[0] + fine_F[1] * U[1]) <= 1.001 * p2.energy_gap * fine_D
