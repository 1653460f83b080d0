"""Force balance of the swimming filament (§2.2): W_s from (2.19), P (2.20), eta (2.21).

``swim`` solves one swimmer and ``sweep`` a grid of (n, B_s, a), vectorised over the
amplitudes; both bracket W_s and refine it with :func:`vpswim.roots.find_root`
(Chandrupatla's method), with the thrust integral evaluated by
:func:`vpswim.kinematics.quarter_period_rule`.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from vpswim._checks import ParameterError, require_range
from vpswim.forcelaw import ForceLaw, extend
from vpswim.io import provenance
from vpswim.kinematics import (
    arclength,
    axial_and_normal_speed,
    local_bingham,
    period_integral,
    quarter_period_rule,
    slope_angle,
)
from vpswim.roots import find_root
from vpswim.waveforms import Waveform, make_waveform, waveform_params

if TYPE_CHECKING:
    import xarray as xr

#: Segment speeds are floored here so that Bi = B_s / V^n stays finite (V^n F stays bounded).
V_FLOOR = 1e-30
#: Absolute and relative tolerances on W_s.
W_TOL, W_RTOL = 1e-14, 1e-13
#: How many times the lower end of the bracket may be pushed out (doubling 1 - W_s).
MAX_EXPANSIONS = 10


@dataclass(frozen=True)
class SwimResult:
    """One solved swimmer.

    Attributes
    ----------
    W_s
        Swimming speed (2.19), scaled by the wave speed; NaN if no root was bracketed.
    P
        Power (2.20): the dissipation rate per wavelength, dimensionless as in §2.2.
    eta
        Efficiency (2.21).
    Q
        Arclength per wavelength (2.13).
    converged
        Whether the root finder bracketed and converged.
    n, B_s, a
        Power-law index, swimmer Bingham number (2.11), amplitude.
    iterations
        Evaluations of the thrust integral (2.19): bracketing, Chandrupatla's method and
        the one at W_s that gives P.
    residual
        The thrust integral (2.19) at W_s.
    """

    W_s: float
    P: float
    eta: float
    Q: float
    converged: bool
    n: float
    B_s: float
    a: float
    iterations: int
    residual: float


def _integrands(
    W_s: ArrayLike, Phi: np.ndarray, Q: ArrayLike, n: float, B_s: ArrayLike, law: ForceLaw
) -> tuple[np.ndarray, np.ndarray]:
    """V^n (Fz cos Phi - Fx sin Phi) / cos Phi of (2.19) and V^n Fz / cos Phi of (2.20)."""
    axial, normal = axial_and_normal_speed(Phi, Q, W_s)
    V = np.maximum(np.hypot(axial, normal), V_FLOOR)
    Fx, Fz = extend(law, np.arctan2(normal, axial), n, local_bingham(B_s, V, n))
    Vn = V**n
    return Vn * (Fz - Fx * np.tan(Phi)), Vn * Fz / np.cos(Phi)


def thrust_and_power(
    W_s: ArrayLike,
    Phi: np.ndarray,
    Q: ArrayLike,
    n: float,
    B_s: ArrayLike,
    law: ForceLaw,
    weights: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The net axial force (2.19) and the dissipation rate P (2.20) at speed ``W_s``.

    The force vanishes at the swimming speed; P = -Q int V^n Fz / cos Phi dzeta
    is the power only there (the second form of (2.20) uses (2.19)).

    ``Phi`` holds the slope angles at the nodes of a quarter-period rule on its
    last axis and ``weights`` that rule's weights (default: those of
    :func:`quarter_period_rule`); ``W_s``, ``Q`` and ``B_s`` broadcast against
    ``Phi[..., 0]``.
    """
    w = quarter_period_rule()[1] if weights is None else weights
    col = np.expand_dims
    force, dissipation = _integrands(col(W_s, -1), Phi, col(Q, -1), n, col(B_s, -1), law)
    return period_integral(force, w), -np.asarray(Q) * period_integral(dissipation, w)


def thrust(
    W_s: ArrayLike,
    Phi: np.ndarray,
    Q: ArrayLike,
    n: float,
    B_s: ArrayLike,
    law: ForceLaw,
    weights: np.ndarray | None = None,
) -> np.ndarray:
    """The net axial force (2.19); arguments as for :func:`thrust_and_power`."""
    return thrust_and_power(W_s, Phi, Q, n, B_s, law, weights)[0]


def efficiency(
    W_s: ArrayLike, Q: ArrayLike, P: ArrayLike, n: float, B_s: ArrayLike, law: ForceLaw
) -> np.ndarray:
    """eta = Q |W_s|^(n+1) |Fz(0, n, |W_s|^-n B_s)| / P (2.21).

    As W_s -> 0, |W_s|^(n+1) |Fz| -> 0 (like 2 pi B_s |W_s| in the plastic limit),
    so eta = 0 is returned where |W_s|^n underflows.

    With the Newtonian law (2.7) the logarithm log Bi^-1 in the numerator (at
    Bi = B_s / |W_s|) and in P (at Bi = B_s / V) differ only by log(V / |W_s|),
    which is of relative order 1 / log B_s^-1 as Bi -> 0; to the order of (2.7)
    the prefactor cancels and eta = W_s^2 / (Q^2 - 1 + W_s), independent of Bi
    (see :class:`vpswim.forcelaw.NewtonianLaw`, whose logarithm is frozen).
    """
    W = np.abs(np.asarray(W_s, dtype=float))
    Wn = W**n
    small = Wn < 1e-200
    Bi = local_bingham(B_s, np.where(small, 1.0, W), n)
    _, Fz = extend(law, np.zeros_like(Bi), n, Bi)
    return np.where(small, 0.0, np.asarray(Q) * W * Wn * np.abs(Fz) / np.asarray(P))


def swim(waveform: Waveform, n: float, B_s: float, law: ForceLaw) -> SwimResult:
    """Solve (2.19) for the swimming speed of one swimmer; then P (2.20) and eta (2.21).

    Parameters
    ----------
    waveform
        The gait (amplitude included), see :mod:`vpswim.waveforms`.
    n
        Power-law index, > 0.
    B_s
        Swimmer Bingham number (2.11), >= 0.
    law
        A force law, see :mod:`vpswim.forcelaw`.
    """
    n = require_range("n", n, 0.0, lo_open=True)
    B_s = require_range("B_s", B_s, 0.0)
    zeta, _ = quarter_period_rule()
    Phi = slope_angle(waveform, zeta)
    Q = arclength(waveform)
    W, converged, evaluations = _solve_many(Phi[None], np.array([Q]), n, B_s, law,
                                            full_output=True)
    W, converged, evaluations = float(W[0]), bool(converged[0]), int(evaluations[0])
    if np.isnan(W):
        return SwimResult(np.nan, np.nan, np.nan, Q, False, n, B_s, waveform.amplitude,
                          evaluations, np.nan)
    residual, P = (float(x) for x in thrust_and_power(W, Phi, Q, n, B_s, law))
    eta = float(efficiency(W, Q, P, n, B_s, law))
    return SwimResult(W, P, eta, Q, converged, n, B_s, waveform.amplitude, evaluations + 1,
                      residual)


def _bracket(f, Q: np.ndarray) -> tuple[np.ndarray, ...]:
    """Brackets [lo, hi] with f(lo) >= 0 >= f(hi) for the decreasing thrust (2.19).

    ``f(W, rows)`` is the thrust of the swimmers ``rows`` (indices into ``Q``).
    At W_s = 1 every segment moves axially at speed Q, so the thrust is the axial
    drag Q^n Fz(0) < 0; far below 1 - Q the body is pushed backwards through the
    fluid and the thrust is positive. The first trial, W_s = 1 - Q (every point
    of the body moving backwards in the laboratory frame), already brackets the
    root for the laws of §2.1; then 1 - W_s is doubled. Returns lo (NaN where no
    bracket was found), hi, f at both and the evaluations of ``f`` per swimmer.
    """
    rows = np.arange(Q.size)
    hi = np.ones_like(Q)
    lo, f_lo = np.full_like(Q, np.nan), np.full_like(Q, np.nan)
    f_hi = np.asarray(f(hi, rows), dtype=float)
    todo = f_hi <= 0
    evaluations = np.ones(Q.size, dtype=int)
    for k in range(MAX_EXPANSIONS + 1):
        if not todo.any():
            break
        idx = rows[todo]
        trial = 1.0 - 2.0**k * Q[idx]
        value = f(trial, idx)
        evaluations[idx] += 1
        positive = value >= 0
        lo[idx[positive]], f_lo[idx[positive]] = trial[positive], value[positive]
        hi[idx[~positive]], f_hi[idx[~positive]] = trial[~positive], value[~positive]
        todo[idx[positive]] = False
    return lo, hi, f_lo, f_hi, evaluations


def _solve_many(Phi: np.ndarray, Q: np.ndarray, n: float, B_s: float, law: ForceLaw, *,
                full_output: bool = False):
    """W_s for many waveforms at once (rows of ``Phi``): Chandrupatla on a bracket.

    Returns W_s (NaN where no root was bracketed) and whether it converged; with
    ``full_output`` also the evaluations of the thrust (2.19) per waveform.
    """

    def f(W: np.ndarray, i: np.ndarray) -> np.ndarray:
        return thrust(W, Phi[i], Q[i], n, B_s, law)

    lo, hi, f_lo, f_hi, evaluations = _bracket(f, Q)
    W = np.full_like(Q, np.nan)
    converged = np.zeros(Q.size, dtype=bool)
    ok = ~np.isnan(lo)
    if ok.any():
        root = find_root(f, lo[ok], hi[ok], args=(np.flatnonzero(ok),), f_lo=f_lo[ok],
                         f_hi=f_hi[ok], xatol=W_TOL, xrtol=W_RTOL)
        W[ok], converged[ok] = root.x, root.converged
        evaluations[ok] += root.evaluations
    return (W, converged, evaluations) if full_output else (W, converged)


def sweep(
    waveform_name: str,
    a_values: Sequence[float] | np.ndarray,
    n_values: Sequence[float] | np.ndarray,
    B_s_values: Sequence[float] | np.ndarray,
    law: ForceLaw,
    *,
    waveform_params: dict[str, Any] | None = None,
    force_law: str | None = None,
    config: dict | None = None,
    progress: bool = True,
) -> xr.Dataset:
    """Solve the swimmer on the grid n x B_s x a (docs/architecture.md, "Swimmer sweeps").

    Parameters
    ----------
    waveform_name, waveform_params
        The gait, as for :func:`vpswim.waveforms.make_waveform`.
    a_values, n_values, B_s_values
        Amplitudes (> 0), power-law indices (> 0), swimmer Bingham numbers (>= 0).
    law
        A force law; every n of the sweep must be within its range.
    force_law
        Its description for the ``force_law`` attribute (default: ``law.name``,
        else ``law.path``, else the class name).
    config
        The configuration that asked for the sweep, recorded as the ``config``
        attribute (omitted if None); the other provenance attributes of
        :func:`vpswim.io.provenance` are always set.
    progress
        Show a tqdm bar over the (n, B_s) pairs.

    Returns
    -------
    xarray.Dataset
        ``W_s``, ``P``, ``eta``, ``converged`` on (n, B_s, a) and ``Q`` on (a).
    """
    import xarray as xr
    from tqdm.auto import tqdm

    params = dict(waveform_params or {})
    a = np.atleast_1d(np.asarray(a_values, dtype=float))
    n_grid = np.asarray([require_range("n", x, 0.0, lo_open=True) for x in n_values])
    B_grid = np.asarray([require_range("B_s", x, 0.0) for x in B_s_values])
    for name, values in (("a", a), ("n", n_grid), ("B_s", B_grid)):
        if values.ndim != 1 or values.size == 0:
            raise ParameterError(f"{name} values must be a non-empty list of numbers")
    waveforms = [make_waveform(waveform_name, x, **params) for x in a]
    zeta, _ = quarter_period_rule()
    Phi = np.stack([slope_angle(w, zeta) for w in waveforms])
    Q = np.array([arclength(w) for w in waveforms])
    shape = (n_grid.size, B_grid.size, a.size)
    W, P, eta = (np.full(shape, np.nan) for _ in range(3))
    converged = np.zeros(shape, dtype=np.int8)
    with tqdm(total=n_grid.size * B_grid.size, disable=not progress, desc="swimmer sweep") as bar:
        for i, n in enumerate(n_grid):
            for j, B_s in enumerate(B_grid):
                W[i, j], conv = _solve_many(Phi, Q, float(n), float(B_s), law)
                converged[i, j] = conv
                good = np.isfinite(W[i, j])
                _, P[i, j, good] = thrust_and_power(W[i, j, good], Phi[good], Q[good], n, B_s,
                                                    law)
                eta[i, j, good] = efficiency(W[i, j, good], Q[good], P[i, j, good], n, B_s, law)
                bar.update()
    dims = ("n", "B_s", "a")
    one = {"units": "1"}
    ds = xr.Dataset(
        {
            "W_s": (dims, W, {"long_name": "swimming speed / wave speed (2.19)", **one}),
            "P": (dims, P, {"long_name": "dimensionless power (2.20)", **one}),
            "eta": (dims, eta, {"long_name": "swimming efficiency (2.21)", **one}),
            "Q": (("a",), Q, {"long_name": "arclength per wavelength (2.13)", **one}),
            "converged": (dims, converged, {"long_name": "root finder converged (1 = yes)",
                                            **one}),
        },
        coords={
            "n": ("n", n_grid, {"long_name": "power-law index", **one}),
            "B_s": ("B_s", B_grid, {"long_name": "swimmer Bingham number (2.11)", **one}),
            "a": ("a", a, {"long_name": "wave amplitude / wavelength", **one}),
        },
    )
    ds.attrs.update(_attributes(waveforms[0], law, force_law, config))
    return ds


def _attributes(waveform: Waveform, law: ForceLaw, force_law: str | None,
                config: dict | None) -> dict[str, str]:
    if force_law is None:
        force_law = str(getattr(law, "name", None) or getattr(law, "path", None)
                        or type(law).__name__)
    prov = provenance(config)
    if config is None:  # leave the caller's own provenance "config" (if any) in charge
        del prov["config"]
    return {
        "title": f"vpswim swimmer sweep ({waveform.name})",
        "Conventions": "CF-1.10",
        "waveform": waveform.name,
        "waveform_params": json.dumps(waveform_params(waveform), sort_keys=True),
        "force_law": force_law,
        **prov,
    }


__all__ = ["SwimResult", "swim", "sweep", "thrust", "thrust_and_power", "efficiency"]
