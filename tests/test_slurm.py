"""The workflow through a real single-node SLURM cluster (``SLURM_TEST=1``).

``tests/slurm/cluster.sh up`` installs munge and SLURM from Debian if missing and starts
munged, slurmctld and slurmd on loopback; the workflow then runs with
``--workflow-profile profiles/slurm`` on the coarse config's n = 1 rows (four row jobs of
solves; the sweeps' n cut to match) to the force table, the fields, the optimised gait and
figure 10: every solve, fields and optimise job goes to SLURM, and the gather, publish and
figure10 jobs run on the submit host. (The coarse workflow's other figures, its sweeps and
the report pages only read the table; tests/test_workflow.py runs them.) The jobs must have
gone through SLURM (their job ids in Snakemake's log, completed in ``scontrol``, one SLURM
job per (n, Bi) row of solves, the local rules not submitted), and the force table and the
fields must equal to rounding those of the local smoke run of the coarse config
(``coarse_run``, tests/conftest.py), which runs alongside when this file runs alone.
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
#: The SLURM run's config, written into its copy of the workflow: the coarse one on the rows
#: of this n (the sweeps too, as the table must hold their n).
N = 1.0
SUBSET = "config/coarse_n1.yaml"
#: The plugin version this profile was written and tested against.
PLUGIN = "snakemake-executor-plugin-slurm==2.8.0"
#: Wall-clock limit of one Snakemake run (seconds), enforced with `timeout -k`.
RUN_LIMIT = 900
#: Rules that must run on the submit host (`localrules:` in the Snakefile).
LOCAL_RULES = {"gather", "publish", "sweep", "figure", "figure10", "validation", "all"}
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


def _subset_config(workdir: Path) -> dict:
    """Write :data:`SUBSET` from the coarse config into ``workdir``; it, defaults filled in."""
    from vpswim.workflow.config import check_config

    raw = yaml.safe_load((workdir / COARSE).read_text())
    raw["grid"]["n"] = [N]
    for sweep in raw["sweeps"].values():
        sweep["n"] = [N]
    (workdir / SUBSET).write_text(yaml.safe_dump(raw))
    return check_config(raw)


def _targets(config: dict) -> list[str]:
    """The table, the fields, the optimised gaits and figure 10 that draws them."""
    opt = config["optimise"]
    gaits = [f"results/optimise/n{wc.token(float(n))}_Bs{wc.token(float(B))}.nc"
             for n in opt["n"] for B in wc.unique_sorted(opt["B_s"])]
    return [wc.TABLE, *(f"results/fields/{name}.nc" for name in wc.field_cases(config)),
            *gaits, "results/figures/fig10.pdf", "results/figures/fig10.png"]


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
def slurm_run(cluster, tmp_path_factory):
    """The workflow on :data:`SUBSET` to :func:`_targets` through the slurm executor:
    its directory, its config and Snakemake's output."""
    workdir = copy_workflow(tmp_path_factory.mktemp("wf") / "slurm")
    config = _subset_config(workdir)
    proc = _start_snakemake(workdir, *_targets(config), "--workflow-profile", "profiles/slurm",
                            "--configfile", SUBSET, "--slurm-keep-successful-logs")
    try:
        return workdir, config, _finish(proc, workdir)
    finally:
        _stop(proc)


def _submitted(log: str) -> dict[str, str]:
    """SLURM job id -> the plugin's log path, from 'submitted with SLURM jobid' lines."""
    pattern = r"has been submitted with SLURM jobid (\d+) \(log: (\S+)\)"
    return dict(re.findall(pattern, log))


def _job_kind(slurm_log: Path) -> str:
    """'group_<group>_<rule>' or 'rule_<rule>': the plugin's folder under slurm_logs/."""
    parts = slurm_log.parts
    return parts[parts.index("slurm_logs") + 1]


def test_targets_built_through_slurm(slurm_run):
    workdir, config, log = slurm_run
    for target in _targets(config):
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
    workdir, config, log = slurm_run
    logs = [Path(p.replace("%j", j)) for j, p in _submitted(log).items()]
    solves = [p for p in logs if _job_kind(p) == "rule_solve"]
    # One SLURM job per (n, Bi) row, and every point solved inside them: its record cached.
    assert len(solves) == len(wc.rows(config))
    for n, Bi, delta in wc.points(config):
        path = wc.point_path(n, Bi, delta, config["method"], config["resolution"])
        assert (workdir / path).is_file(), path
    # The fields and the optimised gait went through SLURM too; the cheap rules ran on the
    # submit host: no SLURM job of theirs.
    submitted_rules = {_job_kind(p).removeprefix("rule_") for p in logs if p not in solves}
    assert submitted_rules == {"fields", "optimise"}, submitted_rules
    assert not submitted_rules & LOCAL_RULES, submitted_rules


def test_table_and_fields_equal_the_local_run(slurm_run, coarse_run):
    workdir, config, _ = slurm_run
    with xr.open_dataset(workdir / "results" / "table.nc") as remote, \
         xr.open_dataset(coarse_run / "results" / "table.nc") as coarse:
        np.testing.assert_array_equal(remote["n"], [N])
        local = coarse.sel(n=[N])
        for name in ("n", "Bi", "delta", "theta"):
            np.testing.assert_array_equal(remote[name], local[name], err_msg=name)
        for name in RESULTS:
            np.testing.assert_allclose(remote[name], local[name], rtol=1e-9, atol=1e-12,
                                       err_msg=name)
    fields = sorted((coarse_run / "results" / "fields").glob("*.nc"))
    assert len(fields) == len(wc.field_cases(config))
    for path in fields:
        with xr.open_dataset(workdir / "results" / "fields" / path.name) as remote, \
             xr.open_dataset(path) as local:
            assert set(remote.data_vars) == set(local.data_vars), path.name
            for name in remote.data_vars:
                np.testing.assert_allclose(remote[name], local[name], rtol=1e-9, atol=1e-12,
                                           err_msg=f"{path.name}: {name}")
            for key in ("Fx", "Fz", "D"):
                assert remote.attrs[key] == pytest.approx(local.attrs[key], rel=1e-9,
                                                          abs=1e-12), (path.name, key)
