"""Figure 7: W_s against a for n = 1, sawtooth (3.13) and smoothed square waves (3.14).

Sawtooth in green, square waves from blue to orange with increasing sharpness.
(a) a <= ``a_small``: the low-amplitude plastic speed (3.11) (lines) and the numerical
speeds at B_s = 1e3 (stars), with the waveforms X/a in an inset; (b) the numerical
speeds at B_s = 5 (dashed) and 50 (solid).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from vpswim.asymptotics.swimmer import low_amplitude_plastic_speed
from vpswim.figures import style
from vpswim.figures._data import figure_options, find_sweeps, nearest, require, waveform_params
from vpswim.waveforms import make_waveform

INPUTS: tuple[str, ...] = ("sweep_sawtooth", "sweep_square_*")
#: ``config`` keys: the largest a of panel (a); B_s of its stars; B_s of panel (b) with their
#: line styles.
DEFAULTS: dict = {"a_small": 0.03, "B_s_small": 1e3, "B_s_large": {5.0: "--", 50.0: "-"}}
N_GAIT = 1.0


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 7 from the sawtooth and square-wave sweeps (selected by attributes)."""
    require(data, INPUTS, "figure 7")
    options = figure_options(DEFAULTS, config, "figure 7")
    gaits = _gaits(data)
    with style.rc():
        fig = style.new_figure(2.5)
        ax_a, ax_b = fig.subplots(1, 2)
        _small_amplitude(ax_a, gaits, options)
        _waveform_inset(ax_a.inset_axes((0.2, 0.56, 0.36, 0.4)), gaits)
        _large_amplitude(ax_b, gaits, options)
    return fig


def _gaits(data: Mapping[str, xr.Dataset]) -> list[tuple[xr.Dataset, str, tuple]]:
    """(sweep, legend label, colour): the sawtooth, then square waves by sharpness."""
    saw = find_sweeps(data, "sawtooth", "figure 7")[0]
    square = sorted(find_sweeps(data, "square", "figure 7"),
                    key=lambda ds: waveform_params(ds)["sharpness"])
    out = [(saw, "sawtooth", style.THEORY_COLOR)]
    for ds, color in zip(square, style.sequence_colors(len(square)), strict=True):
        out.append((ds, rf"$\varsigma = {waveform_params(ds)['sharpness']:g}$", color))
    return out


def _speed(ds: xr.Dataset, B_s: float) -> np.ndarray | None:
    """W_s(a) of a sweep at n = 1 and the nearest tabulated B_s (None if absent)."""
    i, j = nearest(ds["n"].values, N_GAIT), nearest(ds["B_s"].values, B_s)
    return None if i is None or j is None else ds["W_s"].values[i, j]


def _small_amplitude(ax: Axes, gaits, options: Mapping) -> None:
    """Panel (a): (3.11) lines and the numerical stars at B_s = B_s_small, a <= a_small."""
    a_small = options["a_small"]
    for ds, label, color in gaits:
        a = ds["a"].values
        a_line = np.linspace(a_small / 50, a_small, 60)
        params = waveform_params(ds)
        W = [low_amplitude_plastic_speed(make_waveform(ds.attrs["waveform"], x, **params))
             for x in a_line]
        ax.plot(a_line, W, color=color, label=label)
        W_num = _speed(ds, options["B_s_small"])
        if W_num is not None:
            keep = a <= a_small
            ax.plot(a[keep], W_num[keep], "*", color=color, ms=4)
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_xlim(0.0, a_small)
    ax.set_xlabel(r"$a$")
    ax.set_ylabel(r"$W_s$")
    ax.text(0.97, 0.03, rf"stars: $B_s = {options['B_s_small']:g}$", transform=ax.transAxes,
            ha="right", va="bottom")
    style.panel_label(ax, "a")


def _waveform_inset(ax: Axes, gaits) -> None:
    """Inset of (a): X/a over one wavelength for every gait."""
    zeta = np.linspace(0.0, 1.0, 400)
    for ds, _, color in gaits:
        gait = make_waveform(ds.attrs["waveform"], 1.0, **waveform_params(ds))
        ax.plot(zeta, gait.X(zeta), color=color, lw=0.7)
    ax.set_xlim(0.0, 1.0)
    ax.set_xticks([0, 0.5, 1])
    ax.set_yticks([-1, 0, 1])
    ax.set_xlabel(r"$\zeta$", labelpad=0)
    ax.set_ylabel(r"$\mathcal{X}/a$", labelpad=0)
    ax.tick_params(labelsize=5)


def _large_amplitude(ax: Axes, gaits, options: Mapping) -> None:
    """Panel (b): numerical W_s(a) at each B_s of B_s_large, in its line style."""
    a_small = options["a_small"]
    a_max = a_small
    for ds, label, color in gaits:
        a = ds["a"].values
        for B_s, ls in options["B_s_large"].items():
            W = _speed(ds, B_s)
            if W is not None:
                ax.plot(a, W, color=color, ls=ls, label=label if ls == "-" else None)
        a_max = max(a_max, float(a.max()))
    for B_s, ls in options["B_s_large"].items():
        ax.plot([], [], color="k", ls=ls, label=f"$B_s = {B_s:g}$")
    ax.set_xlim(0.0, a_max)
    ax.set_xlabel(r"$a$")
    ax.set_ylabel(r"$W_s$")
    ax.legend(loc="lower right", ncols=2, columnspacing=0.8, handlelength=1.8)
    style.panel_label(ax, "b")
