"""The fast exact method: a conic interior-point solve of the minimum principle (App. A.1).

The velocity minimises J = int [gdot^(n+1)/(n+1) + Bi gdot] dA over
divergence-free fields with the wall data of App. A.1 (plugs exactly rigid, no
regularisation). :mod:`vpswim.cylinder.conic_discrete` discretises it with a
streamfunction and the axial velocity on a graded polar grid,
:mod:`vpswim.cylinder.conic_program` hands it to Clarabel, and the drag is
F = -dJ*/dU from the duals, so the energy identity D = -F.U holds at the
discrete optimum (``energy_gap`` measures how well the solver reached it).

The outer radius R is chosen from the solution: a 16 x 16 probe solve (R grown
four-fold while the yielded zone reaches it) locates the outer yield radius r_y,
and the production grid ends at 1 + MARGIN (max r_y - 1) (R - 1 grown GROW-fold and
re-solved while its yielded zone still reaches R, and refitted once to the production
grid's own r_y where the probe's was more than SHRINK times too wide). The probe is the
same for every preset, so grids of one case at different resolutions share one mapping
(unless the refit moves R), and the ``default`` and ``paper`` presets
Richardson-extrapolate F from three of them (and D through D = -F.U). Where the flow
is the axial sheath perturbed (the reorientation window) F_z's error is mostly the
grid's error in the axial drag, which (A8) gives exactly on every level: the extrapolated
F_z is corrected by it, and its error bar grows by the correction (:func:`axial_defect`).
The radial grid is uniform in log r with tanh clustering at the wall so that
the viscous wall layer of thickness Bi^(-1/(n+1)) (A9) holds a fraction
:func:`wall_fraction` of the radial cells; just past the window's edge (EDGE_BAND) the
presets have twice the radial cells for n >= 1. At delta = pi/2 the grid is the fore-aft half
theta in [0, pi/2] (FORE_AFT_QUADRATURE).
"""

from __future__ import annotations

import functools
import logging
import math
import time
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from vpswim._checks import require_choice, require_range
from vpswim.asymptotics.cylinder import axial_plug_radius_thin_gap, window_coordinate
from vpswim.cylinder import axial, conic_p2, linear_window, nesting, window_axial, yield_surface
from vpswim.cylinder.conic_discrete import Discretisation, build, restrict, unfold
from vpswim.cylinder.conic_program import SOLVED, ConicResult, solve_program
from vpswim.cylinder.solution import CylinderSolution
from vpswim.rheology import dissipation as dissipation_density

log = logging.getLogger(__name__)

# Each constant's measurement is in docs/solver.md and the benchmark named beside it.

#: Share of the radial cells in a thin wall layer (A9), :func:`wall_fraction`; F_z near
#: delta = pi/2 needs the layer resolved (benchmarks/axial_near_perpendicular.py).
WALL_FRACTION = 0.3
#: Quadrature rule of :mod:`vpswim.cylinder.conic_discrete`: half the cones of "quarter",
#: forces within 0.02 % of it (benchmarks/cylinder.py).
QUADRATURE = "diagonal"
#: The rule of the fore-aft half grid at delta = pi/2: "quarter" is there exactly the full
#: grid's program (tests/test_conic.py); "diagonal" is not, on a half grid.
FORE_AFT_QUADRATURE = "quarter"
#: Richardson extrapolation from three nested grids: the observed order clipped to
#: ORDER_RANGE (benchmarks/preset_accuracy.py); its lower end also floors the error bar
#: (benchmarks/bar_rules.py).
ORDER_RANGE = (1.5, 2.5)
#: Resolution presets: radial and azimuthal (on [0, pi]) cells; ``richardson`` adds the
#: 1/2 and 1/4 grids on the same R (errors: benchmarks/cylinder.py, preset_accuracy.py);
#: ``p2`` is the P2 element of conic_p2 on the default's grids (benchmarks/p2_element.py).
PRESETS: dict[str, dict] = {
    "coarse": {"nr": 24, "ntheta": 24, "wall": WALL_FRACTION, "quadrature": QUADRATURE},
    "default": {"nr": 40, "ntheta": 40, "wall": WALL_FRACTION, "quadrature": QUADRATURE,
                "richardson": True},
    "paper": {"nr": 96, "ntheta": 96, "wall": WALL_FRACTION, "quadrature": QUADRATURE,
              "richardson": True},
    "p2": {"nr": 40, "ntheta": 40, "wall": WALL_FRACTION, "quadrature": "vertex",
           "element": "p2", "richardson": True},
}
#: The probe that locates the outer yield radius, the same for every preset (so that the
#: presets refine one grid); half the wall fraction keeps its cells where r_y is.
PROBE = {"nr": 16, "ntheta": 16, "wall": WALL_FRACTION / 2, "quadrature": QUADRATURE}
#: Outer radius relative to the outer yield radius: R - 1 = MARGIN (r_y - 1).
MARGIN = 1.5
#: Smallest outer radius of the probe (the weakly yielded zone reaches r ~ 2.3).
R_PROBE_MIN = 4.0
#: A quadrature point can be yielded where its stress is within PLUG_TOL of Bi, or its strain
#: rate above GDOT_TOL max(gdot): the iterate's plugs far from a yield surface (stress
#: deficit > 0.1 %) leave gdot ~ tol there, whose sum over a large R can exceed a weak zone's
#: dissipation (benchmarks/yield_radius.py).
PLUG_TOL = 1e-3
GDOT_TOL = 1e-4
#: Beyond the outer yield radius the yielded points dissipate at most TAIL_SHARE of the
#: smaller power component |F_k U_k| (or of D), shared among the rays by angle: a third of
#: the 0.3 % accuracy target (benchmarks/yield_radius.py).
TAIL_SHARE = 1e-3
#: Clarabel's relative gap and feasibility tolerance: DEFAULT_TOL, or DEFAULT_TOL_POWER for
#: n != 1 (rotated cones) at delta < SMALL_DELTA (benchmarks/window_tolerance.py; ten times
#: looser saves 6 % and moves the window's forces by half a bar: tolerance_cost.py).
DEFAULT_TOL = 1e-8
DEFAULT_TOL_POWER = 1e-9
SMALL_DELTA = 0.1
#: The duality gap asked for where the probe's sigma = |Fx sin delta| / D < SIGMA_TIGHT:
#: the iterate's Fx errs by far more than its gap as sigma falls
#: (benchmarks/window_tolerance.py, benchmarks/tight_stall.py).
WINDOW_GAP_TOL = 1e-13
SIGMA_TIGHT = 1e-2
#: Past the window's edge (s > S_EDGE) R is at least R_EDGE, so that the outer transverse
#: mechanism fits; for S_EDGE < s < EDGE_BAND S_EDGE and n >= 1 a preset's radial cells are
#: multiplied by EDGE_RADIAL (benchmarks/window_edge.py).
S_EDGE = 4.0
R_EDGE = 2.0
EDGE_BAND = 2.0
EDGE_RADIAL = 2
#: R is refitted to the production grid's own outer yield radius where the probe's R - 1
#: was more than SHRINK times too wide (the probe can see a zone wider than the sheath).
SHRINK = 2.0
#: Largest energy gap |D + F.U| / D of a certified solution; a larger one is re-solved with
#: a tolerance ten times tighter, down to MIN_TOL.
GAP_TOL = 5e-4
MIN_TOL = 1e-10
#: The yielded zone is the axial sheath (A8) while its outer yield radius r_y has
#: r_y - 1 <= SHEATH (r_p - 1); with sigma < SIGMA_TIGHT, F_z then carries the levels' axial
#: defect (:func:`axial_defect`). benchmarks/axial_defect.py: on the error-bar sample the
#: ratio is at most 1.78 where it is applied (13 points), at least 17 at the 4 other
#: points with sigma < 1e-2 (a transverse zone has opened there).
SHEATH = 2.0
#: While the yielded zone reaches R, R - 1 is multiplied by GROW, at most MAX_GROW times.
GROW = 4.0
MAX_GROW = 6


def radii(nr: int, R: float, slope: float) -> np.ndarray:
    """Radial nodes on [1, R]: log r = L (1 - tanh(k (1 - s)) / tanh k), s = i / nr.

    k is fixed by the wall slope d(log r)/ds = 2 L k / sinh(2 k) = ``slope``
    (k = 0, uniform in log r, if L <= slope), so grids of one (R, slope) and
    different ``nr`` are refinements of one mapping.
    """
    L = math.log(R)
    s = np.linspace(0.0, 1.0, nr + 1)
    if L <= slope:
        return np.exp(L * s)
    k = optimize.brentq(lambda k: 2.0 * L * k / math.sinh(2.0 * k) - slope, 1e-9, 30.0)
    rho = L * (1.0 - np.tanh(k * (1.0 - s)) / math.tanh(k))
    rho[0] = 0.0
    return np.exp(rho)


def wall_layer(n: float, Bi: float) -> float:
    """Thickness of the viscous wall layer, min(1, r_p - 1) with r_p of (A9)."""
    return min(1.0, float(axial_plug_radius_thin_gap(n, Bi)) - 1.0)


def wall_fraction(thin: float, ell: float) -> float:
    """Share of the radial cells inside a wall layer of thickness ell <= 1: ``thin`` for a
    thin layer, falling linearly to thin / 2 at ell = 1."""
    return thin * (1.0 - 0.5 * ell)


def default_tol(n: float, delta: float) -> float:
    """Clarabel's tolerance when none is given: DEFAULT_TOL_POWER for the rotated-cone
    programs (n != 1) at delta < SMALL_DELTA, else DEFAULT_TOL."""
    return DEFAULT_TOL_POWER if n != 1.0 and delta < SMALL_DELTA else DEFAULT_TOL


def discretise(n: float, Bi: float, R: float, spec: dict, U: tuple[float, float]
                ) -> Discretisation:
    """The grid's discretisation, restricted to psi (w) alone for U = (1, 0) ((0, 1)).

    For U = (1, 0) the grid is the fore-aft half theta in [0, pi/2] with the same spacing
    (ntheta / 2 cells, rounded up; :mod:`~vpswim.cylinder.conic_discrete`) and the
    FORE_AFT_QUADRATURE rule.
    """
    ell = wall_layer(n, Bi)
    r = radii(spec["nr"], R, math.log1p(ell) / wall_fraction(spec["wall"], ell))
    if spec.get("element") == "p2":
        return conic_p2.build(r, np.linspace(0.0, np.pi, spec["ntheta"] + 1))
    if U[1] == 0.0:
        half = -(-spec["ntheta"] // 2)
        return build(r, np.linspace(0.0, 0.5 * np.pi, half + 1), FORE_AFT_QUADRATURE,
                     fore_aft=True)
    disc = build(r, np.linspace(0.0, np.pi, spec["ntheta"] + 1), spec["quadrature"])
    if U[0] == 0.0:
        return restrict(disc, "axial")
    return disc


def _nodal(disc: Discretisation, values: np.ndarray) -> np.ndarray:
    """Average quadrature-point values onto their corner nodes."""
    shape = (len(disc.r), len(disc.theta))
    total = np.bincount(disc.corner, weights=values * disc.weight, minlength=shape[0] * shape[1])
    area = np.bincount(disc.corner, weights=disc.weight, minlength=shape[0] * shape[1])
    return (total / np.where(area > 0, area, 1.0)).reshape(shape)


def _yielded(res: ConicResult, Bi: float) -> np.ndarray:
    """Quadrature points that can be yielded: tau >= Bi (1 - PLUG_TOL) or gdot >= GDOT_TOL
    max(gdot)."""
    return (res.tau >= Bi * (1.0 - PLUG_TOL)) | (res.gammadot >= GDOT_TOL * res.gammadot.max())


def _outer_yield(disc: Discretisation, res: ConicResult, n: float, Bi: float,
                 U: tuple[float, float]) -> np.ndarray:
    """Outer yield radius on each ray (:func:`yield_surface.dissipation_yield_radius`):
    beyond it the points of :func:`_yielded` dissipate at most TAIL_SHARE of the smaller
    power component."""
    size = len(disc.r) * len(disc.theta)
    density = disc.weight * dissipation_density(res.gammadot, n, Bi)
    nodal = np.bincount(disc.corner, weights=np.where(_yielded(res, Bi), density, 0.0),
                        minlength=size)
    power = min([abs(f * u) for f, u in zip(res.F, U, strict=True) if f * u != 0.0]
                + [float(density.sum())])
    angle = np.bincount(disc.corner, weights=disc.weight, minlength=size)
    angle = angle.reshape(len(disc.r), -1).sum(axis=0)
    return yield_surface.dissipation_yield_radius(
        disc.r, nodal.reshape(len(disc.r), -1), TAIL_SHARE * power * angle / angle.sum(),
        _nodal(disc, res.gammadot), n)


def _drawn(disc: Discretisation, res: ConicResult, Bi: float) -> np.ndarray:
    """Nodal gdot of the :func:`_yielded` points: the drawn field, whose outer yield radius
    is the drawn surface (:func:`_outer_yield` can lie well inside it where the outer zone
    dissipates next to nothing, as for n < 1 at small Bi). A point's test can flip with the
    iterate's last bits where a weak zone's stress sits at Bi, so that radius, unlike
    :func:`_outer_yield`'s, may differ between machines there."""
    return np.maximum(_nodal(disc, np.where(_yielded(res, Bi), res.gammadot, 0.0)), 0.0)


@dataclass
class _Level:
    """One discrete solve: grid, raw result, outer yield radius (:func:`_outer_yield`, which
    sets R), the drawn one (:func:`_drawn`) and the dissipation."""

    disc: Discretisation
    res: ConicResult
    r_y: np.ndarray
    drawn: np.ndarray
    D: float

    @property
    def inside(self) -> bool:
        """Both yield radii end short of R on every ray (each is NaN where the last node is
        yielded and R where the yield surface extrapolates past it)."""
        R = self.disc.r[-1]
        return bool(np.all(self.r_y < R) and np.all(self.drawn < R))


def dissipation(disc: Discretisation, res: ConicResult, n: float, Bi: float) -> float:
    """D = sum_q a_q (gdot^(n+1) + Bi gdot) of a solve (the dissipation of (A6))."""
    return float(np.sum(disc.weight * dissipation_density(res.gammadot, n, Bi)))


def _run(n: float, Bi: float, U: tuple[float, float], R: float, spec: dict,
         tols: tuple[float, float | None, bool | None]) -> _Level:
    disc = discretise(n, Bi, R, spec, U)
    res = solve_program(disc, n, Bi, U, *tols)
    log.debug("conic R=%.4g %s: F=%s %s in %d it", R, spec, res.F, res.status, res.iterations)
    drawn = yield_surface.outer_yield_radius(disc.r, _drawn(disc, res, Bi), n)
    return _Level(disc, res, _outer_yield(disc, res, n, Bi, U), drawn,
                  dissipation(disc, res, n, Bi))


def _inside(n: float, Bi: float, U: tuple[float, float], R: float, spec: dict,
            tols: tuple[float, float | None, bool | None], levels: list[_Level]) -> _Level:
    """Solve on radius R, growing R - 1 GROW-fold while the yielded zone reaches R.

    At most MAX_GROW solves, each appended to ``levels``; returns the last.
    """
    for attempt in range(MAX_GROW):
        if attempt:
            R = 1.0 + GROW * (R - 1.0)
        levels.append(_run(n, Bi, U, R, spec, tols))
        if levels[-1].inside:
            break
    return levels[-1]


def _spec(resolution: str | int) -> dict:
    """A preset, or a plain (unextrapolated) k x k grid for an integer k >= 4."""
    if isinstance(resolution, str):
        return dict(PRESETS[require_choice("resolution", resolution, tuple(PRESETS))])
    k = int(require_range("resolution", resolution, 4))
    return {"nr": k, "ntheta": k, "wall": WALL_FRACTION, "quadrature": QUADRATURE}


def settings(resolution: str | int) -> dict:
    """Everything that fixes a solve at ``resolution`` besides (n, Bi, delta), as JSON-able
    values: the grid spec, the probe, R's margin and growth, the tolerances and the
    extrapolation's order range (the workflow reuses a cached point only if they match)."""
    return {"spec": _spec(resolution), "probe": PROBE, "margin": MARGIN,
            "r_probe_min": R_PROBE_MIN, "grow": [GROW, MAX_GROW],
            "edge": [S_EDGE, R_EDGE, EDGE_BAND, EDGE_RADIAL],
            "shrink": SHRINK, "sheath": SHEATH,
            "plug_tol": PLUG_TOL, "gdot_tol": GDOT_TOL, "tail_share": TAIL_SHARE,
            "tol": [DEFAULT_TOL, DEFAULT_TOL_POWER, SMALL_DELTA, WINDOW_GAP_TOL, SIGMA_TIGHT,
                    MIN_TOL],
            "gap_tol": GAP_TOL, "fore_aft_quadrature": FORE_AFT_QUADRATURE,
            "richardson_order": list(ORDER_RANGE),
            "linear_window": [linear_window.S_OVERLAP, linear_window.S_CANDIDATE,
                              linear_window.DELTA_OVERLAP, linear_window.DEGREE]}


def _outer_radius(r_y: np.ndarray) -> float:
    return 1.0 + MARGIN * (float(np.nanmax(r_y)) - 1.0)


def _gap_tol(U: tuple[float, float], Fx: float, D: float) -> float | None:
    """WINDOW_GAP_TOL where sigma = |Fx U_x| / D of a probe is below SIGMA_TIGHT, else None."""
    return WINDOW_GAP_TOL if 0.0 < abs(Fx * U[0]) < SIGMA_TIGHT * D else None


def refutation(levels: list[_Level], n: float, Bi: float, U: tuple[float, float]) -> float:
    """The largest excess of a level's J_h over the coarser levels prolonged onto it, less
    that level's own duality gap (:func:`vpswim.cylinder.nesting.excess`): positive, and a
    level is provably not its grid's minimiser. ``levels`` run from the finest, on one R."""
    excess = nesting.excesses([(lv.disc, lv.res.y) for lv in levels], n, Bi, U)
    return max(ex - level.res.gap for ex, level in zip(excess, levels, strict=False))


def solve(
    n: float,
    Bi: float,
    delta: float,
    *,
    resolution: str | int = "default",
    tol: float | None = None,
    warm_start: CylinderSolution | None = None,
    refine: bool | None = None,
) -> CylinderSolution:
    """Flow and drag at (n, Bi, delta) for 0 <= delta <= pi/2 (App. A.1).

    For a preset, below the row's overlap angle (:func:`_overlap`) this is the linear
    response of :mod:`linear_window` (App. A.2); otherwise the full program.

    Parameters
    ----------
    n, Bi, delta
        Power-law index, Bingham number (2.6) and motion angle.
    resolution
        A key of :data:`PRESETS` (with EDGE_RADIAL times its radial cells just past the
        window's edge, S_EDGE < s < EDGE_BAND S_EDGE, for n >= 1) or an integer k (a plain
        k x k grid, no extrapolation).
    tol
        Clarabel's relative gap and feasibility tolerance (if None: DEFAULT_TOL, or
        DEFAULT_TOL_POWER for n != 1 at delta < SMALL_DELTA); where the probe's (or the
        warm start's) sigma = |Fx sin delta| / D is below SIGMA_TIGHT the duality gap is
        driven down to WINDOW_GAP_TOL whatever ``tol``.
    warm_start
        A solution at a neighbouring point: its outer yield radius sets R and the
        probe solve is skipped.
    refine
        Iterative refinement of Clarabel's KKT solves (None: the rule of
        :func:`conic_program.solve_program`). A solution whose energy gap exceeds GAP_TOL
        is re-solved with refinement on and ``tol`` ten times tighter (where Clarabel
        ends AlmostSolved above GAP_TOL at every tolerance, refinement reaches it).

    Returns
    -------
    CylinderSolution
        ``grid`` records R, the grid, and for extrapolating presets each level's
        (cells, Fx, Fz, D), the observed orders and the error estimates (the size of
        the Richardson correction). ``converged`` means every Clarabel solve ended
        Solved/AlmostSolved, the yielded zone stays inside R, the energy gap
        (of the finest grid) is at most GAP_TOL and no Richardson level lies above the
        coarser ones prolonged onto it by more than its own duality gap (:func:`refutation`;
        a refuted solve is re-solved as one above GAP_TOL is); it does not certify the
        discretisation error (``Fx_error``, ``Fz_error`` estimate that).
    """
    candidate = linear_window.overlap_angle(n, Bi, linear_window.S_CANDIDATE)
    if isinstance(resolution, str) and 0.0 <= delta < candidate:
        overlap = _overlap(n, Bi, resolution, tol, refine)
        if delta < overlap.delta:
            return linear_window.solve(n, Bi, delta, overlap)
    return _full(n, Bi, delta, resolution, tol, warm_start, refine)


def _full(n: float, Bi: float, delta: float, resolution: str | int, tol: float | None,
          warm_start: CylinderSolution | None, refine: bool | None) -> CylinderSolution:
    """The full program of :func:`solve` (its parameters), whatever the angle."""
    t0 = time.perf_counter()
    tol = default_tol(n, delta) if tol is None else float(tol)
    spec = _spec(resolution)
    # exact at delta = pi/2 (cos gives 6e-17), where the program drops w (conic_discrete.restrict)
    U = (1.0, 0.0) if delta == 0.5 * math.pi else (math.sin(delta), math.cos(delta))
    levels: list[_Level] = []
    if warm_start is not None and np.isfinite(warm_start.r_yield).all():
        R = _outer_radius(warm_start.r_yield)
        Fx, D = warm_start.Fx, warm_start.D
    else:
        R = max(R_PROBE_MIN, 1.0 + 2.0 * (axial.plug_radius(n, Bi) - 1.0))
        probe = _inside(n, Bi, U, R, PROBE, (tol, None, refine), levels)
        R, Fx, D = _outer_radius(probe.r_y), float(probe.res.F[0]), probe.D
    tols = (tol, _gap_tol(U, Fx, D), refine)
    s = float(window_coordinate(delta, n, Bi)) if delta > 0.0 else 0.0
    # R holds the exact axial sheath (A8) with its MARGIN, whatever the outer zone dissipates
    floor = max(R_EDGE if s > S_EDGE else 1.0,
                _outer_radius(np.array([axial.plug_radius(n, Bi)])))
    if isinstance(resolution, str) and n >= 1.0 and S_EDGE < s < EDGE_BAND * S_EDGE:
        spec["nr"] *= EDGE_RADIAL
    R = max(R, floor)
    fine = _inside(n, Bi, U, R, spec, tols, levels)
    fitted = max(_outer_radius(fine.r_y), floor)
    if fitted - 1.0 < (float(fine.disc.r[-1]) - 1.0) / SHRINK:
        fine = _inside(n, Bi, U, fitted, spec, tols, levels)
    R = float(fine.disc.r[-1])
    coarse = []
    if spec.get("richardson"):
        for k in (2, 4):
            coarse.append(_run(n, Bi, U, R, {**spec, "nr": spec["nr"] // k,
                                             "ntheta": spec["ntheta"] // k}, tols))
        levels += coarse
    # the P2 levels are not nested (a coarse chord is not a union of fine ones)
    refuted = (refutation([fine, *coarse], n, Bi, U) if coarse and fine.disc.E is None
               else -math.inf)
    sol = _solution(n, Bi, delta, U, fine, coarse, R, spec, tols, refuted)
    sol.iterations = sum(lv.res.iterations for lv in levels)
    sol.grid["solves"] = len(levels)
    if (sol.energy_gap > GAP_TOL or refuted > 0.0) and tol > MIN_TOL:
        log.info("conic: energy gap %.1e, refutation %.1e at tol %.0e, re-solving tighter "
                 "with refinement", sol.energy_gap, refuted, tol)
        again = _full(n, Bi, delta, resolution, tol / 10.0, warm_start, True)
        again.iterations += sol.iterations
        again.grid["solves"] += sol.grid["solves"]
        sol = again
    sol.seconds = time.perf_counter() - t0
    return sol


@functools.lru_cache(maxsize=4)
def _overlap(n: float, Bi: float, resolution: str, tol: float | None,
             refine: bool | None) -> CylinderSolution:
    """The row's overlap solve for :mod:`linear_window`, once per row of a table: the full
    solve at the candidate angle where :func:`linear_window.accepts` it, else at
    ``linear_window.overlap_angle``."""
    candidate = _full(n, Bi, linear_window.overlap_angle(n, Bi, linear_window.S_CANDIDATE),
                      resolution, tol, None, refine)
    fallback = linear_window.overlap_angle(n, Bi)
    if linear_window.accepts(n, Bi, candidate) or fallback == candidate.delta:
        return candidate
    return _full(n, Bi, fallback, resolution, tol, None, refine)


def richardson(f: np.ndarray) -> tuple[float, float, float]:
    """Extrapolate f = (f_N, f_N/2, f_N/4) from nested grids; return (value, order, error).

    Where the differences shrink (the levels are in the asymptotic range) the observed
    order p = log2((f_N/4 - f_N/2) / (f_N/2 - f_N)) is clipped to ORDER_RANGE for the
    value, and the error estimate is the largest of the correction at the clipped order, at
    the observed one (an order never counts for more than was observed), and what the
    coarser difference predicts for the finest level at the slowest order admitted,
    |f_N/2 - f_N/4| / (2^p_lo (2^p_lo - 1)): a last difference that fell faster than any
    order in ORDER_RANGE is taken for a crossing, not for convergence. Where the levels are
    monotone but the last difference did not shrink (the coarse levels are not yet in the
    asymptotic range), the value is extrapolated from the last difference at the slowest
    order admitted, p_lo, as it is where the difference shrank by less than 2^p_lo, and the
    error estimate reaches every level. Where the levels are not monotone nothing is
    extrapolated: the value is f_N, the order inf and the error estimate the spread of the
    three levels (benchmarks/bar_rules.py).
    """
    d1, d2 = f[0] - f[1], f[1] - f[2]
    if d1 * d2 <= 0.0:
        return float(f[0]), math.inf, float(np.ptp(f))
    slow = 2.0 ** ORDER_RANGE[0]
    if abs(d2) <= abs(d1):
        value = float(f[0] + d1 / (slow - 1.0))
        return value, ORDER_RANGE[0], float(np.max(np.abs(f - value)))
    observed = math.log2(d2 / d1)
    p = float(np.clip(observed, *ORDER_RANGE))
    correction = d1 / (2.0**p - 1.0)
    return (float(f[0] + correction), p,
            max(float(abs(d1) / (2.0 ** min(p, observed) - 1.0)),
                float(abs(d2) / (slow * (slow - 1.0)))))


def axial_sheath(level: _Level, n: float, Bi: float, U: tuple[float, float]) -> bool:
    """Whether a level's flow is the axial sheath (A8) perturbed: the transverse share of
    the dissipation sigma = |F_x U_x| / D is below SIGMA_TIGHT, and the yielded zone is the
    sheath, r_y - 1 <= SHEATH (r_p - 1) on every ray (r_y the outer yield radius, r_p that
    of the exact axial flow). At low Bi the transverse zone is as wide as the sheath, so
    the radii alone cannot tell."""
    if U[1] == 0.0 or abs(level.res.F[0] * U[0]) >= SIGMA_TIGHT * level.D:
        return False
    r_y = float(np.nanmax(level.r_y)) if np.isfinite(level.r_y).any() else math.inf
    return r_y - 1.0 <= SHEATH * (axial.plug_radius(n, Bi) - 1.0)


def axial_defect(levels: list[_Level], n: float, Bi: float, delta: float, tol: float
                 ) -> float:
    """Richardson's error on the axial part of the levels' F_z: each level grid's own
    error in the axial drag (:func:`vpswim.cylinder.window_axial.grid_error`), extrapolated
    as F_z is (:func:`richardson`). It is known exactly, since the axial drag is (A8);
    where the flow is the axial sheath perturbed (:func:`axial_sheath`) F_z's error is
    mostly this."""
    errors = [window_axial.grid_error(restrict(lv.disc, "axial"), n, Bi, delta, tol)
              for lv in levels]
    return richardson(np.array(errors))[0]


def _solution(n: float, Bi: float, delta: float, U: tuple[float, float], fine: _Level,
              coarse: list[_Level], R: float, spec: dict,
              tols: tuple[float, float | None, bool | None], refuted: float
              ) -> CylinderSolution:
    """Assemble the solution; with ``coarse`` (the same R, 1/2 and 1/4 of the cells)
    Fx and Fz are Richardson-extrapolated where their levels are monotone, and each
    error estimate (:func:`richardson`) is recorded in ``grid`` (an order of None: not
    extrapolated). D takes the correction the identity D = -F.U gives it, -U.(F - F_N):
    every level satisfies the identity to its energy gap, so D's levels are a mixture of
    Fx's and Fz's and have no order of their own. Where the finest level's flow is the
    axial sheath perturbed (:func:`axial_sheath`) the extrapolated Fz is less the levels'
    axial defect (:func:`axial_defect`), and its error estimate grows by the defect's size."""
    disc, res, r_y = fine.disc, fine.res, fine.drawn
    F, D = np.array(res.F, dtype=float), fine.D
    grid_extra: dict = {}
    if coarse:
        seq = [fine, *coarse]
        (Fx_r, px, ex), (Fz_r, pz, ez) = (
            richardson(np.array([lv.res.F[k] for lv in seq])) for k in (0, 1))
        defect = (axial_defect(seq, n, Bi, delta, tols[0])
                  if fine.disc.E is None and axial_sheath(fine, n, Bi, U) else 0.0)
        Fz_r, ez = Fz_r - defect, ez + abs(defect)
        D = fine.D - (Fx_r - F[0]) * U[0] - (Fz_r - F[1]) * U[1]
        grid_extra = {"richardson_orders": [None if math.isinf(p) else p for p in (px, pz)],
                      "levels": [[lv.disc.r.size - 1, float(lv.res.F[0]), float(lv.res.F[1]),
                                  lv.D] for lv in seq],
                      "refutation": refuted, "Fz_axial_defect": defect,
                      "Fx_unextrapolated": float(F[0]), "Fz_unextrapolated": float(F[1]),
                      "Fx_error_estimate": ex, "Fz_error_estimate": ez}
        F = np.array([Fx_r, Fz_r])
    Fx, Fz = float(F[0]), float(F[1])
    # The certificate is the energy identity on the finest grid solved: how well the
    # solver reached that discrete optimum (the extrapolated F and D inherit it).
    energy_gap = abs(fine.D + float(np.dot(res.F, U))) / fine.D
    fields = disc.nodal_fields(res.y, U)
    theta, u = unfold(disc, fields["u"], odd=True)

    def even(field: np.ndarray) -> np.ndarray:
        return unfold(disc, field)[1]

    statuses = [lv.res.status for lv in (fine, *coarse)]
    solved = all(st in SOLVED for st in statuses)
    inside = fine.inside
    gap_ok = energy_gap <= GAP_TOL
    residual = max(lv.res.gap for lv in (fine, *coarse))
    minimal = refuted <= 0.0
    converged = solved and inside and gap_ok and minimal
    if not solved:
        reason = f"clarabel status {', '.join(statuses)}"
    elif not inside:
        reason = "yielded zone reaches the outer radius"
    elif not gap_ok:
        reason = f"energy gap {energy_gap:.1e} above tolerance"
    elif not minimal:
        reason = (f"a level is refuted by the coarser ones prolonged onto it (J_h above "
                  f"theirs by {refuted:.1e} beyond its gap)")
    else:
        reason = f"clarabel {res.status}: duality gap {res.gap:.1e}, energy gap {energy_gap:.1e}"
    return CylinderSolution(
        n=n, Bi=Bi, delta=delta, Fx=Fx, Fz=Fz, D=D, energy_gap=energy_gap, residual=residual,
        iterations=res.iterations, seconds=0.0, converged=converged, reason=reason,
        method="conic", r=disc.r, theta=theta, u=u, v=even(fields["v"]), w=even(fields["w"]),
        gammadot=even(_drawn(disc, res, Bi)), tau=even(_nodal(disc, res.tau)),
        r_yield=yield_surface.resample(theta, even(r_y)),
        grid={"nr": spec["nr"], "ntheta": spec["ntheta"], "R": R,
              "wall_fraction": wall_fraction(spec["wall"], wall_layer(n, Bi)),
              "h_wall": float(disc.r[1] - disc.r[0]),
              "quadrature": FORE_AFT_QUADRATURE if disc.fore_aft else spec["quadrature"],
              "fore_aft": disc.fore_aft,
              "clarabel_tol": list(tols),
              "clarabel_gap_tol": [lv.res.gap_tol for lv in (fine, *coarse)], **grid_extra},
        Fx_error=grid_extra.get("Fx_error_estimate", math.nan),
        Fz_error=grid_extra.get("Fz_error_estimate", math.nan),
    )
