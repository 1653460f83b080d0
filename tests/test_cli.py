"""The vpswim command line: JSON output and the error path for bad input."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

from vpswim.asymptotics.swimmer import hancock_speed
from vpswim.cli import main


def _run_json(capsys, argv: list[str]) -> dict:
    assert main(argv) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1, "--json prints one line"
    return json.loads(out[0])


def test_swim_newtonian_json_matches_hancock(capsys):
    res = _run_json(capsys, ["swim", "--a", "0.1", "--forces", "newtonian", "--json"])
    assert set(res) >= {"W_s", "P", "eta", "Q"}
    assert res["W_s"] == pytest.approx(hancock_speed(0.1), rel=1e-8)


def test_cylinder_json_keys(capsys):
    res = _run_json(
        capsys, ["cylinder", "--n", "1", "--Bi", "10", "--delta", "1.0", "--resolution", "coarse",
                 "--json"],
    )
    keys = ("Fx", "Fz", "D", "energy_gap", "converged", "iterations", "seconds", "method", "grid")
    assert set(keys) <= set(res)
    # energy identity D = -F.U, U = (sin delta, cos delta)
    assert res["D"] == pytest.approx(-(res["Fx"] * math.sin(1.0) + res["Fz"] * math.cos(1.0)),
                                     rel=1e-3)


@pytest.mark.parametrize(
    ("argv", "name"),
    [
        (["swim", "--a", "0"], "--a"),
        (["swim", "--a", "-0.1"], "--a"),
        (["swim", "--a", "0.1", "--n", "0"], "--n"),
        (["swim", "--a", "0.1", "--Bs", "-1"], "--Bs"),
        (["swim", "--a", "0.1", "--waveform", "zigzag"], "--waveform"),
        (["swim", "--a", "0.1", "--n", "0.5", "--forces", "missing.nc"], "--forces"),
        (["swim", "--a", "0.1", "--n", "0.5", "--forces", "newtonian"], "--n"),
        (["swim", "--a", "0.1", "--waveform", "square", "--sharpness", "-2"], "--sharpness"),
        (["cylinder", "--n", "9", "--Bi", "1", "--delta", "0.1"], "--n"),
        (["cylinder", "--n", "1", "--Bi", "0", "--delta", "0.1"], "--Bi"),
        (["cylinder", "--n", "1", "--Bi", "1", "--delta", "0.1", "--method", "magic"], "--method"),
        (["cylinder", "--n", "1", "--Bi", "1"], "--delta"),
        (["swim", "--a", "abc"], "--a"),
    ],
)
def test_bad_input_exits_2_with_one_line(capsys, argv, name):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and name in err[0], err


def test_wrong_schema_table_is_rejected(tmp_path, capsys):
    import xarray as xr

    bad = tmp_path / "bad.nc"
    xr.Dataset({"x": ("i", [1.0, 2.0])}).to_netcdf(bad)
    assert main(["swim", "--a", "0.1", "--n", "0.5", "--forces", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "--forces" in err and "Traceback" not in err


def test_python_m_vpswim_no_traceback():
    proc = subprocess.run([sys.executable, "-m", "vpswim", "swim", "--a", "-1"],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and "--a" in proc.stderr
