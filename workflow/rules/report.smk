# The HTML report, `snakemake --report results/report.html` after a run: the figures with
# their captions (workflow/report/fig<N>.rst, which list the checks of
# results/validation.csv naming the figure, with pass/fail), the validation table and the
# force table's provenance (results/report/*.html), in the categories cylinder, swimmer
# and validation.

from vpswim import htmlreport


report: "../report/workflow.rst"


# Every figure among the targets, the paper's and any later ones (figure 10, optimise.smk).
FIGURE_NUMBERS = sorted(int(t[len("results/figures/fig"):-len(".png")]) for t in TARGETS
                        if t.startswith("results/figures/fig") and t.endswith(".png"))


rule report_pages:
    input:
        figures=[
            report(
                f"results/figures/fig{k}.png",
                caption=f"../report/fig{k}.rst",
                category=htmlreport.CATEGORY[k],
            )
            for k in FIGURE_NUMBERS
        ],
        table="results/table.nc",
        validation="results/validation.csv",
    output:
        validation=report(
            "results/report/validation.html",
            caption="../report/validation.rst",
            category="validation",
        ),
        provenance=report(
            "results/report/provenance.html",
            caption="../report/provenance.rst",
            category="validation",
        ),
    log:
        "logs/report_pages.log",
    params:
        # read when the captions are rendered; not a rerun trigger (not a plain value)
        checks=htmlreport.ValidationResults("results/validation.csv"),
    threads: 1
    script:
        "../scripts/report_pages.py"


TARGETS += ["results/report/validation.html", "results/report/provenance.html"]
