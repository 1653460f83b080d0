"""Asymptotic theories of the paper: cylinder drag (§2.1, App. A) and swimming (§3)."""

from vpswim.asymptotics.cylinder import (
    A_FZ,
    BETA_WINDOW,
    FX_PLASTIC,
    alpha_n,
    axial_plug_radius_thin_gap,
    newtonian_forces,
    plastic_forces,
    powerlaw_axial_force,
    window_coordinate,
    window_force_angle,
    window_forces,
)

__all__ = [
    "A_FZ",
    "BETA_WINDOW",
    "FX_PLASTIC",
    "alpha_n",
    "axial_plug_radius_thin_gap",
    "newtonian_forces",
    "plastic_forces",
    "powerlaw_axial_force",
    "window_coordinate",
    "window_force_angle",
    "window_forces",
]
