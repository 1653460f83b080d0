"""The solver revision (the cache key's source hash) follows the code a solve runs."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

from vpswim.cylinder import _vpswim_imports, solver_revision, solver_settings

SRC = Path(__file__).resolve().parents[1] / "src"


def _revisions(src: Path) -> tuple[str, str]:
    code = ("from vpswim.cylinder import solver_revision as r; "
            "print(r('conic'), r('alg2'))")
    out = subprocess.run([sys.executable, "-c", code], env={"PYTHONPATH": str(src)},
                         capture_output=True, text=True, check=True).stdout.split()
    return out[0], out[1]


def test_imports_are_followed_transitively():
    conic = _vpswim_imports("vpswim.cylinder.conic")
    assert {"vpswim.cylinder.conic_program", "vpswim.cylinder.conic_discrete",
            "vpswim.cylinder.axial", "vpswim.asymptotics.cylinder"} <= conic
    assert "vpswim.cylinder.alg2" not in conic
    assert "vpswim.rheology" in _vpswim_imports("vpswim.cylinder.alg2")


def test_settings_carry_the_revision():
    assert solver_settings("conic", "coarse")["revision"] == solver_revision("conic")


def test_an_edit_changes_only_the_revision_of_the_method_that_runs_it(tmp_path):
    copy = tmp_path / "src"
    shutil.copytree(SRC / "vpswim", copy / "vpswim",
                    ignore=shutil.ignore_patterns("__pycache__"))
    before = _revisions(copy)
    assert before == (solver_revision("conic"), solver_revision("alg2"))
    target = copy / "vpswim" / "cylinder" / "conic_program.py"
    target.write_text(target.read_text() + "\n_EDIT = 1\n")
    after = _revisions(copy)
    assert after[0] != before[0]
    assert after[1] == before[1]


def test_comments_and_blank_lines_do_not_change_it(tmp_path):
    copy = tmp_path / "src"
    shutil.copytree(SRC / "vpswim", copy / "vpswim",
                    ignore=shutil.ignore_patterns("__pycache__"))
    target = copy / "vpswim" / "cylinder" / "conic.py"
    text = target.read_text()
    assert "import math\n" in text
    target.write_text("# a comment\n\n" + text.replace("import math\n", "import math  # why\n\n"))
    assert _revisions(copy)[0] == solver_revision("conic")
