"""Rule optimise: the most efficient gait at one (n, B_s) -> results/optimise/<name>.nc.

The file records the job's key (vpswim.optima), so that a run over the shipped table can be
shipped with ``vpswim optima ship``.
"""

import logging
from typing import TYPE_CHECKING

from vpswim import optima
from vpswim.io import write_netcdf_atomic
from vpswim.optimise import optimise, optimum_record
from vpswim.workflow.laws import job_force_law

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
case = snakemake.params.case
law, label = job_force_law(case["force_law"], snakemake.input)
logging.info("optimise %s: n = %g, B_s = %g, force law %s", snakemake.wildcards.name,
             case["n"], case["B_s"], label)
opt = optimise(case["n"], case["B_s"], law, modes=case["modes"],
               rho=case["min_curvature_radius"],
               wavelength_over_radius=case["wavelength_over_radius"], progress=logging.info)
logging.info("eta = %.6f (a = %.4f, margin over the paper's gaits %+.4f), %d solves, %.1f s, "
             "converged %s, spread %.2e", opt.eta, opt.a, opt.margin, opt.solves, opt.seconds,
             opt.converged, opt.spread)
fingerprint = ("newtonian" if case["force_law"] == "newtonian"
               else optima.table_fingerprint(law.ds))
record = optimum_record(opt, force_law=label, config=case)
record.attrs.update({"table_fingerprint": fingerprint,
                     "optimiser_revision": optima.optimiser_revision()})
write_netcdf_atomic(record, snakemake.output[0])
