"""Figure 5: the efficiency eta (2.21) of the sinusoidal swimmer against a.

The data of figure 4; the burrowing limit eta ~ 1/Q (§3.3, green dashed) in every
panel and the Newtonian efficiency (black dotted, n = 1 panel), computed by the
swimmer solver with the Newtonian law (2.7).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from vpswim.figures import style
from vpswim.figures._sine_panels import sine_panels
from vpswim.forcelaw import NewtonianLaw
from vpswim.swimmer import sweep

INPUTS: tuple[str, ...] = ("sweep_sine",)
#: ``config`` keys (none).
DEFAULTS: dict = {}


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 5 from the sinusoidal sweep; it takes no ``config`` options."""
    with sine_panels(data, config, "figure 5", INPUTS, DEFAULTS,
                     lambda sine: sine["eta"]) as (fig, axes, sine):
        a = sine["a"].values
        for ax in axes:
            ax.plot(a, 1.0 / sine["Q"].values, ls="--", color=style.THEORY_COLOR, lw=1.5,
                    label=r"$1/Q$")
        axes[1].plot(a, newtonian_efficiency(a), "k:", lw=1.5, label="Newtonian")
        axes[0].set_ylim(0.0, 1.0)
        axes[0].set_ylabel(r"$\eta$")
        axes[0].legend(loc="center left")
        axes[1].legend(loc="center left")
    return fig


def newtonian_efficiency(a: np.ndarray) -> np.ndarray:
    """eta (2.21) of the sinusoidal swimmer in a Newtonian fluid, from the law (2.7)."""
    newtonian = sweep("sine", a, [1.0], [1.0], NewtonianLaw(), progress=False)
    return newtonian["eta"].values[0, 0]
