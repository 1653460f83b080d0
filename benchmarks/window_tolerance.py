"""Re-solve sampled window points of a default table at three interior-point settings.

Usage::

    python benchmarks/window_tolerance.py [--points results/points/conic-default]
                                          [--n 1] [--sample 20] [--seed 1]

For points of the point cache (``results/points/<method>-<resolution>``, written by
``snakemake``) with 0 < delta < 0.1 it rebuilds the finest level of the ``default`` preset
on the stored outer radius R and solves it at the plain tolerance and with the duality gap
driven to ``conic.WINDOW_GAP_TOL``, each without and with iterative refinement in the
first attempt. Per point it prints sigma = |Fx sin delta| / D, each solve's status,
accepted gap and iterations, and the relative move of Fx from the refined tight solve;
then each variant's total seconds and iterations; all of it goes to
results/benchmarks/window_tolerance.json. It measures ``conic.SIGMA_TIGHT``,
``conic.WINDOW_GAP_TOL`` and the refinement rule of ``conic_program.solve_program``
(docs/solver.md).
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
import time
from pathlib import Path

import netCDF4
from _output import write_result

from vpswim.cylinder import conic
from vpswim.cylinder.conic_program import solve_program


def points(root: Path, n: str) -> list[tuple[float, float, float]]:
    """(Bi, delta, R) of the cached points of index n with 0 < delta < 0.1."""
    out = []
    for path in sorted((root / f"n{n}").glob("Bi*/delta*.nc")):
        Bi, delta = float(path.parent.name[2:]), float(path.stem[5:])
        if 0.0 < delta < 0.1:
            with netCDF4.Dataset(path) as ds:
                out.append((Bi, delta, float(json.loads(ds.getncattr("grid"))["R"])))
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=Path, default=Path("results/points/conic-default"))
    parser.add_argument("--n", default="1", help="power-law index as in the cache: 0.5, 1, 2")
    parser.add_argument("--sample", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)
    found = points(args.points, args.n)
    if not found:
        parser.error(f"no cached points with 0 < delta < 0.1 under {args.points}/n{args.n}")
    chosen = sorted(random.Random(args.seed).sample(found, min(args.sample, len(found))))
    n = float(args.n)
    tol = conic.DEFAULT_TOL if n == 1.0 else conic.DEFAULT_TOL_POWER
    spec = conic.PRESETS["default"]
    variants = {"plain": (None, False), "plain+refine": (None, True),
                "tight": (conic.WINDOW_GAP_TOL, False),
                "tight+refine": (conic.WINDOW_GAP_TOL, True)}
    totals = {name: [0.0, 0, 0] for name in variants}  # seconds, iterations, reached the gap
    rows = []
    print(f"# n = {n}, {len(chosen)} of {len(found)} points, {spec['nr']}^2, tol {tol:.0e}")
    for Bi, delta, R in chosen:
        U = (math.sin(delta), math.cos(delta))
        disc = conic.discretise(n, Bi, R, spec, U)
        res = {}
        for name, (gap_tol, refine) in variants.items():
            start = time.perf_counter()
            res[name] = solve_program(disc, n, Bi, U, tol, gap_tol, refine)
            totals[name][0] += time.perf_counter() - start
            totals[name][1] += res[name].iterations
            totals[name][2] += int(gap_tol is not None and res[name].gap_tol <= gap_tol)
        ref = res["tight+refine"]
        sigma = abs(ref.F[0] * U[0]) / conic.dissipation(disc, ref, n, Bi)
        cols = " | ".join(f"{k} {r.status[:12]:12s} gap {r.gap_tol:.0e} it {r.iterations:3d}"
                          for k, r in res.items())
        moves = ", ".join(f"{k} {abs(res[k].F[0] / ref.F[0] - 1.0):.1e}"
                          for k in ("plain", "plain+refine", "tight"))
        print(f"Bi {Bi:9.4g} delta {delta:8.2e} sigma {sigma:7.1e} | {cols} | dFx: {moves}",
              flush=True)
        rows.append({"Bi": Bi, "delta": delta, "R": R, "sigma": sigma, **{
            k: {"status": r.status, "gap_tol": r.gap_tol, "iterations": r.iterations,
                "dFx": abs(r.F[0] / ref.F[0] - 1.0)} for k, r in res.items()}})
    for name, (seconds, iterations, reached) in totals.items():
        print(f"# {name:12s}: {seconds:7.2f} s, {iterations} iterations, "
              f"reached the tight gap on {reached} of {len(chosen)}")
    write_result(__file__, {"n": n, "tol": tol, "totals": {
        k: {"seconds": s, "iterations": i, "reached_tight_gap": r}
        for k, (s, i, r) in totals.items()}, "points": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
