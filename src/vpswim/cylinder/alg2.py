"""The paper's cylinder solver (App. A.1): augmented Lagrangian ALG2, Fourier in theta.

Discretisation. The in-plane flow is u = psi_theta / r, v = -psi_r with the
streamfunction psi = sum_k psi_k(r) sin(k theta) (odd under y -> -y, so the
flow is divergence-free (A1) exactly), and w = sum_k w_k(r) cos(k theta). The
radial functions are C^1 cubic Hermite elements (no odd-even null modes); the
strain rates (A5) are evaluated at 3 Gauss points per element and at the
azimuths theta_j = j pi / M (full-circle trapezoidal weights). Modes
k < M are kept, for which the discrete azimuthal transforms are exactly
orthogonal, so the quadratic part of the problem splits into one banded
system in r per mode and per field (psi_k: k = 1..M-1, w_k: k = 0..M-1).

Algorithm (Fortin-Glowinski ALG2). With G(u) = (g_rr, g_rtheta, g_rz,
g_thetaz) and Phi(g) = g^(n+1)/(n+1) + Bi g, each iteration
(1) minimises |G(u) - gamma + lambda/rho|^2 over u (the banded solves),
(2) sets gamma = argmin Phi(|gamma|) + rho/2 |gamma - G(u) - lambda/rho|^2
(:func:`vpswim.rheology.project`; gamma = 0 exactly in plugs),
(3) updates lambda += rho (G(u) - gamma).
The banded matrices do not depend on rho, so they are factorised once and
rho is rebalanced freely between the primal and dual residuals.

Forces. F . e = -int lambda . G(phi_e) dA (virtual power), where phi_e is
the discrete lifting of the wall velocity e (supported in the first element):
at a discrete saddle point this is independent of the lifting, and
D = int gamma . lambda dA = int gdot^(n+1) + Bi gdot dA = -F . U exactly.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np
from scipy import fft, sparse
from scipy.interpolate import CubicSpline
from scipy.linalg import lapack

from vpswim._checks import require_choice
from vpswim.cylinder import grid as grid_module
from vpswim.cylinder.grid import PRESETS as GRID_PRESETS
from vpswim.cylinder.grid import Grid, make_grid
from vpswim.cylinder.solution import CylinderSolution
from vpswim.cylinder.yield_surface import outer_yield_radius, resample
from vpswim.rheology import dissipation, project

log = logging.getLogger(__name__)

#: Preset -> radial cells ``n_r`` and azimuthal intervals ``M`` on [0, pi] (from
#: :data:`vpswim.cylinder.grid.PRESETS`), tolerance ``tol`` of the stopping rule,
#: iteration cap ``max_iter`` and what the preset is for (accuracies measured against
#: the next finer preset, see benchmarks/cylinder.py).
PRESETS: dict[str, dict] = {
    "coarse": {"tol": 1e-4, "max_iter": 30_000,
               "use": "tests and CI; |dF|/|F| vs default <= 1e-3 on the benchmark set "
                      "(5e-4 at Bi = 1000, 1e-3 at Bi = 4096, 2e-3 of Fx at Bi = 100, "
                      "delta = 1e-3)"},
    "default": {"tol": 1e-4, "max_iter": 60_000,
                "use": "the force table; 2x the cells of coarse in r and theta; "
                       "|dF|/|F| vs paper <= 3e-4 on the benchmark set"},
    "paper": {"tol": 1e-5, "max_iter": 100_000,
              "use": "reference values and figure 9 fields; 2x the cells of default"},
}
for _name, (_N, _M) in GRID_PRESETS.items():
    PRESETS[_name].update(n_r=_N, M=_M)

#: Over-relaxation of G(u) in the gamma and lambda updates (1 = plain ALG2).
RELAX = 1.6
CHECK_EVERY = 10
#: Force stationarity is judged over windows of this many checks.
DRIFT_WINDOW = 10
#: rho is rebalanced every BALANCE_EVERY checks ...
BALANCE_EVERY = 5
#: Rebalance rho when one residual exceeds the other by this factor ...
BALANCE = 5.0
#: ... multiplying or dividing it by this factor.
RHO_STEP = 2.0
#: Grow R - 1 by this factor when fluid yields beyond r = 1 + EDGE (R - 1) (checked once
#: the energy gap is below GROW_GAP), at most MAX_GROW times.
GROW = 1.6
EDGE = 0.8
GROW_GAP = 1e-2
MAX_GROW = 5
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(3)
_GAUSS_T, _GAUSS_W = 0.5 * (_GAUSS_X + 1.0), 0.5 * _GAUSS_W


@dataclass
class _State:
    """Iterates: Hermite coefficients (2 (N+1), modes) and strain/stress vectors (4, nq, M+1)."""

    psi: np.ndarray
    wk: np.ndarray
    gamma: np.ndarray
    lam: np.ndarray
    rho: float


class Discretisation:
    """Operators of the Hermite-Fourier discretisation on one grid."""

    def __init__(self, grid: Grid):
        self.grid = grid
        r, M = grid.r, grid.M
        N = len(r) - 1
        self.N, self.M, self.ndof = N, M, 2 * (N + 1)
        h = np.diff(r)
        t = np.tile(_GAUSS_T, N)
        e = np.repeat(np.arange(N), len(_GAUSS_T))
        he = h[e]
        self.rq = r[e] + he * t
        self.wq = np.tile(_GAUSS_W, N) * he * self.rq  # quadrature weight x Jacobian r
        # Hermite shape functions and their r-derivatives at the Gauss points
        H = [1 - 3 * t**2 + 2 * t**3, he * (t - 2 * t**2 + t**3), 3 * t**2 - 2 * t**3,
             he * (t**3 - t**2)]
        H1 = [(-6 * t + 6 * t**2) / he, 1 - 4 * t + 3 * t**2, (6 * t - 6 * t**2) / he,
              3 * t**2 - 2 * t]
        H2 = [(-6 + 12 * t) / he**2, (-4 + 6 * t) / he, (6 - 12 * t) / he**2, (6 * t - 2) / he]
        rows = np.repeat(np.arange(len(t)), 4)
        cols = (2 * e[:, None] + np.arange(4)[None, :]).ravel()

        def op(vals: list[np.ndarray]) -> sparse.csr_matrix:
            return sparse.csr_matrix((np.stack(vals, 1).ravel(), (rows, cols)),
                                     shape=(len(t), self.ndof))

        V, V1, V2 = op(H), op(H1), op(H2)
        inv_r = sparse.diags(1.0 / self.rq)
        self.V, self.V1 = V, V1
        self.A = 2.0 * (inv_r @ V1 - inv_r @ inv_r @ V)  # g_rr = k A psi_k (cos)
        self.B = -V2 + inv_r @ V1  # g_rtheta = (B - k^2 C) psi_k (sin)
        self.C = inv_r @ inv_r @ V
        self.E = inv_r @ V  # g_thetaz = -k E w_k (sin); g_rz = V1 w_k (cos)
        self.transposed = [m.T.tocsr() for m in (self.A, self.B, self.C, self.V1, self.E)]
        self.omega = np.full(M + 1, 2.0 * np.pi / M)
        self.omega[[0, M]] = np.pi / M
        self.ks = np.arange(1, M)  # psi modes
        self.kc = np.arange(0, M)  # w modes
        self._factorise()

    # -- the banded systems -------------------------------------------------------------
    def _factorise(self) -> None:
        W = sparse.diags(self.wq)
        AA, BB = self.A.T @ W @ self.A, self.B.T @ W @ self.B
        BC, CC = self.B.T @ W @ self.C, self.C.T @ W @ self.C
        DD, EE = self.V1.T @ W @ self.V1, self.E.T @ W @ self.E
        nd = self.ndof
        self.free_psi = np.arange(2, nd - 2)  # psi = psi_r = 0 at r = 1 (lifted) and R
        self.free_w = np.r_[1, np.arange(2, nd - 2), nd - 1]  # w fixed at r = 1 and R
        self.chol_psi = [self._band((k * k) * AA + BB - (k * k) * (BC + BC.T) + k**4 * CC,
                                    self.free_psi) for k in self.ks]
        self.chol_w = [self._band(DD + (k * k) * EE, self.free_w) for k in self.kc]
        self.K_psi1 = (AA + BB - BC - BC.T + CC).tocsr()
        self.K_w0 = DD.tocsr()

    @staticmethod
    def _band(K: sparse.spmatrix, free: np.ndarray, u: int = 3) -> np.ndarray:
        Kf = K.tocsr()[free][:, free].todia()
        ab = np.zeros((u + 1, len(free)))
        for off, diag in zip(Kf.offsets, Kf.data, strict=True):
            if 0 <= off <= u:
                ab[u - off, off:] = diag[off:]
        c, info = lapack.dpbtrf(ab, lower=0)
        if info != 0:
            raise np.linalg.LinAlgError(f"banded Cholesky failed (info={info})")
        return c

    # -- G and its adjoint -------------------------------------------------------------
    def strain(self, psi: np.ndarray, wk: np.ndarray) -> np.ndarray:
        """G(u) at the quadrature points: shape (4, nq, M+1)."""
        k, kk = self.ks, self.ks**2
        g = np.empty((4, len(self.rq), self.M + 1))
        g[0] = self._cosines((self.A @ psi) * k, 1)
        g[1] = self._sines(self.B @ psi - (self.C @ psi) * kk)
        g[2] = self._cosines(self.V1 @ wk, 0)
        g[3] = -self._sines(((self.E @ wk) * self.kc)[:, 1:])
        return g

    # -- azimuthal transforms (DCT-I / DST-I; exact discrete orthogonality for k < M) -----
    def _cosines(self, a: np.ndarray, k0: int) -> np.ndarray:
        """sum_k a[:, k - k0] cos(k theta_j) for modes k0..M-1."""
        full = np.zeros((a.shape[0], self.M + 1))
        full[:, k0:self.M] = a
        return 0.5 * (fft.dct(full, type=1, axis=1) + full[:, :1])

    def _sines(self, b: np.ndarray) -> np.ndarray:
        """sum_k b[:, k - 1] sin(k theta_j) for modes 1..M-1 (zero at theta = 0, pi)."""
        out = np.zeros((b.shape[0], self.M + 1))
        out[:, 1:self.M] = 0.5 * fft.dst(b, type=1, axis=1)
        return out

    def _cos_modes(self, x: np.ndarray, k0: int) -> np.ndarray:
        """Coefficients of cos(k theta), k = k0..M-1, of values x (weights omega, norms N_k)."""
        c = fft.dct(x, type=1, axis=1)[:, k0:self.M] / self.M
        if k0 == 0:
            c[:, 0] *= 0.5
        return c

    def _sin_modes(self, x: np.ndarray) -> np.ndarray:
        """Coefficients of sin(k theta), k = 1..M-1, of values x."""
        return fft.dst(x[:, 1:self.M], type=1, axis=1) / self.M

    def lift(self, delta: float) -> tuple[np.ndarray, np.ndarray]:
        """Coefficients of the wall velocity (cos th sin d, -sin th sin d, cos d) in element 1."""
        psi = np.zeros((self.ndof, len(self.ks)))
        wk = np.zeros((self.ndof, len(self.kc)))
        psi[0:2, 0] = math.sin(delta)
        wk[0, 0] = math.cos(delta)
        return psi, wk

    def solve_velocity(self, p: np.ndarray, lifted: tuple[np.ndarray, np.ndarray]
                       ) -> tuple[np.ndarray, np.ndarray]:
        """argmin_u |G(u) - p|^2 with the wall values of ``lifted`` (one banded solve per mode)."""
        wp = p * self.wq[None, :, None]
        P_rr, P_rt = self._cos_modes(wp[0], 1), self._sin_modes(wp[1])
        P_rz, P_tz = self._cos_modes(wp[2], 0), self._sin_modes(wp[3])
        k, kk = self.ks, self.ks**2
        At, Bt, Ct, V1t, Et = self.transposed
        rhs_psi = At @ (P_rr * k) + Bt @ P_rt - Ct @ (P_rt * kk)
        rhs_w = V1t @ P_rz
        rhs_w[:, 1:] -= Et @ (P_tz * self.ks)
        psi0, w0 = lifted
        rhs_psi[:, 0] -= self.K_psi1 @ psi0[:, 0]
        rhs_w[:, 0] -= self.K_w0 @ w0[:, 0]
        psi, wk = psi0.copy(), w0.copy()
        psi[self.free_psi] += _banded_solves(self.chol_psi, rhs_psi[self.free_psi])
        wk[self.free_w] += _banded_solves(self.chol_w, rhs_w[self.free_w])
        return psi, wk

    def inner(self, a: np.ndarray, b: np.ndarray) -> float:
        """Discrete int a . b dA over the full circle."""
        return float(np.einsum("cqj,cqj,q,j->", a, b, self.wq, self.omega))

    def integral(self, f: np.ndarray) -> float:
        """Discrete int f dA over the full circle of a scalar field f (nq, M+1)."""
        return float(self.wq @ f @ self.omega)

    def forces(self, lam: np.ndarray, delta: float) -> tuple[float, float]:
        """(Fx, Fz) = -int lambda . G(phi_e) dA for the liftings of e = x and e = z."""
        Fx = -self.inner(lam, self.strain(*self.lift(math.pi / 2))) if delta > 0 else 0.0
        Fz = -self.inner(lam, self.strain(*self.lift(0.0)))
        return Fx, Fz

    def velocity(self, psi: np.ndarray, wk: np.ndarray) -> tuple[np.ndarray, ...]:
        """(u, v, w) at the quadrature points, each (nq, M+1)."""
        u = self._cosines((self.V @ psi) * self.ks / self.rq[:, None], 1)
        v = -self._sines(self.V1 @ psi)
        return u, v, self._cosines(self.V @ wk, 0)


def _banded_solves(factors: list[np.ndarray], rhs: np.ndarray) -> np.ndarray:
    """Solve with the banded Cholesky factor of each mode (column of ``rhs``)."""
    return np.stack([lapack.dpbtrs(c, b, lower=0)[0] for c, b in zip(factors, rhs.T, strict=True)],
                    axis=1)


def _warm_state(disc: Discretisation, sol: CylinderSolution, n: float, Bi: float,
                delta: float, rho: float) -> _State:
    """Iterates interpolated from another solution's (u, v, w) fields.

    The fields are expanded in the azimuthal modes of ``sol``'s grid, the radial
    profiles interpolated by cubic splines onto the new nodes (zero beyond the
    old R), and lambda set to the Herschel-Bulkley stress of G(u), with
    |lambda| <= Bi where G(u) is small.
    """
    th = np.asarray(sol.theta)
    Mo = len(th) - 1
    om = np.full(Mo + 1, 2.0 * np.pi / Mo)
    om[[0, Mo]] = np.pi / Mo
    r_old, nodes = np.asarray(sol.r), disc.grid.r
    inside = nodes <= r_old[-1]

    def radial(profile: np.ndarray, derivative: int = 0) -> np.ndarray:
        return np.where(inside, CubicSpline(r_old, profile)(nodes, derivative), 0.0)

    psi = np.zeros((disc.ndof, len(disc.ks)))
    wk = np.zeros((disc.ndof, len(disc.kc)))
    for i, k in enumerate(disc.ks[disc.ks < Mo]):
        psi[0::2, i] = radial(r_old * ((sol.u * om) @ np.cos(k * th)) / (np.pi * k))
        psi[1::2, i] = radial(-((sol.v * om) @ np.sin(k * th)) / np.pi)
    for i, k in enumerate(disc.kc[disc.kc < Mo]):
        w_k = (sol.w * om) @ np.cos(k * th) / (2.0 * np.pi if k == 0 else np.pi)
        wk[0::2, i], wk[1::2, i] = radial(w_k), radial(w_k, 1)
    lp, lw = disc.lift(delta)
    psi[[0, 1, -2, -1]], wk[[0, -2]] = lp[[0, 1, -2, -1]], lw[[0, -2]]
    g = disc.strain(psi, wk)
    gd = np.sqrt(np.sum(g * g, axis=0))
    eps = 1e-2 * max(float(np.max(gd)), 1e-300)
    lam = g * (np.where(gd > 0, np.maximum(gd, eps), 1.0) ** (n - 1) + Bi / np.maximum(gd, eps))
    return _State(psi, wk, project(g + lam / rho, n, Bi, rho), lam, rho)


def _cold_state(disc: Discretisation, delta: float, rho: float) -> _State:
    psi, wk = disc.lift(delta)
    shape = (4, len(disc.rq), disc.M + 1)
    return _State(psi, wk, np.zeros(shape), np.zeros(shape), rho)


@dataclass
class _Run:
    state: _State
    Fx: float
    Fz: float
    D: float
    gap: float
    residual: float
    iterations: int
    converged: bool
    reason: str


def _iterate(disc: Discretisation, st: _State, n: float, Bi: float, delta: float,
             tol: float, max_iter: int, may_grow: bool) -> _Run:
    """ALG2 iterations until forces stationary, energy gap < tol and residual < tol.

    Every CHECK_EVERY iterations: the relative primal residual |G(u) - gamma| / |gamma|,
    the relative dual residual rho |gamma - gamma_old| / |lambda| (which rho is
    rebalanced against), the forces and the energy gap. If ``may_grow``, stops
    early (reason "grow") once the gap is below GROW_GAP and fluid yields beyond
    r = 1 + EDGE (R - 1).
    """
    edge = int(np.searchsorted(disc.rq, 1.0 + EDGE * (disc.grid.R - 1.0)))
    lifted = disc.lift(delta)
    U = (math.sin(delta), math.cos(delta))
    history: list[tuple[float, float]] = []
    Fx = Fz = D = gap = res = math.nan
    reason = "max_iter"
    it = 0
    for it in range(1, max_iter + 1):
        st.psi, st.wk = disc.solve_velocity(st.gamma - st.lam / st.rho, lifted)
        g = disc.strain(st.psi, st.wk)
        gamma_old = st.gamma
        relaxed = RELAX * g + (1.0 - RELAX) * gamma_old
        st.gamma = project(relaxed + st.lam / st.rho, n, Bi, st.rho)
        st.lam = st.lam + st.rho * (relaxed - st.gamma)
        primal = g - st.gamma
        if it % CHECK_EVERY:
            continue
        tiny = 1e-300
        res = math.sqrt(disc.inner(primal, primal) / max(disc.inner(st.gamma, st.gamma), tiny))
        step = st.gamma - gamma_old
        dual = st.rho * math.sqrt(disc.inner(step, step) / max(disc.inner(st.lam, st.lam), tiny))
        Fx, Fz = disc.forces(st.lam, delta)
        D = disc.integral(dissipation(np.sqrt(np.sum(st.gamma**2, axis=0)), n, Bi))
        gap = abs(D + Fx * U[0] + Fz * U[1]) / D
        history.append((Fx, Fz))
        drift = _remaining_change(history)
        log.debug("it %d rho %.3g res %.2e dual %.2e gap %.2e drift %.2e Fx %.8g Fz %.8g",
                  it, st.rho, res, dual, gap, drift, Fx, Fz)
        if drift < tol and gap < tol and res < tol:
            reason = "forces stationary, energy gap and residual below tol"
            break
        if may_grow and gap < GROW_GAP and np.any(st.gamma[:, edge:] != 0.0):
            reason = "grow"
            break
        if it % (BALANCE_EVERY * CHECK_EVERY) == 0:
            if res > BALANCE * dual:
                st.rho *= RHO_STEP
            elif dual > BALANCE * res:
                st.rho /= RHO_STEP
    return _Run(st, Fx, Fz, D, gap, res, it, reason != "max_iter", reason)


def _remaining_change(history: list[tuple[float, float]]) -> float:
    """Relative change of (Fx, Fz) still to come.

    The changes over the last two windows of checks (DRIFT_WINDOW checks, or a
    tenth of the run if longer, so that slow linear convergence is seen) are
    extrapolated geometrically (ratio capped at 0.95, so a stalled iteration
    counts its last change 20 times).
    """
    w = max(DRIFT_WINDOW, len(history) // 10)
    if len(history) < 2 * w + 1:
        return math.inf
    F0, F1, F2 = (np.asarray(history[i]) for i in (-2 * w - 1, -w - 1, -1))
    d1, d2 = np.abs(F1 - F0), np.abs(F2 - F1)
    q = np.clip(d2 / np.where(d1 > 0, d1, 1.0), 0.0, 0.95)
    remaining = d2 / (1.0 - q)
    floor = 1e-3 * max(float(np.hypot(*F2)), 1e-300)  # a vanishing component is measured vs |F|
    return float(np.max(remaining / np.maximum(np.abs(F2), floor)))


def settings(resolution: str | int) -> dict:
    """Everything that fixes a solve at ``resolution`` besides (n, Bi, delta), as JSON-able
    values: grid sizes and grading, stopping rule, relaxation, rho balancing and R growth
    (the workflow reuses a cached point only if they match)."""
    preset = PRESETS.get(str(resolution), PRESETS["default"])
    return {"sizes": list(grid_module.preset_sizes(resolution)),
            "stop": [preset["tol"], preset["max_iter"], CHECK_EVERY, DRIFT_WINDOW],
            "grading": [grid_module.LAYER_FRACTION, grid_module.LAYER_CAP,
                        grid_module.R_MARGIN, grid_module.R_OBLIQUE, grid_module.GROWTH_MIN],
            "relax": RELAX, "balance": [BALANCE_EVERY, BALANCE, RHO_STEP],
            "grow": [GROW, EDGE, GROW_GAP, MAX_GROW]}


def solve(
    n: float,
    Bi: float,
    delta: float,
    *,
    resolution: str | int = "default",
    tol: float | None = None,
    warm_start: CylinderSolution | None = None,
    max_iter: int | None = None,
    R: float | None = None,
) -> CylinderSolution:
    """ALG2 solution of (A1)-(A6) at (n, Bi, delta), 0 <= delta <= pi/2.

    Parameters
    ----------
    n, Bi, delta
        Power-law index, Bingham number (2.6), motion angle.
    resolution
        A key of :data:`PRESETS` or an integer number of radial cells (then the
        azimuthal intervals follow :func:`vpswim.cylinder.grid.preset_sizes` and the
        tolerances the default preset).
    tol
        Tolerance on the energy gap, the relative residual |G(u) - gamma| and the
        extrapolated relative change of the forces (preset value if None).
    warm_start
        A neighbouring solution (any grid); its fields are interpolated.
    max_iter
        Iteration cap (preset value if None).
    R
        Initial outer radius (from :func:`vpswim.cylinder.grid.initial_radius` if None);
        grown automatically while the yielded zone reaches the last cells.

    Returns
    -------
    CylinderSolution
        Fields at the radial Gauss points (``r[0] > 1``, ``r[-1] < R``; ``grid["R"]``
        is the outer radius) and the azimuths ``theta``.
    """
    start = time.perf_counter()
    if isinstance(resolution, str):
        require_choice("resolution", resolution, tuple(PRESETS))
    preset = PRESETS.get(str(resolution), PRESETS["default"])
    tol = preset["tol"] if tol is None else tol
    max_iter = preset["max_iter"] if max_iter is None else max_iter
    rho = max(Bi, 1.0)
    disc = Discretisation(make_grid(n, Bi, delta, resolution, R))
    st = (_warm_state(disc, warm_start, n, Bi, delta, rho) if warm_start is not None
          else _cold_state(disc, delta, rho))
    total = 0
    for growth in range(MAX_GROW + 1):
        run = _iterate(disc, st, n, Bi, delta, tol, max_iter - total, growth < MAX_GROW)
        total += run.iterations
        if run.reason != "grow":
            break
        grid = disc.grid.extended(1.0 + GROW * (disc.grid.R - 1.0))
        log.info("yielded zone reaches R = %.4g; extending to %.4g", disc.grid.R, grid.R)
        disc, st = Discretisation(grid), _extended_state(run.state, grid)
    return _solution(disc, run, n, Bi, delta, total, time.perf_counter() - start, growth)


def _extended_state(st: _State, grid: Grid) -> _State:
    """Iterates on an outward extension of the grid: zero velocity and stress in the new cells."""
    ndof, nq = 2 * len(grid.r), len(_GAUSS_T) * (len(grid.r) - 1)

    def pad(a: np.ndarray, axis: int, size: int) -> np.ndarray:
        width = [(0, 0)] * a.ndim
        width[axis] = (0, size - a.shape[axis])
        return np.pad(a, width)

    return _State(pad(st.psi, 0, ndof), pad(st.wk, 0, ndof), pad(st.gamma, 1, nq),
                  pad(st.lam, 1, nq), st.rho)


def _solution(disc: Discretisation, run: _Run, n: float, Bi: float, delta: float,
              iterations: int, seconds: float, growth: int) -> CylinderSolution:
    st = run.state
    u, v, w = disc.velocity(st.psi, st.wk)
    gammadot = np.sqrt(np.sum(st.gamma**2, axis=0))
    tau = np.sqrt(np.sum(st.lam**2, axis=0))
    r_y = outer_yield_radius(disc.rq, gammadot, n)
    inside = bool(np.all(r_y < disc.grid.R))  # NaN where the last point is yielded
    reason = run.reason + ("" if inside else "; yielded zone reaches R")
    grid = {**disc.grid.describe(), "points": "gauss", "rho": st.rho, "R_growths": growth}
    return CylinderSolution(
        n=n, Bi=Bi, delta=delta, Fx=run.Fx, Fz=run.Fz, D=run.D, energy_gap=run.gap,
        residual=run.residual, iterations=iterations, seconds=seconds,
        converged=run.converged and inside, reason=reason, method="alg2", r=disc.rq,
        theta=disc.grid.theta, u=u, v=v, w=w, gammadot=gammadot, tau=tau,
        r_yield=resample(disc.grid.theta, r_y), grid=grid,
    )
