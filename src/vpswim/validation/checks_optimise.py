"""Checks of the gait optimiser (:mod:`vpswim.optimise`, beyond the paper).

- The Newtonian law (2.7): the optimum against Lighthill's optimal sawtooth
  (:func:`vpswim.optimise.lighthill_sawtooth`), approached from below as M grows.
- The plastic limit, large B_s: the optimum against min Q subject to (3.18).
- Every optimised (n, B_s) (``results/optimise/*.nc``): at least the best of the paper's gaits,
  reproducible from two starts within 1e-3.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping

import xarray as xr

from vpswim.forcelaw import NewtonianLaw
from vpswim.optimise import (
    Optimum,
    burrowing_bound,
    lighthill_sawtooth,
    minimum_burrowing_arclength,
    optimise,
)
from vpswim.validation.check import Check, Claim, NotChecked

#: Harmonics of the Newtonian sequence; the last must come within 0.5 % of (2.7)'s optimum.
NEWTONIAN_MODES = (2, 4, 8, 16)
#: The smallest B_s counted as "large" for the plastic limit.
B_S_PLASTIC = 100.0
#: Relative tolerance of the plastic limit: the window width beta ~ 5 of (3.18) is itself
#: approximate (figure 8).
PLASTIC_REL = 0.05
#: Reproducibility: |eta| difference of the two polished starts.
SPREAD = 1e-3
#: Slack of "at least the paper's best": the amplitude searches stop at 1e-4 a.
MARGIN_SLACK = 1e-5


@functools.cache
def _newtonian(modes: int) -> Optimum:
    """The Newtonian optimum without a curvature bound (cached: it is the same every run)."""
    return optimise(1.0, 0.0, NewtonianLaw(), modes=modes, rho=0.0, compare=False)


def lighthill() -> list[Check]:
    """(2.7): the optimum within 0.5 % of Lighthill's sawtooth, from below as M grows."""
    eta_L = lighthill_sawtooth(2.0)["eta"]
    etas = [_newtonian(m).eta for m in NEWTONIAN_MODES]
    close = Claim("swimmer.optimise_lighthill", "swimmer", "(2.7), (2.21); Lighthill 1975",
                  f"Newtonian optimum over M = {NEWTONIAN_MODES[-1]} odd harmonics (no "
                  "curvature bound) equals Lighthill's optimal sawtooth (1 - 2^-1/2)^2", eta_L)
    below = Claim("swimmer.optimise_lighthill_from_below", "swimmer", "(2.7); Lighthill 1975",
                  "Newtonian optimum rises towards Lighthill's sawtooth from below as M grows "
                  f"(M = {', '.join(map(str, NEWTONIAN_MODES))}); ours: the last eta / bound",
                  1.0)
    rising = all(b > a for a, b in zip(etas, etas[1:], strict=False)) and etas[-1] <= eta_L
    listed = ", ".join(f"{e:.6f}" for e in etas)
    return [close.compare(etas[-1], rel=0.005, note=f"eta_M = {listed}"),
            below.verdict(etas[-1] / eta_L, rising, "strictly rising, <= 1", f"eta_M = {listed}")]


def _by_n(optimised: Mapping[str, xr.Dataset]) -> dict[float, list[xr.Dataset]]:
    out: dict[float, list[xr.Dataset]] = {}
    for ds in optimised.values():
        out.setdefault(float(ds.attrs["n"]), []).append(ds)
    return {n: sorted(v, key=lambda d: float(d.attrs["B_s"])) for n, v in sorted(out.items())}


def plastic_limit(optimised: Mapping[str, xr.Dataset]) -> list[Check]:
    """Large B_s: eta_opt against 1/Q_min, Q minimised subject to (3.18) (§3.3)."""
    out = []
    for n, rows in _by_n(optimised).items() or {math.nan: []}.items():
        ds = rows[-1] if rows else None
        B_s = float(ds.attrs["B_s"]) if ds is not None else math.nan
        claim = Claim(f"swimmer.optimise_plastic[n={n:g}]", "swimmer", "(3.18), §3.3",
                      "large B_s: the optimum approaches 1/Q_min, Q minimised over the same "
                      "gaits subject to (3.18) and the curvature bound (ours: eta_opt at the "
                      "largest B_s)", _prediction(ds) if ds is not None else math.nan)

        def check(ds=ds, B_s=B_s, claim=claim) -> Check:
            if ds is None:
                raise NotChecked("no optimise results given")
            if B_s < B_S_PLASTIC:
                raise NotChecked(f"largest optimised B_s = {B_s:g} < {B_S_PLASTIC:g}")
            gap = float(ds["eta"]) / claim.paper - 1.0
            return claim.compare(float(ds["eta"]), rel=PLASTIC_REL,
                                 note=f"B_s = {B_s:g}: gap {100 * gap:+.2f} %; closed form "
                                 f"without the curvature bound {burrowing_bound()['eta']:.4f}")

        out.append(claim.evaluate(check))
    return out


def _prediction(ds: xr.Dataset) -> float:
    """1/Q_min of :func:`vpswim.optimise.minimum_burrowing_arclength` for ``ds``'s family."""
    Q, _ = minimum_burrowing_arclength(int(ds.attrs["modes"]), float(ds.attrs["rho"]),
                                       float(ds.attrs["wavelength_over_radius"]))
    return 1.0 / Q


def paper_gaits_and_spread(optimised: Mapping[str, xr.Dataset]) -> list[Check]:
    """Per n: eta_opt >= the best paper gait (within the bound) and two starts agree."""
    out = []
    for n, rows in _by_n(optimised).items() or {math.nan: []}.items():
        beats = Claim(f"swimmer.optimise_beats_paper[n={n:g}]", "swimmer", "§3.3, figure 10",
                      "at every B_s the optimum is at least the best paper gait (sine, sawtooth, "
                      "square) at its best amplitude within the same curvature bound "
                      "(ours: the smallest margin)", 0.0)
        again = Claim(f"swimmer.optimise_reproducible[n={n:g}]", "swimmer", "figure 10",
                      "at every B_s two polished starts agree within 1e-3 in eta "
                      "(ours: the largest spread)", 0.0)
        if not rows:
            out += [c.not_checked("no optimise results given") for c in (beats, again)]
            continue
        feasible = [float(d["eta"]) - float(d["feasible_eta"].max()) for d in rows]
        free = [float(d["eta"]) - float(d["paper_eta"].max()) for d in rows]
        spread = [float(d["spread"]) for d in rows]
        B_s = [float(d.attrs["B_s"]) for d in rows]
        listed = "; ".join(f"B_s = {b:g}: {m:+.4f} ({u:+.4f} unbounded)"
                           for b, m, u in zip(B_s, feasible, free, strict=True))
        converged = sum(int(d["converged"]) for d in rows)
        out.append(beats.verdict(min(feasible), min(feasible) >= -MARGIN_SLACK,
                                 f">= -{MARGIN_SLACK:g}", f"margins {listed}"))
        out.append(again.verdict(max(spread), max(spread) <= SPREAD, f"<= {SPREAD:g}",
                                 "; ".join(f"B_s = {b:g}: {s:.1e}" for b, s in
                                           zip(B_s, spread, strict=True))
                                 + f"; {converged}/{len(rows)} converged"))
    return out


def run(optimised: Mapping[str, xr.Dataset] | None) -> list[Check]:
    """Every check of the optimiser; the data checks need ``optimised`` (else not checked)."""
    optimised = dict(optimised or {})
    return lighthill() + plastic_limit(optimised) + paper_gaits_and_spread(optimised)


__all__ = ["run", "lighthill", "plastic_limit", "paper_gaits_and_spread"]
