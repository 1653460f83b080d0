# Run the workflow on a SLURM cluster with snakemake-executor-plugin-slurm:
#
#   pip install -e '.[slurm]'          # vpswim + snakemake-executor-plugin-slurm 2.8.0
#   snakemake --workflow-profile profiles/slurm                              # everything
#   snakemake --workflow-profile profiles/slurm --configfile config/coarse.yaml  # smoke run
#
# Pass it as --workflow-profile: that replaces profiles/default (2 local cores), which
# Snakemake would otherwise load on top of a --profile. A site-wide --profile (account,
# partition) can still be given too; keys set here win.
# Snakemake itself stays on the login node: it submits the solves, runs the cheap rules
# (gather, sweep, figure, validation: `localrules:` in the Snakefile) and polls SLURM.
# docs/cluster.md explains every choice below and how the resources were sized.
executor: slurm
jobs: 100                  # SLURM jobs queued or running at once
scheduler: greedy          # the ilp scheduler takes minutes on thousands of solve jobs
scheduler-subsample: 100   # score 100 random ready jobs, not all ~4,000 (profiles/default)
printshellcmds: true
show-failed-logs: true
keep-going: true           # a failed point does not stop the other solves; gather names it
latency-wait: 60           # seconds to wait for outputs to appear on a shared file system
# Same rerun policy as profiles/default: a killed run resumes without re-solving finished
# points; editing a script's comment does not re-solve the table.
rerun-triggers: [mtime, params, input]
rerun-incomplete: true
# A job that hit its time limit is resubmitted once with twice the runtime (`attempt` below).
retries: 1

# Status polling. squeue rather than sacct: it works without SLURM accounting (slurmdbd);
# sacct on such a cluster polls forever and ignores SIGTERM. The plugin still switches to
# sacct if the cluster's MinJobAge (how long squeue shows finished jobs; default 300 s) is
# below 3 x the first check's delay, so keep init seconds at MinJobAge / 3 or less.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 2

# Batching: every solve job is one (n, Bi) row of the table, all its deltas one after the
# other (coarse: ~6 points, 2-10 s; default: ~30 points, 1-15 min; paper: up to ~40 min),
# so each SLURM job carries minutes of work rather than the ~5 s a single point would be.
# Each point keeps its own cached record (results/points/), so a resubmitted row only
# solves what it lacks. The local rules run on the submit host, one at a time:
cores: 1

# Resources, sized from the solve rule's benchmark files
# (results/benchmarks/solve/**/*.tsv: columns s and max_rss); see docs/cluster.md.
# runtime is in minutes, mem_mb in MB; the defaults cover every rule not listed.
default-resources:
  runtime: 15
  mem_mb: 2000
  cpus_per_task: 1
  # Site knobs. Uncomment and set for your cluster (or keep a copy of this profile):
  # slurm_partition: compute   # the partition; unset: the cluster's default partition
  # slurm_account: myproject   # the account to charge; unset: the plugin guesses one
set-resources:
  solve:                   # per row of ~30 points: default 1-15 min, 160 MB; paper <= 40 min, 380 MB
    runtime: "60 * attempt"
    mem_mb: 1500
    cpus_per_task: 1
  fields:                  # figure 9's full-field solves at n = 1, Bi = 1024
    runtime: "10 * attempt"
    mem_mb: 2000
    cpus_per_task: 1
