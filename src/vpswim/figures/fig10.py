"""Figure 10 (beyond the paper): the most efficient symmetric gait (vpswim.optimise).

(a)-(c) eta_opt against B_s, one panel per n, with the paper's gaits (sinusoid (2.4),
sawtooth (3.13), smoothed square (3.14)) at their own best amplitude beside it, and the
burrowing bound beta/sqrt(beta^2 + 4) of (3.18) (:func:`vpswim.optimise.burrowing_bound`);
(d)-(f) the optimal gaits X(zeta)/a over one wavelength, coloured by B_s. The optimum obeys
the curvature constraint recorded in each file; the paper's gaits do not.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from vpswim.figures import style
from vpswim.figures._data import figure_options, require, with_prefix
from vpswim.figures._panels import N_PANELS, label_panels, n_panels
from vpswim.optimise import burrowing_bound

INPUTS: tuple[str, ...] = ("optimise_*",)
#: ``config`` keys: ``shapes_B_s``, the B_s whose gaits panel (b) draws ([] = all).
DEFAULTS: dict = {"shapes_B_s": []}
#: Line styles of the paper's gaits in panel (a).
PAPER_STYLES = {"sine": (":", "v"), "sawtooth": ("--", "^"), "square": ("-.", "s")}


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 10 from the ``optimise_*`` results (see :data:`DEFAULTS`)."""
    require(data, INPUTS, "figure 10")
    shapes_B_s = [float(b) for b in figure_options(DEFAULTS, config, "figure 10")["shapes_B_s"]]
    results = with_prefix(data, "optimise_")
    with style.rc():
        fig = style.new_figure(4.4)
        top, bottom = fig.subfigures(2, 1)
        eff, shapes = n_panels(top), n_panels(bottom)
        for ax_e, ax_s, n in zip(eff, shapes, N_PANELS, strict=True):
            rows = sorted((r for r in results if np.isclose(float(r.attrs["n"]), n)),
                          key=lambda r: float(r.attrs["B_s"]))
            if not rows:
                for ax in (ax_e, ax_s):
                    ax.text(0.5, 0.5, f"no data for {style.n_label(n)}", ha="center",
                            va="center", transform=ax.transAxes)
                continue
            _efficiency(ax_e, rows)
            _shapes(ax_s, rows, shapes_B_s)
        eff[0].set_ylabel(r"$\eta$")
        drawn = [ax for ax in eff if ax.get_lines()]
        if drawn:
            drawn[0].legend(loc="lower right", fontsize=5.5)
        shapes[0].set_ylabel(r"$\mathcal{X}/a$")
        label_panels(eff, "abc")
        label_panels(shapes, "def")
        style.bs_colorbar(bottom, shapes)
    return fig


def _efficiency(ax, rows: list[xr.Dataset]) -> None:
    """eta_opt and the paper's gaits against B_s (B_s > 0 only: the axis is logarithmic)."""
    rows = [r for r in rows if float(r.attrs["B_s"]) > 0]
    if not rows:
        return
    B_s = np.array([float(r.attrs["B_s"]) for r in rows])
    ax.plot(B_s, [float(r["eta"]) for r in rows], "k-o", ms=3, lw=1.5, label="optimum")
    for k, gait in enumerate(rows[0]["gait"].values):
        ls, marker = PAPER_STYLES.get(str(gait), ("-", "o"))
        ax.plot(B_s, [float(r["paper_eta"][k]) for r in rows], color=style.sequence_colors(3)[k],
                ls=ls, marker=marker, ms=2.5, mfc="none", lw=1.0, label=str(gait))
    ax.axhline(burrowing_bound()["eta"], color=style.THEORY_COLOR, lw=0.8, ls="--",
               label="(3.18) bound")
    ax.set_xscale("log")
    ax.set_xlabel(r"$B_s$")
    ax.set_ylim(0.0, 1.0)


def _shapes(ax, rows: list[xr.Dataset], shapes_B_s: list[float]) -> None:
    """The optimal gaits X/a over one wavelength, coloured by B_s."""
    for r in rows:
        B_s = float(r.attrs["B_s"])
        if shapes_B_s and not np.any(np.isclose(B_s, shapes_B_s)):
            continue
        color = style.bs_color(B_s) if B_s > 0 else "k"
        ax.plot(r["zeta"].values, r["X"].values / float(r["a"]), color=color, lw=1.0)
    ax.set_xlabel(r"$\zeta$")
    ax.set_xlim(-0.5, 0.5)
