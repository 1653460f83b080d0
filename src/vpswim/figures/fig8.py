"""Figure 8: force direction delta_f against s = alpha_n Bi^(2/(n+1)) delta (App. A.2).

For n = 1/2, 1, 2 and Bi = 2^(j+n), j = 3..10 (the nearest tabulated Bi; absent ones
are skipped), lighter to darker with j; the window prediction delta_f ~ atan(s/2)
(thick green dashed) and the window edge s = beta = 5 (dotted).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from vpswim.asymptotics import BETA_WINDOW, window_coordinate
from vpswim.figures import style
from vpswim.figures._data import figure_options, force_angle, require, table_slice

INPUTS: tuple[str, ...] = ("table",)
#: ``config`` keys (none).
DEFAULTS: dict = {}

#: The exponents j of Bi = 2^(j+n) (figures 8, 9e-f).
J_LARGE = tuple(range(3, 11))
N_CURVES = (0.5, 1.0, 2.0)


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 8 from ``data["table"]``; it takes no ``config`` options."""
    require(data, INPUTS, "figure 8")
    figure_options(DEFAULTS, config, "figure 8")
    table = data["table"]
    with style.rc():
        fig = style.new_figure(2.6, width=0.62 * style.TEXT_WIDTH)
        ax = fig.subplots()
        s_all = []
        for n in N_CURVES:
            s_all += window_curves(ax, table, n, lambda cut, n: force_angle(cut["Fx"], cut["Fz"]))
        s = np.geomspace(min(s_all, default=1e-2), max(s_all, default=1e3), 200)
        ax.plot(s, np.arctan(0.5 * s), ls="--", color=style.THEORY_COLOR, lw=2.2,
                label=r"$\tan^{-1}(s/2)$", zorder=3)
        ax.axvline(BETA_WINDOW, color="k", ls=":", lw=1.0)
        ax.set_xscale("log")
        ax.set_ylim(0.0, np.pi / 2)
        ax.set_yticks(*style.angle_ticks(4))
        ax.set_xlabel(r"$s = \alpha_n Bi^{2/(n+1)}\delta$")
        ax.set_ylabel(r"$\delta_f$")
        ax.legend(loc="lower right")
    return fig


def window_curves(ax: Axes, table: xr.Dataset, n: float, quantity, *, x: str = "s",
                  label: bool = True, **kwargs) -> list[float]:
    """Plot ``quantity(cut, n)`` for each Bi = 2^(j+n) of :data:`J_LARGE` at index ``n``.

    ``x`` is ``"s"`` (alpha_n Bi^(2/(n+1)) delta, figure 8) or ``"root"`` (sqrt(2 delta/pi),
    figure 9). Lines take the colour of n, lighter for smaller Bi; with ``label``, an empty
    line carries the legend entry of n (if any Bi was found). Returns the abscissae > 0.
    """
    plotted: list[float] = []
    for k, j in enumerate(J_LARGE):
        cut = table_slice(table, n, 2.0 ** (j + n))
        if cut is None:
            continue
        delta = cut["delta"].values
        if x == "s":
            xs = window_coordinate(delta, n, float(cut["Bi"]))
        else:
            xs = np.sqrt(2.0 * delta / np.pi)
        keep = xs > 0 if x == "s" else np.ones(delta.shape, bool)
        ax.plot(xs[keep], np.asarray(quantity(cut, n))[keep],
                color=style.shade(style.n_color(n), (k + 1) / len(J_LARGE)), **kwargs)
        plotted += list(xs[xs > 0])
    if label and plotted:
        ax.plot([], [], color=style.n_color(n), label=style.n_label(n), **kwargs)
    return plotted
