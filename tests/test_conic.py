"""The conic solver against exact solutions, identities and the paper's limits (§2.1, App. A)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from vpswim import solve_cylinder
from vpswim.asymptotics.cylinder import (
    FX_PLASTIC,
    alpha_n,
    powerlaw_axial_force,
    window_coordinate,
)
from vpswim.cylinder import axial, conic, conic_program, window_axial
from vpswim.cylinder.conic_program import solve_program


def _solve(n: float, Bi: float, delta: float, resolution: str | int = "coarse"):
    return solve_cylinder(n, Bi, delta, method="conic", resolution=resolution)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("Bi", [1.0, 10.0, 100.0])
def test_axial_exact(n: float, Bi: float) -> None:
    """The program at delta = 0 (a plain 24^2 grid: the presets return (A8) itself there)
    reproduces (A7)-(A8): the drag -2 pi r_p Bi and r_p to within a cell or so."""
    exact = axial.axial_solution(n, Bi)
    sol = _solve(n, Bi, 0.0, resolution=24)
    assert sol.converged, sol.reason
    assert sol.Fz == pytest.approx(exact.Fz, rel=3e-3)
    assert abs(sol.Fx) <= 1e-9 * abs(sol.Fz)
    cell = np.diff(sol.r)[np.searchsorted(sol.r, exact.r_p) - 1]
    assert np.allclose(sol.r_yield, exact.r_p, atol=1.5 * cell)
    assert sol.D == pytest.approx(exact.D, rel=3e-3)


def test_energy_identity_and_fields() -> None:
    """D = -(Fx sin delta + Fz cos delta), plugs exactly rigid, wall data held (A.1)."""
    delta = 0.6
    sol = _solve(1.0, 10.0, delta)
    assert sol.converged, sol.reason
    assert sol.D == pytest.approx(-(sol.Fx * math.sin(delta) + sol.Fz * math.cos(delta)),
                                  rel=1e-5)
    assert sol.Fx < 0 and sol.Fz < 0
    assert np.allclose(sol.w[0], math.cos(delta)) and np.allclose(sol.w[-1], 0.0)
    assert np.allclose(sol.v[0], -np.sin(sol.theta) * math.sin(delta))
    assert (sol.gammadot[-1] == 0.0).all()
    assert sol.method == "conic" and sol.r_yield.shape == (33,)


def test_symmetries() -> None:
    """Fx(-delta) = -Fx(delta), Fz(pi - delta) = -Fz(delta); Fz = 0 at delta = pi/2."""
    plus, minus = _solve(1.0, 10.0, 0.4), _solve(1.0, 10.0, -0.4)
    assert minus.Fx == pytest.approx(-plus.Fx, rel=1e-12)
    assert minus.Fz == pytest.approx(plus.Fz, rel=1e-12)
    back = _solve(1.0, 10.0, math.pi - 0.4)
    assert back.Fz == pytest.approx(-plus.Fz, rel=1e-12)
    side = _solve(1.0, 10.0, 0.5 * math.pi)
    assert abs(side.Fz) <= 1e-6 * abs(side.Fx)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
@pytest.mark.parametrize(("U", "motion"), [((1.0, 0.0), "transverse"), ((0.0, 1.0), "axial")])
def test_restricted_program_matches_the_full_one(n, U, motion) -> None:
    """At delta = pi/2 (0) the program without w (psi) has the full program's optimum J*
    and forces (the symmetry argument of conic_discrete.restrict), with fewer unknowns."""
    from vpswim.cylinder.conic_discrete import build, restrict

    Bi = 10.0
    r = conic.radii(16, 4.0, math.log1p(conic.wall_layer(n, Bi)) / conic.WALL_FRACTION)
    full = build(r, np.linspace(0.0, np.pi, 17), conic.QUADRATURE)
    small = restrict(full, motion)
    assert small.G.shape[1] < 0.6 * full.G.shape[1] and small.n_strain == 2
    a, b = (solve_program(d, n, Bi, U, 1e-9) for d in (full, small))
    assert b.objective == pytest.approx(a.objective, rel=1e-6)
    np.testing.assert_allclose(b.F, a.F, rtol=1e-6, atol=1e-9 * np.abs(a.F).max())
    fa, fb = full.nodal_fields(a.y, U), small.nodal_fields(b.y, U)
    for key in ("u", "v", "w"):
        np.testing.assert_allclose(fb[key], fa[key], atol=1e-4)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_fore_aft_half_grid_is_the_full_grid(n) -> None:
    """At delta = pi/2 the half grid theta in [0, pi/2] (psi free on pi/2, u mirrored oddly,
    weights doubled) has exactly the symmetric full grid's optimum, forces and fields under
    the quarter rule, with half the unknowns."""
    from vpswim.cylinder.conic_discrete import build, restrict, unfold

    Bi, U = 10.0, (1.0, 0.0)
    r = conic.radii(16, 4.0, math.log1p(conic.wall_layer(n, Bi)) / conic.WALL_FRACTION)
    full = restrict(build(r, np.linspace(0.0, np.pi, 17), "quarter"), "transverse")
    half = build(r, np.linspace(0.0, 0.5 * np.pi, 9), "quarter", fore_aft=True)
    assert half.G.shape[1] < 0.55 * full.G.shape[1]
    a, b = (solve_program(d, n, Bi, U, 1e-9) for d in (full, half))
    assert b.objective == pytest.approx(a.objective, rel=1e-7)
    assert b.F == pytest.approx(a.F, rel=1e-7)
    fa, fb = full.nodal_fields(a.y, U), half.nodal_fields(b.y, U)
    for key, odd in (("u", True), ("v", False)):
        theta, unfolded = unfold(half, fb[key], odd)
        np.testing.assert_allclose(theta, full.theta, atol=1e-15)
        np.testing.assert_allclose(unfolded, fa[key], atol=1e-6)
    with pytest.raises(ValueError, match="pi/2"):
        build(r, np.linspace(0.0, np.pi, 9), "quarter", fore_aft=True)
    with pytest.raises(ValueError, match="restricted"):
        restrict(half, "transverse")


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_diagonal_rule_and_its_mirror_image_give_the_same_forces(n, monkeypatch) -> None:
    """The mirror theta -> pi - theta (with the flow reversed and z -> -z, which restores U)
    maps the "diagonal" rule's corners (0, 0), (1, 1) onto (0, 1), (1, 0): on a grid
    symmetric about pi/2 the two rules have the same optimum and forces, so the rule's
    discretisation error need not be fore-aft symmetric though the flow is
    (benchmarks/theta_bands.py)."""
    from vpswim.cylinder import conic_discrete

    monkeypatch.setitem(conic_discrete.CORNERS, "mirror", ((0, 1), (1, 0)))
    Bi, delta = 10.0, 0.9
    U = (math.sin(delta), math.cos(delta))
    r = conic.radii(16, 4.0, math.log1p(conic.wall_layer(n, Bi)) / conic.WALL_FRACTION)
    theta = np.linspace(0.0, np.pi, 17)
    a, b = (solve_program(conic_discrete.build(r, theta, rule), n, Bi, U, 1e-9)
            for rule in ("diagonal", "mirror"))
    assert b.objective == pytest.approx(a.objective, rel=1e-7)
    np.testing.assert_allclose(b.F, a.F, rtol=1e-6)
    quarter = solve_program(conic_discrete.build(r, theta, "quarter"), n, Bi, U, 1e-9)
    assert abs(quarter.F[1] - a.F[1]) > 1e-4 * abs(a.F[1])  # the rules differ: not trivial


def test_transverse_solution_is_fore_aft_symmetric_on_the_full_circle() -> None:
    """A delta = pi/2 solve reports its fields and yield surface on theta in [0, pi]: u odd,
    v, gammadot and r_y even about pi/2, the wall data held on the whole circle."""
    sol = _solve(1.0, 10.0, 0.5 * math.pi)
    assert sol.converged, sol.reason
    assert sol.grid["fore_aft"] and sol.grid["quadrature"] == conic.FORE_AFT_QUADRATURE
    assert sol.theta[0] == 0.0 and sol.theta[-1] == pytest.approx(math.pi)
    np.testing.assert_allclose(sol.u, -sol.u[:, ::-1], atol=1e-12)
    for field in (sol.v, sol.gammadot, sol.tau):
        np.testing.assert_allclose(field, field[:, ::-1], atol=1e-12)
    np.testing.assert_allclose(sol.r_yield, sol.r_yield[::-1], rtol=1e-12)
    assert np.allclose(sol.v[0], -np.sin(sol.theta))
    assert sol.u.shape == (sol.r.size, sol.theta.size)


def test_deep_window_converges_to_the_linear_law() -> None:
    """n = 1/2, Bi = 4096, delta = 2e-7 (s = alpha_n Bi^(2/(n+1)) delta = 0.17): tan delta_f =
    Fx/Fz tends to s/2 ((A16), figure 8) monotonically under refinement. Fx carries 1e-8 of
    D here; at a duality gap of 1e-9 the 24^2, 32^2, 40^2 ratios were 1.043, 0.984, 0.910."""
    n, Bi, delta = 0.5, 4096.0, 2e-7
    half_s = 0.5 * alpha_n(n) * Bi ** (2.0 / (n + 1.0)) * delta
    ratio = []
    for k in (24, 32, 40):
        sol = _solve(n, Bi, delta, resolution=k)
        assert sol.converged, sol.reason
        ratio.append(sol.Fx / sol.Fz / half_s)
    assert ratio[0] > ratio[1] > ratio[2] > 1.0
    assert ratio[2] == pytest.approx(1.0, abs=0.03)


@pytest.mark.parametrize("n, Bi, delta, R", [(1.0, 64.0, 0.01, 3.4), (1.0, 100.0, 0.05, 3.9),
                                          (2.0, 256.0, 0.02, 3.0)])
def test_plain_tolerance_suffices_where_sigma_is_large(n, Bi, delta, R) -> None:
    """Where Fx carries sigma = |Fx sin delta| / D >= SIGMA_TIGHT of the dissipation, the
    plain tolerance gives the Fx of a duality gap of WINDOW_GAP_TOL (24^2 on a fixed R),
    and solve() does not ask for the tight gap."""

    U = (math.sin(delta), math.cos(delta))
    tol = conic.DEFAULT_TOL if n == 1.0 else conic.DEFAULT_TOL_POWER
    disc = conic.discretise(n, Bi, R, conic.PRESETS["coarse"], U)
    plain = solve_program(disc, n, Bi, U, tol)
    tight = solve_program(disc, n, Bi, U, tol, conic.WINDOW_GAP_TOL)
    assert tight.gap_tol == conic.WINDOW_GAP_TOL
    D = float(np.sum(disc.weight * (tight.gammadot ** (n + 1.0) + Bi * tight.gammadot)))
    assert abs(tight.F[0] * U[0]) / D >= conic.SIGMA_TIGHT
    assert plain.F[0] == pytest.approx(tight.F[0], rel=3e-5)
    assert _solve(n, Bi, delta).grid["clarabel_tol"][1] is None


def test_quadratic_window_solve_reaches_the_tight_gap() -> None:
    """n = 1, Bi = 100, delta = 1e-3 (sigma = 5e-4): the tight gap is asked for and, with
    iterative refinement from the start, reached on the 24^2 grid (without it Clarabel
    stalls at a primal residual of ~1e-3 and falls back to the plain tolerance)."""
    sol = _solve(1.0, 100.0, 1e-3)
    assert sol.converged, sol.reason
    assert sol.grid["clarabel_tol"][1] == conic.WINDOW_GAP_TOL
    assert sol.grid["clarabel_gap_tol"][0] == conic.WINDOW_GAP_TOL


def test_outer_radius_hugs_the_window_sheath() -> None:
    """n = 1, Bi = 362, delta = 6.72e-4 (s = 2.2, mid-window): the yielded zone is the
    axial sheath (r_y = 1.09 on every grid), so R - 1 is refitted to MARGIN (r_y - 1)
    and Fx converges under refinement (24^2 -> 48^2 within 2 %). With the probe's R
    (2.85) the 40^2 and 64^2 values were 6 % apart and 13 % above the limit."""
    sols = [_solve(1.0, 362.03867196751236, 6.72e-4, resolution=k) for k in (24, 48)]
    for sol in sols:
        assert sol.converged, sol.reason
        assert sol.grid["R"] - 1.0 <= conic.SHRINK * conic.MARGIN * (sol.r_yield.max() - 1.0)
    assert sols[1].Fx == pytest.approx(sols[0].Fx, rel=0.02)
    assert abs(sols[1].Fx) < abs(sols[0].Fx)


def test_force_angle_does_not_overshoot_at_the_window_edge() -> None:
    """n = 1/2, Bi = 4096: across the window's outer edge (s = alpha_n Bi^(2/(n+1)) delta =
    4.3 ... 50) |Fx/Fz| rises monotonically to its plateau (figure 8), within the solutions'
    own error bars (at n = 1/2 and Bi >= 4096 no grid finer than the default's can be solved
    there, docs/validation.md; a single coarse grid there moves by 10 % when its nodes move
    by an ulp).
    With R set from the probe's thin sheath (R = 1.01) delta = 1.15e-5 gave 4.38 against
    2.16-2.18 around it."""
    deltas = (5.09101057817814e-06, 1.1486983549970341e-05, 2.5918388707121715e-05,
              5.848035476425729e-05)
    sols = [_solve(0.5, 4096.0, d, resolution="default") for d in deltas]
    ratio = [abs(s.Fx / s.Fz) for s in sols]
    bar = [r * (s.Fx_error / abs(s.Fx) + s.Fz_error / abs(s.Fz)) for r, s in zip(ratio, sols,
                                                                                 strict=True)]
    assert all(r2 + e2 >= r1 - e1 for r1, r2, e1, e2 in zip(ratio, ratio[1:], bar, bar[1:],
                                                            strict=False)), (ratio, bar)
    assert max(ratio) < 2.4


def test_richardson_extrapolates_only_monotone_levels() -> None:
    """f = 1 + h^2 on h = 1, 2, 4 is extrapolated exactly (order 2); its error estimate is
    what the coarser difference 12 predicts for the finest level at the slowest admitted
    order 1.5, 12 / (2^1.5 (2^1.5 - 1)), above the correction 1; f = 1 + h on h = 1, 2, 4
    (order 1, below ORDER_RANGE) is extrapolated at the clipped order but its error bar is
    the first-order correction, which bounds the true error; monotone levels whose last
    difference did not shrink are extrapolated from it at the slowest admitted order, with
    an error estimate that reaches every level, and the same holds continuously on either
    side of a last difference equal to the coarser one; a sequence that is not monotone is
    returned unextrapolated with the spread of its levels as its error estimate."""
    value, order, error = conic.richardson(np.array([2.0, 5.0, 17.0]))
    slow = 2.0 ** conic.ORDER_RANGE[0]
    assert (value, order, error) == pytest.approx((1.0, 2.0, 12.0 / (slow * (slow - 1.0))))
    value, order, error = conic.richardson(np.array([2.0, 3.0, 5.0]))
    assert order == conic.ORDER_RANGE[0]
    assert error == pytest.approx(1.0) and error >= abs(value - 1.0)
    value, order, error = conic.richardson(np.array([1.0, 1.1, 0.95]))
    assert value == 1.0 and math.isinf(order) and error == pytest.approx(0.15)
    levels = np.array([1.0, 1.2, 1.3])
    value, order, error = conic.richardson(levels)
    assert value == pytest.approx(1.0 - 0.2 / (slow - 1.0)) and order == conic.ORDER_RANGE[0]
    assert error == pytest.approx(np.max(np.abs(levels - value)))
    below = conic.richardson(np.array([1.0, 1.2, 1.4 - 1e-9]))
    above = conic.richardson(np.array([1.0, 1.2, 1.4 + 1e-9]))
    assert below[0] == pytest.approx(above[0], abs=1e-8)


def test_extrapolated_dissipation_keeps_the_energy_identity() -> None:
    """The default preset's D, F satisfy D = -F.U to the finest grid's energy gap (each
    level satisfies it, and D takes F's Richardson correction), while D differs from the
    finest level's; extrapolated on its own, D missed -F.U by more than the gap."""
    delta = 0.6
    sol = _solve(1.0, 10.0, delta, resolution="default")
    assert sol.converged, sol.reason
    assert None not in sol.grid["richardson_orders"]
    D_fine = sol.grid["levels"][0][3]
    residual = abs(sol.D + sol.Fx * math.sin(delta) + sol.Fz * math.cos(delta))
    assert residual <= 1.001 * sol.energy_gap * D_fine + 1e-12 * D_fine
    assert abs(sol.D - D_fine) > 100 * sol.energy_gap * D_fine


def test_far_field_axial_drag_against_the_exact_solution() -> None:
    """n = 2, Bi = 2^-9.5, delta = 0: the program on the default preset's finest grid (40^2,
    R from the probe: the plug radius is 27) against (A8), 0.11 % off."""
    n, Bi = 2.0, 2.0**-9.5
    sol = _solve(n, Bi, 0.0, resolution=40)
    exact = axial.axial_solution(n, Bi).Fz
    assert sol.Fz == pytest.approx(exact, rel=2e-3)


@pytest.mark.parametrize(("n", "Bi"), [(0.5, 5792.618751480198), (2.0, 2.0**-9.5)])
def test_presets_return_the_exact_axial_solution_at_delta_zero(n: float, Bi: float) -> None:
    """delta = 0 is one-dimensional and solved exactly by (A7)-(A8); at n = 1/2, Bi = 2^12.5
    the full program's levels are refuted by the nested-level check even after the tighter
    re-solve, so every preset returns (A8) there, certified by its overlap solve."""
    sol = _solve(n, Bi, 0.0, resolution="default")
    exact = axial.axial_solution(n, Bi)
    assert sol.converged, sol.reason
    assert (sol.Fx, sol.Fz, sol.Fx_error, sol.Fz_error) == (0.0, exact.Fz, 0.0, 0.0)
    assert np.allclose(sol.r_yield, exact.r_p)


def test_grid_convergence_order() -> None:
    """An oblique case converges at an observed order of at least 1.3 in Fx and Fz.

    (Plain solves, no extrapolation; the yield surfaces cut cells, so the order lies
    between 1 and 2: 1.4-1.8 measured.)"""
    sols = [_solve(1.0, 10.0, math.pi / 4, resolution=k) for k in (12, 24, 48)]
    for name in ("Fx", "Fz"):
        f = [getattr(s, name) for s in sols]
        order = math.log2(abs(f[0] - f[1]) / abs(f[1] - f[2]))
        assert order >= 1.3, (name, f, order)


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_azimuthal_order_on_a_smooth_flow(n: float) -> None:
    """The scheme is second order in theta: on the power-law flow (Bi = 1e-9: the stress
    is far above Bi everywhere within R, so there is no plug and the solution is smooth)
    Fx converges at an observed order of 2 under azimuthal
    refinement alone (16 radial cells, 8, 16, 32 azimuthal ones on R = 5; 1.99-2.02
    measured). Near pi/2 at large Bi the observed azimuthal order is far lower on such
    grids: that is the viscoplastic solution's, not the discretisation's (docs/validation.md
    item 13)."""
    U = (math.sin(1.2), math.cos(1.2))
    Bi = 1e-9
    f = [solve_program(conic.discretise(n, Bi, 5.0, {**conic._spec(16), "ntheta": m}, U),
                       n, Bi, U, 1e-10, refine=True).F[0] for m in (8, 16, 32)]
    order = math.log2(abs(f[0] - f[1]) / abs(f[1] - f[2]))
    assert 1.8 <= order <= 2.2, (f, order)


def test_plastic_transverse_limit() -> None:
    """At delta = pi/2, Fx/Bi falls towards -4(pi + 2 sqrt 2) as Bi grows (A.3, §3.2)."""
    ratios = [-_solve(1.0, Bi, 0.5 * math.pi).Fx / Bi for Bi in (10.0, 100.0, 1000.0)]
    assert ratios[0] > ratios[1] > ratios[2] > FX_PLASTIC * 0.99
    assert ratios[2] == pytest.approx(FX_PLASTIC, rel=0.05)


def test_linear_tilt_response() -> None:
    """n = 1, delta -> 0: Fx/delta matches the semi-analytic 1D Stokes problem (A.2)."""
    delta = 1e-5
    exact = axial.transverse_linear_response(1.0, 10.0)
    f = [_solve(1.0, 10.0, delta, resolution=k).Fx / delta for k in (24, 48)]
    assert abs(f[1] - exact) < abs(f[0] - exact)
    assert f[1] == pytest.approx(exact, rel=0.015)


@pytest.mark.parametrize("n", [0.5, 1.0])
def test_window_law_trend(n: float) -> None:
    """In the window Fx/delta approaches -alpha_n pi Bi^((n+3)/(n+1)) as Bi grows (2.9)-(2.10)."""
    ratio = []
    for Bi in (30.0, 300.0, 3000.0):
        delta = 0.05 * Bi ** (-2.0 / (n + 1.0))
        sol = _solve(n, Bi, delta)
        assert sol.converged, sol.reason
        ratio.append(sol.Fx / (-alpha_n(n) * math.pi * Bi ** ((n + 3) / (n + 1)) * delta))
        assert sol.Fz == pytest.approx(axial.axial_solution(n, Bi).Fz, rel=3e-3)
    errors = [abs(x - 1.0) for x in ratio]
    assert errors[0] > errors[1] > errors[2], ratio


def test_powerlaw_axial_limit() -> None:
    """n < 1, delta = 0: Fz -> -2 pi (1/n - 1)^n as Bi -> 0 (2.8). At Bi = 1e-3 (plug
    radius 1007) the program on a plain 96^2 grid, on the R the probe chose, is within
    conic.TAIL_SHARE, the share of the power R may leave out, of the exact axial force
    (A7)-(A8)."""
    limit = float(powerlaw_axial_force(0.5))
    sols = [_solve(0.5, Bi, 0.0, resolution=24) for Bi in (1e-1, 1e-2, 1e-3)]
    errors = [abs(s.Fz / limit - 1.0) for s in sols]
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.03
    default = _solve(0.5, 1e-3, 0.0, resolution=96)
    assert default.Fz == pytest.approx(axial.axial_solution(0.5, 1e-3).Fz, rel=conic.TAIL_SHARE)


def test_presets_and_radii() -> None:
    """Presets are well formed; the radial grid clusters at the wall as asked."""
    assert set(conic.PRESETS) == {"coarse", "default", "paper", "p2"}
    r = conic.radii(32, 4.0, 0.01)
    assert r[0] == 1.0 and r[-1] == pytest.approx(4.0)
    assert 4096 * math.log(conic.radii(4096, 4.0, 0.01)[1]) == pytest.approx(0.01, rel=1e-2)
    assert np.all(np.diff(r, 2) > 0)
    assert np.allclose(conic.radii(64, 4.0, 0.01)[::2], r)


@pytest.mark.parametrize(("n", "Bi", "delta"), [(1.0, 10.0, math.pi / 4), (2.0, 3.0, 0.5)])
def test_agrees_with_alg2(n: float, Bi: float, delta: float) -> None:
    """conic and alg2 agree within 0.2% in Fx and Fz.

    The discretisations differ (finite differences on a staggered polar grid with
    Richardson extrapolation here, Hermite elements x Fourier modes there), so each
    runs where it is close to converged at these moderate Bi: conic at its
    ``default`` preset, alg2 at ``coarse`` (within 0.02% of its ``default`` here).
    """
    pytest.importorskip("vpswim.cylinder.alg2")
    mine = solve_cylinder(n, Bi, delta, method="conic", resolution="default")
    ref = solve_cylinder(n, Bi, delta, method="alg2", resolution="coarse")
    assert mine.converged and ref.converged
    assert mine.Fx == pytest.approx(ref.Fx, rel=2e-3)
    assert mine.Fz == pytest.approx(ref.Fz, rel=2e-3)


def test_warm_start_skips_probe() -> None:
    """A neighbouring solution sets R (no probe solve) without moving the forces."""
    cold = _solve(1.0, 10.0, 0.8)
    warm = solve_cylinder(1.0, 10.0, 0.8, method="conic", resolution="coarse",
                          warm_start=_solve(1.0, 10.0, 0.7))
    assert warm.grid["solves"] < cold.grid["solves"]
    assert warm.Fx == pytest.approx(cold.Fx, rel=3e-3)
    assert warm.Fz == pytest.approx(cold.Fz, rel=3e-3)


def test_outer_radius_grows_past_a_weak_yielded_zone() -> None:
    """n = 1/2, Bi = 1024 in the window (delta = 1e-4): the probe sees only the thin axial
    annulus (r_y ~ 1.02), but the transverse flow yields out to r ~ 2; R must grow until
    the yielded zone lies inside it (a table point the workflow could not certify)."""
    sol = _solve(0.5, 1024.0, 1e-4)
    assert sol.converged, sol.reason
    R = sol.grid["R"]
    assert np.isfinite(sol.r_yield).all() and sol.r_yield.max() < R
    assert sol.r_yield.max() > 1.5  # beyond the axial plug radius (A7)
    assert axial.plug_radius(0.5, 1024.0) < 1.05
    assert sol.D == pytest.approx(-(sol.Fx * math.sin(1e-4) + sol.Fz * math.cos(1e-4)),
                                  rel=1e-5)


def test_stall_callback_stops_only_a_stalled_iterate_below_its_limit() -> None:
    """The callback fires once the gap is below the limit and has not halved in
    STALL_ITERATIONS iterations, never while the gap still falls or is above the limit."""
    def info(gap: float, res: float = 1e-12) -> SimpleNamespace:
        return SimpleNamespace(gap_rel=gap, res_primal=res, res_dual=res)

    falling = conic_program._stall_callback(1e-6)
    assert not any(falling(info(10.0 ** -k)) for k in range(1, 12))
    high = conic_program._stall_callback(1e-6)
    assert not any(high(info(1e-5)) for _ in range(10))
    infeasible = conic_program._stall_callback(1e-6)
    assert not any(infeasible(info(1e-7, res=1e-5)) for _ in range(10))
    stalled = conic_program._stall_callback(1e-6)
    fired = [stalled(info(g)) for g in (1e-3, 1e-5, 3e-7, 2.9e-7, 2.8e-7, 2.7e-7, 2.6e-7)]
    assert fired == [False] * 6 + [True]


def test_stalled_solve_matches_a_tight_one() -> None:
    """n = 2, Bi = 0.25, delta = 0.157 on 40^2: Clarabel reaches a gap of 3e-7 in ~17
    iterations and then creeps; the stall stop ends it within a few iterations, and its
    forces agree with a solve driven to the tight gap (no early stop) to 1e-5."""
    n, Bi, delta = 2.0, 0.25, 0.157
    U = (math.sin(delta), math.cos(delta))
    disc = conic.discretise(n, Bi, 7.923, conic._spec(40), U)
    stopped = conic_program.solve_program(disc, n, Bi, U, 1e-8)
    tight = conic_program.solve_program(disc, n, Bi, U, 1e-8, gap_tol=1e-13)
    assert stopped.status == conic_program.STALLED and stopped.iterations < 30
    assert stopped.gap <= conic_program.STALL_FACTOR * 1e-8
    assert stopped.F == pytest.approx(tight.F, rel=1e-5)
    assert tight.iterations > stopped.iterations


def test_stalled_tight_quadratic_solve_matches_the_crept_one(monkeypatch) -> None:
    """n = 1, Bi = 1000, delta = 1e-3 (24^2, R = 3.318), gap driven to 1e-13: Clarabel reaches
    ~1e-10 in ~20 iterations, then creeps (78 in all); stopped once stalled below
    TIGHT_STALL_GAP, its forces agree with the crept solve's to 1e-6."""
    n, Bi, delta = 1.0, 1000.0, 1e-3
    U = (math.sin(delta), math.cos(delta))
    disc = conic.discretise(n, Bi, 3.318, conic._spec(24), U)
    stopped = conic_program.solve_program(disc, n, Bi, U, 1e-8, gap_tol=1e-13)
    limit = conic_program.TIGHT_STALL_GAP[n]
    monkeypatch.setattr(conic_program, "TIGHT_STALL_GAP", {})
    crept = conic_program.solve_program(disc, n, Bi, U, 1e-8, gap_tol=1e-13)
    assert stopped.status == conic_program.STALLED and stopped.iterations < 40
    assert crept.status != conic_program.STALLED and crept.iterations > 50
    assert stopped.gap <= limit
    assert stopped.F == pytest.approx(crept.F, rel=1e-6)


def test_axial_force_near_perpendicular_motion_agrees_with_alg2() -> None:
    """n = 1, Bi = 32, delta = 1.418: the small axial flow shears across the wall layer (A9),
    so Fz needs that layer resolved. With a wall fraction of 0.15 the default preset's Fz
    was 4.1 % off ALG2 (whose coarse and default presets agree to 0.1 % here); now < 1.5 %."""
    n, Bi, delta = 1.0, 32.0, 1.4184856238176857
    sol = _solve(n, Bi, delta, resolution="default")
    ref = solve_cylinder(n, Bi, delta, method="alg2", resolution="coarse")
    assert sol.converged and ref.converged
    assert sol.Fz == pytest.approx(ref.Fz, rel=1.5e-2)
    assert sol.Fx == pytest.approx(ref.Fx, rel=2e-3)


def test_yield_surface_past_the_last_node_counts_as_reaching_R() -> None:
    """r_y is clipped to R where the yield surface extrapolates past the last node: that
    zone reaches R (NaN: the last node itself is yielded), and only r_y < R is inside."""
    disc = SimpleNamespace(r=np.array([1.0, 2.0, 3.0]))
    inside = np.array([2.5, 2.9])
    assert conic._Level(disc=disc, res=None, r_y=inside, drawn=inside, D=1.0).inside
    for r_y in ([2.5, 3.0], [2.5, np.nan]):
        assert not conic._Level(disc=disc, res=None, r_y=np.array(r_y), drawn=inside, D=1.0).inside
        assert not conic._Level(disc=disc, res=None, r_y=inside, drawn=np.array(r_y), D=1.0).inside


def test_far_yield_surface_stays_inside_the_domain() -> None:
    """n = 1/2, Bi = 2^-10, delta = 2.98e-4: the seventh default table certified this point
    with its yield surface clipped at R = 1479 (validation's consistency.domain); R must grow
    past it."""
    sol = _solve(0.5, 2.0**-10, 0.0002977241047204442, resolution="default")
    assert sol.converged, sol.reason
    assert np.nanmax(sol.r_yield) < sol.grid["R"]


def test_window_edge_band_refines_the_radial_grid() -> None:
    """n = 1, Bi = 724, delta = 6.72e-4 (s = 4.4, just past the window's edge): with 40 radial
    cells the default grid yields a spurious outer zone and overestimates |Fx| by 4 % with an
    error estimate of 0.6 %; with EDGE_RADIAL times the cells it is within its error estimate
    of a plain 120 x 40 solve on the same R, and its yielded zone ends inside R. (Where a
    weakly yielded outer zone ends is not asserted: the interior-point iterate leaves
    gdot ~ tol in plugs, and that radius moves with the machine's floating point.)"""
    from vpswim.asymptotics.cylinder import window_coordinate

    n, Bi, delta = 1.0, 724.0773439350247, 6.717628731734538e-4
    s = float(window_coordinate(delta, n, Bi))
    assert conic.S_EDGE < s < conic.EDGE_BAND * conic.S_EDGE
    sol = _solve(n, Bi, delta, resolution="default")
    assert sol.converged, sol.reason
    assert sol.grid["nr"] == conic.EDGE_RADIAL * conic.PRESETS["default"]["nr"]
    U = (math.sin(delta), math.cos(delta))
    disc = conic.discretise(n, Bi, sol.grid["R"], conic._spec(40) | {"nr": 120}, U)
    ref = solve_program(disc, n, Bi, U, conic.DEFAULT_TOL, conic.WINDOW_GAP_TOL)
    assert abs(sol.Fx - ref.F[0]) < sol.Fx_error
    assert np.all(sol.r_yield < sol.grid["R"])


def test_outer_yield_radius_survives_the_solves_last_bits() -> None:
    """The case of the weak outer zone above, on 40 radial cells and the probe's R = 2.637: at
    Clarabel's tolerance 1e-8 and 1e-7 (a stand-in for another machine's floating point) the
    pointwise rule put max r_y at 1.92 and 1.11, half of R - 1 apart; the dissipation beyond
    r_y moves with the iterate continuously, and so does r_y."""
    n, Bi, delta, R = 1.0, 724.0773439350247, 6.717628731734538e-4, 2.637
    U = (math.sin(delta), math.cos(delta))
    r_y = [float(np.nanmax(conic._run(n, Bi, U, R, conic._spec(40), (tol, None, None)).r_y))
           for tol in (1e-8, 1e-7)]
    assert all(1.0 < r < R for r in r_y)
    assert abs(r_y[0] - r_y[1]) < 0.1 * (R - 1.0)


def test_window_edge_band_leaves_shear_thinning_grids_alone() -> None:
    """At n = 1/2 the band rule is off (the finer radial grids change mechanism there):
    n = 1/2, Bi = 362, delta = 1.32e-4 (s = 4.4) keeps the preset's radial cells."""
    from vpswim.asymptotics.cylinder import window_coordinate

    n, Bi, delta = 0.5, 2.0**8.5, 1.3195079107728935e-4
    assert conic.S_EDGE < float(window_coordinate(delta, n, Bi)) < conic.EDGE_BAND * conic.S_EDGE
    assert _solve(n, Bi, delta).grid["nr"] == conic.PRESETS["coarse"]["nr"]


@pytest.mark.parametrize("n", [0.5, 1.0, 2.0])
def test_deep_window_is_the_linear_response_checked_in_the_overlap(n: float) -> None:
    """Below the overlap angle delta_c the preset returns Fx = delta L(n, Bi) (App. A.2) and
    Fz to second order in delta (vpswim.cylinder.window_axial); the row's overlap solve (at
    s = S_CANDIDATE where accepted, else S_OVERLAP) agrees with delta_c L to the default
    preset's accuracy (~1 % in the deep window) plus the O(s^2) departure there, and with
    the second-order Fz within its own bar; the
    error bars shrink as (delta / delta_c)^2 (beside the Ritz error of the delta^2 term)."""
    from vpswim.cylinder import linear_window

    Bi = 16.0
    L = axial.transverse_linear_response(n, Bi)
    deep = [conic.solve(n, Bi, linear_window.overlap_angle(n, Bi) / k) for k in (4.0, 40.0)]
    assert all(s.converged and s.grid["linear_response"] for s in deep)
    # the row's overlap: the candidate angle where it was accepted, else delta_c
    d_c = deep[0].grid["delta_overlap"]
    assert d_c in (linear_window.overlap_angle(n, Bi),
                   linear_window.overlap_angle(n, Bi, linear_window.S_CANDIDATE))
    assert deep[0].Fx == pytest.approx(L * deep[0].delta, rel=1e-12)
    assert deep[0].Fz > axial.axial_solution(n, Bi).Fz  # the tilt lowers |Fz|
    assert abs(deep[0].grid["overlap_Fx"] / (L * d_c) - 1.0) < 0.02
    second_order = linear_window.axial_force(n, Bi, d_c)[0]
    assert abs(deep[0].grid["overlap_Fz"] - second_order) <= deep[0].grid["overlap_Fz_error"]
    assert deep[0].Fx_error < 0.01 * abs(deep[0].Fx)
    ratio = (deep[1].Fx_error / abs(deep[1].Fx)) / (deep[0].Fx_error / abs(deep[0].Fx))
    assert ratio == pytest.approx(0.01, rel=1e-6)
    remainder = [(s.Fz_error - linear_window.axial_force(n, Bi, s.delta)[1]) / abs(s.Fz)
                 for s in deep]
    assert remainder[1] / remainder[0] == pytest.approx(0.01, rel=1e-6)
    assert deep[0].D == pytest.approx(-(deep[0].Fx * math.sin(deep[0].delta) + deep[0].Fz
                                        * math.cos(deep[0].delta)), rel=1e-14)


def test_the_candidate_overlap_is_accepted_only_within_its_own_bars() -> None:
    """``linear_window.accepts`` takes the candidate full solve as the overlap only where
    both departures from the linear response lie within its own relative error estimates:
    a solve (bars of 1 %) moved onto delta L and Fz_2 is accepted, one moved twice its F_x
    bar off delta L is not, nor is an unconverged one or one without an error estimate
    (the ``coarse`` preset's)."""
    import dataclasses

    from vpswim.cylinder import linear_window

    n, Bi = 1.0, 16.0
    delta_a = linear_window.overlap_angle(n, Bi, linear_window.S_CANDIDATE)
    sol = conic.solve(n, Bi, delta_a, resolution="coarse")
    assert sol.converged and math.isnan(sol.Fx_error)
    assert not linear_window.accepts(n, Bi, sol)
    Fx, Fz = delta_a * axial.transverse_linear_response(n, Bi), linear_window.axial_force(
        n, Bi, delta_a)[0]
    on = dataclasses.replace(sol, Fx=Fx, Fz=Fz, Fx_error=0.01 * abs(Fx),
                             Fz_error=0.01 * abs(Fz))
    assert linear_window.departures(n, Bi, on) == pytest.approx((0.0, 0.0), abs=1e-12)
    assert linear_window.accepts(n, Bi, on)
    off = dataclasses.replace(on, Fx=1.02 * Fx)
    assert not linear_window.accepts(n, Bi, off)
    assert not linear_window.accepts(n, Bi, dataclasses.replace(on, converged=False))


def test_the_row_overlap_follows_the_verdict_on_the_candidate(monkeypatch) -> None:
    """Between delta_c (s = S_OVERLAP) and the candidate delta_a (s = S_CANDIDATE) the
    preset returns the linear response on the candidate overlap where ``accepts`` takes it,
    and the full program where it does not; below delta_c the linear response rests on
    the accepted overlap, else on the full solve at delta_c."""
    from vpswim.cylinder import linear_window

    n, Bi = 1.0, 16.0
    d_c = linear_window.overlap_angle(n, Bi)
    d_a = linear_window.overlap_angle(n, Bi, linear_window.S_CANDIDATE)
    assert d_c < d_a
    for verdict, overlap in ((True, d_a), (False, d_c)):
        conic._overlap.cache_clear()
        monkeypatch.setattr(linear_window, "accepts", lambda *args, v=verdict: v)
        between = conic.solve(n, Bi, math.sqrt(d_c * d_a))
        assert bool(between.grid.get("linear_response")) is verdict
        below = conic.solve(n, Bi, 0.5 * d_c)
        assert below.grid["linear_response"] and below.grid["delta_overlap"] == overlap
    conic._overlap.cache_clear()


def test_a_refuted_level_is_re_solved_and_then_not_certified(monkeypatch) -> None:
    """The default's levels are checked by the discrete minimum principle: at an ordinary
    point no level is refuted; a finest level pushed off its minimiser (every solve of it
    perturbed) is re-solved tighter, and when it is still above the prolonged coarser levels
    the point is not certified and says why."""
    sol = _solve(1.0, 10.0, 0.6, resolution="default")
    assert sol.converged and sol.grid["refutation"] <= 0.0
    real = conic.solve_program

    def perturbed(disc, *args, **kwargs):
        res = real(disc, *args, **kwargs)
        if disc.r.size - 1 == conic.PRESETS["default"]["nr"]:
            res.y = res.y + 0.05 * np.max(np.abs(res.y))
        return res

    monkeypatch.setattr(conic, "solve_program", perturbed)
    bad = _solve(1.0, 10.0, 0.6, resolution="default")
    assert bad.grid["refutation"] > 0.0
    assert not bad.converged and "refuted" in bad.reason
    assert bad.grid["solves"] > sol.grid["solves"]


@pytest.mark.parametrize(("n", "Bi", "delta"), [(1.0, 4096.0, 1.15e-5), (2.0, 2048.0, 2.98e-4)])
def test_window_fz_carries_the_axial_defect(n: float, Bi: float, delta: float) -> None:
    """In the window above the overlap (s ~ 0.4) the yielded zone is the axial sheath, and
    the levels' F_z err by their grids' error in the axial drag, a staircase in where the
    nodes fall against the yield surface r_p of (A8) that Richardson cannot see. With the
    axial defect taken out, F_z is within its bar of the second-order value
    (window_axial.axial_force, off by O(s^2) of its delta^2 term) and four times closer to
    it than without (measured: 19 and 11)."""
    sol = conic.solve(n, Bi, delta)
    assert sol.converged, sol.reason
    defect = sol.grid["Fz_axial_defect"]
    assert defect != 0.0
    second_order, term = window_axial.axial_force(n, Bi, delta)
    s = float(window_coordinate(delta, n, Bi))
    off = abs(sol.Fz - second_order)
    assert off <= sol.Fz_error + s**2 * abs(term)
    assert off <= 0.25 * abs(sol.Fz + defect - second_order)


def test_a_transverse_yielded_zone_is_not_the_sheath() -> None:
    """At delta = pi/4, Bi = 64 the transverse flow yields out to r ~ 3, far past the axial
    sheath r_p = 1.18 of (A8): F_z carries no axial defect there."""
    sol = conic.solve(1.0, 64.0, math.pi / 4)
    assert sol.converged, sol.reason
    assert sol.grid["Fz_axial_defect"] == 0.0
    assert np.nanmax(sol.r_yield) - 1.0 > conic.SHEATH * (axial.plug_radius(1.0, 64.0) - 1.0)


def test_at_low_bingham_number_the_sheath_radius_alone_does_not_decide() -> None:
    """At Bi = 0.35, delta = 0.2 (n = 2) the transverse flow yields a zone as wide as the
    axial sheath (the stresses of both decay as 1/r), but it carries a fifth of the
    dissipation: the axial drag's grid error does not carry over (taking it out moved F_z
    80 times further from a 160^2 reference), and no defect is applied."""
    n, Bi, delta = 2.0, 2.0**-1.5, 0.2
    sol = conic.solve(n, Bi, delta)
    assert sol.converged, sol.reason
    assert abs(sol.Fx * math.sin(delta)) > conic.SIGMA_TIGHT * sol.D
    assert sol.grid["Fz_axial_defect"] == 0.0
