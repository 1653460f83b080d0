"""Where does F_z carry the axial defect, and does it help? The sheath rule on the sample.

Usage::

    python benchmarks/axial_defect.py [--points results/benchmarks/error_bars_seed2023.points.jsonl]
                                      [--jobs 2]

A level's error in F_z has a part known exactly: its grid's error in the axial drag, the
w-only program at U = (0, cos delta) less (A8) (:func:`vpswim.cylinder.window_axial.grid_error`).
Where the flow is the axial sheath perturbed it is most of the error, and the default solve
takes the Richardson extrapolation of it (the axial defect,
:func:`vpswim.cylinder.conic.axial_defect`) out of F_z and adds its size to the bar. The
rule (:func:`vpswim.cylinder.conic.axial_sheath`) is that the finest level's
sigma = |F_x U_x| / D is below SIGMA_TIGHT and its outer yield radius r_y has
r_y - 1 <= SHEATH (r_p - 1), r_p the exact axial one (A8).

For every point of a log of ``benchmarks/error_bars.py`` that the full solve serves (delta_c
<= delta < pi/2, ``linear_window.overlap_angle``) this solves the default preset's full
program (``conic._full``: up to the candidate overlap angle the preset may hold the linear
response instead) and prints sigma, the sheath ratio (r_y - 1) / (r_p - 1), the defect, and
F_z without and with it against the logged reference (160^2 and its halvings, on the
default's R), each difference with its bar; and the same against the reference less its own
levels' axial defect (the reference's own error estimate is printed beside). The summary
gives the largest ratio among the points where the defect is applied, the smallest among the
others with sigma < SIGMA_TIGHT, how often the defect brought F_z closer to each reference,
and the bars' hold counts, in results/benchmarks/axial_defect.json.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing

import numpy as np
from _output import write_result
from error_bars import level_errors

from vpswim.cylinder import axial, conic
from vpswim.cylinder.linear_window import overlap_angle


def reference_defect(n: float, Bi: float, delta: float, ref: dict) -> float:
    """The logged reference's own axial defect: its levels' grid errors, extrapolated."""
    return conic.richardson(np.array(level_errors(n, Bi, delta, ref)))[0]


def point(rec: dict) -> dict:
    """The default solve at a logged point, its sheath ratio, and both references."""
    n, Bi, delta, ref = rec["n"], rec["Bi"], rec["delta"], rec["reference"]
    sol = conic._full(n, Bi, delta, "default", None, None, None)
    g = sol.grid
    U = (math.sin(delta), math.cos(delta))
    spec = {**conic._spec("default"), "nr": g["nr"], "ntheta": g["ntheta"]}
    fine = conic._run(n, Bi, U, g["R"], spec, tuple(g["clarabel_tol"]))
    r_p = axial.plug_radius(n, Bi)
    defect = g["Fz_axial_defect"]
    return {"regime": rec["regime"], "n": n, "Bi": Bi, "delta": delta, "s": rec["s"],
            "ratio": (float(np.nanmax(fine.r_y)) - 1.0) / (r_p - 1.0),
            "sigma": abs(fine.res.F[0] * U[0]) / fine.D,
            "sheath": conic.axial_sheath(fine, n, Bi, U), "defect": defect,
            "Fz": sol.Fz, "bar": sol.Fz_error,
            "Fz_raw": sol.Fz + defect, "bar_raw": sol.Fz_error - abs(defect),
            "ref": ref["Fz"], "ref_est": ref["Fz_est"],
            "ref_corrected": ref["Fz"] - reference_defect(n, Bi, delta, ref)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", default="results/benchmarks/error_bars_seed2023.points.jsonl")
    p.add_argument("--jobs", type=int, default=2)
    args = p.parse_args(argv)
    with open(args.points) as fh:
        recs = [json.loads(line) for line in fh if line.strip()]
    recs = [r for r in recs if r.get("reference") and r["regime"] != "deep"
            and overlap_angle(r["n"], r["Bi"]) <= r["delta"] < 0.5 * math.pi]
    with multiprocessing.Pool(max(1, args.jobs)) as pool:
        rows = pool.map(point, recs)
    print(f"{'regime':>9} {'n':>4} {'Bi':>8} {'delta':>9} {'s':>8} {'sigma':>8} {'ratio':>7} "
          f"{'defect':>9} | "
          f"{'raw-ref':>9} {'bar':>8} | {'F_z-ref':>9} {'bar':>8} | {'raw-ref*':>9} "
          f"{'F_z-ref*':>9} {'ref est':>8}")
    for r in sorted(rows, key=lambda r: r["ratio"]):
        print(f"{r['regime']:>9} {r['n']:4g} {r['Bi']:8.4g} {r['delta']:9.3g} {r['s']:8.3g} "
              f"{r['sigma']:8.2e} {r['ratio']:7.3g} {r['defect']:+9.2e} | "
              f"{r['Fz_raw'] - r['ref']:+9.2e} "
              f"{r['bar_raw']:8.2e} | {r['Fz'] - r['ref']:+9.2e} {r['bar']:8.2e} | "
              f"{r['Fz_raw'] - r['ref_corrected']:+9.2e} {r['Fz'] - r['ref_corrected']:+9.2e} "
              f"{r['ref_est']:8.2e}")
    on = [r for r in rows if r["sheath"]]
    off = [r for r in rows if not r["sheath"] and r["sigma"] < conic.SIGMA_TIGHT]

    def closer(key: str) -> int:
        return sum(abs(r["Fz"] - r[key]) <= abs(r["Fz_raw"] - r[key]) for r in on)

    summary = {
        "points": len(rows), "sheath": len(on),
        "largest_ratio_sheath": max((r["ratio"] for r in on), default=None),
        "smallest_ratio_other": min((r["ratio"] for r in off), default=None),
        "closer_to_reference": closer("ref"), "closer_to_corrected_reference":
            closer("ref_corrected"),
        "holds_raw": sum(abs(r["Fz_raw"] - r["ref"]) <= r["bar_raw"] for r in on),
        "holds": sum(abs(r["Fz"] - r["ref"]) <= r["bar"] for r in on),
        "holds_corrected_reference": sum(abs(r["Fz"] - r["ref_corrected"]) <= r["bar"]
                                         for r in on),
        "sheath_rule": conic.SHEATH,
    }
    print(f"sheath (defect applied) at {len(on)} of {len(rows)} points: ratio at most "
          f"{summary['largest_ratio_sheath']:.3g} there, at least "
          f"{summary['smallest_ratio_other']:.3g} at the others with sigma < SIGMA_TIGHT "
          f"(SHEATH = {conic.SHEATH:g})")
    print(f"F_z closer with the defect: {summary['closer_to_reference']}/{len(on)} against "
          f"the reference, {summary['closer_to_corrected_reference']}/{len(on)} against the "
          f"corrected one; bars hold {summary['holds_raw']}/{len(on)} without the defect, "
          f"{summary['holds']}/{len(on)} with it ({summary['holds_corrected_reference']}/"
          f"{len(on)} against the corrected reference)")
    write_result(__file__, {"points_file": args.points, "summary": summary, "rows": rows})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
