"""The P2 element against the staggered grid and ALG2 near delta = pi/2, where the staggered
grid's F_z converges slowly in theta (docs/validation.md, "Known limits").

At each point (every n of ``--n``, Bi = 2^k for k in ``--log2-bi``, the table's angles in
(``--min-delta``, pi/2), every second one) it solves the conic ``default`` (the table's
staggered grid, :mod:`vpswim.cylinder.conic_discrete`), the conic ``p2`` preset
(:mod:`vpswim.cylinder.conic_p2`), plain P2 grids of ``--p2-grids`` cells on the ``p2``
solve's R, and ALG2 at ``--alg2`` presets, and prints F_x and F_z of each, their relative
differences from the reference (``--reference``: the finest of ``--p2-grids``, or an ALG2
preset), whether each meets the accuracy goal of ``error_bars.py`` and holds its own bar,
and the CPU seconds; then per method the median and largest differences, the goal and bar
counts, and the CPU ratio p2 / default. Written to results/benchmarks/p2_element.json
(p2_element_alg2_<preset>.json where the reference is ALG2). With ``--divergence`` it
compares instead the weights of div u in the P2 element's gdot (conic_p2.DIVERGENCE) on the
preset's finest grid (p2_element_divergence.json)::

    python benchmarks/p2_element.py --n 1,2 --log2-bi 8,10,12 --jobs 2
    python benchmarks/p2_element.py --n 1,2 --log2-bi 10 --alg2 paper \
        --reference "alg2 paper"
    python benchmarks/p2_element.py --n 1,2 --log2-bi 10,12 --divergence 0,0.01,0.03,0.1
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import time

import numpy as np
from _output import write_result
from _sample import table_grid
from error_bars import meets_goal

from vpswim.cylinder import conic, conic_p2, solve_cylinder


def timed(fn, *args, **kwargs):
    """fn's result and its CPU seconds."""
    t0 = time.process_time()
    out = fn(*args, **kwargs)
    return out, time.process_time() - t0


def plain_p2(n: float, Bi: float, delta: float, R: float, cells: str) -> dict:
    """One P2 grid of ``cells`` (radial x azimuthal) on radius R: forces and whether its
    yielded zone stays inside R."""
    nr, ntheta = (int(c) for c in cells.split("x"))
    U = (math.sin(delta), math.cos(delta))
    spec = {**conic.PRESETS["p2"], "nr": nr, "ntheta": ntheta}
    level = conic._run(n, Bi, U, R, spec, (conic.default_tol(n, delta), None, None))
    return {"Fx": float(level.res.F[0]), "Fz": float(level.res.F[1]), "inside": level.inside,
            "status": level.res.status,
            "energy_gap": abs(level.D + float(np.dot(level.res.F, U))) / level.D}


def divergence_scan(task: tuple) -> dict:
    """The ``p2`` preset's finest grid at one point for each weight of div u in gdot
    (conic_p2.DIVERGENCE): forces, energy gap and status."""
    n, Bi, delta, weights = task
    R = solve_cylinder(n, Bi, delta, method="conic", resolution="p2").grid["R"]
    cells = f"{conic.PRESETS['p2']['nr']}x{conic.PRESETS['p2']['ntheta']}"
    out = {"n": n, "Bi": Bi, "delta": delta, "R": R, "weights": {}}
    for eps in weights:
        conic_p2.DIVERGENCE = eps
        rec, cpu = timed(plain_p2, n, Bi, delta, R, cells)
        out["weights"][eps] = {**rec, "cpu": cpu}
    return out


def solve_point(task: tuple) -> dict:
    """Every method at one point: {method: {Fx, Fz, Fx_error, Fz_error, cpu, ...}}."""
    n, Bi, delta, grids, alg2 = task
    out: dict = {"n": n, "Bi": Bi, "delta": delta}
    for name in ("default", "p2"):
        sol, cpu = timed(solve_cylinder, n, Bi, delta, method="conic", resolution=name)
        out[name] = {"Fx": sol.Fx, "Fz": sol.Fz, "Fx_error": sol.Fx_error,
                     "Fz_error": sol.Fz_error, "converged": bool(sol.converged), "cpu": cpu,
                     "R": float(sol.grid["R"])}
    for cells in grids:
        rec, cpu = timed(plain_p2, n, Bi, delta, out["p2"]["R"], cells)
        out[f"p2 {cells}"] = {**rec, "cpu": cpu}
    for preset in alg2:
        sol, cpu = timed(solve_cylinder, n, Bi, delta, method="alg2", resolution=preset)
        out[f"alg2 {preset}"] = {"Fx": sol.Fx, "Fz": sol.Fz, "converged": bool(sol.converged),
                                 "energy_gap": sol.energy_gap, "cpu": cpu}
    return out


def judge(point: dict, reference: str) -> dict:
    """Per method: relative differences from the reference, goal, bar held (None: no bar)."""
    ref = point.get(reference)
    if ref is None or not ref.get("converged", ref.get("inside", True)):
        return {}
    size = math.hypot(ref["Fx"], ref["Fz"])
    verdicts = {}
    for name, rec in point.items():
        if not isinstance(rec, dict) or name == reference:
            continue
        err = {c: abs(rec[c] - ref[c]) for c in ("Fx", "Fz")}
        bars = [rec.get(f"{c}_error") for c in ("Fx", "Fz")]
        verdicts[name] = {
            "dFx": err["Fx"] / abs(ref["Fx"]), "dFz": err["Fz"] / abs(ref["Fz"]),
            "goal": all(meets_goal(err[c], ref[c], size) for c in ("Fx", "Fz")),
            "bar": (None if any(b is None or not math.isfinite(b) for b in bars)
                    else all(err[c] <= b for c, b in zip(("Fx", "Fz"), bars, strict=True)))}
    return verdicts


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--n", default="1,2")
    p.add_argument("--log2-bi", default="8,10,12")
    p.add_argument("--min-delta", type=float, default=0.7)
    p.add_argument("--p2-grids", default="40x80", help="plain P2 grids, e.g. 40x80,80x80")
    p.add_argument("--alg2", default="default", help="ALG2 presets to solve ('' for none)")
    p.add_argument("--reference", default="",
                   help="method of the reference (default: the last of --p2-grids)")
    p.add_argument("--divergence", default="",
                   help="instead: weights of div u in gdot to compare (conic_p2.DIVERGENCE)")
    p.add_argument("--jobs", type=int, default=1)
    args = p.parse_args(argv)
    _, _, _, grid_delta = table_grid(args.config)
    if args.divergence:
        return scan_main(args, grid_delta)
    grids = [g for g in args.p2_grids.split(",") if g]
    alg2 = [a for a in args.alg2.split(",") if a]
    reference = args.reference or (f"p2 {grids[-1]}" if grids else f"alg2 {alg2[-1]}")
    deltas = [d for d in grid_delta if args.min_delta < d < 0.5 * math.pi][::2]
    tasks = [(float(n), 2.0 ** int(k), d, grids, alg2) for n in args.n.split(",")
             for k in args.log2_bi.split(",") for d in deltas]
    points = []
    with multiprocessing.Pool(args.jobs) as pool:
        for point in pool.imap(solve_point, tasks):
            point["verdicts"] = judge(point, reference)
            points.append(point)
            ref = point.get(reference, {})
            row = (f"{point['n']:4g} {point['Bi']:7.4g} {point['delta']:6.3f} | ref "
                   f"{ref.get('Fx', math.nan):11.6g} {ref.get('Fz', math.nan):11.6g} |")
            for name, v in point["verdicts"].items():
                row += (f" {name}: {v['dFx']:.2%} {v['dFz']:.2%} "
                        f"{'goal' if v['goal'] else 'MISS'}"
                        f"{'' if v['bar'] is None else (' bar' if v['bar'] else ' BAR')}"
                        f" {point[name]['cpu']:.1f}s |")
            print(row, flush=True)
    summary = {}
    names = sorted({name for pt in points for name in pt["verdicts"]})
    for name in names:
        vs = [pt["verdicts"][name] for pt in points if name in pt["verdicts"]]
        dz = np.array([v["dFz"] for v in vs])
        dx = np.array([v["dFx"] for v in vs])
        bars = [v["bar"] for v in vs if v["bar"] is not None]
        summary[name] = {"points": len(vs), "Fz_median": float(np.median(dz)),
                         "Fz_max": float(dz.max()), "Fx_median": float(np.median(dx)),
                         "Fx_max": float(dx.max()), "goal_met": sum(v["goal"] for v in vs),
                         "bars_hold": sum(bars), "bars": len(bars),
                         "cpu": float(sum(pt[name]["cpu"] for pt in points))}
        s = summary[name]
        print(f"{name}: {s['points']} points; Fz median {s['Fz_median']:.3%}, max "
              f"{s['Fz_max']:.3%}; Fx median {s['Fx_median']:.3%}, max {s['Fx_max']:.3%}; goal "
              f"met at {s['goal_met']}; bars hold at {s['bars_hold']} of {s['bars']}; CPU "
              f"{s['cpu']:.0f} s")
    ratio = (sum(pt["p2"]["cpu"] for pt in points)
             / max(sum(pt["default"]["cpu"] for pt in points), 1e-300))
    print(f"CPU p2 / default: {ratio:.2f}")
    tag = "" if reference.startswith("p2") else "_" + reference.replace(" ", "_")
    write_result(__file__.replace(".py", f"{tag}.py"),
                 {"reference": reference, "summary": summary, "cpu_ratio_p2_default": ratio,
                  "points": points})
    return 0


def scan_main(args: argparse.Namespace, grid_delta: list[float]) -> int:
    """--divergence: per point and weight, F's change from the smallest weight, the energy
    gap and the CPU seconds; per weight the largest change and energy gap."""
    weights = sorted(float(w) for w in args.divergence.split(","))
    deltas = [d for d in grid_delta if args.min_delta < d < 0.5 * math.pi][::2]
    tasks = [(float(n), 2.0 ** int(k), d, weights) for n in args.n.split(",")
             for k in args.log2_bi.split(",") for d in deltas]
    points = []
    with multiprocessing.Pool(args.jobs) as pool:
        for point in pool.imap(divergence_scan, tasks):
            base = point["weights"][weights[0]]
            row = f"{point['n']:4g} {point['Bi']:7.4g} {point['delta']:6.3f} |"
            for eps, rec in point["weights"].items():
                rec["dFx"] = abs(rec["Fx"] / base["Fx"] - 1.0)
                rec["dFz"] = abs(rec["Fz"] / base["Fz"] - 1.0)
                row += (f" {eps:g}: {rec['dFx']:.3%} {rec['dFz']:.3%} gap "
                        f"{rec['energy_gap']:.1e} {rec['cpu']:.1f}s |")
            print(row, flush=True)
            points.append(point)
    summary = {}
    for eps in weights:
        recs = [pt["weights"][eps] for pt in points]
        summary[eps] = {"dF_max": max(max(r["dFx"], r["dFz"]) for r in recs),
                        "energy_gap_max": max(r["energy_gap"] for r in recs),
                        "above_gap_tol": sum(r["energy_gap"] > conic.GAP_TOL for r in recs)}
        s = summary[eps]
        print(f"weight {eps:g}: F moves by up to {s['dF_max']:.3%} from weight {weights[0]:g}; "
              f"energy gap up to {s['energy_gap_max']:.1e}, above GAP_TOL at "
              f"{s['above_gap_tol']} of {len(recs)}")
    write_result(__file__.replace(".py", "_divergence.py"),
                 {"weights": weights, "summary": summary, "points": points})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
