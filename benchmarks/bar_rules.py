"""Which error-bar rule bounds the error? Candidate rules on the default's own levels, against
the error-bar sample's references.

Usage::

    python benchmarks/bar_rules.py [--points results/benchmarks/error_bars.points.jsonl]

``benchmarks/error_bars.py`` logs, per sample point, the default preset's three levels
(40, 20, 10 cells, re-solved on the default's R) and a reference two refinements finer. This
script recomputes the value and bar of each component from those levels under each rule
below and counts, per regime and overall, the points where |F - F_ref| <= bar (both
components), over the points whose reference is certified (every level solved, inside R,
within ``conic.GAP_TOL`` and not refuted by the nested-level check) and whose default levels
are not refuted. It also prints the median bar relative to the ``no_floor`` rule: the
price of the rule. The deep window (the linear response, not Richardson) is left out.

Rules, with d1 = f_N - f_N/2, d2 = f_N/2 - f_N/4 and p the observed order:

- ``no_floor``: the rule before the slow-order floor: the order clipped to
  ``conic.ORDER_RANGE`` for the value, the bar at the clipped or the observed order,
  whichever is larger; the finest level and the spread of the levels where they are not
  monotone or their differences grow;
- ``order_cap``: ``no_floor``, but the bar is at least the error the coarser pair predicts
  for the finest level at the fastest order allowed, |d2| / (2^p_hi (2^p_hi - 1)), p_hi the
  top of ``conic.ORDER_RANGE``;
- ``current``: ``conic.richardson``, which is ``no_floor`` with the bar at least what the
  coarser pair predicts for the finest level at the slowest order admitted,
  |d2| / (2^p_lo (2^p_lo - 1)), p_lo the bottom of ``conic.ORDER_RANGE``;
- ``twice``: ``no_floor`` with the bar doubled;
- ``last_move``: ``no_floor``, with the bar at least |d1| (the correction at order 1);
- ``last_move_slow``: the larger of ``last_move`` and ``current``;
- ``growing_f_n``: ``current`` as it was before monotone levels whose last difference did
  not shrink were extrapolated (at the slowest admitted order, the bar reaching every level):
  the finest level, with the spread of the levels as its bar. On the refined seed-2023 log
  ``current`` meets the accuracy goal (column ``g``) at 46 of the 50 usable points against
  44, on the first seed-2023 log at 48 of 51 against 46, with the same bars holding.

The rules other than ``no_floor`` were written after looking at the sample of
``error_bars.py``'s default seed (2022). A sample of another seed (``error_bars.py --seed
2023 --points <file>``, then this script with ``--points <file>``) checks them on points
they were not written on.

It checks that ``current`` (or, for a log written before that change, ``growing_f_n``)
reproduces the tabulated value of every point it counts (by 1e-9 of |F|), i.e. that the
logged levels are the table's. Where the default's flow is
the axial sheath perturbed, the table's F_z is the levels' less their axial defect, with the
defect's size added to the bar (``conic.axial_defect``); where the logged F_z levels do not
give the tabulated F_z, the defect of their grids (:func:`defect_levels`) is applied so, and the
value must then match. The counts go to results/benchmarks/bar_rules.json.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable

import numpy as np
from _output import write_result
from _sample import REGIMES
from error_bars import certified, level_errors, meets_goal

from vpswim.cylinder import conic

Rule = Callable[[np.ndarray], tuple[float, float]]


def current(f: np.ndarray) -> tuple[float, float]:
    value, _, bar = conic.richardson(f)
    return value, bar


def growing_f_n(f: np.ndarray) -> tuple[float, float]:
    """``current`` before monotone levels whose last difference did not shrink were
    extrapolated: there the value was f_N and the bar the spread of the levels."""
    d1, d2 = f[0] - f[1], f[1] - f[2]
    if d1 * d2 > 0.0 and abs(d2) <= abs(d1):
        return float(f[0]), float(np.ptp(f))
    return current(f)


def no_floor(f: np.ndarray) -> tuple[float, float]:
    value, _ = growing_f_n(f)
    d1, d2 = f[0] - f[1], f[1] - f[2]
    if d1 * d2 <= 0.0 or abs(d2) <= abs(d1):
        return value, float(np.ptp(f))
    # the smaller of the clipped and the observed order
    return value, abs(d1) / (2.0 ** min(math.log2(d2 / d1), conic.ORDER_RANGE[1]) - 1.0)


def order_cap(f: np.ndarray) -> tuple[float, float]:
    value, bar = no_floor(f)
    p_hi = conic.ORDER_RANGE[1]
    return value, max(bar, abs(f[1] - f[2]) / (2.0**p_hi * (2.0**p_hi - 1.0)))


def twice(f: np.ndarray) -> tuple[float, float]:
    value, bar = no_floor(f)
    return value, 2.0 * bar


def last_move(f: np.ndarray) -> tuple[float, float]:
    value, bar = no_floor(f)
    return value, max(bar, abs(f[0] - f[1]))


def last_move_slow(f: np.ndarray) -> tuple[float, float]:
    value, bar = last_move(f)
    return value, max(bar, current(f)[1])


RULES: dict[str, Rule] = {"no_floor": no_floor, "order_cap": order_cap, "current": current,
                          "twice": twice, "last_move": last_move,
                          "last_move_slow": last_move_slow, "growing_f_n": growing_f_n}


def defect_levels(rec: dict) -> np.ndarray:
    """The axial defect of each of a record's default levels (``conic.axial_defect``): each
    level grid's error in the axial drag (on the reference's R, which is the default's); a
    rule extrapolates them as it does F_z."""
    ref = rec["reference"]
    grids = {"R": ref["R"], "tol": ref["tol"], "levels": rec["default_levels"]["levels"]}
    return np.array(level_errors(rec["n"], rec["Bi"], rec["delta"], grids))


def usable(rec: dict) -> bool:
    """A point with a certified reference and unrefuted default levels, outside the deep
    window."""
    ref, levels = rec.get("reference"), rec.get("default_levels")
    return (rec["regime"] != "deep" and ref is not None and levels is not None
            and certified(ref) and not levels["refuted"])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", default="results/benchmarks/error_bars.points.jsonl")
    args = p.parse_args(argv)
    records = {}
    with open(args.points) as fh:
        for line in fh:
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue
            records[rec["n"], rec["Bi"], rec["delta"]] = rec
    points = [rec for rec in records.values() if usable(rec)]
    rows: dict[str, dict[str, list]] = {}
    applied = 0
    for rec in points:
        ref, F = rec["reference"], rec["default"]
        levels = np.array(rec["default_levels"]["levels"])
        size = math.hypot(ref["Fx"], ref["Fz"])
        base = {}
        errors = None
        if min(abs(rule(levels[:, 3])[0] - F["Fz"])
               for rule in (current, growing_f_n)) > 1e-9 * size:
            errors = defect_levels(rec)
            applied += 1
        matches = {"current": True, "growing_f_n": True}
        for rule_name, rule in RULES.items():
            holds, goal, bars = True, True, []
            shift = 0.0 if errors is None else rule(errors)[0]
            for k, c in enumerate(("Fx", "Fz")):
                value, bar = rule(levels[:, 2 + k])
                if c == "Fz":
                    value, bar = value - shift, bar + abs(shift)
                if rule_name in matches:
                    matches[rule_name] &= abs(value - F[c]) <= 1e-9 * size
                holds &= abs(value - ref[c]) <= bar
                goal &= meets_goal(abs(value - ref[c]), ref[c], size)
                bars.append(bar)
            base.setdefault(rule_name, bars)
            ratio = [b / c for b, c in zip(bars, base["no_floor"], strict=True) if c > 0]
            for name in (rec["regime"], "all"):
                row = rows.setdefault(name, {}).setdefault(rule_name, [])
                row.append((holds, ratio, goal))
        if not any(matches.values()):
            sys.exit(f"the logged levels of {rec['n'], rec['Bi'], rec['delta']} do not give "
                     f"the tabulated value under either rule")
    print(f"{len(points)} usable points of {len(records)} logged "
          f"(certified reference, unrefuted default levels, not deep) in {args.points}; "
          f"the axial defect applied at {applied}")
    print(f"{'regime':>10} " + " ".join(f"{r:>17}" for r in RULES))
    out = {}
    for name in (*REGIMES, "all"):
        if name not in rows:
            continue
        cells, out[name] = [], {}
        for rule_name in RULES:
            got = rows[name][rule_name]
            held = sum(h for h, _, _ in got)
            met = sum(g for _, _, g in got)
            ratios = [x for _, r, _ in got for x in r]
            med = float(np.median(ratios)) if ratios else math.nan
            out[name][rule_name] = {"holds": held, "points": len(got), "bar_ratio_median": med,
                                    "goal": met}
            cells.append(f"{held:>2}/{len(got):<2} x{med:4.2f} g{met:>2}")
        print(f"{name:>10} " + " ".join(f"{c:>17}" for c in cells))
    print("cells: points whose bars hold / points, the median bar over no_floor's, and the "
          "points whose value meets the accuracy goal (g)")
    write_result(__file__, {"points": len(points), "source": args.points,
                            "axial_defect_applied": applied,
                            "rules": list(RULES), "regimes": out})
    return 0


if __name__ == "__main__":
    sys.exit(main())
