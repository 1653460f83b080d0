"""Figure 4: the scaled power P/B_s (2.20) of the sinusoidal swimmer against a.

One panel per n, one line per B_s (blue 1e-3 to red 1e3), with the two n-independent
plastic limits (green): low-amplitude plastic swimming P/B_s ~ 4 f_x(pi/2) a =
16 (pi + 2 sqrt 2) a (dotted, §3.2) and plastic sliding P/B_s ~ 2 pi Q^2 (dashed, §3.3).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from vpswim.asymptotics import FX_PLASTIC
from vpswim.figures import style
from vpswim.figures._data import figure_options, find_sweeps, require
from vpswim.figures._panels import N_PANELS, bs_lines, label_panels, n_panels

INPUTS: tuple[str, ...] = ("sweep_sine",)
#: ``config`` keys (none).
DEFAULTS: dict = {}


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 4 from the sinusoidal sweep; it takes no ``config`` options."""
    require(data, INPUTS, "figure 4")
    figure_options(DEFAULTS, config, "figure 4")
    sweep = find_sweeps(data, "sine", "figure 4")[0]
    a = sweep["a"].values
    with style.rc():
        fig = style.new_figure(2.3)
        axes = n_panels(fig)
        for ax, n in zip(axes, N_PANELS, strict=True):
            bs_lines(ax, sweep, sweep["P"] / sweep["B_s"], n)
            ax.plot(a, 4.0 * FX_PLASTIC * a, ls=":", color=style.THEORY_COLOR, lw=1.5,
                    label=r"$16(\pi+2\sqrt{2})a$")
            ax.plot(a, 2.0 * np.pi * sweep["Q"].values ** 2, ls="--", color=style.THEORY_COLOR,
                    lw=1.5, label=r"$2\pi Q^2$")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(r"$a$")
        axes[0].set_ylabel(r"$\mathcal{P}/B_s$")
        axes[0].legend(loc="lower right")
        label_panels(axes)
        style.bs_colorbar(fig, axes)
    return fig
