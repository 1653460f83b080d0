# Picked up automatically by `snakemake` run from the repository root.
cores: 2
scheduler: greedy          # ilp takes minutes on thousands of solve jobs
# With ~4,000 ready solve jobs the greedy scheduler scores every one of them each time a
# job ends, which kept Snakemake's own process at 80 % of a core (py-spy: 37 % of its time
# in greedy.select_jobs). The solves are interchangeable, so score a random 100.
scheduler-subsample: 100
printshellcmds: true
keep-going: false
show-failed-logs: true
# Rerun a job when its inputs are newer, its params (the config values it uses, and for the
# solve rule the solver settings with the solver's source revision) change or its set of
# inputs changes. Not on "code": editing a script's comment must not re-solve thousands of points.
rerun-triggers: [mtime, params, input]
# A run killed at any moment (SIGKILL, power loss) resumes with plain `snakemake -j2`:
# every output is written to a temporary file and renamed, so no half-written file exists;
# a killed job is rerun; Snakemake's directory lock, which a kill leaves behind, is off.
rerun-incomplete: true
nolock: true
