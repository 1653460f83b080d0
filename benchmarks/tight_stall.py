"""The stall stop of the window's tight interior-point solves, on and off, on window points.

Usage::

    python benchmarks/tight_stall.py [--n 0.5,1,2] [--limit 1e-9] [--bi 64,512,4096]
                                     [--delta 1e-6,1.149e-5,1.32e-4,1.516e-3,7.717e-3]

For every (n, Bi, delta) it runs ``conic.solve`` (``default`` preset) twice in one process:
with no tight solve stopped early, and with those at index n stopped once stalled below a
duality gap of ``--limit`` (``conic_program.TIGHT_STALL_GAP``). It prints each point's time
ratio (stopped / not), iterations, and the relative moves of Fx and Fz; then, per n, the
largest moves and the total time ratio, and writes them to results/benchmarks/tight_stall.json.
It measures ``conic_program.TIGHT_STALL_GAP`` (docs/solver.md).
"""

from __future__ import annotations

import argparse
import sys
import time

from _output import write_result
from _sample import floats

from vpswim.cylinder import conic, conic_program


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=floats, default=[0.5, 1.0, 2.0])
    parser.add_argument("--limit", type=float, default=1e-9)
    parser.add_argument("--bi", type=floats, default=[64.0, 512.0, 4096.0])
    parser.add_argument("--delta", type=floats,
                        default=[1e-6, 1.149e-5, 1.32e-4, 1.516e-3, 7.717e-3])
    args = parser.parse_args(argv)
    print(f"{'n':>4} {'Bi':>6} {'delta':>9} {'off s':>7} {'ratio':>6} {'it off/on':>10} "
          f"{'dFx':>8} {'dFz':>8}")
    points, summary = [], []
    for n in args.n:
        worst = [0.0, 0.0]
        seconds = [0.0, 0.0]
        for Bi in args.bi:
            for delta in args.delta:
                runs = []
                for policy in ({}, {n: args.limit}):
                    conic_program.TIGHT_STALL_GAP = policy
                    t0 = time.perf_counter()
                    sol = conic.solve(n, Bi, delta)
                    runs.append((time.perf_counter() - t0, sol))
                (t_off, off), (t_on, on) = runs
                dFx, dFz = abs(on.Fx / off.Fx - 1.0), abs(on.Fz / off.Fz - 1.0)
                worst = [max(worst[0], dFx), max(worst[1], dFz)]
                points.append({"n": n, "Bi": Bi, "delta": delta, "seconds_off": t_off,
                               "seconds_on": t_on, "iterations_off": off.iterations,
                               "iterations_on": on.iterations, "dFx": dFx, "dFz": dFz,
                               "converged": bool(on.converged)})
                seconds = [seconds[0] + t_off, seconds[1] + t_on]
                print(f"{n:4g} {Bi:6g} {delta:9.3g} {t_off:7.2f} {t_on / t_off:6.2f} "
                      f"{off.iterations:>4}/{on.iterations:<5} {dFx:8.1e} {dFz:8.1e}"
                      f"{'' if on.converged else '  (not converged)'}", flush=True)
        print(f"n = {n:g}: largest moves Fx {worst[0]:.1e}, Fz {worst[1]:.1e}; "
              f"total time ratio {seconds[1] / seconds[0]:.2f}", flush=True)
        summary.append({"n": n, "max_dFx": worst[0], "max_dFz": worst[1],
                        "time_ratio": seconds[1] / seconds[0]})
    write_result(__file__, {"limit": args.limit, "per_n": summary, "points": points})
    return 0


if __name__ == "__main__":
    sys.exit(main())
