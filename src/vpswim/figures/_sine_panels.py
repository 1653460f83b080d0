"""The frame figures 4 and 5 share: the sinusoidal sweep, one log-a panel per n, B_s lines."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager

import xarray as xr
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from vpswim.figures import style
from vpswim.figures._data import figure_options, find_sweeps, require
from vpswim.figures._panels import N_PANELS, bs_lines, label_panels, n_panels


@contextmanager
def sine_panels(data: Mapping[str, xr.Dataset], config: Mapping | None, name: str,
                inputs: tuple[str, ...], defaults: Mapping,
                var: Callable[[xr.Dataset], xr.DataArray],
                ) -> Iterator[tuple[Figure, list[Axes], xr.Dataset]]:
    """Yield (figure, panels, sweep): ``var(sweep)`` against a, one line per B_s, per n.

    ``data`` must hold the figure's ``inputs`` and ``config`` only keys of its
    ``defaults``; ``name`` ("figure 4") heads the errors. Inside the context the caller
    adds its theory lines and labels (in the shared style); on leaving it the panels are
    lettered and the B_s colour bar attached.
    """
    require(data, inputs, name)
    figure_options(defaults, config, name)
    sweep = find_sweeps(data, "sine", name)[0]
    with style.rc():
        fig = style.new_figure(2.3)
        axes = n_panels(fig)
        for ax, n in zip(axes, N_PANELS, strict=True):
            bs_lines(ax, sweep, var(sweep), n)
            ax.set_xscale("log")
            ax.set_xlabel(r"$a$")
        yield fig, axes, sweep
        label_panels(axes)
        style.bs_colorbar(fig, axes)
