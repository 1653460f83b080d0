"""Do the force table's error bars bound the actual error? A stratified sample against a
reference two refinements finer.

Usage::

    python benchmarks/error_bars.py [--table results/table.nc] [--jobs 2] [--per-regime 10]
                                    [--ref-cells 160] [--alg2] [--limit K]
                                    [--recheck edge,plastic]

The sample (seed ``--seed``) is drawn from the table grid of ``--config``, delta > 0 (at
delta = 0, Fx = 0 by symmetry), stratified by regime, with the n values taken in turn so
that every n appears in every regime where the grid has points (``--per-regime`` each):

- ``deep``: delta < delta_c = ``linear_window.overlap_angle(n, Bi)``, the linear response
  (App. A.2) and its own bars, at any Bi;
- ``low-Bi`` (Bi <= 1) and ``moderate`` (1 < Bi < 64), every other delta;
- for Bi >= 64, with s = alpha_n Bi^(2/(n+1)) delta (2.10): ``window`` (s < 1,
  delta < 0.3), ``edge`` (1 <= s <= 30), ``past-edge`` (s > 30, delta < 0.3), ``plastic``
  (0.3 <= delta < 1.3) and ``near-pi/2`` (delta >= 1.3).

Per point the ``default`` value F and its bars (Fx_error, Fz_error) are read from
``--table`` (the published table, by exact coordinates) or else solved with
``conic.solve``. The reference is the Richardson extrapolation (``conic.richardson``) of
three plain grids with ``--ref-cells`` = K, K/2, K/4 azimuthal cells on the default
solution's outer radius R and radial mapping, with its Clarabel tolerances; the radial
cells are K/40 times the default's finest (so twice K where the default doubles them past
the window's edge, ``conic.EDGE_BAND``), so K = 160 is two refinements finer than the
default's 40, 20, 10 in both directions. The reference grids are solved with Clarabel's
iterative refinement of its KKT solves (``conic.solve`` leaves it off on its own grids,
where it moves F little: ``benchmarks/tolerance_cost.py --refine``). On these finer grids
a solve without it can end "Solved" far from its grid's minimiser (the axial program on
160 x 160 cells: ``benchmarks/axial_symmetry.py``); at n = 2, Bi = 2896, delta = 1.32e-4
on 160 x 160 cells, refinement moves F_x by 0.6 % and F_z by 9e-5, from a duality gap of
2e-14. A reference logged without it is solved again where sigma = |Fx sin delta| / D is
below ``--refine-below`` (default: everywhere), smallest sigma first. Where the finest
reference grid's energy gap exceeds ``conic.GAP_TOL`` the three are re-solved ten times
tighter, as ``conic.solve`` does. In the deep window the reference is the full solve on the
R of a plain 40 x 40 solve; where sigma = |Fx sin delta| / D < ``--sigma-min`` (1e-6) the
interior-point iterate's Fx is not trustworthy and the point is skipped (counted as such).
As sigma is at most about delta^2 there, the deep window is sampled at delta^2 >=
``--sigma-min`` only (its low-Bi rows, where delta_c = 0.02): smaller delta, and the deep
window at large Bi, cannot be checked by a full solve (``benchmarks/linear_window.py``
checks the linear response's bar there against its own order). There the table's F_z is
the exact axial drag (A8) at wall speed cos(delta) plus its delta^2 term, while a grid's
F_z carries that grid's axial error, 1e-4 of F_z and more, far above the table's bar. So
wherever the default is the linear response (the deep window, and up to the candidate
overlap angle in a row whose overlap is the candidate: :func:`linear_default`) the
reference's F_z levels are corrected by the difference with the exact axial drag
on each level's own grid (:func:`axial_corrected`): what is left is the grid's error in
the tilt's effect alone. The raw reference F_z is kept beside it (``Fz_raw``).

The reference costs 1-4 CPU-minutes a point (measured at n = 1, Bi = 1024: 0.8 at
delta = 3 pi / 8, 1.6 at s = 14, 3.6 at s = 6 where the radial cells are doubled; n = 1/2,
Bi = 1024, s = 3.4: 2.9), so ``--ref-cells 120`` (120/60/30) is not needed.

It prints per point the regime, n, Bi, delta, s, F and its bar, the reference and its own
Richardson estimate, the actual error |F - F_ref|, the effectivity actual / bar for Fx and
Fz, whether the bar holds (actual <= bar, both components) and whether it holds counting
the reference's estimate (actual <= bar + ref_est); then per regime and overall the share
of points whose bars hold (the goal is 95 %), the median and largest effectivity, and the
share meeting the accuracy goal (each component within 0.3 % of |F|, and within 1 % of
itself where it is at least 5 % of |F|); a reference whose grids did not all solve, inside
R and within ``conic.GAP_TOL``, or one of whose levels is *refuted* by the discrete minimum
principle (its J_h above that of a coarser level prolonged onto it by more than its
own duality gap, :mod:`vpswim.cylinder.nesting`: it is not its grid's minimiser), is flagged
and counted, and the bars are also counted over the certified references alone (a
reference logged before the check is counted as unchecked, not as refuted). The
default's own three levels are re-solved on its R and checked the same way (``DEFAULT LEVEL
REFUTED``; not where the default is the linear response).
``--recheck REGIMES`` solves the logged references of those regimes again where they lack
the check. With ``--alg2``, ALG2 (``method="alg2"``, ``default``) is solved at up to 8
points of Bi <= 64 and compared with the conic value within the two solvers' combined bars
(ALG2 gives none, NaN, which counts as 0; a point where ALG2 does not converge is reported
so and not counted); ``--alg2-regimes plastic,near-pi/2`` solves it also at every sample
point of those regimes, whatever Bi (ALG2's cost grows with Bi: 15 s at n = 1, Bi = 1024,
delta = 3 pi / 8). With ``--table``, a point whose tabulated value differs from this code's
``default`` solve by more than 1e-6 |F| is flagged.

Finished points are appended to ``--points`` (JSON lines) and not solved again, so an
interrupted run resumes; ``--jobs`` solves points in parallel processes. The summary
and the points go to results/benchmarks/error_bars.json.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import time

import numpy as np
from _output import write_result
from _sample import REGIMES, PointLog, regime, table_grid

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder import conic, linear_window, nesting, solve_cylinder
from vpswim.cylinder.conic_program import SOLVED
from vpswim.cylinder.window_axial import grid_error
from vpswim.io import read_netcdf
from vpswim.table.schema import validate_table

#: The accuracy goal: |dF_c| <= ABS_GOAL |F|, and <= REL_GOAL |F_c| where |F_c| >= BIG |F|.
ABS_GOAL, REL_GOAL, BIG = 3e-3, 1e-2, 5e-2
#: Largest number of points solved with ALG2 (--alg2), and their largest Bi.
ALG2_POINTS, ALG2_BI_MAX = 8, 64.0
#: The plain grid whose R serves the deep window's reference.
DEEP_CELLS = 40


def sample(ns: list[float], bis: list[float], deltas: list[float], per_regime: int,
           seed: int, sigma_min: float) -> list[tuple[str, float, float, float]]:
    """(regime, n, Bi, delta): per regime ``per_regime`` random points, n taken in turn;
    deep-window points only where delta^2 >= ``sigma_min`` (sigma ~ delta^2 or less)."""
    rng = np.random.default_rng(seed)
    out = []
    for name in REGIMES:
        pools = [[(n, Bi, d) for Bi in bis for d in deltas if regime(n, Bi, d) == name
                  and (name != "deep" or d * d >= sigma_min)] for n in ns]
        pools = [[pool[i] for i in rng.permutation(len(pool))] for pool in pools if pool]
        picked: list[tuple[float, float, float]] = []
        while pools and len(picked) < per_regime:
            for pool in pools:
                if pool and len(picked) < per_regime:
                    picked.append(pool.pop())
            pools = [pool for pool in pools if pool]
        out += [(name, *p) for p in sorted(picked)]
    return out


def motion(delta: float) -> tuple[float, float]:
    """U = (sin delta, cos delta), exact at pi/2 (as ``conic.solve``)."""
    return (1.0, 0.0) if delta == 0.5 * math.pi else (math.sin(delta), math.cos(delta))


def reference_grid(n: float, Bi: float, delta: float, default) -> dict:
    """The grid (R, mapping, tolerances) references are solved on: the ``default``
    solution's, or below delta_c, where the default is the linear response and solves no
    grid, that of a plain DEEP_CELLS x DEEP_CELLS solve."""
    if default.grid.get("linear_response"):
        return conic.solve(n, Bi, delta, resolution=DEEP_CELLS).grid
    return default.grid


def reference(n: float, Bi: float, delta: float, mapping: dict, cells: int,
              refine: bool | None = True) -> dict:
    """Richardson over plain grids of ``cells``, /2, /4 azimuthal cells on the R of
    ``mapping`` (a solution's ``grid``), radial cells ``cells / ntheta`` times its own,
    with iterative refinement ``refine`` (None: the mapping's own setting)."""
    U, R = motion(delta), mapping["R"]
    tol, gap, own = mapping["clarabel_tol"]
    refine = own if refine is None else refine
    nr = mapping["nr"] * cells // mapping["ntheta"]
    spec = conic._spec(cells)
    t0 = time.process_time()
    while True:
        levels = [conic._run(n, Bi, U, R, {**spec, "nr": nr // k, "ntheta": cells // k},
                             (tol, gap, refine)) for k in (1, 2, 4)]
        fine = levels[0]
        energy_gap = abs(fine.D + float(np.dot(fine.res.F, U))) / fine.D
        if energy_gap <= conic.GAP_TOL or tol <= conic.MIN_TOL:
            break
        tol, refine = tol / 10.0, True
    (Fx, px, ex), (Fz, pz, ez) = (conic.richardson(np.array([lv.res.F[c] for lv in levels]))
                                  for c in (0, 1))
    # each level against the coarser ones prolonged onto it (vpswim.cylinder.nesting)
    excess = nesting.excesses([(lv.disc, lv.res.y) for lv in levels], n, Bi, U)
    return {"Fx": Fx, "Fz": Fz, "Fx_est": ex, "Fz_est": ez, "excess": excess,
            "refuted": any(e > lv.res.gap for e, lv in zip(excess, levels, strict=False)),
            "orders": [None if math.isinf(p) else p for p in (px, pz)],
            "levels": [[lv.disc.r.size - 1, lv.disc.theta.size - 1, float(lv.res.F[0]),
                        float(lv.res.F[1])] for lv in levels],
            "R": R, "energy_gap": energy_gap, "status": [lv.res.status for lv in levels],
            "tol": tol, "refine": refine, "inside": fine.inside,
            "cpu": time.process_time() - t0}


def level_errors(n: float, Bi: float, delta: float, ref: dict) -> list[float]:
    """Each ``ref`` level grid's axial error at wall speed cos(delta)
    (:func:`vpswim.cylinder.window_axial.grid_error` on the w-only ``conic.discretise``)."""
    spec = conic._spec(DEEP_CELLS)
    return [grid_error(conic.discretise(n, Bi, ref["R"], {**spec, "nr": nr, "ntheta": nt},
                                        (0.0, 1.0)), n, Bi, delta, ref["tol"])
            for nr, nt, _, _ in ref["levels"]]


def axial_corrected(n: float, Bi: float, delta: float, ref: dict) -> dict:
    """``ref`` with its F_z levels less each level grid's axial error (:func:`level_errors`),
    re-extrapolated."""
    levels = [[nr, nt, Fx, Fz - e] for (nr, nt, Fx, Fz), e
              in zip(ref["levels"], level_errors(n, Bi, delta, ref), strict=True)]
    Fz, pz, ez = conic.richardson(np.array([lv[3] for lv in levels]))
    return {**ref, "Fz": Fz, "Fz_est": ez, "orders": [ref["orders"][0], None
                                                      if math.isinf(pz) else pz],
            "Fz_raw": ref["Fz"], "Fz_raw_est": ref["Fz_est"], "axial_corrected": levels}


def in_band(n: float, Bi: float, delta: float) -> bool:
    """delta_c <= delta < delta_a (the candidate overlap angle): where the row's overlap
    rule picks between the linear response and the full program."""
    return (linear_window.overlap_angle(n, Bi) <= delta
            < linear_window.overlap_angle(n, Bi, linear_window.S_CANDIDATE))


def linear_default(n: float, Bi: float, delta: float) -> bool:
    """Whether the ``default`` value at a point is the linear response (App. A.2): below
    delta_c, and up to the candidate angle where the row's overlap is the candidate
    (``linear_window.accepts``)."""
    if delta < linear_window.overlap_angle(n, Bi):
        return True
    return in_band(n, Bi, delta) and bool(conic.solve(n, Bi, delta).grid.get("linear_response"))


def value(sol) -> dict:
    return {"Fx": sol.Fx, "Fz": sol.Fz, "Fx_error": sol.Fx_error, "Fz_error": sol.Fz_error,
            "D": sol.D, "converged": bool(sol.converged)}


def solve_point(task: tuple) -> dict:
    """One sample point: the default value (table or solve), the reference, optionally ALG2.

    The reference and ALG2 solve of ``prior`` (a logged record of the point) are kept
    where it has them at the same reference cells."""
    name, n, Bi, delta, tabulated, cells, sigma_min, alg2, prior = task
    sol = None
    if prior is not None:  # a logged point whose reference is to be solved (again)
        rec = {**prior, "default": tabulated or prior["solved"]}
    else:
        rec = {"regime": name, "n": n, "Bi": Bi, "delta": delta,
               "s": float(window_coordinate(delta, n, Bi))}
        t0 = time.process_time()
        sol = conic.solve(n, Bi, delta)
        rec["solved"] = value(sol)
        rec["default_cpu"] = time.process_time() - t0
        rec["default"] = tabulated or rec["solved"]
        F = rec["default"]
        rec["sigma"] = abs(F["Fx"] * math.sin(delta)) / F["D"]
    if name == "deep" and rec["sigma"] < sigma_min:
        rec["reference"] = None
    elif "reference" not in rec:
        sol = sol or conic.solve(n, Bi, delta)
        rec["reference"] = reference(n, Bi, delta, reference_grid(n, Bi, delta, sol), cells)
    linear = name == "deep" or linear_default(n, Bi, delta)
    if linear and rec["reference"] is not None and "Fz_raw" not in rec["reference"]:
        rec["reference"] = axial_corrected(n, Bi, delta, rec["reference"])
    if not linear and "default_levels" not in rec and rec.get("reference") is not None:
        mapping = (sol or conic.solve(n, Bi, delta)).grid
        rec["default_levels"] = {k: v for k, v in reference(n, Bi, delta, mapping,
                                                            mapping["ntheta"], None).items()
                                 if k in ("excess", "refuted", "levels", "status")}
    if alg2 and "alg2" not in rec:
        t0 = time.process_time()
        other = solve_cylinder(n, Bi, delta, method="alg2")
        rec["alg2"] = {**value(other), "cpu": time.process_time() - t0}
    return rec


def certified(ref: dict) -> bool:
    """Whether every reference grid solved, inside R, within ``conic.GAP_TOL``, and no level
    is refuted by the coarser ones (a record logged before that check is not refuted)."""
    return (all(st in SOLVED for st in ref["status"]) and ref["inside"]
            and ref["energy_gap"] <= conic.GAP_TOL and not ref.get("refuted", False))


def meets_goal(error: float, value: float, size: float) -> bool:
    """Whether an error in a component of value ``value`` meets the accuracy goal (ABS_GOAL of
    |F| = ``size``, and REL_GOAL of the component where it is at least BIG of |F|)."""
    return bool(error <= ABS_GOAL * size and (abs(value) < BIG * size
                                               or error <= REL_GOAL * abs(value)))


def assess(rec: dict) -> dict | None:
    """Per component the actual error, effectivity and verdicts (None: no reference). The
    goal is judged on the actual error, and also with the reference's own estimate counted
    against the value (``goal_sure``: met even at actual + ref_est) and for it
    (``goal_missed``: missed even at actual - ref_est); elsewhere the reference cannot
    decide it."""
    ref = rec["reference"]
    if ref is None:
        return None
    F = rec["default"]
    size = math.hypot(ref["Fx"], ref["Fz"])
    out = {}
    for c in ("Fx", "Fz"):
        actual, bar, est = abs(F[c] - ref[c]), F[f"{c}_error"], ref[f"{c}_est"]
        out[c] = {"actual": actual, "bar": bar, "effectivity": actual / bar if bar > 0 else
                  (0.0 if actual == 0 else math.inf),
                  "holds": bool(actual <= bar), "holds_with_ref": bool(actual <= bar + est),
                  "goal": meets_goal(actual, ref[c], size),
                  "goal_sure": meets_goal(actual + est, ref[c], size),
                  "goal_missed": not meets_goal(max(actual - est, 0.0), ref[c], size)}
    for key in ("holds", "holds_with_ref", "goal", "goal_sure"):
        out[key] = out["Fx"][key] and out["Fz"][key]
    out["goal_missed"] = out["Fx"]["goal_missed"] or out["Fz"]["goal_missed"]
    out["certified"] = certified(ref)
    out["checked"] = "refuted" in ref
    if rec.get("alg2") and rec["alg2"]["converged"]:
        a = rec["alg2"]
        # rounding allowed on |F| (F_z = 0 exactly at pi/2 for conic, ~1e-16 for ALG2)
        out["alg2_within"] = all(
            abs(a[c] - F[c]) <= F[f"{c}_error"] + np.nan_to_num(a[f"{c}_error"])
            + 1e-12 * size for c in ("Fx", "Fz"))
    return out


def line(rec: dict) -> str:
    """The printed row of a point."""
    F, ref, a = rec["default"], rec["reference"], assess(rec)
    head = (f"{rec['regime']:>9} {rec['n']:4g} {rec['Bi']:9.4g} {rec['delta']:9.3g} "
            f"{rec['s']:9.3g}")
    if a is None:
        return head + f"  skipped: sigma = {rec['sigma']:.1e}"
    cols = []
    for c in ("Fx", "Fz"):
        m = a[c]
        cols.append(f"{F[c]:12.6g} {m['bar']:8.2e} {ref[c]:12.6g} {ref[c + '_est']:8.2e} "
                    f"{m['actual']:8.2e} {m['effectivity']:6.2f}")
    return (head + " | " + " | ".join(cols) + f" | {'yes' if a['holds'] else 'NO':>4}"
            f" {'yes' if a['holds_with_ref'] else 'NO':>4} {'yes' if a['goal'] else 'no':>4}"
            f" {ref['cpu']:6.0f}" + ("" if a["certified"] else "  REFERENCE UNCERTIFIED")
            + ("" if a["checked"] else "  (reference levels unchecked)")
            + ("  DEFAULT LEVEL REFUTED" if rec.get("default_levels", {}).get("refuted") else "")
            + ("  TABLE DIFFERS FROM THE SOLVE" if _moved(rec) else "")
            + (f"  alg2 {rec['alg2']['Fx']:.6g}, {rec['alg2']['Fz']:.6g}: "
               + ("not converged" if "alg2_within" not in a else
                  f"{'within' if a['alg2_within'] else 'OUTSIDE'} the bars")
               if rec.get("alg2") else ""))


HEADER = (f"{'regime':>9} {'n':>4} {'Bi':>9} {'delta':>9} {'s':>9} | "
          + " | ".join(f"{c:>12} {'bar':>8} {'ref ' + c:>12} {'ref_est':>8} {'actual':>8} "
                       f"{'eff':>6}" for c in ("Fx", "Fz"))
          + " | hold +ref goal ref_cpu")


def summarise(records: list[dict]) -> dict:
    """Share holding, effectivities and share meeting the goal, per regime and overall."""
    out = {}
    for name in (*REGIMES, "all"):
        recs = [r for r in records if name in ("all", r["regime"])]
        if not recs:
            continue
        rated = [(r, assess(r)) for r in recs if r["reference"] is not None]
        eff = np.array([[a[c]["effectivity"] for c in ("Fx", "Fz")] for _, a in rated])
        row = {"points": len(recs), "skipped": len(recs) - len(rated)}
        if rated:
            row.update({
                "holds": float(np.mean([a["holds"] for _, a in rated])),
                "holds_with_ref": float(np.mean([a["holds_with_ref"] for _, a in rated])),
                "goal": float(np.mean([a["goal"] for _, a in rated])),
                "goal_sure": float(np.mean([a["goal_sure"] for _, a in rated])),
                "goal_missed": float(np.mean([a["goal_missed"] for _, a in rated])),
                "uncertified_references": sum(not a["certified"] for _, a in rated),
                "refuted_defaults": sum(bool(r.get("default_levels", {}).get("refuted"))
                                        for r, _ in rated),
                "refuted_references": sum(bool(r["reference"].get("refuted")) for r, _ in rated),
                "unchecked_references": sum(not a["checked"] for _, a in rated),
                "holds_certified": [sum(a["holds"] for _, a in rated if a["certified"]),
                                    sum(a["certified"] for _, a in rated)],
                "effectivity_median": np.median(eff, axis=0).tolist(),
                "effectivity_max": eff.max(axis=0).tolist(),
                "ref_cpu_median": float(np.median([r["reference"]["cpu"] for r, _ in rated])),
                "ref_cpu_max": float(max(r["reference"]["cpu"] for r, _ in rated))})
        alg2 = [a["alg2_within"] for _, a in rated if "alg2_within" in a]
        if alg2:
            row["alg2_within"] = f"{sum(alg2)}/{len(alg2)}"
        out[name] = row
    return out


def read_table(path: str, keys: list[tuple[float, float, float]]) -> dict:
    """The tabulated default value of each key (exact coordinates), as :func:`value`."""
    ds = read_netcdf(path)
    validate_table(ds)
    out = {}
    for key in keys:
        idx = [np.flatnonzero(np.isclose(ds[c].values, x, rtol=1e-12, atol=0.0))
               for c, x in zip(("n", "Bi", "delta"), key, strict=True)]
        if any(i.size != 1 for i in idx):
            raise SystemExit(f"--table {path}: no point (n, Bi, delta) = {key}")
        at = {c: int(i[0]) for c, i in zip(("n", "Bi", "delta"), idx, strict=True)}
        p = ds.isel(at)
        out[key] = {**{c: float(p[c]) for c in ("Fx", "Fz", "Fx_error", "Fz_error", "D")},
                    "converged": bool(p["converged"])}
        if not all(math.isfinite(out[key][c]) for c in ("Fx_error", "Fz_error")):
            raise SystemExit(f"--table {path}: no error bars at (n, Bi, delta) = {key} "
                             "(a table of the conic default or paper preset has them)")
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--table", default="", help="the table to check (default: solve each point)")
    p.add_argument("--per-regime", type=int, default=10)
    p.add_argument("--seed", type=int, default=2022)
    p.add_argument("--ref-cells", type=int, default=160,
                   help="azimuthal cells of the finest reference grid (a multiple of 40)")
    p.add_argument("--sigma-min", type=float, default=1e-6)
    p.add_argument("--alg2", action="store_true", help="also solve up to 8 points with ALG2")
    p.add_argument("--alg2-regimes", type=lambda text: text.split(","), default=[],
                   help="also solve ALG2 at every sample point of these regimes, at any Bi")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--regimes", type=lambda text: text.split(","), default=[],
                   help=f"comma-separated subset of {','.join(REGIMES)}")
    p.add_argument("--limit", type=int, default=0,
                   help="only K points, taken from the regimes in turn")
    p.add_argument("--recheck", type=lambda text: text.split(","), default=[],
                   help="regimes whose logged references lacking the nested-level check are "
                        "solved again with it")
    p.add_argument("--points", default="results/benchmarks/error_bars.points.jsonl")
    p.add_argument("--refine-below", type=float, default=math.inf,
                   help="solve again a logged reference without iterative refinement where "
                        "sigma is below this")
    args = p.parse_args(argv)
    if unknown := set(args.regimes) - set(REGIMES):
        p.error(f"--regimes: unknown {', '.join(sorted(unknown))}; allowed {', '.join(REGIMES)}")
    unknown = set(args.alg2_regimes) - set(REGIMES) | ({"deep"} & set(args.alg2_regimes))
    if unknown:
        p.error(f"--alg2-regimes: not allowed {', '.join(sorted(unknown))}; allowed "
                f"{', '.join(r for r in REGIMES if r != 'deep')}")
    if args.ref_cells < 40 or args.ref_cells % 40:
        p.error(f"--ref-cells must be a positive multiple of 40; got {args.ref_cells}")
    _, ns, bis, deltas = table_grid(args.config)
    points = sample(ns, bis, deltas, args.per_regime, args.seed, args.sigma_min)
    if args.regimes:
        points = [pt for pt in points if pt[0] in args.regimes]
    if args.limit:
        rank = {pt: (sum(q[0] == pt[0] for q in points[:i]), REGIMES.index(pt[0]))
                for i, pt in enumerate(points)}
        points = sorted(points, key=rank.get)[: args.limit]  # in turn: a cut run stays stratified
    table = read_table(args.table, [pt[1:] for pt in points]) if args.table else {}
    alg2 = {pt for pt in points if pt[2] <= ALG2_BI_MAX and pt[0] != "deep"}
    alg2 = set(sorted(alg2, key=lambda pt: (pt[2], pt[3]))[:: max(1, len(alg2) // ALG2_POINTS)]
               [:ALG2_POINTS]) if args.alg2 else set()
    alg2 |= {pt for pt in points if pt[0] in args.alg2_regimes}
    log = PointLog(args.points)
    tasks, ready = [], []
    for pt in points:
        prior = log.get(pt[1:])
        if prior is not None and not _same_reference(prior, args):
            prior = None
        if prior is not None and _stale_reference(prior, pt[0], args):
            prior = {k: v for k, v in prior.items() if k != "reference"}
        checked = prior is not None and "reference" in prior and (
            prior["reference"] is None or ("Fz_raw" in prior["reference"]
                                           if pt[0] == "deep" or linear_default(*pt[1:])
                                           else "default_levels" in prior))
        if checked and ("alg2" in prior or pt not in alg2):
            ready.append({**prior, "default": table.get(pt[1:]) or prior["solved"]})
        else:
            tasks.append((*pt, table.get(pt[1:]), args.ref_cells, args.sigma_min, pt in alg2,
                          prior))
    tasks.sort(key=lambda task: (task[-1] or {}).get("sigma", math.inf))
    print(f"{len(points)} points ({len(ready)} done before), reference "
          f"{args.ref_cells}/{args.ref_cells // 2}/{args.ref_cells // 4} cells, "
          f"values from {args.table or 'conic.solve (default)'}")
    print(HEADER)
    for rec in ready:
        print(line(rec), flush=True)
    with multiprocessing.Pool(args.jobs) as pool:
        for i, rec in enumerate(pool.imap_unordered(solve_point, tasks), 1):
            log.append(rec)
            ready.append(rec)
            print(line(rec) + f"  [{i}/{len(tasks)}]", flush=True)
    order = {pt[1:]: i for i, pt in enumerate(points)}
    records = sorted(ready, key=lambda rec: order[(rec["n"], rec["Bi"], rec["delta"])])
    summary = summarise(records)
    print(f"\n{'regime':>9} {'points':>6} {'hold':>5} {'+ref':>5} {'goal':>5} {'sure':>5} "
          f"{'miss':>5} "
          f"{'eff median Fx/Fz':>17} {'eff max Fx/Fz':>15} {'ref cpu s':>9}")
    for name, row in summary.items():
        if "holds" not in row:
            print(f"{name:>9} {row['points']:6d}  all skipped")
            continue
        med, big = row["effectivity_median"], row["effectivity_max"]
        print(f"{name:>9} {row['points']:6d} {row['holds']:5.0%} {row['holds_with_ref']:5.0%} "
              f"{row['goal']:5.0%} {row['goal_sure']:5.0%} {row['goal_missed']:5.0%} "
              f"{med[0]:8.2f}/{med[1]:<8.2f} {big[0]:7.2f}/{big[1]:<7.2f} "
              f"{row['ref_cpu_median']:9.0f}"
              + (f"  skipped {row['skipped']}" if row["skipped"] else "")
              + (f"  uncertified references {row['uncertified_references']}"
                 if row["uncertified_references"] else "")
              + (f"  refuted default levels {row['refuted_defaults']}"
                 if row["refuted_defaults"] else "")
              + "  holds at {}/{} certified".format(*row["holds_certified"])
              + (f" (refuted {row['refuted_references']}, unchecked "
                 f"{row['unchecked_references']})")
              + (f"  alg2 within bars {row['alg2_within']}" if "alg2_within" in row else ""))
    print(f"goal: bars hold at >= 95 % of the points; accuracy {ABS_GOAL:.1%} of |F| "
          f"({REL_GOAL:.0%} of a component >= {BIG:.0%} of |F|); 'sure': met with the "
          "reference's estimate counted against the value, 'miss': missed with it counted for")
    write_result(__file__, {"table": args.table or None, "ref_cells": args.ref_cells,
                            "seed": args.seed, "per_regime": args.per_regime,
                            "sigma_min": args.sigma_min, "summary": summary,
                            "points": records})
    return 0


def _moved(rec: dict) -> bool:
    """Whether the tabulated value differs from this code's default solve (by 1e-6 |F|)."""
    F, G = rec["default"], rec["solved"]
    return max(abs(F[c] - G[c]) for c in ("Fx", "Fz")) > 1e-6 * math.hypot(G["Fx"], G["Fz"])


def _stale_reference(rec: dict, name: str, args: argparse.Namespace) -> bool:
    """Whether a logged record's reference is to be solved again: in a ``--recheck`` regime
    without the nested-level check, or without iterative refinement where sigma is below
    ``--refine-below``."""
    ref = rec["reference"]
    return ref is not None and ((name in args.recheck and "excess" not in ref)
                                or (not ref.get("refine") and rec["sigma"] < args.refine_below))


def _same_reference(rec: dict, args: argparse.Namespace) -> bool:
    """Whether a logged record's reference (or its skip) answers this run."""
    ref = rec["reference"]
    if ref is None:
        return rec["sigma"] < args.sigma_min
    # at delta = pi/2 the grid is the fore-aft half: half the azimuthal cells, rounded up
    half = rec["delta"] == 0.5 * math.pi
    return ref["levels"][0][1] == (-(-args.ref_cells // 2) if half else args.ref_cells)


if __name__ == "__main__":
    raise SystemExit(main())
