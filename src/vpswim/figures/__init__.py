"""Figures 2–9 of the paper, each a pure function of Datasets; figure 10 beyond it.

``FIGURES[k]`` is the module of figure k; it lists the data keys it reads in
``INPUTS`` (``"table"``, ``"sweep_<name>"``, ``"fields_<name>"``; a trailing ``*``
means every key with that prefix) and builds the figure with
``make(data, config=None) -> matplotlib.figure.Figure``. :func:`save` writes it.
``EXTRA_FIGURES[10]`` (the optimal gait, :mod:`vpswim.optimise`) has the same interface
and its own rule (workflow/rules/optimise.smk).
"""

from __future__ import annotations

import os
from pathlib import Path
from types import ModuleType

from matplotlib.figure import Figure

from vpswim.figures import fig2, fig3, fig4, fig5, fig6, fig7, fig8, fig9, fig10
from vpswim.figures._data import MissingInputError
from vpswim.io import atomic_path

FIGURES: dict[int, ModuleType] = {
    2: fig2, 3: fig3, 4: fig4, 5: fig5, 6: fig6, 7: fig7, 8: fig8, 9: fig9,
}
#: Figures beyond the paper, drawn from results/optimise/*.nc.
EXTRA_FIGURES: dict[int, ModuleType] = {10: fig10}

#: Resolution of the PNG copies.
PNG_DPI = 200

__all__ = ["FIGURES", "EXTRA_FIGURES", "MissingInputError", "PNG_DPI", "save"]


def save(
    fig: Figure, pdf_path: str | os.PathLike, png_path: str | os.PathLike | None = None
) -> None:
    """Write ``fig`` as a PDF (and a PNG at :data:`PNG_DPI`), each atomically.

    Each file is written through :func:`vpswim.io.atomic_path` (a temporary file renamed
    into place, with the usual permissions), so an interrupted run never leaves a
    half-written figure.
    """
    _atomic_savefig(fig, Path(pdf_path), "pdf")
    if png_path is not None:
        _atomic_savefig(fig, Path(png_path), "png")


def _atomic_savefig(fig: Figure, path: Path, fmt: str) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=fmt, dpi=PNG_DPI)
