"""Rule validation: the force table, sweeps and optimal gaits -> results/validation.{md,csv}."""

import logging
from typing import TYPE_CHECKING

from vpswim.io import read_netcdf, write_text_atomic
from vpswim.validation import render_csv, render_markdown, run_checks, summary

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
table = read_netcdf(snakemake.input.table)
sweeps = {name: read_netcdf(path)
          for name, path in zip(snakemake.params.sweep_names, snakemake.input.sweeps, strict=True)}
optimised = {name: read_netcdf(path) for name, path in
             zip(snakemake.params.optimise_names, snakemake.input.optimised, strict=True)}
checks = run_checks(table, sweeps, optimised)
logging.info("validation: %s", summary(checks))
provenance = {"table": "results/table.nc",
              **{f"table {k}": str(table.attrs[k]) for k in
                 ("git_hash", "method", "resolution", "created") if table.attrs.get(k)},
              "sweeps": ", ".join(sweeps) or "none"}
write_text_atomic(render_markdown(checks, provenance), snakemake.output.md)
write_text_atomic(render_csv(checks), snakemake.output.csv)
