"""The perfectly plastic limit Bi -> infinity of the cylinder problem (3.6), App. A.3.

As Bi -> infinity the drag scales as F ~ -Bi f(delta) (3.6): the problem is rate
independent, J = Bi int gdot dA, with the viscous stresses confined to boundary layers
that become slip surfaces (A17). On a fixed grid the discrete program of App. A.1 at
n = 1 has J_h / Bi = J_plastic,h + J_viscous,h / Bi, so its forces F / Bi tend to those of
the discrete plastic program as Bi -> infinity, whatever n: the plastic limit is the
conic program at ``Bi = BI_LIMIT``, and a grid sequence (:func:`vpswim.cylinder.conic.richardson`)
then gives f_x, f_z without the table's viscoplastic layers. It reproduces the two limits
the paper states, f_x(pi/2) = 4 (pi + 2 sqrt 2) and f_z(0) = 2 pi
(``tests/test_plastic_limit.py``), and gives the limit the paper leaves to numerics: the
force angle delta_f = atan(f_x / f_z) for Bi^(-2/(n+1)) << delta << 1
(``benchmarks/plastic_limit.py``).
"""

from __future__ import annotations

import math

import numpy as np

from vpswim.cylinder.conic import radii, richardson
from vpswim.cylinder.conic_discrete import build, restrict
from vpswim.cylinder.conic_program import solve_program

#: The Bingham number standing for the limit: on grids uniform in log r the forces per Bi at
#: 1e6 and 1e7 agree to 1e-5; grids graded to the wall resolve the viscous layer (A9) left at
#: 1e6, which adds (2 / Bi)^(1/2) = 0.14 % to f_z(0) (benchmarks/plastic_limit.py --slope 0.2).
BI_LIMIT = 1e6


def limit_forces(delta: float, nr: int, ntheta: int, R: float, Bi: float = BI_LIMIT,
                 tol: float = 1e-9, slope: float = math.inf) -> tuple[float, float, float]:
    """(f_x, f_z, the largest tau / Bi on the outermost ring of cells) on one grid.

    Parameters
    ----------
    delta
        Motion angle in [0, pi/2].
    nr, ntheta
        Radial cells on [1, R] (see ``slope``) and azimuthal cells on [0, pi].
    R
        Outer radius; the flow is at rest there, so R must hold the plastic mechanism
        (the returned stress on the outer ring below 1 says it does).
    Bi, tol
        The Bingham number standing for the limit and Clarabel's tolerance.
    slope
        Wall slope d(log r)/ds of the radial mapping (:func:`vpswim.cylinder.conic.radii`):
        smaller puts thinner cells at the wall; the default, inf, is uniform in log r.

    Returns
    -------
    tuple
        -F_x / Bi, -F_z / Bi and max tau / Bi over the outer ring's quadrature points.
    """
    U = (math.sin(delta), math.cos(delta))
    disc = build(radii(nr, R, slope), np.linspace(0.0, math.pi, ntheta + 1), "diagonal")
    if delta == 0.0:
        disc = restrict(disc, "axial")
    res = solve_program(disc, 1.0, Bi, U, tol)
    ring = disc.corner // (ntheta + 1) >= nr - 1
    return -float(res.F[0]) / Bi, -float(res.F[1]) / Bi, float(np.max(res.tau[ring])) / Bi


def extrapolate(levels: np.ndarray) -> dict[str, tuple[float, float]]:
    """f_x, f_z and delta_f = atan(f_x / f_z), each as (value, error estimate), from the
    (f_x, f_z) of three grids refined by 2, finest first (rows of ``levels``), by
    :func:`vpswim.cylinder.conic.richardson`."""
    levels = np.asarray(levels, dtype=float)
    out = {}
    for k, name in enumerate(("f_x", "f_z")):
        value, _, error = richardson(levels[:, k])
        out[name] = (value, error)
    (fx, ex), (fz, ez) = out["f_x"], out["f_z"]
    # |d atan(f_x / f_z)| <= (f_z |d f_x| + f_x |d f_z|) / (f_x^2 + f_z^2)
    out["delta_f"] = (math.atan2(fx, fz), (fz * ex + fx * ez) / (fx**2 + fz**2))
    return out
