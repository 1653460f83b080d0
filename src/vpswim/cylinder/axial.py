"""Exact axial flow (A7)-(A8) and the linear response to a small tilt (App. A.2).

For purely axial motion (delta = 0) the yielded fluid is the annulus
1 < r < r_p. The stress is tau_rz = -r_p Bi / r (A7a), so that
(-w_r)^n = Bi (r_p - r) / r (A7b) and

    w(r) = 1 - int_1^r [(r_p - s) Bi / s]^(1/n) ds,          (A8)

with r_p fixed by w(r_p) = 0. The drag is Fz = -2 pi r_p Bi and the
dissipation D = 2 pi int_1^{r_p} (|w_r|^(n+1) + Bi |w_r|) r dr equals -Fz.

As delta -> 0 (App. A.2 at finite Bi) the in-plane flow is a perturbation of
the axial one whose in-plane stresses are tau_ij = (gdot_0^(n-1) + Bi / gdot_0) gdot_ij:
a Stokes flow in 1 < r < r_p with that effective viscosity, rigid at rest at
r = r_p. :func:`linear_response` solves it by a Ritz method.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.polynomial import Polynomial
from numpy.polynomial.legendre import Legendre
from scipy import integrate, optimize, special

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


@dataclass(frozen=True)
class LinearResponse:
    """The in-plane flow linear in delta at delta -> 0 (App. A.2): psi = delta f(r) sin(theta).

    Attributes
    ----------
    n, Bi, r_p
        Power-law index, Bingham number and the axial yield radius (A8).
    L
        Fx / delta as delta -> 0 (negative).
    f, df
        f(r) and f'(r) for r >= 1 (zero for r >= r_p); u = delta f cos(theta) / r and
        v = -delta f' sin(theta).
    """

    n: float
    Bi: float
    r_p: float
    L: float
    f: Callable[[np.ndarray], np.ndarray]
    df: Callable[[np.ndarray], np.ndarray]


def transverse_linear_response(n: float, Bi: float, degree: int = 32) -> float:
    """Linear transverse drag Fx/delta as delta -> 0 at finite Bi (App. A.2), any n
    (:func:`linear_response`)."""
    return linear_response(n, Bi, degree).L


def linear_response(n: float, Bi: float, degree: int = 32) -> LinearResponse:
    """The in-plane flow and drag Fx/delta as delta -> 0 at finite Bi (App. A.2), any n.

    The in-plane perturbation of the axial flow (A7)-(A8) has strain orthogonal
    to the base strain w_r, so its stresses see the secant viscosity
    mu = gdot_0^(n-1) + Bi / gdot_0 of the base flow, gdot_0 = |w_r| (A4):
    a Stokes flow in 1 < r < r_p, rigid at rest at r = r_p. With
    psi = f(r) sin(theta) it minimises
    pi int_1^{r_p} mu [4 ((f/r)')^2 + (f'' - f'/r + f/r^2)^2] r dr with
    f(1) = f'(1) = 1 and f = f' = 0 at r_p; the drag is minus that minimum
    (virtual power of the linear in-plane problem). As Bi -> oo it tends to
    -alpha_n pi Bi^((n+3)/(n+1)) ((2.9a), (A16)).

    Ritz method: near r_p, mu ~ (r_p - r)^(-1/n) and f ~ (r_p - r)^(2+1/n)
    (the sheath profile (A12)-(A14)), so the trial space is
    (1 - x)^(2+1/n) times polynomials in x = (r - 1)/(r_p - 1), and the
    integrand, (1 - x)^(1/n) times a smooth function, is integrated by
    Gauss-Jacobi quadrature with that weight.

    Parameters
    ----------
    n
        Power-law index.
    Bi
        Bingham number (2.6).
    degree
        Degree of the Legendre polynomial multiplying x^2 (1 - x)^(2+1/n).
    """
    n = require_range("n", n, 0.0, None, lo_open=True)
    r_p = plug_radius(n, Bi)
    L = r_p - 1.0
    m = 2.0 + 1.0 / n
    xq, wq = special.roots_jacobi(2 * degree + 40, 1.0 / n, 0.0)  # weight (1 - x)^(1/n)
    xq, wq = 0.5 * (xq + 1.0), wq / 2.0 ** (1.0 / n + 1.0)
    r = 1.0 + L * xq
    gdot = (Bi * (r_p - r) / r) ** (1.0 / n)
    mu_smooth = (gdot ** (n - 1.0) + Bi / gdot) * (1.0 - xq) ** (1.0 / n)  # smooth at x = 1
    weight = np.sqrt(math.pi * wq * mu_smooth * r * L) / (1.0 - xq) ** (1.0 / n)

    def strain(q: tuple[np.ndarray, ...], p: Polynomial | Legendre) -> np.ndarray:
        """Weighted (g_rr, g_rtheta) of psi = q(x) p(x) sin(theta), q given with its first
        two x-derivatives at the nodes (Leibniz rule: p stays well conditioned)."""
        p0, p1, p2 = p(xq), p.deriv(1)(xq), p.deriv(2)(xq)
        f = q[0] * p0
        f1 = (q[1] * p0 + q[0] * p1) / L
        f2 = (q[2] * p0 + 2.0 * q[1] * p1 + q[0] * p2) / L**2
        g_rr = 2.0 * (f1 / r - f / r**2)
        g_rt = -f2 + f1 / r - f / r**2
        return np.concatenate([weight * g_rr, weight * g_rt])

    y = 1.0 - xq
    edge = (y**m, -m * y ** (m - 1.0), m * (m - 1.0) * y ** (m - 2.0))  # (1 - x)^m
    bubble = (xq**2 * edge[0], 2.0 * xq * edge[0] + xq**2 * edge[1],
              2.0 * edge[0] + 4.0 * xq * edge[1] + xq**2 * edge[2])  # x^2 (1 - x)^m
    b0 = strain(edge, Polynomial([1.0, L + m]))  # f(0) = 1, df/dx(0) = L
    A = np.stack([strain(bubble, Legendre.basis(j, domain=[0, 1])) for j in range(degree + 1)],
                 axis=1)
    coef, *_ = np.linalg.lstsq(A, -b0, rcond=None)
    residual = b0 + A @ coef
    g = Polynomial([1.0, L + m]) + Polynomial([0.0, 0.0, 1.0]) * sum(
        c * Legendre.basis(j, domain=[0, 1]).convert(kind=Polynomial)
        for j, c in enumerate(coef))  # f = (1 - x)^m g(x); exact coefficients, few digits lost

    def f(rr: np.ndarray) -> np.ndarray:
        xx = np.clip((np.asarray(rr, float) - 1.0) / L, 0.0, 1.0)
        return (1.0 - xx) ** m * g(xx)

    def df(rr: np.ndarray) -> np.ndarray:
        xx = np.clip((np.asarray(rr, float) - 1.0) / L, 0.0, 1.0)
        return ((1.0 - xx) ** m * g.deriv()(xx) - m * (1.0 - xx) ** (m - 1.0) * g(xx)) / L

    return LinearResponse(n=n, Bi=float(Bi), r_p=r_p, L=-float(residual @ residual), f=f, df=df)


__all__ = ["AxialSolution", "LinearResponse", "axial_solution", "linear_response", "plug_radius",
           "transverse_linear_response"]
