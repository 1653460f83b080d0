"""Rule solve: one (n, Bi) row of the force table, every delta -> its NetCDF record."""

import logging
from typing import TYPE_CHECKING

from vpswim.io import write_netcdf_atomic
from vpswim.workflow.solve import solve_row

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
n, Bi = (float(snakemake.wildcards[k]) for k in ("n", "Bi"))
row = solve_row(n, Bi, snakemake.params.deltas, method=snakemake.params.method,
                resolution=snakemake.params.resolution)
write_netcdf_atomic(row, snakemake.output[0])
