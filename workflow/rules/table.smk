# The force table (§2.1): one solve job per (n, Bi) row of the table, every delta of the
# grid; each point's record is also cached on its own (vpswim.workflow.solve.solve_row), so a
# row that gains a delta solves only that point and a killed job keeps its finished
# points. Rows, not points, are the jobs: Snakemake's own cost per job (~1 s here, plus
# the scheduler's) would otherwise be a third of the default table's run time.
# Then the gather into results/staged/table.nc (published as results/table.nc), and the
# full-field solves of figure 9. With `table: shipped` the staged table is the table
# shipped with vpswim instead: no solves.

from vpswim import shipped


rule solve:
    output:
        "results/rows/n{n}/Bi{Bi}.nc",
    log:
        "logs/solve/n{n}/Bi{Bi}.log",
    benchmark:
        "results/benchmarks/solve/n{n}/Bi{Bi}.tsv"
    params:
        deltas=DELTAS,
        method=config["method"],
        resolution=config["resolution"],
        # the cache key, solver source revision included: a row solved by other code or
        # settings is solved again (its points too, as they carry the same key)
        settings=SETTINGS,
    threads: 1
    script:
        "../scripts/solve.py"


if config["table"] == "build":

    rule gather:
        input:
            [grids.row_path(*row) for row in ROWS],
        output:
            grids.staged(grids.TABLE),
        log:
            "logs/gather.log",
        params:
            rows=ROWS,
            deltas=DELTAS,
            table_config=grids.table_config(config),
        threads: 1
        script:
            "../scripts/gather.py"

else:  # table: shipped -- no solves: the table shipped with vpswim (vpswim.shipped)
    try:
        SHIPPED = str(shipped.require_shipped("config key table is 'shipped'"))
    except ParameterError as exc:
        sys.exit(f"vpswim: {exc}")  # one line, before any job

    rule shipped_table:
        input:
            SHIPPED,
        output:
            grids.staged(grids.TABLE),
        log:
            "logs/shipped_table.log",
        threads: 1
        script:
            "../scripts/shipped_table.py"


rule fields:
    output:
        "results/fields/{name}.nc",
    log:
        "logs/fields/{name}.log",
    params:
        point=lambda w: FIELDS[w.name],
        method=config["method"],
        resolution=config["fields"].get("resolution", config["resolution"]),
    threads: 1
    # first among ready jobs: they need no table, and left to the end (as the greedy
    # scheduler left them) they and figure 9 were the quick path's serial tail
    priority: 1
    wildcard_constraints:
        name="|".join(map(re.escape, FIELDS)) or "$^",
    script:
        "../scripts/fields.py"
