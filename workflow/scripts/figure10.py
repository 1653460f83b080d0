"""Rule figure10: figure 10 from the optimal gaits -> results/figures/fig10.pdf and .png."""

import logging
from typing import TYPE_CHECKING

from vpswim.figures import EXTRA_FIGURES, save
from vpswim.io import read_netcdf

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
data = {key: read_netcdf(path) for key, path in zip(snakemake.params.data_keys, snakemake.input,
                                                     strict=True)}
logging.info("figure 10 from %s", sorted(data))
save(EXTRA_FIGURES[10].make(data, config=snakemake.params.options), snakemake.output.pdf,
     snakemake.output.png)
