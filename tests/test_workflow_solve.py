"""The solve rule's work: retry one preset finer, the per-point cache, and the verification
of point and row records on read (a damaged or foreign one is re-solved, never tabulated)."""

from __future__ import annotations

import logging
import shutil

import numpy as np
import pytest

from vpswim.workflow import heal
from vpswim.workflow import solve as wc
from vpswim.workflow.grids import point_path, row_path


def test_finer_resolution_ladder():
    assert [wc.finer_resolution(r) for r in wc.PRESETS] == ["default", "paper", None]
    assert wc.finer_resolution(32) == 64


class _FakeSolution:
    def __init__(self, converged: bool, resolution):
        self.converged, self.resolution, self.reason = converged, resolution, "fake"

    def summary(self) -> dict:
        return {"converged": self.converged}


def _fake_solver(converges_at: set):
    calls = []

    def solve(n, Bi, delta, *, method, resolution):
        calls.append(resolution)
        return _FakeSolution(resolution in converges_at, resolution)

    return solve, calls


@pytest.mark.parametrize(
    ("resolution", "converges_at", "expected_calls", "converged"),
    [
        ("coarse", {"coarse"}, ["coarse"], True),
        ("coarse", {"default"}, ["coarse", "default"], True),
        ("default", set(), ["default", "paper"], False),
        ("paper", set(), ["paper"], False),
    ],
)
def test_solve_point_retries_once_finer(resolution, converges_at, expected_calls, converged):
    solver, calls = _fake_solver(converges_at)
    sol = wc.solve_point(1.0, 10.0, 0.1, method="conic", resolution=resolution, solver=solver)
    assert calls == expected_calls
    assert sol.converged is converged and sol.resolution == expected_calls[-1]


def _counting_solver(calls: list):
    from synthetic import synthetic_solution

    def solve(n, Bi, delta, *, method, resolution):
        calls.append(delta)
        return synthetic_solution(n, Bi, delta)

    return solve


def test_solve_row_caches_each_point(tmp_path, monkeypatch):
    """A row solves each delta once: a second row with one more delta solves only that one;
    a record solved with other settings (another solver revision), an unreadable or an
    unconverged one is solved again."""
    from vpswim.io import read_netcdf, write_netcdf_atomic

    monkeypatch.chdir(tmp_path)
    calls: list[float] = []
    kw = {"method": "conic", "resolution": "coarse", "solver": _counting_solver(calls)}
    row = wc.solve_row(1.0, 10.0, [0.0, 0.1, 1.0], **kw)
    assert calls == [0.0, 0.1, 1.0]
    assert row.sizes["delta"] == 3 and row["Fx"].shape == (1, 1, 3)
    np.testing.assert_array_equal(row["delta"], [0.0, 0.1, 1.0])
    for d in (0.0, 0.1, 1.0):
        assert (tmp_path / point_path(1.0, 10.0, d, "conic", "coarse")).is_file()

    calls.clear()
    again = wc.solve_row(1.0, 10.0, [0.0, 0.05, 0.1, 1.0], **kw)
    assert calls == [0.05]
    np.testing.assert_array_equal(again["Fx"].sel(delta=[0.0, 0.1, 1.0]), row["Fx"])

    stale = read_netcdf(point_path(1.0, 10.0, 0.1, "conic", "coarse"))
    current = stale.attrs["solver_settings"]
    stale.attrs["solver_settings"] = current.replace('"revision": "', '"revision": "0')
    write_netcdf_atomic(stale, point_path(1.0, 10.0, 0.1, "conic", "coarse"))
    (tmp_path / point_path(1.0, 10.0, 1.0, "conic", "coarse")).write_bytes(b"not netcdf")
    calls.clear()
    wc.solve_row(1.0, 10.0, [0.0, 0.05, 0.1, 1.0], **kw)
    assert calls == [0.1, 1.0]
    assert read_netcdf(point_path(1.0, 10.0, 0.1, "conic", "coarse")).attrs[
        "solver_settings"] == current == wc.settings_key("conic", "coarse")

    failed = read_netcdf(point_path(1.0, 10.0, 0.0, "conic", "coarse"))
    failed["converged"][:] = 0
    write_netcdf_atomic(failed, point_path(1.0, 10.0, 0.0, "conic", "coarse"))
    calls.clear()  # an unconverged record is tried again
    wc.solve_row(1.0, 10.0, [0.0, 0.05], **kw)
    assert calls == [0.0]

    calls.clear()  # another resolution is another cache
    wc.solve_row(1.0, 10.0, [0.0], **{**kw, "resolution": "default"})
    assert calls == [0.0]


def test_solve_row_resolves_when_the_preset_changes(tmp_path, monkeypatch):
    """A preset whose definition changed (same name) does not reuse the old records."""
    from vpswim.cylinder import conic

    monkeypatch.chdir(tmp_path)
    calls: list[float] = []
    kw = {"method": "conic", "resolution": "coarse", "solver": _counting_solver(calls)}
    wc.solve_row(1.0, 10.0, [0.0, 0.1], **kw)
    calls.clear()
    wc.solve_row(1.0, 10.0, [0.0, 0.1], **kw)
    assert calls == []
    monkeypatch.setitem(conic.PRESETS, "coarse", {**conic.PRESETS["coarse"], "nr": 20})
    wc.solve_row(1.0, 10.0, [0.0, 0.1], **kw)
    assert calls == [0.0, 0.1]
    calls.clear()
    monkeypatch.setattr(conic, "GAP_TOL", 1e-3)  # a certification constant counts too
    wc.solve_row(1.0, 10.0, [0.1], **kw)
    assert calls == [0.1]


def test_a_foreign_point_is_logged_and_resolved(tmp_path, monkeypatch, caplog):
    """One point's file copied over another's: read back, it names the wrong Bi and is
    solved again, so the row holds the point asked for."""
    monkeypatch.chdir(tmp_path)
    calls: list[float] = []
    kw = {"method": "conic", "resolution": "coarse", "solver": _counting_solver(calls)}
    wc.solve_row(1.0, 8.0, [0.1], **kw)
    wc.solve_row(1.0, 0.0625, [0.1], **kw)
    shutil.copyfile(point_path(1.0, 8.0, 0.1, "conic", "coarse"),
                    point_path(1.0, 0.0625, 0.1, "conic", "coarse"))
    calls.clear()
    with caplog.at_level(logging.WARNING, logger="vpswim.workflow.solve"):
        row = wc.solve_row(1.0, 0.0625, [0.1], **kw)
    assert calls == [0.1]
    assert row["Bi"].values.tolist() == [0.0625]
    assert "re-solving n=1 Bi=0.0625 delta=0.1" in caplog.text
    assert "holds Bi = [8] (1 values), not [0.0625] (1 values)" in caplog.text


@pytest.mark.parametrize("damage", ["truncate", "empty"])
def test_a_damaged_point_is_resolved(tmp_path, monkeypatch, caplog, damage):
    monkeypatch.chdir(tmp_path)
    calls: list[float] = []
    kw = {"method": "conic", "resolution": "coarse", "solver": _counting_solver(calls)}
    wc.solve_row(1.0, 8.0, [0.1], **kw)
    path = tmp_path / point_path(1.0, 8.0, 0.1, "conic", "coarse")
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2] if damage == "truncate" else b"")
    calls.clear()
    with caplog.at_level(logging.WARNING, logger="vpswim.workflow.solve"):
        wc.solve_row(1.0, 8.0, [0.1], **kw)
    assert calls == [0.1] and "unreadable" in caplog.text


def _row(tmp_path, n, Bi, deltas):
    from vpswim.io import write_netcdf_atomic

    calls: list[float] = []
    row = wc.solve_row(n, Bi, deltas, method="conic", resolution="coarse",
                       solver=_counting_solver(calls))
    return write_netcdf_atomic(row, tmp_path / row_path(n, Bi))


def test_rows_that_fail_verification_are_set_aside(tmp_path, monkeypatch):
    """A good row stays, and so does one of other deltas or settings (of use to another
    config; Snakemake's params re-solve it); a truncated one and another row's copy are
    moved aside, each with its reason."""
    from vpswim.io import read_netcdf, write_netcdf_atomic

    monkeypatch.chdir(tmp_path)
    deltas = [0.0, 0.1, 1.0]
    rows = [(1.0, 2.0), (1.0, 4.0), (1.0, 8.0), (1.0, 16.0), (1.0, 32.0), (1.0, 64.0)]
    paths = {row: _row(tmp_path, *row, deltas) for row in rows[:5]}  # (1, 64): none
    data = paths[1.0, 4.0].read_bytes()
    paths[1.0, 4.0].write_bytes(data[: len(data) // 2])
    _row(tmp_path, 1.0, 8.0, deltas[:2])
    shutil.copyfile(paths[1.0, 2.0], paths[1.0, 16.0])
    other = read_netcdf(paths[1.0, 32.0])
    other.attrs["solver_settings"] = "{}"
    write_netcdf_atomic(other, paths[1.0, 32.0])

    lines = heal.set_aside_bad_rows(rows)
    for row in [(1.0, 2.0), (1.0, 8.0), (1.0, 32.0)]:
        assert paths[row].is_file()
    for (n, Bi), reason in [((1.0, 4.0), "unreadable"),
                            ((1.0, 16.0), "holds Bi = [2] (1 values), not [16]")]:
        assert not paths[n, Bi].exists(), (n, Bi)
        assert paths[n, Bi].with_name(paths[n, Bi].name + heal.SET_ASIDE).is_file()
        assert sum(str(paths[n, Bi].relative_to(tmp_path)) in line and reason in line
                   for line in lines) == 1, (reason, lines)
    assert len(lines) == 2
    assert heal.set_aside_bad_rows(rows) == []
    settings = wc.settings_key("conic", "coarse")  # the gather refuses the other two
    with pytest.raises(wc.RecordError, match="holds delta = \\[0, 0.1\\] \\(2 values\\)"):
        wc.read_record(paths[1.0, 8.0], 1.0, 8.0, deltas, settings)
    with pytest.raises(wc.RecordError, match="other solver settings"):
        wc.read_record(paths[1.0, 32.0], 1.0, 32.0, deltas, settings)


def test_read_record_compares_coordinates_exactly(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = _row(tmp_path, 1.0, 2.0, [0.0, 0.1])
    settings = wc.settings_key("conic", "coarse")
    assert wc.read_record(path, 1.0, 2.0, [0.0, 0.1], settings)["Fx"].shape == (1, 1, 2)
    with pytest.raises(wc.RecordError, match="holds delta"):
        wc.read_record(path, 1.0, 2.0, [0.0, np.nextafter(0.1, 1)], settings)
    with pytest.raises(wc.RecordError, match="other solver settings"):
        wc.read_record(path, 1.0, 2.0, [0.0, 0.1], wc.settings_key("conic", "default"))
