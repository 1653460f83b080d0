"""Is the table's F_z right in the reorientation window? Against F_z to second order in delta.

Usage::

    python benchmarks/window_fz.py [--table results/table.nc] [--s-max 0.3]
                                   [--points results/benchmarks/error_bars.points.jsonl]

Deep in the window F_z = F_z0(cos delta) + L ((n - 1) - n a) sin^2(delta) / 2 + O(delta^4)
(:mod:`vpswim.cylinder.window_axial`: homogeneity of (A6) and the linear response L of
App. A.2). The delta^2 term is about -F_x delta, a tiny share of |F_z|, and it is what a
window solve's F_z must carry. For the table points described below
(s = alpha_n Bi^(2/(n+1)) delta, (2.10)) this prints the tabulated F_z and its bar, the
second-order value, the actual difference and the effectivity (difference / bar), and the
same for F_z0 alone (the first-order value). The expansion is in U_x against the
transverse speed where the response stops being linear: the window's scale at large Bi
(s = 1), the axial speed at small Bi (delta = 1), where the linear response also fails far
out, where the axial shear has decayed (measured: at n = 2, Bi = 0.044, delta = 0.089 the
table is 11 % of the term from it). So the points are those with delta <=
``linear_window.DELTA_OVERLAP`` and e = max(s, delta) <= ``--s-max``; the reference's own
error is taken as e^2 |term|, and the bar holds where |difference| <= bar + e^2 |term|.
Points with |difference| below e^2 |term| cannot judge the bar and are counted apart (not
decisive). Below the row's overlap angle (``linear_window``: delta_c, or the candidate
angle where the row's overlap is the candidate) the table holds the second-order value
itself, to rounding: those points are counted apart (``carried``), with the largest
difference there, which is the Ritz error of the delta^2 term or less. With ``--points`` (a
log of ``benchmarks/error_bars.py``) it also prints each logged reference F_z there against
the second-order value. The counts per n go to
results/benchmarks/window_fz.json.
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
from _output import write_result
from _sample import load_table

from vpswim.asymptotics.cylinder import window_coordinate
from vpswim.cylinder.linear_window import DELTA_OVERLAP
from vpswim.cylinder.window_axial import axial_force


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--table", default=None, help="the table (default: the shipped one)")
    p.add_argument("--s-max", type=float, default=0.3)
    p.add_argument("--points", default="")
    args = p.parse_args(argv)
    if not 0.0 < args.s_max <= 1.0:
        p.error(f"--s-max must lie in (0, 1]: the expansion is in s; got {args.s_max}")
    ds = load_table(args.table)
    print(f"{'n':>4} {'Bi':>8} {'delta':>9} {'s':>6} | {'Fz':>14} {'bar':>8} {'term':>9} "
          f"{'diff':>9} {'eff':>6} | {'diff F_z0':>9} {'eff':>6}")
    rows: list[dict] = []
    for n in ds["n"].values:
        for Bi in ds["Bi"].values:
            for delta in ds["delta"].values:
                s = float(window_coordinate(delta, n, Bi))
                e = _order(s, float(delta), args.s_max)
                if e is None:
                    continue
                at = {"n": n, "Bi": Bi, "delta": delta}
                Fz, bar = (float(ds[k].sel(at)) for k in ("Fz", "Fz_error"))
                ref, term = axial_force(float(n), float(Bi), float(delta))
                row = {"n": float(n), "Bi": float(Bi), "delta": float(delta), "s": s,
                       "Fz": Fz, "bar": bar, "term": term, "diff": Fz - ref,
                       "diff_first": Fz - (ref - term), "ref_error": e**2 * abs(term),
                       "carried": bool(abs(Fz - ref) <= 1e-12 * abs(ref))}
                rows.append(row)
                print(f"{n:4g} {Bi:8.4g} {delta:9.3g} {s:6.3f} | {Fz:14.8g} {bar:8.2e} "
                      f"{term:9.2e} {row['diff']:+9.2e} {_eff(row['diff'], bar):6.2f} | "
                      f"{row['diff_first']:+9.2e} {_eff(row['diff_first'], bar):6.2f}")
    summary = {}
    print(f"\n{'n':>4} {'points':>6} {'decisive':>8} {'bars hold':>9} {'eff median':>10} "
          f"{'eff max':>8} {'F_z0 alone: hold':>16} {'carried':>7} {'max |diff|':>10}")
    for n in ds["n"].values:
        carried = [r for r in rows if r["n"] == float(n) and r["carried"]]
        mine = [r for r in rows if r["n"] == float(n) and not r["carried"]]
        worst = max((abs(r["diff"]) for r in carried), default=0.0)
        decisive = [r for r in mine if abs(r["diff"]) > r["ref_error"]]
        eff = [_eff(r["diff"], r["bar"]) for r in decisive]
        hold = sum(abs(r["diff"]) <= r["bar"] + r["ref_error"] for r in mine)
        first = sum(abs(r["diff_first"]) <= r["bar"] for r in mine)
        summary[f"{n:g}"] = {"points": len(mine), "decisive": len(decisive), "holds": hold,
                             "holds_first_order": first, "carried": len(carried),
                             "carried_max_diff": worst,
                             "effectivity_median": float(np.median(eff)) if eff else None,
                             "effectivity_max": max(eff) if eff else None}
        print(f"{n:4g} {len(mine):6d} {len(decisive):8d} {hold:5d}/{len(mine):<3d} "
              + (f"{np.median(eff):10.2f} {max(eff):8.2f}" if eff else f"{'-':>10} {'-':>8}")
              + f" {first:10d}/{len(mine):<5d} {len(carried):7d} {worst:10.2e}")
    print("bars hold: |diff| <= bar + e^2 |term|; decisive: |diff| > e^2 |term|, "
          "e = max(s, delta)")
    logged = _logged(args.points, args.s_max) if args.points else []
    write_result(__file__, {"table": args.table, "s_max": args.s_max, "rows": rows,
                            "summary": summary, "references": logged})
    return 0


def _eff(diff: float, bar: float) -> float:
    return abs(diff) / bar if bar > 0 else math.inf


def _order(s: float, delta: float, s_max: float) -> float | None:
    """e = max(s, delta) where the expansion is used (0 < delta <= DELTA_OVERLAP and
    e <= s_max), else None."""
    e = max(s, delta)
    return e if 0.0 < delta <= DELTA_OVERLAP and e <= s_max else None


def _logged(path: str, s_max: float) -> list[dict]:
    """The logged references of ``benchmarks/error_bars.py`` with max(s, delta) <= s_max
    against the second-order F_z."""
    out = []
    print(f"\nreferences of {path} with max(s, delta) <= {s_max:g}:")
    with open(path, encoding="utf-8") as fh:
        for text in fh:
            rec = json.loads(text)
            n, Bi, delta = rec["n"], rec["Bi"], rec["delta"]
            s = float(window_coordinate(delta, n, Bi))
            if rec["reference"] is None or _order(s, delta, s_max) is None:
                continue
            ref, term = axial_force(n, Bi, delta)
            cells = rec["reference"]["levels"][0][1]
            diff = rec["reference"]["Fz"] - ref
            out.append({"n": n, "Bi": Bi, "delta": delta, "s": s, "cells": cells,
                        "diff": diff, "term": term})
            print(f"  n = {n:g}, Bi = {Bi:.4g}, delta = {delta:.3g}, s = {s:.3f}: "
                  f"{cells}-cell reference F_z - second order = {diff:+.3e} (term {term:.3e})")
    return out


if __name__ == "__main__":
    raise SystemExit(main())
