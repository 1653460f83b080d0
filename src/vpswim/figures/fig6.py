"""Figure 6: yield surfaces around the sinusoidal swimmer (§3, §2.2).

n = 1, lambda/R = 40; columns B_s = 0.1, 1, 100 and rows a = 0.05, 0.1, 0.15. Each
swimmer is solved here (:func:`vpswim.swimmer.swim` with the table's force law,
:class:`vpswim.table.ForceTable`) and each cross-section's outer yield radius mapped
onto it (:func:`vpswim.sheath.yield_surfaces`). Every panel shows one wavelength: the
body (black) and its in-plane yield surfaces (grey; mapped from two wavelengths, so the
segments just outside the window draw its edges) and, for B_s >= ``B_s_out_of_plane``,
the out-of-plane yield surface (Y, Z) drawn above it; the speed W_s is written in each
panel. Where a yield radius exceeds the centreline's radius of curvature the mapping
folds back (:func:`vpswim.sheath.folded`): slender-body theory cannot draw the sheath
there, and the folded stretch is dotted.
"""

from __future__ import annotations

import itertools
import string
from collections.abc import Mapping

import numpy as np
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from vpswim.figures import style
from vpswim.figures._data import figure_options, require
from vpswim.sheath import YieldSurfaces, yield_surfaces
from vpswim.swimmer import swim
from vpswim.table import ForceTable
from vpswim.waveforms import make_waveform

INPUTS: tuple[str, ...] = ("table",)
#: ``config`` keys: the swimmers (columns B_s, rows a), n, lambda/R, and the smallest B_s
#: whose out-of-plane yield surface is drawn.
DEFAULTS: dict = {"B_s": (0.1, 1.0, 100.0), "a": (0.05, 0.1, 0.15), "n": 1.0,
                  "lambda_over_R": 40.0, "B_s_out_of_plane": 1.0}
YIELD_COLOR = "0.55"
#: Tallest figure (inches): the page height of JFM less a caption.
MAX_HEIGHT = 7.5
#: Gap (in wavelengths) between the in-plane and the out-of-plane drawings.
GAP = 0.03
#: Wavelengths mapped (centred on the panel's one) and the segments sampled over them.
SPAN, POINTS = 2.0, 801


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 6 from ``data["table"]``; ``config`` may override :data:`DEFAULTS`."""
    require(data, INPUTS, "figure 6")
    options = figure_options(DEFAULTS, config, "figure 6")
    law = ForceTable(data["table"])
    n = float(options["n"])
    solved = {}
    for a in options["a"]:
        for B_s in options["B_s"]:
            waveform = make_waveform("sine", a)
            W_s = swim(waveform, n, B_s, law).W_s
            solved[a, B_s] = W_s, (None if np.isnan(W_s) else yield_surfaces(
                waveform, n, B_s, W_s, _clipped_r_yield(law), options["lambda_over_R"],
                points=POINTS, span=SPAN))
    found = [(B_s, s) for (_, B_s), (_, s) in solved.items() if s is not None]
    if not found:
        raise ValueError("figure 6: the force balance (2.19) has no root for any swimmer")
    in_plane = np.concatenate([np.r_[_shown(s.plus), _shown(s.minus), s.body[0]]
                               for _, s in found])
    spread = [np.nanmax(np.r_[s.out_of_plane[0], 0.0]) for B_s, s in found
              if B_s >= options["B_s_out_of_plane"]]
    reach = float(max(spread, default=0.0))
    offset = float(np.nanmax(in_plane)) + reach + GAP
    y_range = (float(np.nanmin(in_plane)) - GAP, offset + reach + 3 * GAP)
    panel = (style.TEXT_WIDTH - 1.25) / len(options["B_s"])  # inches per unit Z/lambda
    height = 0.55 + len(options["a"]) * (panel * (y_range[1] - y_range[0]) + 0.05)
    with style.rc():
        fig = style.new_figure(min(height, MAX_HEIGHT), layout="compressed")
        axes = fig.subplots(len(options["a"]), len(options["B_s"]), sharex=True,
                            sharey=True, squeeze=False)
        for (i, a), (j, B_s) in itertools.product(enumerate(options["a"]),
                                                  enumerate(options["B_s"])):
            ax = axes[i, j]
            W_s, surfaces = solved[a, B_s]
            if surfaces is not None:
                _panel(ax, surfaces, offset if B_s >= options["B_s_out_of_plane"] else None)
            ax.text(0.98, 0.03, "no solution" if surfaces is None else rf"$W_s = {W_s:.3f}$",
                    transform=ax.transAxes, ha="right", va="bottom",
                    color=style.HIGHLIGHT_COLOR)
            style.panel_label(ax, string.ascii_lowercase[len(options["B_s"]) * i + j])
            if i == 0:
                ax.set_title(rf"$B_s = {B_s:g}$")
            if j == 0:
                ax.set_ylabel(rf"$a = {a:g}$" + "\n" + r"$X/\lambda$")
            if i == len(options["a"]) - 1:
                ax.set_xlabel(r"$Z/\lambda$")
        axes[0, 0].set_xlim(-0.5, 0.5)
        axes[0, 0].set_ylim(*y_range)
    return fig


def _clipped_r_yield(law: ForceTable):
    """``law.r_yield`` with Bi clipped to the tabulated range (it does not extrapolate).

    Near the crests of the wave, where V is small, Bi = B_s/V^n can exceed the table;
    there the yield radius of the largest tabulated Bi is drawn (a slight overestimate
    of a thin sheath, since r_y - 1 ~ Bi^(-1/(n+1)) (A9)).
    """
    lo, hi = law.bi_range

    def r_yield(delta: np.ndarray, n: float, Bi: np.ndarray) -> np.ndarray:
        return law.r_yield(delta, n, np.clip(Bi, lo, hi))

    return r_yield


def _shown(curve: np.ndarray) -> np.ndarray:
    """X of the points of an (X, Z) curve inside the panel's wavelength, |Z| <= 1/2."""
    return curve[0, np.abs(curve[1]) <= 0.5]


def _panel(ax: Axes, s: YieldSurfaces, offset: float | None) -> None:
    """Body and in-plane yield surfaces (folded stretches dotted); the out-of-plane
    section at X = ``offset`` above."""
    Z = s.body[1]
    for side, fold in ((s.plus, s.plus_folded), (s.minus, s.minus_folded)):
        near = fold | np.roll(fold, 1) | np.roll(fold, -1)  # the dots meet the line
        ax.plot(side[1], np.where(fold, np.nan, side[0]), color=YIELD_COLOR, lw=0.8)
        ax.plot(side[1], np.where(near, side[0], np.nan), color=YIELD_COLOR, lw=0.8, ls=":")
    ax.plot(Z, s.body[0], color="k", lw=1.2)
    if offset is not None:
        Y = s.out_of_plane[0]
        ax.plot(Z, offset + Y, color=YIELD_COLOR, lw=0.8)
        ax.plot(Z, offset - Y, color=YIELD_COLOR, lw=0.8)
        ax.plot(Z, np.full_like(Z, offset), color="k", lw=1.2)
    ax.set_aspect("equal")
