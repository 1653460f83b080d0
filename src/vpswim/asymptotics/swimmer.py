"""Asymptotic theories of the swimmer (§3): Newtonian (3.1)-(3.3), low-amplitude
plastic swimming (3.4)-(3.12), burrowing (3.15)-(3.18) and the plastic power limits.

Waveforms are symmetric (X odd, X(1/2 - zeta) = X(zeta)) and written
X = a X_1 with X_1(1/4) = 1; the low-amplitude and burrowing results also need
X_1 to increase monotonically on 0 <= zeta < 1/4.
"""

from __future__ import annotations

import math

import numpy as np

from vpswim._checks import ParameterError
from vpswim.asymptotics.cylinder import A_FZ, BETA_WINDOW, FX_PLASTIC, alpha_n
from vpswim.kinematics import arclength, period_integral, quarter_period_rule, slope_angle
from vpswim.roots import find_root
from vpswim.waveforms import Waveform, shape, with_amplitude


def _quarter(waveform: Waveform) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Nodes, weights and Phi on [0, 1/4] (see :func:`vpswim.kinematics.quarter_period_rule`)."""
    zeta, w = quarter_period_rule()
    return zeta, w, slope_angle(waveform, zeta)


def newtonian_speed(waveform: Waveform) -> float:
    """W_s = 1 - Q [int (2 tan^2 Phi + 1) cos Phi dzeta]^-1 (3.1), resistive-force theory (2.7)."""
    _, w, Phi = _quarter(waveform)
    return 1.0 - arclength(waveform) / float(
        period_integral((2.0 * np.tan(Phi) ** 2 + 1.0) * np.cos(Phi), w)
    )


def hancock_speed(a: float) -> float:
    """Hancock's sinusoidal swimmer (3.2), by complete elliptic integrals.

    With m = -(2 pi a)^2, int sqrt(1 + 4 pi^2 a^2 cos^2) = (2/pi) E(m) and
    int (1 + 8 pi^2 a^2 cos^2)/sqrt(1 + 4 pi^2 a^2 cos^2) = (2/pi) (2 E(m) - K(m)),
    so W_s = 1 - E / (2E - K) (~ 2 pi^2 a^2 for a << 1).
    """
    from scipy.special import ellipe, ellipk

    m = -((2.0 * math.pi * a) ** 2)
    E, K = ellipe(m), ellipk(m)
    return float(1.0 - E / (2.0 * E - K))


def small_amplitude_W2(waveform: Waveform) -> float:
    """W_2 = int Phi_1^2 dzeta (3.3), so that W_s ~ a^2 W_2 (Newtonian, a << 1)."""
    zeta, w = quarter_period_rule()
    return float(period_integral(shape(waveform).dX(zeta) ** 2, w))


def Q2(waveform: Waveform) -> float:
    """Q_2 = (1/2) int Phi_1^2 dzeta, so that Q ~ 1 + a^2 Q_2 (§3.1)."""
    return 0.5 * small_amplitude_W2(waveform)


def _monotone_quarter(waveform: Waveform) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Nodes, weights, X_1' on [0, 1/4] and c = |X_1''(1/4)|, checking X_1' > 0 there.

    The rule is uniform (8 Gauss-Legendre panels, no geometric grading): its
    nodes stay ~1e-4 away from zeta = 1/4, where X_1'(zeta) near 0 cannot be
    evaluated to full relative accuracy from zeta.
    """
    zeta, w = quarter_period_rule(points=16, uniform=8, s_min=1.0 / 32.0)
    unit = shape(waveform)
    dX1 = unit.dX(zeta)
    c = abs(float(unit.d2X(0.25)))
    if np.any(dX1 <= 0) or c == 0.0:
        raise ParameterError(
            "waveform must increase strictly on 0 <= zeta < 1/4 with X''(1/4) != 0 "
            "for the low-amplitude theory (3.9)-(3.12)"
        )
    return zeta, w, dX1, c


def J_integral(waveform: Waveform) -> float:
    """J of (3.12), by quadrature with the logarithmic singularity removed analytically.

    With c = |X_1''(1/4)| and s = 1/4 - zeta, c/X_1'(zeta) = 1/s + O(s) (X_1' is
    odd about 1/4), and int_eps^{1/4} ds/s = log(1/eps) - log 4, so

        J = 1 - log 4 + int_0^{1/4} [c / X_1'(zeta) - 1/(1/4 - zeta)] dzeta,

    a regular integral. For the sinusoid this is J = 1 - log(pi) = -0.1447; the
    paper quotes J ~ 1.24 = 1 + log(4/pi), as if the -log 4 had been dropped.
    The full swimmer with the plastic law (3.6)-(3.7) approaches (3.11) with
    the value here (tests/test_asymptotics_swimmer.py), not with 1.24.
    """
    zeta, w, dX1, c = _monotone_quarter(waveform)
    return float(1.0 - math.log(4.0) + np.dot(w, c / dX1 - 1.0 / (0.25 - zeta)))


def low_amplitude_plastic_speed(
    waveform: Waveform, f_x: float = FX_PLASTIC, A: float = A_FZ
) -> float:
    """W_s ~ a^2 W_2 from the implicit equation (3.11) of low-amplitude plastic swimming.

    With y = Q_2 + W_2 and c = |X_1''(1/4)|, (3.11) reads
    y (J + log(c / (a y))) = K, K = c (f_x - A/2) / A. Writing t = K / y gives
    t e^-t = K e^-B with B = J + log(c/a); the branch y -> 0 as a -> 0 is
    t = -W_{-1}(-K e^-B) (Lambert W), the root t >= 1 of t - log t = B - log K,
    found in [1, 2 (B - log K)]. NaN if (3.11) has no root (a too large).

    Parameters
    ----------
    waveform
        The gait; its amplitude is a.
    f_x, A
        The plastic transverse drag f_x(pi/2) and the slope of f_z (3.6)-(3.7).
    """
    a = waveform.amplitude
    *_, c = _monotone_quarter(waveform)
    if not f_x > 0.5 * A:
        raise ParameterError(f"f_x must exceed A/2 for (3.11); got f_x = {f_x:g}, A = {A:g}")
    K = c * (f_x - 0.5 * A) / A
    B = J_integral(waveform) + math.log(c / a)
    rhs = B - math.log(K)
    if rhs < 1.0:  # -K e^-B < -1/e: beyond the branch point of W_{-1}
        return math.nan
    t = float(find_root(lambda t: t - np.log(t) - rhs, 1.0, 2.0 * rhs).x)
    return a**2 * (K / t - Q2(waveform))


def low_amplitude_plastic_efficiency(
    waveform: Waveform, f_x: float = FX_PLASTIC, A: float = A_FZ
) -> float:
    """eta ~ 2 pi B_s |W_s| / P = 2 pi |W_s| / (4 a f_x(pi/2)), low-amplitude plastic limit (§3.2).

    Uses (2.21) with Q ~ 1 and the axial plastic drag |Fz(0)| = 2 pi Bi (2.9b), W_s
    from (3.11) and P from :func:`plastic_power_low_amplitude`.
    """
    W_s = low_amplitude_plastic_speed(waveform, f_x, A)
    return 2.0 * math.pi * abs(W_s) / (4.0 * waveform.amplitude * f_x)


def burrowing_I(waveform: Waveform) -> float:
    """I(a) = int sin Phi tan Phi dzeta (3.17b)."""
    _, w, Phi = _quarter(waveform)
    return float(period_integral(np.sin(Phi) * np.tan(Phi), w))


def burrowing_deficit(waveform: Waveform, n: float, B_s: float) -> float:
    """The burrowing speed deficit 1 - W_s ~ E(a, n, B_s) (3.17a).

    E = 2 Q^((3n+1)/(n+1)) B_s^(-2/(n+1)) / (alpha_n I(a)).
    """
    Q = arclength(waveform)
    return float(
        2.0 * Q ** ((3 * n + 1) / (n + 1)) * B_s ** (-2.0 / (n + 1))
        / (alpha_n(n) * burrowing_I(waveform))
    )


def _window_margin(waveform: Waveform, beta: float) -> float:
    """(beta/2) I(a) - max |sin Phi|: >= 0 inside the burrowing window (3.18)."""
    zeta, _, Phi = _quarter(waveform)
    dense = np.linspace(0.0, 0.25, 2001)
    sin_max = max(np.abs(np.sin(Phi)).max(), np.abs(np.sin(slope_angle(waveform, dense))).max())
    return 0.5 * beta * burrowing_I(waveform) - float(sin_max)


def burrowing_criterion(waveform: Waveform, beta: float = BETA_WINDOW) -> bool:
    """Whether |sin Phi| <= (beta/2) I(a) all along the body (3.18): burrowing is possible."""
    return _window_margin(waveform, beta) >= 0.0


def burrowing_threshold(waveform: Waveform, beta: float = BETA_WINDOW) -> float:
    """The amplitude a* above which (3.18) holds: max |sin Phi| = (beta/2) I(a*).

    The waveform's own amplitude is ignored; a* ~ 0.12 for the sinusoid.
    """
    margin = np.vectorize(lambda a: _window_margin(with_amplitude(waveform, a), beta))
    return float(find_root(margin, 1e-4, 10.0, xatol=1e-12).x)


def plastic_power_low_amplitude(a: float, B_s: float, f_x: float = FX_PLASTIC) -> float:
    """P ~ 4 a f_x(pi/2) B_s = 16 (pi + 2 sqrt 2) a B_s, low-amplitude plastic swimming (§3.2)."""
    return 4.0 * a * f_x * B_s


def burrowing_power(Q: float, B_s: float) -> float:
    """P ~ 2 pi Q^2 B_s, the burrowing limit (§3.3)."""
    return 2.0 * math.pi * Q**2 * B_s


def burrowing_efficiency(Q: float) -> float:
    """eta ~ 1/Q, the burrowing limit (§3.3)."""
    return 1.0 / Q


def regime_hints(waveform: Waveform, n: float, B_s: float) -> dict[str, float | bool]:
    """Asymptotic estimates for one swimmer, for reports and the CLI.

    Keys: ``W_s_newtonian`` (3.1), ``burrowing_criterion`` (3.18),
    ``burrowing_threshold_a`` (a*), ``W_s_burrowing`` = 1 - E (3.17, NaN for
    B_s = 0) and ``W_s_low_amplitude`` (3.11, NaN where it has no root or the
    waveform is not monotone on a quarter period).
    """
    try:
        low = low_amplitude_plastic_speed(waveform)
    except ParameterError:
        low = math.nan
    return {
        "W_s_newtonian": newtonian_speed(waveform),
        "burrowing_criterion": burrowing_criterion(waveform),
        "burrowing_threshold_a": burrowing_threshold(waveform),
        "W_s_burrowing": 1.0 - burrowing_deficit(waveform, n, B_s) if B_s > 0 else math.nan,
        "W_s_low_amplitude": low,
    }


__all__ = [
    "newtonian_speed",
    "hancock_speed",
    "small_amplitude_W2",
    "Q2",
    "J_integral",
    "low_amplitude_plastic_speed",
    "low_amplitude_plastic_efficiency",
    "burrowing_I",
    "burrowing_deficit",
    "burrowing_criterion",
    "burrowing_threshold",
    "plastic_power_low_amplitude",
    "burrowing_power",
    "burrowing_efficiency",
    "regime_hints",
]
