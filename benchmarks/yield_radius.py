"""How the outer yield radius, and so R, moves with a solve's last bits; what R's rule costs.

Usage::

    python benchmarks/yield_radius.py [--points n:Bi:delta,...]

For each point it solves ``conic.solve`` (``default``), then re-solves the finest grid on
the same R four ways that stand in for another machine's floating point: Clarabel's
tolerances as the solve used them, ten times looser, ten times tighter, and with
iterative refinement. On each it reads max r_y two ways:

* ``tail``: the solver's rule, :func:`vpswim.cylinder.yield_surface.dissipation_yield_radius`
  over the points of ``conic._yielded`` (``conic.PLUG_TOL``, ``GDOT_TOL``, ``TAIL_SHARE``);
* ``pointwise``: the rule R followed before (it still draws the surface, ``conic._drawn``),
  the outermost node where a quadrature point has tau >= Bi (1 - 1e-4) or gdot >= 1e-4
  max(gdot);

and prints the spread of each over the four solves as a share of R - 1 (R - 1 follows it
MARGIN-fold), and how far the four solves' F_x differ. Then the truncation error of R: the finest
grid's F on R against F on 1 + 2 (R - 1), the radial cells grown to keep their spacing,
each component relative to |F| (the accuracy target is 0.3 %). Everything goes to
results/benchmarks/yield_radius.json.
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np
from _output import write_result

from vpswim.cylinder import conic, yield_surface

#: Low Bi, moderate, plastic, near pi/2, the window and its edge, for every n.
POINTS = [
    (1.0, 2.0**-6, 0.5), (0.5, 2.0**-4, 1.2), (2.0, 0.25, 0.3),
    (1.0, 8.0, 0.785), (2.0, 16.0, 1.266), (0.5, 16.0, 0.05),
    (1.0, 1024.0, 1.1781), (0.5, 1024.0, 0.785), (2.0, 1024.0, 1.5),
    (1.0, 724.0, 6.72e-4), (0.5, 1024.0, 1e-4), (2.0, 724.0, 0.01),
]


def points(text: str) -> list[tuple[float, float, float]]:
    return [tuple(float(v) for v in p.split(":")) for p in text.split(",")]


def pointwise_radius(lv: conic._Level, n: float, Bi: float) -> float:
    """max r_y by the replaced rule: the outermost node of a point with a stress deficit
    below 1e-4 or a strain rate above 1e-4 of its maximum."""
    res = lv.res
    yielded = (res.tau >= Bi * (1.0 - 1e-4)) | (res.gammadot >= 1e-4 * res.gammadot.max())
    gd = conic._nodal(lv.disc, np.where(yielded, res.gammadot, 0.0))
    return float(np.nanmax(yield_surface.outer_yield_radius(lv.disc.r, gd, n)))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=points, default=POINTS)
    args = parser.parse_args(argv)
    rows = []
    print(f"{'n':>4} {'Bi':>9} {'delta':>9} {'R':>7} {'tail r_y (4 solves)':>30} {'spread':>7} "
          f"{'pointwise':>9} {'max dFx/Fx':>10} {'trunc Fx':>9} {'trunc Fz':>9}")
    for n, Bi, delta in args.points:
        t0 = time.perf_counter()
        sol = conic.solve(n, Bi, delta)
        R = sol.grid["R"]
        U = (1.0, 0.0) if delta == 0.5 * math.pi else (math.sin(delta), math.cos(delta))
        spec = conic._spec("default") | {"nr": sol.grid["nr"]}
        tol, gap_tol, _ = sol.grid["clarabel_tol"]
        r_y, pointwise, Fx = [], [], []
        for tols in ((tol, gap_tol, None), (10 * tol, gap_tol and 10 * gap_tol, None),
                     (tol / 10, gap_tol and gap_tol / 10, None), (tol, gap_tol, True)):
            lv = conic._run(n, Bi, U, R, spec, tols)
            r_y.append(float(np.nanmax(lv.r_y)))
            pointwise.append(pointwise_radius(lv, n, Bi))
            Fx.append(float(lv.res.F[0]))
            if len(r_y) == 1:
                F = np.array(lv.res.F)
        R2 = 1.0 + 2.0 * (R - 1.0)
        nr2 = math.ceil(spec["nr"] * math.log(R2) / math.log(R))
        F2 = np.array(conic._run(n, Bi, U, R2, spec | {"nr": nr2}, (tol, gap_tol, None)).res.F)
        dF = (F - F2) / np.hypot(*F2)
        dFx = max(abs(f / Fx[0] - 1.0) for f in Fx) if Fx[0] else 0.0
        row = {"n": n, "Bi": Bi, "delta": delta, "R": R, "nr": spec["nr"], "r_y": r_y,
               "spread": float(np.ptp(r_y)) / (R - 1.0), "pointwise_r_y": pointwise,
               "pointwise_spread": float(np.ptp(pointwise)) / (R - 1.0), "Fx": Fx, "Fx_spread": dFx,
               "truncation": dF.tolist(), "seconds": time.perf_counter() - t0}
        rows.append(row)
        radii = np.array2string(np.array(r_y), precision=3)
        print(f"{n:4g} {Bi:9.4g} {delta:9.3g} {R:7.3f} {radii:>30} {row['spread']:7.3f} "
              f"{row['pointwise_spread']:9.3f} {dFx:10.1e} {dF[0]:9.1e} {dF[1]:9.1e}", flush=True)
    worst = {"spread": max(r["spread"] for r in rows),
             "pointwise_spread": max(r["pointwise_spread"] for r in rows),
             "Fx_spread": max(r["Fx_spread"] for r in rows),
             "truncation": max(abs(v) for r in rows for v in r["truncation"])}
    print(f"# largest spread of max r_y: {worst['spread']:.3f} of R - 1 (the replaced rule: "
          f"{worst['pointwise_spread']:.3f}; F_x moved by at most "
          f"{worst['Fx_spread']:.1e}); largest truncation error {worst['truncation']:.1e} of |F|")
    write_result(__file__, {"points": rows, "worst": worst})
    return 0


if __name__ == "__main__":
    sys.exit(main())
