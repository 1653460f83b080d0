"""What Clarabel's settings cost and what they buy: the full solve at two settings.

Usage::

    python benchmarks/tolerance_cost.py [--factor 10 | --refine | --no-refine]
                                        [--resolution default] [--per-regime 6] [--seed 7]
                                        [--config config.yaml]

Draws a stratified sample of the table grid of ``--config`` (``error_bars.sample``, every
regime but the deep window, whose points are the linear response and solve no program)
and solves each point with ``conic.solve`` at ``--resolution`` twice: at the present
``conic.DEFAULT_TOL`` and ``conic.DEFAULT_TOL_POWER``, and with both multiplied by
``--factor`` (or, with ``--refine``, at the same tolerances with iterative refinement of
every KKT solve, which ``conic_program.solve_program`` otherwise leaves off on grids of up
to ``REFINE_CELLS`` cells for most first attempts; with ``--no-refine``, with it off for
every first attempt, grids above ``REFINE_CELLS`` included), in alternating order so that
the machine's drift falls on both. The tight window gap
(``conic.WINDOW_GAP_TOL``, where sigma < ``conic.SIGMA_TIGHT``) is the same in both.

Per point it prints the two times, iterations and solves, and how far each force moved,
as a share of |F| and of the present setting's error bar; then per regime and overall the
time ratio (variant / present), the largest moves, and whether every point stayed
certified. The result goes to results/benchmarks/tolerance_cost.json (with ``--refine``,
tolerance_cost_refine.json; with ``--no-refine``, tolerance_cost_norefine.json; another
resolution than ``default`` adds its name). It measures ``conic.DEFAULT_TOL`` and
``DEFAULT_TOL_POWER``, the refinement rule on the ``default`` grids and, with
``--no-refine --resolution paper``, what ``REFINE_CELLS`` does on the ``paper`` preset's
finest level (docs/solver.md, "Tolerances").
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np
from _output import write_result
from _sample import REGIMES, table_grid
from error_bars import sample

from vpswim.cylinder import conic


def solve_at(n: float, Bi: float, delta: float, factor: float, base: tuple[float, float],
             refine: bool | None = None, resolution: str = "default"):
    """``conic.solve`` at ``resolution`` with both plain tolerances ``factor`` times
    ``base`` and ``refine``; (solution, seconds)."""
    conic.DEFAULT_TOL, conic.DEFAULT_TOL_POWER = base[0] * factor, base[1] * factor
    try:
        start = time.perf_counter()
        sol = conic.solve(n, Bi, delta, resolution=resolution, refine=refine)
        return sol, time.perf_counter() - start
    finally:
        conic.DEFAULT_TOL, conic.DEFAULT_TOL_POWER = base


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--factor", type=float, default=10.0)
    group = p.add_mutually_exclusive_group()
    group.add_argument("--refine", action="store_true",
                       help="compare with iterative refinement on, at the present tolerances")
    group.add_argument("--no-refine", action="store_true",
                       help="compare with iterative refinement off, at the present tolerances")
    p.add_argument("--resolution", default="default", choices=tuple(conic.PRESETS))
    p.add_argument("--per-regime", type=int, default=6)
    p.add_argument("--seed", type=int, default=7)
    args = p.parse_args(argv)
    _, ns, bis, deltas = table_grid(args.config)
    points = [pt for pt in sample(ns, bis, deltas, args.per_regime, args.seed, 1.0)
              if pt[0] != "deep"]
    base = (conic.DEFAULT_TOL, conic.DEFAULT_TOL_POWER)
    refine = True if args.refine else (False if args.no_refine else None)
    variant = (args.factor, None) if refine is None else (1.0, refine)
    print(f"# {len(points)} points at resolution {args.resolution}; tolerances "
          f"{base[0]:.0e}, {base[1]:.0e} against "
          + (f"{args.factor:g} times them" if refine is None
             else f"refinement {'on' if refine else 'off'}"))
    rows = []
    for i, (name, n, Bi, delta) in enumerate(points):
        settings = [(1.0, None), variant][:: 1 if i % 2 == 0 else -1]
        runs = dict(zip(settings, (solve_at(n, Bi, delta, f, base, r, args.resolution)
                                   for f, r in settings), strict=True))
        (now, t_now), (loose, t_loose) = runs[(1.0, None)], runs[variant]
        size = math.hypot(now.Fx, now.Fz)
        moves = [abs(loose.Fx - now.Fx), abs(loose.Fz - now.Fz)]
        bars = [now.Fx_error, now.Fz_error]
        row = {"regime": name, "n": n, "Bi": Bi, "delta": delta,
               "seconds": [t_now, t_loose], "iterations": [now.iterations, loose.iterations],
               "solves": [now.grid.get("solves"), loose.grid.get("solves")],
               "converged": [bool(now.converged), bool(loose.converged)],
               "move_of_F": max(moves) / size,
               "move_of_bar": max((m / b if b > 0.0 else (0.0 if m == 0.0 else math.inf))
                                  for m, b in zip(moves, bars, strict=True))}
        rows.append(row)
        print(f"{name:10s} n={n:g} Bi={Bi:<9.4g} delta={delta:<9.3g} "
              f"{t_now:6.2f} s -> {t_loose:6.2f} s, it {now.iterations} -> {loose.iterations}, "
              f"moved {row['move_of_F']:.1e} of |F}}, {row['move_of_bar']:.1e} of the bar"
              f"{'' if all(row['converged']) else '  NOT CERTIFIED'}", flush=True)
    summary = {}
    for name in [*REGIMES, "all"]:
        sel = [r for r in rows if name in ("all", r["regime"])]
        if not sel:
            continue
        t = np.array([r["seconds"] for r in sel]).sum(axis=0)
        summary[name] = {"points": len(sel), "seconds": t.tolist(), "ratio": t[1] / t[0],
                         "max_move_of_F": max(r["move_of_F"] for r in sel),
                         "max_move_of_bar": max(r["move_of_bar"] for r in sel),
                         "certified": [sum(r["converged"][k] for r in sel) for k in (0, 1)]}
        s = summary[name]
        print(f"# {name:10s} {s['points']:3d} points: time ratio {s['ratio']:.3f}; largest move "
              f"{s['max_move_of_F']:.1e} of |F|, {s['max_move_of_bar']:.2e} of the bar; "
              f"certified {s['certified'][0]} -> {s['certified'][1]}")
    tag = {True: "_refine", False: "_norefine", None: ""}[refine]
    if args.resolution != "default":
        tag += f"_{args.resolution}"
    write_result(__file__.replace(".py", f"{tag}.py"),
                 {"factor": variant[0], "refine": refine, "resolution": args.resolution,
                  "tolerances": list(base), "summary": summary, "points": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
