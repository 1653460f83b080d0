"""Does the interior-point solve reach its grid's minimiser on a fine grid? The axial program.

Usage::

    python benchmarks/axial_symmetry.py [--points 2:2896.3:1.1737,1:1024:1.0865]
                                        [--grids 40x40,80x40,80x80,160x40,160x160]
                                        [--quadratures diagonal,quarter]

For axial motion, U = (0, 1), the flow is axisymmetric, and so is the discrete minimiser:
under the ``"quarter"`` rule the discrete J_h is convex and invariant under a rotation by
one azimuthal cell, so the average of a minimiser over those rotations is an axisymmetric
minimiser; an axisymmetric w has no azimuthal strain and gives the same J_h on every
azimuthal grid. So the w-only program (``conic.discretise`` at U = (0, 1)) on nr x ntheta
cells has the minimum of the nr x 4 one, whose tiny program Clarabel solves to 1e-11. The
``"diagonal"`` rule of ``conic.QUADRATURE`` is not mirror-symmetric, so there the argument
does not hold exactly (the numbers below agree to 3e-7 of F_z).

Per grid and quadrature rule it solves the nr x ntheta program three ways (the plain
tolerance 1e-9 without and with iterative refinement, and 1e-11 with it) and prints F_z
less the exact (A8) drag, and the excess of J_h over the nr x 4 minimiser prolonged onto the
grid (``vpswim.cylinder.nesting.excess``: positive, and the solve is not its grid's
minimiser), beside Clarabel's duality gap and status. The points (n:Bi:R) are the window
point n = 2, Bi = 2896, delta = 1.32e-4 of the error-bar sample on its R, and the axial
sheaths of the table at n = 1/2, 1 (Bi = 1024) and n = 2 (Bi = 45.25) on the table's R.
Last, per grid, the largest excess and the largest |F_z - F_z of the minimiser| / |F_z|
over the points without and with refinement: the evidence for
``conic_program.REFINE_CELLS``. The result goes to results/benchmarks/axial_symmetry.json.
"""

from __future__ import annotations

import argparse
import sys

from _output import write_result

from vpswim.cylinder import conic, nesting, window_axial
from vpswim.cylinder.conic_program import solve_program

#: (tolerance, iterative refinement) of the solves compared on each grid.
VARIANTS = ((1e-9, False), (1e-9, True), (1e-11, True))
AXIAL = (0.0, 1.0)


def axial_program(n: float, Bi: float, R: float, nr: int, ntheta: int, quadrature: str):
    """The w-only program (``conic.discretise`` at U = (0, 1)) on nr x ntheta cells."""
    return conic.discretise(n, Bi, R, {**conic._spec(nr), "ntheta": ntheta,
                                       "quadrature": quadrature}, AXIAL)


#: The points n:Bi:R (docstring).
POINTS = "2:2896.309375740099:1.1737,0.5:1024:1.0297,1:1024:1.0865,2:45.254833995939:1.6572"


def solve_point(n: float, Bi: float, R: float, grids: list[tuple[int, int]],
                quadratures: list[str]) -> list[dict]:
    """Every grid and rule at one point: F_z less (A8), the excess and the gap per variant."""
    exact = window_axial.leading_force(n, Bi, 0.0)
    print(f"n = {n:g}, Bi = {Bi:g}, R = {R:g}: exact F_z (A8) = {exact:.8g}")
    print(f"{'rule':>8} {'grid':>9} {'tol':>6} {'refine':>6} | {'Fz - exact':>11} "
          f"{'excess':>9} {'gap':>8} {'status':>12} {'it':>4} {'s':>6}")
    rows = []
    for quadrature in quadratures:
        for nr, nt in grids:
            ring = axial_program(n, Bi, R, nr, 4, quadrature)
            minimum = solve_program(ring, n, Bi, AXIAL, 1e-11, refine=True)
            fine = axial_program(n, Bi, R, nr, nt, quadrature)
            for tol, refine in VARIANTS:
                res = solve_program(fine, n, Bi, AXIAL, tol, refine=refine)
                excess = nesting.excess(fine, res.y, [(ring, minimum.y)], n, Bi, AXIAL)
                row = {"n": n, "Bi": Bi, "R": R, "exact_Fz": exact,
                       "quadrature": quadrature, "nr": nr, "ntheta": nt, "tol": tol,
                       "refine": refine, "Fz_error": float(res.F[1] - exact),
                       "Fz_error_axisymmetric": float(minimum.F[1] - exact),
                       "excess": excess, "gap": res.gap, "status": res.status,
                       "iterations": res.iterations, "seconds": res.seconds}
                rows.append(row)
                print(f"{quadrature:>8} {nr:4d}x{nt:<4d} {tol:6.0e} {refine!s:>6} | "
                      f"{row['Fz_error']:11.4f} {excess:9.2e} {res.gap:8.1e} "
                      f"{res.status:>12} {res.iterations:4d} {res.seconds:6.1f}", flush=True)
            print(f"{quadrature:>8} {nr:4d}x{4:<4d} {1e-11:6.0e} {'True':>6} | "
                  f"{float(minimum.F[1] - exact):11.4f} {'(minimum)':>9}", flush=True)
    return rows


def summary(rows: list[dict]) -> list[dict]:
    """Per rule and grid, at the plain tolerance without and with refinement: the largest
    excess and the largest |F_z - F_z of the minimiser| / |F_z| over the points."""
    out = []
    keys = dict.fromkeys((r["quadrature"], r["nr"], r["ntheta"]) for r in rows)
    print(f"\n{'rule':>8} {'grid':>9} {'cells':>6} | {'excess':>9} {'dFz/Fz':>9} | "
          f"{'refined':>9} {'dFz/Fz':>9}")
    for quadrature, nr, nt in keys:
        line = {"quadrature": quadrature, "nr": nr, "ntheta": nt, "cells": nr * nt}
        for refine in (False, True):
            sel = [r for r in rows if (r["quadrature"], r["nr"], r["ntheta"], r["refine"],
                                       r["tol"]) == (quadrature, nr, nt, refine, VARIANTS[0][0])]
            tag = "refined" if refine else "plain"
            line[f"excess_{tag}"] = max(r["excess"] for r in sel)
            line[f"dFz_{tag}"] = max(abs(r["Fz_error"] - r["Fz_error_axisymmetric"])
                                     / abs(r["exact_Fz"]) for r in sel)
        out.append(line)
        print(f"{quadrature:>8} {nr:4d}x{nt:<4d} {nr * nt:6d} | {line['excess_plain']:9.2e} "
              f"{line['dFz_plain']:9.2e} | {line['excess_refined']:9.2e} "
              f"{line['dFz_refined']:9.2e}")
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", default=POINTS, help="n:Bi:R, comma-separated")
    p.add_argument("--grids", default="40x40,80x40,80x80,160x40,160x160")
    p.add_argument("--quadratures", default="diagonal,quarter")
    args = p.parse_args(argv)
    points = [tuple(float(v) for v in pt.split(":")) for pt in args.points.split(",")]
    grids = [tuple(int(k) for k in g.split("x")) for g in args.grids.split(",")]
    rows = []
    for n, Bi, R in points:
        rows += solve_point(n, Bi, R, grids, args.quadratures.split(","))
    write_result(__file__, {"points": points, "rows": rows, "summary": summary(rows)})
    return 0


if __name__ == "__main__":
    sys.exit(main())
