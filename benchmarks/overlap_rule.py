"""Does the row's overlap rule beat the full solve between the two overlap angles?

Usage::

    python benchmarks/overlap_rule.py [--points results/benchmarks/error_bars.points.jsonl ...]
                                      [--moved OLD.nc NEW.nc] [--threshold 0.01] [--jobs 2]
                                      [--log results/benchmarks/overlap_rule.points.jsonl]

Below the overlap angle the table holds F_x = delta L(n, Bi) (App. A.2, :mod:`vpswim.cylinder.
linear_window`). The overlap is chosen per (n, Bi) from the solution: the full ``default``
solve at the candidate angle delta_a (s = ``S_CANDIDATE``, capped at ``DELTA_OVERLAP``) is
the overlap where ``linear_window.accepts`` it (both departures from the linear response,
|F_x / (delta_a L) - 1| and |F_z / F_z,2 - 1|, lie within that solve's own relative error
estimates), else the one at delta_c (s = ``S_OVERLAP``). So in delta_c <= delta < delta_a
a row holds either the linear response or the full program. This benchmark measures
whether that choice is right: at every point there it solves both, the full program
(``conic._full``) and the rule's value (``conic.solve``), and compares their F_x with a
reference two refinements finer (``error_bars.reference`` on the full solve's grid).

The points are the certified references of ``--points`` (``error_bars.py`` logs: a held-out
sample) in that band, and with ``--moved OLD NEW`` the points of the band where F_x differs
between two tables by more than ``--threshold`` of itself (a table built with the rule
against one built without it, so the points the rule moved); their references are solved
(1-3 CPU-minutes each) and appended to ``--log``, so an interrupted run resumes.

It prints per point the error of each value per F_x, its bar and whether the bar holds, and
whether the 1 % goal of the window is met; then the totals. The rows go to
results/benchmarks/overlap_rule.json.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
from functools import cache

import numpy as np
import xarray as xr
from _output import write_result
from _sample import PointLog
from error_bars import REL_GOAL, certified, in_band, reference

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder import conic


def moved(old: str, new: str, threshold: float) -> list[tuple[float, float, float]]:
    """The band's points whose F_x differs between two tables by more than ``threshold``."""
    with xr.open_dataset(old) as a, xr.open_dataset(new) as b, np.errstate(invalid="ignore"):
        change = np.abs(b["Fx"].values / a["Fx"].values - 1.0)  # NaN at delta = 0
        ns, bis, deltas = (a[k].values for k in ("n", "Bi", "delta"))
    return [(float(ns[i]), float(bis[j]), float(deltas[k]))
            for i, j, k in zip(*np.nonzero(change > threshold), strict=True)
            if in_band(float(ns[i]), float(bis[j]), float(deltas[k]))]


@cache
def values(n: float, Bi: float, delta: float) -> tuple:
    """(the full program, the rule's value) at one point."""
    return conic._full(n, Bi, delta, "default", None, None, None), conic.solve(n, Bi, delta)


def solve_reference(point: tuple[float, float, float]) -> dict:
    n, Bi, delta = point
    full, _ = values(n, Bi, delta)
    return {"n": n, "Bi": Bi, "delta": delta, "reference": reference(n, Bi, delta, full.grid,
                                                                     160)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", nargs="*", default=[])
    p.add_argument("--moved", nargs=2, metavar=("OLD", "NEW"))
    p.add_argument("--threshold", type=float, default=0.01)
    p.add_argument("--log", default="results/benchmarks/overlap_rule.points.jsonl")
    p.add_argument("--jobs", type=int, default=1)
    args = p.parse_args(argv)
    records = {key: rec for path in args.points for key, rec in PointLog(path).done.items()
               if rec.get("reference") and rec.get("regime") != "deep" and in_band(*key)}
    if args.moved:
        points, log = moved(*args.moved, args.threshold), PointLog(args.log)
        todo = [pt for pt in points if log.get(pt) is None]
        print(f"# {len(todo)} moved points to solve references for", flush=True)
        with multiprocessing.Pool(args.jobs) as pool:
            for rec in pool.imap_unordered(solve_reference, todo):
                log.append(rec)
        records.update({pt: log.get(pt) for pt in points})
    rows = []
    print(f"{'n':>4} {'Bi':>8} {'delta':>9} {'s':>5} | {'full err':>9} {'bar':>8} | "
          f"{'rule err':>9} {'bar':>8} {'route':>8}")
    for (n, Bi, delta), rec in sorted(records.items()):
        ref = rec["reference"]
        if not certified(ref):
            continue
        full, rule = values(n, Bi, delta)
        linear = bool(rule.grid.get("linear_response"))
        row = {"n": n, "Bi": Bi, "delta": delta, "s": float(window_coordinate(delta, n, Bi)),
               "reference_Fx": ref["Fx"], "reference_est": ref["Fx_est"], "linear": linear}
        for name, sol in (("full", full), ("rule", rule)):
            err = abs(sol.Fx - ref["Fx"])
            row[name] = {"Fx": sol.Fx, "bar": sol.Fx_error, "error": err / abs(ref["Fx"]),
                         "holds": bool(err <= sol.Fx_error),
                         "goal": bool(err <= REL_GOAL * abs(ref["Fx"]))}
        rows.append(row)
        f, r = row["full"], row["rule"]
        print(f"{n:4g} {Bi:8.4g} {delta:9.3g} {row['s']:5.2f} | {f['error']:9.2e} "
              f"{f['bar'] / abs(ref['Fx']):8.1e}{' ' if f['holds'] else '!'} | {r['error']:9.2e} "
              f"{r['bar'] / abs(ref['Fx']):8.1e}{' ' if r['holds'] else '!'} "
              f"{'linear' if linear else 'full':>8}", flush=True)
    summary = {name: {"holds": sum(r[name]["holds"] for r in rows),
                      "goal": sum(r[name]["goal"] for r in rows),
                      "max_error": max((r[name]["error"] for r in rows), default=math.nan)}
               for name in ("full", "rule")}
    print(f"# {len(rows)} points: full solve bars hold at {summary['full']['holds']}, goal met "
          f"at {summary['full']['goal']} (largest error {summary['full']['max_error']:.2e}); "
          f"rule bars hold at {summary['rule']['holds']}, goal met at "
          f"{summary['rule']['goal']} (largest error {summary['rule']['max_error']:.2e})")
    write_result(__file__, {"points": args.points, "moved": args.moved,
                            "threshold": args.threshold, "summary": summary, "rows": rows})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
