"""Exact axial flow (A7)-(A8) and, for n = 1, the linear response to a small tilt.

For purely axial motion (delta = 0) the yielded fluid is the annulus
1 < r < r_p. The stress is tau_rz = -r_p Bi / r (A7a), so that
(-w_r)^n = Bi (r_p - r) / r (A7b) and

    w(r) = 1 - int_1^r [(r_p - s) Bi / s]^(1/n) ds,          (A8)

with r_p fixed by w(r_p) = 0. The drag is Fz = -2 pi r_p Bi and the
dissipation D = 2 pi int_1^{r_p} (|w_r|^(n+1) + Bi |w_r|) r dr equals -Fz.

For n = 1 and delta -> 0 (App. A.2 at finite Bi) the in-plane flow is a
perturbation of the axial one whose in-plane stresses are
tau_ij = (1 + Bi / gdot_0) gdot_ij = r_p / (r_p - r) gdot_ij: a Stokes flow in
1 < r < r_p with that effective viscosity, rigid at rest at r = r_p.
:func:`transverse_linear_response` solves it by a Ritz method.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.polynomial import Polynomial
from numpy.polynomial.legendre import Legendre
from scipy import integrate, optimize

from vpswim._checks import require_range


def _yield_integral(n: float, Bi: float, r_p: float, r: float = 1.0) -> float:
    """int_r^{r_p} [(r_p - s) Bi / s]^(1/n) ds, i.e. w(r) of (A8)."""
    if r >= r_p:
        return 0.0
    value, _ = integrate.quad(
        lambda s: (Bi / s) ** (1.0 / n),
        r,
        r_p,
        weight="alg",
        wvar=(0.0, 1.0 / n),
        epsabs=0.0,
        epsrel=1e-13,
        limit=200,
    )
    return value


def plug_radius(n: float, Bi: float) -> float:
    """Axisymmetric yield radius r_p of axial motion: w(r_p) = 0 in (A8).

    Solves 1 = int_1^{r_p} [(r_p - r) Bi / r]^(1/n) dr.
    """
    n = require_range("n", n, 0.0, None, lo_open=True)
    Bi = require_range("Bi", Bi, 0.0, None, lo_open=True)
    hi = 1.0 + (1.0 + 1.0 / n) ** (n / (n + 1)) * Bi ** (-1.0 / (n + 1))
    while _yield_integral(n, Bi, hi) < 1.0:
        hi = 1.0 + 2.0 * (hi - 1.0)
    return optimize.brentq(
        lambda rp: _yield_integral(n, Bi, rp) - 1.0, 1.0, hi, xtol=1e-15, rtol=1e-14
    )


@dataclass(frozen=True)
class AxialSolution:
    """The exact axial solution (A7)-(A8) at (n, Bi).

    Attributes
    ----------
    n, Bi
        Power-law index and Bingham number.
    r_p
        Yield radius; the fluid is a rigid plug at rest for r >= r_p.
    Fz
        Axial drag -2 pi r_p Bi (from (A7a) at r = 1).
    D
        Dissipation 2 pi int (|w_r|^(n+1) + Bi |w_r|) r dr, by quadrature.
    """

    n: float
    Bi: float
    r_p: float
    Fz: float
    D: float

    def w_r(self, r: np.ndarray) -> np.ndarray:
        """Shear rate w_r = -[(r_p - r) Bi / r]^(1/n) inside the yielded annulus (A7b)."""
        r = np.asarray(r, dtype=float)
        return -((np.clip(self.r_p - r, 0.0, None) * self.Bi / r) ** (1.0 / self.n))

    def gammadot(self, r: np.ndarray) -> np.ndarray:
        """Strain-rate invariant |w_r| (zero in the plug r >= r_p)."""
        return -self.w_r(r)

    def tau(self, r: np.ndarray) -> np.ndarray:
        """Stress invariant |tau_rz| = r_p Bi / r in the yielded annulus (A7a)."""
        return self.r_p * self.Bi / np.asarray(r, dtype=float)

    def w(self, r: np.ndarray) -> np.ndarray:
        """Axial velocity (A8); zero for r >= r_p."""
        r = np.asarray(r, dtype=float)
        out = [_yield_integral(self.n, self.Bi, self.r_p, float(x)) for x in r.ravel()]
        return np.asarray(out).reshape(r.shape)


def axial_solution(n: float, Bi: float) -> AxialSolution:
    """Exact flow for delta = 0, (A7)-(A8): yield radius, drag and dissipation."""
    r_p = plug_radius(n, Bi)
    sol = AxialSolution(n=float(n), Bi=float(Bi), r_p=r_p, Fz=-2.0 * math.pi * r_p * Bi, D=0.0)
    def density(s: float) -> float:  # r = e^s, dA = 2 pi r^2 ds
        gd = sol.gammadot(math.exp(s))
        return 2.0 * math.pi * math.exp(2.0 * s) * (gd ** (n + 1) + Bi * gd)

    D, _ = integrate.quad(density, 0.0, math.log(r_p), epsabs=0.0, epsrel=1e-12, limit=400)
    return AxialSolution(n=sol.n, Bi=sol.Bi, r_p=r_p, Fz=sol.Fz, D=D)


def transverse_linear_response(Bi: float, degree: int = 32) -> float:
    """Linear transverse drag Fx/delta as delta -> 0 for a Bingham fluid (n = 1).

    The in-plane perturbation psi = f(r) sin(theta) of the axial flow minimises
    pi int_1^{r_p} mu [4 ((f/r)')^2 + (f'' - f'/r + f/r^2)^2] r dr with the
    effective viscosity mu = r_p / (r_p - r), f(1) = f'(1) = 1 and
    f = f' = f'' = 0 at r = r_p (finite dissipation against the singular mu);
    the drag is minus that minimum (virtual power for a linear problem). As
    Bi -> oo it tends to -alpha_1 pi Bi^2 = -9 pi Bi^2 ((2.9a), (A16)).

    Parameters
    ----------
    Bi
        Bingham number (2.6).
    degree
        Degree of the Legendre polynomial multiplying x^2 (1 - x)^3 in the
        Ritz trial space, x = (r - 1) / (r_p - 1).
    """
    r_p = plug_radius(1.0, Bi)
    L = r_p - 1.0
    x = Polynomial([0.0, 1.0])
    lift = (1 - x) ** 3 * (1 + (L + 3) * x)  # f(0) = 1, df/dx(0) = L, zero to 2nd order at 1
    bubble = x**2 * (1 - x) ** 3
    xq, wq = np.polynomial.legendre.leggauss(4 * degree + 40)
    xq, wq = 0.5 * (xq + 1.0), 0.5 * wq
    r = 1.0 + L * xq
    weight = np.sqrt(math.pi * wq * r * r_p / (1.0 - xq))  # mu r dr = r_p r dx / (1 - x)

    def strain(f: np.ndarray, f1: np.ndarray, f2: np.ndarray) -> np.ndarray:
        """Weighted (g_rr, g_rtheta) of psi = f sin(theta); f1, f2 are x-derivatives."""
        f1, f2 = f1 / L, f2 / L**2
        g_rr = 2.0 * (f1 / r - f / r**2)
        g_rt = -f2 + f1 / r - f / r**2
        return np.concatenate([weight * g_rr, weight * g_rt])

    def derivs(p: Polynomial | Legendre) -> list[np.ndarray]:
        return [p.deriv(k)(xq) if k else p(xq) for k in range(3)]

    q0, q1, q2 = derivs(bubble)
    columns = []
    for j in range(degree + 1):  # Leibniz rule keeps the Legendre factor well conditioned
        p0, p1, p2 = derivs(Legendre.basis(j, domain=[0, 1]))
        columns.append(strain(q0 * p0, q1 * p0 + q0 * p1, q2 * p0 + 2 * q1 * p1 + q0 * p2))
    A = np.stack(columns, axis=1)
    b0 = strain(*derivs(lift))
    coef, *_ = np.linalg.lstsq(A, -b0, rcond=None)
    residual = b0 + A @ coef
    return -float(residual @ residual)


__all__ = ["AxialSolution", "axial_solution", "plug_radius", "transverse_linear_response"]
