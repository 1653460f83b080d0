"""Expansion of the workflow configuration into value lists and file paths.

``config.yaml`` describes grids compactly (ranges, counts, extra values); this module
expands a checked config (:func:`vpswim.workflow.config.check_config`) into what the
Snakefile fans out over: the (n, Bi, delta) points of the force table (§2.1) and their
files, the figure-9 field solves (App. A.3), the swimmer sweeps over (n, B_s, a) (§3)
and the figures' inputs and targets.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np

from vpswim._checks import ParameterError

#: The force table users read (a copy of :func:`staged` ``(TABLE)``, made once the gather
#: has succeeded).
TABLE = "results/table.nc"
#: Relative spacing below which two grid values count as one.
_SAME = 1e-9

Point = tuple[float, float, float]


def unique_sorted(values: Iterable[float]) -> list[float]:
    """Ascending values with near-duplicates (relative gap < 1e-9) merged.

    Of two near-duplicates the one listed first is kept, so exact values given as
    ``extra`` win over a linspace's rounded neighbour when they are listed first.
    """
    kept: list[float] = []
    for v in map(float, values):
        if not any(abs(v - k) <= _SAME * max(abs(v), abs(k)) for k in kept):
            kept.append(v)
    return sorted(kept)


def bi_values(spec: Mapping) -> list[float]:
    """Bingham numbers 2^(log2_min + k log2_step) <= 2^log2_max, plus ``extra``.

    With ``log2_step = 1/2`` from -10 to 13 this contains 4^-j (figure 2d) and
    2^(j+n) for n = 1/2, 1, 2 (figures 8 and 9).
    """
    powers = [2.0 ** (spec["log2_min"] + k * spec["log2_step"]) for k in range(bi_count(spec))]
    return unique_sorted([*spec.get("extra", []), *powers])


def bi_count(spec: Mapping) -> int:
    """How many powers of two :func:`bi_values` makes from log2_min to log2_max (extras aside)."""
    return math.floor((spec["log2_max"] - spec["log2_min"]) / spec["log2_step"] + 1e-9) + 1


def delta_values(spec: Mapping) -> list[float]:
    """Motion angles in [0, pi/2]: 0, the log window, linear points to pi/2, extras.

    The window ``geomspace(min, max, count)`` resolves the reorientation window
    delta ~ Bi^(-2/(n+1)) of (2.9); ``linear.count`` points follow it up to pi/2.
    """
    w = spec["window"]
    window = np.geomspace(w["min"], w["max"], w["count"])
    linear = np.linspace(w["max"], math.pi / 2, spec["linear"]["count"] + 1)[1:]
    fractions = [f * math.pi / 2 for f in spec.get("extra_2delta_over_pi", [])]
    zero = [0.0] if spec.get("zero", True) else []
    return unique_sorted([*zero, *spec.get("extra", []), *fractions, *window, *linear])


def a_values(spec: Mapping) -> list[float]:
    """Swimmer amplitudes: a log range, a linear range and ``extra`` values."""
    parts = [spec.get("extra", [])]
    if "log" in spec:
        parts.append(np.geomspace(spec["log"]["min"], spec["log"]["max"], spec["log"]["count"]))
    if "linear" in spec:
        lin = spec["linear"]
        parts.append(np.linspace(lin["min"], lin["max"], lin["count"]))
    return unique_sorted(v for part in parts for v in part)


# --------------------------------------------------------------------------- paths
def token(x: float) -> str:
    """Exact, reproducible text of a float for a file name: ``float(token(x)) == x``.

    The shortest repr that round-trips, without a trailing ``.0`` (1024.0 -> "1024").
    """
    text = repr(float(x))
    return text[:-2] if text.endswith(".0") else text


def point_path(n: float, Bi: float, delta: float, method: str, resolution: str | int) -> str:
    """The cached record of one solve, kept per method and resolution
    (:func:`vpswim.workflow.solve.solve_row`)."""
    return (f"results/points/{method}-{resolution}/n{token(n)}/Bi{token(Bi)}/"
            f"delta{token(delta)}.nc")


def row_path(n: float, Bi: float) -> str:
    """Output of the solve rule: the (n, Bi) row of the table, every delta."""
    return f"results/rows/n{token(n)}/Bi{token(Bi)}.nc"


def points(config: Mapping) -> list[Point]:
    """All (n, Bi, delta) points of the force table, n slowest."""
    return [(n, Bi, d) for n, Bi in rows(config) for d in delta_values(config["grid"]["delta"])]


def rows(config: Mapping) -> list[tuple[float, float]]:
    """The (n, Bi) rows of the force table (one solve job each), n slowest."""
    grid = config["grid"]
    return [(float(n), Bi) for n in grid["n"] for Bi in bi_values(grid["Bi"])]


def table_config(config: Mapping) -> dict:
    """The part of the config that the table depends on (its provenance)."""
    return {k: config[k] for k in ("method", "resolution", "grid")}


def field_cases(config: Mapping) -> dict[str, Point]:
    """Figure-9 field solves by name: ``n<n>_Bi<Bi>_2delta_pi<f>`` -> (n, Bi, delta)."""
    f = config["fields"]
    return {f"n{token(f['n'])}_Bi{token(f['Bi'])}_2delta_pi{token(x)}":
            (float(f["n"]), float(f["Bi"]), x * math.pi / 2) for x in f["two_delta_over_pi"]}


def sweep_spec(config: Mapping, name: str) -> dict:
    """Expanded sweep ``name``: waveform, its params (JSON-able), n, B_s and a lists."""
    s = config["sweeps"][name]
    return {
        "waveform": s["waveform"],
        "waveform_params": dict(s.get("waveform_params", {})),
        "n": [float(v) for v in s["n"]],
        "B_s": unique_sorted(s["B_s"]),
        "a": a_values(s["a"]),
        "force_law": config["force_law"],
    }


def staged(path: str) -> str:
    """Where a job writes the product ``path`` (``results/X`` -> ``results/staged/X``).

    The Snakefile's rule publish copies it to ``path`` once the job has succeeded, and
    every later rule reads the staged file: a failed job (whose output Snakemake
    deletes) never removes the published one, and a deleted published file is copied
    again without rerunning what depends on it.
    """
    return "results/staged/" + path.removeprefix("results/")


def figure_data(config: Mapping, inputs: tuple[str, ...]) -> dict[str, str]:
    """Map a figure's ``INPUTS`` data keys to files; a trailing ``*`` matches a prefix.

    ``"table"`` is the (staged) table, ``"sweep_<name>"`` the (staged) sweep <name> and
    ``"fields_<name>"`` results/fields/<name>.nc for the sweeps and fields of the config.

    Raises
    ------
    ParameterError
        If a key (or a prefix) matches nothing the config defines.
    """
    known = {"table": staged(TABLE),
             **{f"sweep_{k}": staged(f"results/sweeps/{k}.nc") for k in config["sweeps"]},
             **{f"fields_{k}": f"results/fields/{k}.nc" for k in field_cases(config)}}
    out: dict[str, str] = {}
    for key in inputs:
        found = ({k: v for k, v in known.items() if k.startswith(key[:-1])}
                 if key.endswith("*") else {key: known[key]} if key in known else {})
        if not found:
            where = "fields" if key.startswith("fields_") else "sweeps"
            raise ParameterError(f"config key {where} defines no {key!r}, which a figure "
                                 "needs (remove the figure from figures or add it)")
        out.update(found)
    return out


def figure_targets(config: Mapping) -> list[str]:
    """The final PDF and PNG files of the configured figures."""
    return [f"results/figures/fig{k}.{ext}" for k in sorted(config["figures"])
            for ext in ("pdf", "png")]




def data_targets(config: Mapping) -> list[str]:
    """Every data file a plain run keeps present and up to date: the rows, the staged and
    the published table and sweeps, the field files.

    Each is a final target because Snakemake does not remake a missing file whose
    dependents are present (as if it were temporary): a row set aside as damaged, or a
    staged table a failed gather removed, would otherwise stay missing.
    """
    sweeps = [f"results/sweeps/{name}.nc" for name in config["sweeps"]]
    fields = [f"results/fields/{name}.nc" for name in field_cases(config)]
    rows_ = [row_path(*row) for row in rows(config)] if config["table"] == "build" else []
    return [*rows_, *(staged(p) for p in (TABLE, *sweeps)), TABLE, *sweeps, *fields]
