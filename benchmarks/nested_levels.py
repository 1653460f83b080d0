"""Are the table's solves minimisers of their programs? The nested-level check over a band of
the table grid.

Usage::

    python benchmarks/nested_levels.py [--n 0.5] [--log2-bi-min 11] [--s 1,30]
                                       [--config config.yaml] [--jobs 2]

For every table point of ``--config`` with n in ``--n``, Bi >= 2^``--log2-bi-min`` and window
coordinate s = alpha_n Bi^(2/(n+1)) delta (2.10) in the ``--s`` range, ``conic.solve``
(``default``) fixes R, and its three Richardson levels are solved again on that R
(``error_bars.reference`` with the default's own cells). Each level is checked against the
coarser ones prolonged onto it (:mod:`vpswim.cylinder.nesting`); a level whose J_h lies above
such a point by more than its own duality gap is *refuted*: it is not its grid's minimiser.
Per point it prints s, R, the default F_x and its bar, the excesses of the 40- and 20-cell
levels and the verdict; then the count. The points go to results/benchmarks/nested_levels.json.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import sys

from _output import write_result
from _sample import floats, table_grid
from error_bars import reference

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder import conic


def check(point: tuple[float, float, float]) -> dict:
    """The default solve and its re-solved, checked levels at one point (a worker's job)."""
    n, Bi, delta = point
    sol = conic.solve(n, Bi, delta)
    levels = reference(n, Bi, delta, sol.grid, sol.grid["ntheta"])
    return {"n": n, "Bi": Bi, "delta": delta, "s": float(window_coordinate(delta, n, Bi)),
            "R": sol.grid["R"], "Fx": sol.Fx, "Fx_error": sol.Fx_error, "Fz": sol.Fz,
            "resolved_Fx": levels["Fx"], "excess": levels["excess"],
            "refuted": levels["refuted"]}


def same(rec: dict) -> bool:
    """Whether the re-solved levels extrapolate to the default's F_x (they are its levels)."""
    return math.isclose(rec["Fx"], rec["resolved_Fx"], rel_tol=1e-9)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=floats, default=[0.5])
    p.add_argument("--log2-bi-min", type=float, default=11.0)
    p.add_argument("--s", type=floats, default=[1.0, 30.0])
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--jobs", type=int, default=2)
    args = p.parse_args(argv)
    _, ns, bis, deltas = table_grid(args.config)
    points = [(n, Bi, d) for n in ns if n in args.n for Bi in bis if Bi >= 2.0**args.log2_bi_min
              for d in deltas if d > 0.0
              and args.s[0] <= float(window_coordinate(d, n, Bi)) <= args.s[1]]
    print(f"{len(points)} points; {'n':>4} {'Bi':>7} {'delta':>9} {'s':>6} {'R':>5} "
          f"{'Fx':>11} {'bar':>8} {'excess 40':>9} {'excess 20':>9}")
    out = []
    with multiprocessing.Pool(args.jobs) as pool:
        for rec in pool.imap_unordered(check, points):
            out.append(rec)
            print(f"{'':>10}{rec['n']:4g} {rec['Bi']:7.0f} {rec['delta']:9.3g} {rec['s']:6.2f} "
                  f"{rec['R']:5.2f} {rec['Fx']:11.6g} {rec['Fx_error']:8.2g} "
                  f"{rec['excess'][0]:9.1e} {rec['excess'][1]:9.1e}"
                  f"{'  REFUTED' if rec['refuted'] else ''}"
                  f"{'' if same(rec) else '  RE-SOLVE DIFFERS'}",
                  flush=True)
    refuted = sum(r["refuted"] for r in out)
    print(f"{refuted} of {len(out)} points have a refuted level")
    write_result(__file__, {"n": args.n, "log2_bi_min": args.log2_bi_min, "s": args.s,
                            "refuted": refuted, "points": sorted(
                                out, key=lambda r: (r["n"], r["Bi"], r["delta"]))})
    return 0


if __name__ == "__main__":
    sys.exit(main())
