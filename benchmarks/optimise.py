"""Benchmark of the gait optimiser (vpswim.optimise): time per optimisation and headline numbers.

Run ``python benchmarks/optimise.py [--table results/table.nc] [--n 0.5,1,2]
[--B_s 0.01,1,100,1000] [--modes 8] [--rho 2]``. Without ``--table`` a synthetic table
(tests/synthetic.py) stands in. Prints a summary and writes it, with every record, to
``results/benchmarks/optimise.json``.

Measured: the Newtonian optimum (2.7) per M against Lighthill's sawtooth (goal: within 0.5 %);
per (n, B_s) with the table law eta_opt, its margin over the best paper gait (unbounded and
within the curvature bound), the spread of the two starts, the swimmer solves, and the wall
and CPU time of one optimisation (goal: <= 60 s on one core); the largest B_s per n against
the burrowing prediction min Q s.t. (3.18); and the figure-10 set of the default config
(3 n x 6 B_s) on 2 cores, estimated from the mean CPU time (goal: <= 10 min).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from _output import write_result  # noqa: E402
from synthetic import synthetic_table  # noqa: E402

from vpswim.forcelaw import NewtonianLaw  # noqa: E402
from vpswim.optimise import (  # noqa: E402
    burrowing_bound,
    lighthill_sawtooth,
    minimum_burrowing_arclength,
    optimise,
)
from vpswim.table import ForceTable  # noqa: E402

#: Jobs of the default config's optimise section (3 n x 6 B_s).
DEFAULT_JOBS = 18


def _floats(text: str) -> list[float]:
    return [float(x) for x in text.split(",") if x]


def _timed(fn):
    t0, c0 = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - t0, time.process_time() - c0


def newtonian(modes: list[int]) -> list[dict]:
    """Newtonian optima without a curvature bound, per M."""
    eta_L = lighthill_sawtooth()["eta"]
    out = []
    for m in modes:
        opt, wall, cpu = _timed(lambda m=m: optimise(1.0, 0.0, NewtonianLaw(), modes=m, rho=0.0,
                                                     compare=False))
        out.append({"modes": m, "eta": opt.eta, "lighthill": eta_L,
                    "deficit_percent": 100 * (1 - opt.eta / eta_L), "solves": opt.solves,
                    "wall_s": wall, "cpu_s": cpu})
        print(f"Newtonian M = {m:2d}: eta = {opt.eta:.6f} ({out[-1]['deficit_percent']:.3f} % "
              f"below {eta_L:.6f}), {opt.solves} solves, {wall:.1f} s", flush=True)
    return out


def table_law(law, n_values, B_values, modes, rho) -> list[dict]:
    """One optimisation per (n, B_s) with ``law``."""
    out = []
    for n in n_values:
        for B_s in B_values:
            opt, wall, cpu = _timed(lambda n=n, B_s=B_s: optimise(n, B_s, law, modes=modes,
                                                                  rho=rho))
            best = max(opt.paper, key=lambda k: opt.paper[k][1])
            out.append({"n": n, "B_s": B_s, "eta": opt.eta, "a": opt.a, "W_s": opt.W_s,
                        "margin": opt.margin, "margin_feasible": opt.margin_feasible,
                        "best_paper_gait": best, "best_paper_eta": opt.paper[best][1],
                        "best_paper_a": opt.paper[best][0],
                        "paper": {k: list(v) for k, v in opt.paper.items()},
                        "spread": opt.spread, "converged": opt.converged, "roots": opt.roots,
                        "min_radius": opt.min_radius, "solves": opt.solves,
                        "coefficients": [float(b) for b in opt.coefficients],
                        "wall_s": wall, "cpu_s": cpu})
            print(f"n = {n:g}, B_s = {B_s:g}: eta = {opt.eta:.4f} (a = {opt.a:.4f}), best paper "
                  f"{best} {opt.paper[best][1]:.4f} (margin {opt.margin:+.4f}, within the bound "
                  f"{opt.margin_feasible:+.4f}), spread {opt.spread:.1e}, {opt.solves} solves, "
                  f"{wall:.1f} s wall, {cpu:.1f} s CPU", flush=True)
    return out


def summary(args, newt, rows, prediction) -> str:
    cpu = [r["cpu_s"] for r in rows]
    lines = ["# Gait optimiser benchmark", "",
             f"Force law: {args.table or 'synthetic table (tests/synthetic.py)'}; M = "
             f"{args.modes}, smallest radius of curvature {args.rho:g} R at lambda/R = 40.", "",
             "## Newtonian (2.7) against Lighthill's sawtooth (1 - 2^-1/2)^2", "",
             "| M | eta | below Lighthill | solves | wall s |", "|---|---|---|---|---|"]
    lines += [f"| {r['modes']} | {r['eta']:.6f} | {r['deficit_percent']:.3f} % | {r['solves']} "
              f"| {r['wall_s']:.1f} |" for r in newt]
    lines += ["", "## Table law", "",
              "| n | B_s | eta_opt | a | best paper gait (eta, a) | margin | margin in bound | "
              "spread | roots | solves | wall s | CPU s |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r['n']:g} | {r['B_s']:g} | {r['eta']:.4f} | {r['a']:.4f} | "
              f"{r['best_paper_gait']} ({r['best_paper_eta']:.4f}, {r['best_paper_a']:.4f}) | "
              f"{r['margin']:+.4f} | {r['margin_feasible']:+.4f} | {r['spread']:.1e} | "
              f"{r['roots']} | {r['solves']} | {r['wall_s']:.1f} | {r['cpu_s']:.1f} |"
              for r in rows]
    if rows:
        lines += ["", f"One optimisation: {np.mean(cpu):.1f} s CPU on average, "
                  f"{np.max(cpu):.1f} s at most (goal <= 60 s on one core).",
                  f"The default config's figure-10 set ({DEFAULT_JOBS} jobs) on 2 cores: about "
                  f"{DEFAULT_JOBS * np.mean(cpu) / 2 / 60:.1f} min (goal <= 10 min)."]
    lines += ["", "## Plastic limit: eta_opt at the largest B_s against 1/Q_min s.t. (3.18)", "",
              f"1/Q_min over the same gaits and bound: {prediction:.4f}; closed form without "
              f"the bound beta/sqrt(beta^2 + 4) = {burrowing_bound()['eta']:.4f}.", ""]
    for n in sorted({r["n"] for r in rows}):
        last = max((r for r in rows if r["n"] == n), key=lambda r: r["B_s"])
        lines.append(f"- n = {n:g}, B_s = {last['B_s']:g}: eta_opt = {last['eta']:.4f}, gap "
                     f"{100 * (last['eta'] / prediction - 1):+.2f} %")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--table", help="force table (NetCDF); default: a synthetic table")
    p.add_argument("--n", default="0.5,1,2")
    p.add_argument("--B_s", default="0.01,1,100,1000")
    p.add_argument("--modes", type=int, default=8)
    p.add_argument("--rho", type=float, default=2.0)
    p.add_argument("--newtonian-modes", default="2,4,8,16")
    args = p.parse_args(argv)
    law = (ForceTable.from_netcdf(args.table) if args.table
           else ForceTable(synthetic_table()))
    newt = newtonian([int(m) for m in _floats(args.newtonian_modes)])
    rows = table_law(law, _floats(args.n), _floats(args.B_s), args.modes, args.rho)
    prediction = 1.0 / minimum_burrowing_arclength(args.modes, args.rho)[0]
    record = {"table": args.table, "modes": args.modes, "rho": args.rho,
              "newtonian": newt, "table_law": rows, "burrowing_prediction": prediction}
    text = summary(args, newt, rows, prediction)
    print(text)
    write_result(__file__, {**record, "summary": text})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
