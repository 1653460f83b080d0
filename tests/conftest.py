"""The coarse workflow run, made once and shared by the workflow and SLURM tests.

``snakemake -j2 --configfile config/coarse.yaml`` in a copy of the workflow (the smoke run:
every figure, table, sweep and field file of the coarse config). It starts in the background
at the session's first test when any selected test asks for it, so that on a 2-core machine
it runs beside the single-threaded tests before it, and ``coarse_run`` waits for it. Tests
read that directory and never change it: one that modifies a run works on its own copy
(``copy_run``; copying the outputs, their times and Snakemake's records takes well under a
second, running the workflow again minutes).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from workflow_copy import copy_workflow

#: The smoke run's command line (after ``python -m snakemake``).
COARSE_ARGS = ("-j2", "--configfile", "config/coarse.yaml")
#: Wall-clock limit of the smoke run (seconds).
COARSE_LIMIT = 1800


class _Run:
    """One Snakemake run started in the background, its output in the workdir."""

    def __init__(self, workdir: Path, args: tuple[str, ...]):
        self.workdir = workdir
        env = {**os.environ, "MPLBACKEND": "Agg"}
        self.start = time.perf_counter()
        with open(workdir / "snakemake.out", "w") as out, \
             open(workdir / "snakemake.err", "w") as err:
            self.proc = subprocess.Popen([sys.executable, "-m", "snakemake", *args],
                                         cwd=workdir, env=env, stdout=out, stderr=err,
                                         start_new_session=True)
        self.elapsed: float | None = None

    def wait(self, timeout: float) -> subprocess.CompletedProcess:
        try:
            self.proc.wait(timeout=max(0.0, timeout - (time.perf_counter() - self.start)))
        except subprocess.TimeoutExpired:
            self.stop()
        if self.elapsed is None:
            self.elapsed = time.perf_counter() - self.start
        return subprocess.CompletedProcess(
            self.proc.args, self.proc.returncode,
            (self.workdir / "snakemake.out").read_text(),
            (self.workdir / "snakemake.err").read_text())

    def stop(self) -> None:
        """Stop Snakemake and its jobs (its process group), if still running."""
        if self.proc.poll() is not None:
            return
        for sig, grace in ((signal.SIGTERM, 30), (signal.SIGKILL, None)):
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                return
            try:
                self.proc.wait(timeout=grace)
                return
            except subprocess.TimeoutExpired:
                continue


def _uses_coarse_run(item: pytest.Item) -> bool:
    """Whether ``item`` will run and needs the smoke run (not skipped by a mark)."""
    if item.get_closest_marker("skip") or any(
            mark.args and mark.args[0] is True for mark in item.iter_markers("skipif")):
        return False
    return "coarse_run" in getattr(item, "fixturenames", ())


@pytest.fixture(scope="session", autouse=True)
def _coarse_run_started(request, tmp_path_factory):
    """Start the smoke run at the first test if any selected test uses ``coarse_run``."""
    if not any(map(_uses_coarse_run, request.session.items)):
        yield None
        return
    run = _Run(copy_workflow(tmp_path_factory.mktemp("coarse")), COARSE_ARGS)
    try:
        yield run
    finally:
        run.stop()


@pytest.fixture(scope="session")
def coarse_run(_coarse_run_started) -> Path:
    """The finished smoke run's directory (read it; change a ``copy_run`` of it instead)."""
    run = _coarse_run_started
    result = run.wait(COARSE_LIMIT)
    assert result.returncode == 0, result.stderr[-4000:]
    print(f"coarse smoke run: {run.elapsed:.1f} s (started with the session's first test)")
    return run.workdir


@pytest.fixture
def copy_run(coarse_run, tmp_path) -> Path:
    """A copy of the smoke run's directory, outputs, times and Snakemake records, to change."""
    return Path(shutil.copytree(coarse_run, tmp_path / "run", symlinks=True))
