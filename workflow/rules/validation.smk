# The paper's quantitative claims checked against the force table, the swimmer sweeps and the
# optimal gaits:
# vpswim.validation renders results/validation.md and results/validation.csv.


rule validation:
    input:
        table=grids.staged(grids.TABLE),
        sweeps=[grids.staged(f"results/sweeps/{name}.nc") for name in config["sweeps"]],
        optimised=[f"results/optimise/{name}.nc" for name in OPTIMISE],
    output:
        md="results/validation.md",
        csv="results/validation.csv",
    log:
        "logs/validation.log",
    params:
        sweep_names=list(config["sweeps"]),
        optimise_names=list(OPTIMISE),
    threads: 1
    script:
        "../scripts/validation.py"


TARGETS += ["results/validation.md", "results/validation.csv"]


# The HTML report's pages and the figures' captions.
include: "report.smk"
