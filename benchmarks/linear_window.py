"""The deep window's linear response and its error bar (vpswim.cylinder.linear_window).

For each (n, Bi) it solves the full problem (conic, the given preset) at delta_c, 2 delta_c
and 4 delta_c (delta_c = linear_window.overlap_angle), where the O(delta^2) departure from
Fx = delta L(n, Bi) is resolved, and prints:

* the departures d(k) = Fx / (delta L) - 1 and the observed order of their growth,
  log2((d4 - d2) / (d2 - d1)) (2 where the correction is quadratic, as the error bar
  assumes; differences cancel the full solve's own systematic error);
* the correction M delta^2 fitted from those differences, and at the table's first angle
  below delta_c (delta_c / 2.26, the window grid's ratio) the effectivity
  |M delta^2| / (relative error bar) of the preset's value there: at most 1 where the bar
  holds. The bar is built from the row's overlap solve alone (at delta_c, or at the
  candidate angle 3 delta_c where ``linear_window.accepts`` it: column ``overlap``), so
  the fit is an independent check of it; where the row's overlap is the candidate, the
  same at 2 delta_c, where the preset's value is the linear response too (``eff2``);
* the same for F_z against its second-order value (``linear_window.axial_force``), fitted
  as a delta^2 departure like the bar (where the expansion holds it is delta^4, and the
  fit then overstates it).

Writes results/benchmarks/linear_window.json (benchmarks/_output.py).
``python benchmarks/linear_window.py [--resolution default] [--quick]``.
"""

from __future__ import annotations

import argparse
import math
import time

from _output import write_result

from vpswim.cylinder import conic, linear_window
from vpswim.cylinder.axial import transverse_linear_response

GRID_RATIO = 2.26  # the default window grid's ratio of neighbouring angles (config.yaml)


def measure(n: float, Bi: float, resolution: str) -> dict:
    """Departures at delta_c, 2 delta_c, 4 delta_c and the bar's effectivity below delta_c."""
    t0 = time.perf_counter()
    L = transverse_linear_response(n, Bi)
    d_c = linear_window.overlap_angle(n, Bi)
    sols = [conic._full(n, Bi, k * d_c, resolution, None, None, None) for k in (1.0, 2.0, 4.0)]
    delta = d_c / GRID_RATIO
    below = conic.solve(n, Bi, delta, resolution=resolution)
    between = conic.solve(n, Bi, 2.0 * d_c, resolution=resolution)
    x = _scaling([s.Fx / (s.delta * L) - 1.0 for s in sols], delta / d_c,
                 below.Fx_error / abs(below.Fx))
    band = (x["fitted_correction"] * (2.0 * GRID_RATIO) ** 2
            / (between.Fx_error / abs(between.Fx))
            if between.grid.get("linear_response") else math.nan)
    z = _scaling([s.Fz / linear_window.axial_force(n, Bi, s.delta)[0] - 1.0 for s in sols],
                 delta / d_c, below.Fz_error / abs(below.Fz))
    return {"n": n, "Bi": Bi, "delta_c": d_c, "overlap": below.grid["delta_overlap"] / d_c,
            "band_effectivity": band, **x, **{f"z_{k}": v for k, v in z.items()},
            "full_Fx_error": sols[0].Fx_error, "full_Fz_error": sols[0].Fz_error,
            "converged": all(s.converged for s in sols), "seconds": time.perf_counter() - t0}


def _scaling(dep: list[float], ratio: float, bar: float) -> dict:
    """Departures d(k) at k delta_c (k = 1, 2, 4), their observed order of growth, and the
    fitted correction M delta^2 at delta = ratio delta_c against the relative ``bar``:
    d(delta) = c + M delta^2, so d(2 d_c) - d(d_c) = 3 M d_c^2."""
    d21, d42 = dep[1] - dep[0], dep[2] - dep[1]
    order = math.log2(d42 / d21) if d21 * d42 > 0 else math.nan
    fitted = abs(d21) / 3.0 * ratio**2
    return {"departures": dep, "order": order, "fitted_correction": fitted, "bar": bar,
            "effectivity": fitted / bar}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", default="default")
    parser.add_argument("--quick", action="store_true", help="Bi = 16 only")
    args = parser.parse_args()
    Bis = (16.0,) if args.quick else (1.0, 16.0, 256.0, 4096.0)
    rows = []
    print(f"{'':23}  Fx: departure from delta L{'':31}|  Fz: from second order")
    print(f"{'n':>4} {'Bi':>6} {'delta_c':>9} {'d(1)':>9} {'d(2)':>9} {'d(4)':>9} "
          f"{'order':>6} {'|M d^2|':>9} {'bar':>9} {'eff':>6} | {'d(1)':>9} {'order':>6} "
          f"{'|M d^2|':>9} {'bar':>9} {'eff':>6} {'overlap':>7} {'eff2':>6} {'s':>5}")
    for n in (0.5, 1.0, 2.0):
        for Bi in Bis:
            r = measure(n, Bi, args.resolution)
            rows.append(r)
            d = r["departures"]
            print(f"{n:4g} {Bi:6g} {r['delta_c']:9.3e} {d[0]:+9.2e} {d[1]:+9.2e} {d[2]:+9.2e} "
                  f"{r['order']:6.2f} {r['fitted_correction']:9.2e} {r['bar']:9.2e} "
                  f"{r['effectivity']:6.3f} | {r['z_departures'][0]:+9.2e} {r['z_order']:6.2f} "
                  f"{r['z_fitted_correction']:9.2e} {r['z_bar']:9.2e} "
                  f"{r['z_effectivity']:6.3f} {r['overlap']:7.2f} {r['band_effectivity']:6.3f} "
                  f"{r['seconds']:5.0f}", flush=True)
    for key, name in (("effectivity", "Fx"), ("z_effectivity", "Fz"),
                      ("band_effectivity", "Fx at 2 delta_c")):
        eff = [r[key] for r in rows if math.isfinite(r[key])]
        print(f"{name} bar holds (effectivity <= 1) at {sum(e <= 1.0 for e in eff)} of "
              f"{len(eff)} rows; max effectivity {max(eff, default=math.nan):.3f}")
    write_result(__file__, {"resolution": args.resolution, "rows": rows})


if __name__ == "__main__":
    main()
