"""Is the interior-point solve its grid's minimiser? Augmented-Lagrangian descent on J_h.

Usage::

    python benchmarks/minimiser.py [--per-regime 3] [--seed 2022] [--iterations 4000]
                                   [--points n:Bi:delta,...] [--jobs 2] [--config config.yaml]

Every y of the discrete problem gives J_h(y) >= J_h* (:func:`vpswim.cylinder.nesting.objective`),
so a y with J_h below the interior-point solution's, by more than that solution's relative
duality gap, proves that solution is not its grid's minimiser. The refutation check of
``conic.solve`` looks for such a y among the coarser levels prolonged onto a level, so it
never tests the finest level against anything finer than itself; this looks for one by
descent on the finest level's own program.

Per point the ``default`` preset is solved (its R, grid and Clarabel tolerances), the finest
level is solved again on them (``conic._run``), and from its y the augmented-Lagrangian
iteration of Glowinski's ALG2 is run on the same discrete J_h: with gamma_q = G_q y + C_q U
split off as its own variable, the y-step solves the normal equations of the weighted
least-squares penalty (one sparse factorisation), the gamma-step is the pointwise proximal
map of a_q (gdot^(n+1)/(n+1) + Bi gdot) (closed form for n = 1/2, 1, 2), and the multiplier
takes the penalty step. The multiplier starts from the interior-point stresses (tau along the
strain rate where it does not vanish, zero in the plugs). The penalty r only sets the speed
(any r > 0 gives valid bounds): the ``--iterations`` are shared among r0, r0/4, r0/16 and
r0/64 (``PENALTY_STEPS``), each from the interior-point solution, with r0 = (Bi +
gdot_rms^n) / gdot_rms the ratio of the solution's stress and strain-rate scales. Each
J_h(y) of the iteration is an upper bound on J_h*, so the least one found is reported as the
descent drop = (J_h(y_IPM) - min J_h(y_k)) / J_h(y_IPM): above the duality gap, the
interior-point level is not a minimiser (``NOT MINIMAL``). "minimal" says only that the
descent found no better y. The descent's multiplier gives no trusted force (it converges
slowly); instead a level found not minimal is solved again with a tolerance a hundred times
tighter and iterative refinement, and the moves of its J_h and F (per |F|) are printed.

The points are ``--points`` or a stratified sample of the table grid of ``--config``
(``--per-regime`` each of the regimes of ``_sample.REGIMES`` but the deep window, where the
table holds the linear response; seed ``--seed``). It prints per point the regime, the
level, J_h, its gap, the drop and the CPU seconds, and per regime the count not minimal and
the largest drop; results/benchmarks/minimiser.json gets them all.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from _output import write_result
from _sample import REGIMES, regime, table_grid

from vpswim.cylinder import conic, nesting
from vpswim.cylinder.conic_discrete import Discretisation

#: Penalties tried per point, each a quarter of the last (any r > 0 gives valid bounds; the
#: best r differs between regimes by more than an order of magnitude).
PENALTY_STEPS = 4


def proximal_rate(c: np.ndarray, n: float, r: float) -> np.ndarray:
    """g >= 0 solving g^n + r g = c for c > 0 (the gamma-step's magnitude; n = 1/2, 1, 2)."""
    if n == 1.0:
        return c / (1.0 + r)
    if n == 0.5:  # r s^2 + s = c with s = sqrt(g)
        s = 2.0 * c / (1.0 + np.sqrt(1.0 + 4.0 * r * c))
        return s * s
    if n == 2.0:  # g^2 + r g = c
        return 2.0 * c / (r + np.sqrt(r * r + 4.0 * c))
    raise ValueError(f"the descent's gamma-step is written for n = 1/2, 1, 2; got n = {n}")


def penalties(disc: Discretisation, n: float, Bi: float, U: tuple[float, float],
              y: np.ndarray) -> list[float]:
    """The penalties tried: r0 4^-k, k = 0..PENALTY_STEPS - 1, with r0 = (Bi + gdot_rms^n) /
    gdot_rms the ratio of the solution's stress and strain-rate scales."""
    gdot = np.linalg.norm((disc.G @ y + disc.C @ np.asarray(U)).reshape(disc.weight.size, -1),
                          axis=1)
    rms = math.sqrt(float(np.sum(disc.weight * gdot**2) / np.sum(disc.weight)))
    r0 = (Bi + rms**n) / rms
    return [r0 / 4.0**k for k in range(PENALTY_STEPS)]


def descent(disc: Discretisation, n: float, Bi: float, U: tuple[float, float],
            y: np.ndarray, tau: np.ndarray, r: float, iterations: int) -> float:
    """ALG2 with penalty r on the discrete J_h from (y, stresses tau); the least J_h found."""
    G, a = disc.G.tocsr(), disc.weight
    k = G.shape[0] // a.size
    weights = np.repeat(a, k)
    c = disc.C @ np.asarray(U, dtype=float)
    gamma = (G @ y + c).reshape(a.size, k)
    gdot = np.linalg.norm(gamma, axis=1)
    lam = (gamma * (np.where(gdot > 0.0, tau, 0.0) / np.where(gdot > 0.0, gdot, 1.0))[:, None])
    lam = lam.ravel()
    W = sp.diags(weights)
    solve = spla.factorized((G.T @ W @ G).tocsc())
    best = nesting.objective(disc, y, n, Bi, U)
    for _ in range(iterations):
        xi = (G @ y + c + lam / r).reshape(a.size, k)
        size = np.linalg.norm(xi, axis=1)
        excess = r * size - Bi
        g = np.zeros_like(size)
        g[excess > 0.0] = proximal_rate(excess[excess > 0.0], n, r)
        gamma = (xi * (g / np.where(size > 0.0, size, 1.0))[:, None]).ravel()
        y = solve(G.T @ (W @ (gamma - c - lam / r)))
        lam += r * (G @ y + c - gamma)
        best = min(best, nesting.objective(disc, y, n, Bi, U))
    return best


def check(task: tuple[str, float, float, float, int]) -> dict:
    """One point: the default's finest level, then the descent on its program."""
    name, n, Bi, delta, iterations = task
    t0 = time.process_time()
    sol = conic.solve(n, Bi, delta, resolution="default")
    U = (1.0, 0.0) if delta == 0.5 * math.pi else (math.sin(delta), math.cos(delta))
    spec = {**conic.PRESETS["default"], "nr": sol.grid["nr"], "ntheta": sol.grid["ntheta"]}
    level = conic._run(n, Bi, U, sol.grid["R"], spec, tuple(sol.grid["clarabel_tol"]))
    J = nesting.objective(level.disc, level.res.y, n, Bi, U)
    t1 = time.process_time()
    tried = penalties(level.disc, n, Bi, U, level.res.y)
    bounds = [descent(level.disc, n, Bi, U, level.res.y, level.res.tau, r,
                      iterations // len(tried)) for r in tried]
    best, r = min(zip(bounds, tried, strict=True))
    drop = (J - best) / J
    tighter = {}
    if drop > level.res.gap:  # how far the forces move when the level is solved tighter
        tol, gap, _ = sol.grid["clarabel_tol"]
        again = conic._run(n, Bi, U, sol.grid["R"], spec, (tol / 100.0, gap, True))
        size = math.hypot(*level.res.F)
        tighter = {"status": again.res.status, "gap": float(again.res.gap),
                   "J_drop": (J - nesting.objective(again.disc, again.res.y, n, Bi, U)) / J,
                   "dFx": float(again.res.F[0] - level.res.F[0]) / size,
                   "dFz": float(again.res.F[1] - level.res.F[1]) / size}
    return {"regime": name, "n": n, "Bi": Bi, "delta": delta, "nr": spec["nr"],
            "ntheta": spec["ntheta"], "R": sol.grid["R"], "status": level.res.status,
            "J": J, "gap": float(level.res.gap), "drop": drop, "penalty": r,
            "minimal": bool(drop <= level.res.gap), "Fx": float(level.res.F[0]),
            "Fz": float(level.res.F[1]), "solve_cpu_s": t1 - t0,
            "descent_cpu_s": time.process_time() - t1, "tighter": tighter}


def sample(config: str, per_regime: int, seed: int) -> list[tuple[str, float, float, float]]:
    """``per_regime`` random table points of each regime but the deep window, n in turn."""
    _, ns, bis, deltas = table_grid(config)
    rng = np.random.default_rng(seed)
    out = []
    for name in REGIMES:
        if name == "deep":
            continue
        for i in range(per_regime):
            n = ns[i % len(ns)]
            pool = [(Bi, d) for Bi in bis for d in deltas if regime(n, Bi, d) == name]
            if pool:
                Bi, d = pool[rng.integers(len(pool))]
                out.append((name, n, Bi, d))
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="config.yaml")
    p.add_argument("--per-regime", type=int, default=3)
    p.add_argument("--seed", type=int, default=2022)
    p.add_argument("--iterations", type=int, default=4000)
    p.add_argument("--points", default="", help="n:Bi:delta,... instead of the sample")
    p.add_argument("--jobs", type=int, default=1)
    args = p.parse_args(argv)
    if args.points:
        points = []
        for item in args.points.split(","):
            n, Bi, delta = (float(v) for v in item.split(":"))
            points.append((regime(n, Bi, delta) or "delta = 0", n, Bi, delta))
    else:
        points = sample(args.config, args.per_regime, args.seed)
    tasks = [(*pt, args.iterations) for pt in points]
    print(f"{len(tasks)} points, {args.iterations} descent iterations each", flush=True)
    print(f"{'regime':>10} {'n':>4} {'Bi':>9} {'delta':>9} {'grid':>7} {'status':>13} "
          f"{'J_h':>16} {'gap':>8} {'drop':>9}  verdict", flush=True)
    records = []
    with multiprocessing.Pool(args.jobs) as pool:
        for rec in pool.imap(check, tasks):
            records.append(rec)
            print(f"{rec['regime']:>10} {rec['n']:4g} {rec['Bi']:9.4g} {rec['delta']:9.3g} "
                  f"{rec['nr']:>3}x{rec['ntheta']:<3} {rec['status']:>13} {rec['J']:16.10g} "
                  f"{rec['gap']:8.1e} {rec['drop']:9.1e} r={rec['penalty']:<8.3g} "
                  f"{'minimal' if rec['minimal'] else 'NOT MINIMAL'}  "
                  f"({rec['solve_cpu_s']:.0f} + {rec['descent_cpu_s']:.0f} s)", flush=True)
            if rec["tighter"]:
                t = rec["tighter"]
                print(f"{'':>10} solved with tol / 100 and refinement: {t['status']}, J_h "
                      f"{t['J_drop']:.1e} lower, F_x and F_z move {t['dFx']:.1e}, "
                      f"{t['dFz']:.1e} of |F|", flush=True)
    summary = []
    print("\nregime      points  not minimal  largest drop")
    for name in dict.fromkeys(rec["regime"] for rec in records):
        group = [rec for rec in records if rec["regime"] == name]
        bad = sum(not rec["minimal"] for rec in group)
        worst = max(rec["drop"] for rec in group)
        summary.append({"regime": name, "points": len(group), "not_minimal": bad,
                        "largest_drop": worst})
        print(f"{name:>10} {len(group):7d} {bad:12d} {worst:13.1e}")
    write_result(__file__, {"iterations": args.iterations, "per_regime": summary,
                            "points": records})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
