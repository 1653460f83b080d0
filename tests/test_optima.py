"""The optimal gaits shipped with vpswim (vpswim.optima): current, complete, and true.

The shipped optima stand in for the optimise jobs of the quick path, so they must be what
those jobs compute: recorded against the current optimiser code and the shipped table, one
for each job of config.yaml, each efficiency true of its gait, and a search re-run from
scratch landing on the shipped optimum.
"""

from __future__ import annotations

from pathlib import Path

import netCDF4
import numpy as np
import pytest

from vpswim import optima
from vpswim._checks import ParameterError
from vpswim.io import read_netcdf
from vpswim.optimise import optimise
from vpswim.swimmer import swim
from vpswim.waveforms import Fourier
from vpswim.workflow.config import check_config, read_config_file

ROOT = Path(__file__).resolve().parents[1]
FILES = sorted(optima.OPTIMA.glob("*.nc"))

pytestmark = pytest.mark.skipif(not FILES, reason="no optima shipped in src/vpswim/data/optima")


@pytest.fixture(scope="module")
def table():
    from vpswim.shipped import load_shipped

    return load_shipped()


@pytest.fixture(scope="module")
def law(table):
    from vpswim.table import ForceTable

    return ForceTable(table)


def _record(path: Path):
    return read_netcdf(path)


def test_shipped_optima_are_current(table):
    """Recorded against this optimiser's code and the shipped table's values: an edit to
    the optimiser's import closure (or a new table) makes them stale, and this fails until
    they are recomputed and shipped (`vpswim optima ship results/optimise`)."""
    fingerprint = optima.table_fingerprint(table)
    for path in FILES:
        key = optima.key_of(_record(path).attrs)
        assert key is not None, path.name
        assert key["optimiser_revision"] == optima.optimiser_revision(), path.name
        assert key["table_fingerprint"] == fingerprint, path.name


def test_shipped_optima_cover_the_default_config():
    """Every optimise job of config.yaml finds its shipped optimum over the shipped table
    (so the quick path searches none), and nothing else is shipped."""
    from vpswim.shipped import shipped_path

    opt = check_config(read_config_file(ROOT / "config.yaml"))["optimise"]
    cases = {(n, B_s): {**opt, "n": n, "B_s": B_s} for n in opt["n"] for B_s in opt["B_s"]}
    found = optima.shipped_jobs(cases, shipped_path())
    assert set(found) == set(cases)
    assert sorted(found.values()) == FILES
    for (n, B_s), path in found.items():
        assert optima.key_of(_record(path).attrs)["n"] == n and _record(path).attrs["B_s"] == B_s


def test_each_shipped_efficiency_is_true_of_its_gait(law):
    """The stored W_s and eta (2.19, 2.21) are those of the stored gait X = a sum b_j
    sin(2 pi (2j-1) zeta), re-solved by vpswim.swimmer.swim over the shipped table."""
    for path in FILES:
        ds = _record(path)
        gait = Fourier(amplitude=float(ds["a"]), coefficients=tuple(map(float, ds["b"].values)))
        res = swim(gait, float(ds.attrs["n"]), float(ds.attrs["B_s"]), law)
        assert res.converged, path.name
        assert res.W_s == pytest.approx(float(ds["W_s"]), rel=1e-9, abs=1e-12), path.name
        assert res.eta == pytest.approx(float(ds["eta"]), rel=1e-9), path.name


@pytest.mark.slow
def test_the_cheapest_shipped_optimum_is_found_again(law):
    """The search re-run from scratch (the cheapest shipped job, by its recorded wall time)
    reaches the shipped efficiency to within the spread of its two polished starts (the
    optimiser's own measure of reproducibility) plus 1e-6."""
    path = min(FILES, key=lambda p: float(_record(p)["seconds"]))
    ds = _record(path)
    a = ds.attrs
    opt = optimise(float(a["n"]), float(a["B_s"]), law, modes=int(a["modes"]), rho=float(a["rho"]),
                   wavelength_over_radius=float(a["wavelength_over_radius"]))
    tol = float(ds["spread"]) + 1e-6 * float(ds["eta"])
    assert abs(opt.eta - float(ds["eta"])) <= tol, (path.name, opt.eta, float(ds["eta"]))
    assert opt.a == pytest.approx(float(ds["a"]), rel=1e-3), path.name


def test_a_job_with_another_key_finds_no_shipped_optimum(table):
    key = optima.key_of(_record(FILES[0]).attrs)
    assert optima.find(key) == FILES[0]
    for change in ({"modes": key["modes"] + 1}, {"B_s": key["B_s"] * (1 + 1e-12)},
                   {"table_fingerprint": "0" * 16}, {"optimiser_revision": "f" * 16}):
        assert optima.find({**key, **change}) is None, change


def test_ship_refuses_an_optimum_of_another_table_and_leaves_the_destination(table, tmp_path):
    run, dest = tmp_path / "optimise", tmp_path / "dest"
    run.mkdir()
    dest.mkdir()
    (dest / "old.nc").write_bytes(FILES[0].read_bytes())
    for path in FILES[:2]:
        (run / path.name).write_bytes(path.read_bytes())
    with netCDF4.Dataset(run / FILES[1].name, "a") as nc:
        nc.setncattr("table_fingerprint", "0" * 16)
    with pytest.raises(ParameterError, match=f"{FILES[1].name}: stale table_fingerprint "):
        optima.ship(run, table, dest)
    assert [p.name for p in dest.iterdir()] == ["old.nc"]
    (run / FILES[1].name).unlink()
    shipped = optima.ship(run, table, dest)
    assert [p.name for p in shipped] == [FILES[0].name]
    assert sorted(p.name for p in dest.iterdir()) == [FILES[0].name]
    assert np.array_equal(read_netcdf(shipped[0])["b"], read_netcdf(FILES[0])["b"])
