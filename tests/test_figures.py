"""Figures 2–9 from tiny synthetic data: structure, labels, input errors, saving.

The figure modules are pure functions of Datasets, so every figure is built here
from data in the documented schemas (docs/architecture.md): the synthetic force
table of ``tests/synthetic.py``, and small hand-made sweeps and field files.
The data helpers are checked against exact values.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import xarray as xr
from matplotlib.figure import Figure
from synthetic import synthetic_forces, synthetic_r_yield, synthetic_table

from vpswim import ParameterError
from vpswim.asymptotics import FX_PLASTIC, window_force_angle, window_forces
from vpswim.figures import FIGURES, MissingInputError, save
from vpswim.figures._data import angular_mean, find_sweeps, force_angle, nearest
from vpswim.figures.fig9 import plastic_fx

SHARPNESS = (0.01, 1.0, 6.0)
FIELD_ANGLES = (0.75, 0.5, 0.1, 0.05)  # 2 delta / pi of figure 9(a)-(d)

#: Axes per figure (colour bars included, insets not).
N_AXES = {2: 10, 3: 5, 4: 4, 5: 4, 6: 9, 7: 2, 8: 1, 9: len(FIELD_ANGLES) + 3}


def tiny_sweep(waveform: str, params: dict, n=(0.5, 1.0, 2.0), B_s=(1e-3, 1.0, 1e3),
               a=(2e-3, 0.01, 0.05, 0.1, 0.15, 0.3)) -> xr.Dataset:
    """A sweep in the schema, with a plausible W_s rising from a^2 towards 1."""
    N, B, A = np.meshgrid(np.asarray(n), np.asarray(B_s), np.asarray(a), indexing="ij")
    Q = 1.0 + np.pi**2 * np.asarray(a) ** 2
    W = 1.0 - 1.0 / (1.0 + 2.0 * np.pi**2 * A**2 * (1.0 + np.log10(B) / 3.0 + 0.0 * N))
    P = B * 2.0 * np.pi * Q**2 + 1.0
    dims = ("n", "B_s", "a")
    return xr.Dataset(
        {"W_s": (dims, W), "P": (dims, P), "eta": (dims, W / (1.0 + A)), "Q": (("a",), Q),
         "converged": (dims, np.ones(W.shape, np.int8))},
        coords={"n": list(n), "B_s": list(B_s), "a": list(a)},
        attrs={"waveform": waveform, "waveform_params": json.dumps(params),
               "force_law": "synthetic"},
    )


def tiny_fields(delta: float, n: float = 1.0, Bi: float = 1024.0) -> xr.Dataset:
    """A field file in the schema: a rigid-body flow decaying to rest at r = 3."""
    r, theta = np.linspace(1.0, 4.0, 16), np.linspace(0.0, np.pi, 17)
    R, T = np.meshgrid(r, theta, indexing="ij")
    decay = np.clip((3.0 - R) / 2.0, 0.0, None)
    Fx, Fz = synthetic_forces(delta, n, Bi)
    dims = ("r", "theta")
    return xr.Dataset(
        {"u": (dims, np.sin(delta) * np.cos(T) * decay),
         "v": (dims, -np.sin(delta) * np.sin(T) * decay), "w": (dims, np.cos(delta) * decay),
         "gammadot": (dims, 0.5 * (R < 3.0)), "tau": (dims, Bi + 0.5 * (R < 3.0)),
         "r_yield": (("theta",), np.full(theta.size, 3.0))},
        coords={"r": r, "theta": theta},
        attrs={"n": n, "Bi": Bi, "delta": delta, "Fx": float(Fx), "Fz": float(Fz),
               "method": "synthetic"},
    )


@pytest.fixture(scope="module")
def data() -> dict[str, xr.Dataset]:
    # Bi: 4^-j (figure 2d), 2^(j+n) (figures 8, 9) for n = 1, 2, and a coarse cover.
    Bi = np.unique(np.concatenate([4.0 ** -np.arange(2, 6), 2.0 ** np.arange(4, 13),
                                   [1e-3, 1.0, 10.0]]))
    out = {"table": synthetic_table(Bi_values=Bi), "sweep_sine": tiny_sweep("sine", {})}
    out["sweep_sawtooth"] = tiny_sweep("sawtooth", {"terms": 16}, n=(1.0,),
                                       B_s=(5.0, 50.0, 1e3))
    # Key suffixes deliberately unrelated to the content: selection is by attribute.
    for k, s in enumerate(SHARPNESS[::-1]):
        out[f"sweep_square_{k}"] = tiny_sweep("square", {"sharpness": s}, n=(1.0,),
                                              B_s=(5.0, 50.0, 1e3))
    for k, f in enumerate(FIELD_ANGLES[::-1]):
        out[f"fields_{k}"] = tiny_fields(0.5 * np.pi * f)
    return out


@pytest.fixture(scope="module")
def figures(data) -> dict[int, Figure]:
    return {k: module.make(data) for k, module in FIGURES.items()}


def _siblings_labelled(ax, axis: str) -> bool:
    shared = ax.get_shared_x_axes() if axis == "x" else ax.get_shared_y_axes()
    getter = "get_xlabel" if axis == "x" else "get_ylabel"
    return any(getattr(other, getter)() for other in shared.get_siblings(ax))


def test_registry_lists_figures_2_to_9_with_inputs():
    assert sorted(FIGURES) == list(range(2, 10))
    for module in FIGURES.values():
        assert module.INPUTS and all(isinstance(k, str) for k in module.INPUTS)
        assert callable(module.make)


@pytest.mark.parametrize("k", range(2, 10))
def test_figure_structure_and_labels(figures, k):
    fig = figures[k]
    assert isinstance(fig, Figure)
    assert len(fig.axes) == N_AXES[k]
    for ax in fig.axes:
        if ax.get_label() == "<colorbar>":
            assert ax.get_ylabel() or ax.get_xlabel()
        else:
            assert _siblings_labelled(ax, "x") and _siblings_labelled(ax, "y")


@pytest.mark.parametrize("k", range(2, 10))
def test_missing_input_is_named(data, k):
    module = FIGURES[k]
    for key in module.INPUTS:
        prefix = key.rstrip("*")
        partial = {name: ds for name, ds in data.items()
                   if not (name.startswith(prefix) if key.endswith("*") else name == key)}
        with pytest.raises(MissingInputError, match=repr(key).replace("*", r"\*")):
            module.make(partial)


@pytest.mark.parametrize("k", range(2, 10))
def test_unknown_option_is_named(data, k):
    with pytest.raises(ParameterError, match="colour"):
        FIGURES[k].make(data, {"colour": "red"})


def test_options_override_defaults(data):
    fig = FIGURES[3].make(data, {"a_max": 0.2})
    assert fig.axes[0].get_xlim() == (0.0, 0.2)


def test_untabulated_bi_are_skipped():
    # Bi = 3^k is nowhere near 2^(j+n): figure 8 keeps only its theory lines, no data.
    table = synthetic_table(Bi_values=3.0 ** np.arange(-1, 2))
    fig = FIGURES[8].make({"table": table})
    (ax,) = fig.axes
    assert len(ax.get_lines()) == 2  # atan(s/2) and the window edge s = 5
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [r"$\tan^{-1}(s/2)$"]


def test_sweeps_are_selected_by_attribute_not_key(data):
    (saw,) = find_sweeps(data, "sawtooth", "test")
    assert saw is data["sweep_sawtooth"]
    (sharp,) = find_sweeps(data, "square", "test", sharpness=6.0)
    assert sharp is data["sweep_square_0"]
    with pytest.raises(MissingInputError, match="sharpness=2.75"):
        find_sweeps(data, "square", "test", sharpness=2.75)


def test_save_writes_pdf_and_png_atomically(figures, tmp_path):
    pdf, png = tmp_path / "out" / "fig8.pdf", tmp_path / "out" / "fig8.png"
    save(figures[8], pdf, png)
    assert pdf.read_bytes()[:5] == b"%PDF-"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    width = int.from_bytes(png.read_bytes()[16:20], "big")
    assert width == pytest.approx(figures[8].get_figwidth() * 200, abs=2)
    assert sorted(p.name for p in pdf.parent.iterdir()) == ["fig8.pdf", "fig8.png"]


def test_force_angle_is_zero_axially_and_follows_the_window_law():
    assert force_angle(np.array(0.0), np.array(-3.0)) == 0.0
    assert force_angle(np.array(-2.0), np.array(0.0)) == pytest.approx(np.pi / 2)
    delta = np.geomspace(1e-6, 1e-3, 7)
    Fx, Fz = window_forces(delta, 1.0, 100.0)
    np.testing.assert_allclose(force_angle(Fx, Fz), window_force_angle(delta, 1.0, 100.0),
                               rtol=1e-12)


def test_angular_mean_of_exact_profiles():
    delta = np.linspace(0.0, np.pi / 2, 2001)
    F = xr.DataArray(np.sin(delta), coords={"delta": delta}, dims="delta")
    assert float(angular_mean(F)) == pytest.approx(2.0 / np.pi, rel=1e-6)
    assert float(angular_mean(0.0 * F + 3.0)) == pytest.approx(3.0)


def test_nearest_respects_tolerance():
    Bi = 2.0 ** np.arange(-3, 4)
    assert nearest(Bi, 2.0 ** 2.02) == 5
    assert nearest(Bi, 2.0**1.5) is None
    assert nearest(Bi, 1e3) is None


def test_plastic_fx_extrapolation_is_exact_for_a_boundary_layer_correction():
    # |Fx|/Bi = f(delta) + c Bi^(-1/2) (n = 1) is extrapolated to f exactly.
    Bi = 2.0 ** np.arange(4, 12)
    delta = np.linspace(0.0, np.pi / 2, 9)
    f = FX_PLASTIC * np.sin(delta)
    table = synthetic_table(n_values=(1.0,), Bi_values=Bi, delta_values=delta)
    table["Fx"] = (table["Fx"].dims,
                   -(f[None, None, :] + 7.0 / np.sqrt(Bi)[None, :, None]) * Bi[None, :, None])
    d, f_x = plastic_fx(table)
    np.testing.assert_allclose(d, delta[1:])
    np.testing.assert_allclose(f_x, f[1:], rtol=1e-10)


def test_synthetic_helpers_conform():
    # The builders above follow the schema the figures read.
    assert synthetic_r_yield(0.1, 1.0, 10.0).shape == (33,)
    ds = tiny_fields(0.3)
    assert set(ds.data_vars) >= {"u", "v", "w", "gammadot", "tau", "r_yield"}


def test_fig9_yield_surface_is_drawn_from_the_solution_and_smooth():
    # gammadot vanishing linearly at r_s(theta), sampled on wide radial cells: the per-ray
    # root is exact, and a ray-to-ray jitter of a third of a cell (the grid-scale noise of
    # a real solution) is smoothed away.
    from vpswim.figures.fig9 import _yield_radius

    r, theta = np.linspace(1.0, 4.0, 11), np.linspace(0.0, np.pi, 65)
    r_s = 2.5 + 0.3 * np.cos(theta)
    jitter = 0.1 * (-1.0) ** np.arange(theta.size)
    field = tiny_fields(0.3)
    field = field.drop_vars(["u", "v", "w", "gammadot", "tau", "r_yield", "r", "theta"])
    for shift, tol in ((0.0, 0.02), (jitter, 0.03)):
        gd = np.clip(r_s + shift - r[:, None], 0.0, None)
        f = field.assign(gammadot=(("r", "theta"), gd)).assign_coords(r=r, theta=theta)
        got_theta, got = _yield_radius(f)
        np.testing.assert_allclose(got_theta, theta)
        np.testing.assert_allclose(got, r_s, atol=tol)
        assert np.max(np.abs(np.diff(got, 2))) < 0.01  # no grid-scale wiggle
