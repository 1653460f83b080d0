"""Rule solve: one (n, Bi, delta) point of the force table -> its NetCDF record."""

import logging
from typing import TYPE_CHECKING

from vpswim.io import write_netcdf_atomic
from vpswim.table import point_record
from vpswim.workflow_config import solve_point

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
n, Bi, delta = (float(snakemake.wildcards[k]) for k in ("n", "Bi", "delta"))
sol = solve_point(n, Bi, delta, method=snakemake.params.method,
                  resolution=snakemake.params.resolution)
write_netcdf_atomic(point_record(sol), snakemake.output[0])
