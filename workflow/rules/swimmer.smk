# Swimmer sweeps (§3): W_s, P and eta over (n, B_s, a) for each sweep of the config.


rule sweep:
    input:
        [] if config["force_law"] == "newtonian" else [grids.staged(grids.TABLE)],
    output:
        grids.staged("results/sweeps/{name}.nc"),
    log:
        "logs/sweeps/{name}.log",
    params:
        sweep=lambda w: grids.sweep_spec(config, w.name),
        table_name=grids.TABLE,
    threads: 1
    wildcard_constraints:
        name="|".join(map(re.escape, config["sweeps"])) or "$^",
    script:
        "../scripts/sweep.py"
