"""Which azimuthal band carries the polar grid's azimuthal error? Local theta refinement.

Usage::

    python benchmarks/theta_bands.py [--n 1] [--bi 1024] [--delta 1.1781] [--nr 160]
                                     [--ntheta 80] [--band 15] [--split]
                                     [--quadrature diagonal]

``benchmarks/grid_anisotropy.py`` found that near delta = pi/2 at large Bi the azimuthal
error grows with the radial resolution, so a uniform theta grid is refined where it need
not be. This solves, on the ``default`` solution's R, radial mapping and Clarabel
tolerances, with ``nr`` radial cells:

- the uniform grid of ``ntheta`` cells on [0, pi] and the uniform grid of 2 ``ntheta``;
- for every band [a, a + band] degrees, the ``ntheta`` grid graded smoothly to twice its
  density at the band's centre (``refined``; with ``--split`` the band's cells are split in
  two instead). ``conic_discrete.build`` takes any theta nodes.

``--quadrature`` picks the rule of ``conic_discrete.CORNERS`` (default ``conic.QUADRATURE``).

It prints F_x, F_z of each, and each band's share of the uniform doubling's change,
(F_band - F_base) / (F_2ntheta - F_base). A band whose share is near 1 holds the error; the
shares of disjoint bands add up to about 1 if the error is local. The defaults are the
figure-9(a) point n = 1, Bi = 1024, delta = 3 pi / 8 (about 15 CPU-minutes). The table
goes to results/benchmarks/theta_bands.json.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from _output import write_result

from vpswim.cylinder import conic, solve_cylinder
from vpswim.cylinder.conic_discrete import CORNERS, build
from vpswim.cylinder.conic_program import solve_program


def refined(ntheta: int, band: tuple[float, float] | None) -> np.ndarray:
    """Theta nodes on [0, pi]: uniform with ``ntheta`` cells, or, for a ``band`` [a, b]
    (radians), graded smoothly to twice that density at the band's centre.

    The node density is 1 + cos^2(pi (theta - c) / (b - a)) inside the band (centre c) and 1
    outside, so the spacing changes by O(1 / ntheta) from cell to cell: a 2:1 jump in the
    spacing is itself a first-order error of the finite differences, larger than the
    refinement's gain (measured with this script's ``--split``). The number of cells grows
    in proportion to the density's integral.
    """
    if band is None:
        return np.linspace(0.0, math.pi, ntheta + 1)
    a, b = band
    t = np.linspace(0.0, math.pi, 64 * ntheta + 1)
    density = 1.0 + np.where((t > a) & (t < b), np.cos(math.pi * (t - 0.5 * (a + b)) / (b - a))
                             ** 2, 0.0)
    cumulative = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1])
                                                  * np.diff(t))])
    cells = round(ntheta * cumulative[-1] / math.pi)
    return np.interp(np.linspace(0.0, cumulative[-1], cells + 1), cumulative, t)


def split(ntheta: int, band: tuple[float, float]) -> np.ndarray:
    """Uniform theta nodes with ``ntheta`` cells, the cells whose midpoint lies in ``band``
    (radians) split in two: a 2:1 jump in the spacing at each end of the band."""
    theta = np.linspace(0.0, math.pi, ntheta + 1)
    mid = 0.5 * (theta[1:] + theta[:-1])
    return np.sort(np.concatenate([theta, mid[(mid >= band[0]) & (mid <= band[1])]]))


def solve(n: float, Bi: float, U: tuple[float, float], r: np.ndarray, theta: np.ndarray,
          tols: tuple, quadrature: str) -> tuple[float, float, float]:
    """(F_x, F_z, CPU seconds) of the conic program on the grid r x theta."""
    t0 = time.process_time()
    res = solve_program(build(r, theta, quadrature), n, Bi, U, *tols)
    return float(res.F[0]), float(res.F[1]), time.process_time() - t0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=float, default=1.0)
    p.add_argument("--bi", type=float, default=1024.0)
    p.add_argument("--delta", type=float, default=3.0 * math.pi / 8.0)
    p.add_argument("--nr", type=int, default=160)
    p.add_argument("--ntheta", type=int, default=80)
    p.add_argument("--band", type=float, default=15.0, help="band width in degrees")
    p.add_argument("--split", action="store_true",
                   help="split the band's cells in two instead of grading the density")
    p.add_argument("--quadrature", choices=sorted(CORNERS), default=conic.QUADRATURE)
    args = p.parse_args(argv)
    n, Bi, delta = args.n, args.bi, args.delta
    if not 0.0 < delta < 0.5 * math.pi:
        p.error("--delta must lie in (0, pi/2): the bands span the full grid [0, pi]")
    U = (math.sin(delta), math.cos(delta))
    default = solve_cylinder(n, Bi, delta, method="conic", resolution="default")
    R, tols = default.grid["R"], tuple(default.grid["clarabel_tol"])
    spec = {**conic.PRESETS["default"], "nr": args.nr, "ntheta": args.ntheta}
    r = conic.discretise(n, Bi, R, spec, U).r  # the default preset's radial mapping
    print(f"n = {n:g}, Bi = {Bi:g}, delta = {delta:.6g}, R = {R:.4g}, nr = {args.nr}, "
          f"quadrature {args.quadrature}", flush=True)
    rows: list[dict] = []

    def record(label: str, theta: np.ndarray) -> dict:
        Fx, Fz, cpu = solve(n, Bi, U, r, theta, tols, args.quadrature)
        row = {"grid": label, "cells": len(theta) - 1, "Fx": Fx, "Fz": Fz, "cpu_s": cpu}
        print(f"  {label:>14s} ({row['cells']:3d} cells): Fx = {Fx:.7g}  Fz = {Fz:.7g}  "
              f"({cpu:.0f} s)", flush=True)
        rows.append(row)
        return row

    base = record(f"uniform {args.ntheta}", refined(args.ntheta, None))
    fine = record(f"uniform {2 * args.ntheta}", refined(2 * args.ntheta, None))
    dFx, dFz = fine["Fx"] - base["Fx"], fine["Fz"] - base["Fz"]
    for a in np.arange(0.0, 180.0, args.band):
        band = (math.radians(a), math.radians(a + args.band))
        row = record(f"{a:g}-{a + args.band:g} deg",
                     (split if args.split else refined)(args.ntheta, band))
        row["share_Fx"] = (row["Fx"] - base["Fx"]) / dFx if dFx else math.nan
        row["share_Fz"] = (row["Fz"] - base["Fz"]) / dFz if dFz else math.nan
    print(f"\nshare of the uniform doubling's change (Fx {dFx:+.4g}, Fz {dFz:+.4g}):")
    for row in rows[2:]:
        print(f"  {row['grid']:>14s}: Fx {row['share_Fx']:+6.2f}  Fz {row['share_Fz']:+6.2f}")
    total = [sum(row[k] for row in rows[2:]) for k in ("share_Fx", "share_Fz")]
    print(f"  {'sum':>14s}: Fx {total[0]:+6.2f}  Fz {total[1]:+6.2f}")
    write_result(__file__, {"n": n, "Bi": Bi, "delta": delta, "R": R, "nr": args.nr,
                            "ntheta": args.ntheta, "band_deg": args.band,
                            "quadrature": args.quadrature, "split": args.split, "rows": rows,
                            "share_sum": total})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
