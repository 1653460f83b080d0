"""Checks of the swimmer (§3): Newtonian limit, low-amplitude plastic swimming, burrowing."""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import minimize_scalar

from vpswim._checks import ParameterError
from vpswim.asymptotics.cylinder import A_FZ, FX_PLASTIC
from vpswim.asymptotics.swimmer import (
    Q2,
    J_integral,
    burrowing_deficit,
    burrowing_threshold,
    hancock_speed,
    low_amplitude_plastic_speed,
    small_amplitude_W2,
)
from vpswim.cylinder.axial import plug_radius
from vpswim.forcelaw import NewtonianLaw
from vpswim.kinematics import arclength
from vpswim.swimmer import swim
from vpswim.validation.check import Check, Claim, Inputs, NotChecked
from vpswim.validation.per_n import per_n
from vpswim.waveforms import Waveform, make_waveform, shape, with_amplitude

#: The paper's value of J (3.12) for the sinusoid (§3.2).
J_PAPER_SINE = 1.24
#: The largest swimmer Bingham number used for the plastic limits (figures 3-5, 7).
B_S_LARGE = 1000.0
#: Smoothing parameter of the square wave (3.14) for the quoted 68 % efficiency: the sharpest
#: gait of figure 7 (the paper does not say which one it used).
SHARPNESS_68 = 6.0
#: The smoothed square waves of figure 7.
SHARPNESS_FIG7 = (0.01, 1.0, 1.5, 2.0, 2.75, 4.0, 6.0)
#: Amplitudes for the low-amplitude theory (3.11) against the numerics (figure 7a).
A_LOW = (1e-3, 3e-3, 1e-2)
#: Amplitudes in the burrowing regime (a > 0.12) for (3.17).
A_BURROW = (0.15, 0.2, 0.3)


def _newtonian(waveform: Waveform) -> float:
    return swim(waveform, 1.0, 0.0, NewtonianLaw()).W_s


def hancock(inp: Inputs) -> list[Check]:
    """(3.2) and (3.3) from the force balance (2.19) with the Newtonian law (2.7)."""
    amplitudes = (0.05, 0.1, 0.2, 0.3)
    claim = Claim("swimmer.hancock", "swimmer", "(3.1)-(3.2)",
                  "Newtonian sinusoid: W_s from (2.19) with (2.7) equals Hancock's (3.2); max "
                  "|difference| over a = " + ", ".join(f"{a:g}" for a in amplitudes), 0.0)
    err = max(abs(_newtonian(make_waveform("sine", a)) - hancock_speed(a)) for a in amplitudes)
    small = Claim("swimmer.newtonian_small_a", "swimmer", "(3.3)",
                  "Newtonian, a << 1: W_s ~ a^2 W_2, W_2 = int Phi_1^2 (sawtooth (3.13), "
                  "a = 1e-3; sinusoid: 2 pi^2)", 1.0)
    saw = make_waveform("sawtooth", 1e-3)
    ratio = _newtonian(saw) / (1e-6 * small_amplitude_W2(saw))
    return [claim.verdict(err, err <= 1e-10, "abs 1e-10", "swim(..., NewtonianLaw())"),
            small.compare(ratio, rel=1e-3, note=f"sinusoid: hancock_speed(1e-3)/(2 pi^2 a^2) = "
                          f"{hancock_speed(1e-3) / (2e-6 * math.pi**2):.7f}")]


def newtonian_efficiency(inp: Inputs) -> list[Check]:
    """Figure 5 / §3: the Newtonian efficiency peaks at about 8 % at a ~ 0.19."""
    def eta(a: float) -> float:
        return swim(make_waveform("sine", a), 1.0, 0.0, NewtonianLaw()).eta

    best = minimize_scalar(lambda a: -eta(a), bounds=(0.05, 0.5), method="bounded",
                           options={"xatol": 1e-5})
    peak = Claim("swimmer.newtonian_eta_max", "swimmer", "§3, figure 5",
                 "Newtonian sinusoid: maximum efficiency ~ 8 %", 0.08)
    where = Claim("swimmer.newtonian_eta_argmax", "swimmer", "§3, figure 5",
                  "Newtonian sinusoid: the efficiency maximum is at a ~ 0.19", 0.19)
    return [peak.compare(-best.fun, abs=0.005, note="bounded Brent search over a in [0.05, 0.5]"),
            where.compare(best.x, abs=0.01, note=f"eta there {-best.fun:.4f}")]


def burrowing_window(inp: Inputs) -> list[Check]:
    """(3.18): burrowing for a >~ 0.12 (sinusoid), 0.11-0.12 for other gaits."""
    sine = Claim("swimmer.burrowing_threshold", "swimmer", "(3.18)",
                 "sinusoid: |sin Phi| <= (beta/2) I(a) everywhere for a >~ 0.12 (beta = 5)", 0.12)
    gaits = {"sawtooth": make_waveform("sawtooth", 0.1)} | {
        f"square {s:g}": make_waveform("square", 0.1, sharpness=s) for s in SHARPNESS_FIG7}
    values = {k: burrowing_threshold(w) for k, w in gaits.items()}
    lo, hi = min(values.values()), max(values.values())
    others = Claim("swimmer.burrowing_threshold_gaits", "swimmer", "§3.3",
                   "the threshold (3.18) is 0.11-0.12 for the sawtooth (3.13) and smoothed square "
                   "waves (3.14) of figure 7 (largest value shown)", 0.12)
    return [sine.compare(burrowing_threshold(make_waveform("sine", 0.1)), abs=0.005),
            others.verdict(hi, lo >= 0.105 and hi <= 0.125, "all in [0.105, 0.125]",
                           "; ".join(f"{k}: {v:.4f}" for k, v in values.items()))]


@per_n("swimmer.burrowing_deficit", "(3.17), figure 3d",
       f"sinusoid, a > 0.12, B_s = {B_S_LARGE:g}: (1 - W_s)/E -> 1 (max |ratio - 1| over a = "
       + ", ".join(f"{a:g}" for a in A_BURROW) + ")", 0.0)
def burrowing_deficit_check(inp: Inputs, claim: Claim, n: float) -> Check:
    """(3.17): 1 - W_s -> E(a, n, B_s) in the burrowing limit, with the table's law."""
    ratios, sources = [], set()
    for a in A_BURROW:
        p = inp.swimmer("sine", {}, n, B_S_LARGE, a)
        ratios.append((1.0 - p.W_s) / burrowing_deficit(make_waveform("sine", a), n, B_S_LARGE))
        sources.add(p.source)
    dev = max(abs(r - 1.0) for r in ratios)
    note = "ratios " + ", ".join(f"{r:.3f}" for r in ratios) + "; " + ", ".join(sorted(sources))
    return claim.verdict(dev, dev <= 0.2, "abs 0.2", note)


def peak_efficiency(inp: Inputs) -> list[Check]:
    """§3.3: eta(0.12) ~ 88 % (sinusoid), 90 % (sawtooth), 68 % (square), large B_s, n = 1."""
    gaits = (("sine", {}, 0.88, "sinusoid (2.4)"), ("sawtooth", {}, 0.90, "sawtooth (3.13)"),
             ("square", {"sharpness": SHARPNESS_68}, 0.68,
              f"square wave (3.14), sharpness {SHARPNESS_68:g} (our choice)"))
    out = []
    for name, params, value, label in gaits:
        claim = Claim(f"swimmer.peak_efficiency[{name}]", "swimmer", "§3.3, figure 5",
                      f"{label}: eta(a = 0.12) ~ {value:.0%} at large B_s ({B_S_LARGE:g}), n = 1",
                      value)

        def check(name=name, params=params, claim=claim) -> Check:
            p = inp.swimmer(name, params, 1.0, B_S_LARGE, 0.12)
            note = f"1/Q = {1 / p.Q:.4f} (burrowing limit, figure 5); W_s = {p.W_s:.4f}; {p.source}"
            if name == "square":
                note += "; a sharp square wave (sharpness -> oo) has 1/Q = 1/(1 + 4a) = 0.676"
            return claim.compare(p.eta, abs=0.015, note=note)

        out.append(claim.evaluate(check))
    return out


def power_limits(inp: Inputs) -> list[Check]:
    """Figure 4: P/B_s ~ 16(pi + 2 sqrt 2) a (small a) and ~ 2 pi Q^2 (burrowing), large B_s."""
    out = []
    for n in inp.n_or_nan():
        small = Claim(f"swimmer.power_low_amplitude[n={n:g}]", "swimmer", "§3.2, figure 4",
                      f"sinusoid, a = {A_LOW[0]:g}, B_s = {B_S_LARGE:g}: P / (16 (pi + 2 sqrt 2) "
                      "a B_s) -> 1", 1.0)
        slide = Claim(f"swimmer.power_burrowing[n={n:g}]", "swimmer", "§3.3, figure 4",
                      f"sinusoid, a = 0.2, B_s = {B_S_LARGE:g}: P / (2 pi Q^2 B_s) -> 1", 1.0)

        def low(n=n, claim=small) -> Check:
            p = inp.swimmer("sine", {}, n, B_S_LARGE, A_LOW[0])
            ratio = p.P / (4.0 * FX_PLASTIC * A_LOW[0] * B_S_LARGE)
            return claim.compare(ratio, rel=0.05, note=p.source)

        def burrow(n=n, claim=slide) -> Check:
            p = inp.swimmer("sine", {}, n, B_S_LARGE, 0.2)
            ratio = p.P / (2.0 * math.pi * p.Q**2 * B_S_LARGE)
            r_p = plug_radius(n, B_S_LARGE / p.Q**n)
            note = (f"{p.source}; at finite Bi the axial drag is 2 pi r_p Bi (A8): "
                    f"r_p(Bi = B_s/Q^n) = {r_p:.4f}, ratio / r_p = {ratio / r_p:.4f}")
            return claim.compare(ratio, rel=0.1, note=note)

        out += [small.evaluate(low), slide.evaluate(burrow)]
    return out


def power_large_a(inp: Inputs) -> list[Check]:
    """Figure 4 caption: 2 pi Q^2 ~ 32 pi a^2 for the sinusoid when a >> 1 (Q ~ 4a)."""
    claim = Claim("swimmer.power_burrowing_large_a", "swimmer", "figure 4 caption",
                  "sinusoid, a >> 1: the burrowing power 2 pi Q^2 B_s ~ 32 pi a^2 B_s (ratio at "
                  "a = 30)", 1.0)
    ratio = 2.0 * math.pi * arclength(make_waveform("sine", 30.0)) ** 2 / (32.0 * math.pi * 900.0)
    return [claim.compare(ratio, rel=0.01, note="Q (2.13) by quadrature")]


def speed_with_J(waveform: Waveform, J: float) -> float:
    """W_s of (3.11) with the constant J replaced by ``J``.

    J enters (3.11) only through J + log(c/(a y)): raising J by D is the same as solving
    at the amplitude a' = a e^-D, and the solution y = Q_2 + W_s/a^2 is unchanged, so
    W_s(J) = (a/a')^2 W_s(a') with :func:`low_amplitude_plastic_speed` at a'.
    """
    shift = J - J_integral(waveform)
    a = waveform.amplitude
    return math.exp(2.0 * shift) * low_amplitude_plastic_speed(
        with_amplitude(waveform, a * math.exp(-shift)))


def _constants(waveform: Waveform) -> tuple[float, float, float]:
    """c = |X_1''(1/4)|, K = c (f_x(pi/2) - A/2)/A and Q_2 of (3.11)."""
    c = abs(float(shape(waveform).d2X(0.25)))
    return c, c * (FX_PLASTIC - 0.5 * A_FZ) / A_FZ, Q2(waveform)


def effective_J(waveform: Waveform, W_s: float) -> float:
    """The J for which (3.11) gives the speed ``W_s``: K/y - log(c/(a y)), y = Q_2 + W_s/a^2."""
    c, K, q2 = _constants(waveform)
    a = waveform.amplitude
    y = q2 + W_s / a**2
    return K / y - math.log(c / (a * y)) if y > 0 else math.nan


def reversal_amplitude(waveform: Waveform, J: float | None = None) -> float:
    """The amplitude below which (3.11) gives W_s < 0, i.e. where Q_2 + W_2 = Q_2.

    With y = Q_2 + W_2, K = c (f_x - A/2)/A and c = |X_1''(1/4)|, (3.11) is
    y (J + log(c/(a y))) = K. On the branch with y -> 0 as a -> 0, t = K/y runs over
    [1, oo) (see :func:`vpswim.asymptotics.swimmer.low_amplitude_plastic_speed`), so
    y = Q_2 is reached iff K/Q_2 >= 1, at a = (c/Q_2) exp(J - K/Q_2). Otherwise y < Q_2
    wherever (3.11) has a root and the result is inf. J defaults to (3.12).
    """
    c, K, q2 = _constants(waveform)
    if K < q2:
        return math.inf
    J = J_integral(waveform) if J is None else J
    return c / q2 * math.exp(J - K / q2)


def low_amplitude(inp: Inputs) -> list[Check]:
    """(3.11) against the full numerics at B_s = 1e3, n = 1 (figure 7a)."""
    gaits = [("sine", {})] + [("square", {"sharpness": s}) for s in SHARPNESS_FIG7]
    out = []
    for name, params in gaits:
        tag = name if not params else f"{name} {params['sharpness']:g}"
        claim = Claim(f"swimmer.low_amplitude[{tag}]", "swimmer", "(3.11)-(3.12), figure 7a",
                      f"{tag}, n = 1, B_s = {B_S_LARGE:g}: W_s from (3.11) (J from (3.12)) "
                      "matches the full numerics: max |W_s - W_s(3.11)| / (a^2 Q_2) over a = "
                      + ", ".join(f"{a:g}" for a in A_LOW), 0.0)

        def check(name=name, params=params, claim=claim) -> Check:
            devs, alt, J_eff, sources = [], [], [], set()
            for a in A_LOW:
                w = make_waveform(name, a, **params)
                p = inp.swimmer(name, params, 1.0, B_S_LARGE, a)
                sources.add(p.source)
                scale = a**2 * Q2(w)
                devs.append(abs(p.W_s - low_amplitude_plastic_speed(w)) / scale)
                J_eff.append(effective_J(w, p.W_s))
                if name == "sine":
                    alt.append(abs(p.W_s - speed_with_J(w, J_PAPER_SINE)) / scale)
            note = (f"J = {J_integral(make_waveform(name, 0.1, **params)):.4f}; deviations "
                    + ", ".join(f"{d:.1%}" for d in devs))
            if alt:
                note += (f"; with the paper's J = {J_PAPER_SINE:g}: "
                         + ", ".join(f"{d:.1%}" for d in alt))
            note += ("; J that reproduces the numerics: " + ", ".join(f"{j:.3f}" for j in J_eff)
                     + "; " + ", ".join(sorted(sources)))
            return claim.verdict(max(devs), max(devs) <= 0.2, "max rel 0.2", note)

        out.append(claim.evaluate(check))
    return out


def speed_reversal(inp: Inputs) -> list[Check]:
    """§3.2: the sinusoid reverses only for a < 1e-7; sharp square waves at larger a."""
    sine = make_waveform("sine", 0.01)
    ours = reversal_amplitude(sine)
    first = Claim("swimmer.reversal_sine", "swimmer", "§3.2, (3.11)",
                  "sinusoid: (3.11) gives W_s < 0 only for a < 1e-7", 1e-7)
    squares = {s: reversal_amplitude(make_waveform("square", 0.01, sharpness=s))
               for s in SHARPNESS_FIG7}
    second = Claim("swimmer.reversal_square", "swimmer", "§3.2, figure 7a",
                   "smoothed square waves (3.14): the amplitude below which (3.11) gives W_s < 0 "
                   "grows with the sharpness and reaches figure 7a's range (a >= 1e-3); value "
                   f"for sharpness {SHARPNESS_FIG7[-1]:g} (inf: W_s < 0 wherever (3.11) has a "
                   "root)", math.nan)
    a = np.array(list(squares.values()))
    note = "; ".join(f"sharpness {s:g}: {v:.3g}" for s, v in squares.items())
    numeric = _numerical_reversal(inp, SHARPNESS_FIG7[-1])
    return [first.verdict(ours, ours < 1e-7, "< 1e-7",
                          f"J from (3.12); with the paper's J = {J_PAPER_SINE:g}: "
                          f"{reversal_amplitude(sine, J_PAPER_SINE):.3g}"),
            second.verdict(a[-1], bool(np.all(a[1:] >= a[:-1]) and a[-1] >= 1e-3),
                           "non-decreasing, last >= 1e-3", note + "; " + numeric)]


def _numerical_reversal(inp: Inputs, sharpness: float) -> str:
    """Where the full numerics (B_s = 1e3, n = 1) change sign on the low-amplitude grid."""
    try:
        speeds = [(a, inp.swimmer("square", {"sharpness": sharpness}, 1.0, B_S_LARGE, a).W_s)
                  for a in A_LOW]
    except (NotChecked, ParameterError) as exc:
        return f"numerics not available ({exc})"
    return "numerics at B_s = 1e3: " + ", ".join(f"W_s({a:g}) = {w:.3g}" for a, w in speeds)


CHECKS = (hancock, newtonian_efficiency, burrowing_window, burrowing_deficit_check,
          peak_efficiency, power_limits, power_large_a, low_amplitude, speed_reversal)
