"""Does the interior-point solve reach its grid's minimiser on a fine grid? The axial program.

Usage::

    python benchmarks/axial_symmetry.py [--n 2] [--bi 2896.3] [--R 1.1737]
                                        [--grids 40x40,80x80,160x40,160x160]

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
minimiser), beside Clarabel's duality gap and status. The default point is the window
point n = 2, Bi = 2896, delta = 1.32e-4 of the error-bar sample, on its R. The result goes
to results/benchmarks/axial_symmetry.json.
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


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=float, default=2.0)
    p.add_argument("--bi", type=float, default=2896.309375740099)
    p.add_argument("--R", type=float, default=1.1737)
    p.add_argument("--grids", default="40x40,80x80,160x40,160x160")
    p.add_argument("--quadratures", default="diagonal,quarter")
    args = p.parse_args(argv)
    n, Bi, R = args.n, args.bi, args.R
    grids = [tuple(int(k) for k in g.split("x")) for g in args.grids.split(",")]
    exact = window_axial.leading_force(n, Bi, 0.0)
    print(f"n = {n:g}, Bi = {Bi:g}, R = {R:g}: exact F_z (A8) = {exact:.8g}")
    print(f"{'rule':>8} {'grid':>9} {'tol':>6} {'refine':>6} | {'Fz - exact':>11} "
          f"{'excess':>9} {'gap':>8} {'status':>12} {'it':>4} {'s':>6}")
    rows = []
    for quadrature in args.quadratures.split(","):
        for nr, nt in grids:
            ring = axial_program(n, Bi, R, nr, 4, quadrature)
            minimum = solve_program(ring, n, Bi, AXIAL, 1e-11, refine=True)
            fine = axial_program(n, Bi, R, nr, nt, quadrature)
            for tol, refine in VARIANTS:
                res = solve_program(fine, n, Bi, AXIAL, tol, refine=refine)
                excess = nesting.excess(fine, res.y, [(ring, minimum.y)], n, Bi, AXIAL)
                row = {"quadrature": quadrature, "nr": nr, "ntheta": nt, "tol": tol,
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
    write_result(__file__, {"n": n, "Bi": Bi, "R": R, "exact_Fz": exact, "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
