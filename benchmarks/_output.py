"""The one place every benchmark writes its result: ``results/benchmarks/<name>.json``."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

from vpswim.cylinder import METHODS, solver_revision
from vpswim.io import provenance
from vpswim.validation.report import write_text_atomic

#: Folder of the result files (relative to the working directory, as the workflow's).
RESULTS = Path("results/benchmarks")


def write_result(script: str, result: dict, *, root: Path = RESULTS) -> Path:
    """Write ``result`` as JSON (temp file + rename) to ``root/<stem of script>.json``.

    The file also records the command line, the vpswim version, each solver's
    :func:`~vpswim.cylinder.solver_revision` and the provenance of :func:`vpswim.io.provenance`
    (NaN and inf become null). Returns the path, which is printed.
    """
    record = {"benchmark": Path(script).stem, "argv": sys.argv[1:],
              **{k: v for k, v in provenance(None).items() if k != "config"},
              "solver_revision": {m: solver_revision(m) for m in METHODS}, "result": result}
    text = json.dumps(_finite(record), indent=1, default=float) + "\n"
    path = write_text_atomic(text, root / f"{Path(script).stem}.json")
    print(f"# result written to {path}", flush=True)
    return path


def _finite(x):
    """``x`` with every non-finite float replaced by None (strict JSON)."""
    if isinstance(x, dict):
        return {str(k): _finite(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_finite(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x
