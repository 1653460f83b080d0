"""Rule sweep: one swimmer sweep of the config -> results/staged/sweeps/<name>.nc."""

import logging
import sys
from typing import TYPE_CHECKING

from vpswim._checks import ParameterError
from vpswim.io import provenance, write_netcdf_atomic
from vpswim.swimmer import sweep
from vpswim.workflow.laws import job_force_law

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
spec = snakemake.params.sweep
try:
    law, label = job_force_law(spec["force_law"], snakemake.input, snakemake.params.table_name)
    logging.info("sweep %s: %d n x %d B_s x %d a, force law %s", snakemake.wildcards.name,
                 len(spec["n"]), len(spec["B_s"]), len(spec["a"]), label)
    ds = sweep(spec["waveform"], spec["a"], spec["n"], spec["B_s"], law,
               waveform_params=spec["waveform_params"], force_law=label, progress=False)
except ParameterError as exc:
    logging.error("sweep failed: %s", exc)
    sys.exit(f"vpswim: sweep {snakemake.wildcards.name} failed: {exc}")
ds.attrs = {**provenance(spec), **ds.attrs}
logging.info("unconverged (n, B_s, a) points: %d", int((ds["converged"] == 0).sum()))
write_netcdf_atomic(ds, snakemake.output[0])
