"""The perfectly plastic limit on grid sequences: f_x, f_z and the force angle outside the window.

For Bi >> 1 and Bi^(-2/(n+1)) << delta << 1 the force angle delta_f = atan(F_x/F_z) of a
cylinder sliding nearly along its axis tends to a plateau; the paper (App. A.3) says "close
to pi/3". :mod:`vpswim.cylinder.plastic_limit` computes the limit itself: the conic program
at Bi = BI_LIMIT on grids uniform in log r (or graded to the wall: ``--slope``), with the
viscous layers of the table's finite Bi gone. Per angle this prints f_x, f_z, delta_f on
each grid (and at ten times BI_LIMIT, to show that the forces per Bi no longer depend on
Bi), then their Richardson extrapolation with its error estimate. delta = pi/2 and
delta = 0 check the construction against f_x = 4 (pi + 2 sqrt 2) and f_z = 2 pi. At the
angles of the table's grid it also prints the table's -F / Bi at its four largest Bi for
each n (``--table``, default the shipped one): the finite-Bi values that should approach
the limit as Bi grows.

    python benchmarks/plastic_limit.py [--R 6] [--grids 20x40,40x80,80x160]
        [--deltas 0.003,0.01,0.03,0.1] [--slope inf] [--table results/table.nc]

The rows and the extrapolations go to results/benchmarks/plastic_limit.json.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from _output import write_result
from _sample import load_table

from vpswim.cylinder.plastic_limit import BI_LIMIT, extrapolate, limit_forces

#: Randolph & Houlsby's limit load of a rough cylinder per Bi, (3.6).
FX_ROUGH = 4.0 * (math.pi + 2.0 * math.sqrt(2.0))


def finite_bi(table, delta: float, count: int = 4) -> list[dict]:
    """-F / Bi of ``table`` at ``delta`` (if on its grid) for its ``count`` largest Bi."""
    on = np.isclose(table["delta"].values, delta, rtol=1e-12, atol=0.0)
    if not on.any():
        return []
    at = table.isel(delta=int(np.argmax(on)))
    return [{"n": float(n), "Bi": float(Bi),
             "f_x": -float(at["Fx"].sel(n=n, Bi=Bi)) / float(Bi),
             "f_z": -float(at["Fz"].sel(n=n, Bi=Bi)) / float(Bi)}
            for n in at["n"].values for Bi in at["Bi"].values[-count:]]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--R", type=float, default=6.0)
    p.add_argument("--grids", default="20x40,40x80,80x160", help="coarsest first, refined by 2")
    p.add_argument("--deltas", default="0.003,0.01,0.03,0.1")
    p.add_argument("--slope", type=float, default=math.inf,
                   help="wall slope d(log r)/ds of the radial mapping (default: uniform in log r)")
    p.add_argument("--table", default=None, help="a force table (default: the shipped one)")
    args = p.parse_args()
    table = load_table(args.table)
    grids = [tuple(int(k) for k in g.split("x")) for g in args.grids.split(",")]
    deltas = [0.0, *(float(d) for d in args.deltas.split(",")), 0.5 * math.pi]
    rows, summary = [], []
    print(f"{'nr x nt':>9} {'Bi':>7} {'delta':>7} {'f_x':>9} {'f_z':>9} {'delta_f':>8} "
          f"{'tau(R)':>7} {'cpu s':>6}")
    for delta in deltas:
        levels = []
        for k, (nr, nt) in enumerate(grids):
            for Bi in (BI_LIMIT, 10.0 * BI_LIMIT) if k < 2 else (BI_LIMIT,):
                t0 = time.process_time()
                fx, fz, tau_R = limit_forces(delta, nr, nt, args.R, Bi, slope=args.slope)
                rows.append({"delta": delta, "nr": nr, "ntheta": nt, "Bi": Bi, "f_x": fx,
                             "f_z": fz, "tau_outer": tau_R, "cpu": time.process_time() - t0})
                print(f"{nr:>4}x{nt:<4} {Bi:7.0e} {delta:7.4f} {fx:9.4f} {fz:9.4f} "
                      f"{math.atan2(fx, fz):8.4f} {tau_R:7.3f} {rows[-1]['cpu']:6.1f}",
                      flush=True)
                if Bi == BI_LIMIT:
                    levels.append((fx, fz))
        out = extrapolate(np.array(levels[::-1]))
        summary.append({"delta": delta, **out, "table": finite_bi(table, delta)})
        print(f"  delta = {delta:.4f}: " + ", ".join(f"{k} = {v:.4f} ± {e:.4f}"
                                                   for k, (v, e) in out.items()), flush=True)
        for row in summary[-1]["table"]:
            print(f"    table n = {row['n']:g}, Bi = {row['Bi']:.0f}: f_x = {row['f_x']:.4f}, "
                  f"f_z = {row['f_z']:.4f}")
    print(f"checks: f_x(pi/2) = 4 (pi + 2 sqrt 2) = {FX_ROUGH:.4f}; f_z(0) = 2 pi = "
          f"{2 * math.pi:.4f}; the paper's plateau pi/3 = {math.pi / 3:.4f}")
    write_result(__file__, {"R": args.R, "grids": args.grids, "slope": args.slope, "rows": rows,
                            "extrapolated": summary})


if __name__ == "__main__":
    main()
