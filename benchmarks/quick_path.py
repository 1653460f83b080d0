"""The quick path from a fresh clone: how long `pip install -e . && snakemake -j2 --config
table=shipped` takes, and where the time goes.

    python benchmarks/quick_path.py [--repo .] [--cores 2] [--keep DIR]

Clones the repository's committed HEAD into a scratch folder, makes a venv there with
``--system-site-packages`` (the dependencies already installed, as on a machine that has
them), installs vpswim into it (editable) and runs the quick path with the venv's Python
(checked to import the clone's vpswim), timing each step: wall seconds and the CPU seconds
of its processes. Then it reads the run's Snakemake log: jobs and job-seconds per rule
(start to finish as Snakemake logs them, to the second), among them how many optimise jobs
copied a shipped optimum (rule optimise_shipped, :mod:`vpswim.optima`). The goal is 180 s
on 2 cores for the two commands together. The summary goes to
results/benchmarks/quick_path.json.
"""

from __future__ import annotations

import argparse
import re
import resource
import shutil
import subprocess
import tempfile
import time
from collections import defaultdict
from datetime import datetime
from pathlib import Path

from _output import write_result

#: The README's goal for the quick path, seconds.
GOAL = 180.0


def timed(cmd: list[str], cwd: Path, log: Path) -> dict[str, float]:
    """Run ``cmd`` (output to ``log``); its wall seconds and its processes' CPU seconds."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    with log.open("w") as out:
        subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": wall, "cpu_s": cpu}


def rule_times(log: Path) -> dict[str, dict[str, float]]:
    """Jobs and job-seconds per rule from a Snakemake log (its bracketed times)."""
    stamp = re.compile(r"\[(\w{3} \w{3} +\d+ [\d:]+ \d{4})\]")
    now, rule, start, name, end = None, None, {}, {}, {}
    for line in log.read_text().splitlines():
        if m := stamp.match(line):
            now = datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
        elif m := re.match(r"(?:local)?rule (\w+):", line):
            rule = m.group(1)
        elif (m := re.match(r"\s+jobid: (\d+)", line)) and rule:
            start[m.group(1)], name[m.group(1)], rule = now, rule, None
        elif m := re.match(r"Finished jobid: (\d+)", line):
            end[m.group(1)] = now
    out: dict[str, dict[str, float]] = defaultdict(lambda: {"jobs": 0, "job_s": 0.0})
    for job, t0 in start.items():
        if job in end:
            out[name[job]]["jobs"] += 1
            out[name[job]]["job_s"] += (end[job] - t0).total_seconds()
    return dict(sorted(out.items(), key=lambda kv: -kv[1]["job_s"]))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repo", default=".", help="the repository to clone (its HEAD)")
    p.add_argument("--cores", type=int, default=2)
    p.add_argument("--keep", default=None, help="clone here and keep it (default: a temp dir)")
    args = p.parse_args()
    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="vpswim-quick-"))
    clone = work / "vpswim"
    try:
        subprocess.run(["git", "clone", "-q", str(Path(args.repo).resolve()), str(clone)],
                       check=True)
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=clone, check=True,
                              capture_output=True, text=True).stdout.strip()
        subprocess.run(["python", "-m", "venv", "--system-site-packages", str(work / "venv")],
                       check=True)
        py = str(work / "venv" / "bin" / "python")
        steps = {"pip install -e .": timed([py, "-m", "pip", "install", "-q", "-e", "."],
                                           clone, work / "pip.log")}
        used = subprocess.run([py, "-c", "import vpswim; print(vpswim.__file__)"], cwd=work,
                              check=True, capture_output=True, text=True).stdout.strip()
        if not Path(used).is_relative_to(clone):
            raise SystemExit(f"the venv imports vpswim from {used}, not from the clone")
        steps["snakemake --config table=shipped"] = timed(
            [py, "-m", "snakemake", f"-j{args.cores}", "--config", "table=shipped"],
            clone, work / "snakemake.log")
        total = sum(s["wall_s"] for s in steps.values())
        logs = sorted((clone / ".snakemake" / "log").glob("*.snakemake.log"))
        rules = rule_times(logs[-1])
        copied = rules.get("optimise_shipped", {}).get("jobs", 0)
        searched = rules.get("optimise", {}).get("jobs", 0)
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    print(f"clone of {head}, {args.cores} cores")
    for step, t in steps.items():
        print(f"  {step:34s} {t['wall_s']:7.1f} s wall {t['cpu_s']:7.1f} s CPU")
    print(f"  {'total':34s} {total:7.1f} s wall  (goal {GOAL:.0f} s: "
          f"{'met' if total <= GOAL else 'missed'}, ratio {total / GOAL:.2f})")
    print("job-seconds per rule (Snakemake's log):")
    for rule, r in rules.items():
        print(f"  {rule:20s} {r['jobs']:3d} jobs {r['job_s']:6.0f} s")
    print(f"optimise jobs that copied a shipped optimum: {copied} of {copied + searched}")
    write_result(__file__, {"head": head, "cores": args.cores, "steps": steps,
                            "total_wall_s": total, "goal_s": GOAL, "rules": rules,
                            "optimise_jobs": copied + searched, "optimise_copied": copied})


if __name__ == "__main__":
    main()
