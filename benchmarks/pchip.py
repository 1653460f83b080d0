"""ForceTable's hand-written PCHIP against the same interpolation through scipy.

Usage::

    python benchmarks/pchip.py [--sizes 100,1000,10000] [--repeats 3]

``ForceTable._interp`` reads, for each query, four Bi rows of the table along eta, each at
its own abscissa (the window-following curves), and then interpolates across log Bi
through those four values. The scipy version does the same with
:class:`scipy.interpolate.PchipInterpolator`: the first step by evaluating every row's
interpolant at every abscissa and keeping the one needed (scipy evaluates all columns at
each point), the second by one four-node interpolant per query (which has the
full-column slopes at the two middle nodes). For each query size it prints both wall
times (best of ``--repeats``) and their largest difference, and writes them to
results/benchmarks/pchip.json. It measures the choice documented in
:mod:`vpswim.table.interpolate`.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from scipy.interpolate import PchipInterpolator

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from _output import write_result  # noqa: E402
from synthetic import synthetic_table  # noqa: E402

from vpswim.table import ForceTable  # noqa: E402
from vpswim.table.interpolate import stencil  # noqa: E402


def scipy_interp(law: ForceTable, i: int, delta: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``law._interp(i, delta, b, (law._eta_f, law._c_f))`` through PchipInterpolator."""
    x = law._log_Bi
    k = np.maximum(np.minimum(np.searchsorted(x, b, side="right") - 1, x.size - 2), 0)
    rows = stencil(k, x.size)
    p = 2.0 / (law.n_values[i] + 1.0)
    W = np.cos(delta) ** 2 / (1.0 + (delta / 0.2) ** 2)
    delta_j = delta[:, None] * np.exp(p * W[:, None] * (b[:, None] - x[rows]))
    eta = law._eta(np.minimum(delta_j, np.pi / 2))
    along = PchipInterpolator(law._eta_f, law._q_f[:, i], axis=0)
    every = along(np.clip(eta.ravel(), law._eta_f[0], law._eta_f[-1]))  # (M*4, Bi, 2)
    ys = every[np.arange(rows.size), rows.ravel()].reshape(*rows.shape, -1)
    out = np.empty((delta.size, ys.shape[-1]))
    for m in range(delta.size):
        nodes, first = np.unique(rows[m], return_index=True)
        out[m] = PchipInterpolator(x[nodes], ys[m, first], axis=0)(np.clip(b[m], x[0], x[-1]))
    return out


def best(fn, repeats: int) -> tuple[float, np.ndarray]:
    """Best wall time of ``fn()`` over ``repeats`` calls, and its result."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="100,1000,10000")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    law = ForceTable(synthetic_table())
    i = int(np.searchsorted(law.n_values, 1.0))
    rng = np.random.default_rng(0)
    lo, hi = law._log_Bi[[0, -1]]
    print(f"{'queries':>8} {'vpswim s':>10} {'scipy s':>10} {'ratio':>7} {'max diff':>9}")
    rows = []
    for size in (int(s) for s in args.sizes.split(",")):
        delta = np.exp(rng.uniform(np.log(1e-6), np.log(np.pi / 2), size))
        b = rng.uniform(lo, hi, size)
        t_own, own = best(lambda d=delta, b=b: law._interp(i, d, b, (law._eta_f, law._c_f))[0],
                          args.repeats)
        t_sci, sci = best(lambda d=delta, b=b: scipy_interp(law, i, d, b), args.repeats)
        diff = float(np.max(np.abs(own - sci)))
        print(f"{size:8d} {t_own:10.4f} {t_sci:10.4f} {t_sci / t_own:7.1f} {diff:9.1e}",
              flush=True)
        rows.append({"queries": size, "vpswim_s": t_own, "scipy_s": t_sci,
                     "ratio": t_sci / t_own, "max_diff": diff})
    write_result(__file__, {"repeats": args.repeats, "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
