"""The result of one cylinder solve, shared by every method (§2.1, App. A.1)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class CylinderSolution:
    """Flow past a cylinder translating at angle ``delta`` to its axis.

    Lengths are scaled by the radius, velocities by the translation speed and
    stresses by K (U/R)^n (App. A.1). The cylinder moves with velocity
    (sin delta, 0, cos delta) in (x, y, z); the drag per unit length is
    ``Fx x + Fz z`` (A6), so ``Fx, Fz <= 0`` for ``0 <= delta <= pi/2``.

    Attributes
    ----------
    n, Bi, delta
        Power-law index, Bingham number (2.6) and motion angle.
    Fx, Fz
        Dimensionless drag components (2.5), from the virtual-power formula.
    D
        Dissipation per unit length, int [gdot^(n+1) + Bi gdot] dA; the energy
        identity is D = -(Fx sin delta + Fz cos delta).
    energy_gap
        |D + F.U| / D, the solver's own evidence of convergence.
    residual
        Final primal residual (method-specific norm, e.g. ||D(u) - gamma||).
    iterations, seconds
        Iterations taken and wall time.
    converged, reason
        Whether every stopping criterion was met, and which one ended the run.
    method
        Name of the method (``"alg2"``, ``"conic"``, ``"axial"`` ...).
    r, theta
        Where the fields are sampled: radii (method-dependent: nodes from the wall
        r = 1 to R, or interior quadrature points) and azimuths in [0, pi] (the
        y -> -y symmetry is used; theta = 0 is +x). The domain's outer radius R is
        ``grid["R"]``.
    u, v, w, gammadot, tau
        Fields on the (r, theta) grid, shape (len(r), len(theta)): radial,
        azimuthal and axial velocity, strain-rate invariant (2.2b) and stress
        invariant. ``gammadot == 0`` exactly in plugs.
    r_yield
        Outer yield radius r_y(theta) sampled on ``vpswim.table.THETA_Y``
        (``linspace(0, pi, 33)``, whatever the solver's own ``theta``): the radius
        beyond which the fluid is a rigid plug at rest. NaN where the yielded zone
        reaches R.
    grid
        Free-form description of the grid (sizes, R, grading) for reports.
    Fx_error, Fz_error
        The method's own estimate of the discretisation error of Fx, Fz (e.g. the
        size of a Richardson correction); NaN when the method gives none.
    """

    n: float
    Bi: float
    delta: float
    Fx: float
    Fz: float
    D: float
    energy_gap: float
    residual: float
    iterations: int
    seconds: float
    converged: bool
    reason: str
    method: str
    r: np.ndarray
    theta: np.ndarray
    u: np.ndarray
    v: np.ndarray
    w: np.ndarray
    gammadot: np.ndarray
    tau: np.ndarray
    r_yield: np.ndarray
    grid: dict = field(default_factory=dict)
    Fx_error: float = math.nan
    Fz_error: float = math.nan

    @property
    def plug(self) -> np.ndarray:
        """Boolean mask of unyielded points (tau <= Bi, i.e. gammadot == 0)."""
        return self.gammadot <= 0.0

    def summary(self) -> dict:
        """Scalars only, JSON-ready (what ``vpswim cylinder --json`` prints)."""
        return {
            "n": self.n,
            "Bi": self.Bi,
            "delta": self.delta,
            "Fx": self.Fx,
            "Fz": self.Fz,
            "D": self.D,
            "energy_gap": self.energy_gap,
            "residual": self.residual,
            "converged": bool(self.converged),
            "reason": self.reason,
            "iterations": int(self.iterations),
            "seconds": self.seconds,
            "method": self.method,
            "Fx_error": self.Fx_error,
            "Fz_error": self.Fz_error,
            "grid": self.grid,
        }
