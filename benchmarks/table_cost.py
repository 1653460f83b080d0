"""What the default force table costs: solve a random sample of its points.

Draws a stratified random sample of the (n, Bi, delta) points of a workflow config
(default ``config.yaml``), solves each with the config's method and resolution
(through the workflow's own ``solve_point``, retry included), and prints per-point
seconds, the certified fraction, the solver's error estimates, and the projected
wall time of the whole table on ``--cores`` cores. With ``--cached`` it solves nothing
and summarises instead the points a (partial) workflow run has cached in
``results/points/<method>-<resolution>/`` (their recorded solve times and errors), per n,
per regime (``_sample.regime``) and per route of the solver (:func:`routes`). The
summary goes to results/benchmarks/table_cost.json.

    python benchmarks/table_cost.py --sample 40 [--config config.yaml] [--seed 0]
    python benchmarks/table_cost.py --cached [--config config.yaml]
"""

from __future__ import annotations

import argparse
import json
import random
import resource
import time

import numpy as np
import yaml
from _output import write_result
from _sample import REGIMES, regime

from vpswim.io import read_netcdf
from vpswim.workflow.config import check_config
from vpswim.workflow.grids import point_path, points
from vpswim.workflow.solve import solve_point


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--sample", type=int, default=40)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--cores", type=int, default=2)
    p.add_argument("--cached", action="store_true",
                   help="summarise the cached points of a workflow run instead of solving")
    args = p.parse_args()
    with open(args.config) as fh:
        config = check_config(yaml.safe_load(fh))
    pts = points(config)
    if args.cached:
        write_result(__file__, {"cached": True, **summarise_cache(config, args.config, pts,
                                                                  args.cores)})
        return
    rng = random.Random(args.seed)
    # stratify by n so each index is represented equally
    by_n: dict[float, list] = {}
    for pt in pts:
        by_n.setdefault(pt[0], []).append(pt)
    per_n = max(1, args.sample // len(by_n))
    sample = [pt for group in by_n.values() for pt in rng.sample(group, min(per_n, len(group)))]
    print(f"# {args.config}: {len(pts)} points, method {config['method']}, "
          f"resolution {config['resolution']}; sample of {len(sample)}")
    print(f"{'n':>4} {'Bi':>10} {'delta':>10} {'sec':>7} {'conv':>4} {'gap':>8} "
          f"{'err/|F|':>8}  reason")
    secs, conv, errs = [], [], []
    for n, Bi, delta in sample:
        t0 = time.perf_counter()
        sol = solve_point(n, Bi, delta, method=config["method"], resolution=config["resolution"])
        dt = time.perf_counter() - t0
        err = float(np.hypot(sol.Fx_error, sol.Fz_error) / np.hypot(sol.Fx, sol.Fz))
        secs.append(dt)
        conv.append(sol.converged)
        errs.append(err)
        print(f"{n:4g} {Bi:10.4g} {delta:10.3g} {dt:7.2f} {int(sol.converged):4d} "
              f"{sol.energy_gap:8.1e} {err:8.1e}  {sol.reason[:60]}", flush=True)
    total = summary(secs, conv, errs, len(pts), args.cores)
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak RSS {rss:.0f} MB")
    write_result(__file__, {"cached": False, "sample": len(sample), "seed": args.seed,
                            "peak_MB": rss, **total})


def summarise_cache(config: dict, name: str, pts: list, cores: int) -> dict:
    """Per-n, per-regime and per-route statistics of the points cached by the workflow's
    solve rule: where the table's time goes, and which of the solver's routes costs it."""
    method, resolution = config["method"], config["resolution"]
    recs = []
    for n, Bi, delta in pts:
        try:
            rec = read_netcdf(point_path(n, Bi, delta, method, resolution))
        except ValueError:  # not solved yet
            continue
        F = np.hypot(float(rec["Fx"].item()), float(rec["Fz"].item()))
        grid = json.loads(rec.attrs.get("grid", "{}"))
        recs.append({"n": n, "regime": regime(n, Bi, delta) or "delta = 0",
                     "routes": routes(grid), "seconds": float(rec["seconds"].item()),
                     "converged": int(rec["converged"].item()) == 1,
                     "error": float(np.hypot(rec["Fx_error"].item(),
                                             rec["Fz_error"].item())) / F})
    print(f"# {name}: {len(pts)} points, method {method}, "
          f"resolution {resolution}; cached: {len(recs)}")
    total_s = sum(r["seconds"] for r in recs)
    groups = {"n": sorted({r["n"] for r in recs}),
              "regime": [g for g in ("delta = 0", *REGIMES) if any(r["regime"] == g
                                                                   for r in recs)],
              "route": ROUTES}
    out: dict = {}
    for key, names in groups.items():
        print(f"\n{'by ' + key:>12} {'points':>7} {'mean s':>7} {'median':>7} {'max':>7} "
              f"{'share of time':>13} {'certified':>9} {'max err/|F|':>11}")
        rows = []
        for g in names:
            sel = [r for r in recs if (g in r["routes"] if key == "route" else r[key] == g)]
            if not sel:
                continue
            secs = [r["seconds"] for r in sel]
            row = {key: g, "points": len(sel), "mean_s": float(np.mean(secs)),
                   "median_s": float(np.median(secs)), "max_s": max(secs),
                   "share": sum(secs) / total_s, "certified": sum(r["converged"] for r in sel),
                   "error_max": float(np.nanmax([r["error"] for r in sel]))}
            rows.append(row)
            print(f"{g!s:>12} {row['points']:7d} {row['mean_s']:7.2f} {row['median_s']:7.2f} "
                  f"{row['max_s']:7.1f} {row['share']:13.1%} {row['certified']:9d} "
                  f"{row['error_max']:11.1e}")
        out[f"per_{key}"] = rows
    total = summary(*([r[k] for r in recs] for k in ("seconds", "converged", "error")),
                    len(pts), cores)
    return {**out, **total}


#: The routes a conic solve can take, as its record's ``grid`` shows them (``conic.solve``).
ROUTES = ("linear", "plain", "edge-radial", "tight-gap", "regrown", "re-solved")


def routes(grid: dict) -> set[str]:
    """The routes of one cached solve: ``linear`` (the deep window's linear response),
    ``edge-radial`` (EDGE_RADIAL times the radial cells), ``tight-gap`` (WINDOW_GAP_TOL),
    ``re-solved`` (the energy gap's tighter re-solve), ``regrown`` (more solves than the
    probe and three levels: R grown or shrunk), ``plain`` (none of these)."""
    if "linear_response" in grid:
        return {"linear"}
    tols = grid.get("clarabel_tol", [None, None, None])
    found = {name for name, hit in (
        ("edge-radial", grid.get("nr", 0) > grid.get("ntheta", 0)),
        ("tight-gap", tols[1] is not None),
        ("re-solved", bool(tols[2])),
        ("regrown", grid.get("solves", 0) > 4 * (1 + bool(tols[2]))),
    ) if hit}
    return found or {"plain"}


def summary(secs: list, conv: list, errs: list, n_points: int, cores: int) -> dict:
    """Mean cost, certified fraction, error estimates and the projected table wall time."""
    mean = float(np.mean(secs))
    total_h = mean * n_points / cores / 3600
    errs = np.asarray(errs)
    print(f"\nmean {mean:.2f} s/point (median {np.median(secs):.2f}, max {max(secs):.1f}); "
          f"certified {sum(conv)}/{len(conv)}; error estimate median "
          f"{np.nanmedian(errs):.1e}, max {np.nanmax(errs):.1e}, above 0.3 %: "
          f"{int(np.sum(errs > 3e-3))}")
    print(f"projected table: {n_points} points x {mean:.2f} s / {cores} cores = {total_h:.2f} h")
    return {"points": len(secs), "mean_s": mean, "median_s": float(np.median(secs)),
            "sum_s": float(np.sum(secs)), "certified": int(sum(conv)),
            "error_median": float(np.nanmedian(errs)), "error_max": float(np.nanmax(errs)),
            "above_0.3%": int(np.sum(errs > 3e-3)), "table_points": n_points, "cores": cores,
            "projected_hours": total_h}


if __name__ == "__main__":
    main()
