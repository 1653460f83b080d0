"""The optimal gaits shipped with vpswim: figure 10's searches over the shipped force table.

A rule ``optimise`` job (:func:`vpswim.optimise.optimise` at one (n, B_s)) takes 13-60 s, most
of the quick path's time (``snakemake -j2 --config table=shipped``). Its result is a
deterministic function of three things, which its file records as its key (:func:`job_key`):
the job's settings, the force table's values (:func:`table_fingerprint`) and the source of the
optimiser and everything it imports (:func:`optimiser_revision`). A shipped result with the
job's key is therefore the job's result, and the job copies it (:func:`find`); a job with any
other key (another config, table or code) is computed. :func:`ship` writes the shipped
results from a finished run's ``results/optimise/``; tests/test_optima.py fails when the
optimiser's code has moved from the shipped results' revision.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Mapping
from functools import cache
from pathlib import Path

import numpy as np

from vpswim._checks import ParameterError

#: Where the shipped optima live inside the package: one ``<job name>.nc`` per job.
OPTIMA = Path(__file__).resolve().parent / "data" / "optima"
#: The table variables a :class:`vpswim.table.ForceTable` reads (:func:`table_fingerprint`).
TABLE_VARIABLES = ("n", "Bi", "delta", "theta", "Fx", "Fz", "r_yield", "converged")
#: The attributes of an optimum file that make up its key besides :data:`SETTINGS`.
REVISION_ATTRS = ("table_fingerprint", "optimiser_revision")


def table_fingerprint(ds) -> str:
    """SHA-256 (16 hex digits) of the values of :data:`TABLE_VARIABLES` of a force table:
    equal for two tables that give the same force law, whatever their other attributes."""
    digest = hashlib.sha256()
    for name in TABLE_VARIABLES:
        values = np.ascontiguousarray(np.asarray(ds[name].values, dtype=float))
        digest.update(name.encode())
        digest.update(repr(values.shape).encode())
        digest.update(values.tobytes())
    return digest.hexdigest()[:16]


@cache
def optimiser_revision() -> str:
    """The :func:`vpswim.cylinder.source_revision` of :mod:`vpswim.optimise`."""
    from vpswim.cylinder import source_revision

    return source_revision("vpswim.optimise")


#: The settings in a key, as the attributes of :func:`vpswim.optimise.optimum_record` name them.
SETTINGS = {"n": float, "B_s": float, "modes": int, "rho": float,
            "wavelength_over_radius": float}


def job_key(n: float, B_s: float, modes: int, rho: float, wavelength_over_radius: float,
            table_fingerprint: str) -> dict[str, float | int | str]:
    """The key of one optimisation: its settings and the two revisions (this optimiser's)."""
    return key_of({"n": n, "B_s": B_s, "modes": modes, "rho": rho,
                   "wavelength_over_radius": wavelength_over_radius,
                   "table_fingerprint": table_fingerprint,
                   "optimiser_revision": optimiser_revision()})


def key_of(attrs: Mapping) -> dict[str, float | int | str] | None:
    """The key recorded in an optimum file's attributes (None if it records none)."""
    if not all(k in attrs for k in (*SETTINGS, *REVISION_ATTRS)):
        return None
    return {**{k: cast(attrs[k]) for k, cast in SETTINGS.items()},
            **{k: str(attrs[k]) for k in REVISION_ATTRS}}


def _attrs(path: Path) -> dict:
    import netCDF4

    with netCDF4.Dataset(path) as nc:
        return {k: nc.getncattr(k) for k in nc.ncattrs()}


def shipped_folder() -> Path:
    """:data:`OPTIMA`, or the folder the environment variable ``VPSWIM_SHIPPED_OPTIMA`` names."""
    return Path(os.environ.get("VPSWIM_SHIPPED_OPTIMA", OPTIMA))


def find(key: Mapping, shipped: Mapping[Path, dict] | None = None) -> Path | None:
    """The shipped optimum file whose key equals ``key`` (None if there is none), among
    ``shipped`` (file -> key, default: those of :func:`shipped_folder`)."""
    shipped = shipped_keys() if shipped is None else shipped
    return next((path for path, k in shipped.items() if k == dict(key)), None)


def shipped_jobs(cases: Mapping[str, Mapping], table_path: str | os.PathLike,
                 folder: str | os.PathLike | None = None) -> dict[str, Path]:
    """The jobs among ``cases`` (job name -> its settings ``n``, ``B_s``, ``modes``,
    ``min_curvature_radius``, ``wavelength_over_radius``, as the config's ``optimise:``
    section names them) whose shipped optimum over the table at ``table_path`` has their
    key; job name -> that file."""
    from vpswim.io import read_netcdf_variables

    fingerprint = table_fingerprint(read_netcdf_variables(table_path))
    shipped = shipped_keys(folder)
    out = {}
    for name, c in cases.items():
        key = job_key(c["n"], c["B_s"], c["modes"], c["min_curvature_radius"],
                      c["wavelength_over_radius"], fingerprint)
        if (path := find(key, shipped)) is not None:
            out[name] = path
    return out


def shipped_keys(folder: str | os.PathLike | None = None) -> dict[Path, dict]:
    """The key of every optimum file in ``folder`` (default :func:`shipped_folder`)."""
    folder = Path(folder) if folder is not None else shipped_folder()
    paths = sorted(folder.glob("*.nc")) if folder.is_dir() else []
    return {p: k for p in paths if (k := key_of(_attrs(p))) is not None}


def ship(source: str | os.PathLike, table, dest: str | os.PathLike | None = None
         ) -> list[Path]:
    """Copy the optimum files of a finished run (``results/optimise/``) into ``dest``
    (default :data:`OPTIMA`), replacing what was there.

    ``table`` is the force table they were computed over (a Dataset: the shipped table).
    Every file must record a key whose revisions are :func:`optimiser_revision` and the
    fingerprint of ``table``; otherwise :class:`ParameterError` names the file, and
    ``dest`` is left as it was.
    """
    from vpswim.io import copy_atomic

    files = sorted(Path(source).glob("*.nc"))
    if not files:
        raise ParameterError(f"no optimum files (*.nc) in {str(source)!r}; run the workflow's "
                             "optimise jobs first (snakemake -j2 --config table=shipped)")
    want = {"table_fingerprint": table_fingerprint(table),
            "optimiser_revision": optimiser_revision()}
    for path in files:
        key = key_of(_attrs(path))
        if key is None:
            raise ParameterError(f"{path}: records no table fingerprint and optimiser revision")
        stale = [k for k, v in want.items() if key[k] != v]
        if stale:
            raise ParameterError(f"{path}: stale {' and '.join(stale)} (not the shipped "
                                 "table's or the current optimiser's); recompute it")
    dest = Path(dest) if dest is not None else OPTIMA
    dest.mkdir(parents=True, exist_ok=True)
    keep = {p.name for p in files}
    for old in dest.glob("*.nc"):
        if old.name not in keep:
            old.unlink()
    return [copy_atomic(p, dest / p.name) for p in files]
