"""The workflow's grid expansion: value lists, file-name tokens, points, paths, targets."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from vpswim._checks import ParameterError
from vpswim.workflow import grids as wc
from vpswim.workflow.config import check_config, read_config_file

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = read_config_file(ROOT / "config.yaml")
COARSE = read_config_file(ROOT / "config" / "coarse.yaml")


def test_token_round_trips_exactly():
    values = [0.0, 1.0, 1024.0, math.pi / 2, 1e-6, *(2.0 ** (k / 2) for k in range(-20, 27))]
    values += list(np.geomspace(1e-6, 0.2, 16))
    tokens = [wc.token(v) for v in values]
    assert [float(t) for t in tokens] == values
    assert wc.token(1024.0) == "1024" and wc.token(0.5) == "0.5" and wc.token(0.0) == "0"
    assert len(set(tokens)) == len(set(values))
    assert all("/" not in t and " " not in t for t in tokens)


def test_default_bi_grid_contains_the_figure_values():
    Bi = wc.bi_values(DEFAULT["grid"]["Bi"])
    assert len(Bi) == 47 and Bi[0] == 2.0**-10 and Bi[-1] == 2.0**13
    assert np.all(np.diff(Bi) > 0)
    assert np.allclose(np.diff(np.log2(Bi)), 0.5, rtol=0, atol=1e-12)
    needed = [4.0**-j for j in range(2, 6)]  # figure 2(d)
    needed += [2.0 ** (j + n) for n in (0.5, 1, 2) for j in range(3, 11)]  # figures 8, 9
    assert set(needed) <= set(Bi)  # exactly, not just nearby


def test_bi_extra_values_are_merged():
    spec = {"log2_min": 0, "log2_max": 2, "log2_step": 1, "extra": [3.0, 2.0]}
    assert wc.bi_values(spec) == [1.0, 2.0, 3.0, 4.0]


def test_default_delta_grid():
    delta = wc.delta_values(DEFAULT["grid"]["delta"])
    assert delta[0] == 0.0 and delta[-1] == math.pi / 2
    assert np.all(np.diff(delta) > 0)
    assert 25 <= len(delta) <= 35
    w = DEFAULT["grid"]["delta"]["window"]
    window = np.geomspace(w["min"], w["max"], w["count"])
    assert set(window) <= set(delta)
    assert window[0] <= 1e-5 and window[-1] >= 0.1  # the reorientation window of (2.9)
    for f in DEFAULT["fields"]["two_delta_over_pi"]:  # figure 9's angles, exactly
        assert f * math.pi / 2 in delta


def test_delta_linear_part_reaches_half_pi_evenly():
    spec = {"zero": False, "window": {"min": 0.01, "max": 0.1, "count": 2},
            "linear": {"count": 4}}
    delta = wc.delta_values(spec)
    assert delta[:2] == [0.01, 0.1]
    assert np.allclose(np.diff(delta[1:]), (math.pi / 2 - 0.1) / 4)
    assert delta[-1] == math.pi / 2


def test_a_values_merge_near_duplicates_and_keep_extras_exact():
    spec = {"linear": {"min": 0.01, "max": 0.3, "count": 59}, "extra": [0.05, 0.1]}
    a = wc.a_values(spec)
    assert len(a) == 59 and 0.05 in a and 0.1 in a
    assert np.all(np.diff(a) > 0)


def test_points_paths_and_field_cases():
    config = check_config(COARSE)
    pts = wc.points(config)
    grid = config["grid"]
    assert len(pts) == len(grid["n"]) * len(wc.bi_values(grid["Bi"])) * len(
        wc.delta_values(grid["delta"]))
    paths = {wc.point_path(*p, "conic", "coarse") for p in pts}
    assert len(paths) == len(pts)
    assert (wc.point_path(1.0, 1024.0, 0.0, "conic", "default")
            == "results/points/conic-default/n1/Bi1024/delta0.nc")
    rows = wc.rows(config)
    assert len(rows) == len(grid["n"]) * len(wc.bi_values(grid["Bi"]))
    assert [p[:2] for p in pts] == [r for r in rows for _ in wc.delta_values(grid["delta"])]
    assert wc.row_path(0.5, 2.0**0.5) == "results/rows/n0.5/Bi1.4142135623730951.nc"
    cases = wc.field_cases(config)
    assert len(cases) == len(config["fields"]["two_delta_over_pi"])
    for n, Bi, delta in cases.values():
        assert (n, Bi) == (config["fields"]["n"], config["fields"]["Bi"])
        assert 0 <= delta <= math.pi / 2


def test_figure_data_expands_prefixes_and_names_missing_sweeps():
    config = check_config(COARSE)
    data = wc.figure_data(config, ("table", "sweep_square_*", "sweep_sine"))
    assert data["table"] == "results/staged/table.nc" == wc.staged(wc.TABLE)
    assert data["sweep_sine"] == "results/staged/sweeps/sine.nc"
    squares = [k for k in data if k.startswith("sweep_square_")]
    assert squares and len(squares) == sum(k.startswith("square_") for k in config["sweeps"])
    fields = wc.figure_data(config, ("fields_*",))
    assert len(fields) == len(config["fields"]["two_delta_over_pi"])
    with pytest.raises(ParameterError, match="sweep_triangle"):
        wc.figure_data(config, ("sweep_triangle",))


def test_figure_targets():
    config = check_config({**COARSE, "figures": [9, 2]})
    assert wc.figure_targets(config) == ["results/figures/fig2.pdf", "results/figures/fig2.png",
                                         "results/figures/fig9.pdf", "results/figures/fig9.png"]


def test_sweep_spec_is_expanded():
    config = check_config(COARSE)
    spec = wc.sweep_spec(config, "square_4")
    assert spec["waveform"] == "square" and spec["waveform_params"] == {"sharpness": 4}
    assert spec["n"] == [1.0] and spec["B_s"] == [5.0, 50.0, 1000.0]
    assert spec["a"] == wc.a_values(COARSE["sweeps"]["square_4"]["a"])
    assert spec["force_law"] == "table"




def test_data_targets_are_rows_staged_and_published_products_and_fields():
    config = check_config(COARSE)
    targets = wc.data_targets(config)
    sweeps = [f"results/sweeps/{k}.nc" for k in config["sweeps"]]
    expected = {wc.row_path(*r) for r in wc.rows(config)} | {wc.TABLE, wc.staged(wc.TABLE)}
    expected |= {*sweeps, *map(wc.staged, sweeps)}
    expected |= {f"results/fields/{k}.nc" for k in wc.field_cases(config)}
    assert set(targets) == expected and len(targets) == len(expected)
