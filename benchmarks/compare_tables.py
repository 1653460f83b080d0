"""Compare two force tables point by point (the effect of a solver change on the table).

Usage::

    python benchmarks/compare_tables.py OLD.nc NEW.nc [--goal 3e-3]

For each n, and for the points at 0 < delta < 0.1 (the window and its neighbourhood) and
the rest, it prints the median and largest relative move of Fx (|dFx| / |F|, with
|F| = hypot(Fx, Fz) of OLD) and of Fz, the number of points that moved by more than
``--goal``, the worst point, and the summed solve seconds of both tables; the same goes to
results/benchmarks/compare_tables.json.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
import xarray as xr
from _output import write_result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--goal", type=float, default=3e-3)
    args = parser.parse_args(argv)
    old, new = xr.load_dataset(args.old), xr.load_dataset(args.new)
    if not all(np.array_equal(old[c], new[c]) for c in ("n", "Bi", "delta")):
        parser.error("the tables have different (n, Bi, delta) grids")
    scale = np.hypot(old.Fx, old.Fz)
    moves = {k: abs(new[k] - old[k]) / scale for k in ("Fx", "Fz")}
    small = (old.delta > 0) & (old.delta < 0.1)
    print(f"{'n':>4s} {'deltas':10s} {'points':>6s} {'med dFx':>8s} {'max dFx':>8s} "
          f"{'med dFz':>8s} {'max dFz':>8s} {'> goal':>6s} {'s old':>7s} {'s new':>7s}  worst")
    rows = []
    for n in old.n.values:
        for label, mask in (("0<d<0.1", small), ("others", ~small)):
            sel = {k: v.sel(n=n).where(mask) for k, v in moves.items()}
            worst = np.maximum(sel["Fx"], sel["Fz"])
            count = int(worst.notnull().sum())
            idx = np.unravel_index(int(np.nanargmax(worst.values)), worst.shape)
            at = worst.isel(Bi=idx[0], delta=idx[1])
            secs = [float(t.seconds.sel(n=n).where(mask).sum()) for t in (old, new)]
            print(f"{n:4g} {label:10s} {count:6d} {float(sel['Fx'].median()):8.1e} "
                  f"{float(sel['Fx'].max()):8.1e} {float(sel['Fz'].median()):8.1e} "
                  f"{float(sel['Fz'].max()):8.1e} {int((worst > args.goal).sum()):6d} "
                  f"{secs[0]:7.0f} {secs[1]:7.0f}  Bi = {float(at.Bi):.4g}, "
                  f"delta = {float(at.delta):.3g}")
            rows.append({"n": float(n), "deltas": label, "points": count,
                         "median_dFx": float(sel["Fx"].median()), "max_dFx": float(sel["Fx"].max()),
                         "median_dFz": float(sel["Fz"].median()), "max_dFz": float(sel["Fz"].max()),
                         "above_goal": int((worst > args.goal).sum()), "seconds_old": secs[0],
                         "seconds_new": secs[1], "worst_Bi": float(at.Bi),
                         "worst_delta": float(at.delta)})
    print(f"# solve seconds: {float(old.seconds.sum()):.0f} -> {float(new.seconds.sum()):.0f}")
    write_result(__file__, {"old": args.old, "new": args.new, "goal": args.goal, "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
