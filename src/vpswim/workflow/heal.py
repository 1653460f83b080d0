"""What the Snakefile checks before it builds the DAG: every file Snakemake would trust.

Snakemake decides what to run from which files exist, their times and the params they
were made with, never from their contents. So before the DAG is built, every existing
row file is checked to be a readable row of its own (n, Bi) (:func:`set_aside_bad_rows`)
and every existing NetCDF product and figure to be intact (:func:`set_aside_damaged`);
one that fails is renamed to ``<file>.bad`` (kept for inspection, never read again) and
so becomes a missing output, which a plain run (every data file is a final target)
makes again. A row of other deltas or solver settings is not touched here: it is no
use to this config but may be to another, and Snakemake re-solves it through the
params of rule solve. So a dry run sets aside only files no config can use.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

from vpswim._checks import ParameterError
from vpswim.workflow.grids import row_path
from vpswim.workflow.solve import RecordError, read_record

#: Suffix of a file set aside because it failed its check.
SET_ASIDE = ".bad"
#: The last bytes of an intact PNG (the IEND chunk and its CRC).
_PNG_END = b"IEND\xaeB`\x82"


def _set_aside(path: Path, reason: str) -> str:
    os.replace(path, path.with_name(path.name + SET_ASIDE))
    return f"{path} set aside as {path.name + SET_ASIDE} and made again: {reason}"


def set_aside_bad_rows(rows: Iterable[tuple[float, float]]) -> list[str]:
    """Set aside every existing row file that :func:`~vpswim.workflow.solve.read_record`
    refuses as a row of its (n, Bi): unreadable, off the table schema, or another row's.

    Returns
    -------
    list of str
        One line per file set aside: its path and the reason.
    """
    out = []
    for n, Bi in rows:
        path = Path(row_path(n, Bi))
        if path.exists():
            try:
                read_record(path, n, Bi)
            except RecordError as exc:
                out.append(_set_aside(path, str(exc)))
    return out


def damage(path: str | os.PathLike) -> str | None:
    """Why the file at ``path`` is not intact, or None: a NetCDF file must be readable,
    a PDF must end with ``%%EOF`` and a PNG with its IEND chunk (a truncated one does
    not). Other files are not checked."""
    path = Path(path)
    if path.suffix == ".nc":
        from vpswim.io import read_netcdf

        try:
            read_netcdf(path)
        except ParameterError as exc:
            return str(exc)
        return None
    if path.suffix in (".pdf", ".png"):
        data = path.read_bytes()
        head, tail = (b"%PDF", b"%%EOF") if path.suffix == ".pdf" else (b"\x89PNG", _PNG_END)
        if not data.startswith(head) or tail not in data[-1024:]:
            return f"{path} is not a complete {path.suffix[1:].upper()} file"
    return None


def set_aside_damaged(paths: Iterable[str | os.PathLike]) -> list[str]:
    """Set aside every existing file of ``paths`` that is not intact (:func:`damage`).

    Returns
    -------
    list of str
        One line per file set aside: its path and the reason.
    """
    out = []
    for path in map(Path, paths):
        if path.is_file():
            reason = damage(path)
            if reason is not None:
                out.append(_set_aside(path, reason))
    return out
