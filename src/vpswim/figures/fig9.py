"""Figure 9: nearly plastic flow around a cylinder, and the plastic drag (App. A.3).

(a)–(d) For each ``fields_*`` dataset, in order of decreasing delta: the deformation
rate gamma-dot as a density over the (x, y) plane, streamlines of (u, v) in the upper
half-plane (blue), contours of w in the lower half (green), the outer yield surface
(grey) and the direction of motion drawn in the cylinder.
(e) (|F_x|, |F_z|)/Bi and (f) delta_f against sqrt(2 delta/pi) for n = 1/2 (dashed),
1 (solid), 2 (dotted) and Bi = 2^(j+n), j = 3..10, with f_x (extrapolated in Bi from the
table, (3.6)), f_z = A (pi/2 - delta) (3.7) and stars at the exact axial drag 2 pi
(App. A.2) and transverse drag 4 (pi + 2 sqrt 2) (Randolph & Houlsby); the angles of
(a)–(d) are marked in (f).
"""

from __future__ import annotations

import string
from collections.abc import Mapping, Sequence

import matplotlib as mpl
import numpy as np
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure, SubFigure
from matplotlib.patches import Circle
from scipy.interpolate import RegularGridInterpolator
from scipy.ndimage import gaussian_filter1d

from vpswim.asymptotics import A_FZ, BETA_WINDOW, FX_PLASTIC, alpha_n
from vpswim.cylinder.yield_surface import outer_yield_radius
from vpswim.figures import style
from vpswim.figures._data import figure_options, force_angle, require, table_slice, with_prefix
from vpswim.figures.fig8 import J_LARGE, N_CURVES, window_curves

INPUTS: tuple[str, ...] = ("table", "fields_*")
#: ``config`` keys: the half-width of the field panels in cylinder radii (None: just
#: containing the largest outer yield surface).
DEFAULTS: dict = {"extent": None}

#: Decades of gamma-dot shown below the largest value (smaller rates are drawn white).
GAMMADOT_DECADES = 3.0
#: Contour levels of the axial speed w.
W_LEVELS = np.linspace(0.1, 0.9, 9)
#: Width (standard deviation, in azimuthal cells of the solution) of the smoothing of the
#: outer yield radius, see ``_yield_radius``.
YIELD_SMOOTHING = 2.0
#: Streamlines of (u, v) and the direction of motion (blue); contours of w (green).
STREAMLINE_COLOR = "#1f5fa8"
W_CONTOUR_COLOR = "#2e8b3a"


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Build figure 9 from ``data["table"]`` and the ``fields_*`` data (see :data:`DEFAULTS`)."""
    require(data, INPUTS, "figure 9")
    extent = figure_options(DEFAULTS, config, "figure 9")["extent"]
    fields = sorted(with_prefix(data, "fields_"), key=lambda f: -float(f.attrs["delta"]))
    extent = _extent(fields) if extent is None else float(extent)
    with style.rc():
        fig = style.new_figure(4.3)
        top, bottom = fig.subfigures(2, 1, height_ratios=[1.0, 1.45])
        _field_panels(top, fields, extent)
        ax_e, ax_f = bottom.subplots(1, 2, sharex=True)
        _forces(ax_e, data["table"])
        _angles(ax_f, data["table"], fields)
    return fig


def _field_panels(sub: SubFigure, fields: Sequence[xr.Dataset], extent: float) -> None:
    axes = np.atleast_1d(sub.subplots(1, len(fields), sharex=True, sharey=True))
    vmax = max(float(np.nanmax(f["gammadot"])) for f in fields)
    norm = LogNorm(vmax * 10.0**-GAMMADOT_DECADES, vmax)
    for k, (ax, field) in enumerate(zip(axes, fields, strict=True)):
        mesh = _field_panel(ax, field, norm, extent)
        ax.set_title(rf"$2\delta/\pi = {2 * float(field.attrs['delta']) / np.pi:.3g}$")
        style.panel_label(ax, string.ascii_lowercase[k])
        ax.set_xlabel(r"$x$")
    axes[0].set_ylabel(r"$y$")
    bar = sub.colorbar(mesh, ax=list(axes), label=r"$\dot\gamma$", fraction=0.03, pad=0.02,
                       extend="min")
    bar.ax.tick_params(labelsize=5.5)


def _field_panel(ax: Axes, field: xr.Dataset, norm: LogNorm, extent: float):
    """One cylinder: gamma-dot density, streamlines above, w contours below, yield surface."""
    r, theta = field["r"].values, field["theta"].values
    R, T = np.meshgrid(r, theta, indexing="ij")
    X, Y = R * np.cos(T), R * np.sin(T)
    gammadot = field["gammadot"].transpose("r", "theta").values
    cmap = mpl.colormaps["Greys"].with_extremes(under="w", bad="w")
    rate = np.ma.masked_where(~(gammadot > 0), gammadot)  # rigid plugs: white
    for sign in (1.0, -1.0):
        mesh = ax.pcolormesh(X, sign * Y, rate, norm=norm, cmap=cmap, shading="gouraud",
                             rasterized=True)
    xs, ys, ux, uy = _cartesian_velocity(field, extent)
    ax.streamplot(xs, ys, ux, uy, color=STREAMLINE_COLOR, linewidth=0.5, density=0.6, arrowsize=0.5,
                  broken_streamlines=False)
    ax.contour(X, -Y, field["w"].transpose("r", "theta").values, levels=W_LEVELS,
               colors=W_CONTOUR_COLOR, linewidths=0.5)
    theta_y, ry = _yield_radius(field)
    for sign in (1.0, -1.0):
        ax.plot(ry * np.cos(theta_y), sign * ry * np.sin(theta_y), color="0.45", lw=0.8)
    ax.add_patch(Circle((0, 0), 1.0, fc="0.85", ec="k", lw=0.6, zorder=3))
    delta = float(field.attrs["delta"])
    ax.annotate("", xy=(0.75 * np.sin(delta), 0.75 * np.cos(delta)), xytext=(0, 0),
                arrowprops={"arrowstyle": "-|>", "color": STREAMLINE_COLOR, "lw": 1.0}, zorder=4)
    ax.set_aspect("equal")
    ax.set_xlim(-extent, extent)
    ax.set_ylim(-extent, extent)
    return mesh


def _cartesian_velocity(field: xr.Dataset, extent: float, size: int = 60):
    """(u, v) resolved on x, y in the upper half-plane; masked in the cylinder and the far plug."""
    r, theta = field["r"].values, field["theta"].values
    xs = np.linspace(-extent, extent, size)
    ys = np.linspace(0.0, extent, size // 2)
    Xc, Yc = np.meshgrid(xs, ys)
    Rc, Tc = np.hypot(Xc, Yc), np.arctan2(Yc, Xc)
    points = np.stack([np.clip(Rc, r[0], r[-1]), np.clip(Tc, theta[0], theta[-1])], axis=-1)
    ur, ut = (RegularGridInterpolator((r, theta), field[k].transpose("r", "theta").values)(points)
              for k in ("u", "v"))
    ux = np.where(Rc > r[-1], 0.0, ur * np.cos(Tc) - ut * np.sin(Tc))
    uy = np.where(Rc > r[-1], 0.0, ur * np.sin(Tc) + ut * np.cos(Tc))
    hidden = (Rc < 1.0) | (Rc > np.interp(Tc, *_yield_radius(field)))  # far plug at rest
    return xs, ys, np.ma.array(ux, mask=hidden), np.ma.array(uy, mask=hidden)


def _yield_radius(field: xr.Dataset) -> tuple[np.ndarray, np.ndarray]:
    """(theta, r_y): the outer yield radius on every azimuth of the solution, smoothed.

    r_y is located on each ray of the solution's own grid, between its last yielded node
    and the first plug node (:func:`vpswim.cylinder.yield_surface.outer_yield_radius`),
    so its error is up to a radial cell, which is wide out there; a Gaussian of
    :data:`YIELD_SMOOTHING` azimuthal cells, reflected at theta = 0 and pi (the flow's
    mirror symmetry y -> -y), removes that grid-scale noise. Where the yielded zone
    reaches the domain's edge (NaN) the unsmoothed values are drawn.
    """
    gammadot = field["gammadot"].transpose("r", "theta").values
    theta = np.asarray(field["theta"].values, float)
    r_y = outer_yield_radius(field["r"].values, gammadot, float(field.attrs.get("n", 1.0)))
    if np.all(np.isfinite(r_y)):
        r_y = gaussian_filter1d(r_y, YIELD_SMOOTHING, mode="reflect")
    return theta, r_y


def _extent(fields: Sequence[xr.Dataset]) -> float:
    """Half-width containing every outer yield surface (or every field grid)."""
    reach = [float(np.nanmax(f["r_yield"])) if "r_yield" in f else float(f["r"].max())
             for f in fields]
    return 1.1 * max(min(x, float(f["r"].max())) for x, f in zip(reach, fields, strict=True))


def _forces(ax: Axes, table: xr.Dataset) -> None:
    """Panel (e): |F_x|/Bi and |F_z|/Bi, with f_x, f_z (3.7) and the exact end values."""
    for n in N_CURVES:
        ls = style.n_linestyle(n)
        for part in ("Fx", "Fz"):
            window_curves(ax, table, n, lambda cut, n, part=part: np.abs(cut[part]) / cut["Bi"],
                          x="root", label=False, ls=ls)
    delta, f_x = plastic_fx(table)
    ax.plot(np.sqrt(2.0 * delta / np.pi), f_x, color=style.THEORY_COLOR, ls="--", lw=2.0,
            label=r"$f_x$" if f_x.size else None, zorder=3)
    delta = np.linspace(0.0, np.pi / 2, 101)
    ax.plot(np.sqrt(2.0 * delta / np.pi), A_FZ * (np.pi / 2 - delta), color=style.THEORY_COLOR,
            ls="--", lw=2.0, label=r"$f_z = A(\pi/2-\delta)$", zorder=3)
    ax.plot([0.0, 1.0], [2.0 * np.pi, FX_PLASTIC], "k*", ms=8, clip_on=False, zorder=5)
    ax.set_xlim(0.0, 1.0)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel(r"$\sqrt{2\delta/\pi}$")
    ax.set_ylabel(r"$|F_x|/Bi,\ |F_z|/Bi$")
    ax.legend(loc="upper left", bbox_to_anchor=(0.08, 1.0), handlelength=2.2)
    style.panel_label(ax, "e")


def _angles(ax: Axes, table: xr.Dataset, fields: Sequence[xr.Dataset]) -> None:
    """Panel (f): delta_f, with atan(f_x/f_z) and the angles of panels (a)–(d)."""
    for n in N_CURVES:
        window_curves(ax, table, n, lambda cut, n: force_angle(cut["Fx"], cut["Fz"]), x="root",
                      ls=style.n_linestyle(n))
    delta, f_x = plastic_fx(table)
    ax.plot(np.sqrt(2.0 * delta / np.pi), force_angle(f_x, A_FZ * (np.pi / 2 - delta)),
            color=style.THEORY_COLOR, ls="--", lw=2.0, zorder=3)
    for field in fields:
        d = float(field.attrs["delta"])
        ax.plot(np.sqrt(2.0 * d / np.pi), force_angle(field.attrs["Fx"], field.attrs["Fz"]),
                "o", color=style.HIGHLIGHT_COLOR, ms=4, zorder=5)
    ax.set_ylim(0.0, np.pi / 2)
    ax.set_yticks(*style.angle_ticks(2))
    ax.set_xlabel(r"$\sqrt{2\delta/\pi}$")
    ax.set_ylabel(r"$\delta_f$")
    ax.legend(loc="lower right", handlelength=2.2)
    style.panel_label(ax, "f")


def plastic_fx(table: xr.Dataset, n: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """f_x(delta) of (3.6): |F_x|/Bi extrapolated to Bi -> infinity.

    Uses the two largest Bi = 2^(j+n) of :data:`J_LARGE` in the table and a correction
    proportional to the viscoplastic boundary-layer thickness Bi^(-1/(n+1)) (A9), at the
    angles outside the reorientation window of both,
    delta > (beta/alpha_n) Bi^(-2/(n+1)) (3.18), where (3.6) holds.
    Returns empty arrays when fewer than two such Bi are tabulated.
    """
    cuts = [c for j in J_LARGE[::-1] if (c := table_slice(table, n, 2.0 ** (j + n))) is not None]
    if len(cuts) < 2:
        return np.array([]), np.array([])
    (hi, lo), p = cuts[:2], 1.0 / (n + 1.0)
    w_hi, w_lo = float(hi["Bi"]) ** -p, float(lo["Bi"]) ** -p
    f_hi, f_lo = (np.abs(c["Fx"].values) / float(c["Bi"]) for c in (hi, lo))
    f_x = (f_hi * w_lo - f_lo * w_hi) / (w_lo - w_hi)
    delta = hi["delta"].values
    outside = delta > BETA_WINDOW / alpha_n(n) * float(lo["Bi"]) ** (-2.0 / (n + 1.0))
    return delta[outside], f_x[outside]
