"""Staggered streamfunction–axial-velocity discretisation for the conic solver (App. A.1).

The in-plane flow is ``u = psi_theta / r``, ``v = -psi_r`` (so (A1) holds exactly)
and the axial velocity is ``w``; both live on the nodes of a polar grid
``1 = r_0 < ... < r_N = R``, ``0 = theta_0 < ... < theta_M = pi`` (the y -> -y
symmetry makes psi odd and w even in theta, so psi = 0 on theta = 0, pi). The
strain rates (A5) sit where their compact differences are centred:

* ``g_rr = 2 u_r`` at cell centres, ``g_rtheta = v_r + (u_theta - v)/r`` at nodes,
* ``g_rz = w_r`` on radial edges and ``g_thetaz = w_theta / r`` on azimuthal edges.

Each cell is split into four quarters, one per corner; a quarter's strain-rate
vector takes g_rr from its cell, g_rtheta from its corner and the w-gradients from
the two cell edges meeting at that corner. A quarter (or, with the "diagonal"
rule, the two quarters on one diagonal, each standing for half the cell) is one
quadrature point of
J = int [gdot^(n+1)/(n+1) + Bi gdot] dA with gdot^2 = g_rr^2 + g_rtheta^2 +
g_rz^2 + g_thetaz^2, its weight being the quarter's area (doubled for the mirror
half theta in [-pi, 0]). The boundary data (A.1) enter linearly in the wall
velocity U = (sin delta, cos delta).

Purely transverse motion (delta = pi/2) has a second mirror plane, x = 0: reflecting
x -> -x and reversing the flow maps the problem onto itself, and its minimiser is unique,
so psi is even and u odd about theta = pi/2. A ``fore_aft`` grid covers
theta in [0, pi/2] only, with psi free on theta = pi/2 (the natural condition
psi_theta = 0 of the minimum principle), u mirrored oddly across it and every weight
doubled again: the same discrete J* with half the unknowns.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp

#: Number of strain-rate components per quadrature point.
N_STRAIN = 4
#: Corners (a, b) of cell (i, j) carrying a quadrature point, i.e. node (i + a, j + b):
#: all four quarters, or the two quarters on one diagonal (half the cones; every
#: node and edge is still sampled, so no null modes).
CORNERS: dict[str, tuple[tuple[int, int], ...]] = {
    "quarter": ((0, 0), (0, 1), (1, 0), (1, 1)),
    "diagonal": ((0, 0), (1, 1)),
}


@dataclass
class Discretisation:
    """Linear map from unknowns and wall velocity to quadrature-point strain rates.

    Attributes
    ----------
    r, theta
        Node radii and azimuths.
    G
        Sparse (N_STRAIN * nq, n_psi + n_w): strain rates from the unknowns,
        components of point q in rows ``4q .. 4q + 3`` (after :func:`restrict`, two
        components per point and the kept unknowns only).
    C
        Dense (rows of G, 2): strain rates of the boundary data per unit
        (U_x, U_z) with the unknowns set to zero.
    weight
        Quadrature weights (areas, whole cross-section), length nq.
    corner
        Flat node index (i * (M + 1) + j) of each point's corner, length nq.
    n_psi, n_w
        Numbers of unknown psi (interior nodes) and w (nodes with 0 < i < N).
    unknowns
        Indices into (psi, w) of the columns of G (None: all; see :func:`restrict`).
    fore_aft
        The grid covers theta in [0, pi/2] of a fore-aft symmetric transverse flow
        (module doc); :func:`unfold` extends its fields to [0, pi].
    E, Ec
        Linear equality constraints E y + Ec U = 0 on the unknowns: None, since the
        streamfunction makes the flow divergence-free exactly (the P2 element of
        :mod:`~vpswim.cylinder.conic_p2` has them).
    """

    r: np.ndarray
    theta: np.ndarray
    G: sp.csr_matrix
    C: np.ndarray
    weight: np.ndarray
    corner: np.ndarray
    n_psi: int
    n_w: int
    unknowns: np.ndarray | None = None
    fore_aft: bool = False
    E: sp.csr_matrix | None = None
    Ec: np.ndarray | None = None

    @property
    def n_strain(self) -> int:
        """Strain-rate components per quadrature point (rows of G per point)."""
        return self.G.shape[0] // self.weight.size

    def nodal_fields(self, x: np.ndarray, U: tuple[float, float]) -> dict[str, np.ndarray]:
        """Velocities (u, v, w) on the nodes from the unknowns ``x`` and wall velocity U."""
        N, M = len(self.r) - 1, len(self.theta) - 1
        if self.unknowns is not None:
            full = np.zeros(self.n_psi + self.n_w)
            full[self.unknowns] = x
            x = full
        psi, w = _full_psi_w(x, U, N, M, self.theta, self.fore_aft)
        dth = np.diff(self.theta)
        u_edge = np.diff(psi, axis=1) / (self.r[:, None] * dth[None, :])
        last = -u_edge[:, -1:] if self.fore_aft else u_edge[:, -1:]
        u_ext = np.concatenate([u_edge[:, :1], u_edge, last], axis=1)
        u = 0.5 * (u_ext[:, 1:] + u_ext[:, :-1])
        v = np.empty_like(psi)
        v[0] = -U[0] * np.sin(self.theta)
        v[-1] = 0.0
        v[1:-1] = -(psi[2:] - psi[:-2]) / (self.r[2:] - self.r[:-2])[:, None]
        return {"u": u, "v": v, "w": w}


def restrict(disc: Discretisation, motion: str) -> Discretisation:
    """The discretisation for purely transverse (delta = pi/2) or axial (delta = 0) motion.

    With U_z = 0 the discrete J is even in w, with U_x = 0 even in psi; being convex, it
    then has a minimiser with w = 0 (psi = 0), so the w-unknowns and (g_rz, g_thetaz)
    rows (the psi-unknowns and (g_rr, g_rtheta) rows) can be dropped: same J*, same
    dJ*/dU, a cone of three components in place of five. ``motion`` is "transverse"
    or "axial".
    """
    if disc.unknowns is not None:
        raise ValueError("the discretisation is restricted already")
    comps, cols = (((0, 1), np.arange(disc.n_psi)) if motion == "transverse"
                   else ((2, 3), disc.n_psi + np.arange(disc.n_w)))
    nq = disc.weight.size
    rows = (np.arange(nq)[:, None] * N_STRAIN + np.array(comps)[None, :]).ravel()
    return replace(disc, G=disc.G[rows][:, cols].tocsr(), C=disc.C[rows], unknowns=cols)


def unfold(disc: Discretisation, field: np.ndarray, odd: bool = False
           ) -> tuple[np.ndarray, np.ndarray]:
    """(theta, field) on [0, pi]: a ``fore_aft`` grid's nodal field (last axis theta)
    mirrored about pi/2, even or ``odd``; any other grid's unchanged."""
    if not disc.fore_aft:
        return disc.theta, field
    mirror = field[..., -2::-1]
    return (np.concatenate([disc.theta, np.pi - disc.theta[-2::-1]]),
            np.concatenate([field, -mirror if odd else mirror], axis=-1))


def _psi_nodes(idx: np.ndarray, fore_aft: bool) -> np.ndarray:
    """Flat indices of the unknown psi: interior nodes, and theta = pi/2 if ``fore_aft``."""
    return (idx[1:-1, 1:] if fore_aft else idx[1:-1, 1:-1]).ravel()


def _full_psi_w(
    x: np.ndarray, U: tuple[float, float], N: int, M: int, theta: np.ndarray, fore_aft: bool
) -> tuple[np.ndarray, np.ndarray]:
    """Nodal psi and w including the boundary values (A.1)."""
    idx = np.arange((N + 1) * (M + 1)).reshape(N + 1, M + 1)
    ip = _psi_nodes(idx, fore_aft)
    psi = np.zeros((N + 1, M + 1))
    psi[0] = U[0] * np.sin(theta)
    psi.flat[ip] = x[:ip.size]
    w = np.zeros((N + 1, M + 1))
    w[0] = U[1]
    w[1:-1] = x[ip.size:].reshape(N - 1, M + 1)
    return psi, w


def _node_maps(N: int, M: int, fore_aft: bool
               ) -> tuple[sp.csr_matrix, sp.csr_matrix, np.ndarray]:
    """Injections of the unknown psi (:func:`_psi_nodes`) and w (0 < i < N) into nodal
    vectors, and the (N + 1, M + 1) array of flat node indices."""
    nn = (N + 1) * (M + 1)
    idx = np.arange(nn).reshape(N + 1, M + 1)
    ip = _psi_nodes(idx, fore_aft)
    Spsi = sp.csr_matrix((np.ones(ip.size), (ip, np.arange(ip.size))), shape=(nn, ip.size))
    iw = idx[1:-1, :].ravel()
    Sw = sp.csr_matrix((np.ones(iw.size), (iw, np.arange(iw.size))), shape=(nn, iw.size))
    return Spsi, Sw, idx


def _diff(n_out: int, lo: np.ndarray, hi: np.ndarray, scale: np.ndarray, n_in: int
          ) -> sp.csr_matrix:
    """Sparse rows ``scale * (f[hi] - f[lo])``."""
    rows = np.arange(n_out)
    data = np.concatenate([scale, -scale])
    return sp.csr_matrix(
        (data, (np.concatenate([rows, rows]), np.concatenate([hi, lo]))), shape=(n_out, n_in)
    )


def _g_rtheta(r: np.ndarray, h: np.ndarray, dth: np.ndarray, v_e: sp.csr_matrix,
              u_e: sp.csr_matrix, off_vw: int, fore_aft: bool) -> sp.csr_matrix:
    """Rows of g_rtheta = v_r + (u_theta - v) / r at the nodes (zero rows at j = 0, and at
    j = M unless ``fore_aft``).

    v_r and v at node i are the centred difference and the h-weighted mean of the
    radial edges i -/+ 1/2 (one-sided at the wall, where v = v_wall, and at R, where
    v = 0); u_theta the centred difference of the azimuthal edges j -/+ 1/2 (at
    theta = pi/2 of a ``fore_aft`` grid, edge M + 1/2 is the odd mirror of M - 1/2).
    """
    N, M = len(r) - 1, len(dth)
    j_end = M + 1 if fore_aft else M
    i, j = (g.ravel() for g in np.meshgrid(np.arange(N + 1), np.arange(1, j_end),
                                           indexing="ij"))
    row = i * (M + 1) + j
    ri = r[i]
    # u_theta / r: edges (i, j -/+ 1/2); the mirror edge adds -c to edge (i, M - 1/2)
    inner = j < M
    dth_hi = np.where(inner, dth[np.minimum(j, M - 1)], dth[j - 1])
    c = 2.0 / ((dth_hi + dth[j - 1]) * ri)
    Ku = sp.csr_matrix((np.concatenate([c[inner], -c, -c[~inner]]),
                        (np.concatenate([row[inner], row, row[~inner]]),
                         np.concatenate([(i * M + j)[inner], i * M + j - 1,
                                         (i * M + j - 1)[~inner]]))),
                       shape=((N + 1) * (M + 1), u_e.shape[0]))
    # v_r - v / r: radial edges (i - 1/2, j) below and (i + 1/2, j) above
    hl = np.where(i > 0, h[np.maximum(i - 1, 0)], 0.0)
    hr = np.where(i < N, h[np.minimum(i, N - 1)], 0.0)
    s = hl + hr
    above = np.where(i == 0, 2.0 / np.where(hr > 0, hr, 1.0),
                     np.where(i == N, 0.0, 2.0 / s - hl / (s * ri)))
    below = np.where(i == N, -2.0 / np.where(hl > 0, hl, 1.0),
                     np.where(i == 0, 0.0, -2.0 / s - hr / (s * ri)))
    has_above, has_below = i < N, i > 0
    Kv = sp.csr_matrix((np.concatenate([above[has_above], below[has_below]]),
                        (np.concatenate([row[has_above], row[has_below]]),
                         np.concatenate([(i * (M + 1) + j)[has_above],
                                         ((i - 1) * (M + 1) + j)[has_below]]))),
                       shape=((N + 1) * (M + 1), v_e.shape[0]))
    # the wall: v = v_wall enters v_r (one-sided) and v / r
    wall = i == 0
    Kd = sp.csr_matrix((-(2.0 / h[0] + 1.0 / r[0]) * np.ones(wall.sum()),
                        (row[wall], off_vw + j[wall])), shape=((N + 1) * (M + 1), u_e.shape[1]))
    return (Kv @ v_e + Ku @ u_e + Kd).tocsr()


def build(r: np.ndarray, theta: np.ndarray, quadrature: str = "quarter",
          fore_aft: bool = False) -> Discretisation:
    """Assemble the strain-rate operators on the grid ``r`` x ``theta`` (see module doc).

    ``quadrature`` is a key of :data:`CORNERS`. With ``fore_aft`` ``theta`` ends at pi/2
    and the result is the transverse program (:func:`restrict`) of the symmetric flow.
    """
    if fore_aft and not np.isclose(theta[-1], 0.5 * np.pi):
        raise ValueError(f"a fore_aft grid ends at theta = pi/2, not {theta[-1]}")
    N, M = len(r) - 1, len(theta) - 1
    nn = (N + 1) * (M + 1)
    h = np.diff(r)
    dth = np.diff(theta)
    Spsi, Sw, idx = _node_maps(N, M, fore_aft)
    # Augmented node vector: [psi (nn), w (nn), v_wall (M + 1)]; v_wall = -Ux sin(theta).
    na = 2 * nn + (M + 1)
    off_w, off_vw = nn, 2 * nn

    # u on azimuthal edges (i, j+1/2): (psi[i, j+1] - psi[i, j]) / (r_i dth_j)
    ii, jj = np.meshgrid(np.arange(N + 1), np.arange(M), indexing="ij")
    u_e = _diff(ii.size, idx[ii, jj].ravel(), idx[ii, jj + 1].ravel(),
                (1.0 / (r[ii] * dth[jj])).ravel(), na)
    eu = lambda i, j: i * M + j  # noqa: E731  (azimuthal-edge index)
    # v on radial edges (i+1/2, j): -(psi[i+1, j] - psi[i, j]) / h_i
    ii, jj = np.meshgrid(np.arange(N), np.arange(M + 1), indexing="ij")
    v_e = _diff(ii.size, idx[ii, jj].ravel(), idx[ii + 1, jj].ravel(), (-1.0 / h[ii]).ravel(), na)
    ev = lambda i, j: i * (M + 1) + j  # noqa: E731  (radial-edge index)

    # g_rr at cell centres (i+1/2, j+1/2) = 2 (u[i+1, j+1/2] - u[i, j+1/2]) / h_i
    ii, jj = np.meshgrid(np.arange(N), np.arange(M), indexing="ij")
    D = _diff(ii.size, eu(ii, jj).ravel(), eu(ii + 1, jj).ravel(), (2.0 / h[ii]).ravel(),
              u_e.shape[0])
    g_rr = (D @ u_e).tocsr()

    # g_rtheta at nodes: v_r + (u_theta - v) / r; zero on theta = 0, pi by symmetry.
    # Node (i, j), 0 < j < M, is row i (M + 1) + j: a combination of rows of v_e and u_e
    # (and, at the wall, of the v_wall column).
    g_rt = _g_rtheta(r, h, dth, v_e, u_e, off_vw, fore_aft)

    # w_r on radial edges and w_theta / r on azimuthal edges
    ii, jj = np.meshgrid(np.arange(N), np.arange(M + 1), indexing="ij")
    w_r = _diff(ii.size, off_w + idx[ii, jj].ravel(), off_w + idx[ii + 1, jj].ravel(),
                (1.0 / h[ii]).ravel(), na)
    ii, jj = np.meshgrid(np.arange(N + 1), np.arange(M), indexing="ij")
    w_t = _diff(ii.size, off_w + idx[ii, jj].ravel(), off_w + idx[ii, jj + 1].ravel(),
                (1.0 / (r[ii] * dth[jj])).ravel(), na)

    # Quadrature points: cell (i, j), corner (a, b).
    corners = np.array(CORNERS[quadrature])
    ci, cj, k = (g.ravel() for g in np.meshgrid(np.arange(N), np.arange(M),
                                                np.arange(len(corners)), indexing="ij"))
    a, b = corners[k, 0], corners[k, 1]
    cell = ci * M + cj
    ni, nj = ci + a, cj + b
    comps = [g_rr[cell], g_rt[idx[ni, nj]], w_r[ev(ci, nj)], w_t[eu(ni, cj)]]
    nq = cell.size
    stacked = sp.vstack(comps).tocsr()
    perm = (np.arange(N_STRAIN)[None, :] * nq + np.arange(nq)[:, None]).ravel()
    Gaug = stacked[perm]
    rmid = 0.5 * (r[:-1] + r[1:])
    r_lo = np.where(a == 0, r[ci], rmid[ci])
    r_hi = np.where(a == 0, rmid[ci], r[ci + 1])
    mirrors = 4.0 if fore_aft else 2.0
    weight = mirrors * (2.0 / len(corners)) * dth[cj] * 0.5 * (r_hi**2 - r_lo**2)

    # Split the augmented columns into unknowns and boundary data.
    lift = sp.vstack([sp.hstack([Spsi, sp.csr_matrix((nn, Sw.shape[1]))]),
                      sp.hstack([sp.csr_matrix((nn, Spsi.shape[1])), Sw]),
                      sp.csr_matrix((M + 1, Spsi.shape[1] + Sw.shape[1]))]).tocsr()
    G = (Gaug @ lift).tocsr()
    bx = np.zeros(na)
    bx[idx[0]] = np.sin(theta)
    bx[off_vw:] = -np.sin(theta)
    bz = np.zeros(na)
    bz[off_w + idx[0]] = 1.0
    C = np.column_stack([Gaug @ bx, Gaug @ bz])
    disc = Discretisation(r=r, theta=theta, G=G, C=C, weight=weight, corner=idx[ni, nj],
                          n_psi=Spsi.shape[1], n_w=Sw.shape[1], fore_aft=fore_aft)
    return restrict(disc, "transverse") if fore_aft else disc
