# The force table (§2.1): one solve job per (n, Bi, delta) point, each cached in its own
# file, gathered into results/table.nc; and the full-field solves of figure 9.


rule solve:
    output:
        "results/points/n{n}/Bi{Bi}/delta{delta}.nc",
    log:
        "logs/solve/n{n}/Bi{Bi}/delta{delta}.log",
    benchmark:
        "results/benchmarks/solve/n{n}/Bi{Bi}/delta{delta}.tsv"
    params:
        method=config["method"],
        resolution=config["resolution"],
    threads: 1
    script:
        "../scripts/solve.py"


rule gather:
    input:
        [wc.point_path(*p) for p in POINTS],
    output:
        "results/table.nc",
    log:
        "logs/gather.log",
    params:
        table_config=wc.table_config(config),
    threads: 1
    script:
        "../scripts/gather.py"


rule fields:
    output:
        "results/fields/{name}.nc",
    log:
        "logs/fields/{name}.log",
    params:
        point=lambda w: FIELDS[w.name],
        method=config["method"],
        resolution=config["resolution"],
    threads: 1
    wildcard_constraints:
        name="|".join(map(re.escape, FIELDS)) or "$^",
    script:
        "../scripts/fields.py"
