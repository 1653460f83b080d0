"""Internal consistency of the force table: energy identity, symmetries, convergence, domain."""

from __future__ import annotations

import math

import numpy as np

from vpswim.forcelaw import extend
from vpswim.validation.check import Check, Claim, Inputs

#: Names a table may use for a per-point grid-convergence error estimate of Fx, Fz.
ERROR_VARIABLES = ("Fx_error", "Fz_error")


def energy_identity(inp: Inputs) -> list[Check]:
    """D = -F.U (virtual power): max |D + Fx sin delta + Fz cos delta| / D over the table."""
    claim = Claim("consistency.energy_identity", "consistency", "(A6), (2.20)",
                  "dissipation equals the work of the drag, D + F.U = 0, at every table point "
                  "(max relative gap)", 0.0)

    def check() -> Check:
        ds = inp.need_table()
        delta, good = ds["delta"].values, ds["converged"].values == 1
        with np.errstate(divide="ignore", invalid="ignore"):
            gap = np.abs(ds["D"].values + ds["Fx"].values * np.sin(delta)
                         + ds["Fz"].values * np.cos(delta)) / ds["D"].values
        gap = np.where(good, gap, 0.0)
        stored = float(np.nanmax(np.where(good, ds["energy_gap"].values, 0.0)))
        worst = np.unravel_index(int(np.argmax(np.nan_to_num(gap, nan=np.inf))), gap.shape)
        note = (f"worst at {_where(ds, worst)}; stored energy_gap max {stored:.3g}; "
                f"{int((~good).sum())} unconverged points excluded")
        value = float(gap[worst])
        return claim.verdict(value, bool(value <= 1e-3 and stored <= 1e-3), "<= 1e-3 (and "
                             "stored energy_gap)", note)

    return [claim.evaluate(check)]


def symmetries(inp: Inputs) -> list[Check]:
    """Fx(0) = 0, Fz(pi/2) = 0, signs, and the extended law's symmetries at the table nodes."""
    ends = Claim("consistency.symmetry_ends", "consistency", "§2.1.2, forcelaw.extend",
                 "by symmetry F_x(delta = 0) = 0 and F_z(pi/2) = 0 (max relative to |F|)", 0.0)
    signs = Claim("consistency.drag_signs", "consistency", "(2.5)",
                  "drag opposes motion: F_x <= 0 and F_z <= 0 for 0 <= delta <= pi/2 (points "
                  "violating)", 0.0)
    law = Claim("consistency.symmetry_law", "consistency", "forcelaw.extend",
                "ForceTable through extend: F(-delta) = (-F_x, F_z), F(pi - delta) = "
                "(F_x, -F_z), F(pi + delta) = (-F_x, -F_z), and it reproduces the table at "
                "its nodes (max relative deviation)", 0.0)

    def end_values() -> Check:
        ds = inp.need_table()
        delta = ds["delta"].values
        scale = np.hypot(ds["Fx"].values, ds["Fz"].values)
        parts = []
        if delta[0] == 0.0:
            parts.append(np.abs(ds["Fx"].values[..., 0]) / scale[..., 0])
        if abs(delta[-1] - 0.5 * math.pi) < 1e-9:
            parts.append(np.abs(ds["Fz"].values[..., -1]) / scale[..., -1])
        if not parts:
            return ends.not_checked("the table has neither delta = 0 nor delta = pi/2")
        value = float(max(p.max() for p in parts))
        return ends.verdict(value, value <= 1e-6, "<= 1e-6", f"{len(parts)} end column(s)")

    def sign_count() -> Check:
        ds = inp.need_table()
        Fx, Fz = ds["Fx"].values, ds["Fz"].values
        # A symmetry zero (Fx at delta = 0, Fz at pi/2) is solver noise of either sign; the
        # end check bounds it by 1e-6 |F|, so only a value above that counts here.
        noise = 1e-6 * np.hypot(Fx, Fz)
        bad = int((Fx > noise).sum() + (Fz > noise).sum())
        return signs.verdict(bad, bad == 0, "none",
                             f"of {2 * Fx.size} values (positive beyond 1e-6 |F|)")

    def extended() -> Check:
        ds = inp.need_table()
        forces = inp.law
        N, B, D = np.meshgrid(ds["n"].values, ds["Bi"].values, ds["delta"].values,
                              indexing="ij")
        Fx, Fz = ds["Fx"].values, ds["Fz"].values
        scale = np.hypot(Fx, Fz)
        worst = 0.0
        for angle, sx, sz in ((D, 1, 1), (-D, -1, 1), (math.pi - D, 1, -1),
                              (math.pi + D, -1, -1)):
            gx, gz = extend(forces, angle, N, B)
            worst = max(worst, float(np.max(np.hypot(gx - sx * Fx, gz - sz * Fz) / scale)))
        return law.verdict(worst, worst <= 1e-9, "<= 1e-9", f"{Fx.size} nodes x 4 angles")

    return [ends.evaluate(end_values), signs.evaluate(sign_count), law.evaluate(extended)]


def convergence(inp: Inputs) -> list[Check]:
    """Every point certified, a per-point grid-convergence error, a domain holding the plug."""
    certified = Claim("consistency.converged", "consistency", "App. A.1",
                      "every table point is a converged solve (points with converged != 1)", 0.0)
    error = Claim("consistency.grid_convergence", "consistency", "App. A.1",
                  "per-point grid-convergence error estimate of (F_x, F_z) (max relative)", 0.0)
    domain = Claim("consistency.domain", "consistency", "App. A.1",
                   "the computational domain contains the yielded region: min over points of "
                   "R_outer / max_theta r_y (must exceed 1)", 1.0)

    def flags() -> Check:
        bad = int((inp.need_table()["converged"].values != 1).sum())
        return certified.verdict(bad, bad == 0, "none")

    def estimate() -> Check:
        ds = inp.need_table()
        missing = [v for v in ERROR_VARIABLES if v not in ds]
        if missing:
            return error.not_checked(
                f"the table carries no per-point error estimate (no {', '.join(missing)}; "
                "the schema of docs/architecture.md has none); the delta = 0 column against "
                "the exact (A8) (cylinder.axial_exact) bounds the discretisation error there")
        rel = (np.hypot(ds["Fx_error"].values, ds["Fz_error"].values)
               / np.hypot(ds["Fx"].values, ds["Fz"].values))
        if np.isnan(rel).all():
            return error.not_checked(
                f"the table carries no per-point error estimate (the solver "
                f"{ds.attrs.get('method', '?')!r} gave none: Fx_error, Fz_error are NaN); "
                "the delta = 0 column against the exact (A8) "
                "bounds the discretisation error there")
        worst = np.unravel_index(int(np.nanargmax(rel)), rel.shape)
        value = float(rel[worst])
        note = (f"|(Fx_error, Fz_error)| / |F|; worst at {_where(ds, worst)}; "
                f"{int((rel > 0.01).sum())} of {rel.size} points above 1%")
        return error.verdict(value, value <= 0.01, "<= 0.01", note)

    def contains() -> Check:
        ds = inp.need_table()
        good = ds["converged"].values == 1
        r_y = ds["r_yield"].values[good]
        nan = int(np.isnan(r_y).any(axis=-1).sum())
        ratio = float(np.nanmin(ds["R_outer"].values[good] / np.nanmax(r_y, axis=-1)))
        return domain.verdict(ratio, ratio > 1.0 and nan == 0, "> 1, no NaN r_y",
                              f"{nan} points with NaN r_y (yielded up to R); "
                              f"{int((~good).sum())} unconverged points excluded")

    return [certified.evaluate(flags), error.evaluate(estimate), domain.evaluate(contains)]


def _where(ds, index: tuple[int, ...]) -> str:
    """``n = ..., Bi = ..., delta = ...`` of a grid index."""
    return ", ".join(f"{c} = {float(ds[c].values[j]):.4g}"
                     for c, j in zip(("n", "Bi", "delta"), index, strict=True))


CHECKS = (energy_identity, symmetries, convergence)
