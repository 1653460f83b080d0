"""What the Snakemake workflow runs, one job per module.

* :mod:`vpswim.workflow.config`: reading and validating a config file against the schema
  shipped beside it (``config.schema.yaml``), one line per bad value;
* :mod:`vpswim.workflow.grids`: expanding the checked config into value lists, points,
  file paths and targets;
* :mod:`vpswim.workflow.solve`: the solve rule's work, a row of the force table over a
  verified per-point cache, each point retried once one preset finer.
"""
