"""A vectorised bracketed root finder: Chandrupatla's method, NumPy only.

It solves the force balance (2.19) for W_s (:mod:`vpswim.swimmer`, one swimmer or a batch)
and the scalar equations of the asymptotic theories (:mod:`vpswim.asymptotics.swimmer`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

_TINY = np.finfo(float).tiny
_EPS = np.finfo(float).eps


@dataclass(frozen=True)
class Root:
    """The result of :func:`find_root`, one entry per bracket.

    Attributes
    ----------
    x
        The root: of the two ends of the final bracket, the one where ``|f|`` is smaller;
        NaN where the bracket was not valid or ``f`` was NaN at both ends.
    converged
        Whether the tolerance was met (or ``f`` vanished) within ``maxiter`` iterations.
    evaluations
        How many times ``f`` was evaluated at the entry, at the bracket's ends included
        (unless given as ``f_lo``, ``f_hi``).
    """

    x: np.ndarray
    converged: np.ndarray
    evaluations: np.ndarray


def find_root(
    f: Callable[..., ArrayLike],
    lo: ArrayLike,
    hi: ArrayLike,
    *,
    args: tuple = (),
    f_lo: ArrayLike | None = None,
    f_hi: ArrayLike | None = None,
    xatol: float = 4 * _TINY,
    xrtol: float = 4 * _EPS,
    maxiter: int = 100,
) -> Root:
    """Roots of an elementwise function inside brackets, by Chandrupatla's method.

    Each iteration takes the inverse quadratic interpolation through the last three
    points where it is safe (Chandrupatla 1997, Adv. Eng. Softw. 28, 145, eq. 1) and
    bisects otherwise; only the entries not yet converged are evaluated.

    Parameters
    ----------
    f
        ``f(x, *args) -> array`` of the shape of ``x`` (1-D), elementwise: entry i of the
        result depends only on ``x[i]`` and the ``args`` entries i.
    lo, hi
        The brackets: ``f(lo)`` and ``f(hi)`` of opposite signs, or one of them zero.
        Either end may be the larger.
    args
        Arrays; they and the brackets broadcast together, and ``f`` receives the entries
        being evaluated.
    f_lo, f_hi
        ``f`` at ``lo`` and ``hi``, if known (each saves an evaluation per entry).
    xatol, xrtol
        An entry has converged once its bracket is narrower than ``xatol + xrtol |x|``
        (``xrtol`` below 4 eps may never be met), or once ``|f| <= tiny`` at an end.
    maxiter
        Most iterations (one evaluation of ``f`` each) after the bracket's ends.

    Returns
    -------
    Root
        ``x``, ``converged`` and ``evaluations``, of the broadcast shape.
    """
    lo, hi, *args = np.broadcast_arrays(lo, hi, *args)
    shape = lo.shape
    x1, x2 = (np.array(v, dtype=float).ravel() for v in (lo, hi))
    args = [a.ravel() for a in args]

    def at_end(x: np.ndarray, known: ArrayLike | None) -> np.ndarray:
        return np.array(f(x, *args) if known is None else np.broadcast_to(known, shape).ravel(),
                        dtype=float)

    f1, f2 = at_end(x1, f_lo), at_end(x2, f_hi)
    x3, f3 = np.full_like(x1, np.nan), np.full_like(x1, np.nan)
    x, converged = np.full_like(x1, np.nan), np.zeros(x1.size, dtype=bool)
    evaluations = np.full(x1.size, (f_lo is None) + (f_hi is None))
    active = np.arange(x1.size)
    for iteration in range(maxiter + 1):
        i = active
        nearer = np.abs(f1[i]) < np.abs(f2[i])
        xmin = np.where(nearer, x1[i], x2[i])
        zero = np.abs(np.where(nearer, f1[i], f2[i])) <= _TINY
        invalid = ~zero & ((np.sign(f1[i]) == np.sign(f2[i]))
                           | ~(np.isfinite(x1[i]) & np.isfinite(x2[i]))
                           | (np.isnan(f1[i]) & np.isnan(f2[i])))
        dx, tol = np.abs(x2[i] - x1[i]), np.abs(xmin) * xrtol + xatol
        done = zero | (~invalid & (dx < tol))
        x[i] = np.where(invalid, np.nan, xmin)
        converged[i] = done
        keep = ~(done | invalid)
        active = i = i[keep]
        if not i.size or iteration == maxiter:
            break
        t = _step(x1[i], x2[i], x3[i], f1[i], f2[i], f3[i], dx[keep], tol[keep])
        xn = x1[i] + t * (x2[i] - x1[i])
        fn = np.asarray(f(xn, *(a[i] for a in args)), dtype=float)
        evaluations[i] += 1
        # keep the bracket [x1, x2] around the root; x3 is the end dropped
        same = np.sign(fn) == np.sign(f1[i])
        x3[i], f3[i] = np.where(same, x1[i], x2[i]), np.where(same, f1[i], f2[i])
        x2[i], f2[i] = np.where(same, x2[i], x1[i]), np.where(same, f2[i], f1[i])
        x1[i], f1[i] = xn, fn
    return Root(x.reshape(shape), converged.reshape(shape), evaluations.reshape(shape))


def _step(x1, x2, x3, f1, f2, f3, dx, tol) -> np.ndarray:
    """The next point as a fraction of [x1, x2]: inverse quadratic interpolation where
    Chandrupatla's test allows it, else 1/2, kept tol/2 from both ends."""
    with np.errstate(divide="ignore", invalid="ignore"):
        xi = (x1 - x2) / (x3 - x2)
        phi = (f1 - f2) / (f3 - f2)
        alpha = (x3 - x1) / (x2 - x1)
        iqi = (1 - np.sqrt(1 - xi) < phi) & (phi < np.sqrt(xi))
        t = np.where(iqi, f1 / (f1 - f2) * f3 / (f3 - f2)
                     - alpha * f1 / (f3 - f1) * f2 / (f2 - f3), 0.5)
    low = 0.5 * tol / dx
    return np.clip(t, low, 1 - low)
