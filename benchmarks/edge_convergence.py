"""Is any grid converged at the window's edge? Refine the grid, then grow R, until F settles.

Usage::

    python benchmarks/edge_convergence.py [--n 0.5] [--log2-bi 10] [--s 6]
        [--grids 40x40,80x40,160x40,160x80] [--grow 1,2,4] [--cone rotated|power]
        [--jobs 2] [--config config.yaml]

For each (n, Bi) and each target window coordinate s = alpha_n Bi^(2/(n+1)) delta (2.10)
the table delta of ``--config`` nearest s (in log) is taken, and ``conic.solve``
(``default``) gives the starting outer radius R0. Then plain grids (radial x azimuthal
cells, ``--grids``, on the default preset's radial mapping) are solved on every radius
R = 1 + g (R0 - 1), g in ``--grow``, with the duality gap driven to
``conic.WINDOW_GAP_TOL``. Per solve it prints F_x, F_z, the outer yield radius (the one that
sets R, ``conic._outer_yield``; NaN where the yielded zone reaches R), the duality gap the
interior-point solve reached, its status, and the seconds.

Each solve is checked by the discrete minimum principle (:mod:`vpswim.cylinder.nesting`):
each earlier grid of ``--grids`` on the same R, interpolated onto it, is a feasible point of
its program, so a solve whose J_h exceeds the least of those by more than its own reported
duality gap is *refuted*: it is not its grid's minimiser, whatever its status. At the
window's edge F_x is a share sigma = |F_x sin delta| / D of 1e-6 to 1e-4 of the
dissipation, so an interior-point iterate that stops a few 1e-4 above the minimum in J_h
can carry an F_x wrong by a factor of ten while its energy identity holds.

The verdict per point, on the accuracy goal's scale (0.3 % of |F|), uses the solves that
are not refuted: ``grid`` is the move of F over the last two grid refinements on the
largest R, ``radius`` the move over the last two radii on the finest grid; the point is
settled when both are below 0.3 %. A yielded zone that reaches R on the largest R is
reported as such: no grid on that R can be converged.
Solves are appended to ``--solves`` (JSON lines) as they finish and not repeated, so a run
resumes; the verdicts go to results/benchmarks/edge_convergence.json.

``--cone power`` asks whether the formulation is to blame at n = 1/2 and 2: there
``conic_program`` writes phi through two rotated second-order cones, and for any other n
through Clarabel's power cone. The program is then solved at n (1 + POWER_SHIFT), whose phi
differs from n's by about 1e-9 of itself, far below the excesses in question; the
excesses are taken at n itself. Its solves go to their own log (``--solves`` with
``.power`` before the suffix).
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import sys
import time

import numpy as np
from _output import write_result
from _sample import PointLog, floats, snap, table_grid

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder import conic, nesting

#: The accuracy goal on |F| that a settled point's last two moves must meet.
SETTLED = 3e-3
FIELDS = ("n", "Bi", "delta", "grow", "nr", "ntheta")
#: The relative shift of n that makes ``conic_program`` use the power cone (``--cone power``).
POWER_SHIFT = 1e-9


def grids(text: str) -> list[tuple[int, int]]:
    return [tuple(int(k) for k in g.split("x")) for g in text.split(",")]  # type: ignore[misc]


def solve_sequence(task: tuple) -> list[dict]:
    """The grids of one radius in turn, each checked against the coarser ones (a worker's
    job): ``excess`` is (J_h - B) / B, B the least J_h of their prolongations."""
    n, Bi, delta, R0, g, order, cone = task
    n_program = n * (1.0 + POWER_SHIFT) if cone == "power" else n
    U = (math.sin(delta), math.cos(delta))
    R = 1.0 + g * (R0 - 1.0)
    records, solved = [], []
    for nr, ntheta in order:
        spec = {**conic.PRESETS["default"], "nr": nr, "ntheta": ntheta}
        t0 = time.process_time()
        level = conic._run(n_program, Bi, U, R, spec, (conic.default_tol(n, delta),
                                                       conic.WINDOW_GAP_TOL, None))
        solved.append((level.disc, level.res.y))
        records.append({
            "n": n, "Bi": Bi, "delta": delta, "grow": g, "nr": nr, "ntheta": ntheta, "R": R,
            "Fx": float(level.res.F[0]), "Fz": float(level.res.F[1]),
            "r_y": float(np.max(level.r_y)) if level.inside else math.nan,
            "status": level.res.status, "gap": float(level.res.gap),
            "cpu_s": time.process_time() - t0})
    # nesting.excesses runs from the finest; the first (coarsest) grid has nothing to check
    excess = [math.nan, *reversed(nesting.excesses(solved[::-1], n, Bi, U))]
    for rec, ex in zip(records, excess, strict=True):
        rec.update(excess=ex, refuted=bool(ex > rec["gap"]))
    return records


def verdict(solves: list[dict], order: list[tuple[int, int]], grow: list[float]) -> dict:
    """Moves of F (relative to |F|) over the last two grids and the last two radii, among
    the solves that are not refuted."""
    by = {(r["grow"], r["nr"], r["ntheta"]): r for r in solves if not r["refuted"]}

    def moves(keys: list[tuple]) -> list[float]:
        F = [np.array([by[k]["Fx"], by[k]["Fz"]]) for k in keys if k in by]
        pairs = zip(F[1:], F[:-1], strict=True)
        return [float(np.linalg.norm(a - b) / np.linalg.norm(b)) for a, b in pairs]

    grid_keys = [(grow[-1], *g) for g in order]
    radius_keys = [(g, *order[-1]) for g in grow]
    grid_moves, radius_moves = moves(grid_keys), moves(radius_keys)
    last = by.get((grow[-1], *order[-1]))
    reaches = last is not None and math.isnan(last["r_y"])
    settled = (len(grid_moves) >= 2 and max(grid_moves[-2:]) < SETTLED
               and len(radius_moves) >= 2 and max(radius_moves[-2:]) < SETTLED and not reaches)
    return {"grid_moves": grid_moves, "radius_moves": radius_moves, "reaches_R": reaches,
            "settled": settled, "refuted": sum(r["refuted"] for r in solves),
            "finest_unrefuted": max(((r["nr"], r["ntheta"]) for r in solves if not r["refuted"]),
                                    key=lambda grid: grid[0] * grid[1], default=None)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=floats, default=[0.5])
    p.add_argument("--log2-bi", type=floats, default=[10.0])
    p.add_argument("--s", type=floats, default=[6.0])
    p.add_argument("--grids", type=grids, default=grids("40x40,80x40,160x40,160x80"))
    p.add_argument("--grow", type=floats, default=[1.0, 2.0, 4.0])
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--cone", choices=("rotated", "power"), default="rotated")
    p.add_argument("--solves", default="results/benchmarks/edge_convergence.solves.jsonl")
    args = p.parse_args(argv)
    if args.cone == "power":
        stem, dot, suffix = args.solves.rpartition(".")
        args.solves = f"{stem}.power{dot}{suffix}"
    deltas = np.array([d for d in table_grid(args.config)[3] if d > 0.0])
    log = PointLog(args.solves, FIELDS)
    points = []
    for n in args.n:
        for Bi in (2.0**k for k in args.log2_bi):
            for s in args.s:
                delta = snap(deltas, s / float(window_coordinate(1.0, n, Bi)))
                sol = conic.solve(n, Bi, delta)
                points.append((n, Bi, delta, float(sol.grid["R"]), sol))
    tasks = [(n, Bi, delta, R0, g, args.grids, args.cone) for n, Bi, delta, R0, _ in points
             for g in args.grow
             if any("excess" not in (log.get((n, Bi, delta, g, *grid)) or {})
                    for grid in args.grids)]
    print(f"{'n':>4} {'Bi':>7} {'delta':>9} {'grow':>4} {'grid':>7} {'R':>6} {'Fx':>12} "
          f"{'Fz':>12} {'r_y':>6} {'gap':>8} {'excess':>9} {'cpu s':>6}  status")
    with multiprocessing.Pool(args.jobs) as pool:
        for records in pool.imap_unordered(solve_sequence, tasks):
            for rec in records:
                log.append(rec)
                print(f"{rec['n']:4g} {rec['Bi']:7.1f} {rec['delta']:9.3g} {rec['grow']:4g} "
                      f"{rec['nr']:>3}x{rec['ntheta']:<3} {rec['R']:6.2f} {rec['Fx']:12.6g} "
                      f"{rec['Fz']:12.6g} {rec['r_y']:6.2f} {rec['gap']:8.1e} "
                      f"{rec['excess']:9.1e} {rec['cpu_s']:6.0f}  {rec['status']}"
                      f"{'  REFUTED' if rec['refuted'] else ''}", flush=True)
    out = []
    for n, Bi, delta, R0, sol in points:
        solves = [r for r in log.done.values()
                  if (r["n"], r["Bi"], r["delta"]) == (n, Bi, delta) and "excess" in r]
        v = verdict(solves, args.grids, args.grow)
        s = float(window_coordinate(delta, n, Bi))
        print(f"n = {n:g}, Bi = {Bi:g}, delta = {delta:.3g} (s = {s:.2f}, R0 = {R0:.2f}; "
              f"default Fx = {sol.Fx:.6g} +- {sol.Fx_error:.2g}): grid moves "
              f"{', '.join(f'{m:.1e}' for m in v['grid_moves'])}; radius moves "
              f"{', '.join(f'{m:.1e}' for m in v['radius_moves'])}; "
              f"{v['refuted']} of {len(solves)} solves refuted, finest unrefuted grid "
              f"{v['finest_unrefuted']}; "
              f"{'settled' if v['settled'] else 'NOT settled'}"
              f"{' (yielded zone reaches R)' if v['reaches_R'] else ''}")
        out.append({"n": n, "Bi": Bi, "delta": delta, "s": s, "R0": R0, "default_Fx": sol.Fx,
                    "default_Fz": sol.Fz, "default_Fx_error": sol.Fx_error,
                    "default_Fz_error": sol.Fz_error, **v, "solves": solves})
    write_result(__file__, {"grids": args.grids, "grow": args.grow, "cone": args.cone,
                            "settled_below": SETTLED,
                            "points": out})
    return 0


if __name__ == "__main__":
    sys.exit(main())
