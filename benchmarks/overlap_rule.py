"""Would a larger overlap angle, kept only where its own departure allows, beat the full solve?

Usage::

    python benchmarks/overlap_rule.py [--points results/benchmarks/error_bars.points.jsonl]
                                      [--s-candidate 0.3]

Below the overlap angle delta_c = ``linear_window.overlap_angle`` (s = S_OVERLAP = 0.1) the
table holds F_x = delta L(n, Bi) (App. A.2); above it, the full solve, whose F_x just above
delta_c is off by up to 1.7 % at large Bi while delta L is within 0.4 % of the certified
references (docs/validation.md, "Known limits"). A larger S_OVERLAP alone fails at Bi = 1,
where the linear response departs by 5 % at delta = 0.02. The candidate rule measured here
takes the departure from the solution: per (n, Bi) the full ``default`` solve at the
candidate angle delta_a (``--s-candidate`` in place of S_OVERLAP, capped at
``DELTA_OVERLAP`` as delta_c is) is the overlap, and delta_a replaces delta_c only where
both of its departures from the linear response, |F_x / (delta_a L) - 1| and
|F_z / F_z,2 - 1|, lie within that solve's own relative error estimates. So the linear
response is taken only where the full solve cannot tell it from its own value.

For every logged point of an ``error_bars.py`` log in delta_c <= delta < delta_a whose
reference is certified, it prints the table's full-solve F_x and the rule's value
(``linear_window.solve`` on the candidate overlap, where the rule accepts it) against the
reference: the error per F_x, the bar and whether the bar holds, and whether the 1 % goal is
met. Nothing in the solver changes; the rows go to results/benchmarks/overlap_rule.json.
"""

from __future__ import annotations

import argparse
import json
import math
from functools import cache

from _output import write_result
from error_bars import certified

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder import conic, linear_window
from vpswim.cylinder.axial import transverse_linear_response


@cache
def candidate(n: float, Bi: float, s: float) -> tuple[float, object, bool]:
    """(delta_a, the full solve there, whether the rule accepts it as the overlap)."""
    delta_a = min(s / float(window_coordinate(1.0, n, Bi)), linear_window.DELTA_OVERLAP)
    sol = conic.solve(n, Bi, delta_a)
    L = transverse_linear_response(n, Bi)
    d_x = abs(sol.Fx / (delta_a * L) - 1.0)
    d_z = abs(sol.Fz / linear_window.axial_force(n, Bi, delta_a)[0] - 1.0)
    accept = (sol.converged and d_x <= abs(sol.Fx_error / sol.Fx)
              and d_z <= abs(sol.Fz_error / sol.Fz))
    print(f"# n = {n:g}, Bi = {Bi:g}: delta_a = {delta_a:.3g}, departures {d_x:.2e} (bar "
          f"{abs(sol.Fx_error / sol.Fx):.2e}), {d_z:.2e} (bar {abs(sol.Fz_error / sol.Fz):.2e})"
          f": {'accepted' if accept else 'not accepted'}", flush=True)
    return delta_a, sol, accept


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", default="results/benchmarks/error_bars.points.jsonl")
    p.add_argument("--s-candidate", type=float, default=0.3)
    args = p.parse_args(argv)
    records = {}
    with open(args.points) as fh:
        for line in fh:
            rec = json.loads(line)
            records[rec["n"], rec["Bi"], rec["delta"]] = rec
    rows = []
    print(f"{'n':>4} {'Bi':>8} {'delta':>9} {'s':>5} | {'table err':>9} {'bar':>8} | "
          f"{'rule err':>9} {'bar':>8} {'route':>8}")
    for (n, Bi, delta), rec in sorted(records.items()):
        ref = rec.get("reference")
        if ref is None or not certified(ref) or rec["regime"] == "deep":
            continue
        if not linear_window.overlap_angle(n, Bi) <= delta:
            continue
        delta_a, overlap, accept = candidate(n, Bi, args.s_candidate)
        if delta >= delta_a:
            continue
        table = rec["default"]
        rule = (linear_window.solve(n, Bi, delta, overlap) if accept
                else conic.solve(n, Bi, delta))
        row = {"n": n, "Bi": Bi, "delta": delta, "s": float(window_coordinate(delta, n, Bi)),
               "reference_Fx": ref["Fx"], "accepted": bool(accept)}
        for name, Fx, bar in (("table", table["Fx"], table["Fx_error"]),
                              ("rule", rule.Fx, rule.Fx_error)):
            err = abs(Fx - ref["Fx"])
            row[name] = {"Fx": Fx, "bar": bar, "error": err / abs(ref["Fx"]),
                         "holds": bool(err <= bar), "goal": bool(err <= 1e-2 * abs(ref["Fx"]))}
        rows.append(row)
        t, r = row["table"], row["rule"]
        print(f"{n:4g} {Bi:8.4g} {delta:9.3g} {row['s']:5.2f} | {t['error']:9.2e} "
              f"{t['bar'] / abs(ref['Fx']):8.1e}{' ' if t['holds'] else '!'} | {r['error']:9.2e} "
              f"{r['bar'] / abs(ref['Fx']):8.1e}{' ' if r['holds'] else '!'} "
              f"{'linear' if accept else 'full':>8}", flush=True)
    summary = {name: {"holds": sum(r[name]["holds"] for r in rows),
                      "goal": sum(r[name]["goal"] for r in rows),
                      "max_error": max((r[name]["error"] for r in rows), default=math.nan)}
               for name in ("table", "rule")}
    print(f"# {len(rows)} points: table bars hold at {summary['table']['holds']}, goal met at "
          f"{summary['table']['goal']} (largest error {summary['table']['max_error']:.2e}); "
          f"rule bars hold at {summary['rule']['holds']}, goal met at "
          f"{summary['rule']['goal']} (largest error {summary['rule']['max_error']:.2e})")
    write_result(__file__, {"points": args.points, "s_candidate": args.s_candidate,
                            "summary": summary, "rows": rows})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
