"""The checks the Snakefile makes before the DAG: a damaged product is set aside (and so
made again by a plain run); an intact one, or a text file, is left alone."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from vpswim.figures import save
from vpswim.io import write_netcdf_atomic, write_text_atomic
from vpswim.workflow import heal


def _products(tmp_path):
    nc = write_netcdf_atomic(xr.Dataset({"x": ("i", np.arange(100.0))}), tmp_path / "t.nc")
    save(Figure(figsize=(1, 1)), tmp_path / "f.pdf", tmp_path / "f.png")
    md = write_text_atomic("# report\n", tmp_path / "v.md")
    return [nc, tmp_path / "f.pdf", tmp_path / "f.png", md]


def test_intact_files_are_left_alone(tmp_path):
    paths = _products(tmp_path)
    assert all(heal.damage(p) is None for p in paths)
    assert heal.set_aside_damaged([*paths, tmp_path / "missing.nc"]) == []
    assert all(p.is_file() for p in paths)


def test_truncated_products_are_set_aside(tmp_path):
    paths = _products(tmp_path)
    for p in paths:
        data = p.read_bytes()
        p.write_bytes(data[: len(data) // 2])
    lines = heal.set_aside_damaged(paths)
    nc, pdf, png, md = paths
    assert len(lines) == 3 and md.is_file()  # a text file is not checked
    for p in (nc, pdf, png):
        assert not p.exists() and p.with_name(p.name + heal.SET_ASIDE).is_file()
    assert "t.nc set aside as t.nc.bad and made again: NetCDF file" in lines[0]
    assert lines[1].endswith("f.pdf is not a complete PDF file")
    assert lines[2].endswith("f.png is not a complete PNG file")


def test_an_empty_file_is_damaged(tmp_path):
    for name in ("e.nc", "e.pdf", "e.png"):
        (tmp_path / name).write_bytes(b"")
        assert heal.damage(tmp_path / name) is not None
