"""Rule gather: every row record, verified -> results/staged/table.nc.

Each row is checked to be the one asked for (readable, its (n, Bi) and every delta of the
grid, the current solver settings) before the table is assembled, and the table is checked
against its schema; any failure is one line naming the row or point, and the published
results/table.nc is left as it was (rule publish copies only a gather that succeeded).
"""

import logging
import sys
from typing import TYPE_CHECKING

from vpswim._checks import ParameterError
from vpswim.io import write_netcdf_atomic
from vpswim.table import assemble_table
from vpswim.workflow.solve import read_record, settings_key

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
cfg = snakemake.params.table_config
try:
    settings = settings_key(cfg["method"], cfg["resolution"])
    records = [read_record(path, n, Bi, snakemake.params.deltas, settings)
               for path, (n, Bi) in zip(snakemake.input, snakemake.params.rows, strict=True)]
    logging.info("assembling %d verified row records", len(records))
    table = assemble_table(records, config=cfg, method=cfg["method"],
                           resolution=str(cfg["resolution"]))
except ParameterError as exc:
    logging.error("gather failed: %s", exc)
    sys.exit(f"vpswim: gather failed: {exc}")
write_netcdf_atomic(table, snakemake.output[0])
logging.info("wrote %s: %s", snakemake.output[0], dict(table.sizes))
