# Swimmer sweeps (§3): W_s, P and eta over (n, B_s, a) for each sweep of the config.


rule sweep:
    input:
        [] if config["force_law"] == "newtonian" else ["results/table.nc"],
    output:
        "results/sweeps/{name}.nc",
    log:
        "logs/sweeps/{name}.log",
    params:
        sweep=lambda w: wc.sweep_spec(config, w.name),
    threads: 1
    wildcard_constraints:
        name="|".join(map(re.escape, config["sweeps"])) or "$^",
    script:
        "../scripts/sweep.py"
