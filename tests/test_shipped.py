"""The shipped force table: shipping, loading, the CLI default, and that it stays true.

"Stays true" runs on two tables: the one shipped with the package (skipped, saying so, when
none is shipped) and a small one these tests build from coarse solves and ship themselves.
On each, a fixed random sample of cheap points is re-solved at the table's method and
resolution and must agree within the table's own error bars, and the solver's source
revision must be the one the table records.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from synthetic import synthetic_table

from vpswim import shipped
from vpswim.cli import main
from vpswim.cylinder import solve_cylinder, solver_revision, solver_settings
from vpswim.io import read_netcdf, write_netcdf_atomic
from vpswim.table import ForceTable, TableError, assemble_table, point_record

#: Points of the small table the tests build (cheap coarse conic solves).
BUILT = {"n": (1.0,), "Bi": (0.5, 8.0), "delta": (0.0, 0.4, math.pi / 2)}
#: Re-solved points per table, and the recorded solve time they may take in all.
SAMPLE, BUDGET_S = 6, 30.0


@pytest.fixture(scope="module")
def built_table(tmp_path_factory):
    """A small table from real coarse solves, shipped to a temporary file."""
    folder = tmp_path_factory.mktemp("built")
    records = [point_record(solve_cylinder(n, Bi, d, method="conic", resolution="coarse"))
               for n in BUILT["n"] for Bi in BUILT["Bi"] for d in BUILT["delta"]]
    source = write_netcdf_atomic(assemble_table(records, method="conic", resolution="coarse"),
                                 folder / "table.nc")
    shipped.ship(source, folder / "shipped.nc")
    return folder / "shipped.nc"


@pytest.fixture(params=["package", "built"])
def table_under_test(request, built_table):
    """The package's shipped table (skipped if there is none) or the tests' own."""
    if request.param == "built":
        return read_netcdf(built_table)
    return _package_table()


def _package_table():
    """The table shipped with the package; the test skips, saying so, when none is."""
    if not shipped.SHIPPED.is_file():
        pytest.skip(f"no force table is shipped at {shipped.SHIPPED} ({shipped.HOW_TO_SHIP})")
    return read_netcdf(shipped.SHIPPED)


def _certified_copy(tmp_path, **kwargs):
    ds = synthetic_table(n_values=(1.0,), Bi_values=(1.0, 4.0), delta_values=(0.0, 0.5, 1.0),
                         **kwargs)
    ds.attrs.update(method="conic", resolution="coarse")
    return write_netcdf_atomic(ds, tmp_path / "table.nc")


def test_shipped_solver_revision_is_current(table_under_test):
    method = table_under_test.attrs["method"]
    assert table_under_test.attrs["solver_revision"] == solver_revision(method), (
        f"the shipped table was made by another revision of the {method} solver: rebuild it "
        "and run `vpswim table ship results/table.nc`")
    resolution = shipped.solver_resolution(table_under_test)
    assert json.loads(table_under_test.attrs["solver_settings"]) == json.loads(
        json.dumps(solver_settings(method, resolution), default=str))


def test_shipped_points_re_solve_within_their_error_bars(table_under_test):
    ds = table_under_test
    picked = shipped.sample_points(ds, SAMPLE)  # fixed seed: the same sample every run
    assert picked and len(set(picked)) == len(picked) <= SAMPLE
    assert sum(float(ds["seconds"].values[p]) for p in picked) <= BUDGET_S
    assert shipped.disagreements(ds, picked) == []


def test_package_table_has_a_bar_and_a_certificate_at_every_point():
    """The shipped table (the default preset: Richardson or linear-window bars) carries a
    finite, non-negative Fx_error and Fz_error at every point, and the stored forces keep
    the energy identity D = -F.U (2.20) within the certified gap ``conic.GAP_TOL``.

    The gap is certified on the finest level, |D_N + F_N.U| <= GAP_TOL D_N, and the stored
    D = D_N - U.(F - F_N) takes the Richardson correction, which the bars bound: so
    |D + F.U| <= GAP_TOL (D + |U_x| Fx_error + |U_z| Fz_error)."""
    from vpswim.cylinder import conic

    ds = _package_table()
    for name in ("Fx_error", "Fz_error"):
        bar = ds[name].values
        assert np.isfinite(bar).all() and (bar >= 0.0).all(), name
    delta = ds["delta"].values[None, None, :]
    work = ds["Fx"].values * np.sin(delta) + ds["Fz"].values * np.cos(delta)
    D = ds["D"].values
    assert (ds["converged"].values == 1).all()
    D_N_max = (D + np.abs(np.sin(delta)) * ds["Fx_error"].values
               + np.cos(delta) * ds["Fz_error"].values)
    assert float(np.max(np.abs(D + work) / D_N_max)) <= conic.GAP_TOL
    assert float(np.max(ds["energy_gap"].values)) <= conic.GAP_TOL


def test_a_force_off_by_more_than_its_error_bar_is_reported(built_table):
    ds = read_netcdf(built_table)
    (i, j, k), = shipped.sample_points(ds, 1)
    fx, bar = ds["Fx"].values.copy(), float(np.nan_to_num(ds["Fx_error"].values[i, j, k]))
    fx[i, j, k] += 2.0 * bar + 1e-3 * abs(fx[i, j, k]) + 1e-9
    report = shipped.disagreements(ds.assign(Fx=(ds["Fx"].dims, fx)), [(i, j, k)])
    assert len(report) == 1 and report[0].startswith("Fx at (n, Bi, delta)")


def test_ship_refuses_a_table_the_installed_solver_does_not_reproduce(tmp_path):
    source = _certified_copy(tmp_path)  # synthetic forces labelled conic
    with pytest.raises(TableError, match="does not reproduce .* sampled forces"):
        shipped.ship(source, tmp_path / "shipped.nc", verify=1)
    assert not (tmp_path / "shipped.nc").exists()


def test_ship_compresses_losslessly_and_records_the_solver(tmp_path):
    source = _certified_copy(tmp_path)
    ds = shipped.ship(source, tmp_path / "shipped.nc", verify=0)
    back = read_netcdf(tmp_path / "shipped.nc")
    original = read_netcdf(source)
    for name in original.variables:
        np.testing.assert_array_equal(back[name].values, original[name].values, err_msg=name)
        if back[name].ndim:
            assert back[name].encoding.get("zlib") or back[name].encoding.get("compression")
    assert back.attrs["solver_revision"] == solver_revision("conic") == ds.attrs["solver_revision"]
    assert {k: back.attrs[k] for k in original.attrs} == original.attrs  # provenance kept
    assert back.attrs["shipped"]


def test_ship_refuses_an_uncertified_table_and_writes_nothing(tmp_path):
    source = _certified_copy(tmp_path, unconverged=[(0, 1, 2)])
    with pytest.raises(TableError, match=r"1 of 6 points are not certified.*\(1, 4, 1\)"):
        shipped.ship(source, tmp_path / "shipped.nc", verify=0)
    assert not (tmp_path / "shipped.nc").exists()
    assert not list(tmp_path.glob(".*.tmp"))


def test_ship_refuses_a_table_without_a_solver_method(tmp_path):
    ds = synthetic_table(n_values=(1.0,), Bi_values=(1.0, 4.0), delta_values=(0.0, 1.0))
    source = write_netcdf_atomic(ds, tmp_path / "table.nc")  # method "synthetic"
    with pytest.raises(TableError, match="method must be one of"):
        shipped.ship(source, tmp_path / "shipped.nc", verify=0)


def test_default_table_is_the_shipped_one(built_table, monkeypatch):
    monkeypatch.setenv("VPSWIM_SHIPPED_TABLE", str(built_table))
    law, direct = shipped.default_table(), ForceTable.from_netcdf(built_table)
    delta, Bi = np.linspace(0.0, np.pi / 2, 7), np.geomspace(0.5, 20.0, 7)
    np.testing.assert_array_equal(law(delta, 1.0, Bi), direct(delta, 1.0, Bi))


def _json(capsys, argv):
    assert main(argv) == 0, capsys.readouterr().err
    return json.loads(capsys.readouterr().out)


def test_cli_swim_defaults_to_the_shipped_table(built_table, monkeypatch, capsys):
    monkeypatch.setenv("VPSWIM_SHIPPED_TABLE", str(built_table))
    argv = ["swim", "--waveform", "sine", "--a", "0.12", "--n", "1", "--Bs", "5", "--json"]
    default = _json(capsys, argv)
    assert default == _json(capsys, [*argv, "--forces", "default"])
    assert default == _json(capsys, [*argv, "--forces", str(built_table)])
    assert main([*argv, "--forces", "newtonian"]) == 2  # (2.7) has no yield stress: refused
    assert "--Bs must be 0 with --forces newtonian" in capsys.readouterr().err


def test_cli_without_a_shipped_table_says_how_to_make_one(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("VPSWIM_SHIPPED_TABLE", str(tmp_path / "none.nc"))
    assert main(["swim", "--a", "0.1", "--Bs", "10"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--forces default" in err[0]
    assert "vpswim table ship results/table.nc" in err[0] and "Traceback" not in err[0]


def test_cli_table_ship(tmp_path, capsys):
    source = _certified_copy(tmp_path)
    out = _json(capsys, ["table", "ship", str(source), "--to", str(tmp_path / "s.nc"),
                         "--verify", "0", "--json"])
    assert out["path"] == str(tmp_path / "s.nc") and out["bytes"] > 0
    assert out["solver revision"] == solver_revision("conic")
    bad = _certified_copy(tmp_path, unconverged=[(0, 0, 1)])
    assert main(["table", "ship", str(bad), "--to", str(tmp_path / "t.nc"), "--verify", "0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not certified" in err[0]
    assert not (tmp_path / "t.nc").exists()


def test_largest_error_bars_per_regime():
    ds = synthetic_table(n_values=(1.0,), Bi_values=(0.25, 64.0), delta_values=(0.0, 1e-3, 1.0))
    Fx, Fz = ds["Fx"].values, ds["Fz"].values
    fx_error, fz_error = np.zeros(Fx.shape), np.zeros(Fz.shape)
    fx_error[0, 1, 1] = 0.02 * Fx[0, 1, 1]  # Bi = 64: s = alpha_1 64e-3 < beta
    fz_error[0, 1, 2] = 0.01 * Fz[0, 1, 2]  # Bi = 64, delta = 1: plastic
    fz_error[0, 0, 0] = 0.03 * Fz[0, 0, 0]  # Bi < 1
    ds["Fx_error"] = (ds["Fx"].dims, fx_error)
    ds["Fz_error"] = (ds["Fz"].dims, fz_error)
    F = np.hypot(Fx, Fz)
    viscous, window, plastic = (shipped.largest_error_bars(ds)[r] for r in shipped.REGIMES)
    assert viscous == (pytest.approx(0.03 * abs(Fz[0, 0, 0]) / F[0, 0, 0]), (1.0, 0.25, 0.0))
    assert window == (pytest.approx(0.02 * abs(Fx[0, 1, 1]) / F[0, 1, 1]), (1.0, 64.0, 1e-3))
    assert plastic == (pytest.approx(0.01 * abs(Fz[0, 1, 2]) / F[0, 1, 2]), (1.0, 64.0, 1.0))
