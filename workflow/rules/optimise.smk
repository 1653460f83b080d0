# The most efficient gait per (n, B_s) (vpswim.optimise) and figure 10; appends its targets.
# With `table: shipped`, a job whose shipped optimum has its key (vpswim.optima: the job's
# settings, the shipped table's values, the optimiser's source) copies that file, in
# Snakemake's own process; every other job searches (rule optimise).

from vpswim import optima
from vpswim._checks import ParameterError


# Jobs by name, n<n>_Bs<B_s> -> (n, B_s); each n must be a row of the table.
OPTIMISE = {f"n{grids.token(n)}_Bs{grids.token(B)}": (float(n), float(B))
            for n in config.get("optimise", {}).get("n", [])
            for B in grids.unique_sorted(config["optimise"]["B_s"])}
_unknown_n = {n for n, _ in OPTIMISE.values()} - {float(n) for n in config["grid"]["n"]}
if config["force_law"] == "table" and _unknown_n:
    raise ParameterError(f"config key optimise.n has {sorted(_unknown_n)} not in grid.n "
                         f"{config['grid']['n']}")
if config["force_law"] == "newtonian" and {n for n, _ in OPTIMISE.values()} - {1.0}:
    raise ParameterError("config key optimise.n must be [1] with force_law: newtonian; got "
                         f"{config['optimise']['n']}")


# The settings of each job: its (n, B_s), the force law and the other optimise keys.
CASES = {name: {"n": n, "B_s": B, "force_law": config["force_law"],
                **{k: v for k, v in config["optimise"].items() if k not in ("n", "B_s")}}
         for name, (n, B) in OPTIMISE.items()}
SHIPPED_OPTIMA = (optima.shipped_jobs(CASES, SHIPPED)
                  if config["table"] == "shipped" and config["force_law"] == "table" else {})


localrules:
    figure10,
    optimise_shipped,


rule optimise_shipped:
    input:
        lambda w: str(SHIPPED_OPTIMA[w.name]),
    output:
        "results/optimise/{name}.nc",
    log:
        "logs/optimise/{name}.log",  # (nothing to log: Snakemake's own log names the copy)
    wildcard_constraints:
        name="|".join(map(re.escape, SHIPPED_OPTIMA)) or "$^",
    shell:
        COPY_ATOMIC


rule optimise:
    input:
        [] if config["force_law"] == "newtonian" else [grids.staged(grids.TABLE)],
    output:
        "results/optimise/{name}.nc",
    log:
        "logs/optimise/{name}.log",
    params:
        case=lambda w: CASES[w.name],
    benchmark:
        "results/benchmarks/optimise/{name}.tsv"
    threads: 1
    wildcard_constraints:
        name="|".join(map(re.escape, set(OPTIMISE) - set(SHIPPED_OPTIMA))) or "$^",
    script:
        "../scripts/optimise.py"


rule figure10:
    input:
        expand("results/optimise/{name}.nc", name=list(OPTIMISE)),
    output:
        pdf="results/figures/fig10.pdf",
        png="results/figures/fig10.png",  # flagged for the report in report.smk
    log:
        "logs/figures/fig10.log",
    params:
        data_keys=[f"optimise_{k}" for k in OPTIMISE],
        options={"shapes_B_s": config.get("optimise", {}).get("shapes_B_s", [])},
    threads: 1
    script:
        "../scripts/figure10.py"


if OPTIMISE:
    TARGETS += ["results/figures/fig10.pdf", "results/figures/fig10.png"]
