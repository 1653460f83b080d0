"""The :class:`Check` record, the :class:`Claim` that produces it, and shared data access.

A claim is one quantitative statement of the paper (equation, figure or section);
evaluating it against our data gives a :class:`Check`: our value, the paper's
value, the tolerance and the verdict. A check whose data are missing is reported
as "not checked" with the reason (raise :class:`NotChecked`), never dropped.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import xarray as xr

from vpswim._checks import ParameterError
from vpswim.swimmer import swim
from vpswim.table import ForceTable
from vpswim.waveforms import make_waveform, waveform_params

GROUPS = ("cylinder", "swimmer", "consistency")
#: Bingham numbers from which a table row counts as "large Bi" for extrapolations (§2.1.2).
BI_PLASTIC = 8.0
#: Relative closeness of a requested (n, B_s, a) to a swept value.
_SAME = 1e-9


class NotChecked(Exception):
    """The data a check needs are absent; the message says what is missing."""


@dataclass(frozen=True)
class Check:
    """One verified claim of the paper.

    Attributes
    ----------
    id
        Stable identifier, ``group.name`` (with ``[n=...]`` etc. for variants).
    group
        ``cylinder``, ``swimmer`` or ``consistency``.
    source
        Where the paper states it: equation, figure or section.
    statement
        The claim, in words.
    ours, paper
        Our value and the paper's (NaN where the paper gives no number or we have none).
    tolerance
        The pass criterion, in words.
    passed
        True or False; None when not checked.
    note
        How the value was obtained, and the reason when not checked.
    """

    id: str
    group: str
    source: str
    statement: str
    ours: float
    paper: float
    tolerance: str
    passed: bool | None
    note: str = ""

    @property
    def status(self) -> str:
        """``pass``, ``FAIL`` or ``not checked``."""
        return "not checked" if self.passed is None else ("pass" if self.passed else "FAIL")


@dataclass(frozen=True)
class Claim:
    """A statement of the paper, before it is evaluated."""

    id: str
    group: str
    source: str
    statement: str
    paper: float = math.nan

    def verdict(self, ours: float, passed: bool, tolerance: str, note: str = "") -> Check:
        """The check with an explicit verdict."""
        return Check(self.id, self.group, self.source, self.statement, float(ours),
                     float(self.paper), tolerance, bool(passed), note)

    def compare(self, ours: float, *, rel: float | None = None, abs: float | None = None,
                note: str = "") -> Check:
        """Pass if ``ours`` is within ``rel`` (relative) or ``abs`` of the paper's value."""
        bound = (rel or 0.0) * math.fabs(self.paper) + (abs or 0.0)
        parts = [f"{k} {v:.3g}" for k, v in (("rel", rel), ("abs", abs)) if v is not None]
        text = " + ".join(parts)
        return self.verdict(ours, math.fabs(ours - self.paper) <= bound, text, note)

    def not_checked(self, why: str) -> Check:
        """The check reported as not checked, with the reason."""
        return Check(self.id, self.group, self.source, self.statement, math.nan,
                     float(self.paper), "", None, f"not checked: {why}")

    def evaluate(self, fn: Callable[[], Check]) -> Check:
        """``fn()``, or :meth:`not_checked` if it raises NotChecked or ParameterError."""
        try:
            return fn()
        except (NotChecked, ParameterError) as exc:
            return self.not_checked(str(exc))


@dataclass(frozen=True)
class Point:
    """One swimmer solution and where it came from (a sweep or a direct solve)."""

    W_s: float
    P: float
    eta: float
    Q: float
    source: str


class Inputs:
    """The data the checks read: the force table, the swimmer sweeps and the table's law."""

    def __init__(self, table: xr.Dataset | None, sweeps: Mapping[str, xr.Dataset]) -> None:
        self.table = table
        self.sweeps = dict(sweeps)

    def need_table(self) -> xr.Dataset:
        """The table, or NotChecked."""
        if self.table is None:
            raise NotChecked("no force table given")
        return self.table

    @cached_property
    def law(self) -> ForceTable:
        """``ForceTable(table)``, or NotChecked with the table's schema error."""
        return ForceTable(self.need_table())

    def n_values(self, *, where: Callable[[float], bool] = lambda n: True) -> list[float]:
        """Tabulated n satisfying ``where``; NotChecked if there is none."""
        values = [float(n) for n in self.need_table()["n"].values if where(float(n))]
        if not values:
            raise NotChecked("the table has no suitable n")
        return values

    def n_or_nan(self, *, where: Callable[[float], bool] = lambda n: True) -> list[float]:
        """Tabulated n satisfying ``where``, or [NaN] (checked as "not checked") if none."""
        try:
            return self.n_values(where=where)
        except NotChecked:
            return [math.nan]

    def n_index(self, n: float) -> int:
        """Index of a tabulated n; NotChecked if absent (NaN: no suitable n at all)."""
        i = _index(self.need_table()["n"].values, n)
        if i is None:
            raise NotChecked("the table has no suitable n" if math.isnan(n)
                             else f"the table lacks n = {n:g}")
        return i

    def column(self, name: str, n: float, delta: float) -> tuple[np.ndarray, np.ndarray]:
        """(Bi, values) of variable ``name`` at tabulated (n, delta); NotChecked if absent."""
        ds = self.need_table()
        i, k = self.n_index(n), _index(ds["delta"].values, delta, atol=1e-9)
        if k is None:
            raise NotChecked(f"the table lacks delta = {delta:.6g}")
        return np.asarray(ds["Bi"].values, float), np.asarray(ds[name].values[i, :, k], float)

    def swimmer(self, waveform: str, params: Mapping, n: float, B_s: float, a: float) -> Point:
        """The swimmer at (n, B_s, a) with the table law: from a sweep if one holds it.

        A sweep holds it if its ``waveform`` and ``waveform_params`` match, its force law
        is not ``newtonian`` and (n, B_s, a) is on its grid and converged. Otherwise
        :func:`vpswim.swimmer.swim` solves it with ``ForceTable(table)``.
        """
        if math.isnan(n):
            raise NotChecked("the table has no suitable n")
        want = waveform_params(make_waveform(waveform, a, **params))
        for name, ds in self.sweeps.items():
            if (ds.attrs.get("waveform") != waveform or ds.attrs.get("force_law") == "newtonian"
                    or json.loads(ds.attrs.get("waveform_params", "{}")) != want):
                continue
            idx = [_index(ds[c].values, x) for c, x in (("n", n), ("B_s", B_s), ("a", a))]
            if None in idx or int(ds["converged"].values[tuple(idx)]) != 1:
                continue
            return Point(*(float(ds[v].values[tuple(idx)]) for v in ("W_s", "P", "eta")),
                         float(ds["Q"].values[idx[2]]), f"sweep {name}")
        res = swim(make_waveform(waveform, a, **params), n, B_s, self.law)
        if not res.converged:
            raise NotChecked(f"the swimmer did not converge at n = {n:g}, B_s = {B_s:g}, a = {a:g}")
        return Point(res.W_s, res.P, res.eta, res.Q, "swim with ForceTable")


def _index(values: np.ndarray, x: float, atol: float = 0.0) -> int | None:
    """Index of ``x`` in ``values`` (relative tolerance _SAME, plus ``atol``), or None."""
    values = np.asarray(values, float)
    hits = np.nonzero(np.abs(values - x) <= _SAME * abs(x) + atol)[0]
    return int(hits[0]) if hits.size else None


def plastic_extrapolate(Bi: np.ndarray, values: np.ndarray, n: float,
                        points: int = 3) -> tuple[float, float]:
    """Bi -> oo limit of ``values`` by a straight line in x = Bi^(-1/(n+1)).

    The viscoplastic boundary layers of the plastic limit have thickness
    O(Bi^(-1/(n+1))) (A9), which sets the leading correction to F/Bi. The line is
    fitted (least squares) to the ``points`` largest Bi >= :data:`BI_PLASTIC`.
    Returns the intercept and, as an error estimate, its change when the smallest
    of those points is dropped.
    """
    Bi, values = np.asarray(Bi, float), np.asarray(values, float)
    keep = (Bi >= BI_PLASTIC) & np.isfinite(values)
    if keep.sum() < points:
        raise NotChecked(f"fewer than {points} tabulated Bi >= {BI_PLASTIC:g} to extrapolate "
                         "to the plastic limit")
    x, y = Bi[keep][-points:] ** (-1.0 / (n + 1.0)), values[keep][-points:]
    full = np.polyfit(x, y, 1)[1]
    fewer = np.polyfit(x[1:], y[1:], 1)[1]
    return float(full), float(abs(full - fewer))
