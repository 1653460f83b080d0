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
(p2_element_alg2_<preset>.json where the reference is ALG2)::

    python benchmarks/p2_element.py --n 1,2 --log2-bi 8,10,12 --jobs 2
    python benchmarks/p2_element.py --n 1,2 --log2-bi 10 --alg2 paper \
        --reference "alg2 paper"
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

from vpswim.cylinder import conic, solve_cylinder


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
            "status": level.res.status}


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
    p.add_argument("--jobs", type=int, default=1)
    args = p.parse_args(argv)
    _, _, _, grid_delta = table_grid(args.config)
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


if __name__ == "__main__":
    raise SystemExit(main())
