"""The workflow configuration: strict reading, the shipped schema, one-line messages for
every bad value (key, value, allowed range), before any job."""

from __future__ import annotations

import copy
import math
import subprocess
from pathlib import Path

import pytest

from vpswim._checks import ParameterError
from vpswim.workflow import config as wc

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = wc.read_config_file(ROOT / "config.yaml")
COARSE = wc.read_config_file(ROOT / "config" / "coarse.yaml")


def test_schema_is_package_data_and_the_only_copy():
    import vpswim.workflow

    assert wc.SCHEMA_PATH == Path(vpswim.workflow.__file__).with_name("config.schema.yaml")
    pyproject = (ROOT / "pyproject.toml").read_text()
    assert '"vpswim.workflow" = ["config.schema.yaml"]' in pyproject
    tracked = subprocess.run(["git", "ls-files", "*config.schema.yaml"], cwd=ROOT,
                             capture_output=True, text=True).stdout.split()
    assert tracked in ([], ["src/vpswim/workflow/config.schema.yaml"])  # [] outside git
    assert "SCHEMA_PATH" in (ROOT / "Snakefile").read_text()


@pytest.mark.parametrize("config", [DEFAULT, COARSE], ids=["default", "coarse"])
def test_shipped_configs_are_valid(config):
    checked = wc.check_config(config)
    assert checked["figures"] == [2, 3, 4, 5, 6, 7, 8, 9]


def test_defaults_match_snakemake_validate():
    from snakemake.utils import validate

    minimal = copy.deepcopy(DEFAULT)
    for key in ("method", "resolution", "force_law", "figures"):
        minimal.pop(key)
    del minimal["grid"]["delta"]["zero"], minimal["sweeps"]["sine"]["a"]["extra"]
    ours = wc.check_config(minimal)
    validate(minimal, str(wc.SCHEMA_PATH))  # fills defaults in place
    assert ours == minimal
    assert ours["resolution"] == "default" and ours["grid"]["delta"]["zero"] is True
    assert ours["sweeps"]["sine"]["waveform_params"] == {}


def _set(config: dict, key: str, value) -> dict:
    out = copy.deepcopy(config)
    *parents, last = key.split(".")
    node = out
    for p in parents:
        node = node[int(p)] if isinstance(node, list) else node[p]
    if value is _DELETE:
        del node[last]
    elif isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return out


_DELETE = object()


@pytest.mark.parametrize(
    ("key", "value", "expected"),
    [
        ("grid.delta.window.min", -1, "grid.delta.window.min must be a number in (0, 1.5]"),
        ("grid.delta.window.count", 2.5, "grid.delta.window.count must be an integer in [1, 1000]"),
        ("grid.n.1", 5, "grid.n[1] must be a number in [0.2, 3]"),
        ("grid.Bi.log2_max", "big", "grid.Bi.log2_max must be a number in [-20, 16]"),
        ("resolution", "fine", "resolution must be one of coarse, default, paper or an integer"),
        ("method", "fem", "method must be one of conic, alg2"),
        ("force_law", "stokes", "force_law must be one of table, newtonian"),
        ("figures", [1], "figures[0] must be an integer in [2, 9]"),
        ("sweeps.sine.B_s", [-1], "sweeps.sine.B_s[0] must be a number in [0, 1e+06]"),
        ("sweeps.sine.a.log.max", 3, "sweeps.sine.a.log.max must be a number in (0, 2]"),
        ("grid.delta.extra", [2.0], "grid.delta.extra[0] must be a number in [0, 1.5708]"),
        ("fields.Bi", 0, "fields.Bi must be a number in (0, 65536]"),
        ("grid.Bi.log2_step", _DELETE, "grid.Bi.log2_step is required"),
        ("grid.Bi.base", 2, "grid.Bi.base is unknown"),
        ("sweeps.sine.n", [0.7], "sweeps.sine.n has [0.7] not in grid.n"),
        ("grid.Bi.log2_min", 14, "grid.Bi.log2_min must be <= grid.Bi.log2_max"),
        ("grid.delta.window.max", 1e-7, "grid.delta.window.min must be <= grid.delta.window.max"),
        ("sweeps.sine.a", {}, "sweeps.sine.a needs at least one of log, linear, extra"),
        # NaN passes every bound of a JSON Schema; each is refused by name
        ("fields.Bi", math.nan, "config key fields.Bi must be a number in (0, 65536]; got nan"),
        ("fields.n", math.nan, "config key fields.n must be a number in [0.2, 3]; got nan"),
        ("sweeps.sine.B_s.0", math.nan, "sweeps.sine.B_s[0] must be a number in [0, 1e+06]"),
        ("sweeps.sine.a.extra", [math.nan], "sweeps.sine.a.extra[0] must be a number in (0, 2]"),
        ("grid.delta.extra", [math.nan], "grid.delta.extra[0] must be a number in [0, 1.5708]"),
        ("grid.delta.window.min", math.nan, "grid.delta.window.min must be a number in (0, 1.5]"),
        ("grid.Bi.log2_step", math.inf, "grid.Bi.log2_step must be a number in (0, 36]; got inf"),
        ("grid.Bi.log2_min", -math.inf, "grid.Bi.log2_min must be a number in [-20, 16]"),
        ("grid.delta.window.count", 3.0, "grid.delta.window.count must be an integer in [1, 1000]"),
        ("resolution", 4096, "resolution must be one of coarse, default, paper or an integer in "
                             "[4, 256]; got 4096"),
        # the waveforms, against vpswim.waveforms
        ("sweeps.sine.waveform", "zigzag", "config key sweeps.sine.waveform must be one of sine, "
                                           "sawtooth, square, fourier; got 'zigzag'"),
        ("sweeps.square_4.waveform_params", {"sharpnes": 4},
         "config key sweeps.square_4.waveform_params.sharpnes is unknown; waveform square takes "
         "sharpness"),
        ("sweeps.square_4.waveform_params.sharpness", -4,
         "config key sweeps.square_4.waveform_params.sharpness must lie in (0, 100]; got -4"),
        ("sweeps.sine.waveform_params", {"sharpness": 2},
         "sweeps.sine.waveform_params.sharpness is unknown; waveform sine takes no parameters"),
        # grids of a sane size, said with the count they would make
        ("grid.Bi.log2_step", 1e-6, "config key grid.Bi.log2_step = 1e-06 makes 23000001 Bi "
                                    "values from 2^-10 to 2^13; at most 100000 are allowed"),
        ("grid.delta.window.count", 1, "config key grid.delta.window.count = 1 makes the window "
                                       "its min (1e-06) alone"),
    ],
)
def test_bad_values_name_the_key_and_range(key, value, expected):
    config = _set(DEFAULT, key, value)
    config["sweeps"]["square_4"]["waveform_params"] = dict(
        config["sweeps"]["square_4"]["waveform_params"])
    with pytest.raises(ParameterError) as err:
        wc.check_config(config)
    message = str(err.value)
    assert expected in message
    assert "\n" not in message


def test_bad_sweep_name_is_named():
    config = copy.deepcopy(COARSE)
    config["sweeps"]["9bad"] = config["sweeps"]["sine"]
    with pytest.raises(ParameterError, match=r"sweeps\.9bad"):
        wc.check_config(config)


def test_newtonian_sweeps_need_n_1_and_no_yield_stress():
    with pytest.raises(ParameterError, match="sweeps.sine.n must be"):
        wc.check_config({**COARSE, "force_law": "newtonian"})
    config = copy.deepcopy(COARSE)
    config["sweeps"] = {"saw": config["sweeps"]["sawtooth"]}
    with pytest.raises(ParameterError, match=r"sweeps\.saw\.B_s must be \[0\] with force_law: "
                                             r"newtonian \(the Newtonian law \(2\.7\) has no "
                                             r"yield stress\); got \[5, 50, 1000\]"):
        wc.check_config({**config, "force_law": "newtonian"})
    config["sweeps"]["saw"]["B_s"] = [0]
    wc.check_config({**config, "force_law": "newtonian"})


def test_a_one_point_window_is_accepted_when_min_is_max():
    config = _set(_set(DEFAULT, "grid.delta.window.count", 1), "grid.delta.window.max", 1e-6)
    wc.check_config(config)


def test_the_grid_limit_holds_just_below_it():
    spec = {"log2_min": -20, "log2_max": 16, "log2_step": 36 / (wc.MAX_GRID_POINTS - 1)}
    wc.check_config(_set(DEFAULT, "grid.Bi", spec))
    spec["log2_step"] = 36 / wc.MAX_GRID_POINTS
    with pytest.raises(ParameterError, match=f"makes {wc.MAX_GRID_POINTS + 1} Bi values"):
        wc.check_config(_set(DEFAULT, "grid.Bi", spec))


# --------------------------------------------------------------------------- reading
def test_duplicate_key_is_refused_naming_file_and_line(tmp_path):
    path = tmp_path / "dup.yaml"
    path.write_text("method: conic\ngrid:\n  n: [1]\n  n: [2]\n")
    with pytest.raises(ParameterError) as err:
        wc.read_config_file(path)
    assert str(err.value) == (f"config file {str(path)!r}, line 4, column 3: key 'n' given "
                              "twice (first on line 3)")


def test_syntax_error_names_file_and_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("method: conic\ngrid: {n: [1, 2}\nfields: 1\n")
    with pytest.raises(ParameterError) as err:
        wc.read_config_file(path)
    message = str(err.value)
    assert message.startswith(f"config file {str(path)!r}, line 2, column ") and "\n" not in message


@pytest.mark.parametrize(("text", "expected"), [("- 1\n- 2\n", "must hold a mapping of keys"),
                                                ("", "must hold a mapping of keys")])
def test_a_config_file_must_be_a_mapping(tmp_path, text, expected):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    with pytest.raises(ParameterError, match=expected):
        wc.read_config_file(path)


def test_missing_config_file_is_named(tmp_path):
    with pytest.raises(ParameterError, match="nope.yaml' cannot be read"):
        wc.read_config_file(tmp_path / "nope.yaml")


def test_shipped_configs_read_strictly_as_yaml_reads_them():
    import yaml

    for path in (ROOT / "config.yaml", ROOT / "config" / "coarse.yaml"):
        assert wc.read_config_file(path) == yaml.safe_load(path.read_text())


def test_schema_range_feeds_require_range():
    assert wc.schema_range("bingham") == (0, 65536, True, False)
    assert wc.schema_range("base_resolution") == (4, 256, False, False)
