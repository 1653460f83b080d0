"""Figure 3: swimming speed W_s (2.19) of the sinusoidal swimmer against amplitude a.

(a)–(c) n = 1/2, 1, 2, one line per B_s (blue 1e-3 to red 1e3), a <= ``a_max``;
(d) all the data on logarithmic axes, coloured by n, with Hancock's Newtonian speed
(3.2) (dashed) and the low-amplitude plastic speed (3.11) (stars); its inset shows
1 - W_s against the burrowing deficit E(a, n, B_s) (3.17) for a > ``a_burrow``, with
the prediction 1 - W_s = E.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from vpswim.asymptotics.swimmer import (
    burrowing_deficit,
    hancock_speed,
    low_amplitude_plastic_speed,
)
from vpswim.figures import style
from vpswim.figures._data import figure_options, find_sweeps, require
from vpswim.figures._panels import N_PANELS, bs_lines, label_panels
from vpswim.waveforms import make_waveform

INPUTS: tuple[str, ...] = ("sweep_sine",)
#: ``config`` keys: the largest a of panels (a)–(c); the smallest a of the inset (§3.3, (3.18));
#: the amplitudes of the (3.11) stars.
DEFAULTS: dict = {"a_max": 0.3, "a_burrow": 0.12, "a_stars": (1e-3, 2e-3, 5e-3, 1e-2, 2e-2)}


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 3 from the sinusoidal sweep; ``config`` may override :data:`DEFAULTS`."""
    require(data, INPUTS, "figure 3")
    options = figure_options(DEFAULTS, config, "figure 3")
    sweep = find_sweeps(data, "sine", "figure 3")[0]
    with style.rc():
        fig = style.new_figure(4.4)
        grid = fig.subplots(2, 2)
        linear = [grid[0, 0], grid[0, 1], grid[1, 0]]
        for ax, n in zip(linear, N_PANELS, strict=True):
            bs_lines(ax, sweep, sweep["W_s"], n, a_range=(0.0, options["a_max"]))
            ax.set_xlim(0.0, options["a_max"])
            ax.set_ylim(0.0, 1.0)
            ax.set_xlabel(r"$a$")
            ax.set_ylabel(r"$W_s$")
        label_panels(linear)
        style.bs_colorbar(fig, linear, shrink=0.5)
        _log_panel(grid[1, 1], sweep, options)
    return fig


def _log_panel(ax: Axes, sweep: xr.Dataset, options: Mapping) -> None:
    """Panel (d): log-log W_s by n, (3.2) dashed, (3.11) stars, and the burrowing inset."""
    a = sweep["a"].values
    for i, n in enumerate(sweep["n"].values):
        for B_s in sweep["B_s"].values:
            W = sweep["W_s"].isel(n=i).sel(B_s=B_s).values
            ax.plot(a[W > 0], W[W > 0], color=style.n_color(n), lw=0.7)
        ax.plot([], [], color=style.n_color(n), label=style.n_label(n))
    a_fine = np.geomspace(a.min(), a.max(), 200)
    ax.plot(a_fine, [hancock_speed(x) for x in a_fine], "k--", lw=1.2, label="(3.2)")
    stars = np.asarray(options["a_stars"], float)
    W_star = np.array([low_amplitude_plastic_speed(make_waveform("sine", x)) for x in stars])
    ax.plot(stars, W_star, "k*", ms=6, label="(3.11)", zorder=4)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(top=1.5)
    ax.set_xlabel(r"$a$")
    ax.set_ylabel(r"$W_s$")
    ax.legend(loc="upper left", bbox_to_anchor=(0.08, 1.0))
    style.panel_label(ax, "d")
    _burrowing_inset(ax.inset_axes((0.64, 0.15, 0.33, 0.36)), sweep, options["a_burrow"])


def _burrowing_inset(ax: Axes, sweep: xr.Dataset, a_burrow: float) -> None:
    """Inset of (d): 1 - W_s against E(a, n, B_s) (3.17) for a > a_burrow, and 1 - W_s = E."""
    a = sweep["a"].values
    big = a > a_burrow
    deficits = []
    for i, n in enumerate(sweep["n"].values):
        for B_s in sweep["B_s"].values[sweep["B_s"].values > 0]:
            E = np.array([burrowing_deficit(make_waveform("sine", x), n, B_s) for x in a[big]])
            gap = 1.0 - sweep["W_s"].isel(n=i).sel(B_s=B_s).values[big]
            ax.plot(E, gap, ".", color=style.n_color(n), ms=1.5)
            deficits += list(E[E > 0])
    if deficits:
        line = np.geomspace(min(deficits), max(deficits), 2)
        ax.plot(line, line, "k-", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\mathcal{E}$", labelpad=0)
    ax.set_ylabel(r"$1 - W_s$", labelpad=0)
    ax.tick_params(labelsize=5)
