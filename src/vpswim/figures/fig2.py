"""Figure 2: the cylinder drag over (delta, Bi) for n = 1/2, 1, 2.

(a) Force direction delta_f and (b) F/<F> as colour maps, with the edge of the
reorientation window delta = (beta/alpha_n) Bi^(-2/(1+n)) (§2.1.2, (2.10)) dashed;
(c) <F> against Bi with the low-Bi Bingham limit (2.7); (d) |F_x|/sin(delta) and
|F_z|/cos(delta) for n = 1/2 and Bi = 4^-j, j = 2..5, with the power-law axial drag
(2.8) (star) and Tanner's transverse drag F_x ~ 12.1 (triangle).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure, SubFigure

from vpswim.asymptotics import BETA_WINDOW, alpha_n, newtonian_forces, powerlaw_axial_force
from vpswim.figures import style
from vpswim.figures._data import (
    angular_mean,
    figure_options,
    force_angle,
    nearest,
    require,
    table_slice,
)

INPUTS: tuple[str, ...] = ("table",)
#: ``config`` keys (none).
DEFAULTS: dict = {}

#: Indices of the colour maps (a), (b).
N_MAPS = (0.5, 1.0, 2.0)
#: Bi = 4^-j of panel (d).
J_LOW = (2, 3, 4, 5)
#: Tanner's (1993) approximate transverse power-law drag for n = 1/2.
FX_TANNER = 12.1


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 2 from ``data["table"]``; it takes no ``config`` options."""
    require(data, INPUTS, "figure 2")
    figure_options(DEFAULTS, config, "figure 2")
    table = data["table"]
    F = np.hypot(table["Fx"], table["Fz"])
    mean_F = angular_mean(F)
    with style.rc():
        fig = style.new_figure(6.4)
        top, bottom = fig.subfigures(2, 1, height_ratios=[2.0, 1.15])
        _maps(top, table, force_angle(table["Fx"], table["Fz"]), F / mean_F)
        ax_c, ax_d = bottom.subplots(1, 2)
        _mean_force(ax_c, table, mean_F)
        _scaled_components(ax_d, table)
    return fig


def _maps(sub: SubFigure, table: xr.Dataset, delta_f: xr.DataArray, ratio: xr.DataArray) -> None:
    """Panels (a), (b): one column per n, one row per quantity, a colour bar per row."""
    axes = sub.subplots(2, len(N_MAPS), sharex=True, sharey=True, squeeze=False)
    finite = ratio.where(table["delta"] > 0)
    rows = [
        (delta_f, "viridis", Normalize(0.0, np.pi / 2), r"$\delta_f$"),
        (ratio, "magma", Normalize(float(finite.min()), float(finite.max())),
         r"$F/\langle F\rangle$"),
    ]
    delta = table["delta"].values
    keep = delta > 0
    x_edges, y_edges = _log_edges(delta[keep]), _log_edges(table["Bi"].values)
    for row, (field, cmap, norm, label) in enumerate(rows):
        for col, n in enumerate(N_MAPS):
            ax = axes[row, col]
            i = nearest(table["n"].values, n)
            if i is None:
                ax.text(0.5, 0.5, f"no data\nfor {style.n_label(n)}", ha="center",
                        va="center", transform=ax.transAxes)
            else:
                values = field.isel(n=i).transpose("Bi", "delta").values[:, keep]
                ax.pcolormesh(x_edges, y_edges, values, cmap=cmap, norm=norm, rasterized=True)
                _window_line(ax, n, table["Bi"].values)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlim(x_edges[0], x_edges[-1])
            ax.set_ylim(y_edges[0], y_edges[-1])
            if row == 0:
                ax.set_title(style.n_label(n))
            if row == 1:
                ax.set_xlabel(r"$\delta$")
            if col == 0:
                ax.set_ylabel(r"$Bi$")
                style.panel_label(ax, "ab"[row])
        bar = sub.colorbar(ScalarMappable(norm, cmap), ax=axes[row, :], label=label,
                           fraction=0.04, pad=0.02)
        if row == 0:
            ticks, labels = style.angle_ticks(4)
            bar.set_ticks(ticks, labels=labels)


def _window_line(ax: Axes, n: float, Bi: np.ndarray) -> None:
    """Dashed edge of the reorientation window, delta = (beta/alpha_n) Bi^(-2/(1+n))."""
    Bi = np.geomspace(Bi.min(), Bi.max(), 200)
    delta = BETA_WINDOW / alpha_n(n) * Bi ** (-2.0 / (1.0 + n))
    inside = delta <= np.pi / 2
    ax.plot(delta[inside], Bi[inside], color="w", ls="--", lw=1.0)


def _mean_force(ax: Axes, table: xr.Dataset, mean_F: xr.DataArray) -> None:
    """Panel (c): <F> against Bi per n, (2.7) dashed, the Bi of panel (d) as dots."""
    Bi = table["Bi"].values
    for i, n in enumerate(table["n"].values):
        ax.plot(Bi, mean_F.isel(n=i), color=style.n_color(n), label=style.n_label(n))
    low = Bi[Bi <= 0.1]
    if low.size:
        delta = np.linspace(0.0, np.pi / 2, 201)
        Fx, Fz = newtonian_forces(delta[:, None], low[None, :])
        mean_27 = np.trapezoid(np.hypot(Fx, Fz), delta, axis=0) / (np.pi / 2)
        ax.plot(low, mean_27, "k--", label="(2.7)")
    half = table_slice(table, 0.5)
    if half is not None:
        for j, color in zip(J_LOW, _low_bi_colors(), strict=True):
            k = nearest(Bi, 4.0**-j)
            if k is not None:
                ax.plot(Bi[k], mean_F.sel(n=half["n"].item()).isel(Bi=k), "o", color=color,
                        ms=3.5, zorder=3, label=f"$Bi = 4^{{-{j}}}$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$Bi$")
    ax.set_ylabel(r"$\langle F\rangle$")
    ax.legend(loc="upper left", bbox_to_anchor=(0.08, 1.0), ncols=2, columnspacing=0.8,
              handlelength=1.5)
    style.panel_label(ax, "c")


def _scaled_components(ax: Axes, table: xr.Dataset) -> None:
    """Panel (d): |F_x|/sin(delta) (solid), |F_z|/cos(delta) (dashed) for n = 1/2, Bi = 4^-j.

    The curves and the end values (2.8) and Tanner's are labelled in place (no legend box
    over the data); the Bi colours are those of the dots in (c).
    """
    delta = table["delta"].values
    curves = {}
    with np.errstate(divide="ignore", invalid="ignore"):
        for j, color in zip(J_LOW, _low_bi_colors(), strict=True):
            cut = table_slice(table, 0.5, 4.0**-j)
            if cut is None:
                continue
            curves[r"$|F_x|/\sin\delta$"] = delta > 0, np.abs(cut["Fx"].values) / np.sin(delta)
            curves[r"$|F_z|/\cos\delta$"] = (delta < np.pi / 2,
                                             np.abs(cut["Fz"].values) / np.cos(delta))
            for ls, (keep, y) in zip(("-", "--"), curves.values(), strict=True):
                ax.plot(delta[keep], y[keep], color=color, ls=ls)
    for label, (keep, y) in curves.items():  # at the last (smallest) Bi, mid-way in delta
        k = np.flatnonzero(keep)[np.argmin(np.abs(delta[keep] - np.pi / 4))]
        ax.annotate(label, (delta[k], y[k]), xytext=(0, 3), textcoords="offset points",
                    ha="center", va="bottom")
    F_28 = abs(powerlaw_axial_force(0.5))
    ax.plot(0.0, F_28, "k*", ms=8, clip_on=False, zorder=4)
    ax.annotate("(2.8)", (0.0, F_28), xytext=(5, 5), textcoords="offset points", va="bottom")
    ax.plot(np.pi / 2, FX_TANNER, "k^", ms=5, clip_on=False, zorder=4)
    ax.annotate("Tanner", (np.pi / 2, FX_TANNER), xytext=(-6, 0), textcoords="offset points",
                ha="right", va="center")
    ax.set_title(style.n_label(0.5))
    ax.margins(y=0.12)  # room for the in-place labels
    ax.set_xlim(0.0, np.pi / 2)
    ax.set_xticks(*style.angle_ticks(2))
    ax.set_xlabel(r"$\delta$")
    ax.set_ylabel(r"$|F_x|/\sin\delta,\ |F_z|/\cos\delta$")
    style.panel_label(ax, "d")


def _low_bi_colors() -> list:
    """Colours for Bi = 4^-2 ... 4^-5: red at 4^-2 to blue at 4^-5."""
    return style.sequence_colors(len(J_LOW))[::-1]


def _log_edges(values: np.ndarray) -> np.ndarray:
    """Cell edges around positive, ascending ``values``, midway in log."""
    logs = np.log(np.asarray(values, dtype=float))
    if logs.size == 1:
        return np.exp(logs[0] + np.array([-0.5, 0.5]))
    mid = 0.5 * (logs[1:] + logs[:-1])
    return np.exp(np.concatenate([[2 * logs[0] - mid[0]], mid, [2 * logs[-1] - mid[-1]]]))

