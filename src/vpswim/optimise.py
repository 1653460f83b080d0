"""The most efficient symmetric gait for a rheology: eta (2.21) maximised over Fourier gaits.

Beyond the paper, which compares three gaits (§3.3). The gait is the odd-harmonic series
X = sum_{j<=M} c_j sin(2 pi (2j-1) zeta) (:class:`vpswim.waveforms.Fourier`, amplitude
a = X(1/4) = sum_j c_j (-1)^(j-1)); the optimiser works with the slope amplitudes
s_j = 2 pi (2j-1) c_j, in which X' = tan Phi (2.14) is a plain cosine series.

Slenderness is a constraint: the centreline's radius of curvature (1 + X'^2)^(3/2)/|X''|
(in wavelengths) must stay >= rho R/lambda, i.e. rho filament radii, with lambda/R = 40
(figure 6) by default; rho = 0 lifts it. The §2.2 theory needs it >> 1 (``a << lambda/R``).

The search (:func:`optimise`): a global stage over five shape families (sinusoid, the
sawtooth (3.13) truncated to M terms, a smoothed triangle wave, a flattened sinusoid and the
gait of least Q inside the burrowing window, :func:`minimum_burrowing_arclength`), each at
its best feasible amplitude; then a
derivative-free trust-region polish (COBYQA) from the two best. Both polished results are
kept: their spread measures whether the optimum is reproducible.

Where the force balance (2.19) has several roots (a slow and a burrowing state at large
B_s, :func:`force_balance_roots`), W_s is the root :func:`vpswim.swimmer.sweep` finds.

Closed forms to compare with:

- :func:`lighthill_sawtooth`: resistive-force theory with drag ratio r = C_N/C_T (r = 2 for
  (2.7)); the gait of constant |Phi| (the sawtooth) is Lighthill's (1975) optimum.
- :func:`burrowing_bound`: the plastic burrowing limit, eta ~ 1/Q (§3.3), with Q minimised
  subject to the window condition (3.18).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import xarray as xr
from scipy.optimize import brentq, minimize, minimize_scalar

from vpswim._checks import ParameterError, require_range
from vpswim.asymptotics.cylinder import BETA_WINDOW
from vpswim.forcelaw import ForceLaw
from vpswim.io import provenance
from vpswim.kinematics import arclength, period_integral, quarter_period_rule, slope_angle
from vpswim.swimmer import _solve_many, efficiency, thrust, thrust_and_power
from vpswim.waveforms import Fourier, Waveform, make_waveform, with_amplitude

#: lambda / R of figure 6: the default scale of the curvature constraint.
WAVELENGTH_OVER_RADIUS = 40.0
#: Default number of odd harmonics M.
MODES = 8
#: Default smallest radius of curvature, in filament radii.
RHO = 2.0
#: The amplitude range searched (in wavelengths).
A_MIN, A_MAX = 1e-3, 0.5
#: The local polish (COBYQA): initial trust radius relative to max |s_j|, final radius
#: relative to the initial one, and the evaluation budget per mode.
POLISH = {"radius": 0.05, "final_radius": 1e-4, "evaluations_per_mode": 40}
#: The paper's gaits (§3): name -> waveform parameters, compared at their best amplitude.
#: The square wave is the sharpest of figure 7 (validation.checks_swimmer.SHARPNESS_68).
PAPER_GAITS: dict[str, dict] = {"sine": {}, "sawtooth": {}, "square": {"sharpness": 6.0}}


def harmonics(modes: int) -> np.ndarray:
    """Wavenumbers k_j = 2 pi (2j - 1), j = 1..M, of the odd harmonics."""
    return 2.0 * math.pi * (2.0 * np.arange(1, modes + 1) - 1.0)


def gait(slopes: np.ndarray) -> Fourier:
    """The Fourier gait with slope amplitudes s_j: c_j = s_j / k_j, a = sum c_j (-1)^(j-1)."""
    s = np.asarray(slopes, dtype=float)
    c = s / harmonics(s.size)
    a = slopes_norm(s)
    if not a > 0.0:
        raise ParameterError(f"gait amplitude X(1/4) must be > 0; got {a!r}")
    return Fourier(amplitude=a, coefficients=tuple(float(x) for x in c))


def slopes_of(waveform: Fourier) -> np.ndarray:
    """The slope amplitudes s_j of a Fourier gait (inverse of :func:`gait`)."""
    c = np.asarray(waveform.coefficients, dtype=float)
    norm = float(np.sum(c * np.where(np.arange(c.size) % 2 == 0, 1.0, -1.0)))
    return harmonics(c.size) * waveform.amplitude * c / norm


def curvature(waveform: Waveform, zeta: np.ndarray) -> np.ndarray:
    """Centreline curvature |X''| / (1 + X'^2)^(3/2), in units of 1/lambda."""
    return np.abs(waveform.d2X(zeta)) / (1.0 + waveform.dX(zeta) ** 2) ** 1.5


def _curvature_nodes(modes: int) -> np.ndarray:
    """Samples of a quarter period (curvature is even about 0 and about 1/4), ends included.

    About two per half-wave of the highest harmonic (COBYQA models every component; the
    crest zeta = 1/4, where the curvature peaks, is one of them).
    """
    return np.linspace(0.0, 0.25, 4 * modes + 1)


def min_radius(waveform: Waveform, wavelength_over_radius: float = WAVELENGTH_OVER_RADIUS,
               samples: int = 4001) -> float:
    """The smallest radius of curvature of the centreline, in filament radii."""
    kappa = curvature(waveform, np.linspace(0.0, 0.25, samples)).max()
    return math.inf if kappa == 0.0 else float(wavelength_over_radius / kappa)


def lighthill_sawtooth(drag_ratio: float = 2.0) -> dict[str, float]:
    """Lighthill's (1975) optimal sawtooth in resistive-force theory, drag ratio r = C_N/C_T.

    For |Phi| constant (2.19) with Fx = -r sin delta, Fz = -cos delta (r = 2: (2.7)) gives
    1 - W_s = 1 / (1 + (r - 1) sin^2 Phi), and (2.21) is eta = W_s^2 / (Q^2 - 1 + W_s)
    (:func:`vpswim.swimmer.efficiency`), Q = sec Phi. With s = sin^2 Phi,
    eta = (r - 1)^2 s (1 - s) / (r (1 + (r - 1) s)), largest at s = 1 / (1 + sqrt r):

        eta_max = (1 - r^(-1/2))^2,   (r = 2: (3 - 2 sqrt 2)/2 = 0.0858)

    at tan Phi = r^(-1/4); the triangle wave of that slope has a = tan Phi / 4.
    """
    r = require_range("drag_ratio", drag_ratio, 1.0, lo_open=True)
    tan_phi = r**-0.25
    return {"eta": (1.0 - r**-0.5) ** 2, "tan_Phi": tan_phi, "a": 0.25 * tan_phi}


def burrowing_bound(beta: float = BETA_WINDOW) -> dict[str, float]:
    """The plastic burrowing optimum: minimise Q subject to (3.18), eta ~ 1/Q (§3.3).

    (3.18) asks max |sin Phi| <= (beta/2) I, I = int sin Phi tan Phi dzeta (3.17b). With
    u = sin Phi tan Phi, sec Phi - 1 is convex in u (d(sec Phi - 1)/du = 1/(1 + cos^2 Phi)
    grows with Phi), so by Jensen Q - 1 >= sec Phi_u - 1 at the mean u = I; and (3.18) with
    I <= u(max |Phi|) needs tan(max |Phi|) >= 2/beta. Hence Q >= sqrt(1 + 4/beta^2),
    reached by the triangle wave of slope 2/beta (a = 1/(2 beta)):

        eta_max = beta / sqrt(beta^2 + 4)   (beta = 5: 0.9285 at a = 0.1).
    """
    beta = require_range("beta", beta, 0.0, lo_open=True)
    Q = math.sqrt(1.0 + 4.0 / beta**2)
    return {"eta": 1.0 / Q, "Q": Q, "tan_Phi": 2.0 / beta, "a": 0.5 / beta}


@dataclass(frozen=True)
class Start:
    """One polished start: the family it began from and where the polish ended."""

    label: str
    eta_start: float
    eta: float
    slopes: tuple[float, ...]
    converged: bool
    message: str


@dataclass(frozen=True)
class Optimum:
    """The most efficient gait found at (n, B_s) (see :func:`optimise`).

    Attributes
    ----------
    waveform
        The optimal gait (a :class:`~vpswim.waveforms.Fourier`, amplitude a included).
    eta, W_s, P, Q
        Its efficiency (2.21), speed (2.19), power (2.20) and arclength (2.13).
    min_radius
        Its smallest radius of curvature in filament radii (at ``wavelength_over_radius``).
    converged
        The polish of the best start converged and so did its swimmer solve.
    solves
        Swimmer solves used (one per gait evaluated).
    spread
        |eta| difference between the two polished starts (reproducibility).
    starts
        The polished starts, best first.
    roots
        Sign changes of (2.19) in W_s for the optimal gait (:func:`force_balance_roots`).
    paper
        The paper's gaits at their best amplitude: name -> (a, eta, W_s), unconstrained.
    paper_feasible
        The same with a no larger than the curvature constraint allows.
    seconds
        Wall time.
    """

    n: float
    B_s: float
    modes: int
    rho: float
    wavelength_over_radius: float
    waveform: Fourier
    eta: float
    W_s: float
    P: float
    Q: float
    min_radius: float
    converged: bool
    solves: int
    spread: float
    starts: tuple[Start, ...]
    roots: int = 1
    paper: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    paper_feasible: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    seconds: float = math.nan

    @property
    def a(self) -> float:
        """The amplitude X(1/4)."""
        return self.waveform.amplitude

    @property
    def coefficients(self) -> np.ndarray:
        """b_j normalised so that sum_j b_j (-1)^(j-1) = 1 (X = a sum b_j sin ...)."""
        c = np.asarray(self.waveform.coefficients, dtype=float)
        return c / np.sum(c * np.where(np.arange(c.size) % 2 == 0, 1.0, -1.0))

    @property
    def margin(self) -> float:
        """eta minus the best of the paper's gaits (NaN if they were not computed)."""
        return self.eta - max((v[1] for v in self.paper.values()), default=math.nan)

    @property
    def margin_feasible(self) -> float:
        """eta minus the best of the paper's gaits within the curvature constraint."""
        return self.eta - max((v[1] for v in self.paper_feasible.values()), default=math.nan)


class _Swimmers:
    """Efficiency of batches of gaits at fixed (n, B_s, law), counting the solves."""

    def __init__(self, n: float, B_s: float, law: ForceLaw) -> None:
        self.n, self.B_s, self.law = n, B_s, law
        self.zeta = quarter_period_rule()[0]
        self.solves = 0

    def solve(self, waveforms: list[Waveform]) -> tuple[np.ndarray, ...]:
        """(eta, W_s, P, Q) of each gait; eta = 0 where the root finder failed.

        W_s as :func:`vpswim.swimmer.sweep` finds it: bracketed from W_s = 1 down, then
        Chandrupatla's method, all gaits in one vectorised solve.
        """
        Phi = np.stack([slope_angle(w, self.zeta) for w in waveforms])
        Q = np.array([arclength(w) for w in waveforms])
        self.solves += len(waveforms)
        W, ok = _solve_many(Phi, Q, self.n, self.B_s, self.law)
        good = ok & np.isfinite(W)
        eta, P = np.zeros_like(Q), np.full_like(Q, np.nan)
        if good.any():
            _, P[good] = thrust_and_power(W[good], Phi[good], Q[good], self.n, self.B_s,
                                          self.law)
            eta[good] = efficiency(W[good], Q[good], P[good], self.n, self.B_s, self.law)
        return np.nan_to_num(eta, nan=0.0), W, P, Q

    def eta(self, waveform: Waveform) -> float:
        return float(self.solve([waveform])[0][0])


def _amplitude_limit(waveform: Waveform, kappa_max: float) -> float:
    """The largest amplitude <= A_MAX at which the gait's curvature stays <= kappa_max."""
    zeta = np.linspace(0.0, 0.25, 2001)

    def excess(a: float) -> float:
        return float(curvature(with_amplitude(waveform, a), zeta).max() - kappa_max)

    if excess(A_MAX) <= 0.0:
        return A_MAX
    return float(brentq(excess, 1e-6, A_MAX, xtol=1e-9))


def _best_amplitude(waveform: Waveform, swimmers: _Swimmers, a_max: float = A_MAX,
                   ) -> tuple[float, float]:
    """(a, eta) of ``waveform``'s shape at its most efficient amplitude in [A_MIN, a_max].

    A log-spaced scan of 12 amplitudes (one batch), then a bounded Brent search between
    the best scan point's neighbours (x tolerance 1e-4 a).
    """
    grid = np.geomspace(A_MIN, a_max, 12)
    values = swimmers.solve([with_amplitude(waveform, a) for a in grid])[0]
    k = int(np.argmax(values))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = minimize_scalar(lambda a: -swimmers.eta(with_amplitude(waveform, a)), bounds=(lo, hi),
                          method="bounded", options={"xatol": 1e-4 * grid[k]})
    if -res.fun >= values[k]:
        return float(res.x), float(-res.fun)
    return float(grid[k]), float(values[k])


def start_shapes(modes: int) -> dict[str, np.ndarray]:
    """Unit-amplitude slope vectors of the global stage's shape families.

    ``sine``: s = (1, 0, ...); ``sawtooth``: the triangle wave's slope series
    s_j ~ (-1)^(j-1)/(2j - 1), the first M terms of (3.13) (all of it for M = 16);
    ``triangle``: the same with Fejer weights (1 - (j-1)/M), no Gibbs overshoot;
    ``flattened``: the sinusoid plus a third harmonic, broader crests (square-like).
    """
    j = np.arange(1, modes + 1)
    saw = (-1.0) ** (j - 1) / (2 * j - 1)
    shapes = {"sine": (j == 1).astype(float), "sawtooth": saw,
              "triangle": saw * (1.0 - (j - 1) / modes)}
    if modes > 1:
        shapes["flattened"] = np.where(j == 1, 1.0, np.where(j == 2, 0.5, 0.0))
    return {k: v / slopes_norm(v) for k, v in shapes.items()}


def slopes_norm(s: np.ndarray) -> float:
    """The amplitude a = X(1/4) of the gait with slope amplitudes ``s``."""
    return float(np.sum(s / harmonics(s.size) * np.where(np.arange(s.size) % 2 == 0, 1.0, -1.0)))


def _constraints(modes: int, kappa_max: float) -> list[dict]:
    """Inequality constraints (>= 0, scipy form): a >= A_MIN and curvature <= kappa_max."""
    k = harmonics(modes)
    sign = np.where(np.arange(modes) % 2 == 0, 1.0, -1.0)
    cons = [{"type": "ineq", "fun": lambda s: (np.dot(s / k, sign) - A_MIN) / A_MIN,
             "jac": lambda s: sign / k / A_MIN}]
    if math.isfinite(kappa_max):
        zeta = _curvature_nodes(modes)
        C, S = np.cos(np.outer(zeta, k)), np.sin(np.outer(zeta, k)) * k

        def g(s: np.ndarray) -> np.ndarray:
            d1, d2 = C @ s, -S @ s
            return 1.0 - np.abs(d2) / (1.0 + d1**2) ** 1.5 / kappa_max

        def jac(s: np.ndarray) -> np.ndarray:
            d1, d2 = C @ s, -S @ s
            w = 1.0 + d1**2
            dk = (-np.sign(d2)[:, None] * S / w[:, None] ** 1.5
                  - 3.0 * (np.abs(d2) * d1 / w**2.5)[:, None] * C)
            return -dk / kappa_max

        cons.append({"type": "ineq", "fun": g, "jac": jac})
    return cons


def _polish(swimmers: _Swimmers, s0: np.ndarray, label: str, eta0: float,
            kappa_max: float, progress: Callable[[str], None] | None) -> Start:
    """A derivative-free trust-region polish (COBYQA) from slopes ``s0``.

    Each gait's W_s is found as :func:`vpswim.swimmer.sweep` finds it (bracketed from
    W_s = 1 down). Where (2.19) has several roots (a slow and a burrowing state, see
    :func:`force_balance_roots`) that choice can jump between them, so eta has cliffs on
    the edge of the burrowing window (3.18); a gradient method steps off them, a trust
    region shrinks onto the good side. The best feasible gait evaluated is kept.
    """
    constraints = _constraints(s0.size, kappa_max)
    best = [eta0, s0]

    def objective(s: np.ndarray) -> float:
        try:
            e = swimmers.eta(gait(s))
        except ParameterError:  # an amplitude X(1/4) <= 0: infeasible
            return 0.0
        if e > best[0] and all(np.all(c["fun"](s) >= 0.0) for c in constraints):
            best[:] = [e, s.copy()]
            if progress is not None:
                progress(f"{label}: eta = {e:.6f} after {swimmers.solves} solves")
        return -e

    radius = POLISH["radius"] * float(np.max(np.abs(s0)))
    res = minimize(objective, s0, method="COBYQA", constraints=constraints,
                   bounds=[(-50.0, 50.0)] * s0.size,
                   options={"initial_tr_radius": radius,
                            "final_tr_radius": POLISH["final_radius"] * radius,
                            "maxfev": POLISH["evaluations_per_mode"] * s0.size})
    return Start(label, eta0, best[0], tuple(float(x) for x in best[1]), bool(res.success),
                 str(res.message))


def paper_gaits(n: float, B_s: float, law: ForceLaw, kappa_max: float = math.inf,
                swimmers: _Swimmers | None = None,
                unconstrained: dict[str, tuple[float, float, float]] | None = None,
                ) -> dict[str, tuple[float, float, float]]:
    """The paper's gaits (:data:`PAPER_GAITS`) at their best amplitude: name -> (a, eta, W_s).

    a in [A_MIN, A_MAX], and no more than the curvature bound ``kappa_max`` (1/lambda)
    allows (default: none, as in the paper, §2.2). ``unconstrained``, this function's
    result without the bound, is reused where its amplitude obeys the bound.
    """
    swimmers = swimmers or _Swimmers(n, B_s, law)
    out = {}
    for name, params in PAPER_GAITS.items():
        shape = make_waveform(name, 1.0, **params)
        a_max = A_MAX if math.isinf(kappa_max) else _amplitude_limit(shape, kappa_max)
        if unconstrained and unconstrained[name][0] <= a_max:
            out[name] = unconstrained[name]
            continue
        a, best = _best_amplitude(shape, swimmers, a_max)
        out[name] = (a, best, float(swimmers.solve([with_amplitude(shape, a)])[1][0]))
    return out


def force_balance_roots(waveform: Waveform, n: float, B_s: float, law: ForceLaw,
                        samples: int = 400) -> int:
    """How many times the net force (2.19) changes sign for 1 - 2Q <= W_s <= 1.

    One for a unique swimming speed; three where a slow and a burrowing state (§3.3)
    both balance the forces.
    """
    zeta = quarter_period_rule()[0]
    Phi, Q = slope_angle(waveform, zeta), arclength(waveform)
    W = np.linspace(1.0 - 2.0 * Q, 1.0, samples)
    f = thrust(W, np.broadcast_to(Phi, (samples, Phi.size)), np.full(samples, Q), n, B_s, law)
    return int(np.count_nonzero(np.diff(np.sign(f)) != 0))


def optimise(
    n: float,
    B_s: float,
    law: ForceLaw,
    *,
    modes: int = MODES,
    rho: float = RHO,
    wavelength_over_radius: float = WAVELENGTH_OVER_RADIUS,
    compare: bool = True,
    progress: Callable[[str], None] | None = None,
) -> Optimum:
    """Maximise eta (2.21) over the symmetric Fourier gaits of ``modes`` odd harmonics.

    Parameters
    ----------
    n, B_s
        Power-law index (> 0) and swimmer Bingham number (2.11), >= 0.
    law
        The force law (a :class:`~vpswim.table.ForceTable`, or the Newtonian law (2.7)).
    modes
        M, the number of odd harmonics, 1..32.
    rho
        Smallest radius of curvature in filament radii, >= 0 (0: unconstrained).
    wavelength_over_radius
        lambda/R, the scale of ``rho`` (figure 6: 40).
    compare
        Also find the paper's gaits at their best amplitude (:func:`paper_gaits`).
    progress
        Called with a line of text after each start and each improvement of a polish.
    """
    n = require_range("n", n, 0.0, lo_open=True)
    B_s = require_range("B_s", B_s, 0.0)
    m = require_range("modes", modes, 1.0, 32.0)
    if m != int(m):
        raise ParameterError(f"modes must be an integer in [1, 32]; got {modes!r}")
    modes = int(m)
    rho = require_range("rho", rho, 0.0, 1e3)
    lam = require_range("wavelength_over_radius", wavelength_over_radius, 1.0, lo_open=True)
    kappa_max = math.inf if rho == 0.0 else lam / rho
    t0 = time.perf_counter()
    swimmers = _Swimmers(n, B_s, law)

    # Global stage: each family at its best feasible amplitude.
    shapes = start_shapes(modes)
    burrow = slopes_of(minimum_burrowing_arclength(modes, rho, lam)[1])
    shapes["burrowing"] = burrow / slopes_norm(burrow)
    scored: list[tuple[float, str, np.ndarray]] = []
    for label, unit in shapes.items():
        if any(np.allclose(unit, s / slopes_norm(s)) for _, _, s in scored):
            continue  # for M = 1 every family is the sinusoid
        shape = gait(unit)
        a_max = A_MAX if rho == 0.0 else _amplitude_limit(shape, kappa_max)
        a, eta = _best_amplitude(shape, swimmers, a_max)
        scored.append((eta, label, unit * a))
        if progress is not None:
            progress(f"start {label}: a = {a:.4f}, eta = {eta:.6f}")
    scored.sort(key=lambda t: -t[0])
    polished = sorted((_polish(swimmers, s, label, eta, kappa_max, progress)
                       for eta, label, s in scored[:2]), key=lambda st: -st.eta)
    best = polished[0]
    waveform = gait(np.asarray(best.slopes))
    eta, W, P, Q = (float(v[0]) for v in swimmers.solve([waveform]))
    spread = abs(polished[0].eta - polished[-1].eta)
    paper = paper_gaits(n, B_s, law, swimmers=swimmers) if compare else {}
    feasible = paper_gaits(n, B_s, law, kappa_max, swimmers, paper) if compare else {}
    return Optimum(n, B_s, modes, rho, lam, waveform, eta, W, P, Q,
                   min_radius(waveform, lam), best.converged and math.isfinite(W),
                   swimmers.solves, spread, tuple(polished),
                   force_balance_roots(waveform, n, B_s, law), paper, feasible,
                   time.perf_counter() - t0)


def minimum_burrowing_arclength(modes: int = MODES, rho: float = 0.0,
                                wavelength_over_radius: float = WAVELENGTH_OVER_RADIUS,
                                beta: float = BETA_WINDOW) -> tuple[float, Fourier]:
    """min Q (2.13) over the Fourier gaits subject to (3.18) (and the curvature constraint).

    The numerical counterpart of :func:`burrowing_bound` in the family that
    :func:`optimise` searches; (3.18) is imposed at the curvature samples. Returns Q and
    the gait.
    """
    zeta_q, w = quarter_period_rule()
    zeta_c = _curvature_nodes(modes)
    k = harmonics(modes)
    C_q, C_c = np.cos(np.outer(zeta_q, k)), np.cos(np.outer(zeta_c, k))

    def Q(s: np.ndarray) -> float:
        return float(period_integral(np.sqrt(1.0 + (C_q @ s) ** 2), w))

    def window(s: np.ndarray) -> np.ndarray:
        t_q, t_c = C_q @ s, C_c @ s
        I = period_integral(t_q**2 / np.sqrt(1.0 + t_q**2), w)  # sin Phi tan Phi
        return 0.5 * beta * I - np.abs(t_c) / np.sqrt(1.0 + t_c**2)

    kappa_max = math.inf if rho == 0.0 else wavelength_over_radius / rho
    cons = _constraints(modes, kappa_max) + [{"type": "ineq", "fun": window}]
    s0 = start_shapes(modes)["triangle"] * 0.12
    res = minimize(Q, s0, method="SLSQP", constraints=cons, bounds=[(-50.0, 50.0)] * modes,
                   options={"maxiter": 300, "ftol": 1e-13})
    waveform = gait(res.x)
    return arclength(waveform), waveform


#: Samples of the gait written to the results file.
ZETA_SAMPLES = np.linspace(-0.5, 0.5, 201)


def optimum_record(opt: Optimum, *, force_law: str, config: dict | None = None) -> xr.Dataset:
    """The results file ``results/optimise/<name>.nc`` (docs/architecture.md)."""
    one = {"units": "1"}
    names = list(opt.paper)
    paper = np.array([opt.paper[k] for k in names]).reshape(len(names), 3)
    feasible = np.array([opt.paper_feasible[k] for k in names]).reshape(len(names), 3)
    ds = xr.Dataset(
        {
            "b": (("mode",), opt.coefficients,
                  {"long_name": "coefficient b_j of sin(2 pi (2j-1) zeta), sum b_j (-1)^(j-1) = 1",
                   **one}),
            "X": (("zeta",), opt.waveform.X(ZETA_SAMPLES),
                  {"long_name": "optimal centreline X(zeta) / wavelength", **one}),
            "a": ((), opt.a, {"long_name": "amplitude X(1/4) / wavelength", **one}),
            "eta": ((), opt.eta, {"long_name": "swimming efficiency (2.21)", **one}),
            "W_s": ((), opt.W_s, {"long_name": "swimming speed / wave speed (2.19)", **one}),
            "P": ((), opt.P, {"long_name": "dimensionless power (2.20)", **one}),
            "Q": ((), opt.Q, {"long_name": "arclength per wavelength (2.13)", **one}),
            "min_radius": ((), opt.min_radius,
                           {"long_name": "smallest radius of curvature / filament radius",
                            **one}),
            "converged": ((), np.int8(opt.converged),
                          {"long_name": "optimiser converged (1 = yes)", **one}),
            "solves": ((), np.int64(opt.solves), {"long_name": "swimmer solves", **one}),
            "seconds": ((), opt.seconds, {"long_name": "wall time", "units": "s"}),
            "spread": ((), opt.spread,
                       {"long_name": "|eta| difference of the two polished starts", **one}),
            "start_eta": (("start",), [s.eta for s in opt.starts],
                          {"long_name": "eta reached from each start", **one}),
            "paper_a": (("gait",), paper[:, 0],
                        {"long_name": "the paper gait's most efficient amplitude", **one}),
            "paper_eta": (("gait",), paper[:, 1],
                          {"long_name": "the paper gait's efficiency there (2.21)", **one}),
            "paper_W_s": (("gait",), paper[:, 2],
                          {"long_name": "the paper gait's speed there (2.19)", **one}),
            "feasible_a": (("gait",), feasible[:, 0],
                           {"long_name": "the paper gait's best amplitude within the "
                            "curvature constraint", **one}),
            "feasible_eta": (("gait",), feasible[:, 1],
                             {"long_name": "the paper gait's efficiency there (2.21)", **one}),
            "roots": ((), np.int8(opt.roots),
                      {"long_name": "sign changes of the net force (2.19) in W_s", **one}),
        },
        coords={
            "mode": ("mode", np.arange(1, opt.modes + 1), {"long_name": "harmonic index j"}),
            "zeta": ("zeta", ZETA_SAMPLES, {"long_name": "wave-frame phase zeta", **one}),
            "start": ("start", [s.label for s in opt.starts],
                      {"long_name": "shape family of the start"}),
            "gait": ("gait", names, {"long_name": "the paper's gaits (sine, sawtooth, square)"}),
        },
    )
    prov = provenance(config)
    if config is None:
        del prov["config"]
    ds.attrs.update({"title": "vpswim optimal gait", "Conventions": "CF-1.10",
                     "n": opt.n, "B_s": opt.B_s, "modes": opt.modes, "rho": opt.rho,
                     "wavelength_over_radius": opt.wavelength_over_radius,
                     "force_law": force_law, **prov})
    return ds


__all__ = ["Optimum", "Start", "optimise", "paper_gaits", "gait",
           "slopes_of", "curvature", "min_radius", "lighthill_sawtooth", "burrowing_bound",
           "minimum_burrowing_arclength", "force_balance_roots", "optimum_record",
           "start_shapes", "harmonics",
           "WAVELENGTH_OVER_RADIUS", "MODES", "RHO", "PAPER_GAITS"]
