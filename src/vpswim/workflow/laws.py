"""The force law a workflow job uses: the gathered table, or the Newtonian law (2.7)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from vpswim.forcelaw import ForceLaw, NewtonianLaw
from vpswim.table import ForceTable


def job_force_law(kind: str, inputs: Sequence[str | Path], label: str | None = None
                  ) -> tuple[ForceLaw, str]:
    """The config's ``force_law`` (``newtonian`` or ``table``) as a law and its label.

    ``inputs`` are the job's inputs, the first of which is the force table for
    ``kind == "table"`` (a Newtonian job has none); ``label`` names the table in the
    outputs (default: its path).
    """
    if kind == "newtonian":
        return NewtonianLaw(), "newtonian"
    return ForceTable.from_netcdf(inputs[0]), str(inputs[0]) if label is None else label
