"""Wall time of one ``vpswim swim`` command, start-up included, against the heavy imports it avoids.

Runs ``python -m vpswim swim --waveform sine --a 0.12 --n 1 --Bs 1000`` (the shipped table)
``--repeats`` times, each in a fresh interpreter, and prints the median and minimum wall time;
then times a bare interpreter and ``import M`` for each module in :data:`AVOIDED` the same
way, and prints the command's median as a ratio to each. The command is checked to load
none of scipy, xarray and pandas. Goal: the command in <= 2 s on a 2-core machine. The timings go to
results/benchmarks/startup.json.

    python benchmarks/startup.py [--repeats 10]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time

from _output import write_result

COMMAND = ("swim", "--waveform", "sine", "--a", "0.12", "--n", "1", "--Bs", "1000")
#: Modules the swim command no longer imports (scipy.special pays scipy._lib first).
AVOIDED = ("scipy.special", "scipy.optimize", "xarray")
#: Their packages (xarray's pandas included), none of which the command may load.
PACKAGES = ("scipy", "xarray", "pandas")
GOAL = 2.0


def wall_times(argv: list[str], repeats: int) -> list[float]:
    """Wall time (s) of ``python argv`` in a fresh interpreter, ``repeats`` times."""
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, *argv], check=True, capture_output=True)
        out.append(time.perf_counter() - t0)
    return out


def loaded(packages: tuple[str, ...]) -> list[str]:
    """Which of ``packages`` the command has imported when it ends."""
    code = (f"import json, sys; from vpswim.cli import main; main({list(COMMAND)!r}); "
            f"print(json.dumps([p for p in {list(packages)!r} if p in sys.modules]))")
    proc = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                          text=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=10)
    args = parser.parse_args(argv)
    swim = wall_times(["-m", "vpswim", *COMMAND], args.repeats)
    median = statistics.median(swim)
    print(f"vpswim {' '.join(COMMAND)}: median {median:.3f} s, min {min(swim):.3f} s over "
          f"{args.repeats} runs (goal <= {GOAL:g} s: {'met' if median <= GOAL else 'NOT met'})")
    rows = []
    for name, code in [("bare interpreter", "pass"),
                       *((f"import {m}", f"import {m}") for m in AVOIDED),
                       ("import all three", "import " + ", ".join(AVOIDED))]:
        times = wall_times(["-c", code], args.repeats)
        t = statistics.median(times)
        print(f"{name:>24s}: median {t:.3f} s, min {min(times):.3f} s; swim command / this = "
              f"{median / t:.2f}", flush=True)
        rows.append({"what": name, "median_s": t, "min_s": min(times), "swim_ratio": median / t})
    heavy = loaded(PACKAGES)
    print(f"of {', '.join(PACKAGES)} the command loads: {', '.join(heavy) or 'none'}")
    write_result(__file__, {"command": ["vpswim", *COMMAND], "repeats": args.repeats,
                            "swim_median_s": median, "swim_min_s": min(swim),
                            "swim_s": swim, "goal_s": GOAL, "goal_met": median <= GOAL,
                            "imports": rows, "avoided_modules_loaded": heavy})
    return 0


if __name__ == "__main__":
    sys.exit(main())
