"""The swimmer force balance (2.19)-(2.21) against exact Newtonian results and identities."""

import json

import numpy as np
import pytest
from scipy.special import ellipe

from vpswim._checks import ParameterError
from vpswim.asymptotics import FX_PLASTIC, hancock_speed, newtonian_speed, window_coordinate
from vpswim.forcelaw import NewtonianLaw, extend
from vpswim.kinematics import (
    axial_and_normal_speed,
    local_bingham,
    period_integral,
    quarter_period_rule,
    segment_speed,
    slope_angle,
)
from vpswim.swimmer import efficiency, sweep, swim, thrust
from vpswim.waveforms import make_waveform

NEWTONIAN = NewtonianLaw()
A_HANCOCK = np.geomspace(1e-3, 0.5, 25)


def window_law(delta, n, Bi):
    """Synthetic high-Bi law: (2.9) in the window, saturating to FX_PLASTIC Bi outside it."""
    s = window_coordinate(delta, n, Bi)
    Bi = np.asarray(Bi)
    Fx = -Bi * np.pi * s / (1.0 + (np.pi * s / FX_PLASTIC) ** 4) ** 0.25
    return Fx, -2.0 * np.pi * Bi * np.cos(delta)


def test_newtonian_swimmer_reproduces_hancock_3_2():
    ds = sweep("sine", A_HANCOCK, [1.0], [0.0], NEWTONIAN, progress=False)
    exact = np.array([hancock_speed(a) for a in A_HANCOCK])
    W = ds.W_s.values[0, 0]
    assert ds.converged.values.all()
    np.testing.assert_allclose(W, exact, rtol=1e-8, atol=1e-12)
    for a in (1e-3, 0.07, 0.5):
        assert swim(make_waveform("sine", a), 1.0, 0.0, NEWTONIAN).W_s == pytest.approx(
            hancock_speed(a), rel=1e-8, abs=1e-12
        )


def test_newtonian_small_amplitude_2_pi_squared_a_squared():
    a = np.array([1e-3, 1e-2])
    ratio = [swim(make_waveform("sine", x), 1.0, 0.0, NEWTONIAN).W_s / (2 * np.pi**2 * x**2)
             for x in a]
    err = np.abs(np.array(ratio) - 1.0)
    assert err[0] < 1e-4 and err[1] < 1e-2
    assert err[1] / err[0] == pytest.approx(100.0, rel=0.05)  # O(a^2) correction


@pytest.mark.parametrize("name, params", [("sawtooth", {}), ("square", {"sharpness": 2.75})])
def test_newtonian_swimmer_matches_3_1_for_other_gaits(name, params):
    for a in (0.02, 0.15, 0.4):
        w = make_waveform(name, a, **params)
        assert swim(w, 1.0, 0.0, NEWTONIAN).W_s == pytest.approx(newtonian_speed(w), rel=1e-10)


def test_newtonian_power_and_efficiency_closed_form_and_peak():
    # With F = -(2 sin d, cos d): P = Q (Q^2 - 1 + W_s) and eta = W_s^2 / (Q^2 - 1 + W_s).
    a = np.linspace(0.1, 0.3, 201)
    ds = sweep("sine", a, [1.0], [0.0], NEWTONIAN, progress=False)
    W = np.array([hancock_speed(x) for x in a])
    Q = 2 / np.pi * ellipe(-((2 * np.pi * a) ** 2))
    np.testing.assert_allclose(ds.P.values[0, 0], Q * (Q**2 - 1 + W), rtol=1e-9)
    eta = ds.eta.values[0, 0]
    np.testing.assert_allclose(eta, W**2 / (Q**2 - 1 + W), rtol=1e-9)
    # figure 5: the Newtonian efficiency peaks near 8% at a ~ 0.19
    assert 0.075 < eta.max() < 0.085
    assert 0.18 < a[eta.argmax()] < 0.20


def test_newtonian_results_do_not_depend_on_the_log_constant():
    w = make_waveform("sine", 0.2)
    r1 = swim(w, 1.0, 0.0, NEWTONIAN)
    r2 = swim(w, 1.0, 0.0, NewtonianLaw(Bi_log=1e-9))
    assert r2.W_s == pytest.approx(r1.W_s, rel=1e-12)
    assert r2.eta == pytest.approx(r1.eta, rel=1e-12)


@pytest.mark.parametrize("a, B_s, n", [(0.05, 30.0, 1.0), (0.2, 300.0, 0.5), (0.01, 5.0, 2.0)])
def test_power_2_20_both_forms_agree_at_the_solution(a, B_s, n):
    w = make_waveform("sine", a)
    r = swim(w, n, B_s, window_law)
    zeta, wt = quarter_period_rule()
    Phi = slope_angle(w, zeta)
    along, normal = axial_and_normal_speed(Phi, r.Q, r.W_s)
    V = segment_speed(Phi, r.Q, r.W_s)
    Fx, Fz = extend(window_law, np.arctan2(normal, along), n, local_bingham(B_s, V, n))
    first = -period_integral(V**n * (along * Fz + normal * Fx) / np.cos(Phi), wt)
    assert r.converged
    assert first == pytest.approx(r.P, rel=1e-10)
    assert abs(r.residual) < 1e-10 * r.P


def test_quadrature_converges_in_the_narrow_extremum_regions():
    # a = 1e-5: V = O(a^2) and delta sweeps the window over |zeta - 1/4| = O(a).
    a, B_s = 1e-5, 100.0
    w = make_waveform("sine", a)
    r = swim(w, 1.0, B_s, window_law)

    def G(**rule):
        zeta, wt = quarter_period_rule(**rule)
        return float(thrust(r.W_s, slope_angle(w, zeta), r.Q, 1.0, B_s, window_law, wt))

    scale = 4 * a * FX_PLASTIC * B_s  # size of either side of (2.19)
    ref = G(points=20, uniform=16, ratio=0.1, s_min=1e-14)
    errors = [abs(G(points=p) - ref) / scale for p in (6, 8, 10)]
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-9  # the default rule
    # an ungraded Gauss rule with as many nodes misses the extremum region
    assert abs(G(points=240, uniform=1, s_min=0.25) - ref) / scale > 1e-3


def test_sweep_schema_and_agreement_with_swim():
    a = [0.03, 0.1, 0.2]
    ds = sweep("square", a, [0.5, 1.0], [10.0, 1000.0], window_law,
               waveform_params={"sharpness": 2.0}, force_law="synthetic", progress=False)
    assert ds.W_s.dims == ("n", "B_s", "a") and ds.Q.dims == ("a",)
    assert ds.converged.dtype == np.int8 and ds.converged.values.all()
    for name in ("W_s", "P", "eta", "Q", "converged", "n", "B_s", "a"):
        assert ds[name].attrs["units"] == "1" and ds[name].attrs["long_name"]
    assert ds.attrs["waveform"] == "square"
    assert json.loads(ds.attrs["waveform_params"]) == {"sharpness": 2.0}
    assert ds.attrs["force_law"] == "synthetic"
    r = swim(make_waveform("square", 0.1, sharpness=2.0), 0.5, 1000.0, window_law)
    point = ds.sel(n=0.5, B_s=1000.0, a=0.1)
    assert float(point.W_s) == pytest.approx(r.W_s, abs=1e-12)
    assert float(point.eta) == pytest.approx(r.eta, rel=1e-9)
    assert float(point.Q) == pytest.approx(r.Q, rel=1e-15)


def test_bad_parameters():
    w = make_waveform("sine", 0.1)
    with pytest.raises(ParameterError):
        swim(w, 1.0, -1.0, NEWTONIAN)
    with pytest.raises(ParameterError):
        swim(w, 0.0, 1.0, window_law)
    with pytest.raises(ParameterError):
        sweep("circle", [0.1], [1.0], [0.0], NEWTONIAN, progress=False)


def test_swimmer_and_sheath_accept_a_force_table():
    from synthetic import synthetic_forces, synthetic_table

    from vpswim.sheath import yield_surfaces
    from vpswim.table import ForceTable

    table = ForceTable(synthetic_table(n_values=(1.0,)))
    w = make_waveform("sine", 0.3)
    r = swim(w, 1.0, 0.01, table)
    exact = swim(w, 1.0, 0.01, synthetic_forces)
    assert r.converged and r.W_s == pytest.approx(exact.W_s, abs=1e-3)
    ys = yield_surfaces(w, 1.0, 0.01, r.W_s, table.r_yield, 40.0)
    assert np.all(np.isfinite(ys.plus)) and np.all(np.isfinite(ys.out_of_plane))


def test_unbracketed_root_is_reported_not_raised():
    def pushing(delta, n, Bi):  # an unphysical law: axial "drag" pushes the body forwards
        return -np.sin(delta) * np.ones_like(Bi), np.cos(delta) * np.ones_like(Bi)

    r = swim(make_waveform("sine", 0.1), 1.0, 1.0, pushing)
    assert not r.converged and np.isnan(r.W_s)
    ds = sweep("sine", [0.1, 0.2], [1.0], [1.0], pushing, progress=False)
    assert not ds.converged.values.any() and np.isnan(ds.W_s.values).all()
    assert "config" not in ds.attrs and ds.attrs["git_hash"]


def test_efficiency_vanishes_linearly_as_W_s_goes_to_zero():
    # (2.21) with a yield stress: |W_s|^(n+1) |Fz(0, n, B_s/|W_s|^n)| ~ 2 pi B_s |W_s|
    Q, P, n, B_s = 1.1, 3.0, 0.7, 5.0
    W = np.array([1e-5, 1e-6, -1e-6, 0.0, 1e-300])
    eta = efficiency(W, Q, P, n, B_s, window_law)
    assert eta[0] / eta[1] == pytest.approx(10.0, rel=1e-9)
    assert eta[2] == eta[1] and eta[3] == 0.0 and eta[4] == 0.0
    assert eta[1] == pytest.approx(Q * 2 * np.pi * B_s * 1e-6 / P, rel=1e-12)
