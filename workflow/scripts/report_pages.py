"""Rule report_pages: the validation table and the table's provenance as HTML pages."""

import logging
from typing import TYPE_CHECKING

from vpswim.htmlreport import ValidationResults, provenance_page, validation_page
from vpswim.io import read_netcdf
from vpswim.shipped import provenance_summary
from vpswim.validation import write_text_atomic

if TYPE_CHECKING:
    from snakemake.iocontainers import snakemake

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
checks = ValidationResults(snakemake.input.validation)
write_text_atomic(validation_page(checks), snakemake.output.validation)
summary = provenance_summary(read_netcdf(snakemake.input.table))
write_text_atomic(provenance_page(summary), snakemake.output.provenance)
logging.info("validation %s; table %s", checks.summary(), summary)
