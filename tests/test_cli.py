"""The vpswim command line: JSON output and the error path for bad input."""

from __future__ import annotations

import json
import math
import os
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


def test_swim_on_the_default_table_imports_neither_scipy_nor_xarray(tmp_path):
    # the swim path needs numpy and netCDF4 only (benchmarks/startup.py times the gain)
    from synthetic import synthetic_table

    from vpswim.io import write_netcdf_atomic

    table = write_netcdf_atomic(synthetic_table(n_values=(1.0,)), tmp_path / "table.nc")
    code = ("import sys; from vpswim.cli import main; "
            "status = [main(['swim', '--a', a, '--n', '1', '--Bs', '1000', '--json']) "
            "for a in ('0.12', '0.001')]; "
            "print(status, sorted({m.split('.')[0] for m in sys.modules} "
            "& {'scipy', 'xarray', 'pandas'}))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=False, env={**os.environ, "VPSWIM_SHIPPED_TABLE": str(table)})
    *results, modules = proc.stdout.strip().splitlines()
    assert modules == "[0, 0] []", proc.stderr
    assert math.isfinite(json.loads(results[1])["W_s_low_amplitude"])  # (3.11) was solved


# --------------------------------------------------------------------------- every argument
@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["cylinder", "--n", "1", "--Bi", "8", "--delta", "inf"],
         "--delta must lie in [-3.14159, 3.14159]; got inf"),
        (["cylinder", "--n", "1", "--Bi", "8", "--delta=-inf", "--method", "alg2"],
         "--delta must lie in [-3.14159, 3.14159]; got -inf"),
        (["cylinder", "--n", "1", "--Bi", "8", "--delta", "nan"], "--delta must lie in"),
        (["cylinder", "--n", "1", "--Bi", "8", "--delta", "1e300"], "--delta must lie in"),
        (["cylinder", "--n", "1", "--Bi", "inf", "--delta", "0.1"],
         "--Bi must lie in (0, 65536]; got inf"),
        (["cylinder", "--n", "nan", "--Bi", "8", "--delta", "0.1"],
         "--n must lie in [0.2, 3]; got nan"),
        (["cylinder", "--n", "1", "--Bi", "8", "--delta", "0.1", "--resolution", "100000"],
         "--resolution must be one of coarse, default, paper, p2 or an integer in [4, 256]; "
         "got '100000'"),
        (["cylinder", "--n", "1", "--Bi", "8", "--delta", "0.1", "--resolution", "4096"],
         "--resolution must be one of coarse, default, paper, p2 or an integer in [4, 256]"),
        (["cylinder", "--n", "1", "--Bi", "8", "--delta", "0.1", "--resolution", "fine"],
         "--resolution must be one of"),
        (["cylinder", "--n", "1", "--Bi", "8", "--delta", "0.1", "--tol", "nan"], "--tol"),
        (["swim", "--a", "inf", "--n", "1", "--Bs", "10", "--forces", "newtonian"],
         "--a must lie in (0, 2]; got inf"),
        (["swim", "--a", "100"], "--a must lie in (0, 2]; got 100"),
        (["swim", "--a", "1e300"], "--a must lie in (0, 2]"),
        (["swim", "--a", "0.1", "--Bs", "inf"], "--Bs must lie in [0, 1e+06]; got inf"),
        (["swim", "--a", "0.1", "--Bs", "1e300"], "--Bs must lie in [0, 1e+06]; got 1e+300"),
        (["swim", "--a", "0.1", "--n", "inf"], "--n must lie in [0.2, 3]; got inf"),
        (["swim", "--waveform", "sine", "--a", "0.12", "--n", "1", "--Bs", "1000", "--forces",
          "newtonian"],
         "--Bs must be 0 with --forces newtonian (the Newtonian law (2.7) has no yield stress); "
         "got 1000"),
        (["swim", "--a", "0.1", "--sharpness", "2"],
         "--sharpness does not apply to --waveform sine (its parameters: none)"),
        (["swim", "--a", "0.1", "--waveform", "square", "--sharpness", "nan"],
         "--sharpness must lie in (0, 100]; got nan"),
        (["swim", "--a", "0.1", "--waveform", "sawtooth", "--terms", "2.5"], "--terms must be"),
        (["swim", "--a", "0.1", "--waveform", "fourier"], "--coefficients must be"),
        (["swim", "--a", "0.1", "--waveform", "fourier", "--coefficients", "1,x"],
         "--coefficients must be numbers separated by commas; got '1,x'"),
    ],
)
def test_every_numeric_argument_is_finite_and_in_its_range(capsys, argv, expected):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and expected in err[0], err


def test_cli_ranges_are_the_config_schemas():
    from vpswim.workflow.config import schema_range

    assert schema_range("amplitude") == (0, 2, True, False)
    assert schema_range("swimmer_bingham")[:2] == (0, 1e6)


def test_every_waveform_of_vpswim_waveforms_is_offered(capsys):
    from vpswim.waveforms import WAVEFORMS

    res = _run_json(capsys, ["swim", "--a", "0.1", "--waveform", "fourier", "--coefficients",
                             "1", "--forces", "newtonian", "--json"])
    assert res["W_s"] == pytest.approx(hancock_speed(0.1), rel=1e-8)  # b = (1,): the sinusoid
    with pytest.raises(SystemExit):
        main(["swim", "--help"])
    assert " | ".join(WAVEFORMS) in capsys.readouterr().out


def test_fields_path_is_checked_before_the_solve(tmp_path, capsys, monkeypatch):
    import vpswim.cylinder

    def no_solve(*args, **kwargs):
        raise AssertionError("solved before the path was checked")

    monkeypatch.setattr(vpswim.cylinder, "solve_cylinder", no_solve)
    base = ["cylinder", "--n", "1", "--Bi", "8", "--delta", "0.1", "--fields"]
    (tmp_path / "afile").write_text("")
    for target, expected in [(tmp_path, "--fields must name a file, not the folder"),
                             (tmp_path / "afile" / "f.nc", "is a file, not a folder")]:
        assert main([*base, str(target)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and expected in err[0], err


def test_a_row_file_is_not_a_force_table(tmp_path, capsys):
    from synthetic import synthetic_table

    row = tmp_path / "Bi8.nc"
    synthetic_table(n_values=(1.0,), Bi_values=(8.0,)).to_netcdf(row)
    assert main(["swim", "--a", "0.1", "--Bs", "10", "--forces", str(row)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "holds one (n, Bi) row (n = 1, Bi = 8)" in err[0], err


def test_n_outside_the_tables_range_is_named(tmp_path, capsys):
    from synthetic import synthetic_table

    table = tmp_path / "t.nc"
    synthetic_table(n_values=(0.5, 1.0)).to_netcdf(table)
    assert main(["swim", "--a", "0.1", "--n", "2", "--Bs", "10", "--forces", str(table)]) == 2
    err = capsys.readouterr().err
    assert f"--n must lie in the range of --forces {table}, [0.5, 1]; got 2" in err


@pytest.mark.parametrize(("error", "status", "expected"),
                         [(MemoryError(), 2, "out of memory: lower --resolution"),
                          (RuntimeError("boom\nmore"), 1, "internal error, RuntimeError: boom"),
                          (OSError(28, "No space left on device", "f.nc"), 2,
                           "No space left on device: f.nc")])
def test_failures_are_one_line_without_traceback(capsys, monkeypatch, error, status, expected):
    import vpswim.cylinder

    def fail(*args, **kwargs):
        raise error

    monkeypatch.setattr(vpswim.cylinder, "solve_cylinder", fail)
    assert main(["cylinder", "--n", "1", "--Bi", "8", "--delta", "0.1"]) == status
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and expected in err[0], err


def test_check_config(tmp_path, capsys):
    from pathlib import Path

    coarse = Path(__file__).resolve().parents[1] / "config" / "coarse.yaml"
    res = _run_json(capsys, ["check-config", str(coarse), "--json"])
    assert res["valid"] is True and res["points"] == res["rows"] * res["deltas"]
    bad = tmp_path / "bad.yaml"
    bad.write_text(coarse.read_text().replace("count: 3}", "count: 3"))
    assert main(["check-config", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"config file {str(bad)!r}, line " in err[0], err


def test_python_m_vpswim_infinite_delta_no_traceback():
    proc = subprocess.run([sys.executable, "-m", "vpswim", "cylinder", "--n", "1", "--Bi", "8",
                           "--delta", "inf"], capture_output=True, text=True, check=False)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and "--delta" in proc.stderr
