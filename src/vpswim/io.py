"""NetCDF input/output that survives crashes, and provenance attributes.

NetCDF files are read into xarray Datasets (:func:`read_netcdf`), or, where only arrays
are needed and xarray's import would dominate the run (the swimmer's force table), into
plain :class:`Variables` (:func:`read_netcdf_variables`, with netCDF4).

Every file the package or the workflow writes goes through :func:`atomic_path`
(NetCDF: :func:`write_netcdf_atomic`, text: :func:`write_text_atomic`, figures:
:func:`vpswim.figures.save`): the data are written to a hidden temporary file in
the destination folder, flushed to disk and renamed into place, so a run killed
at any moment leaves either the old file or the complete new one, never a
half-written one. (A hard kill may leave a ``.{name}.*.tmp`` file behind; it is
never mistaken for an output.) Files get the usual permissions (0666 less the
umask), so a shared results folder stays readable to the group.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import subprocess
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from datetime import UTC, datetime
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

import numpy as np

from vpswim._checks import ParameterError

if TYPE_CHECKING:
    import xarray as xr

T = TypeVar("T")


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; once the block ends, move it into place.

    The destination folder is created if needed. The temporary file gets the
    permissions a plain ``open`` would give (0666 less the umask, not ``mkstemp``'s
    0600), is flushed to disk and renamed over ``path`` (:func:`os.replace`). If the
    block raises, the temporary file is removed and an existing ``path`` is left
    untouched.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        yield tmp
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    _fsync_dir(path.parent)


def write_netcdf_atomic(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    """Write ``ds`` to ``path`` atomically (:func:`atomic_path`); return the path."""
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp)
    return Path(path)


def write_text_atomic(text: str, path: str | os.PathLike) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically (:func:`atomic_path`); return the path."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return Path(path)


def copy_atomic(source: str | os.PathLike, path: str | os.PathLike) -> Path:
    """Copy the file ``source`` to ``path`` atomically (:func:`atomic_path`); return the path."""
    with atomic_path(path) as tmp:
        shutil.copyfile(source, tmp)
    return Path(path)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync_dir(folder: Path) -> None:
    """Flush a rename to disk (POSIX); a no-op where folders cannot be opened."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def read_netcdf(path: str | os.PathLike) -> xr.Dataset:
    """Load a NetCDF file fully into memory and close it.

    Raises
    ------
    ParameterError
        If the file is missing or is not a readable NetCDF file (one line).
    """
    import xarray as xr

    def load(p: Path) -> xr.Dataset:
        with xr.open_dataset(p) as ds:
            return ds.load()

    return _read(path, load)


@dataclass(frozen=True)
class Variable:
    """A NetCDF variable's dimension names and values."""

    dims: tuple[str, ...]
    values: np.ndarray


@dataclass(frozen=True)
class Variables:
    """The variables of a NetCDF file, read without xarray.

    What :class:`vpswim.table.ForceTable` and :func:`vpswim.table.validate_table` read of a
    Dataset: ``ds.variables[name]`` and ``ds[name]``, each with ``dims`` and ``values``.
    """

    variables: dict[str, Variable]

    def __getitem__(self, name: str) -> Variable:
        return self.variables[name]


def read_netcdf_variables(path: str | os.PathLike) -> Variables:
    """Read every variable of a NetCDF file with netCDF4 (not its attributes).

    netCDF4 applies scale factors and offsets and masks fill values, which become NaN (in
    a float array), as they do in :func:`read_netcdf`.

    Raises
    ------
    ParameterError
        As :func:`read_netcdf`.
    """
    import netCDF4

    def load(p: Path) -> Variables:
        with netCDF4.Dataset(p) as nc:
            return Variables({name: Variable(tuple(var.dimensions), _decoded(var[...]))
                              for name, var in nc.variables.items()})

    return _read(path, load)


def _decoded(data: np.ndarray) -> np.ndarray:
    """netCDF4's values of a variable with its masked (fill) entries as NaN."""
    if not np.ma.is_masked(data):
        return np.ma.getdata(data)
    return np.ma.filled(data.astype(float), np.nan)


def _read(path: str | os.PathLike, load: Callable[[Path], T]) -> T:
    """``load(path)``, its failures as one-line :class:`ParameterError` messages."""
    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"NetCDF file {str(path)!r} does not exist")
    try:
        return load(path)
    except Exception as exc:  # netCDF4/HDF5 raise assorted types for corrupt files
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ParameterError(f"NetCDF file {str(path)!r} is unreadable: {reason}") from None


def provenance(config: dict | None = None) -> dict[str, str]:
    """Global attributes recording what produced a file.

    Returns
    -------
    dict
        ``vpswim_version``; ``git_hash`` of the checkout holding the package
        (``-dirty`` appended if it has uncommitted changes; ``"unknown"``
        outside a git checkout); ``config`` as sorted JSON (``"{}"`` if None);
        ``created``, the UTC time in ISO 8601.
    """
    from vpswim import __version__

    return {
        "vpswim_version": __version__,
        "git_hash": _git_hash(Path(__file__).resolve().parent),
        "config": json.dumps(config or {}, sort_keys=True, default=str),
        "created": datetime.now(UTC).isoformat(timespec="seconds"),
    }


@lru_cache(maxsize=8)
def _git_hash(folder: Path) -> str:
    """HEAD of the git checkout containing ``folder``, or ``"unknown"`` (cached per process)."""

    def git(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            ["git", "-C", str(folder), *args], capture_output=True, text=True, timeout=10
        )

    try:
        head = git("rev-parse", "HEAD")
        if head.returncode != 0:
            return "unknown"
        dirty = git("diff", "--quiet", "HEAD", "--", ".").returncode == 1
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head.stdout.strip() + ("-dirty" if dirty else "")
