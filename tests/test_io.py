"""Atomic NetCDF writes, reads with clear errors, provenance (vpswim.io)."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import textwrap
from datetime import UTC, datetime

import numpy as np
import pytest
import xarray as xr

import vpswim
from vpswim import ParameterError
from vpswim.io import (
    _git_hash,
    provenance,
    read_netcdf,
    read_netcdf_variables,
    write_netcdf_atomic,
)


def _dataset(value: float) -> xr.Dataset:
    ds = xr.Dataset({"x": (("i",), np.full(50, value))}, coords={"i": np.arange(50)})
    ds["x"].attrs.update(long_name="a test variable", units="1")
    ds.attrs.update(title="test", config=json.dumps({"value": value}))
    return ds


def test_round_trip_keeps_values_and_attributes(tmp_path):
    ds = _dataset(2.5)
    path = write_netcdf_atomic(ds, tmp_path / "sub" / "a.nc")
    back = read_netcdf(path)
    xr.testing.assert_identical(back, ds)
    assert os.listdir(tmp_path / "sub") == ["a.nc"]
    umask = os.umask(0)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask  # not mkstemp's private 0600


def test_read_loads_everything_and_closes(tmp_path):
    path = write_netcdf_atomic(_dataset(1.0), tmp_path / "a.nc")
    back = read_netcdf(path)
    path.write_bytes(b"garbage")  # a lazily-read file would now fail or return garbage
    np.testing.assert_array_equal(back["x"].values, 1.0)


def test_failure_mid_write_leaves_old_file_and_no_temp(tmp_path, monkeypatch):
    path = write_netcdf_atomic(_dataset(1.0), tmp_path / "a.nc")

    def half_write(self, target, *args, **kwargs):
        with open(target, "wb") as fh:
            fh.write(b"\x89HDF\r\n\x1a\n" + b"\0" * 100)  # a truncated file
        raise OSError("disk full")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", half_write)
    with pytest.raises(OSError, match="disk full"):
        write_netcdf_atomic(_dataset(2.0), path)
    monkeypatch.undo()
    assert os.listdir(tmp_path) == ["a.nc"]
    np.testing.assert_array_equal(read_netcdf(path)["x"].values, 1.0)


def test_failure_before_rename_leaves_old_file(tmp_path, monkeypatch):
    path = write_netcdf_atomic(_dataset(1.0), tmp_path / "a.nc")

    def refuse(src, dst):
        raise PermissionError("no")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(PermissionError):
        write_netcdf_atomic(_dataset(2.0), path)
    monkeypatch.undo()
    assert os.listdir(tmp_path) == ["a.nc"]
    np.testing.assert_array_equal(read_netcdf(path)["x"].values, 1.0)


def test_sigkill_mid_write_leaves_old_file_intact(tmp_path):
    """A process killed while writing: the destination is still the complete old file."""
    path = write_netcdf_atomic(_dataset(1.0), tmp_path / "a.nc")
    script = textwrap.dedent(f"""
        import os, signal
        import numpy as np, xarray as xr
        from vpswim.io import write_netcdf_atomic
        real = xr.Dataset.to_netcdf
        def dying(self, target, *a, **k):
            real(self, target, *a, **k)
            with open(target, "r+b") as fh:
                fh.truncate(200)
            os.kill(os.getpid(), signal.SIGKILL)
        xr.Dataset.to_netcdf = dying
        ds = xr.Dataset({{"x": (("i",), np.full(50, 2.0))}}, coords={{"i": np.arange(50)}})
        write_netcdf_atomic(ds, {str(path)!r})
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True)
    assert proc.returncode == -9
    np.testing.assert_array_equal(read_netcdf(path)["x"].values, 1.0)
    leftovers = [f for f in os.listdir(tmp_path) if f != "a.nc"]
    assert all(re.fullmatch(r"\.a\.nc\..*\.tmp", f) for f in leftovers)


@pytest.mark.parametrize("read", [read_netcdf, read_netcdf_variables])
def test_read_missing_or_unreadable_raises_parameter_error(tmp_path, read):
    with pytest.raises(ParameterError, match="does not exist"):
        read(tmp_path / "nope.nc")
    bad = tmp_path / "bad.nc"
    bad.write_text("not a netcdf file")
    with pytest.raises(ParameterError, match="unreadable") as info:
        read(bad)
    assert "\n" not in str(info.value)


def test_variables_without_xarray_are_xarrays_values(tmp_path):
    ds = xr.Dataset({"x": (("i", "j"), np.array([[1.5, np.nan], [np.nan, -2.0]])),
                     "flag": (("i",), np.array([1, 0], dtype=np.int8)),
                     "scaled": (("j",), np.array([0.25, np.nan]))}, coords={"i": [3.0, 4.0]})
    ds["scaled"].encoding.update(dtype="int16", scale_factor=0.25, _FillValue=-1)
    path = write_netcdf_atomic(ds, tmp_path / "v.nc")
    via_xarray, plain = read_netcdf(path), read_netcdf_variables(path)
    assert set(plain.variables) == set(via_xarray.variables) == {"x", "flag", "scaled", "i"}
    for name, var in via_xarray.variables.items():
        assert plain[name].dims == var.dims
        assert plain[name].values.dtype == var.values.dtype
        np.testing.assert_array_equal(plain[name].values, var.values)


def test_provenance_fields():
    cfg = {"grid": {"Bi": [0.1, 1.0]}, "method": "alg2"}
    before = datetime.now(UTC).replace(microsecond=0)
    prov = provenance(cfg)
    assert set(prov) == {"vpswim_version", "git_hash", "config", "created"}
    assert prov["vpswim_version"] == vpswim.__version__
    assert json.loads(prov["config"]) == cfg
    created = datetime.fromisoformat(prov["created"])
    assert created.tzinfo is not None and before <= created <= datetime.now(UTC)
    assert re.fullmatch(r"[0-9a-f]{40}(-dirty)?|unknown", prov["git_hash"])
    assert json.loads(provenance(None)["config"]) == {}


def test_git_hash_outside_a_checkout_is_unknown(tmp_path):
    assert _git_hash(tmp_path) == "unknown"


def _mode(path) -> int:
    return os.stat(path).st_mode & 0o777


@pytest.mark.parametrize("umask", [0o022, 0o027, 0o077])
def test_every_writer_gives_the_usual_permissions(tmp_path, umask):
    """NetCDF, text (validation.md/.csv), copies and figures: 0666 less the umask, as a
    plain open() would make them (mkstemp alone makes 0600, unreadable to the group)."""
    from matplotlib.figure import Figure

    from vpswim.figures import save
    from vpswim.io import copy_atomic, write_text_atomic
    from vpswim.validation import write_text_atomic as report_writer

    old = os.umask(umask)
    try:
        paths = [write_netcdf_atomic(_dataset(1.0), tmp_path / "a.nc"),
                 write_text_atomic("x\n", tmp_path / "a.md"),
                 report_writer("x\n", tmp_path / "validation.csv"),
                 copy_atomic(tmp_path / "a.nc", tmp_path / "copy" / "b.nc")]
        save(Figure(figsize=(1, 1)), tmp_path / "fig.pdf", tmp_path / "fig.png")
        paths += [tmp_path / "fig.pdf", tmp_path / "fig.png"]
    finally:
        os.umask(old)
    assert {p.name: _mode(p) for p in paths} == {p.name: 0o666 & ~umask for p in paths}
    assert not list(tmp_path.rglob("*.tmp"))


def test_text_and_copy_writes_are_atomic(tmp_path, monkeypatch):
    from vpswim.io import copy_atomic, write_text_atomic

    path = write_text_atomic("old\n", tmp_path / "a.md")

    def refuse(src, dst):
        raise PermissionError("no")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(PermissionError):
        write_text_atomic("new\n", path)
    with pytest.raises(PermissionError):
        copy_atomic(path, tmp_path / "b.md")
    monkeypatch.undo()
    assert os.listdir(tmp_path) == ["a.md"] and path.read_text() == "old\n"
