"""Rule figure: figure N from its data keys -> results/figures/fig<N>.pdf and .png."""

import logging
from typing import TYPE_CHECKING

from vpswim.figures import FIGURES, save
from vpswim.io import read_netcdf

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
data = {key: read_netcdf(path) for key, path in zip(snakemake.params.data_keys, snakemake.input,
                                                     strict=True)}
logging.info("figure %s from %s", snakemake.wildcards.N, sorted(data))
fig = FIGURES[int(snakemake.wildcards.N)].make(data, config=snakemake.params.options)
save(fig, snakemake.output.pdf, snakemake.output.png)
