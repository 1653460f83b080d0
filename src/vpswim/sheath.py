"""Yield surfaces of the cross-sectional flows mapped onto the swimmer (§2.2, figure 6).

Each segment at phase zeta moves at angle delta(zeta) (2.18) with local Bingham
number Bi = B_s / V^n (2.12); its cross-sectional flow (App. A.1) has an outer
yield radius r_y(theta), in units of the cylinder radius R, with theta = 0 the
local +x direction: the in-plane normal towards which the segment moves
sideways. In the (X, Z) plane of the wave the geometric normal of the
centreline is x_hat = (cos Phi, -sin Phi) and the segment's sideways velocity
is V sin delta x_hat (2.16), so theta = 0 points along +x_hat when delta >= 0.
For delta < 0 the reflection x -> -x of the cylinder problem (see
:func:`vpswim.forcelaw.extend`) gives r_y(theta; delta) = r_y(pi - theta; -delta):
theta = 0 of the tabulated (0 <= delta <= pi/2) solution then points along
-x_hat. The reflection z -> -z (delta -> pi - delta) leaves r_y unchanged.

Laid off along the normal, a yield radius larger than the centreline's radius of
curvature on the concave side of a bend folds the mapped surface back on itself: the
yielded regions of neighbouring cross-sections overlap and slender-body theory no longer
describes the flow there (§3, the paper's figure 6g). :func:`folded` finds those stretches.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vpswim._checks import ParameterError, require_range
from vpswim.kinematics import (
    arclength,
    axial_and_normal_speed,
    local_bingham,
    slope_angle,
)
from vpswim.waveforms import Waveform

#: ``r_yield(delta, n, Bi)``: delta, Bi of shape (N,) with 0 <= delta <= pi/2 -> array (N, n_theta)
#: of outer yield radii on theta = linspace(0, pi, n_theta) (n_theta odd), in units of R.
YieldRadius = Callable[[np.ndarray, float, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class YieldSurfaces:
    """Yield surfaces around one wavelength of the swimmer, lengths in wavelengths.

    Attributes
    ----------
    zeta
        Phases of the sampled segments, -span/2 .. span/2 (Z = zeta at t = 0).
    body
        Centreline (X, Z), shape (2, N).
    plus, minus
        In-plane yield surfaces (X, Z) on the +x_hat and -x_hat sides of the body,
        x_hat = (cos Phi, -sin Phi); shape (2, N).
    out_of_plane
        (Y, Z) of the yield surface in the plane normal to the wave, Y >= 0
        (the surface is symmetric in Y -> -Y); shape (2, N).
    delta, Bi
        Motion angle (2.18) and local Bingham number (2.12) of each segment.
    plus_folded, minus_folded
        Where the mapping of ``plus``, ``minus`` folds back (:func:`folded`), shape (N,).
    """

    zeta: np.ndarray
    body: np.ndarray
    plus: np.ndarray
    minus: np.ndarray
    out_of_plane: np.ndarray
    delta: np.ndarray
    Bi: np.ndarray
    plus_folded: np.ndarray
    minus_folded: np.ndarray


def folded(body: np.ndarray, surface: np.ndarray) -> np.ndarray:
    """Where a surface mapped along the normals of ``body`` runs backwards, shape (N,).

    For ``surface = body + r x_hat``, d(surface)/d(zeta) . d(body)/d(zeta) =
    |d(body)/d(zeta)|^2 (1 - r kappa), kappa the curvature of the centreline towards
    x_hat: the mapped surface runs backwards exactly where the yield radius exceeds the
    radius of curvature on the concave side, and its loops (swallowtails) are made there.
    Both arrays have shape (2, N) and are sampled at the same, increasing phases.
    """
    tangent = np.gradient(body, axis=1)
    return np.sum(np.gradient(surface, axis=1) * tangent, axis=0) <= 0.0


def yield_surfaces(
    waveform: Waveform,
    n: float,
    B_s: float,
    W_s: float,
    r_yield: YieldRadius,
    lambda_over_R: float,
    *,
    points: int = 401,
    span: float = 1.0,
) -> YieldSurfaces:
    """Map each cross-section's outer yield radius onto the swimmer (figure 6).

    Parameters
    ----------
    waveform, n, B_s, W_s
        The solved swimmer (:func:`vpswim.swimmer.swim` gives ``W_s``).
    r_yield
        Outer yield radius of the cylinder problem, see :data:`YieldRadius`.
    lambda_over_R
        Wavelength over cylinder radius (figure 6 uses 40).
    points
        Number of segments sampled.
    span
        Wavelengths sampled, centred on zeta = 0: a span > 1 gives a window of one
        wavelength the surfaces mapped from the segments just outside it.
    """
    lambda_over_R = require_range("lambda_over_R", lambda_over_R, 0.0, lo_open=True)
    span = require_range("span", span, 0.0, lo_open=True)
    zeta = np.linspace(-0.5 * span, 0.5 * span, points)
    Phi = slope_angle(waveform, zeta)
    along, normal = axial_and_normal_speed(Phi, arclength(waveform), W_s)
    delta = np.arctan2(normal, along)
    Bi = local_bingham(B_s, np.hypot(along, normal), n)
    r = np.asarray(r_yield(np.arctan2(np.abs(normal), np.abs(along)), n, Bi), dtype=float)
    if r.ndim != 2 or r.shape[0] != points or r.shape[1] % 2 == 0:
        raise ParameterError(
            f"r_yield must return shape ({points}, odd n_theta) on theta = linspace(0, pi, "
            f"n_theta); got {r.shape}"
        )
    r = np.where((normal < 0)[:, None], r[:, ::-1], r) / lambda_over_R
    X = waveform.X(zeta)
    x_hat = np.array([np.cos(Phi), -np.sin(Phi)])
    body = np.array([X, zeta])
    plus, minus = body + r[:, 0] * x_hat, body - r[:, -1] * x_hat
    return YieldSurfaces(
        zeta=zeta,
        body=body,
        plus=plus,
        minus=minus,
        out_of_plane=np.array([r[:, r.shape[1] // 2], zeta]),
        delta=delta,
        Bi=Bi,
        plus_folded=folded(body, plus),
        minus_folded=folded(body, minus),
    )


__all__ = ["YieldRadius", "YieldSurfaces", "folded", "yield_surfaces"]
