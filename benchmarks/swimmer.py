"""Benchmark of the swimmer solver: one W_s solve and a 3 n x 7 B_s x 200 a sweep.

Run ``python benchmarks/swimmer.py [--table results/table.nc]``. The force laws
timed: an analytic callable with the structure of §2.1 (the reorientation window
(2.9), the plastic limit (3.6) and the low-Bi limits), a
:class:`vpswim.table.ForceTable` interpolating a synthetic table built from the same
law (``tests/synthetic.py``), and, with ``--table``, a ForceTable over a force table
the workflow built.
Goals on a 2-core machine: one solve <= 5 ms, the sweep <= 30 s. The timings go to
results/benchmarks/swimmer.json.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from _output import write_result  # noqa: E402
from synthetic import synthetic_forces, synthetic_table  # noqa: E402

from vpswim.swimmer import sweep, swim  # noqa: E402
from vpswim.table import ForceTable  # noqa: E402
from vpswim.waveforms import make_waveform  # noqa: E402

N_VALUES = (0.5, 1.0, 2.0)
B_S_VALUES = np.geomspace(0.1, 1e3, 7)
A_VALUES = np.linspace(0.005, 0.5, 200)


def time_one_solve(law, repeats: int = 20) -> tuple[float, float, float]:
    """Median wall and CPU time (s) of one W_s solve over a few (a, n, B_s), and the last W_s."""
    cases = [(0.05, 1.0, 1.0), (0.15, 0.5, 10.0), (0.3, 2.0, 100.0), (0.01, 1.0, 1000.0)]
    wall, cpu = [], []
    for _ in range(repeats):
        for a, n, B_s in cases:
            w = make_waveform("sine", a)
            t0, c0 = time.perf_counter(), time.process_time()
            r = swim(w, n, B_s, law)
            wall.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
    return float(np.median(wall)), float(np.median(cpu)), r.W_s


def time_sweep(law) -> tuple[float, float, bool]:
    """Wall and CPU time (s) of the 3 x 7 x 200 sweep, and whether every point converged."""
    t0, c0 = time.perf_counter(), time.process_time()
    ds = sweep("sine", A_VALUES, N_VALUES, B_S_VALUES, law, force_law="benchmark",
               progress=False)
    return time.perf_counter() - t0, time.process_time() - c0, bool(ds.converged.values.all())


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--table", help="also time a ForceTable over this force table (NetCDF)")
    args = p.parse_args()
    laws = {
        "analytic law": synthetic_forces,
        "ForceTable (synthetic table)": ForceTable(synthetic_table(n_values=N_VALUES)),
    }
    if args.table:
        laws["ForceTable (--table)"] = ForceTable.from_netcdf(args.table)
    rows = []
    for name, law in laws.items():
        t_one, cpu_one, W = time_one_solve(law)
        t_sweep, cpu, ok = time_sweep(law)
        print(f"{name:30s} one W_s solve: {1e3 * t_one:6.2f} ms wall, {1e3 * cpu_one:6.2f} ms CPU "
              f"(medians; W_s = {W:.6f})")
        print(f"{name:30s} sweep 3 n x 7 B_s x 200 a: {t_sweep:6.2f} s wall, {cpu:6.2f} s CPU "
              f"({'all converged' if ok else 'NOT all converged'})")
        rows.append({"law": name, "one_solve_wall_s": t_one, "one_solve_cpu_s": cpu_one,
                     "W_s": W, "sweep_wall_s": t_sweep, "sweep_cpu_s": cpu,
                     "sweep_converged": ok})
    write_result(__file__, {"laws": rows})


if __name__ == "__main__":
    main()
