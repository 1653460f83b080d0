"""Swimming gaits X(zeta): the centreline X = lambda X(zeta) in the wave frame (§2, §3.2).

Every waveform has period 1, is odd, X(-zeta) = -X(zeta), and symmetric about
its extrema, X(1/2 - zeta) = X(zeta), with X(+-1/4) = +-a. (The text's
"X(1/4 - zeta)" after (2.4) is a misprint: for the sinusoid X(1/4 - zeta) is a
cosine.) Each is linear in its amplitude a, so X = a X_1 with X_1(1/4) = 1.

``make_waveform(name, a, **params)`` builds one by name for the CLI and configs.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

import numpy as np
from numpy.typing import ArrayLike

from vpswim._checks import ParameterError, require_choice, require_range

TWO_PI = 2.0 * math.pi


class Waveform(Protocol):
    """A symmetric gait: X, X', X'' as vectorised functions of the phase zeta."""

    name: ClassVar[str]
    amplitude: float

    def X(self, zeta: ArrayLike) -> np.ndarray: ...

    def dX(self, zeta: ArrayLike) -> np.ndarray: ...

    def d2X(self, zeta: ArrayLike) -> np.ndarray: ...


class _OddHarmonics:
    """X = a sum_j b_j sin(2 pi (2j-1) zeta) / sum_j b_j (-1)^(j-1), so X(1/4) = a."""

    amplitude: float

    def _series(self) -> tuple[np.ndarray, np.ndarray]:
        b = np.asarray(self.coefficients, dtype=float)
        k = 2.0 * np.arange(1, b.size + 1) - 1.0
        norm = float(np.sum(b * np.where(np.arange(b.size) % 2 == 0, 1.0, -1.0)))
        return TWO_PI * k, self.amplitude * b / norm

    def X(self, zeta: ArrayLike) -> np.ndarray:
        k, b = self._series()
        return np.sin(np.multiply.outer(zeta, k)) @ b

    def dX(self, zeta: ArrayLike) -> np.ndarray:
        k, b = self._series()
        return np.cos(np.multiply.outer(zeta, k)) @ (k * b)

    def d2X(self, zeta: ArrayLike) -> np.ndarray:
        k, b = self._series()
        return -np.sin(np.multiply.outer(zeta, k)) @ (k * k * b)


@dataclass(frozen=True)
class Sine(_OddHarmonics):
    """The sinusoid (2.4), X = a sin(2 pi zeta)."""

    amplitude: float
    name: ClassVar[str] = "sine"
    coefficients: ClassVar[tuple[float, ...]] = (1.0,)


@dataclass(frozen=True)
class Sawtooth(_OddHarmonics):
    """The sawtooth-like (triangle) wave (3.13), ``terms`` odd harmonics.

    The coefficients are (-1)^(j-1)/(2j-1)^2; the printed prefactor 1/(8 pi^2)
    is garbled (the triangle-wave series has 8/pi^2), so the truncated series is
    normalised to its extremum, X(1/4) = a, instead.
    """

    amplitude: float
    terms: int = 16
    name: ClassVar[str] = "sawtooth"

    @property
    def coefficients(self) -> tuple[float, ...]:
        return tuple((-1.0) ** (j - 1) / (2 * j - 1) ** 2 for j in range(1, self.terms + 1))


@dataclass(frozen=True)
class Fourier(_OddHarmonics):
    """A general odd-harmonic series: ``coefficients[j-1]`` multiplies sin(2 pi (2j-1) zeta).

    Only odd harmonics respect X(1/2 - zeta) = X(zeta); the series is normalised
    so that X(1/4) = a.
    """

    amplitude: float
    coefficients: tuple[float, ...]
    name: ClassVar[str] = "fourier"


@dataclass(frozen=True)
class SmoothedSquare:
    """The smoothed square wave (3.14), X = a tanh(s sin 2 pi zeta) / tanh s, s = ``sharpness``."""

    amplitude: float
    sharpness: float = 1.0
    name: ClassVar[str] = "square"

    def _parts(self, zeta: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        s = self.sharpness
        phase = TWO_PI * np.asarray(zeta)
        u = s * np.sin(phase)
        return np.tanh(u), 1.0 / np.cosh(u) ** 2, phase, self.amplitude / math.tanh(s)

    def X(self, zeta: ArrayLike) -> np.ndarray:
        t, _, _, scale = self._parts(zeta)
        return scale * t

    def dX(self, zeta: ArrayLike) -> np.ndarray:
        _, sech2, phase, scale = self._parts(zeta)
        return scale * self.sharpness * TWO_PI * np.cos(phase) * sech2

    def d2X(self, zeta: ArrayLike) -> np.ndarray:
        t, sech2, phase, scale = self._parts(zeta)
        s = self.sharpness
        return -scale * s * TWO_PI**2 * sech2 * (2.0 * s * t * np.cos(phase) ** 2 + np.sin(phase))


#: Waveform name -> class, for :func:`make_waveform`.
WAVEFORMS: dict[str, type] = {w.name: w for w in (Sine, Sawtooth, SmoothedSquare, Fourier)}


def shape(waveform: Waveform) -> Waveform:
    """The unit-amplitude shape X_1 = X / a of ``waveform`` (§3.1)."""
    return with_amplitude(waveform, 1.0)


def with_amplitude(waveform: Waveform, a: float) -> Waveform:
    """``waveform`` with its amplitude replaced by ``a``."""
    return dataclasses.replace(waveform, amplitude=float(a))


def waveform_params(waveform: Waveform) -> dict[str, Any]:
    """The keyword parameters (other than the amplitude) that rebuild ``waveform``."""
    params = dataclasses.asdict(waveform)
    params.pop("amplitude")
    return {k: list(v) if isinstance(v, tuple) else v for k, v in params.items()}


def parameter_names(name: str) -> tuple[str, ...]:
    """The keyword parameters that waveform ``name`` takes besides its amplitude."""
    require_choice("waveform", name, tuple(WAVEFORMS))
    return tuple(f.name for f in dataclasses.fields(WAVEFORMS[name]) if f.name != "amplitude")


def make_waveform(name: str, a: float, **params: Any) -> Waveform:
    """Build a waveform by name ("sine", "sawtooth", "square", "fourier").

    Parameters
    ----------
    name
        One of :data:`WAVEFORMS`.
    a
        Peak amplitude (scaled by the wavelength), > 0.
    **params
        ``terms`` (sawtooth, integer >= 1), ``sharpness`` (square, in (0, 100]),
        ``coefficients`` (fourier, finite, with sum_j b_j (-1)^(j-1) != 0).

    Raises
    ------
    ParameterError
        For an unknown name or parameter, or a value out of range.
    """
    allowed = parameter_names(name)
    a = require_range("a", a, 0.0, lo_open=True)
    unknown = set(params) - set(allowed)
    if unknown:
        raise ParameterError(
            f"waveform {name!r} takes parameters {sorted(allowed) or 'none'}; got {sorted(unknown)}"
        )
    if "terms" in params:
        terms = require_range("terms", params["terms"], 1.0, 1000.0)
        if terms != int(terms):
            raise ParameterError(f"terms must be an integer in [1, 1000]; got {params['terms']!r}")
        params["terms"] = int(terms)
    if "sharpness" in params:
        params["sharpness"] = require_range("sharpness", params["sharpness"], 0.0, 100.0,
                                            lo_open=True)
    if name == "fourier":
        params["coefficients"] = _check_coefficients(params.get("coefficients"))
    return WAVEFORMS[name](amplitude=a, **params)


def _check_coefficients(coefficients: Any) -> tuple[float, ...]:
    message = "coefficients must be a non-empty list of finite numbers with sum b_j (-1)^(j-1) != 0"
    try:
        b = np.atleast_1d(np.asarray(coefficients, dtype=float))
    except (TypeError, ValueError):
        raise ParameterError(f"{message}; got {coefficients!r}") from None
    signs = np.where(np.arange(b.size) % 2 == 0, 1.0, -1.0)
    if b.ndim != 1 or b.size == 0 or not np.all(np.isfinite(b)) or np.sum(b * signs) == 0.0:
        raise ParameterError(f"{message}; got {coefficients!r}")
    return tuple(float(x) for x in b)


__all__ = [
    "Waveform",
    "Sine",
    "Sawtooth",
    "Fourier",
    "SmoothedSquare",
    "WAVEFORMS",
    "make_waveform",
    "parameter_names",
    "shape",
    "with_amplitude",
    "waveform_params",
]
