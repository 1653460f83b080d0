"""Benchmark the cylinder solvers over a fixed case set (CASES) or a sample of the table.

Usage::

    python benchmarks/cylinder.py --methods alg2[,conic] [--resolution default]
                                  [--cases n1_Bi10_perp,...] [--no-double]
                                  [--table-sample K [--seed S] [--config config.yaml]]
                                  [--heaviest K [--table results/table.nc]]

``--table-sample K`` replaces the fixed case set by K points drawn at random (seed S)
from the force table of the config: a sample weighted as the table is (half of its Bi
are below 3, one delta in 30 is pi/2), so its median ratio is the table's typical one.
``--heaviest K`` takes instead the K points a built table (default: the shipped one) took
longest to solve, by its ``seconds``: the solves whose memory bounds the table's.

For each case and method it prints iterations, seconds, Fx, Fz, the energy
gap, the peak resident memory of the process that ran the solve (each solve runs
in a fresh process, so the figure includes Clarabel's native memory and the
interpreter with vpswim imported), the one-time warm-up of that process and the
relative change of
(Fx, Fz) when the resolution is doubled. With two or more methods it also
prints, per case, the time ratio and the relative force difference of each
method against the first, and the median and total time ratios. Everything goes to
results/benchmarks/cylinder.json.

The warm-up is a ``coarse`` solve of WARMUP by the same method, run in the worker
before the timed solve and reported apart from it: it pays the lazy imports and
first-call set-up (about 0.3 s for either method), which a table job pays once for the
30 solves of its row (workflow/rules/table.smk) and a benchmark of one solve per
process would otherwise charge to every case.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import random
import resource
import statistics
import sys
import time

import numpy as np
import yaml
from _output import write_result
from _sample import load_table

from vpswim.cylinder import METHODS, solve_cylinder
from vpswim.workflow.config import check_config
from vpswim.workflow.grids import points

#: The case set: name -> (n, Bi, delta); weighted to what is slow for ALG2 (large Bi,
#: delta = pi/2, the window).
CASES: dict[str, tuple[float, float, float]] = {
    "n1_Bi10_perp": (1.0, 10.0, math.pi / 2),
    "n1_Bi100_perp": (1.0, 100.0, math.pi / 2),
    "n1_Bi1000_perp": (1.0, 1000.0, math.pi / 2),
    "n1_Bi4096_perp": (1.0, 4096.0, math.pi / 2),
    "n1_Bi100_d0.05": (1.0, 100.0, 0.05),
    "n1_Bi100_d1e-3": (1.0, 100.0, 1e-3),
    "n1_Bi1000_d1e-3": (1.0, 1000.0, 1e-3),
    "n0.5_Bi10_perp": (0.5, 10.0, math.pi / 2),
    "n2_Bi10_perp": (2.0, 10.0, math.pi / 2),
}
#: The warm-up solve (n, Bi, delta) of each worker process.
WARMUP = (1.0, 1.0, math.pi / 2)
#: A resolution and the one with twice the cells in each direction.
DOUBLED = {"coarse": "default", "default": "paper"}


def doubled(resolution: str | int) -> str | int | None:
    """The doubled resolution (None when no preset is finer)."""
    if isinstance(resolution, int):
        return 2 * resolution
    return DOUBLED.get(resolution)


def _solve(method: str, case: tuple[float, float, float], resolution: str | int) -> dict:
    """One solve in this process after a warm-up solve: the solution, its wall time, the
    warm-up's wall time and the process's peak RSS."""
    start = time.perf_counter()
    solve_cylinder(*WARMUP, method=method, resolution="coarse")
    warmup = time.perf_counter() - start
    start = time.perf_counter()
    sol = solve_cylinder(*case, method=method, resolution=resolution)
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux
    return {"sol": sol, "seconds": seconds, "warmup": warmup, "peak_MB": peak}


def table_sample(config_path: str, k: int, seed: int) -> dict[str, tuple[float, float, float]]:
    """k (n, Bi, delta) points drawn without replacement from the config's force table."""
    with open(config_path) as fh:
        grid = points(check_config(yaml.safe_load(fh)))
    drawn = random.Random(seed).sample(grid, k)
    return {f"n{n:g}_Bi{Bi:.4g}_d{d:.3g}": (n, Bi, d) for n, Bi, d in sorted(drawn)}


def heaviest(table_path: str | None, k: int) -> dict[str, tuple[float, float, float]]:
    """The k (n, Bi, delta) points of a force table with the largest recorded solve seconds."""
    ds = load_table(table_path)
    seconds = ds["seconds"].values
    order = np.argsort(seconds, axis=None)[::-1][:k]
    picked = [tuple(float(ds[c].values[i]) for c, i in zip(("n", "Bi", "delta"), idx,
                                                           strict=True))
              for idx in zip(*np.unravel_index(order, seconds.shape), strict=True)]
    return {f"n{n:g}_Bi{Bi:.4g}_d{d:.3g}": (n, Bi, d) for n, Bi, d in picked}


def run(method: str, case: tuple[float, float, float], resolution: str | int) -> dict:
    """One solve in a fresh process (untraced timing; peak RSS that sees native memory)."""
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        return pool.apply(_solve, (method, case, resolution))


def rel_change(a, b) -> float:
    """max relative change of (Fx, Fz) from solution a to b, relative to |F| of a."""
    scale = math.hypot(a.Fx, a.Fz)
    return max(abs(b.Fx - a.Fx), abs(b.Fz - a.Fz)) / scale


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--methods", default="alg2", help="comma-separated names from METHODS")
    parser.add_argument("--resolution", default="default")
    parser.add_argument("--cases", default=",".join(CASES), help="comma-separated case names")
    parser.add_argument("--no-double", action="store_true", help="skip the doubled resolution")
    parser.add_argument("--table-sample", type=int, default=0, metavar="K",
                        help="K random points of the config's force table instead of --cases")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--config", default="config.yaml")
    parser.add_argument("--heaviest", type=int, default=0, metavar="K",
                        help="the K points a table took longest to solve instead of --cases")
    parser.add_argument("--table", default=None, help="the table of --heaviest (default: shipped)")
    args = parser.parse_args(argv)
    methods = args.methods.split(",")
    if args.heaviest:
        case_set = heaviest(args.table, args.heaviest)
    elif args.table_sample:
        case_set = table_sample(args.config, args.table_sample, args.seed)
    else:
        case_set = CASES
    cases = list(case_set) if args.heaviest or args.table_sample else args.cases.split(",")
    unknown = [m for m in methods if m not in METHODS] + [c for c in cases if c not in case_set]
    if unknown:
        parser.error(f"unknown method or case: {', '.join(unknown)}")
    resolution = int(args.resolution) if args.resolution.isdigit() else args.resolution
    fine = None if args.no_double else doubled(resolution)
    print(f"# resolution {resolution}, doubled {fine}, methods {methods}", flush=True)
    print(f"{'case':24s} {'method':6s} {'iters':>6s} {'sec':>8s} {'Fx':>14s} {'Fz':>14s} "
          f"{'gap':>8s} {'MB':>7s} {'warm s':>6s} {'dF(2x)':>8s} conv", flush=True)
    times: dict[str, list[float]] = {m: [] for m in methods}
    rows, ratios_out = [], {}
    results: dict[str, dict[str, dict]] = {}
    for name in cases:
        results[name] = {}
        for method in methods:
            out = run(method, case_set[name], resolution)
            sol = out["sol"]
            change = rel_change(sol, run(method, case_set[name], fine)["sol"]) if fine else math.nan
            times[method].append(out["seconds"])
            rows.append({"case": name, "point": list(case_set[name]), "method": method,
                         "iterations": sol.iterations, "seconds": out["seconds"],
                         "Fx": sol.Fx, "Fz": sol.Fz, "energy_gap": sol.energy_gap,
                         "peak_MB": out["peak_MB"], "warmup": out["warmup"],
                         "dF_doubled": change, "converged": bool(sol.converged)})
            results[name][method] = out
            print(f"{name:24s} {method:6s} {sol.iterations:6d} {out['seconds']:8.2f} "
                  f"{sol.Fx:14.7g} {sol.Fz:14.7g} {sol.energy_gap:8.1e} {out['peak_MB']:7.1f} "
                  f"{out['warmup']:6.2f} "
                  f"{change:8.1e} {int(sol.converged)}", flush=True)
        for method in methods[1:]:
            a, b = results[name][methods[0]], results[name][method]
            print(f"{name:24s} {method}/{methods[0]}: time ratio "
                  f"{b['seconds'] / a['seconds']:.3g}, force difference "
                  f"{rel_change(a['sol'], b['sol']):.2e}", flush=True)
    for method in methods[1:]:
        ratios = [b / a for a, b in zip(times[methods[0]], times[method], strict=True)]
        ratios_out[f"{method}/{methods[0]}"] = {
            "median": statistics.median(ratios),
            "total": sum(times[method]) / sum(times[methods[0]])}
        print(f"# {method}/{methods[0]}: median time ratio {statistics.median(ratios):.3g}, "
              f"total {sum(times[method]) / sum(times[methods[0]]):.3g}", flush=True)
    write_result(__file__, {"resolution": resolution, "doubled": fine, "methods": methods,
                            "time_ratios": ratios_out, "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
