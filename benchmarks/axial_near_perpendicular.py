"""F_z near delta = pi/2 against ALG2: how well conic's grid resolves the wall layer.

Near delta = pi/2 the axial velocity cos(delta) is small and shears almost only across
the viscous wall layer (A9), so F_z is a sensitive test of the radial grid there (F_x is
not). For every n of the config, Bi = 2^k for k in ``--log2-bi`` and every second delta of
the config's grid in (``--min-delta``, pi/2), it solves ALG2 ``default`` (the reference:
its default and paper presets agree to 0.03 % at n = 1/2, Bi = 32, delta = 1.42) and conic
``default`` with each thin-layer wall fraction of ``--walls`` (``conic.WALL_FRACTION`` is
the default's), and prints |dFz|/|Fz|, |dFx|/|Fx|, conic's own F_z error estimate, whether
both components meet the accuracy goal of ``error_bars.py`` against ALG2, and the CPU
seconds (``--jobs`` points at a time); then, per wall fraction, the median and largest
errors, the count above ``--goal`` and the count missing the accuracy goal, also written to
results/benchmarks/axial_near_perpendicular.json. It measures ``conic.WALL_FRACTION``
(docs/solver.md), and maps the F_z error near pi/2 at large Bi::

    python benchmarks/axial_near_perpendicular.py --walls 0.3,0.45
    python benchmarks/axial_near_perpendicular.py --log2-bi 8,10,12 --min-delta 0.7 --jobs 2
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


def timed(n: float, Bi: float, delta: float, method: str, resolution: str):
    """A solve and its CPU seconds."""
    t0 = time.process_time()
    sol = solve_cylinder(n, Bi, delta, method=method, resolution=resolution)
    return sol, time.process_time() - t0


def solve_point(task: tuple[float, float, float, list[float]]) -> dict:
    """ALG2 ``default`` and conic at each wall fraction at one point: the printed row and
    the records (none where ALG2 does not converge)."""
    n, Bi, delta, walls = task
    for w in walls:
        conic.PRESETS[f"wall{w:g}"] = {**conic.PRESETS["default"], "wall": w}
    ref, cpu = timed(n, Bi, delta, "alg2", "default")
    if not ref.converged:
        return {"row": f"{n:4g} {Bi:8.4g} {delta:6.3f} | ALG2 unconverged, skipped", "records": []}
    row = f"{n:4g} {Bi:8.4g} {delta:6.3f} | {ref.Fz:11.6g} {cpu:5.1f} |"
    records = []
    for w in walls:
        sol, cpu = timed(n, Bi, delta, "conic", f"wall{w:g}")
        ez, ex = abs(sol.Fz / ref.Fz - 1.0), abs(sol.Fx / ref.Fx - 1.0)
        est = abs(sol.Fz_error / sol.Fz)
        size = math.hypot(ref.Fx, ref.Fz)
        goal = all(meets_goal(abs(getattr(sol, c) - getattr(ref, c)), getattr(ref, c), size)
                   for c in ("Fx", "Fz"))
        records.append({"n": n, "Bi": Bi, "delta": delta, "wall": w, "dFz": ez, "dFx": ex,
                        "Fz_estimate": est, "Fz": sol.Fz, "Fz_alg2": ref.Fz, "goal": goal,
                        "cpu": cpu})
        row += (f" {ez * 100:9.3f} {ex * 100:5.3f} {est * 100:5.2f} {'yes' if goal else 'no':>4}"
                f" {cpu:4.1f} |")
    return {"row": row, "records": records}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--n", default="", help="comma-separated n (default: the config's grid.n)")
    p.add_argument("--log2-bi", default="-4,-1,2,5")
    p.add_argument("--min-delta", type=float, default=0.9)
    p.add_argument("--walls", default=str(conic.WALL_FRACTION))
    p.add_argument("--goal", type=float, default=3e-3)
    p.add_argument("--jobs", type=int, default=1)
    args = p.parse_args(argv)
    _, grid_n, _, grid_delta = table_grid(args.config)
    ns = [float(v) for v in args.n.split(",")] if args.n else grid_n
    deltas = [d for d in grid_delta if args.min_delta < d < 0.5 * math.pi][::2]
    walls = [float(w) for w in args.walls.split(",")]
    tasks = [(n, 2.0 ** int(k), delta, walls) for n in ns for k in args.log2_bi.split(",")
             for delta in deltas]
    print(f"{'n':>4} {'Bi':>8} {'delta':>6} | ALG2 Fz       cpu | "
          + " | ".join(f"wall {w:g}: dFz % dFx % est % goal cpu" for w in walls), flush=True)
    rows = []
    with multiprocessing.Pool(args.jobs) as pool:
        for out in pool.imap(solve_point, tasks):
            print(out["row"], flush=True)
            rows += out["records"]
    summary = []
    for w in walls:
        e = np.array([(r["dFz"], r["dFx"]) for r in rows if r["wall"] == w])
        missed = sum(not r["goal"] for r in rows if r["wall"] == w)
        print(f"wall {w:g}: {len(e)} points; Fz median {np.median(e[:, 0]):.3%}, max "
              f"{e[:, 0].max():.3%}, above {args.goal:.2%} {(e[:, 0] > args.goal).sum()}; Fx "
              f"median {np.median(e[:, 1]):.3%}, max {e[:, 1].max():.3%}; accuracy goal "
              f"missed at {missed}")
        summary.append({"wall": w, "points": len(e), "Fz_median": float(np.median(e[:, 0])),
                        "Fz_max": float(e[:, 0].max()),
                        "above_goal": int((e[:, 0] > args.goal).sum()),
                        "accuracy_goal_missed": missed,
                        "Fx_median": float(np.median(e[:, 1])), "Fx_max": float(e[:, 1].max())})
    write_result(__file__, {"goal": args.goal, "per_wall": summary, "points": rows})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
