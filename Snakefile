"""Rebuild figures 2-9 of Hewitt & Balmforth (2022) from config.yaml: ``snakemake -j2``.

config -> solve (one job per (n, Bi) row of deltas) -> gather (results/table.nc)
       -> sweep (results/sweeps/<name>.nc), fields (results/fields/<name>.nc)
       -> figure (results/figures/fig<N>.pdf, .png)

Another config replaces config.yaml entirely: ``snakemake -j2 --configfile config/coarse.yaml``.
"""

import re
from pathlib import Path

from snakemake.utils import min_version, validate

from vpswim import workflow_config as wc
from vpswim.figures import FIGURES

min_version("8.0")


if not workflow.overwrite_configfiles:

    configfile: "config.yaml"


SCHEMA = "workflow/schemas/config.schema.yaml"
# One-line error naming the bad key and its range, before any job runs; then the same
# schema through Snakemake (which also fills in the defaults).
wc.check_config(config, Path(workflow.basedir, SCHEMA))
validate(config, SCHEMA)

ROWS = wc.rows(config)
FIELDS = wc.field_cases(config)
FIGURE_DATA = {k: wc.figure_data(config, FIGURES[k].INPUTS) for k in config["figures"]}

# The final targets; a rule file included below may append its own before `rule all`.
TARGETS = wc.figure_targets(config)


wildcard_constraints:
    n=r"[0-9.e+-]+",
    Bi=r"[0-9.e+-]+",
    N=r"[2-9]",


# Cheap rules run where Snakemake runs, never as cluster jobs (profiles/slurm).
localrules:
    all,
    gather,
    sweep,
    figure,
    validation,


include: "workflow/rules/table.smk"
include: "workflow/rules/swimmer.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/optimise.smk"


# The validation report (results/validation.md, .csv) appends itself to TARGETS.
include: "workflow/rules/validation.smk"


rule all:
    default_target: True
    input:
        TARGETS,
