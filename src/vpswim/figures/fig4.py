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
from vpswim.figures._sine_panels import sine_panels

INPUTS: tuple[str, ...] = ("sweep_sine",)
#: ``config`` keys (none).
DEFAULTS: dict = {}


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 4 from the sinusoidal sweep; it takes no ``config`` options."""
    with sine_panels(data, config, "figure 4", INPUTS, DEFAULTS,
                     lambda sweep: sweep["P"] / sweep["B_s"]) as (fig, axes, sweep):
        a = sweep["a"].values
        for ax in axes:
            ax.plot(a, 4.0 * FX_PLASTIC * a, ls=":", color=style.THEORY_COLOR, lw=1.5,
                    label=r"$16(\pi+2\sqrt{2})a$")
            ax.plot(a, 2.0 * np.pi * sweep["Q"].values ** 2, ls="--", color=style.THEORY_COLOR,
                    lw=1.5, label=r"$2\pi Q^2$")
            ax.set_yscale("log")
        axes[0].set_ylabel(r"$\mathcal{P}/B_s$")
        axes[0].legend(loc="lower right")
    return fig
