"""The Snakemake workflow end to end, on the coarse config, in a temporary directory.

The smoke run (``coarse_run``, tests/conftest.py: made once, shared with
tests/test_slurm.py) builds all eight figures; the tests after it start from its outputs: a
second run has nothing to do, and each of the others works on its own copy of the run: a
deleted table is published again from its staged copy, a gather that fails keeps the
previous table, a damaged row (and a foreign point in it) is solved again by a plain run,
one added delta re-runs only the new solves and what depends on them, and a run killed by
SIGKILL in the middle of a row of solves resumes with plain ``snakemake``, keeping the
points it had finished. Bad config values and ``snakemake --lint`` are checked on their own.
"""

from __future__ import annotations

import copy
import importlib
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from workflow_copy import copy_workflow

from vpswim.workflow import grids as wc
from vpswim.workflow.config import check_config

ROOT = Path(__file__).resolve().parents[1]
COARSE = check_config(yaml.safe_load((ROOT / "config" / "coarse.yaml").read_text()))
#: The rules that read the table, directly or not: left out (``--omit-from``) of runs that
#: check only the table.
TABLE_READERS = ("sweep", "optimise", "figure", "validation", "report_pages")
#: Lints we accept, each explained in the README.
ACCEPTED_LINTS = {"Specify a conda environment or container for each rule."}
#: What the smoke run needs from the other modules (skip, naming them, until they exist).
NEEDED = [("vpswim.table", "ForceTable"), ("vpswim.table", "fields_record"),
          ("vpswim.cylinder.conic", "solve"), ("vpswim.figures", "FIGURES")]

pytestmark = pytest.mark.workflow


def _missing() -> list[str]:
    out = []
    for module, name in NEEDED:
        try:
            getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError):
            out.append(f"{module}.{name}")
    return out


def _snakemake(cwd: Path, *args: str, timeout: float = 1800) -> subprocess.CompletedProcess:
    env = {**os.environ, "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout)


def _job_counts(output: str) -> dict[str, int]:
    """The 'Job stats' table of a Snakemake run or dry run: rule -> job count."""
    if "Job stats:" not in output:
        return {}
    counts = {}
    for line in output.split("Job stats:", 1)[1].splitlines()[3:]:
        parts = line.split()
        if len(parts) != 2 or not parts[1].isdigit():
            break
        counts[parts[0]] = int(parts[1])
    counts.pop("total", None)
    return counts


def _point(n: float, Bi: float, delta: float) -> str:
    """The cached record of one point of the coarse config."""
    return wc.point_path(n, Bi, delta, COARSE["method"], COARSE["resolution"])


def _write_config(workdir: Path, name: str, config: dict) -> str:
    path = workdir / "config" / name
    path.write_text(yaml.safe_dump(config))
    return f"config/{name}"


@pytest.fixture(scope="session")
def needed() -> None:
    """Skip the smoke run's tests (before waiting for it) while a module it needs is missing."""
    missing = _missing()
    if missing:
        pytest.skip(f"the smoke run needs {', '.join(missing)} (not written yet)")


@pytest.fixture
def smoke(needed, coarse_run) -> Path:
    """The smoke run's directory, shared: read it, or run Snakemake dry in it."""
    return coarse_run


@pytest.fixture
def smoke_copy(needed, copy_run) -> Path:
    """A copy of the smoke run's directory, for a test that changes it."""
    return copy_run


def test_smoke_run_builds_every_figure(smoke):
    from vpswim.io import read_netcdf

    for target in wc.figure_targets(COARSE):
        data = (smoke / target).read_bytes()
        assert data.startswith(b"%PDF" if target.endswith(".pdf") else b"\x89PNG"), target
    grid = COARSE["grid"]
    table = read_netcdf(smoke / "results" / "table.nc")
    assert np.array_equal(table["n"], grid["n"])
    assert np.array_equal(table["Bi"], wc.bi_values(grid["Bi"]))
    # solve_cylinder reports delta as asin(sin delta): equal to the grid's up to an ulp
    assert np.allclose(table["delta"], wc.delta_values(grid["delta"]), rtol=1e-15, atol=0)
    assert int(table["converged"].min()) == 1
    assert table.attrs["method"] == COARSE["method"]
    for name in COARSE["sweeps"]:
        sweep = read_netcdf(smoke / "results" / "sweeps" / f"{name}.nc")
        spec = wc.sweep_spec(COARSE, name)
        assert np.array_equal(sweep["a"], spec["a"])
        assert sweep.attrs["waveform"] == spec["waveform"]
    for name, (n, Bi, delta) in wc.field_cases(COARSE).items():
        fields = read_netcdf(smoke / "results" / "fields" / f"{name}.nc")
        got = tuple(float(fields.attrs[k]) for k in ("n", "Bi", "delta"))
        assert np.allclose(got, (n, Bi, delta), rtol=1e-12, atol=0)
    for n, Bi in wc.rows(COARSE):  # one log and one benchmark per solve job
        stem = wc.row_path(n, Bi).removeprefix("results/rows/").removesuffix(".nc")
        assert (smoke / "logs" / "solve" / f"{stem}.log").is_file()
        assert (smoke / "results" / "benchmarks" / "solve" / f"{stem}.tsv").is_file()
    for n, Bi, delta in wc.points(COARSE):  # and one cached record per point
        assert (smoke / _point(n, Bi, delta)).is_file()
    assert not list((smoke / "results").rglob("*.tmp"))
    assert (smoke / "results" / "table.nc").read_bytes() == (
        smoke / wc.staged(wc.TABLE)).read_bytes()


def test_every_output_is_readable_to_the_group(smoke):
    """Files get 0666 less the umask (mkstemp alone makes them 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    modes = {str(p.relative_to(smoke)): p.stat().st_mode & 0o777
             for p in (smoke / "results").rglob("*") if p.is_file()}
    for name in ("results/figures/fig2.pdf", "results/figures/fig2.png",
                 "results/validation.md", "results/validation.csv", "results/table.nc"):
        assert name in modes
    assert {k: v for k, v in modes.items() if v != 0o666 & ~umask} == {}


def test_second_run_has_nothing_to_do(smoke):
    run = _snakemake(smoke, "-n", "--configfile", "config/coarse.yaml")
    assert run.returncode == 0, run.stderr[-2000:]
    assert _job_counts(run.stdout + run.stderr) == {}
    assert "Nothing to be done" in run.stdout + run.stderr


def test_a_deleted_table_is_published_again(smoke_copy):
    """results/table.nc is a final target: deleted, it is copied again from its staged
    copy, and nothing that read the table reruns."""
    table = smoke_copy / "results" / "table.nc"
    table.unlink()
    run = _snakemake(smoke_copy, "-j2", "--configfile", "config/coarse.yaml")
    assert run.returncode == 0, run.stderr[-3000:]
    assert _job_counts(run.stdout + run.stderr) == {"publish": 1, "all": 1}
    assert table.read_bytes() == (smoke_copy / wc.staged(wc.TABLE)).read_bytes()


def test_a_failed_gather_keeps_the_table_and_a_damaged_row_heals(smoke_copy):
    """A row with an unconverged point fails the gather with one line naming the point,
    and the published table stays as it was. That row truncated to half, with one of its
    points replaced by another row's, is set aside and solved again by a plain run (the
    foreign point re-solved, the others read from the cache), and the table comes back.
    (That run leaves out the jobs that read the table, which would only draw again what
    the smoke run drew; with a target of results/table.nc alone the row would not be
    solved: Snakemake does not remake a missing input of a file that is up to date.)"""
    from vpswim.io import read_netcdf, write_netcdf_atomic

    table = smoke_copy / "results" / "table.nc"
    before, original = table.read_bytes(), read_netcdf(table)
    n, Bi = wc.rows(COARSE)[1]
    row_file = smoke_copy / wc.row_path(n, Bi)
    row = read_netcdf(row_file)
    row["converged"][..., 2] = 0
    write_netcdf_atomic(row, row_file)
    run = _snakemake(smoke_copy, "-j2", "--configfile", "config/coarse.yaml")
    assert run.returncode != 0
    delta = float(row["delta"][2])
    lines = [line for line in run.stderr.splitlines() if line.startswith("vpswim: gather")]
    assert lines == [f"vpswim: gather failed: point (n, Bi, delta) = ({n:.10g}, {Bi:.10g}, "
                     f"{delta:.10g}) did not converge"], run.stderr[-3000:]
    assert table.read_bytes() == before

    data = row_file.read_bytes()
    row_file.write_bytes(data[: len(data) // 2])
    other = wc.rows(COARSE)[2]
    shutil.copyfile(smoke_copy / _point(*other, delta), smoke_copy / _point(n, Bi, delta))
    run = _snakemake(smoke_copy, "-j2", "--configfile", "config/coarse.yaml", "--omit-from",
                     *TABLE_READERS)
    assert run.returncode == 0, run.stderr[-3000:]
    assert f"vpswim: {wc.row_path(n, Bi)} set aside as" in run.stderr
    counts = _job_counts(run.stdout + run.stderr)
    assert counts["solve"] == 1 and counts["gather"] == 1
    log = (smoke_copy / "logs" / "solve" / f"n{wc.token(n)}" / f"Bi{wc.token(Bi)}.log").read_text()
    assert f"holds Bi = [{other[1]:.10g}] (1 values), not [{Bi:.10g}]" in log
    assert ": 1 of " in log.splitlines()[-1]  # only the foreign point solved again
    healed = read_netcdf(table)
    assert int(healed["converged"].min()) == 1
    for name in ("Fx", "Fz", "r_yield"):
        np.testing.assert_allclose(healed[name], original[name], rtol=1e-6)


def test_adding_a_delta_reruns_only_new_points_and_dependents(smoke_copy):
    from vpswim.figures import FIGURES
    from vpswim.io import read_netcdf

    config = copy.deepcopy(COARSE)
    config["grid"]["delta"]["extra"] = [0.5]
    path = _write_config(smoke_copy, "coarse_plus_delta.yaml", config)
    run = _snakemake(smoke_copy, "-n", "--configfile", path)
    assert run.returncode == 0, run.stderr[-2000:]
    dependent = [k for k in config["figures"]
                 if any(key == "table" or key.startswith("sweep_")
                        for key in wc.figure_data(config, FIGURES[k].INPUTS))]
    # every row gains a delta, so every row job reruns (the table and what reads it too) ...
    expected = {"solve": len(wc.rows(config)), "gather": 1, "publish": 1 + len(config["sweeps"]),
                "sweep": len(config["sweeps"]), "figure": len(dependent), "all": 1}
    counts = _job_counts(run.stdout + run.stderr)
    ours = {k: counts.pop(k) for k in ("solve", "gather", "publish", "sweep", "figure",
                                       "fields", "all") if k in counts}
    assert ours == {k: v for k, v in expected.items() if v}
    assert all(v == 1 for v in counts.values()), counts  # hooked-in reports on the table
    # ... but each row solves only its new point: the others come from their records.
    old = {p: (smoke_copy / _point(*p)).stat().st_mtime_ns for p in wc.points(COARSE)}
    run = _snakemake(smoke_copy, "results/table.nc", "-j2", "--configfile", path)
    assert run.returncode == 0, run.stderr[-3000:]
    assert all((smoke_copy / _point(*p)).stat().st_mtime_ns == t for p, t in old.items())
    new = set(wc.points(config)) - set(old)
    assert {p[2] for p in new} == {0.5} and len(new) == len(wc.rows(config))
    assert all((smoke_copy / _point(*p)).is_file() for p in new)
    assert 0.5 in read_netcdf(smoke_copy / "results" / "table.nc")["delta"].values


def test_sigkill_during_a_solve_resumes(smoke_copy):
    from vpswim.io import read_netcdf

    n, Bi = max(wc.rows(COARSE), key=lambda row: (row[1], -row[0]))
    row = smoke_copy / wc.row_path(n, Bi)
    log = smoke_copy / "logs" / "solve" / row.relative_to(smoke_copy / "results" / "rows")
    log = log.with_suffix(".log")
    deltas = wc.delta_values(COARSE["grid"]["delta"])
    points = [smoke_copy / _point(n, Bi, d) for d in deltas]
    for path in (row, log, *points, smoke_copy / wc.TABLE, smoke_copy / wc.staged(wc.TABLE)):
        path.unlink()  # as on a first run
    env = {**os.environ, "MPLBACKEND": "Agg"}
    proc = subprocess.Popen([sys.executable, "-m", "snakemake", "results/table.nc", "-j2",
                             "--configfile", "config/coarse.yaml"], cwd=smoke_copy, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    deadline = time.monotonic() + 600
    while not points[0].exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGKILL)  # snakemake and its running job, mid-row
    assert proc.wait() == -signal.SIGKILL and points[0].exists()
    assert not row.exists()  # killed while the row was being solved
    finished = {p: p.stat().st_mtime_ns for p in points if p.exists()}
    assert len(finished) < len(points)
    for path in (smoke_copy / "results").rglob("*.nc"):  # nothing half-written
        read_netcdf(path)
    run = _snakemake(smoke_copy, "results/table.nc", "-j2", "--configfile", "config/coarse.yaml")
    assert run.returncode == 0, run.stderr[-3000:]
    counts = _job_counts(run.stdout + run.stderr)
    assert counts == {"solve": 1, "gather": 1, "publish": 1}
    assert all(p.stat().st_mtime_ns == t for p, t in finished.items())  # not re-solved
    assert row.is_file() and all(p.is_file() for p in points)
    assert int(read_netcdf(smoke_copy / "results" / "table.nc")["converged"].min()) == 1


def _refused_before_any_job(workdir: Path, run: subprocess.CompletedProcess) -> str:
    """The one line of a config refused before any job (no traceback, nothing written)."""
    assert run.returncode != 0
    assert "Traceback" not in run.stderr and 'File "' not in run.stderr, run.stderr[-2000:]
    lines = [line for line in run.stderr.splitlines()
             if line.strip() and not line.startswith("Using workflow specific profile")]
    assert len(lines) == 1 and lines[0].startswith("vpswim: "), run.stderr[-2000:]
    assert not (workdir / "results").exists() and not (workdir / "logs").exists()
    return lines[0]


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        (("grid", "delta", "window", "min"), -1.0,
         "config key grid.delta.window.min must be a number in (0, 1.5]; got -1.0"),
        (("fields", "Bi"), float("nan"),
         "config key fields.Bi must be a number in (0, 65536]; got nan"),
        (("sweeps", "square_4", "waveform_params"), {"sharpnes": 4},
         "config key sweeps.square_4.waveform_params.sharpnes is unknown"),
    ],
)
def test_bad_config_fails_before_any_job(tmp_path, key, value, message):
    workdir = copy_workflow(tmp_path)
    config = copy.deepcopy(COARSE)
    node = config
    for k in key[:-1]:
        node = node[k]
    node[key[-1]] = value
    run = _snakemake(workdir, "-j2", "--configfile", _write_config(workdir, "bad.yaml", config))
    assert message in _refused_before_any_job(workdir, run)


def test_duplicate_key_in_a_configfile_is_refused(tmp_path):
    workdir = copy_workflow(tmp_path)
    text = (ROOT / "config" / "coarse.yaml").read_text() + "method: alg2\n"
    (workdir / "config" / "dup.yaml").write_text(text)
    run = _snakemake(workdir, "-n", "--configfile", "config/dup.yaml")
    line = _refused_before_any_job(workdir, run)
    assert "dup.yaml', line " in line and "key 'method' given twice (first on line" in line


def test_syntax_error_in_config_yaml_names_the_line(tmp_path):
    workdir = copy_workflow(tmp_path)
    lines = (workdir / "config.yaml").read_text().splitlines()
    at = next(i for i, line in enumerate(lines) if line.startswith("figures:"))
    lines[at] = "figures: [2, 3"
    (workdir / "config.yaml").write_text("\n".join(lines) + "\n")
    run = _snakemake(workdir, "-n")
    line = _refused_before_any_job(workdir, run)
    assert line.startswith("vpswim: config file 'config.yaml', line ")


def test_lint_has_only_the_documented_warnings(tmp_path):
    workdir = copy_workflow(tmp_path)
    run = _snakemake(workdir, "--lint", "--configfile", "config/coarse.yaml")
    output = run.stdout + run.stderr
    assert "Lints for" in output or run.returncode == 0, output[-2000:]
    lints = {line.strip()[2:].rstrip(":") for line in output.splitlines()
             if line.startswith("    * ")}
    assert lints <= ACCEPTED_LINTS, lints - ACCEPTED_LINTS
