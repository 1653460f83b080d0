"""Radial and azimuthal grids for the cylinder problem, chosen from (n, Bi, delta).

Radially the grid has a uniform block of ``m_layer`` cells across the wall
layer (thickness ell = r_p - 1 of the exact axial flow (A8), which is
~ xi_p Bi^(-1/(n+1)) for Bi >> 1 by (A9), capped at ``LAYER_CAP``), followed by
cells whose size grows linearly with the distance from the layer (a geometric
grid) out to the outer radius R. R starts beyond the outermost expected yield
surface: 1 + R_MARGIN (r_p - 1) for the axial flow, and at least R_OBLIQUE for
oblique motion (the plastic mechanisms of A.3 and the weakly yielded outer
zone where delta Bi ~ 1 reach r ~ 2.3); solvers grow R when the yielded zone
reaches it. Azimuthally theta_j = j pi / M, j = 0..M on [0, pi] (the
y -> -y symmetry), uniform so that shear bands are resolved everywhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from vpswim._checks import ParameterError, require_choice
from vpswim.cylinder.axial import plug_radius

#: Preset name -> (radial cells N, azimuthal intervals M on [0, pi]).
PRESETS: dict[str, tuple[int, int]] = {
    "coarse": (40, 32),
    "default": (80, 64),
    "paper": (160, 128),
}
#: Fraction of the radial cells spent uniformly across the wall layer.
LAYER_FRACTION = 0.3
#: Largest wall-layer thickness treated as a layer (low Bi has none).
LAYER_CAP = 0.5
#: Initial R - 1 in units of the axial yielded gap r_p - 1.
R_MARGIN = 1.6
#: Smallest initial R for oblique motion (delta > 0).
R_OBLIQUE = 4.0
#: Smallest ratio of successive cell sizes when a grid is extended outwards.
GROWTH_MIN = 1.1


@dataclass(frozen=True)
class Grid:
    """Tensor grid: radial element nodes ``r`` (r[0] = 1, r[-1] = R) and M azimuthal intervals."""

    r: np.ndarray
    M: int
    layer: float
    m_layer: int

    @property
    def R(self) -> float:
        """Outer radius."""
        return float(self.r[-1])

    @property
    def theta(self) -> np.ndarray:
        """Azimuthal nodes j pi / M, j = 0..M."""
        return np.linspace(0.0, np.pi, self.M + 1)

    def extended(self, R: float) -> Grid:
        """This grid with cells appended (sizes growing geometrically, ratio >= GROWTH_MIN) to >= R.

        The old nodes are kept, so that a solution carries over exactly.
        """
        h = self.r[-1] - self.r[-2]
        q = max((self.r[-1] - self.r[-2]) / (self.r[-2] - self.r[-3]), GROWTH_MIN)
        nodes = list(self.r)
        while nodes[-1] < R:
            h *= q
            nodes.append(nodes[-1] + h)
        return Grid(r=np.asarray(nodes), M=self.M, layer=self.layer, m_layer=self.m_layer)

    def describe(self) -> dict:
        """JSON-ready summary for reports."""
        return {
            "n_r": len(self.r) - 1,
            "n_theta": self.M + 1,
            "R": self.R,
            "layer": self.layer,
            "m_layer": self.m_layer,
            "h_wall": float(self.r[1] - self.r[0]),
            "h_max": float(np.max(np.diff(self.r))),
        }


def preset_sizes(resolution: str | int) -> tuple[int, int]:
    """(N, M) of a preset name or of an integer base resolution N (then M = 4 N / 5, even)."""
    if isinstance(resolution, str):
        return PRESETS[require_choice("resolution", resolution, tuple(PRESETS))]
    N = int(resolution)
    if N < 8:
        raise ParameterError(f"resolution must be a preset or an integer >= 8; got {resolution!r}")
    return N, max(8, 2 * round(0.4 * N))


def initial_radius(n: float, Bi: float, delta: float) -> float:
    """Initial outer radius: beyond the axial yield radius, and >= R_OBLIQUE if delta > 0."""
    R = 1.0 + R_MARGIN * (plug_radius(n, Bi) - 1.0)
    return max(R, R_OBLIQUE) if delta > 0 else R


def radial_nodes(R: float, N: int, layer: float, m_layer: int) -> np.ndarray:
    """N cells on [1, R]: ``m_layer`` uniform cells over [1, 1 + layer], then geometric growth."""
    h = layer / m_layer
    rest = R - 1.0 - layer
    n_rest = N - m_layer
    if rest <= n_rest * h:  # a uniform grid already fits
        return np.linspace(1.0, R, N + 1)
    # sizes h q^k, k = 1..n_rest, summing to ``rest``
    q = optimize.brentq(lambda q: h * q * (q**n_rest - 1.0) / (q - 1.0) - rest, 1.0 + 1e-12, 10.0)
    sizes = np.concatenate([np.full(m_layer, h), h * q ** np.arange(1, n_rest + 1)])
    r = 1.0 + np.concatenate([[0.0], np.cumsum(sizes)])
    r[-1] = R
    return r


def make_grid(
    n: float, Bi: float, delta: float, resolution: str | int = "default", R: float | None = None
) -> Grid:
    """The grid for (n, Bi, delta) at a preset or integer resolution (see module docstring)."""
    N, M = preset_sizes(resolution)
    R = initial_radius(n, Bi, delta) if R is None else float(R)
    layer = min(plug_radius(n, Bi) - 1.0, LAYER_CAP, 0.5 * (R - 1.0))
    m_layer = max(2, math.ceil(LAYER_FRACTION * N))
    return Grid(r=radial_nodes(R, N, layer, m_layer), M=M, layer=layer, m_layer=m_layer)


__all__ = ["PRESETS", "Grid", "initial_radius", "make_grid", "preset_sizes", "radial_nodes"]
