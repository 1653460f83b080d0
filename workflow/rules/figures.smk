# Figures 2-9: each module of vpswim.figures reads the data keys of its INPUTS.


rule figure:
    input:
        lambda w: list(FIGURE_DATA[int(w.N)].values()),
    output:
        pdf="results/figures/fig{N}.pdf",
        png="results/figures/fig{N}.png",
    log:
        "logs/figures/fig{N}.log",
    params:
        data_keys=lambda w: list(FIGURE_DATA[int(w.N)]),
        options=lambda w: config["figure_options"].get(f"fig{w.N}", {}),
    threads: 1
    script:
        "../scripts/figure.py"
