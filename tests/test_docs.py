"""The docs list what the tree holds: every benchmark in docs/solver.md's table, every
module of src/vpswim in docs/architecture.md (by path, or by its package's row)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_benchmark_is_in_the_benchmark_table():
    table = (ROOT / "docs" / "solver.md").read_text(encoding="utf-8")
    scripts = sorted(p.name for p in (ROOT / "benchmarks").glob("[a-z]*.py"))
    assert scripts
    missing = [name for name in scripts if f"| `{name}` |" not in table]
    assert missing == [], f"benchmarks missing from docs/solver.md's table: {missing}"


def test_every_module_is_in_the_architecture():
    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    src = ROOT / "src" / "vpswim"
    modules = sorted(str(p.relative_to(src)) for p in src.rglob("*.py")
                     if p.name != "__init__.py")
    assert modules

    def listed(name: str) -> bool:  # by path, by file name in a group, or by its package
        folder = name.split("/")[0] + "/"
        return any(f"`{key}`" in text for key in (name, Path(name).name, folder))

    missing = [name for name in modules if not listed(name)]
    assert missing == [], f"modules missing from docs/architecture.md: {missing}"
