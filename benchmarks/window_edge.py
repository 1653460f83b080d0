"""The default preset near the window's edge against a radially refined solve on the same R.

Usage::

    python benchmarks/window_edge.py [--n 0.5,1,2] [--log2-bi 7,8.5,10,11.5,13]
                                     [--s 1,10] [--ref 160x40] [--config config.yaml]

For every table delta of ``--config`` whose window coordinate s = alpha_n Bi^(2/(n+1)) delta
(2.10) lies in the ``--s`` range, it solves the point with ``conic.solve`` (``default``) and
then a plain ``--ref`` grid (radial x azimuthal cells) on the solution's outer radius R, with
the duality gap driven to ``conic.WINDOW_GAP_TOL``. It prints per point s, R, Fx, the error
estimate and the difference from the reference (both relative to |F|), and flags the points
where the difference exceeds twice the estimate and 0.3 %. The reference has its own
azimuthal error (0.1-0.5 % at 40 cells), so a flag is evidence, not proof. The points and
the count go to results/benchmarks/window_edge.json. It measures ``conic.EDGE_BAND`` and
``conic.EDGE_RADIAL`` (docs/solver.md).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

from _output import write_result
from _sample import floats, table_grid

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder import conic
from vpswim.cylinder.conic_program import solve_program


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=floats, default=[0.5, 1.0, 2.0])
    parser.add_argument("--log2-bi", type=floats, default=[7.0, 8.5, 10.0, 11.5, 13.0])
    parser.add_argument("--s", type=floats, default=[1.0, 10.0])
    parser.add_argument("--ref", default="160x40")
    parser.add_argument("--config", type=Path, default=Path("config.yaml"))
    args = parser.parse_args(argv)
    nr, ntheta = (int(k) for k in args.ref.split("x"))
    deltas = table_grid(args.config)[3]
    print(f"{'n':>4} {'Bi':>7} {'delta':>9} {'s':>5} {'R':>5} {'Fx':>11} {'estimate':>8} "
          f"{'ref Fx':>11} {'diff':>9} {'sec':>5}")
    flagged, total = 0, 0
    rows = []
    for n in args.n:
        for Bi in (2.0**k for k in args.log2_bi):
            for delta in deltas:
                s = float(window_coordinate(delta, n, Bi)) if delta > 0.0 else 0.0
                if not args.s[0] <= s <= args.s[1]:
                    continue
                t0 = time.perf_counter()
                sol = conic.solve(n, Bi, delta)
                U = (math.sin(delta), math.cos(delta))
                spec = {**conic.PRESETS["default"], "nr": nr, "ntheta": ntheta}
                disc = conic.discretise(n, Bi, sol.grid["R"], spec, U)
                tol = conic.default_tol(n, delta)
                ref = solve_program(disc, n, Bi, U, tol, conic.WINDOW_GAP_TOL)
                F = math.hypot(sol.Fx, sol.Fz)
                estimate = math.hypot(sol.Fx_error, sol.Fz_error) / F
                diff = (sol.Fx - float(ref.F[0])) / F
                flag = abs(diff) > max(2.0 * estimate, 3e-3)
                flagged, total = flagged + flag, total + 1
                rows.append({"n": n, "Bi": Bi, "delta": delta, "s": s, "R": sol.grid["R"],
                             "Fx": sol.Fx, "estimate": estimate, "ref_Fx": float(ref.F[0]),
                             "diff": diff, "flag": bool(flag)})
                print(f"{n:4g} {Bi:7.1f} {delta:9.3g} {s:5.2f} {sol.grid['R']:5.2f} "
                      f"{sol.Fx:11.6g} {estimate:8.1e} {float(ref.F[0]):11.6g} {diff:+9.1e} "
                      f"{time.perf_counter() - t0:5.1f}{'  FLAG' if flag else ''}", flush=True)
    print(f"{flagged} of {total} points differ from the {args.ref} reference by more than "
          "twice their estimate and 0.3 %")
    write_result(__file__, {"reference": args.ref, "flagged": flagged, "points": total,
                            "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
