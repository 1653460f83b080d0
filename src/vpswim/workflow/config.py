"""The workflow configuration: reading and validation, one line per bad value.

A config file is read strictly (:func:`read_config_file`: a syntax error or a key given
twice names the file and line) and checked (:func:`check_config`) against the schema
shipped with the package, :data:`SCHEMA_PATH` (the one file ``snakemake.utils.validate``
uses too), with NaN and infinities refused wherever a number is expected, then across
keys: ordered ranges, the waveforms and their parameters against
:mod:`vpswim.waveforms`, grids of a sane size. Every message names the key (dotted
path), its value and what it accepts, so the Snakefile stops before any job runs.
"""

from __future__ import annotations

import copy
import functools
import math
import numbers
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import yaml

from vpswim._checks import ParameterError, require_choice, require_range
from vpswim.waveforms import WAVEFORMS, make_waveform, parameter_names
from vpswim.workflow.grids import bi_count

#: The schema shared by the Snakefile (``snakemake.utils.validate``) and :func:`check_config`.
SCHEMA_PATH = Path(__file__).with_name("config.schema.yaml")
#: Most values a Bi or delta grid may have (a larger one is a typo, e.g. a tiny log2_step).
MAX_GRID_POINTS = 100_000


# --------------------------------------------------------------------------- reading
class _StrictLoader(yaml.SafeLoader):
    """A YAML loader that refuses a mapping key given twice."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        self.flatten_mapping(node)
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {key!r} given twice (first on line {seen[key]})",
                    key_node.start_mark)
            seen[key] = line
        return super().construct_mapping(node, deep=deep)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG,
                              _StrictLoader.construct_mapping)


def read_config_file(path: str | Path) -> dict:
    """Read a YAML (or JSON) config file, refusing duplicate keys.

    Raises
    ------
    ParameterError
        One line naming the file and, for a syntax error or a duplicate key, the line.
    """
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ParameterError(f"config file {str(path)!r} cannot be read: "
                             f"{getattr(exc, 'strerror', None) or exc}") from None
    try:
        config = yaml.load(text, Loader=_StrictLoader)  # noqa: S506 (a SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f", line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        what = " ".join(str(p) for p in (exc.context, exc.problem) if p)
        raise ParameterError(f"config file {str(path)!r}{where}: {what}") from None
    except yaml.YAMLError as exc:
        raise ParameterError(f"config file {str(path)!r}: {exc}".replace("\n", " ")) from None
    if not isinstance(config, dict):
        raise ParameterError(f"config file {str(path)!r} must hold a mapping of keys; "
                             f"got {type(config).__name__}")
    return config


# --------------------------------------------------------------------------- validation
def load_schema(path: str | Path = SCHEMA_PATH) -> dict:
    """The JSON Schema (YAML) of the workflow configuration, a copy the caller may change."""
    return copy.deepcopy(_parsed_schema(str(path)))


@functools.cache
def _parsed_schema(path: str) -> dict:
    """The schema at ``path``, parsed once per process: the CLI reads eight ranges from it
    before it parses its arguments, and parsing dominates ``vpswim swim``'s start-up."""
    with open(path) as fh:
        return yaml.load(fh, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def schema_range(name: str) -> tuple[float | None, float | None, bool, bool]:
    """``(lo, hi, lo_open, hi_open)`` of the number ``$defs.<name>`` of the schema, for
    :func:`vpswim._checks.require_range` (the CLI checks its arguments with these)."""
    d = load_schema()["$defs"][name]
    lo = d.get("minimum", d.get("exclusiveMinimum"))
    hi = d.get("maximum", d.get("exclusiveMaximum"))
    return lo, hi, "exclusiveMinimum" in d, "exclusiveMaximum" in d


def check_config(config: Mapping, schema_path: str | Path = SCHEMA_PATH) -> dict:
    """Validate ``config`` and return a copy with the schema's defaults filled in.

    Numbers must be finite (a JSON Schema cannot say so: NaN passes every bound) and
    integers must be written as integers.

    Raises
    ------
    ParameterError
        One line naming the first bad key (dotted path), its value and its allowed range
        or choices.
    """
    import jsonschema

    schema = load_schema(schema_path)
    base = jsonschema.validators.validator_for(schema)
    checker = base.TYPE_CHECKER.redefine_many({"number": _is_finite_number,
                                               "integer": _is_integer})
    validator = jsonschema.validators.extend(base, type_checker=checker)(schema)
    errors = list(validator.iter_errors(config))
    if errors:
        raise ParameterError(_describe(min(errors, key=jsonschema.exceptions.relevance), schema))
    filled = _with_defaults(copy.deepcopy(dict(config)), schema, schema)
    _check_consistency(filled)
    return filled


def _is_finite_number(checker: Any, instance: Any) -> bool:
    return (isinstance(instance, numbers.Real) and not isinstance(instance, bool)
            and math.isfinite(instance))


def _is_integer(checker: Any, instance: Any) -> bool:
    return isinstance(instance, int) and not isinstance(instance, bool)


def _key(path: Iterable) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<config>"


def _allowed(schema: Mapping, root: Mapping) -> str:
    """Human description of what ``schema`` accepts (ranges, choices, alternatives)."""
    if "$ref" in schema:
        return _allowed(root["$defs"][schema["$ref"].rsplit("/", 1)[-1]], root)
    if "anyOf" in schema:
        return " or ".join(_allowed(s, root) for s in schema["anyOf"])
    if "enum" in schema:
        return "one of " + ", ".join(str(v) for v in schema["enum"])
    kind = {"integer": "an integer", "number": "a number", "boolean": "true or false",
            "string": "a string", "array": "a list", "object": "a mapping"}.get(
        schema.get("type", ""), "a value")
    lo = schema.get("minimum", schema.get("exclusiveMinimum"))
    hi = schema.get("maximum", schema.get("exclusiveMaximum"))
    if lo is None and hi is None:
        return kind
    left = "(" if lo is None or "exclusiveMinimum" in schema else "["
    right = ")" if hi is None or "exclusiveMaximum" in schema else "]"
    return f"{kind} in {left}{'-inf' if lo is None else f'{lo:g}'}, " \
           f"{'inf' if hi is None else f'{hi:g}'}{right}"


def _describe(error: Any, root: Mapping) -> str:
    """One line for a jsonschema ``ValidationError``: the dotted key and what it accepts."""
    key, kind, schema = _key(error.absolute_path), error.validator, error.schema
    if kind == "required":
        missing = [k for k in error.validator_value if k not in error.instance]
        return f"config key {_key([*error.absolute_path, missing[0]])} is required"
    if kind == "additionalProperties":
        unknown = sorted(set(error.instance) - set(schema.get("properties", {})))
        return (f"config key {_key([*error.absolute_path, unknown[0]])} is unknown; allowed "
                f"keys of {key}: {', '.join(schema.get('properties', {}))}")
    if "propertyNames" in error.absolute_schema_path:
        return (f"config key {_key([*error.absolute_path, error.instance])}: names must match "
                f"{schema['pattern']}")
    if kind in ("minItems", "uniqueItems", "pattern"):
        return f"config key {key}: {error.message}"
    return f"config key {key} must be {_allowed(schema, root)}; got {error.instance!r}"


def _with_defaults(instance: Any, schema: Mapping, root: Mapping) -> Any:
    """Fill ``default`` values of ``properties`` recursively (as snakemake.utils.validate)."""
    if "$ref" in schema:
        schema = root["$defs"][schema["$ref"].rsplit("/", 1)[-1]]
    if not isinstance(instance, dict):
        return instance
    for name, sub in schema.get("properties", {}).items():
        if name not in instance and "default" in sub:
            instance[name] = copy.deepcopy(sub["default"])
        if name in instance:
            _with_defaults(instance[name], sub, root)
    extra = schema.get("additionalProperties")
    if isinstance(extra, dict):
        for name in set(instance) - set(schema.get("properties", {})):
            _with_defaults(instance[name], extra, root)
    return instance


def _check_consistency(config: Mapping) -> None:
    """Checks across keys that a JSON Schema cannot express."""
    grid = config["grid"]
    _check_bi_grid(grid["Bi"])
    _check_delta_grid(grid["delta"])
    for name, sweep in config["sweeps"].items():
        _check_waveform(f"sweeps.{name}", sweep["waveform"], sweep["waveform_params"])
        a = sweep["a"]
        if not (a.get("log") or a.get("linear") or a.get("extra")):
            raise ParameterError(f"config key sweeps.{name}.a needs at least one of log, "
                                 "linear, extra")
        for part in ("log", "linear"):
            if part in a:
                _ordered(f"sweeps.{name}.a.{part}.min", a[part]["min"],
                         f"sweeps.{name}.a.{part}.max", a[part]["max"])
        if config["force_law"] == "table":
            missing = set(sweep["n"]) - set(grid["n"])
            if missing:
                raise ParameterError(
                    f"config key sweeps.{name}.n has {sorted(missing)} not in grid.n "
                    f"{sorted(grid['n'])} (force_law: table needs tabulated n)")
        if config["force_law"] == "newtonian":
            if set(sweep["n"]) != {1}:
                raise ParameterError(f"config key sweeps.{name}.n must be [1] with "
                                     f"force_law: newtonian (2.7); got {sweep['n']}")
            if any(b != 0 for b in sweep["B_s"]):
                raise ParameterError(
                    f"config key sweeps.{name}.B_s must be [0] with force_law: newtonian "
                    f"(the Newtonian law (2.7) has no yield stress); got {sweep['B_s']}")


def _check_bi_grid(spec: Mapping) -> None:
    _ordered("grid.Bi.log2_min", spec["log2_min"], "grid.Bi.log2_max", spec["log2_max"])
    count = bi_count(spec) + len(spec["extra"])
    if count > MAX_GRID_POINTS:
        raise ParameterError(
            f"config key grid.Bi.log2_step = {spec['log2_step']:g} makes {count} Bi values "
            f"from 2^{spec['log2_min']:g} to 2^{spec['log2_max']:g}; at most "
            f"{MAX_GRID_POINTS} are allowed")


def _check_delta_grid(spec: Mapping) -> None:
    window = spec["window"]
    _ordered("grid.delta.window.min", window["min"], "grid.delta.window.max", window["max"])
    require_range("config key grid.delta.window.max", window["max"], 0, math.pi / 2,
                  lo_open=True, hi_open=True)
    if window["count"] == 1 and window["min"] != window["max"]:
        raise ParameterError(
            f"config key grid.delta.window.count = 1 makes the window its min "
            f"({window['min']:g}) alone, and window.max ({window['max']:g}) would only start "
            "the linear part (excluded): give count >= 2, or max equal to min")
    count = (window["count"] + spec["linear"]["count"] + len(spec["extra"])
             + len(spec["extra_2delta_over_pi"]) + 1)
    if count > MAX_GRID_POINTS:
        raise ParameterError(f"config key grid.delta makes {count} delta values; at most "
                             f"{MAX_GRID_POINTS} are allowed")


def _check_waveform(key: str, name: str, params: Mapping) -> None:
    """The sweep's waveform and its parameters, as :func:`vpswim.waveforms.make_waveform`
    would take them (built once at a small amplitude)."""
    require_choice(f"config key {key}.waveform", name, tuple(WAVEFORMS))
    allowed = parameter_names(name)
    unknown = sorted(set(params) - set(allowed))
    if unknown:
        raise ParameterError(
            f"config key {key}.waveform_params.{unknown[0]} is unknown; waveform {name} takes "
            f"{', '.join(allowed) or 'no parameters'}")
    try:
        make_waveform(name, 0.1, **params)
    except ParameterError as exc:
        raise ParameterError(f"config key {key}.waveform_params.{exc}") from None


def _ordered(lo_key: str, lo: float, hi_key: str, hi: float) -> None:
    if lo > hi:
        raise ParameterError(f"config key {lo_key} must be <= {hi_key} ({hi:g}); got {lo:g}")
