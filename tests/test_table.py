"""The force-table and field-file schemas, point records and their assembly
(vpswim.table.schema, vpswim.table.records)."""

from __future__ import annotations

import json
import random

import numpy as np
import pytest
import xarray as xr
from synthetic import (
    synthetic_r_yield,
    synthetic_solution,
    synthetic_table,
)

from vpswim.io import read_netcdf, write_netcdf_atomic
from vpswim.table import (
    SCHEMA,
    THETA_Y,
    TableError,
    assemble_table,
    fields_record,
    point_record,
    validate_table,
)

# --------------------------------------------------------------------------- schema


def test_round_trip_same_values_and_attributes(tmp_path):
    ds = synthetic_table(n_values=[0.5, 1.0], Bi_values=[0.1, 1.0, 10.0],
                         attrs={"config": json.dumps({"a": 1})})
    back = read_netcdf(write_netcdf_atomic(ds, tmp_path / "table.nc"))
    validate_table(back)
    xr.testing.assert_identical(back, ds)
    assert back["converged"].dtype == np.int8
    for name, (_, long_name, units) in SCHEMA.items():
        assert back[name].attrs["long_name"] == long_name and back[name].attrs["units"] == units
    assert back.attrs["Conventions"] == "CF-1.10"


def _broken(kind: str) -> xr.Dataset:
    ds = synthetic_table(n_values=[1.0], Bi_values=[0.1, 1.0, 10.0])
    if kind == "missing":
        return ds.drop_vars("energy_gap")
    if kind == "dims":
        return ds.assign(Fx=ds["Fx"].transpose("delta", "Bi", "n"))
    if kind == "order":
        return ds.isel(Bi=[0, 2, 1])
    if kind == "delta":
        return ds.assign_coords(delta=ds["delta"].values * 1.5)
    raise AssertionError(kind)


@pytest.mark.parametrize(
    ("kind", "words"),
    [("missing", "energy_gap"), ("dims", "'Fx' has dims"), ("order", "'Bi'"),
     ("delta", "[0, pi/2]")],
)
def test_validate_rejects_wrong_schema(kind, words):
    with pytest.raises(TableError) as info:
        validate_table(_broken(kind))
    assert words in str(info.value) and "\n" not in str(info.value)
    assert isinstance(info.value, ValueError)


# --------------------------------------------------------------------------- records


def test_point_record_from_a_hand_built_solution():
    sol = synthetic_solution(1.0, 2.0, 0.3)
    rec = point_record(sol)
    validate_table(rec)
    assert dict(rec.sizes) == {"n": 1, "Bi": 1, "delta": 1, "theta": THETA_Y.size}
    assert (rec["n"].item(), rec["Bi"].item(), rec["delta"].item()) == (1.0, 2.0, 0.3)
    for name in ("Fx", "Fz", "D", "energy_gap", "iterations", "seconds"):
        assert rec[name].item() == getattr(sol, name)
    assert rec["converged"].dtype == np.int8 and rec["converged"].item() == 1
    assert rec["R_outer"].item() == sol.grid["R"]
    # r_yield is sampled on THETA_Y whatever the fields' azimuths (17 here): stored as is
    np.testing.assert_array_equal(rec["r_yield"].values.ravel(), sol.r_yield)
    np.testing.assert_allclose(sol.r_yield, synthetic_r_yield(0.3, 1.0, 2.0))
    assert json.loads(rec.attrs["grid"])["n_theta"] == 17 and rec.attrs["method"] == "synthetic"


def test_point_record_rejects_r_yield_off_theta_y():
    sol = synthetic_solution(1.0, 2.0, 0.3)
    sol.r_yield = sol.r_yield[::2]
    with pytest.raises(TableError, match="THETA_Y"):
        point_record(sol)


def _records(n_values, Bi_values, delta_values, bad=None):
    recs = [point_record(synthetic_solution(n, Bi, d, converged=(n, Bi, d) != bad))
            for n in n_values for Bi in Bi_values for d in delta_values]
    random.Random(0).shuffle(recs)
    return recs


GRID = ([0.5, 2.0], [0.25, 4.0, 64.0], [0.0, 0.01, 0.7, np.pi / 2])


def test_assemble_table_rebuilds_the_rectangular_table():
    ds = assemble_table(_records(*GRID), config={"k": 1}, resolution="coarse")
    validate_table(ds)
    ref = synthetic_table(*GRID)
    for name in ("Fx", "Fz", "D", "converged", "iterations", "seconds", "R_outer"):
        np.testing.assert_array_equal(ds[name].values, ref[name].values, err_msg=name)
    np.testing.assert_allclose(ds["r_yield"].values, ref["r_yield"].values)
    assert ds.attrs["method"] == "synthetic" and ds.attrs["resolution"] == "coarse"
    assert json.loads(ds.attrs["config"]) == {"k": 1}
    assert {"vpswim_version", "git_hash", "created"} <= set(ds.attrs)


def test_assemble_table_names_a_missing_point():
    recs = [r for r in _records(*GRID)
            if not (r["n"].item() == 2.0 and r["Bi"].item() == 4.0 and r["delta"].item() == 0.7)]
    with pytest.raises(TableError, match=r"\(2, 4, 0\.7\) is missing"):
        assemble_table(recs)


def test_assemble_table_names_an_unconverged_point():
    with pytest.raises(TableError, match=r"\(0\.5, 64, 0\.01\) did not converge"):
        assemble_table(_records(*GRID, bad=(0.5, 64.0, 0.01)))


def test_fields_record_round_trip(tmp_path):
    sol = synthetic_solution(1.0, 1024.0, 0.05)
    ds = read_netcdf(write_netcdf_atomic(fields_record(sol), tmp_path / "f.nc"))
    assert dict(ds.sizes) == {"r": sol.r.size, "theta": sol.theta.size, "theta_y": THETA_Y.size}
    for name in ("u", "v", "w", "gammadot", "tau"):
        assert ds[name].dims == ("r", "theta")
        np.testing.assert_array_equal(ds[name].values, getattr(sol, name))
        assert ds[name].attrs["units"] == "1" and ds[name].attrs["long_name"]
    np.testing.assert_array_equal(ds["r_yield"].values, sol.r_yield)
    assert ds.attrs["delta"] == 0.05 and ds.attrs["Fx"] == sol.Fx and ds.attrs["converged"] == 1
    assert ds.attrs["method"] == "synthetic" and "git_hash" in ds.attrs
