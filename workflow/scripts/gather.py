"""Rule gather: every row record -> results/table.nc (fails naming any unconverged point)."""

import logging
from typing import TYPE_CHECKING

from vpswim.io import read_netcdf, write_netcdf_atomic
from vpswim.table import assemble_table

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
cfg = snakemake.params.table_config
records = [read_netcdf(path) for path in snakemake.input]  # one per (n, Bi) row
logging.info("assembling %d row records", len(records))
try:
    table = assemble_table(records, config=cfg, method=cfg["method"],
                           resolution=str(cfg["resolution"]))
except Exception:
    logging.exception("gather failed")
    raise
write_netcdf_atomic(table, snakemake.output[0])
logging.info("wrote %s: %s", snakemake.output[0], dict(table.sizes))
