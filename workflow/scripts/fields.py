"""Rule fields: a full-field solve for figure 9 -> results/fields/<name>.nc."""

import logging
from typing import TYPE_CHECKING

from vpswim.io import write_netcdf_atomic
from vpswim.table import fields_record
from vpswim.workflow.solve import solve_point

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
n, Bi, delta = snakemake.params.point
sol = solve_point(n, Bi, delta, method=snakemake.params.method,
                  resolution=snakemake.params.resolution)
if not sol.converged:
    raise RuntimeError(f"field solve (n, Bi, delta) = ({n:g}, {Bi:g}, {delta:.10g}) did not "
                       f"converge: {sol.reason}")
write_netcdf_atomic(fields_record(sol), snakemake.output[0])
