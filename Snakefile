"""Rebuild figures 2-9 of Hewitt & Balmforth (2022) from config.yaml: ``snakemake -j2``.

config -> solve (one job per (n, Bi) row of deltas) -> gather -> results/table.nc
       -> sweep -> results/sweeps/<name>.nc, fields -> results/fields/<name>.nc
       -> figure -> results/figures/fig<N>.pdf, .png

Another config replaces config.yaml entirely: ``snakemake -j2 --configfile config/coarse.yaml``.
The gather and the sweeps write to results/staged/, and rule publish copies a finished file
into results/, so a job that fails (Snakemake deletes its output) never removes a good table
or sweep. docs/reliability.md: what survives what.
"""

import re
import sys

from snakemake.utils import min_version, validate

from vpswim._checks import ParameterError
from vpswim.figures import FIGURES
from vpswim.workflow import grids
from vpswim.workflow.config import SCHEMA_PATH, check_config, read_config_file
from vpswim.workflow.heal import set_aside_bad_rows, set_aside_damaged
from vpswim.workflow.solve import settings_key

min_version("8.0")


# Each config file read strictly first: a syntax error or a key given twice names the
# file and line. (Snakemake reads a --configfile itself before this file runs, and reports
# a syntax error in it without a line; `vpswim check-config FILE` names it.)
try:
    for path in [str(p) for p in workflow.overwrite_configfiles] or ["config.yaml"]:
        read_config_file(path)
except ParameterError as exc:
    sys.exit(f"vpswim: {exc}")  # one line, before any job

if not workflow.overwrite_configfiles:

    configfile: "config.yaml"


# One-line error naming the bad key, its value and its range, before any job runs; then
# the same schema through Snakemake (which also fills in the defaults).
try:
    check_config(config)
    validate(config, str(SCHEMA_PATH))
    ROWS = grids.rows(config)
    DELTAS = grids.delta_values(config["grid"]["delta"])
    SETTINGS = settings_key(config["method"], config["resolution"])
    FIELDS = grids.field_cases(config)
    FIGURE_DATA = {k: grids.figure_data(config, FIGURES[k].INPUTS) for k in config["figures"]}
except ParameterError as exc:
    sys.exit(f"vpswim: {exc}")  # one line, before any job

# The final targets: every data file and the figures; a rule file included below may
# append its own before `rule all`.
TARGETS = grids.data_targets(config) + grids.figure_targets(config)

# Snakemake trusts any file that exists. A row file that is damaged or another row's,
# and a product or figure that is damaged, is set aside as <file>.bad first, so that
# this run makes it again. (A row of other deltas or solver settings is re-solved through
# the params of rule solve.)
if workflow.is_main_process:
    for line in [*set_aside_bad_rows(ROWS),
                 *set_aside_damaged(t for t in TARGETS if not t.startswith("results/rows/"))]:
        print(f"vpswim: {line}", file=sys.stderr)


wildcard_constraints:
    n=r"[0-9.e+-]+",
    Bi=r"[0-9.e+-]+",
    N=r"[2-9]",


# Cheap rules run where Snakemake runs, never as cluster jobs (profiles/slurm).
localrules:
    all,
    gather,
    publish,
    sweep,
    figure,
    validation,


# A copy through vpswim.io.copy_atomic in a short Python process (a `run:` block would be
# spawned as a whole Snakemake process that parses this file again: seconds per job).
COPY_ATOMIC = (f'"{sys.executable}" -c "import sys; from vpswim.io import copy_atomic; '
               'copy_atomic(*sys.argv[1:])" {input:q} {output:q}')


include: "workflow/rules/table.smk"
include: "workflow/rules/swimmer.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/optimise.smk"


# The validation report (results/validation.md, .csv) appends itself to TARGETS.
include: "workflow/rules/validation.smk"


# A gathered table or a sweep, once its job has succeeded, replaces the previous one.
rule publish:
    input:
        "results/staged/{product}",
    output:
        "results/{product}",
    log:
        "logs/publish/{product}.log",  # (nothing to log: Snakemake's own log names the copy)
    wildcard_constraints:
        product=r"table\.nc|sweeps/[^/]+\.nc",
    shell:
        COPY_ATOMIC


rule all:
    default_target: True
    input:
        TARGETS,
