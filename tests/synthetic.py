"""Synthetic force tables for tests and benchmarks (stand-ins until the real table exists).

Stable API. Test modules import it as ``from synthetic import ...`` (pytest puts ``tests/``
on sys.path; ``tests`` has no ``__init__.py``); scripts add ``tests/`` to sys.path first.

- ``synthetic_forces(delta, n, Bi) -> (Fx, Fz)``: the analytic law behind the tables,
  vectorised, for 0 <= delta <= pi/2, Bi >= 0 and n in {n < 1, n = 1, n > 1}.
- ``synthetic_r_yield(delta, n, Bi, theta=THETA_Y) -> r_y``: analytic outer yield radius,
  shape ``broadcast(delta, n, Bi).shape + theta.shape``.
- ``window_delta_grid(n_window=20, n_outer=9, delta_min=1e-6, delta_split=0.2)``:
  the default delta grid: 0, ``n_window`` log-spaced values in [delta_min, delta_split]
  (the reorientation window) and ``n_outer`` uniform values up to pi/2 (30 values).
- ``synthetic_table(n_values=N_VALUES, Bi_values=BI_VALUES, delta_values=None, *,
  unconverged=(), corrupt=1.5, attrs=None, law=None) -> xr.Dataset``: a table in the exact
  schema of ``vpswim.table`` (validate_table passes) of the forces ``law(delta, n, Bi)``
  (default ``synthetic_forces``). ``unconverged`` lists index triples (i_n, i_Bi, i_delta)
  flagged ``converged = 0``, their Fx, Fz multiplied by ``corrupt`` as a failed solve
  might leave them.
- ``synthetic_solution(n, Bi, delta, *, converged=True) -> CylinderSolution``: a hand-built
  solution (8 radii x 17 azimuths, fields zero) carrying the synthetic forces; monkeypatch
  it in place of ``vpswim.solve_cylinder`` to test the workflow without the solver.
- ``viscous_scale(n, Bi) -> g``: the viscous part of the law (below), for building variants.
- Constants ``N_VALUES = (0.5, 1.0, 2.0)``, ``BI_VALUES = 2.0**arange(-10, 11)``, ``S_C``, ``F0``.

The law has the structure of §2.1 with s = alpha_n Bi^(2/(n+1)) delta (A.2):
    Fx = -Bi f_x(delta) tanh(s/S_C) - 2 g sin(delta),   Fz = -2 pi Bi cos(delta) - g cos(delta),
with f_x = F0 + (FX_PLASTIC - F0) sin^2(delta), F0 = pi S_C and S_C = 2 sqrt(3), so that
inside the window Fx ~ -alpha_n pi Bi^((n+3)/(n+1)) delta and Fz ~ -2 pi Bi (2.9), the
force angle atan(Fx/Fz) rises as atan(s/2) (figure 8) to pi/3 (A.3) and
f_x(pi/2) = FX_PLASTIC (§3.2). The viscous scale g gives the low-Bi limits of §2.1:
g = 2 pi (1/n - 1)^n for n < 1 (finite; (2.8) at delta = 0), 2 pi / [log(1 + 1/Bi)
sqrt(1 + Bi)] for n = 1 ((2.7) as Bi -> 0, subdominant to Bi as Bi -> oo) and
2 pi Bi^(1 - 1/n) for n > 1.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike

from vpswim.asymptotics.cylinder import FX_PLASTIC, window_coordinate
from vpswim.cylinder.solution import CylinderSolution
from vpswim.table import THETA_Y, make_table

N_VALUES = (0.5, 1.0, 2.0)
BI_VALUES = 2.0 ** np.arange(-10, 11)
#: Window-profile scale: tanh(s/S_C) saturates where atan(s/2) reaches pi/3.
S_C = 2.0 * np.sqrt(3.0)
#: Plastic transverse drag just outside the window, f_x(0+).
F0 = np.pi * S_C


def viscous_scale(n: ArrayLike, Bi: ArrayLike) -> np.ndarray:
    """The viscous drag scale g(n, Bi) of the module docstring (low-Bi limits of §2.1)."""
    n, Bi = np.asarray(n, float), np.asarray(Bi, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        thin = 2 * np.pi * (1.0 / n - 1.0) ** n
        newt = 2 * np.pi / (np.log1p(1.0 / Bi) * np.sqrt(1.0 + Bi))
        thick = 2 * np.pi * Bi ** (1.0 - 1.0 / n)
    return np.where(np.abs(n - 1.0) < 1e-12, newt, np.where(n < 1.0, thin, thick))


def synthetic_forces(
    delta: ArrayLike, n: ArrayLike, Bi: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """The analytic drag (Fx, Fz) of the module docstring (both <= 0)."""
    delta, n, Bi = np.broadcast_arrays(*(np.asarray(x, float) for x in (delta, n, Bi)))
    s = window_coordinate(delta, n, Bi)
    g = viscous_scale(n, Bi)
    f_x = F0 + (FX_PLASTIC - F0) * np.sin(delta) ** 2
    Fx = -Bi * f_x * np.tanh(s / S_C) - 2.0 * g * np.sin(delta)
    Fz = -(2 * np.pi * Bi + g) * np.cos(delta)
    return Fx, Fz


def synthetic_r_yield(
    delta: ArrayLike, n: ArrayLike, Bi: ArrayLike, theta: ArrayLike = THETA_Y
) -> np.ndarray:
    """r_y(theta) = 1 + xi_p Bi^(-1/(n+1)) [1 + tanh(s/S_C) sin(delta) (1 + cos 2 theta)]."""
    delta, n, Bi = np.broadcast_arrays(*(np.asarray(x, float)[..., None] for x in (delta, n, Bi)))
    theta = np.asarray(theta, float)
    s = window_coordinate(delta, n, Bi)
    xi_p = (1.0 + 1.0 / n) ** (n / (n + 1))
    return 1.0 + xi_p * Bi ** (-1.0 / (n + 1)) * (
        1.0 + np.tanh(s / S_C) * np.sin(delta) * (1.0 + np.cos(2 * theta))
    )


def window_delta_grid(
    n_window: int = 20, n_outer: int = 9, delta_min: float = 1e-6, delta_split: float = 0.2
) -> np.ndarray:
    """0, a log-spaced window [delta_min, delta_split] and a uniform outer part to pi/2."""
    return np.concatenate([
        [0.0],
        np.geomspace(delta_min, delta_split, n_window),
        np.linspace(delta_split, np.pi / 2, n_outer + 1)[1:],
    ])


def synthetic_table(
    n_values: Iterable[float] = N_VALUES,
    Bi_values: Iterable[float] = BI_VALUES,
    delta_values: Iterable[float] | None = None,
    *,
    unconverged: Iterable[tuple[int, int, int]] = (),
    corrupt: float = 1.5,
    attrs: Mapping[str, str] | None = None,
    law: Callable[..., tuple[np.ndarray, np.ndarray]] | None = None,
) -> xr.Dataset:
    """A force table in the schema of :mod:`vpswim.table`, from ``law`` (synthetic_forces)."""
    n = np.asarray(list(n_values), float)
    Bi = np.asarray(list(Bi_values), float)
    delta = window_delta_grid() if delta_values is None else np.asarray(list(delta_values), float)
    N, B, Dl = np.meshgrid(n, Bi, delta, indexing="ij")
    Fx, Fz = (law or synthetic_forces)(Dl, N, B)
    r_y = synthetic_r_yield(Dl, N, B)
    converged = np.ones(N.shape, np.int8)
    for idx in unconverged:
        converged[idx] = 0
        Fx[idx] *= corrupt
        Fz[idx] *= corrupt
    return make_table(
        n, Bi, delta,
        Fx=Fx, Fz=Fz, D=-(Fx * np.sin(Dl) + Fz * np.cos(Dl)),
        energy_gap=np.full(N.shape, 1e-6), converged=converged,
        iterations=np.full(N.shape, 100), seconds=np.full(N.shape, 0.01),
        r_yield=r_y, R_outer=1.0 + 3.0 * (r_y.max(axis=-1) - 1.0),
        attrs={"method": "synthetic", "resolution": "analytic", **dict(attrs or {})},
    )


def synthetic_solution(
    n: float, Bi: float, delta: float, *, converged: bool = True
) -> CylinderSolution:
    """A hand-built CylinderSolution: fields on 17 azimuths, r_yield on THETA_Y."""
    Fx, Fz = (float(f) for f in synthetic_forces(delta, n, Bi))
    theta = np.linspace(0.0, np.pi, 17)
    r_y = synthetic_r_yield(delta, n, Bi, THETA_Y)
    r = np.linspace(1.0, 1.0 + 3.0 * (r_y.max() - 1.0), 8)
    zeros = np.zeros((r.size, theta.size))
    return CylinderSolution(
        n=float(n), Bi=float(Bi), delta=float(delta), Fx=Fx, Fz=Fz,
        D=-(Fx * np.sin(delta) + Fz * np.cos(delta)), energy_gap=1e-6, residual=1e-8,
        iterations=100, seconds=0.01, converged=converged,
        reason="converged" if converged else "max_iter", method="synthetic",
        r=r, theta=theta, u=zeros, v=zeros, w=zeros, gammadot=zeros, tau=zeros,
        r_yield=r_y, grid={"n_r": r.size, "n_theta": theta.size, "R": float(r[-1])},
    )
