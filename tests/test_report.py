"""The quick path (``table: shipped``) and the HTML report, end to end, in a real browser.

One run of the coarse config with ``--config table=shipped`` and a shipped table (a
synthetic one, named by VPSWIM_SHIPPED_TABLE: the quick path needs no solved table) must
solve nothing, then ``snakemake --report`` builds the report. Headless Chromium (Debian's
``chromium``, which .ci/run installs) opens it: every figure must decode to the PNG's own
size with its caption on screen, and the validation table must list every check.
"""

from __future__ import annotations

import html
import json
import os
import re
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from synthetic import synthetic_table
from workflow_copy import copy_workflow

from vpswim import optima
from vpswim.htmlreport import CATEGORY
from vpswim.io import read_netcdf, write_netcdf_atomic
from vpswim.workflow import grids as wc
from vpswim.workflow.config import check_config

ROOT = Path(__file__).resolve().parents[1]
COARSE = check_config(yaml.safe_load((ROOT / "config" / "coarse.yaml").read_text()))
PROBE = Path(__file__).with_name("report_probe.js")
QUICK = ("--configfile", "config/coarse.yaml", "--config", "table=shipped")

pytestmark = pytest.mark.workflow


def _snakemake(cwd: Path, *args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    env = {**os.environ, "MPLBACKEND": "Agg", **(env or {})}
    return subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=900)


def _png_size(path: Path) -> tuple[int, int]:
    """(width, height) from a PNG's IHDR chunk."""
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", head[16:24])


def _embedded_results(report: Path) -> dict:
    """The report's ``results`` object: path -> name, caption, mime type, data URI, ..."""
    text = report.read_text(encoding="utf-8")
    found = re.search(r'<script id="results">\s*var results = (.*?);?\s*</script>', text, re.S)
    assert found, "the report embeds no results"
    return json.loads(found.group(1))


@pytest.fixture(scope="module")
def quick(tmp_path_factory) -> dict:
    """The quick-path run and its report: workdir, env, run output and report path."""
    workdir = copy_workflow(tmp_path_factory.mktemp("quick"))
    table = write_netcdf_atomic(synthetic_table(), workdir / "shipped.nc")
    env = {"VPSWIM_SHIPPED_TABLE": str(table)}
    run = _snakemake(workdir, "-j2", *QUICK, env=env)
    assert run.returncode == 0, run.stderr[-4000:]
    report = _snakemake(workdir, *QUICK, "--report", "results/report.html", env=env)
    assert report.returncode == 0, report.stderr[-4000:]
    return {"workdir": workdir, "env": env, "table": table, "log": run.stdout + run.stderr,
            "report": workdir / "results" / "report.html", "report_log": report.stderr}


def test_quick_path_solves_nothing_and_uses_the_shipped_table(quick):
    workdir = quick["workdir"]
    assert "rule solve:" not in quick["log"] and "rule gather:" not in quick["log"]
    assert not (workdir / "results" / "rows").exists()
    assert not (workdir / "results" / "points").exists()
    used, shipped = read_netcdf(workdir / "results" / "table.nc"), read_netcdf(quick["table"])
    assert used.equals(shipped)
    for target in [*wc.figure_targets(COARSE), "results/validation.md"]:
        assert (workdir / target).is_file(), target


def test_quick_path_copies_an_optimum_shipped_with_its_key(quick, tmp_path):
    """The run's optimise job records its key (the synthetic table's fingerprint, this
    optimiser's revision); shipped, it is copied by the next run, not searched again; the
    package's own optima (another table) are not taken."""
    workdir, shipped_table = quick["workdir"], read_netcdf(quick["table"])
    made = sorted((workdir / "results" / "optimise").glob("*.nc"))
    assert made
    for path in made:
        key = optima.key_of(read_netcdf(path).attrs)
        assert key["table_fingerprint"] == optima.table_fingerprint(shipped_table), path
        assert key["optimiser_revision"] == optima.optimiser_revision(), path
    optima.ship(workdir / "results" / "optimise", shipped_table, tmp_path / "optima")
    targets = [str(p.relative_to(workdir)) for p in made]
    for folder, rule in ((tmp_path / "optima", "optimise_shipped"), (None, "optimise")):
        env = {**quick["env"], **({"VPSWIM_SHIPPED_OPTIMA": str(folder)} if folder else {})}
        run = _snakemake(workdir, "-n", *QUICK, "--forcerun", *targets, "--", *targets, env=env)
        assert run.returncode == 0, run.stderr[-4000:]
        jobs = re.findall(r"^(?:local)?rule (\w+):", run.stdout + run.stderr, re.M)
        assert jobs == [rule] * len(made), (folder, jobs)


def test_quick_path_without_a_shipped_table_fails_naming_the_key(quick, tmp_path):
    missing = tmp_path / "none.nc"
    run = _snakemake(quick["workdir"], "-n", *QUICK, env={"VPSWIM_SHIPPED_TABLE": str(missing)})
    assert run.returncode != 0
    out = run.stdout + run.stderr
    assert "config key table is 'shipped', but no force table is shipped at" in out
    assert "vpswim table ship results/table.nc" in out


def test_report_has_every_figure_with_a_caption_in_its_category(quick):
    results = _embedded_results(quick["report"])
    checks = (quick["workdir"] / "results" / "validation.csv").read_text()
    categories = json.loads(re.search(r'<script id="categories">\s*var categories = (.*?);?\s*'
                                      r"</script>", quick["report"].read_text(), re.S).group(1))
    for k in COARSE["figures"]:
        path = f"results/figures/fig{k}.png"
        entry = results[path]
        assert entry["mime_type"] == "image/png"
        assert entry["data_uri"].startswith("data:image/png;") and ";base64," in entry["data_uri"]
        caption = entry["caption"]
        assert f"Figure {k}:" in caption and "system-message" not in caption, path
        assert "Checks" in caption or "No check" in caption, path
        assert any(path in paths for paths in categories[CATEGORY[k]].values())
    for page in ("validation", "provenance"):
        entry = results[f"results/report/{page}.html"]
        assert entry["caption"] and "system-message" not in entry["caption"]
    assert "not checked" in checks or "pass" in checks
    assert "ERROR/" not in quick["report_log"], quick["report_log"][-3000:]


def _chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if not found:
        pytest.skip("headless Chromium is not installed (.ci/run installs Debian's chromium)")
    return found


def _headless(browser: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                           "--virtual-time-budget=60000", *args],
                          capture_output=True, text=True, timeout=300)


def test_report_renders_every_figure_and_the_validation_table_in_chromium(quick, tmp_path):
    browser = _chromium()
    page = quick["report"].read_text(encoding="utf-8")
    at = page.rindex("</body>")
    probe = tmp_path / "probe.html"
    probe.write_text(page[:at] + f"<script>{PROBE.read_text()}</script>" + page[at:],
                     encoding="utf-8")
    run = _headless(browser, "--dump-dom", probe.as_uri())
    found = re.findall(r'<pre id="probe">(\{.*?\})</pre>', run.stdout, re.S)
    assert found, f"the probe did not run: {run.stderr[-2000:]}"
    shown = json.loads(html.unescape(found[-1]))
    assert "error" not in shown, shown.get("error")
    workdir = quick["workdir"]
    for k in COARSE["figures"]:
        path = f"results/figures/fig{k}.png"
        assert (shown[path]["width"], shown[path]["height"]) == _png_size(workdir / path), path
        assert shown[path]["opaque"] == 1.0, path  # every row decoded (figures are opaque)
        assert shown[path]["caption_shown"], path
    n_checks = len((workdir / "results" / "validation.csv").read_text().splitlines()) - 1
    validation = shown["results/report/validation.html"]
    assert validation["iframe"] and validation["caption_shown"]
    assert validation["tables"] == [["validation", n_checks + 1]]
    provenance = shown["results/report/provenance.html"]
    assert provenance["iframe"] and provenance["tables"][0][0] == "provenance"
    assert provenance["tables"][0][1] >= 10


def test_report_front_page_screenshot_is_not_blank(quick, tmp_path):
    browser = _chromium()
    shot = tmp_path / "report.png"
    _headless(browser, "--window-size=1400,1000", f"--screenshot={shot}", quick["report"].as_uri())
    assert _png_size(shot) == (1400, 1000)
    assert shot.stat().st_size > 20_000  # a blank page compresses to a few kB
