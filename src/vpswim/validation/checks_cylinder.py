"""Checks of the cylinder drag (§2.1, App. A) against the force table."""

from __future__ import annotations

import math

import numpy as np

from vpswim.asymptotics.cylinder import A_FZ, BETA_WINDOW, FX_PLASTIC, alpha_n, window_coordinate
from vpswim.asymptotics.swimmer import burrowing_threshold
from vpswim.cylinder.axial import plug_radius, transverse_linear_response
from vpswim.cylinder.linear_window import S_CANDIDATE, overlap_angle
from vpswim.validation.check import (
    BI_PLASTIC,
    Check,
    Claim,
    Inputs,
    NotChecked,
    plastic_extrapolate,
)
from vpswim.validation.per_n import per_n
from vpswim.waveforms import make_waveform

HALF_PI = 0.5 * math.pi
#: Window coordinate s = alpha_n Bi^(2/(n+1)) delta below which Fx is taken as linear in delta.
S_LINEAR = 0.3
#: A point "well outside" the window: ten times the paper's beta.
S_OUTER = 10.0 * BETA_WINDOW
#: The window edge beta is where delta_f reaches this fraction of its outer value.
BETA_FRACTION = 0.9
#: The force angle is checked to rise monotonically across the window for 0 < delta <= this,
#: up to a relative overshoot of MONOTONE_TOL of tan(delta_f).
MONOTONE_DELTA = 0.01
MONOTONE_TOL = 0.05
#: Bingham numbers below which a table row counts as "small Bi" (§2.1.1).
BI_VISCOUS = 1.0 / 16.0


def axial_exact(inp: Inputs) -> list[Check]:
    """Fz at delta = 0 and the yield radius against the exact axial solution (A7)-(A8)."""
    drag = Claim("cylinder.axial_exact", "cylinder", "(A7)-(A8)",
                 "pure axial motion: F_z = -2 pi r_p Bi with r_p from w(r_p) = 0 in (A8), "
                 "all tabulated n and Bi (max relative error)", 0.0)
    radius = Claim("cylinder.axial_yield_radius", "cylinder", "(A8)",
                   "pure axial motion: the yield surface is the circle r = r_p (max relative "
                   "error of r_y(theta))", 0.0)

    def errors() -> tuple[np.ndarray, np.ndarray, list[tuple[float, float]]]:
        ds = inp.need_table()
        if float(ds["delta"].values[0]) != 0.0:
            raise NotChecked("the table has no delta = 0 column")
        keys = [(float(n), float(b)) for n in ds["n"].values for b in ds["Bi"].values]
        r_p = np.array([plug_radius(n, b) for n, b in keys]).reshape(ds["Fz"].shape[:2])
        Bi = ds["Bi"].values[None, :]
        e_f = np.abs(ds["Fz"].values[:, :, 0] / (-2.0 * math.pi * r_p * Bi) - 1.0)
        e_r = np.abs(ds["r_yield"].values[:, :, 0, :] / r_p[..., None] - 1.0).max(axis=-1)
        return e_f, e_r, keys

    cache: list = []

    def one(claim: Claim, which: int, rel: float) -> Check:
        cache[:] = cache or [errors()]
        values, keys = cache[0][which], cache[0][2]
        worst = int(np.argmax(np.where(np.isnan(values), np.inf, values)))
        n, b = keys[worst]
        ours = float(values.ravel()[worst])
        note = (f"worst at n = {n:g}, Bi = {b:.4g}; {int(np.isnan(values).sum())} NaN; "
                f"{int((values > rel).sum())} of {values.size} points above tolerance")
        return claim.verdict(ours, bool(ours <= rel), f"max rel <= {rel:g}", note)

    return [drag.evaluate(lambda: one(drag, 0, 0.01)),
            radius.evaluate(lambda: one(radius, 1, 0.02))]


@per_n("cylinder.powerlaw_axial", "(2.8)",
       "F_z(delta = 0, n, Bi -> 0) = -2 pi (1/n - 1)^n for n < 1 (magnitude); table at its "
       "smallest Bi", lambda n: 2.0 * math.pi * (1.0 / n - 1.0) ** n, where=lambda n: n < 1.0)
def powerlaw_axial(inp: Inputs, claim: Claim, n: float) -> Check:
    """(2.8): the power-law axial drag, from (A8) at Bi -> 0 and from the table at Bi_min."""
    Bi, Fz = inp.column("Fz", n, 0.0)
    exact = 2.0 * math.pi * plug_radius(n, Bi[0]) * Bi[0]
    limit = 2.0 * math.pi * plug_radius(n, 1e-12) * 1e-12
    gap = abs(exact / claim.paper - 1.0)
    note = (f"Bi = {Bi[0]:.4g}; exact (A8) there {exact:.5g} (finite-Bi gap {gap:.2%}); "
            f"(A8) at Bi = 1e-12: {limit:.6g}")
    return claim.compare(abs(Fz[0]), rel=gap + 0.01, note=note)


def newtonian_trend(inp: Inputs) -> list[Check]:
    """(2.7) for n = 1: 2 pi/|Fz(0)| and 4 pi/|Fx(pi/2)| grow like log(1/Bi) as Bi -> 0."""
    out = []
    for name, delta, scale, label in (("Fz", 0.0, 2.0, "axial, delta = 0"),
                                      ("Fx", HALF_PI, 4.0, "transverse, delta = pi/2")):
        claim = Claim(f"cylinder.newtonian_trend[{name}]", "cylinder", "(2.7)",
                      f"n = 1, Bi << 1 ({label}): {scale:g} pi/|{name}| ~ log(1/Bi); slope "
                      f"d({scale:g} pi/|{name}|)/d log(1/Bi) between the two smallest Bi", 1.0)

        def check(name=name, delta=delta, scale=scale, claim=claim) -> Check:
            if 1.0 not in inp.n_values():
                raise NotChecked("the table has no n = 1")
            Bi, F = inp.column(name, 1.0, delta)
            if Bi.size < 2 or Bi[1] > BI_VISCOUS:
                raise NotChecked(f"fewer than two tabulated Bi <= {BI_VISCOUS:g}")
            y, x = scale * math.pi / np.abs(F[:2]), np.log(1.0 / Bi[:2])
            slope = float((y[1] - y[0]) / (x[1] - x[0]))
            exact = [2.0 * math.pi * plug_radius(1.0, b) * b for b in Bi[:2]]
            ref = (2.0 * math.pi / exact[1] - 2.0 * math.pi / exact[0]) / (x[1] - x[0])
            note = (f"Bi = {Bi[0]:.3g}, {Bi[1]:.3g}; ratio (2.7)/table at Bi_min "
                    f"{scale * math.pi / math.log(1 / Bi[0]) / abs(F[0]):.3f}; the exact axial "
                    f"solution (A8) has slope {ref:.3f} there (log log corrections)")
            return claim.compare(slope, abs=0.3, note=note)

        out.append(claim.evaluate(check))
    return out


@per_n("cylinder.thickening_scaling", "§2.1.1, figure 2c",
       "n > 1, Bi << 1: |F_x(pi/2)| ~ Bi^(1 - 1/n); d log|F_x|/d log Bi between the two "
       "smallest Bi", lambda n: 1.0 - 1.0 / n, where=lambda n: n > 1.0)
def thickening_scaling(inp: Inputs, claim: Claim, n: float) -> Check:
    """§2.1.1: for n > 1 the drag vanishes like Bi^(1 - 1/n) as Bi -> 0 (figure 2c)."""
    Bi, Fx = inp.column("Fx", n, HALF_PI)
    if Bi.size < 2 or Bi[1] > BI_VISCOUS:
        raise NotChecked(f"fewer than two tabulated Bi <= {BI_VISCOUS:g}")
    slope = float(np.diff(np.log(np.abs(Fx[:2])))[0] / np.diff(np.log(Bi[:2]))[0])
    axial = [plug_radius(n, b) * b for b in Bi[:2]]
    ref = float(np.diff(np.log(axial))[0] / np.diff(np.log(Bi[:2]))[0])
    note = f"Bi = {Bi[0]:.3g}, {Bi[1]:.3g}; the exact axial drag (A8) has slope {ref:.3f} there"
    return claim.compare(slope, abs=0.1, note=note)


@per_n("cylinder.plastic_transverse", "§3.2, (3.6)",
       "plastic limit f_x(pi/2) = lim |F_x(pi/2)|/Bi = 4(pi + 2 sqrt 2)", FX_PLASTIC)
def plastic_transverse(inp: Inputs, claim: Claim, n: float) -> Check:
    """f_x(pi/2) = 4(pi + 2 sqrt 2): |Fx|/Bi at delta = pi/2 extrapolated in Bi^(-1/(n+1))."""
    Bi, Fx = inp.column("Fx", n, HALF_PI)
    limit, err = plastic_extrapolate(Bi, np.abs(Fx) / Bi, n)
    note = (f"linear fit in Bi^(-1/(n+1)) over Bi = {_bis(Bi)}; extrapolation uncertainty "
            f"{err:.3g}; at Bi = {Bi[-1]:.4g}: {abs(Fx[-1]) / Bi[-1]:.5g}")
    return claim.compare(limit, rel=0.02, note=note)


def window_slope(inp: Inputs) -> list[Check]:
    """(2.9a): Fx/delta -> -alpha_n pi Bi^((n+3)/(n+1)) inside the window, Bi -> oo."""
    out = []
    for n in inp.n_or_nan():
        claim = Claim(f"cylinder.window_slope[n={n:g}]", "cylinder", "(2.9a), (2.10)",
                      "reorientation window: F_x ~ -alpha_n pi Bi^((n+3)/(n+1)) delta; "
                      "alpha_n from the table (Bi -> oo)", float(alpha_n(n)))

        def check(n=n, claim=claim) -> Check:
            Bi, ratio, delta = _linear_window(inp, n)
            limit, err = plastic_extrapolate(Bi, ratio, n)
            note = (f"smallest delta with s <= {S_LINEAR:g} at each Bi; ratio to (2.9a) "
                    f"extrapolated linearly in Bi^(-1/(n+1)) over Bi = {_bis(Bi)} "
                    f"(uncertainty {err * claim.paper:.3g}); ratio at Bi = {Bi[-1]:.4g}, "
                    f"delta = {delta[-1]:.3g}: {ratio[-1]:.4f}")
            return claim.compare(limit * claim.paper, rel=0.05, note=note)

        out.append(claim.evaluate(check))
        claim = Claim(f"cylinder.window_linear[n={n:g}]", "cylinder", "App. A.2, (A16)",
                      "delta -> 0 at finite Bi: the full solve's F_x/delta at the smallest "
                      "tabulated delta at or above the overlap angle (below it the table holds "
                      "the linear response itself) against the linear response (Ritz solution, "
                      "vpswim.cylinder.axial); max relative difference over the three largest "
                      "Bi", 0.0)

        def linear(n=n, claim=claim) -> Check:
            Bi, Fx_over_delta, delta = _overlap_points(inp, n)
            exact = np.array([transverse_linear_response(n, b) for b in Bi])
            err = np.abs(Fx_over_delta / exact - 1.0)
            note = ", ".join(f"Bi = {b:.4g} (delta = {d:.3g}): {e:.2%}"
                             for b, d, e in zip(Bi, delta, err, strict=True))
            return claim.verdict(float(err.max()), bool(err.max() <= 0.03), "max rel <= 0.03",
                                 note)

        out.append(claim.evaluate(linear))
    return out


def _overlap_points(inp: Inputs, n: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The three largest Bi >= BI_PLASTIC with a tabulated delta in [delta_a, 2.5 delta_a]
    (delta_a the candidate overlap angle of :func:`vpswim.cylinder.linear_window.overlap_angle`,
    at or above every row's delta_c, so the table holds a full solve there): Bi, Fx/delta
    there (the smallest such delta) and delta."""
    ds = inp.need_table()
    i = inp.n_index(n)
    delta = np.asarray(ds["delta"].values, float)
    found = []
    for j, b in enumerate(ds["Bi"].values):
        d_c = overlap_angle(n, float(b), S_CANDIDATE)
        k = np.nonzero((delta >= d_c) & (delta <= 2.5 * d_c))[0]
        if b >= BI_PLASTIC and k.size:
            found.append((float(b), float(ds["Fx"].values[i, j, k[0]]) / delta[k[0]],
                          delta[k[0]]))
    if len(found) < 3:
        raise NotChecked(f"fewer than three Bi >= {BI_PLASTIC:g} with a tabulated delta in "
                         "[delta_c, 2.5 delta_c]")
    Bi, ratio, d = (np.array(col) for col in zip(*found[-3:], strict=True))
    return Bi, ratio, d


def _linear_window(inp: Inputs, n: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per Bi >= BI_PLASTIC: Fx / (2.9a) at the smallest delta > 0 with s <= S_LINEAR."""
    ds = inp.need_table()
    i = inp.n_index(n)
    delta = np.asarray(ds["delta"].values, float)
    k = int(np.nonzero(delta > 0)[0][0]) if np.any(delta > 0) else None
    if k is None:
        raise NotChecked("the table has no delta > 0")
    rows = [(b, j) for j, b in enumerate(ds["Bi"].values)
            if b >= BI_PLASTIC and window_coordinate(delta[k], n, b) <= S_LINEAR]
    if len(rows) < 3:
        raise NotChecked(f"fewer than three Bi >= {BI_PLASTIC:g} whose smallest delta > 0 lies "
                         f"in the linear window (s <= {S_LINEAR:g})")
    Bi = np.array([b for b, _ in rows])
    Fx = np.array([ds["Fx"].values[i, j, k] for _, j in rows])
    ratio = Fx / (-alpha_n(n) * math.pi * Bi ** ((n + 3.0) / (n + 1.0)) * delta[k])
    return Bi, ratio, np.full(Bi.shape, delta[k])


def window_width(inp: Inputs) -> list[Check]:
    """beta ~ 5 (figure 8, (3.18)) and the outer force angle ~ pi/3 (App. A.3)."""
    out = []
    for n in inp.n_or_nan():
        beta = Claim(f"cylinder.window_width[n={n:g}]", "cylinder", "figure 8, (3.18)",
                     f"window width beta: the s = alpha_n Bi^(2/(n+1)) delta at which delta_f "
                     f"first reaches {BETA_FRACTION:.0%} of its value at s = {S_OUTER:g} "
                     "(largest Bi whose delta grid spans the window)", BETA_WINDOW)
        plateau = Claim(f"cylinder.window_plateau[n={n:g}]", "cylinder", "App. A.3",
                        f"outside the window (s = {S_OUTER:g}, delta << 1) the force angle "
                        "delta_f is close to pi/3", math.pi / 3.0)

        def profile(n=n) -> tuple[np.ndarray, np.ndarray, float, float]:
            """(s, delta_f, delta_f at S_OUTER, Bi) at the largest Bi whose delta grid spans
            s in [0.5, S_OUTER] with delta <= 0.2 at S_OUTER."""
            ds = inp.need_table()
            i = inp.n_index(n)
            delta = np.asarray(ds["delta"].values, float)
            on = (delta > 0) & (delta < HALF_PI - 1e-9)
            for j in range(ds["Bi"].size - 1, -1, -1):
                Bi = float(ds["Bi"].values[j])
                s = window_coordinate(delta[on], n, Bi)
                if Bi < BI_PLASTIC:
                    break
                if s[0] <= 0.5 and s[-1] >= S_OUTER and delta[on][s >= S_OUTER][0] <= 0.2:
                    f = np.arctan(ds["Fx"].values[i, j, on] / ds["Fz"].values[i, j, on])
                    return s, f, float(np.interp(math.log(S_OUTER), np.log(s), f)), Bi
            raise NotChecked(f"no tabulated Bi >= {BI_PLASTIC:g} whose delta grid spans s in "
                             f"[0.5, {S_OUTER:g}] with delta <= 0.2")

        def width(n=n, beta=beta) -> Check:
            s, f, outer, Bi = profile(n)
            k = int(np.nonzero(f >= BETA_FRACTION * outer)[0][0])
            if k == 0:
                raise NotChecked(f"delta_f at the smallest delta (s = {s[0]:.3g}) already "
                                 f"exceeds {BETA_FRACTION:.0%} of its outer value")
            t = (BETA_FRACTION * outer - f[k - 1]) / (f[k] - f[k - 1])
            value = math.exp((1 - t) * math.log(s[k - 1]) + t * math.log(s[k]))
            a_star = burrowing_threshold(make_waveform("sine", 0.1), beta=value)
            note = (f"Bi = {Bi:.4g}; delta_f(s = {S_OUTER:g}) = {outer:.4f}; linear in log s "
                    f"between tabulated deltas; tolerance a factor 2 (the paper: 'roughly'); "
                    f"with this beta (3.18) gives a* = {a_star:.4f} for the sinusoid")
            return beta.verdict(value, BETA_WINDOW / 2 <= value <= 2 * BETA_WINDOW,
                                "factor 2", note)

        def level(n=n, plateau=plateau) -> Check:
            _, _, outer, Bi = profile(n)
            return plateau.compare(outer, rel=0.1, note=f"atan(F_x/F_z) at Bi = {Bi:.4g}")

        out += [beta.evaluate(width), plateau.evaluate(level)]
    return out


@per_n("cylinder.window_monotone", "figure 8, App. A.2-A.3",
       f"at Bi >= {BI_PLASTIC:g} and 0 < delta <= {MONOTONE_DELTA:g}, tan delta_f = |F_x/F_z| "
       "never exceeds its values at larger delta (largest relative overshoot over the rows)", 0.0)
def window_monotone(inp: Inputs, claim: Claim, n: float) -> Check:
    """Figure 8: across the window delta_f rises monotonically with delta to its plateau."""
    ds = inp.need_table()
    i = inp.n_index(n)
    delta = np.asarray(ds["delta"].values, float)
    on = (delta > 0) & (delta <= MONOTONE_DELTA)
    if on.sum() < 3:
        raise NotChecked(f"fewer than three tabulated 0 < delta <= {MONOTONE_DELTA:g}")
    worst, where, rows, bad = 0.0, "", 0, 0
    for j, Bi in enumerate(ds["Bi"].values):
        if Bi < BI_PLASTIC:
            continue
        t = np.abs(ds["Fx"].values[i, j, on] / ds["Fz"].values[i, j, on])
        ahead = np.maximum.accumulate(t[:0:-1])[::-1]  # max of t over larger delta
        over = t[:-1] / ahead - 1.0
        k = int(np.argmax(over))
        rows += 1
        bad += int(over[k] > MONOTONE_TOL)
        if over[k] > worst:
            worst, where = float(over[k]), f"Bi = {Bi:.4g}, delta = {delta[on][k]:.3g}"
    if not rows:
        raise NotChecked(f"no tabulated Bi >= {BI_PLASTIC:g}")
    note = (f"worst at {where or 'none'}; {bad} of {rows} rows overshoot by more than "
            f"{MONOTONE_TOL:.0%}")
    return claim.verdict(worst, worst <= MONOTONE_TOL, f"<= {MONOTONE_TOL:g}", note)


@per_n("cylinder.plastic_axial_slope", "(3.7), figure 9e",
       "outside the window f_z(delta) = lim |F_z|/Bi ~ A (pi/2 - delta) with A ~ 4.4", A_FZ)
def plastic_axial_slope(inp: Inputs, claim: Claim, n: float) -> Check:
    """(3.7): f_z(delta) ~ A (pi/2 - delta), A ~ 4.4, fitted to the plastic limit."""
    ds = inp.need_table()
    Bi = np.asarray(ds["Bi"].values, float)
    big = Bi[Bi >= BI_PLASTIC]
    if big.size < 3:
        raise NotChecked(f"fewer than three tabulated Bi >= {BI_PLASTIC:g}")
    delta = np.asarray(ds["delta"].values, float)
    outside = delta[window_coordinate(delta, n, big[-3]) >= S_OUTER]
    if outside.size < 4 or outside[0] > 0.3:
        raise NotChecked(f"fewer than four tabulated delta outside the window "
                         f"(s >= {S_OUTER:g}) at Bi = {big[-3]:.4g}, or none below 0.3")
    f_z = np.array([plastic_extrapolate(Bi, np.abs(inp.column("Fz", n, d)[1]) / Bi, n)[0]
                    for d in outside])
    u = HALF_PI - outside
    A = float(np.trapezoid(f_z * u, outside) / np.trapezoid(u * u, outside))
    rms = math.sqrt(np.trapezoid((f_z - A * u) ** 2, outside) / (outside[-1] - outside[0]))
    note = (f"f_z extrapolated linearly in Bi^(-1/(n+1)) at each delta in "
            f"[{outside[0]:.3g}, pi/2]; least squares over delta (trapezoid rule); "
            f"rms misfit {rms:.3g}; f_z(delta_min) = {f_z[0]:.4g} (2 pi = 6.283); "
            f"local slope f_z/(pi/2 - delta) at delta = {outside[-2]:.3g}: "
            f"{f_z[-2] / u[-2]:.4g} (sets the log terms of (3.11))")
    return claim.compare(A, rel=0.05, note=note)


def tanner(inp: Inputs) -> list[Check]:
    """Tanner's (1993) approximate F_x ~ 12.1 at n = 1/2, Bi -> 0, delta = pi/2 (figure 2d)."""
    claim = Claim("cylinder.tanner", "cylinder", "figure 2(d), Tanner (1993)",
                  "power-law limit n = 1/2, delta = pi/2: |F_x| ~ 12.1 (Tanner's approximate "
                  "solution; compared, not forced); table at its smallest Bi", 12.1)

    def check() -> Check:
        if 0.5 not in inp.n_values():
            raise NotChecked("the table has no n = 1/2")
        Bi, Fx = inp.column("Fx", 0.5, HALF_PI)
        if Bi[0] > BI_VISCOUS:
            raise NotChecked(f"the smallest tabulated Bi exceeds {BI_VISCOUS:g}")
        note = (f"Bi = {Bi[0]:.3g}: {abs(Fx[0]):.4g}" +
                (f"; Bi = {Bi[1]:.3g}: {abs(Fx[1]):.4g}" if Bi.size > 1 else "") +
                "; Tanner's value is itself approximate (see docs/validation.md)")
        return claim.compare(abs(Fx[0]), rel=0.05, note=note)

    return [claim.evaluate(check)]


def _bis(Bi: np.ndarray) -> str:
    return ", ".join(f"{b:.4g}" for b in Bi[Bi >= BI_PLASTIC][-3:])


CHECKS = (axial_exact, powerlaw_axial, newtonian_trend, thickening_scaling, plastic_transverse,
          window_slope, window_width, window_monotone, plastic_axial_slope, tanner)
