"""Where does the polar grid's error live? Radial against azimuthal refinement at one point.

Usage::

    python benchmarks/grid_anisotropy.py [--n 1] [--bi 1024] [--delta 1.1781]
                                         [--nr 40,80,160] [--ntheta 40,80,160,320] [--alg2]

The ``default`` preset refines radial and azimuthal cells together (40, 20, 10 of each), so
its Richardson levels cannot tell a radial error from an azimuthal one. This solves every
plain grid ``nr`` x ``ntheta`` of the two lists on the default solution's R and radial
mapping, with its Clarabel tolerances, and prints F_z and F_x as matrices (rows nr, columns
ntheta). Per row it extrapolates in the azimuthal cells alone (``conic.richardson`` over the
row's three finest columns: the row's azimuthal limit and its estimate), then the column of
those limits in nr; beside them the ``default`` value and its bar, and with ``--alg2`` the
ALG2 ``default`` solve (its energy gap certifies it; it reports no bar). The defaults are
the figure-9(a) point n = 1, Bi = 1024, delta = 3 pi / 8, where the ``default`` preset's
F_z was found 1.5 % from ALG2 (about 2 CPU-minutes for the plain grids, 6 with ALG2).
Below the overlap angle delta_c the ``default`` value is the linear response (App. A.2),
which solves no grid: the plain grids are then solved on the R and tolerances of a plain
40 x 40 solve (``error_bars.reference_grid``), and each F_x is
also printed as F_x / (delta L) - 1, its relative departure from the linear response.
The matrices go to results/benchmarks/grid_anisotropy.json.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from _output import write_result
from _sample import floats
from error_bars import reference_grid

from vpswim.cylinder import conic, solve_cylinder


def plain(n: float, Bi: float, delta: float, R: float, tols: list, nr: int,
          ntheta: int) -> tuple[float, float, float]:
    """(Fx, Fz, CPU seconds) of one plain grid on radius R (the default preset's mapping)."""
    U = (1.0, 0.0) if delta == 0.5 * math.pi else (math.sin(delta), math.cos(delta))
    spec = {**conic.PRESETS["default"], "nr": nr, "ntheta": ntheta}
    t0 = time.process_time()
    level = conic._run(n, Bi, U, R, spec, tuple(tols))
    return float(level.res.F[0]), float(level.res.F[1]), time.process_time() - t0


def limits(matrix: np.ndarray) -> list[tuple[float, float]]:
    """Per row, (value, estimate) of the Richardson extrapolation over its three last
    entries (NaN where the row has fewer than three)."""
    if matrix.shape[1] < 3:
        return [(math.nan, math.nan)] * matrix.shape[0]
    out = []
    for row in matrix:
        value, _, error = conic.richardson(row[::-1][:3])
        out.append((value, error))
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=float, default=1.0)
    p.add_argument("--bi", type=float, default=1024.0)
    p.add_argument("--delta", type=float, default=3.0 * math.pi / 8.0)
    p.add_argument("--nr", type=floats, default=[40, 80, 160])
    p.add_argument("--ntheta", type=floats, default=[40, 80, 160, 320])
    p.add_argument("--alg2", action="store_true", help="also solve ALG2 default")
    args = p.parse_args(argv)
    n, Bi, delta = args.n, args.bi, args.delta
    nrs, nths = [int(k) for k in args.nr], [int(k) for k in args.ntheta]
    default = solve_cylinder(n, Bi, delta, method="conic", resolution="default")
    linear = bool(default.grid.get("linear_response"))
    mapping = reference_grid(n, Bi, delta, default)
    R, tols = mapping["R"], mapping["clarabel_tol"]
    print(f"n = {n:g}, Bi = {Bi:g}, delta = {delta:.6g}: default Fx = {default.Fx:.6g} "
          f"+- {default.Fx_error:.3g}, Fz = {default.Fz:.6g} +- {default.Fz_error:.3g} "
          f"on R = {R:.4g}", flush=True)
    F = np.full((2, len(nrs), len(nths)), math.nan)
    cpu = np.zeros((len(nrs), len(nths)))
    for i, nr in enumerate(nrs):
        for j, nt in enumerate(nths):
            F[0, i, j], F[1, i, j], cpu[i, j] = plain(n, Bi, delta, R, tols, nr, nt)
            departure = (f"  (Fx / (delta L) - 1 = {F[0, i, j] / default.Fx - 1.0:+.2e})"
                         if linear else "")
            print(f"  {nr:4d} x {nt:4d}: Fx = {F[0, i, j]:.7g}  Fz = {F[1, i, j]:.7g}  "
                  f"({cpu[i, j]:.1f} s){departure}", flush=True)
    result: dict = {"n": n, "Bi": Bi, "delta": delta, "R": R, "nr": nrs, "ntheta": nths,
                    "linear_response": linear,
                    "cpu_s": cpu.tolist(),
                    "default": {"Fx": default.Fx, "Fz": default.Fz,
                                "Fx_error": default.Fx_error, "Fz_error": default.Fz_error}}
    for c, name in enumerate(("Fx", "Fz")):
        print(f"\n{name}: rows nr, columns ntheta = {nths}; last: azimuthal limit +- estimate")
        lim = limits(F[c])
        for i, nr in enumerate(nrs):
            row = "  ".join(f"{v:11.6g}" for v in F[c, i])
            print(f"  nr = {nr:4d}: {row}  | {lim[i][0]:11.6g} +- {lim[i][1]:.3g}")
        column = np.array([v for v, _ in lim])
        radial = conic.richardson(column[::-1][:3]) if len(column) >= 3 else (math.nan,) * 3
        print(f"  azimuthal limits extrapolated in nr: {radial[0]:.6g} +- {radial[2]:.3g}")
        result[name] = {"matrix": F[c].tolist(), "azimuthal_limits": lim,
                        "radial_extrapolation": [radial[0], radial[2]]}
    if args.alg2:
        t0 = time.process_time()
        ref = solve_cylinder(n, Bi, delta, method="alg2", resolution="default")
        print(f"\nALG2 default: Fx = {ref.Fx:.6g}, Fz = {ref.Fz:.6g}, energy gap "
              f"{ref.energy_gap:.1e}, converged {ref.converged} "
              f"({time.process_time() - t0:.0f} s)")
        result["alg2"] = {"Fx": ref.Fx, "Fz": ref.Fz, "energy_gap": ref.energy_gap,
                          "converged": bool(ref.converged)}
    write_result(__file__, result)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
