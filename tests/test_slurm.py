"""The coarse workflow through a real single-node SLURM cluster (``SLURM_TEST=1``).

``tests/slurm/cluster.sh up`` installs munge and SLURM from Debian if missing and starts
munged, slurmctld and slurmd on loopback; the workflow then runs with
``--workflow-profile profiles/slurm`` to all figures. The jobs must have gone through
SLURM (their job ids in Snakemake's log, completed in ``scontrol``, one SLURM job per (n, Bi)
row of solves, the local rules not submitted), and the force table must equal to
rounding the one of a local run of the same config, which runs alongside to save time.
``cluster.sh down`` stops every daemon afterwards.
"""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml
from workflow_copy import copy_workflow

wc = pytest.importorskip("vpswim.workflow.grids")

ROOT = Path(__file__).resolve().parents[1]
CLUSTER = ROOT / "tests" / "slurm" / "cluster.sh"
PROFILE = yaml.safe_load((ROOT / "profiles" / "slurm" / "config.yaml").read_text())
COARSE = "config/coarse.yaml"
#: The plugin version this profile was written and tested against.
PLUGIN = "snakemake-executor-plugin-slurm==2.8.0"
#: Wall-clock limit of one Snakemake run (seconds), enforced with `timeout -k`.
RUN_LIMIT = 900
#: Rules that must run on the submit host (`localrules:` in the Snakefile).
LOCAL_RULES = {"gather", "publish", "sweep", "figure", "validation", "all"}
#: Table variables that are results of the solves (not wall times).
RESULTS = ("Fx", "Fz", "D", "energy_gap", "converged", "iterations", "r_yield", "R_outer")

pytestmark = [
    pytest.mark.slurm,
    pytest.mark.skipif(os.environ.get("SLURM_TEST") != "1", reason="set SLURM_TEST=1"),
]


def _start_snakemake(cwd: Path, *args: str) -> subprocess.Popen:
    """Start Snakemake in `cwd` under `timeout -k` (SIGTERM at RUN_LIMIT, SIGKILL 15 s on),
    its output to cwd/snakemake.out."""
    env = {**os.environ, "MPLBACKEND": "Agg"}
    with open(cwd / "snakemake.out", "w") as out:
        return subprocess.Popen(["timeout", "-k", "15", str(RUN_LIMIT), sys.executable, "-m",
                                 "snakemake", *args], cwd=cwd, env=env, stdout=out,
                                stderr=subprocess.STDOUT)


def _finish(proc: subprocess.Popen, cwd: Path) -> str:
    """Wait for a run of :func:`_start_snakemake`; its output, asserting success."""
    proc.wait(timeout=RUN_LIMIT + 30)
    output = (cwd / "snakemake.out").read_text()
    assert proc.returncode == 0, f"exit {proc.returncode}\n{output[-8000:]}"
    return output


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.terminate()  # `timeout` passes SIGTERM on to Snakemake
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _coarse_config(workdir: Path) -> dict:
    """The coarse config with the schema's defaults filled in."""
    from vpswim.workflow.config import check_config

    return check_config(yaml.safe_load((workdir / COARSE).read_text()))


def _failed(proc: subprocess.CompletedProcess) -> str:
    return f"exit {proc.returncode}\n{proc.stdout[-3000:]}\n{proc.stderr[-6000:]}"


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """A running single-node cluster; every daemon stopped by PID afterwards."""
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        subprocess.run([sys.executable, "-m", "pip", "install", "-q", PLUGIN], check=True,
                       timeout=300)
    env = {**os.environ, "VPSWIM_SLURM_DIR": str(tmp_path_factory.mktemp("slurm-state"))}
    try:
        up = subprocess.run(["bash", str(CLUSTER), "up"], env=env, capture_output=True,
                            text=True, timeout=400)
        assert up.returncode == 0, _failed(up)
        yield env
    finally:
        down = subprocess.run(["bash", str(CLUSTER), "down"], env=env, capture_output=True,
                              text=True, timeout=120)
        assert down.returncode == 0, _failed(down)


@pytest.fixture(scope="module")
def local_run(tmp_path_factory):
    """A local run of the same config to results/table.nc (the default profile, -j2),
    started first so that it overlaps the cluster's set-up and the SLURM run."""
    workdir = copy_workflow(tmp_path_factory.mktemp("wf") / "local")
    proc = _start_snakemake(workdir, "results/table.nc", "--configfile", COARSE)
    try:
        yield workdir, proc
    finally:
        _stop(proc)


@pytest.fixture(scope="module")
def slurm_run(local_run, cluster, tmp_path_factory):
    """The coarse workflow to all figures through the slurm executor."""
    workdir = copy_workflow(tmp_path_factory.mktemp("wf") / "slurm")
    proc = _start_snakemake(workdir, "--workflow-profile", "profiles/slurm",
                            "--configfile", COARSE, "--slurm-keep-successful-logs")
    try:
        return workdir, _finish(proc, workdir)
    finally:
        _stop(proc)


@pytest.fixture(scope="module")
def local_table(local_run) -> Path:
    """results/table.nc of the local run."""
    workdir, proc = local_run
    _finish(proc, workdir)
    return workdir / "results" / "table.nc"


def _submitted(log: str) -> dict[str, str]:
    """SLURM job id -> the plugin's log path, from 'submitted with SLURM jobid' lines."""
    pattern = r"has been submitted with SLURM jobid (\d+) \(log: (\S+)\)"
    return dict(re.findall(pattern, log))


def _job_kind(slurm_log: Path) -> str:
    """'group_<group>_<rule>' or 'rule_<rule>': the plugin's folder under slurm_logs/."""
    parts = slurm_log.parts
    return parts[parts.index("slurm_logs") + 1]


def test_all_figures_built_through_slurm(slurm_run):
    workdir, log = slurm_run
    config = _coarse_config(workdir)
    for target in wc.figure_targets(config):
        assert (workdir / target).stat().st_size > 0, target
    jobs = _submitted(log)
    assert jobs, "no job was submitted to SLURM"
    for job_id in jobs:
        show = subprocess.run(["scontrol", "show", "job", job_id], capture_output=True,
                              text=True, check=True).stdout
        assert "JobState=COMPLETED" in show, show
    assert subprocess.run(["squeue", "-h"], capture_output=True, text=True,
                          check=True).stdout.strip() == "", "jobs left in the queue"


def test_each_row_is_one_slurm_job(slurm_run):
    workdir, log = slurm_run
    config = _coarse_config(workdir)
    logs = [Path(p.replace("%j", j)) for j, p in _submitted(log).items()]
    solves = [p for p in logs if _job_kind(p) == "rule_solve"]
    # One SLURM job per (n, Bi) row, and every point solved inside them: its record cached.
    assert len(solves) == len(wc.rows(config))
    for n, Bi, delta in wc.points(config):
        path = wc.point_path(n, Bi, delta, config["method"], config["resolution"])
        assert (workdir / path).is_file(), path
    # The cheap rules ran on the submit host: no SLURM job of theirs.
    submitted_rules = {_job_kind(p).removeprefix("rule_") for p in logs if p not in solves}
    assert not submitted_rules & LOCAL_RULES, submitted_rules


def test_table_equals_local_run(slurm_run, local_table):
    workdir, _ = slurm_run
    with xr.open_dataset(workdir / "results" / "table.nc") as remote, \
         xr.open_dataset(local_table) as local:
        for name in ("n", "Bi", "delta", "theta"):
            np.testing.assert_array_equal(remote[name], local[name], err_msg=name)
        for name in RESULTS:
            np.testing.assert_allclose(remote[name], local[name], rtol=1e-9, atol=1e-12,
                                       err_msg=name)
