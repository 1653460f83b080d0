"""A bound that no solver output can argue with: the discrete minimum principle on nested grids.

The discrete problem of :mod:`vpswim.cylinder.conic_discrete` minimises
J_h(y) = sum_q a_q [gdot_q^(n+1)/(n+1) + Bi gdot_q] over unconstrained unknowns y (the wall
data enter through C U), so **every** y gives an upper bound J_h(y) >= J_h* (App. A.1). A
coarser level's solution, interpolated onto a finer grid that contains its nodes, is such a
y. Hence a fine-grid solve whose own J_h is above that of the prolonged coarse solution is
provably not the fine grid's minimiser, whatever its solver reported (status, duality gap,
energy gap D = -F.U). :func:`excess` measures by how much.

This sees the interior-point failures that the energy identity cannot: where the in-plane
motion carries a share sigma = |F_x U_x| / D of 1e-6 of the dissipation (the window's edge
at large Bi), an iterate can stop with a reported relative gap of 1e-7 at a J_h 3e-4 above
the prolonged coarse one, and with an F_x wrong by a factor of ten
(benchmarks/edge_convergence.py).
"""

from __future__ import annotations

import numpy as np

from vpswim.cylinder.conic_discrete import Discretisation, _full_psi_w, _psi_nodes


def objective(disc: Discretisation, y: np.ndarray, n: float, Bi: float,
              U: tuple[float, float]) -> float:
    """J_h(y) = sum_q a_q [gdot^(n+1)/(n+1) + Bi gdot], gdot = |G y + C U| (an upper bound
    on the discrete minimum for any y)."""
    g = (disc.G @ y + disc.C @ np.asarray(U, dtype=float)).reshape(disc.weight.size, -1)
    gdot = np.linalg.norm(g, axis=1)
    return float(np.sum(disc.weight * (gdot ** (n + 1.0) / (n + 1.0) + Bi * gdot)))


def psi_w(disc: Discretisation, y: np.ndarray, U: tuple[float, float]
           ) -> tuple[np.ndarray, np.ndarray]:
    """Nodal psi and w (boundary values included) of the unknowns ``y``."""
    full = np.zeros(disc.n_psi + disc.n_w)
    full[slice(None) if disc.unknowns is None else disc.unknowns] = y
    N, M = len(disc.r) - 1, len(disc.theta) - 1
    return _full_psi_w(full, U, N, M, disc.theta, disc.fore_aft)


def _interpolate(field: np.ndarray, r: np.ndarray, theta: np.ndarray,
                 r_to: np.ndarray, theta_to: np.ndarray) -> np.ndarray:
    """Bilinear (in r, then theta) interpolation of a nodal field onto other nodes."""
    along_r = np.array([np.interp(r_to, r, column) for column in field.T]).T
    return np.array([np.interp(theta_to, theta, row) for row in along_r])


def prolong(coarse: Discretisation, y: np.ndarray, fine: Discretisation,
            U: tuple[float, float]) -> np.ndarray:
    """The unknowns of ``fine`` that interpolate the coarse solution ``y`` bilinearly.

    Both grids must span the same R and the same theta range; where the fine grid contains
    the coarse nodes the interpolant equals the coarse field there.
    """
    if not (np.isclose(coarse.r[-1], fine.r[-1]) and np.isclose(coarse.theta[-1],
                                                                 fine.theta[-1])):
        raise ValueError("prolong needs grids on the same R and theta range")
    psi, w = (_interpolate(f, coarse.r, coarse.theta, fine.r, fine.theta)
              for f in psi_w(coarse, y, U))
    idx = np.arange(psi.size).reshape(psi.shape)
    full = np.concatenate([psi.ravel()[_psi_nodes(idx, fine.fore_aft)], w[1:-1].ravel()])
    return full if fine.unknowns is None else full[fine.unknowns]


def excess(fine: Discretisation, y_fine: np.ndarray,
           coarser: list[tuple[Discretisation, np.ndarray]], n: float, Bi: float,
           U: tuple[float, float]) -> float:
    """(J_fine(y_fine) - B) / B, B the least J_fine of the ``coarser`` (grid, unknowns)
    solutions prolonged onto ``fine``.

    Positive: the fine solve is above a feasible point of its own program by that share, so
    it is not the fine grid's minimiser. Negative or zero says nothing against it. Every
    coarser level counts, since a coarser level that is itself off gives a weak bound.
    """
    bound = min(objective(fine, prolong(disc, y, fine, U), n, Bi, U) for disc, y in coarser)
    return (objective(fine, y_fine, n, Bi, U) - bound) / bound


def excesses(levels: list[tuple[Discretisation, np.ndarray]], n: float, Bi: float,
             U: tuple[float, float]) -> list[float]:
    """:func:`excess` of each level against all coarser ones; ``levels`` are (grid, unknowns)
    on one R from the finest, so the list has one entry fewer (none for the coarsest)."""
    return [excess(disc, y, levels[k + 1:], n, Bi, U)
            for k, (disc, y) in enumerate(levels[:-1])]


__all__ = ["excess", "excesses", "objective", "prolong", "psi_w"]
