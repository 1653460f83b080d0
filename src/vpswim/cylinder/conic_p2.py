"""Taylor–Hood P2 discretisation of the minimum principle (App. A.1) on a triangulated polar grid.

The velocity (u_x, u_y, w) is continuous and piecewise quadratic on the triangles of the
polar grid ``1 = r_0 < ... < r_N = R``, ``0 = theta_0 < ... < theta_M = pi`` (each cell
split along one diagonal, the two diagonals alternating like a chequerboard, so that for
even M the mesh is mirror-symmetric about theta = pi/2). The in-plane flow is divergence
free in the Taylor–Hood sense: int q div u dA = 0 for every continuous piecewise-linear q
(the rows ``E``, exact by the edge-midpoint rule). The strain rates (A5) are linear on each
triangle; in Cartesian components

    g = (d_x u_x - d_y u_y, d_y u_x + d_x u_y, d_x w, d_y w),  gdot = |g|,

which is the polar (g_rr, g_rtheta, g_rz, g_thetaz) of
:mod:`~vpswim.cylinder.conic_discrete` rotated, and J = int [gdot^(n+1)/(n+1) + Bi gdot] dA
is taken at the triangle's three vertices with weight area / 3 each (doubled for the mirror
half theta in [-pi, 0]): for a convex integrand and linear g this bounds the exact integral
from above. The wall r = 1 is the polygon through the nodes theta_j, on which the velocity
is (U_x, 0, U_z); it vanishes on r = R, and u_y = 0 on the symmetry line y = 0.

Against the staggered grid of :mod:`~vpswim.cylinder.conic_discrete`, whose F_z near
delta = pi/2 at large Bi converges slowly in theta, this element resolves F_z there on far
fewer azimuthal cells, at several times the cost of a cell (benchmarks/p2_element.py
measures both). Its levels are not nested (a coarse chord is not a union of fine ones), so
the nested-level check of :mod:`vpswim.cylinder.nesting` does not apply to them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

#: Strain-rate components per quadrature point.
N_STRAIN = 4
#: Local midpoint nodes 3, 4, 5 of a triangle sit on the edges opposite vertices 0, 1, 2.
_EDGES = ((1, 2), (2, 0), (0, 1))
#: Barycentric coordinates of the vertices (the quadrature points) and of the edge
#: midpoints (the exact rule for the quadratic integrand of the divergence rows).
_VERTICES = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
_MIDPOINTS = ((0.0, 0.5, 0.5), (0.5, 0.0, 0.5), (0.5, 0.5, 0.0))


@dataclass
class P2Discretisation:
    """Linear maps from unknowns and wall velocity to strain rates and divergence rows.

    The attributes ``r``, ``theta``, ``G``, ``C``, ``weight``, ``corner`` (the quadrature
    point's vertex, flat index i (M + 1) + j) and ``fore_aft`` mean what they mean for
    :class:`~vpswim.cylinder.conic_discrete.Discretisation`; ``E`` (rows on the unknowns)
    and ``Ec`` (per unit (U_x, U_z)) are the divergence constraints E y + Ec U = 0, one per
    vertex but the last (their sum vanishes identically); ``free`` are the unknown
    components (node * 3 + k, k = u_x, u_y, w) and ``lift`` their values per unit U on the
    boundary.
    """

    r: np.ndarray
    theta: np.ndarray
    G: sp.csr_matrix
    C: np.ndarray
    weight: np.ndarray
    corner: np.ndarray
    E: sp.csr_matrix
    Ec: np.ndarray
    free: np.ndarray
    lift: np.ndarray
    fore_aft: bool = False

    @property
    def n_strain(self) -> int:
        """Strain-rate components per quadrature point."""
        return N_STRAIN

    def nodal_fields(self, x: np.ndarray, U: tuple[float, float]) -> dict[str, np.ndarray]:
        """Radial u, azimuthal v and axial w on the grid's vertices (N + 1, M + 1)."""
        full = self.lift @ np.asarray(U, dtype=float)
        full[self.free] = x
        shape = (len(self.r), len(self.theta))
        ux, uy, w = (full[k:3 * shape[0] * shape[1]:3].reshape(shape) for k in range(3))
        c, s = np.cos(self.theta), np.sin(self.theta)
        return {"u": ux * c + uy * s, "v": -ux * s + uy * c, "w": w}


def triangles(N: int, M: int) -> np.ndarray:
    """Vertex indices (counter-clockwise) of the 2 N M triangles of the polar grid's cells."""
    i, j = (g.ravel() for g in np.meshgrid(np.arange(N), np.arange(M), indexing="ij"))
    a, b = i * (M + 1) + j, (i + 1) * (M + 1) + j
    c, d = b + 1, a + 1
    even = (i + j) % 2 == 0
    first = np.where(even[:, None], np.column_stack([a, b, c]), np.column_stack([a, b, d]))
    second = np.where(even[:, None], np.column_stack([a, c, d]), np.column_stack([b, c, d]))
    return np.vstack([first, second])


def _gradients(grad_l: np.ndarray, l: tuple[float, float, float]) -> np.ndarray:
    """Gradients (triangles, 6, 2) of the six P2 basis functions at barycentric point l,
    from the gradients (triangles, 3, 2) of the barycentric coordinates."""
    out = np.empty((grad_l.shape[0], 6, 2))
    for k in range(3):
        out[:, k] = (4.0 * l[k] - 1.0) * grad_l[:, k]
    for m, (p, q) in enumerate(_EDGES):
        out[:, 3 + m] = 4.0 * (l[p] * grad_l[:, q] + l[q] * grad_l[:, p])
    return out


def build(r: np.ndarray, theta: np.ndarray) -> P2Discretisation:
    """Assemble the P2 operators on the grid ``r`` x ``theta`` (theta from 0 to pi)."""
    if not np.isclose(theta[-1], np.pi):
        raise ValueError(f"the P2 grid covers theta in [0, pi], not [0, {theta[-1]}]")
    N, M = len(r) - 1, len(theta) - 1
    nv = (N + 1) * (M + 1)
    rr, tt = (g.ravel() for g in np.meshgrid(r, theta, indexing="ij"))
    xy = np.column_stack([rr * np.cos(tt), rr * np.sin(tt)])
    T = triangles(N, M)
    nt = len(T)
    edges = np.sort(np.concatenate([T[:, list(e)] for e in _EDGES]), axis=1)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    nodes = np.hstack([T, nv + inverse.reshape(3, nt).T])
    n_nodes = nv + len(unique)

    P = xy[T]
    d1, d2 = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    area = 0.5 * (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    grad_l = np.empty((nt, 3, 2))
    for k in range(3):
        p, q = (k + 1) % 3, (k + 2) % 3
        grad_l[:, k, 0] = (P[:, p, 1] - P[:, q, 1]) / (2.0 * area)
        grad_l[:, k, 1] = (P[:, q, 0] - P[:, p, 0]) / (2.0 * area)

    # Boundary nodes: a vertex row i = 0 / N or column j = 0 / M, and the midpoints of the
    # edges joining two such vertices along that boundary.
    vi, vj = np.divmod(np.arange(nv), M + 1)
    ei, ej = vi[unique], vj[unique]

    def on(rows: np.ndarray, value: int) -> np.ndarray:
        return np.concatenate([rows[0] == value, (rows[1] == value).all(axis=1)])

    wall, outer = on((vi, ei), 0), on((vi, ei), N)
    axis = on((vj, ej), 0) | on((vj, ej), M)
    fixed = np.zeros((n_nodes, 3), dtype=bool)
    fixed[wall | outer] = True
    fixed[axis, 1] = True
    lift = np.zeros((n_nodes, 3, 2))
    lift[wall, 0, 0] = 1.0
    lift[wall, 2, 1] = 1.0
    lift = lift.reshape(3 * n_nodes, 2)
    free = np.flatnonzero(~fixed.ravel())

    # Strain rates at the vertices: rows 4 q + c, q = 3 t + k.
    comps = (((0, 0, 1.0), (1, 1, -1.0)), ((0, 1, 1.0), (1, 0, 1.0)), ((2, 0, 1.0),),
             ((2, 1, 1.0),))
    rows, cols, vals = [], [], []
    for k, l in enumerate(_VERTICES):
        grad = _gradients(grad_l, l)
        q = 3 * np.arange(nt) + k
        for c, terms in enumerate(comps):
            for field, direction, sign in terms:
                rows.append(np.repeat(N_STRAIN * q + c, 6))
                cols.append((3 * nodes + field).ravel())
                vals.append(sign * grad[:, :, direction].ravel())
    Gall = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                         shape=(N_STRAIN * 3 * nt, 3 * n_nodes))

    # Divergence rows: int lambda_v div u dA by the edge-midpoint rule.
    rows, cols, vals = [], [], []
    for l in _MIDPOINTS:
        grad = _gradients(grad_l, l)
        for k in range(3):
            for field in (0, 1):
                rows.append(np.repeat(T[:, k], 6))
                cols.append((3 * nodes + field).ravel())
                vals.append((l[k] * area / 3.0)[:, None] * grad[:, :, field].ravel().reshape(
                    nt, 6))
    vals = [v.ravel() for v in vals]
    Eall = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                         shape=(nv, 3 * n_nodes))[:-1]
    # each row scaled to unit norm: the same constraints, better conditioned for Clarabel
    Eall = sp.diags(1.0 / sp.linalg.norm(Eall, axis=1)) @ Eall
    return P2Discretisation(
        r=np.asarray(r, dtype=float), theta=np.asarray(theta, dtype=float),
        G=Gall[:, free].tocsr(), C=Gall @ lift, weight=2.0 * np.repeat(area / 3.0, 3),
        corner=T.ravel(), E=Eall[:, free].tocsr(), Ec=Eall @ lift, free=free, lift=lift)
