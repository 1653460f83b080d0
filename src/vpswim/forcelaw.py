"""Force laws: the drag (2.5) on a cylinder as a function of (delta, n, Bi).

A force law is any callable ``law(delta, n, Bi) -> (Fx, Fz)`` on
0 <= delta <= pi/2 (NumPy arrays, broadcasting) giving the dimensionless drag
``Fx x + Fz z`` on a cylinder moving with velocity (sin delta, 0, cos delta);
both components are <= 0 there. :func:`extend` gives every other angle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar, Protocol

import numpy as np
from numpy.typing import ArrayLike

from vpswim._checks import ParameterError
from vpswim.asymptotics.cylinder import newtonian_forces


class ForceLaw(Protocol):
    """``law(delta, n, Bi) -> (Fx, Fz)`` for 0 <= delta <= pi/2, both <= 0 (see module doc)."""

    def __call__(
        self, delta: ArrayLike, n: ArrayLike, Bi: ArrayLike
    ) -> tuple[np.ndarray, np.ndarray]: ...


def extend(
    law: ForceLaw, delta: ArrayLike, n: ArrayLike, Bi: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Evaluate ``law`` at any angle ``delta`` through the symmetries of the cylinder problem.

    The medium is isotropic and the cylinder circular, so reflecting the whole
    flow in the plane x = 0 maps a cylinder moving with velocity
    (sin delta, 0, cos delta) onto one moving with (-sin delta, 0, cos delta),
    i.e. at angle -delta, and reverses the x-component of the drag:
    Fx(-delta) = -Fx(delta), Fz(-delta) = Fz(delta). Reflecting in z = 0 (the
    cylinder is infinitely long) maps delta to pi - delta and reverses the
    z-component: Fx(pi - delta) = Fx(delta), Fz(pi - delta) = -Fz(delta).
    Together with 2 pi-periodicity, every delta reduces to
    delta_r = atan2(|sin delta|, |cos delta|) in [0, pi/2], with
    Fx = sgn(sin delta) Fx(delta_r) and Fz = sgn(cos delta) Fz(delta_r).
    """
    delta = np.asarray(delta, dtype=float)
    sin, cos = np.sin(delta), np.cos(delta)
    Fx, Fz = law(np.arctan2(np.abs(sin), np.abs(cos)), n, Bi)
    return np.where(sin < 0, -Fx, Fx), np.where(cos < 0, -Fz, Fz)


@dataclass(frozen=True)
class NewtonianLaw:
    """The Newtonian (n = 1, Bi -> 0) drag (2.7): -(2 pi / log Bi^-1) (2 sin delta, cos delta).

    In the limit Bi -> 0 the logarithm log Bi^-1 = log B_s^-1 + log V is
    dominated by its large constant part; its variation along the body (log V)
    is of relative order 1 / log B_s^-1 and is dropped to the order of (2.7).
    The law is then resistive-force theory with drag ratio 2, and the swimming
    speed (3.1) and the efficiency (2.21) do not depend on the constant at all
    (it cancels in (2.19) and between the numerator and denominator of (2.21)).
    By default the constant is chosen so that the prefactor is 1.

    Parameters
    ----------
    Bi_log
        The Bingham number inside the logarithm (frozen along the body). ``None``
        takes (2.7) literally with the local Bi of each segment (needs Bi < 1;
        then Bi = B_s / V must be positive, so B_s > 0).
    """

    Bi_log: float | None = math.exp(-2.0 * math.pi)
    name: ClassVar[str] = "newtonian"

    def __call__(
        self, delta: ArrayLike, n: ArrayLike, Bi: ArrayLike
    ) -> tuple[np.ndarray, np.ndarray]:
        if np.any(np.asarray(n) != 1.0):
            raise ParameterError(f"n must be 1 for the Newtonian law (2.7); got {n!r}")
        Bi = np.asarray(Bi, dtype=float)
        return newtonian_forces(delta, Bi if self.Bi_log is None else np.full_like(Bi, self.Bi_log))


__all__ = ["ForceLaw", "extend", "NewtonianLaw"]
