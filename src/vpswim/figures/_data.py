"""Selecting the data a figure needs: input checks, sweeps by attribute, table slices."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence

import numpy as np
import xarray as xr

from vpswim._checks import ParameterError


class MissingInputError(KeyError):
    """A figure was given data without one of its ``INPUTS``."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0])


def require(data: Mapping[str, xr.Dataset], inputs: Sequence[str], figure: str) -> None:
    """Raise :class:`MissingInputError` naming every input of ``figure`` absent from ``data``.

    An input ending in ``*`` is a prefix: at least one key must start with it.
    """
    missing = [key for key in inputs if not _matches(data, key)]
    if missing:
        raise MissingInputError(
            f"{figure} needs data {', '.join(repr(k) for k in missing)}; "
            f"got {', '.join(repr(k) for k in sorted(data)) or 'nothing'}"
        )


def figure_options(defaults: Mapping, config: Mapping | None, figure: str) -> dict:
    """``defaults`` updated by ``config``; an unknown key raises :class:`ParameterError`."""
    config = dict(config or {})
    unknown = sorted(set(config) - set(defaults))
    if unknown:
        allowed = ", ".join(sorted(defaults)) or "none"
        raise ParameterError(f"{figure} options {unknown} are unknown; allowed: {allowed}")
    return {**defaults, **config}


def with_prefix(data: Mapping[str, xr.Dataset], prefix: str) -> list[xr.Dataset]:
    """All datasets whose key starts with ``prefix``, in key order."""
    return [data[key] for key in sorted(data) if key.startswith(prefix)]


def waveform_params(ds: xr.Dataset) -> dict:
    """The ``waveform_params`` attribute of a sweep, decoded from JSON."""
    params = ds.attrs.get("waveform_params", "{}")
    return json.loads(params) if isinstance(params, str) else dict(params)


def find_sweeps(
    data: Mapping[str, xr.Dataset], waveform: str, figure: str, **params: float
) -> list[xr.Dataset]:
    """Sweeps with attribute ``waveform`` and (if given) matching ``waveform_params``.

    Raises :class:`MissingInputError` when none matches.
    """
    found = [
        ds for ds in with_prefix(data, "sweep_")
        if ds.attrs.get("waveform") == waveform
        and all(np.isclose(waveform_params(ds).get(k, np.nan), v) for k, v in params.items())
    ]
    if not found:
        wanted = waveform + "".join(f", {k}={v:g}" for k, v in params.items())
        raise MissingInputError(f"{figure} needs a sweep with waveform {wanted}; none in data")
    return found


def nearest(values: np.ndarray, target: float, rtol: float = 0.05) -> int | None:
    """Index of the entry of ``values`` nearest to ``target`` (in log), or None beyond ``rtol``."""
    values = np.asarray(values, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        gap = np.abs(np.log(values / target))
    if not np.any(np.isfinite(gap)):
        return None
    i = int(np.nanargmin(gap))
    return i if gap[i] <= np.log1p(rtol) else None


def table_slice(table: xr.Dataset, n: float, Bi: float | None = None) -> xr.Dataset | None:
    """The table at index ``n`` (and the nearest tabulated ``Bi``), or None if not tabulated."""
    i = nearest(table["n"].values, n)
    if i is None:
        return None
    out = table.isel(n=i)
    if Bi is not None:
        j = nearest(table["Bi"].values, Bi)
        out = None if j is None else out.isel(Bi=j)
    return out


def force_angle(Fx: np.ndarray, Fz: np.ndarray) -> np.ndarray:
    """Force direction delta_f = atan(Fx/Fz) in [0, pi/2] (figure 1b): 0 for axial drag."""
    return np.arctan2(np.abs(Fx), np.abs(Fz))


def angular_mean(F: xr.DataArray) -> xr.DataArray:
    """<F>, the average of F over 0 <= delta <= pi/2 (trapezoidal rule over the table's angles)."""
    delta = F["delta"]
    return F.integrate("delta") / float(delta.max() - delta.min())


def _matches(data: Mapping[str, xr.Dataset], key: str) -> bool:
    if key.endswith("*"):
        return any(k.startswith(key[:-1]) for k in data)
    return key in data
