"""Rule shipped_table: the table shipped with vpswim -> results/staged/table.nc (no solves)."""

import logging
from typing import TYPE_CHECKING

from vpswim.io import read_netcdf, write_netcdf_atomic
from vpswim.shipped import provenance_summary
from vpswim.table import validate_table

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
table = read_netcdf(snakemake.input[0])
validate_table(table)
for key, value in provenance_summary(table).items():
    logging.info("shipped table %s: %s", key, value)
write_netcdf_atomic(table, snakemake.output[0])
