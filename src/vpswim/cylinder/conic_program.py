"""The discrete minimum principle of App. A.1 as a conic program for Clarabel.

Minimise sum_q a_q [phi(t_q) + Bi t_q] subject to (t_q, g_q) in SOC(5) (SOC(3) for
purely transverse or axial motion, :func:`conic_discrete.restrict`), where
g_q = G y + C U are the strain rates (A5) at quadrature point q
(:mod:`vpswim.cylinder.conic_discrete`) and phi(t) = t^(n+1)/(n+1):

* n = 1: phi goes into the quadratic objective (no extra cone);
* n = 1/2 and n = 2: phi(t) <= s_q / (n+1) through two rotated second-order cones
  (t^2 <= s m, m^2 <= t for n = 1/2; t^2 <= m, m^2 <= s t for n = 2);
* other n: Clarabel's power cone s^(1/(n+1)) >= |t| (less robust in 2D).

A discretisation with linear constraints E y + Ec U = 0 (the divergence rows of the P2
element, :mod:`vpswim.cylinder.conic_p2`) adds them as a zero cone. The drag is
F = -dJ*/dU, read off the duals z of the cone rows: by the envelope theorem
dJ*/dU_k = -z . db/dU_k, so F_k = z . db/dU_k (A6), the zero cone's rows included.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import clarabel
import numpy as np
import scipy.sparse as sp

from vpswim.cylinder.conic_discrete import Discretisation
from vpswim.cylinder.conic_p2 import P2Discretisation


@dataclass
class ConicResult:
    """Raw output of one Clarabel solve.

    Attributes
    ----------
    y
        Unknown psi and w values.
    gammadot, tau
        Strain-rate and stress invariants at the quadrature points
        (tau = |dual of g_q| / a_q).
    F
        (Fx, Fz) from the duals.
    objective, gap
        Primal objective J* and relative duality gap.
    status, iterations, seconds
        Clarabel's status string (or STALLED), iteration count and solve time.
    gap_tol
        The duality-gap tolerance of the accepted attempt.
    """

    y: np.ndarray
    gammadot: np.ndarray
    tau: np.ndarray
    F: np.ndarray
    objective: float
    gap: float
    status: str
    iterations: int
    seconds: float
    gap_tol: float


def _rows(nq: int, terms: list[tuple[int, float]], n_var: int) -> sp.csr_matrix:
    """nq rows, row q = sum of coef * x[offset + q] over ``terms``."""
    q = np.arange(nq)
    rows = np.concatenate([q for _ in terms])
    cols = np.concatenate([off + q for off, _ in terms])
    vals = np.concatenate([np.full(nq, c) for _, c in terms])
    return sp.csr_matrix((vals, (rows, cols)), shape=(nq, n_var))


def _interleave(blocks: list[sp.csr_matrix], nq: int) -> sp.csr_matrix:
    """Stack blocks of nq rows so that point q's rows are contiguous."""
    k = len(blocks)
    perm = (np.arange(k)[None, :] * nq + np.arange(nq)[:, None]).ravel()
    return sp.vstack(blocks).tocsr()[perm]


#: A plain-tolerance solve is stopped as STALLED once its relative duality gap and both
#: residuals are below STALL_FACTOR times its tolerance and the gap has not halved over the
#: last STALL_ITERATIONS iterations (Clarabel otherwise creeps on at steps of 1e-3 until it
#: reports AlmostSolved); benchmarks/tight_stall.py.
STALL_FACTOR = 100.0
STALL_ITERATIONS = 4
#: The window's tight solves of the quadratic program (n = 1) are stopped the same way once
#: the gap is below TIGHT_STALL_GAP[n]; the rotated-cone programs never are, their Fx still
#: moves after the gap stalls (benchmarks/tight_stall.py).
TIGHT_STALL_GAP: dict[float, float] = {1.0: 1e-9}
STALLED = "Stalled"
#: Grids of more cells than the `default` preset's largest level (80 x 40, past the window's
#: edge) are solved with iterative refinement: without it Clarabel's "Solved" leaves J_h
#: above the grid's minimum by more the finer the grid (benchmarks/axial_symmetry.py).
REFINE_CELLS = 80 * 40
#: Statuses accepted as a solution (Clarabel's, and STALLED).
SOLVED = ("Solved", "AlmostSolved", STALLED)


def _stall_callback(limit: float, res_limit: float | None = None
                    ) -> Callable[[clarabel.DefaultInfo], bool]:
    """Clarabel termination callback: True once the iterate has stalled with its gap
    below ``limit`` and its residuals below ``res_limit`` (None: ``limit``)."""
    gaps: list[float] = []
    res_limit = limit if res_limit is None else res_limit

    def stalled(info: clarabel.DefaultInfo) -> bool:
        gaps.append(info.gap_rel)
        return bool(len(gaps) > STALL_ITERATIONS and gaps[-1] <= limit
                    and max(info.res_primal, info.res_dual) <= res_limit
                    and gaps[-1] > 0.5 * gaps[-1 - STALL_ITERATIONS])

    return stalled


def solve_program(disc: Discretisation | P2Discretisation, n: float, Bi: float,
                  U: tuple[float, float], tol: float, gap_tol: float | None = None,
                  refine: bool | None = None) -> ConicResult:
    """Build and solve the conic program; return the fields and dual forces.

    ``tol`` is Clarabel's relative feasibility and duality-gap tolerance; ``gap_tol``, if
    given, a tighter one for the duality gap alone; ``refine`` overrides the rule below
    for the first attempt (benchmarks/window_tolerance.py compares the two).

    Iterative refinement of the KKT solves is on for grids of more than REFINE_CELLS
    cells. On coarser ones it is off (it cost ~40% of the time and changed the forces
    by < 1e-7) unless a first attempt ends unsolved, or the program is the quadratic
    one (n = 1) and ``gap_tol`` is asked for: on 20 window points of
    the default table (40^2, gap 1e-13) 13 of those solves stalled without it at a
    primal residual of ~1e-3 and fell back to ``tol``, while with it 17 reached the gap
    in 16-18 iterations, in 0.6 of the time of stall and fallback (Fx moved by up to
    1.1e-3). The rotated-cone programs (n = 1/2, 2) reached the gap without it, and it
    made them 1.2-1.5 times slower.
    """
    G, a = disc.G, disc.weight
    nq, ny = a.size, G.shape[1]
    p = n + 1.0
    extra = 0 if n == 1.0 else 2  # s_q (and m_q) for n != 1
    n_var = ny + nq * (1 + extra)
    ot, os_, om = ny, ny + nq, ny + 2 * nq
    P = sp.csr_matrix((n_var, n_var))
    q = np.zeros(n_var)
    q[ot:ot + nq] = Bi * a
    if n == 1.0:
        P = sp.csr_matrix((a, (np.arange(ot, ot + nq),) * 2), shape=(n_var, n_var))
    else:
        q[os_:os_ + nq] = a / p
    # Main cones (t_q, g_q): slack = b - A x with b = C U.
    Gpad = sp.hstack([G, sp.csr_matrix((G.shape[0], n_var - ny))]).tocsr()
    t_rows = _rows(nq, [(ot, 1.0)], n_var)
    k = disc.n_strain
    perm = np.argsort(np.concatenate([np.arange(nq) * (k + 1), (np.arange(nq * k) // k) * (k + 1)
                                      + 1 + np.arange(nq * k) % k]), kind="stable")
    A_main = -sp.vstack([t_rows, Gpad]).tocsr()[perm]
    dbdU = np.vstack([np.zeros((nq, 2)), disc.C])[perm]
    b_main = dbdU @ np.asarray(U)
    cones = [clarabel.SecondOrderConeT(1 + k)] * nq
    A_parts, b_parts = [A_main], [b_main]
    if n == 0.5 or n == 2.0:
        one = np.ones(nq)
        # Rotated cone x^2 <= y z as (y + z, 2x, y - z) in SOC(3).
        if n == 0.5:
            pairs = [((os_, om), ot, None), ((ot,), om, 1.0)]  # t^2 <= s m ; m^2 <= t * 1
        else:
            pairs = [((om,), ot, 1.0), ((os_, ot), om, None)]  # t^2 <= m * 1 ; m^2 <= s t
        for yz, xvar, const in pairs:
            if const is None:
                ysum = _rows(nq, [(yz[0], 1.0), (yz[1], 1.0)], n_var)
                ydif = _rows(nq, [(yz[0], 1.0), (yz[1], -1.0)], n_var)
                c_sum, c_dif = 0.0 * one, 0.0 * one
            else:
                ysum = _rows(nq, [(yz[0], 1.0)], n_var)
                ydif = ysum
                c_sum, c_dif = const * one, -const * one
            blocks = [ysum, _rows(nq, [(xvar, 2.0)], n_var), ydif]
            A_parts.append(-_interleave(blocks, nq))
            b_parts.append(np.column_stack([c_sum, 0 * one, c_dif]).ravel())
            cones += [clarabel.SecondOrderConeT(3)] * nq
    elif n != 1.0:
        one = np.ones(nq)
        blocks = [_rows(nq, [(os_, 1.0)], n_var), sp.csr_matrix((nq, n_var)),
                  _rows(nq, [(ot, 1.0)], n_var)]
        A_parts.append(-_interleave(blocks, nq))
        b_parts.append(np.column_stack([0 * one, one, 0 * one]).ravel())
        cones += [clarabel.PowerConeT(1.0 / p)] * nq
    if disc.E is not None:  # equality rows E y + Ec U = 0 (the P2 element's divergence)
        A_parts.append(sp.hstack([disc.E, sp.csr_matrix((disc.E.shape[0], n_var - ny))]))
        b_parts.append(-disc.Ec @ np.asarray(U))
        cones.append(clarabel.ZeroConeT(disc.E.shape[0]))
    A = sp.vstack(A_parts).tocsc()
    b = np.concatenate(b_parts)

    iterations, seconds = 0, 0.0
    # Clarabel now and then stalls (InsufficientProgress, NumericalError) on one grid,
    # more often when driving the gap to gap_tol: retry with iterative refinement at
    # the plain tolerance, then ten times looser (the energy gap of the assembled
    # solution still certifies it; ``gap_tol`` records what the accepted solve asked for).
    tight = tol if gap_tol is None else min(tol, gap_tol)
    cells = (disc.r.size - 1) * (disc.theta.size - 1)
    first = (cells > REFINE_CELLS or (n == 1.0 and gap_tol is not None)
             if refine is None else refine)
    for refine, gap, feas in ((first, tight, tol), (True, tol, tol), (True, 10 * tol, 10 * tol)):
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        settings.tol_gap_rel = gap
        settings.tol_gap_abs = gap * 1e-2
        settings.tol_feas = feas
        settings.max_threads = 1
        settings.iterative_refinement_enable = refine
        solver = clarabel.DefaultSolver(sp.triu(P).tocsc(), q, A, b, cones, settings)
        if gap_tol is None:
            solver.set_termination_callback(_stall_callback(STALL_FACTOR * gap))
        elif n in TIGHT_STALL_GAP:
            solver.set_termination_callback(_stall_callback(TIGHT_STALL_GAP[n],
                                                            STALL_FACTOR * feas))
        sol = solver.solve()
        iterations, seconds = iterations + sol.iterations, seconds + sol.solve_time
        status = STALLED if sol.status == clarabel.SolverStatus.CallbackTerminated else str(
            sol.status)
        if status in SOLVED:
            break
    x = np.asarray(sol.x)
    z = np.asarray(sol.z)
    zm = z[:A_main.shape[0]].reshape(nq, 1 + k)
    gvec = (G @ x[:ny] + disc.C @ np.asarray(U)).reshape(nq, k)
    F = z[:A_main.shape[0]] @ dbdU
    if disc.E is not None:
        F -= z[-disc.E.shape[0]:] @ disc.Ec
    obj, dobj = float(sol.obj_val), float(sol.obj_val_dual)
    return ConicResult(
        y=x[:ny], gammadot=np.linalg.norm(gvec, axis=1), tau=np.linalg.norm(zm[:, 1:], axis=1) / a,
        F=F, objective=obj, gap=abs(obj - dobj) / max(abs(obj), 1e-300),
        status=status, iterations=int(iterations), seconds=float(seconds),
        gap_tol=float(gap),
    )
