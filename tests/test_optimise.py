"""The gait optimiser (vpswim.optimise): closed forms, limits, constraints, records, CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar
from synthetic import synthetic_table

from vpswim._checks import ParameterError
from vpswim.cli import main
from vpswim.forcelaw import NewtonianLaw
from vpswim.io import read_netcdf, write_netcdf_atomic
from vpswim.optimise import (
    burrowing_bound,
    curvature,
    force_balance_roots,
    gait,
    lighthill_sawtooth,
    min_radius,
    minimum_burrowing_arclength,
    optimise,
    optimum_record,
    slopes_of,
)
from vpswim.swimmer import swim
from vpswim.table import ForceTable
from vpswim.validation import checks_optimise
from vpswim.waveforms import make_waveform


@pytest.fixture(scope="module")
def newtonian():
    """Newtonian optima without a curvature bound, M = 1, 2, 4."""
    return {m: optimise(1.0, 0.0, NewtonianLaw(), modes=m, rho=0.0, compare=False)
            for m in (1, 2, 4)}


def _best_eta(name: str, law, drag=None, **params) -> tuple[float, float]:
    res = minimize_scalar(lambda a: -swim(make_waveform(name, a, **params), 1.0, 0.0, law).eta,
                          bounds=(0.05, 0.5), method="bounded", options={"xatol": 1e-6})
    return float(res.x), float(-res.fun)


class DragRatio:
    """Resistive-force theory with drag ratio r: (Fx, Fz) = -(r sin delta, cos delta)."""

    def __init__(self, r: float) -> None:
        self.r = r

    def __call__(self, delta, n, Bi):
        delta = np.asarray(delta, dtype=float)
        return (-self.r * np.sin(delta) * np.ones_like(np.asarray(Bi, float)),
                -np.cos(delta) * np.ones_like(np.asarray(Bi, float)))


@pytest.mark.parametrize("r", [2.0, 3.0])
def test_lighthill_closed_form_is_the_sawtooth_optimum_of_the_swimmer(r):
    # A 400-term triangle wave is a sawtooth to within its corners: the swimmer's own
    # maximum over a must approach (1 - r^-1/2)^2 at a = r^-1/4 / 4.
    law = NewtonianLaw() if r == 2.0 else DragRatio(r)
    a, eta = _best_eta("sawtooth", law, terms=400)
    closed = lighthill_sawtooth(r)
    assert eta < closed["eta"]
    assert eta == pytest.approx(closed["eta"], rel=2e-3)
    assert a == pytest.approx(closed["a"], rel=2e-2)


def test_one_mode_is_the_best_sinusoid(newtonian):
    _, eta = _best_eta("sine", NewtonianLaw())
    assert newtonian[1].eta == pytest.approx(eta, rel=1e-7)
    assert np.allclose(newtonian[1].coefficients, [1.0])


def test_newtonian_optimum_rises_towards_lighthill_from_below(newtonian):
    etas = [newtonian[m].eta for m in (1, 2, 4)]
    assert etas[0] < etas[1] < etas[2] < lighthill_sawtooth()["eta"]
    for opt in newtonian.values():
        assert opt.converged and opt.spread < 1e-6
        assert force_balance_roots(opt.waveform, 1.0, 0.0, NewtonianLaw()) == 1


def test_curvature_bound_is_obeyed_and_costs_efficiency(newtonian):
    opt = optimise(1.0, 0.0, NewtonianLaw(), modes=4, rho=3.0, compare=False)
    assert opt.min_radius >= 3.0 * (1.0 - 2e-3)
    assert opt.eta < newtonian[4].eta
    assert min_radius(newtonian[4].waveform) < 3.0  # the bound is active


def test_curvature_of_a_sinusoid():
    w = make_waveform("sine", 0.1)
    assert curvature(w, np.array([0.25]))[0] == pytest.approx(4 * math.pi**2 * 0.1, rel=1e-12)
    assert min_radius(w, 40.0) == pytest.approx(40.0 / (4 * math.pi**2 * 0.1), rel=1e-6)


def test_gait_and_slopes_are_inverse():
    s = np.array([0.7, -0.05, 0.01])
    w = gait(s)
    assert np.allclose(slopes_of(w), s, rtol=1e-13)
    assert w.X(0.25) == pytest.approx(w.amplitude, rel=1e-13)
    zeta = np.linspace(0, 0.25, 7)
    k = 2 * math.pi * np.array([1, 3, 5])
    assert np.allclose(w.dX(zeta), np.cos(np.outer(zeta, k)) @ s, rtol=1e-12)
    with pytest.raises(ParameterError, match="X\\(1/4\\)"):
        gait(np.array([-0.5]))


def test_burrowing_bound_is_approached_from_above():
    bound = burrowing_bound()
    assert bound["eta"] == pytest.approx(5.0 / math.sqrt(29.0), rel=1e-14)
    Qs = [minimum_burrowing_arclength(m)[0] for m in (2, 4, 8)]
    assert Qs[0] > Qs[1] > Qs[2] > bound["Q"]
    assert Qs[2] == pytest.approx(bound["Q"], rel=0.01)


def test_bad_arguments_are_named():
    for kwargs, name in (({"modes": 0}, "modes"), ({"modes": 2.5}, "modes"),
                         ({"rho": -1.0}, "rho"), ({"rho": math.nan}, "rho"),
                         ({"wavelength_over_radius": 1.0}, "wavelength_over_radius")):
        with pytest.raises(ParameterError, match=name):
            optimise(1.0, 0.0, NewtonianLaw(), **kwargs)
    with pytest.raises(ParameterError, match="B_s"):
        optimise(1.0, -1.0, NewtonianLaw())


@pytest.fixture(scope="module")
def plastic():
    """n = 1, B_s = 1000 with a synthetic table: the burrowing regime.

    (The synthetic window is not the real one, so (3.18) with beta = 5 is not its
    burrowing condition: the plastic limit is checked on the real table, in validation.)
    """
    law = ForceTable(synthetic_table(n_values=(1.0,)))
    return optimise(1.0, 1000.0, law, modes=2, rho=2.0)


def test_plastic_optimum_beats_the_paper_gaits_and_burrows(plastic):
    assert plastic.margin_feasible >= -1e-5
    assert plastic.W_s > 0.9  # burrowing
    assert plastic.eta < burrowing_bound()["eta"]
    assert plastic.min_radius >= 2.0 * (1.0 - 2e-3)
    assert plastic.spread <= 1e-3
    assert plastic.paper["sawtooth"][1] > plastic.paper_feasible["sawtooth"][1]


def test_record_round_trips(plastic, tmp_path):
    ds = optimum_record(plastic, force_law="synthetic")
    path = write_netcdf_atomic(ds, tmp_path / "n1_Bs1000.nc")
    back = read_netcdf(path)
    assert float(back["eta"]) == plastic.eta
    assert np.allclose(back["b"].values, plastic.coefficients)
    assert float(back["X"].sel(zeta=0.25)) == pytest.approx(plastic.a, rel=1e-12)
    assert list(back["gait"].values) == ["sine", "sawtooth", "square"]
    assert back.attrs["n"] == 1.0 and back.attrs["B_s"] == 1000.0
    assert back.attrs["force_law"] == "synthetic"
    for name in back.data_vars:
        assert "long_name" in back[name].attrs


def test_validation_rows_fail_on_a_worse_optimum_or_a_spread(plastic):
    ds = optimum_record(plastic, force_law="synthetic")
    good = {c.id: c for c in checks_optimise.paper_gaits_and_spread({"x": ds})}
    assert good["swimmer.optimise_beats_paper[n=1]"].status == "pass"
    assert good["swimmer.optimise_reproducible[n=1]"].status == "pass"
    worse = ds.copy(deep=True)
    worse["eta"] = worse["feasible_eta"].max() - 0.01
    worse["spread"] = 0.01
    bad = {c.id: c for c in checks_optimise.paper_gaits_and_spread({"x": worse})}
    assert bad["swimmer.optimise_beats_paper[n=1]"].status == "FAIL"
    assert bad["swimmer.optimise_reproducible[n=1]"].status == "FAIL"
    Q, _ = minimum_burrowing_arclength(2, 2.0)
    for eta, status in ((1.0 / Q, "pass"), (0.9 / Q, "FAIL")):
        at = ds.copy(deep=True)
        at["eta"] = eta
        row = checks_optimise.plastic_limit({"x": at})[0]
        assert row.status == status and row.paper == pytest.approx(1.0 / Q, rel=1e-9), row
    assert checks_optimise.plastic_limit({})[0].status == "not checked"


def test_cli_optimise_json(capsys):
    assert main(["optimise", "--n", "1", "--Bs", "0", "--forces", "newtonian", "--modes", "1",
                 "--min-curvature-radius", "0", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    _, eta = _best_eta("sine", NewtonianLaw())
    assert out["eta"] == pytest.approx(eta, rel=1e-7)
    assert out["converged"] is True and out["coefficients"] == [1.0]


@pytest.mark.parametrize("args, name", [
    (["--modes", "0"], "--modes"),
    (["--min-curvature-radius", "nan"], "--min-curvature-radius"),
    (["--forces", "missing.nc"], "--forces"),
])
def test_cli_optimise_bad_input(capsys, args, name):
    assert main(["optimise", "--n", "1", "--Bs", "0", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert name in err and len(err.splitlines()) == 1
