"""Figure 10 (the optimal gait) from optimise records: structure, options, missing data."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.figure import Figure

from vpswim._checks import ParameterError
from vpswim.figures import EXTRA_FIGURES, MissingInputError, save
from vpswim.figures import fig10 as fig
from vpswim.forcelaw import NewtonianLaw
from vpswim.optimise import optimise, optimum_record


@pytest.fixture(scope="module")
def data():
    """Records at n = 1/2, 1, 2 and three B_s, built from one cheap Newtonian optimum."""
    opt = optimise(1.0, 0.0, NewtonianLaw(), modes=2, rho=0.0)
    out = {}
    for n in (0.5, 1.0, 2.0):
        for B_s in (0.1, 10.0, 1000.0):
            ds = optimum_record(opt, force_law="newtonian")
            ds.attrs.update(n=n, B_s=B_s)
            out[f"optimise_n{n:g}_Bs{B_s:g}"] = ds
    return out


def test_registered_as_figure_10():
    assert EXTRA_FIGURES[10] is fig
    assert fig.INPUTS == ("optimise_*",)


def test_structure_and_labels(data, tmp_path):
    f = fig.make(data)
    assert isinstance(f, Figure)
    panels = [ax for ax in f.axes if ax.get_label() != "<colorbar>"]
    assert len(panels) == 6
    eff, shapes = panels[:3], panels[3:]
    for ax in eff:
        assert ax.get_xscale() == "log"
        # the optimum, three paper gaits and the (3.18) bound
        assert len(ax.get_lines()) == 5
        x, y = ax.get_lines()[0].get_data()
        assert np.allclose(x, [0.1, 10.0, 1000.0])
        assert np.allclose(y, float(data["optimise_n1_Bs0.1"]["eta"]))
    for ax in shapes:
        assert len(ax.get_lines()) == 3
    assert eff[0].get_ylabel() and shapes[0].get_ylabel()
    save(f, tmp_path / "fig10.pdf", tmp_path / "fig10.png")
    assert (tmp_path / "fig10.pdf").read_bytes().startswith(b"%PDF")


def test_shapes_option_selects_B_s(data):
    f = fig.make(data, {"shapes_B_s": [10.0]})
    panels = [ax for ax in f.axes if ax.get_label() != "<colorbar>"]
    assert all(len(ax.get_lines()) == 1 for ax in panels[3:])


def test_missing_n_is_written_not_raised(data):
    only_one = {k: v for k, v in data.items() if "n1_" in k}
    f = fig.make(only_one)
    texts = [t.get_text() for ax in f.axes for t in ax.texts]
    assert any("no data" in t for t in texts)


def test_missing_input_and_unknown_option_are_named(data):
    with pytest.raises(MissingInputError, match="optimise_"):
        fig.make({})
    with pytest.raises(ParameterError, match="colour"):
        fig.make(data, {"colour": "red"})
