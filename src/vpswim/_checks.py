"""Input validation shared by the API, the CLI and the workflow.

Every bad value raises :class:`ParameterError`, whose message names the
parameter and its allowed range in one line, so that the CLI can print it
and exit with status 2 and the workflow can stop before any job runs.
"""

from __future__ import annotations

import math


class ParameterError(ValueError):
    """A parameter lies outside its allowed range (message: one line)."""


def require_range(
    name: str,
    value: float,
    lo: float | None = None,
    hi: float | None = None,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
) -> float:
    """Return ``float(value)`` or raise :class:`ParameterError` naming ``name``.

    Parameters
    ----------
    name
        The parameter's name as the user wrote it (``"--Bi"``, ``"a"``, ...).
    value
        The value to check; NaN and non-numbers are always rejected.
    lo, hi
        Bounds; ``None`` means unbounded on that side.
    lo_open, hi_open
        Whether each bound is excluded.
    """
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a number in {interval(lo, hi, lo_open, hi_open)}; "
                             f"got {value!r}") from None
    bad = math.isnan(x)
    if lo is not None:
        bad |= x <= lo if lo_open else x < lo
    if hi is not None:
        bad |= x >= hi if hi_open else x > hi
    if bad:
        raise ParameterError(
            f"{name} must lie in {interval(lo, hi, lo_open, hi_open)}; got {value!r}"
        )
    return x


def require_choice(name: str, value: str, choices: tuple[str, ...] | list[str]) -> str:
    """Return ``value`` if it is one of ``choices``, else raise :class:`ParameterError`."""
    if value not in choices:
        raise ParameterError(f"{name} must be one of {', '.join(choices)}; got {value!r}")
    return value


def interval(lo: float | None, hi: float | None, lo_open: bool = False,
             hi_open: bool = False) -> str:
    """``[lo, hi)``-style text of a range (``None``: unbounded), as the messages write it."""
    left = "(" if (lo is None or lo_open) else "["
    right = ")" if (hi is None or hi_open) else "]"
    low = "-inf" if lo is None else f"{lo:g}"
    high = "inf" if hi is None else f"{hi:g}"
    return f"{left}{low}, {high}{right}"
