"""ForceTable (vpswim.table.forcetable): interpolation through the window, extrapolation in Bi
by the limits of §2.1, masking, queries and the yield radius."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from scipy.interpolate import RegularGridInterpolator
from synthetic import (
    F0,
    N_VALUES,
    S_C,
    synthetic_forces,
    synthetic_r_yield,
    synthetic_table,
    viscous_scale,
    window_delta_grid,
)

from vpswim import ParameterError
from vpswim.asymptotics.cylinder import (
    FX_PLASTIC,
    newtonian_forces,
    powerlaw_axial_force,
    window_coordinate,
    window_force_angle,
    window_forces,
)
from vpswim.forcelaw import extend
from vpswim.io import read_netcdf, write_netcdf_atomic
from vpswim.table import (
    THETA_Y,
    ForceTable,
    TableError,
)

# --------------------------------------------------------------------------- ForceTable

TABLE = synthetic_table()  # 3 n x 21 Bi (factor 2) x 30 delta, dense log-spaced window
LAW = ForceTable(TABLE)
RNG_SEED = 20220048


def _off_grid(ds: xr.Dataset, size: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    delta = np.exp(rng.uniform(np.log(1e-6), np.log(np.pi / 2), size))
    Bi = np.exp(rng.uniform(*np.log(ds["Bi"].values[[0, -1]]), size))
    return delta, Bi


def _errors(law: ForceTable, delta, n, Bi) -> tuple[float, float, float]:
    """Max relative errors of Fx, Fz and max absolute error of delta_f = atan(Fx/Fz)."""
    Fx, Fz = law(delta, n, Bi)
    Tx, Tz = synthetic_forces(delta, n, Bi)
    return (float(np.max(np.abs(Fx / Tx - 1))), float(np.max(np.abs(Fz / Tz - 1))),
            float(np.max(np.abs(np.arctan(Fx / Fz) - np.arctan(Tx / Tz)))))


@pytest.mark.parametrize("n", N_VALUES)
def test_interpolant_passes_through_the_table(n):
    delta, Bi = np.meshgrid(TABLE["delta"].values, TABLE["Bi"].values)
    Fx, Fz = LAW(delta, n, Bi)
    i = list(N_VALUES).index(n)
    np.testing.assert_allclose(Fx, TABLE["Fx"].values[i], rtol=1e-12, atol=0)
    np.testing.assert_allclose(Fz[:, :-1], TABLE["Fz"].values[i][:, :-1], rtol=1e-12)
    assert np.all(Fx[:, 0] == 0) and np.all(np.abs(Fz[:, -1]) < 1e-12 * np.abs(Fz[:, 0]))


def algebraic_forces(delta, n, Bi):
    """A second analytic law: algebraic window profile, other f_x(delta) and f_z(delta)."""
    delta, n, Bi = np.broadcast_arrays(*(np.asarray(x, float) for x in (delta, n, Bi)))
    s = window_coordinate(delta, n, Bi) / S_C
    g = viscous_scale(n, Bi)
    f_x = F0 + (FX_PLASTIC - F0) * np.sin(delta)
    Fx = -Bi * f_x * s / np.sqrt(1 + s**2) - 2 * g * np.sin(delta)
    Fz = -(2 * np.pi * Bi * (1 - 0.3 * np.sin(delta) ** 2) + g) * np.cos(delta)
    return Fx, Fz


# Measured with 20 000 off-grid points on the default synthetic table (30 delta, Bi step 2):
# Fx 1.35e-2 (n = 1/2), 6.6e-3 (n = 1), 5.3e-3 (n = 2); Fz <= 1.1e-3; delta_f <= 5.4e-3 rad;
# the algebraic law: Fx <= 1.3e-2, Fz <= 1.4e-3, delta_f <= 5e-3 rad.
BOUNDS = {0.5: (2e-2, 2e-3, 1e-2), 1.0: (1e-2, 2e-3, 5e-3), 2.0: (1e-2, 2e-3, 5e-3)}


@pytest.mark.parametrize("law", [synthetic_forces, algebraic_forces])
@pytest.mark.parametrize("n", N_VALUES)
def test_interpolation_error_bound(n, law):
    table = LAW if law is synthetic_forces else ForceTable(synthetic_table(law=law))
    delta, Bi = _off_grid(TABLE, 20000, RNG_SEED)
    Fx, Fz = table(delta, n, Bi)
    Tx, Tz = law(delta, n, Bi)
    ex, ez = np.max(np.abs(Fx / Tx - 1)), np.max(np.abs(Fz / Tz - 1))
    ef = np.max(np.abs(np.arctan(Fx / Fz) - np.arctan(Tx / Tz)))
    print(f"{law.__name__} n = {n}: max rel err Fx {ex:.2e}, Fz {ez:.2e}; "
          f"max |err delta_f| {ef:.2e} rad")
    assert ex < BOUNDS[n][0] and ez < BOUNDS[n][1] and ef < BOUNDS[n][2]


def test_interpolation_error_falls_under_refinement():
    """Bi step 2 -> sqrt 2 and 20 -> 30 log-spaced window nodes."""
    fine = ForceTable(synthetic_table(Bi_values=2.0 ** np.arange(-10, 10.25, 0.5),
                                      delta_values=window_delta_grid(30, 9)))
    delta, Bi = _off_grid(TABLE, 20000, RNG_SEED + 1)
    for n in N_VALUES:
        coarse_err, fine_err = _errors(LAW, delta, n, Bi)[0], _errors(fine, delta, n, Bi)[0]
        print(f"n = {n}: Fx error {coarse_err:.2e} -> {fine_err:.2e} on the refined table")
        assert fine_err < coarse_err / 1.5 and fine_err < 4e-3


@pytest.mark.parametrize("n", N_VALUES)
def test_window_is_not_smeared(n):
    """Window (Bi >= 32, s <= 5): against naive bilinear interpolation in (log Bi, delta)."""
    rng = np.random.default_rng(RNG_SEED + 2)
    Bi = np.exp(rng.uniform(np.log(32.0), np.log(1024.0), 20000))
    s = np.exp(rng.uniform(np.log(0.05), np.log(5.0), Bi.size))
    delta = s / window_coordinate(1.0, n, Bi)
    i = list(N_VALUES).index(n)
    grid = (np.log(TABLE["Bi"].values), TABLE["delta"].values)
    pts = np.column_stack([np.log(Bi), delta])
    Lx = RegularGridInterpolator(grid, TABLE["Fx"].values[i])(pts)
    Lz = RegularGridInterpolator(grid, TABLE["Fz"].values[i])(pts)
    Tx, Tz = synthetic_forces(delta, n, Bi)
    naive = np.max(np.abs(Lx / Tx - 1))
    naive_f = np.max(np.abs(np.arctan(Lx / Lz) - np.arctan(Tx / Tz)))
    ex, _, ef = _errors(LAW, delta, n, Bi)
    print(f"n = {n} window: Fx err {ex:.2e} vs bilinear {naive:.2e} (ratio {naive / ex:.0f}); "
          f"delta_f {ef:.2e} vs {naive_f:.2e} rad")
    assert ex < 1e-2 and naive / ex > 20 and naive_f / ef > 10


# --------------------------------------------------------------------------- extrapolation

EDGE_DELTA = TABLE["delta"].values


@pytest.mark.parametrize("n", N_VALUES)
@pytest.mark.parametrize("edge", [0, -1])
def test_extrapolation_is_continuous_at_the_table_edges(n, edge):
    Bi_edge = TABLE["Bi"].values[edge]
    eps = 1e-7
    inside = LAW(EDGE_DELTA, n, Bi_edge * (1 - eps if edge else 1 + eps))
    outside = LAW(EDGE_DELTA, n, Bi_edge * (1 + eps if edge else 1 - eps))
    for a, b in zip(inside, outside, strict=True):
        np.testing.assert_allclose(b, a, rtol=20 * eps, atol=1e-12 * np.abs(a).max())


def test_low_bi_limits_of_section_2_1():
    lo = TABLE["Bi"].values[0]
    Bi = lo * np.array([1e-1, 1e-3, 1e-6])
    delta = EDGE_DELTA[1:-1, None]
    # n = 1: the extrapolated forces follow (2.7), -2 pi / log(1/Bi) (2 sin delta, cos delta),
    # up to the relative correction O(Bi log(1/Bi)) ~ 7e-3 the synthetic law has at Bi_min
    Fx, Fz = LAW(delta, 1.0, Bi)
    Nx, Nz = newtonian_forces(delta, Bi)
    np.testing.assert_allclose(Fx, Nx, rtol=1e-2)
    np.testing.assert_allclose(Fz, Nz, rtol=1e-2)
    # and exactly its Bi-dependence: F / (2.7) does not change with Bi below the table
    assert np.ptp(Fx / Nx, axis=1).max() < 1e-12 and np.ptp(Fz / Nz, axis=1).max() < 1e-12
    # n < 1: a finite limit; n > 1: proportional to Bi^(1 - 1/n)
    np.testing.assert_array_equal(LAW(delta, 0.5, Bi)[0], LAW(delta, 0.5, lo)[0] + 0 * Bi)
    Fx2, Fz2 = LAW(delta, 2.0, Bi)
    Ex2, Ez2 = LAW(delta, 2.0, lo)
    np.testing.assert_allclose(Fx2, Ex2 * (Bi / lo) ** 0.5, rtol=1e-12)
    np.testing.assert_allclose(Fz2, Ez2 * (Bi / lo) ** 0.5, rtol=1e-12)
    # the axial power-law drag (2.8) at n = 1/2 is the synthetic law's finite limit
    assert LAW(0.0, 0.5, 0.0)[1] == pytest.approx(powerlaw_axial_force(0.5), rel=2e-3)


@pytest.mark.parametrize("n", N_VALUES)
def test_high_bi_limits_of_section_2_1(n):
    hi = TABLE["Bi"].values[-1]
    Bi = hi * np.array([10.0, 1e3, 1e5])
    # outside the window: F proportional to Bi (Fx up to M(s_max) - 1 = O(s_max^-2) < 1e-5)
    Fx, Fz = LAW(1.0, n, Bi)
    Ex, Ez = LAW(1.0, n, hi)
    np.testing.assert_allclose(Fz, Ez * Bi / hi, rtol=1e-12)
    np.testing.assert_allclose(Fx, Ex * Bi / hi, rtol=2e-5)
    # deep inside the window: (2.9), and the force angle atan(s/2) of figure 8
    s = np.array([1e-3, 1e-2, 1e-1])
    delta = s / window_coordinate(1.0, n, Bi)
    Fx, Fz = LAW(delta, n, Bi)
    Wx, Wz = window_forces(delta, n, Bi)
    assert np.all(np.abs(Fx / Wx - 1) < 2e-3 + 0.1 * s**2)
    # Fz keeps the synthetic law's viscous correction at Bi_max: 1/32 for n = 1, 2
    np.testing.assert_allclose(Fz, Wz, rtol=0.035)
    np.testing.assert_allclose(np.arctan(Fx / Fz), window_force_angle(delta, n, Bi), rtol=0.035)


@pytest.mark.parametrize("n", N_VALUES)
def test_high_bi_extrapolation_against_the_synthetic_law(n):
    """Bounded error: the model M(s) is not the synthetic tanh profile at s = O(S_PLATEAU), and
    the synthetic viscous correction (3 % of Fz at Bi_max for n = 1, 2) decays beyond the table."""
    hi = TABLE["Bi"].values[-1]
    delta, Bi = np.meshgrid(EDGE_DELTA[1:], hi * np.array([2.0, 16.0, 1e3]))
    ex, ez, ef = _errors(LAW, delta, n, Bi)
    print(f"n = {n}, Bi in [2, 1000] Bi_max: Fx {ex:.2e}, Fz {ez:.2e}, delta_f {ef:.2e} rad")
    assert ex < 0.1 and ez < 0.04 and ef < 0.06


# --------------------------------------------------------------------------- unconverged points

BAD = [(1, 15, 12), (1, 15, 13), (2, 3, 25)]


def test_unconverged_points_raise_by_default():
    with pytest.raises(TableError, match=r"3 unconverged point\(s\).*\(1, 32, ") as info:
        ForceTable(synthetic_table(unconverged=BAD))
    assert "mask_unconverged=True" in str(info.value) and "\n" not in str(info.value)


def test_unconverged_points_masked_with_a_warning():
    ds = synthetic_table(unconverged=BAD)  # their Fx, Fz are off by 50 %
    with pytest.warns(UserWarning, match=r"masked 3 unconverged point\(s\).*\(2, 0.0078125, "):
        law = ForceTable(ds, mask_unconverged=True)
    for i, j, k in BAD:
        n, Bi, delta = (float(ds[c].values[x]) for c, x in zip(("n", "Bi", "delta"), (i, j, k),
                                                                strict=True))
        Fx, Fz = law(delta, n, Bi)
        Tx, Tz = synthetic_forces(delta, n, Bi)
        assert abs(Fx / Tx - 1) < 2e-2 and abs(Fz / Tz - 1) < 2e-2


# --------------------------------------------------------------------------- queries and n


def test_law_broadcasts_and_matches_pointwise_calls():
    delta, Bi = np.linspace(0, np.pi / 2, 4)[:, None], np.array([[1e-4, 0.3, 7.0, 1e5]])
    Fx, Fz = LAW(delta, 1.0, Bi)
    assert Fx.shape == Fz.shape == (4, 4)
    assert np.all(Fx <= 0) and np.all(Fz <= 1e-12)
    for a in range(4):
        for b in range(4):
            fx, fz = LAW(delta[a, 0], 1.0, Bi[0, b])
            assert fx == Fx[a, b] and fz == Fz[a, b]


def test_law_with_symmetry_extension():
    delta = np.array([-2.0, -0.3, 0.3, 2.0])
    Fx, Fz = extend(LAW, delta, 0.5, 3.0)
    fx, fz = LAW(0.3, 0.5, 3.0)
    gx, gz = LAW(np.pi - 2.0, 0.5, 3.0)
    np.testing.assert_allclose(Fx, [-gx, -fx, fx, gx])
    np.testing.assert_allclose(Fz, [-gz, fz, fz, -gz])


def test_n_between_tabulated_values_is_linear_and_outside_is_an_error():
    delta, Bi = np.array([0.01, 0.5]), np.array([0.05, 50.0])
    a, b = LAW(delta, 0.5, Bi), LAW(delta, 1.0, Bi)
    mid = LAW(delta, 0.625, Bi)
    for m, x, y in zip(mid, a, b, strict=True):
        np.testing.assert_allclose(m, 0.75 * x + 0.25 * y, rtol=1e-12)
    n = np.array([0.5, 0.625])  # several n in one call
    np.testing.assert_allclose(LAW(delta, n, Bi)[0], [a[0][0], mid[0][1]], rtol=1e-12)
    with pytest.raises(ParameterError, match=r"\[0.5, 2\]"):
        LAW(0.1, 2.5, 1.0)


@pytest.mark.parametrize(
    ("delta", "Bi", "words"),
    [(-0.1, 1.0, "delta"), (1.6, 1.0, "delta"), (0.1, -1.0, "Bi"), (0.1, np.inf, "Bi"),
     (np.nan, 1.0, "delta")],
)
def test_bad_queries_raise_parameter_error(delta, Bi, words):
    with pytest.raises(ParameterError, match=words):
        LAW(delta, 1.0, Bi)


def test_n_1_low_bi_needs_a_table_reaching_bi_below_1():
    law = ForceTable(synthetic_table(n_values=[1.0], Bi_values=[2.0, 4.0, 8.0]))
    law(0.3, 1.0, 3.0)
    with pytest.raises(ParameterError, match="Bi < 1"):
        law(0.3, 1.0, 1.0)


def test_from_netcdf(tmp_path):
    path = write_netcdf_atomic(synthetic_table(n_values=[2.0], Bi_values=[0.1, 1, 10]),
                               tmp_path / "t.nc")
    law = ForceTable.from_netcdf(path)
    assert law.bi_range == (0.1, 10.0) and list(law.n_values) == [2.0]
    np.testing.assert_array_equal(law(0.2, 2.0, 3.0), ForceTable(read_netcdf(path))(0.2, 2.0, 3.0))
    with pytest.raises(ParameterError, match="does not exist"):
        ForceTable.from_netcdf(tmp_path / "missing.nc")
    write_netcdf_atomic(synthetic_table(n_values=[1.0]).drop_vars("energy_gap"),
                        tmp_path / "bad.nc")
    with pytest.raises(TableError, match="energy_gap"):
        ForceTable.from_netcdf(tmp_path / "bad.nc")


# --------------------------------------------------------------------------- r_yield


def test_r_yield_interpolates_the_yield_radius():
    assert LAW.r_yield(0.3, 1.0, 2.0).shape == THETA_Y.shape
    assert LAW.r_yield([0.3, 0.01], [1.0, 2.0], 2.0).shape == (2, THETA_Y.size)
    node = LAW.r_yield(TABLE["delta"].values[20], 2.0, TABLE["Bi"].values[7])
    np.testing.assert_allclose(node, TABLE["r_yield"].values[2, 7, 20], rtol=1e-12)
    delta, Bi = _off_grid(TABLE, 2000, RNG_SEED + 3)
    for n in N_VALUES:
        err = np.abs(LAW.r_yield(delta, n, Bi) / synthetic_r_yield(delta, n, Bi) - 1).max()
        print(f"n = {n}: r_yield max rel err {err:.2e}")
        assert err < 2e-2
    with pytest.raises(ParameterError, match="range"):
        LAW.r_yield(0.3, 1.0, 1e6)


def test_nan_yield_radius_stays_local():
    """NaN (yielded zone reaching R) spoils only the interpolation intervals touching it."""
    ds = synthetic_table(n_values=[1.0])
    ds["r_yield"].values[0, 10, 15, :5] = np.nan
    law = ForceTable(ds)
    d, Bi = ds["delta"].values, ds["Bi"].values
    assert np.isnan(law.r_yield(d[15], 1.0, Bi[10])).sum() == 5
    assert np.isfinite(law.r_yield(d[25], 1.0, Bi[3])).all()
    assert np.isfinite(law(d, 1.0, Bi[10])[0]).all()
