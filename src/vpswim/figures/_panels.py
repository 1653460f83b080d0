"""Panel layouts shared by figures 3–5: one panel per n, one line per B_s."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.figure import Figure, SubFigure

from vpswim.figures import style
from vpswim.figures._data import nearest

#: The indices n of the sinusoidal sweeps (figures 3–5), one panel each.
N_PANELS = (0.5, 1.0, 2.0)


def n_panels(fig: Figure | SubFigure, sharey: bool = True) -> list[Axes]:
    """A row of one panel per n of :data:`N_PANELS`, sharing the a axis."""
    return list(fig.subplots(1, len(N_PANELS), sharex=True, sharey=sharey))


def bs_lines(ax: Axes, sweep: xr.Dataset, var: xr.DataArray, n: float,
             a_range: tuple[float, float] = (0.0, np.inf), **kwargs) -> bool:
    """Plot ``var`` (on (n, B_s, a)) against a at index ``n``, one line per B_s in its colour.

    Returns False (and writes "no data") if ``n`` is not in the sweep.
    """
    i = nearest(sweep["n"].values, n)
    if i is None:
        ax.text(0.5, 0.5, f"no data for {style.n_label(n)}", ha="center", va="center",
                transform=ax.transAxes)
        return False
    a = sweep["a"].values
    keep = (a >= a_range[0]) & (a <= a_range[1])
    for B_s in sweep["B_s"].values[sweep["B_s"].values > 0]:  # B_s = 0 is off the colour map
        y = var.isel(n=i).sel(B_s=B_s).values
        ax.plot(a[keep], y[keep], color=style.bs_color(B_s), **kwargs)
    return True


def label_panels(axes: Sequence[Axes], letters: str = "abc", n_values=N_PANELS) -> None:
    """Panel letters and an ``n = ...`` title on each panel."""
    for ax, letter, n in zip(axes, letters, n_values, strict=False):
        style.panel_label(ax, letter)
        ax.set_title(style.n_label(n))
