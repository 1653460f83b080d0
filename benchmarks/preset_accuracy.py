"""How accurate is each conic preset over the table's range: a stratified sample against a
finer reference.

For every n of the config's grid, Bi = 2^k for k in ``--log2-bi`` and four delta per Bi
(pi/2, 0.2, the window's centre min(Bi^(-2/(n+1)), 0.04) and 1.15e-5, each snapped to the
config's delta grid), it solves each of ``--resolutions`` (presets, or integers k for a
plain k x k grid) with the conic method and takes the last one as the reference. It
prints, per point and per resolution, the relative error |dFx|/|Fx| and |dFz|/|F| and
the CPU seconds, and then the median and largest errors, the count above ``--goal`` and
the total CPU time per resolution. The reference's own Richardson correction is printed
as ``ref_est`` (an upper bound of its error if it is converging).

``--extra NAME=K`` adds a candidate preset: the ``default`` preset with K x K cells.
Each point's solves are appended to ``--points`` (JSON lines), and points already there
are not solved again, so an interrupted run resumes; the summary goes to
results/benchmarks/preset_accuracy.json::

    python benchmarks/preset_accuracy.py --extra r32=32,r48=48 \\
        --resolutions r32,default,r48,paper
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from _output import write_result
from _sample import PointLog, snap, table_grid

from vpswim.cylinder import conic, solve_cylinder

DELTA_TARGETS = (math.pi / 2, 0.2, None, 1.15e-5)  # None: the window's centre


def sample(deltas: list[float], log2_bi: list[int], ns: list[float]
           ) -> list[tuple[float, float, float]]:
    """(n, Bi, delta) points: each n, each Bi = 2^k, four deltas snapped to the grid."""
    grid = np.array([d for d in deltas if d > 0.0])
    out = []
    for n in ns:
        for k in log2_bi:
            Bi = 2.0**k
            targets = [min(Bi ** (-2.0 / (n + 1.0)), 0.04) if d is None else d
                       for d in DELTA_TARGETS]
            snapped = {snap(grid, d) for d in targets}
            out += [(float(n), Bi, d) for d in sorted(snapped)]
    return out


def solve(n: float, Bi: float, delta: float, resolution: str) -> dict:
    """One conic solve: forces, error estimates, certificate and CPU seconds."""
    t0 = time.process_time()
    sol = solve_cylinder(n, Bi, delta, method="conic",
                         resolution=int(resolution) if resolution.isdigit() else resolution)
    return {"Fx": sol.Fx, "Fz": sol.Fz, "Fx_error": sol.Fx_error, "Fz_error": sol.Fz_error,
            "converged": bool(sol.converged), "energy_gap": sol.energy_gap,
            "R": sol.grid["R"], "cpu": time.process_time() - t0}


def errors(rec: dict, res: str, ref: str) -> tuple[float, float, float]:
    """(|dFx|/|Fx|, |dFz|/|F|, estimate |Fx_error|/|Fx|) of ``res`` against ``ref``."""
    a, b = rec[res], rec[ref]
    F = math.hypot(b["Fx"], b["Fz"])
    fx = abs(b["Fx"]) if b["Fx"] != 0.0 else F
    return abs(a["Fx"] - b["Fx"]) / fx, abs(a["Fz"] - b["Fz"]) / F, a["Fx_error"] / fx


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--log2-bi", default="-10,-6,-2,2,5,8,11,13")
    p.add_argument("--n", default="", help="comma-separated n (default: the config's grid.n)")
    p.add_argument("--resolutions", default="default,paper")
    p.add_argument("--extra", default="", help="NAME=K,...: the default preset with K x K cells")
    p.add_argument("--goal", type=float, default=3e-3)
    p.add_argument("--points", default="results/benchmarks/preset_accuracy.points.jsonl")
    args = p.parse_args(argv)
    for item in filter(None, args.extra.split(",")):
        name, k = item.split("=")
        conic.PRESETS[name] = {**conic.PRESETS["default"], "nr": int(k), "ntheta": int(k)}
    _, grid_n, _, deltas = table_grid(args.config)
    resolutions = args.resolutions.split(",")
    ref = resolutions[-1]
    log = PointLog(args.points)
    print(f"{'n':>4} {'Bi':>9} {'delta':>9} | "
          + " ".join(f"{r + ' Fx/Fz %':>15}" for r in resolutions[:-1]) + " | ref_est %  cpu s")
    records = []
    ns = [float(v) for v in args.n.split(",")] if args.n else grid_n
    for n, Bi, delta in sample(deltas, [int(k) for k in args.log2_bi.split(",")], ns):
        rec = log.get((n, Bi, delta)) or {"n": n, "Bi": Bi, "delta": delta}
        missing = [r for r in resolutions if r not in rec]
        for r in missing:
            rec[r] = solve(n, Bi, delta, r)
        if missing:
            log.append(rec)
        records.append(rec)
        errs = [errors(rec, r, ref) for r in resolutions[:-1]]
        flag = "" if all(rec[r]["converged"] for r in resolutions) else "  UNCERTIFIED"
        print(f"{n:4g} {Bi:9.3g} {delta:9.3g} | "
              + " ".join(f"{ex * 100:7.3f}/{ez * 100:6.3f}" for ex, ez, _ in errs)
              + f" | {errors(rec, ref, ref)[2] * 100:7.3f}  "
              + " ".join(f"{rec[r]['cpu']:.1f}" for r in resolutions) + flag, flush=True)
    print(f"\n{len(records)} points; reference {ref!r}; goal {args.goal:.1%}")
    summary = {}
    for r in resolutions:
        cpu = sum(rec[r]["cpu"] for rec in records)
        if r == ref:
            print(f"{r:>8}: cpu {cpu:.0f} s")
            summary[r] = {"cpu": cpu}
            continue
        e = np.array([errors(rec, r, ref) for rec in records])
        worst = records[int(np.argmax(e[:, 0]))]
        print(f"{r:>8}: Fx median {np.median(e[:, 0]):.3%} max {e[:, 0].max():.3%} "
              f"(n={worst['n']:g}, Bi={worst['Bi']:g}, delta={worst['delta']:.3g}); "
              f"above goal {(e[:, 0] > args.goal).sum()}/{len(e)}; Fz/|F| max {e[:, 1].max():.3%};"
              f" cpu {cpu:.0f} s")
        summary[r] = {"Fx_median": float(np.median(e[:, 0])), "Fx_max": float(e[:, 0].max()),
                      "above_goal": int((e[:, 0] > args.goal).sum()), "points": len(e),
                      "Fz_over_F_max": float(e[:, 1].max()), "cpu": cpu}
    write_result(__file__, {"reference": ref, "goal": args.goal, "per_resolution": summary,
                            "points": records})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
