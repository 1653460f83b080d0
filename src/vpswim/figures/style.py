"""The shared look of figures 2–9: page width, fonts and fixed colours.

Every figure is built with :func:`new_figure` inside :func:`rc`, so the fonts and
line widths are the same throughout; the same B_s always gets the same colour
(:func:`bs_color`, one logarithmic colour map from blue to red) and the same n the
same colour and line style (:data:`N_COLORS`, :data:`N_LINESTYLES`).
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Sequence

import matplotlib as mpl
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import Colormap, LinearSegmentedColormap, LogNorm, to_rgb
from matplotlib.figure import Figure

#: JFM text width (13.5 cm), the width of every figure, in inches.
TEXT_WIDTH = 13.5 / 2.54

#: Colour map and norm for the swimmer Bingham number B_s (blue = 1e-3 to red = 1e3), with a
#: dark middle so that every B_s stays visible on white.
BS_CMAP: Colormap = LinearSegmentedColormap.from_list(
    "B_s", ["#1b2a80", "#3b7dd8", "#8e5ba8", "#e0603a", "#8b0a1a"])
BS_NORM = LogNorm(vmin=1e-3, vmax=1e3)

#: Colours for the power-law index n, in every figure (figure 8: n = 1/2 blue, 1 black, 2 red).
N_COLORS: dict[float, str] = {0.5: "#1f5fa8", 1.0: "#202020", 2.0: "#c0392b"}
#: Line styles for n (figure 9: n = 1/2 dashed, 1 solid, 2 dotted).
N_LINESTYLES: dict[float, str] = {0.5: "--", 1.0: "-", 2.0: ":"}
#: Colour of asymptotic predictions drawn over data coloured by n or B_s (figures 4, 5, 8, 9)
#: and of the sawtooth gait (figure 7).
THEORY_COLOR = "#2ca02c"
#: Colour of annotations: the speed in figure 6, the angles of figure 9(a–d) marked in 9(f).
HIGHLIGHT_COLOR = "#d35400"

#: Sequential map for ordered families that are not B_s (Bi in figure 2d, sharpness in figure 7).
SEQUENCE_CMAP: Colormap = mpl.colormaps["plasma"]

_RC = {
    "font.size": 7.0,
    "axes.labelsize": 7.0,
    "axes.titlesize": 7.0,
    "xtick.labelsize": 6.0,
    "ytick.labelsize": 6.0,
    "legend.fontsize": 6.0,
    "legend.frameon": False,
    "lines.linewidth": 1.0,
    "lines.markersize": 4.0,
    "axes.linewidth": 0.6,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "xtick.minor.width": 0.4,
    "ytick.minor.width": 0.4,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "mathtext.fontset": "cm",
    "font.family": "serif",
    "savefig.dpi": 200,
    "pdf.fonttype": 42,
}


@contextlib.contextmanager
def rc() -> Iterator[None]:
    """Context in which figure artists take the shared fonts and line widths."""
    with mpl.rc_context(_RC):
        yield


def new_figure(height: float, width: float = TEXT_WIDTH, layout: str = "constrained") -> Figure:
    """A figure of the given size (inches), outside pyplot.

    ``layout="compressed"`` closes the gaps around equal-aspect panels (figures 6, 9).
    """
    return Figure(figsize=(width, height), layout=layout)


def bs_color(B_s: float) -> tuple[float, float, float, float]:
    """The colour of swimmer Bingham number ``B_s`` on :data:`BS_CMAP`."""
    return BS_CMAP(BS_NORM(B_s))


def n_color(n: float) -> str:
    """The fixed colour of index ``n`` (grey for an n not in :data:`N_COLORS`)."""
    return _lookup(N_COLORS, n, "0.4")


def n_linestyle(n: float) -> str:
    """The fixed line style of index ``n`` (dash-dot for others)."""
    return _lookup(N_LINESTYLES, n, "-.")


def n_label(n: float) -> str:
    """``$n = 1/2$``-style legend label."""
    return r"$n = \frac{1}{2}$" if np.isclose(n, 0.5) else f"$n = {n:g}$"


def sequence_colors(count: int) -> list[tuple[float, float, float, float]]:
    """``count`` colours from blue to orange on :data:`SEQUENCE_CMAP` (no yellow)."""
    return [SEQUENCE_CMAP(x) for x in np.linspace(0.0, 0.8, max(count, 1))][:count]


def shade(color: str, fraction: float) -> tuple[float, float, float]:
    """``color`` mixed with white: ``fraction`` = 1 is the colour, 0 is a light tint."""
    rgb = np.asarray(to_rgb(color))
    return tuple(1.0 - (0.35 + 0.65 * fraction) * (1.0 - rgb))


def angle_ticks(parts: int = 4) -> tuple[np.ndarray, list[str]]:
    """Ticks k pi/(2 parts), k = 0..parts, over [0, pi/2] with labels such as 3pi/8."""
    labels = ["0"]
    for k in range(1, parts + 1):
        g = np.gcd(k, 2 * parts)
        num, den = k // g, 2 * parts // g
        labels.append(rf"${'' if num == 1 else num}\pi/{den}$")
    return np.linspace(0.0, np.pi / 2, parts + 1), labels


def panel_label(ax: Axes, label: str) -> None:
    """Write ``(a)``-style ``label`` in the top-left corner of ``ax``."""
    ax.text(0.03, 0.97, f"({label})", transform=ax.transAxes, ha="left", va="top",
            fontsize=7.0, fontweight="bold", zorder=10,
            bbox={"boxstyle": "square,pad=0.15", "fc": "w", "ec": "none", "alpha": 0.8})


def bs_colorbar(fig: Figure, axes: Axes | Sequence[Axes], shrink: float = 1.0) -> None:
    """Colour bar of :data:`BS_CMAP` labelled B_s, attached to ``axes``."""
    sm = mpl.cm.ScalarMappable(norm=BS_NORM, cmap=BS_CMAP)
    fig.colorbar(sm, ax=axes, label=r"$B_s$", fraction=0.05, pad=0.02, shrink=shrink)


def _lookup(table: dict[float, str], n: float, default: str) -> str:
    for key, value in table.items():
        if np.isclose(n, key):
            return value
    return default
