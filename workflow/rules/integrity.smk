"""Stage integrity: beyond the thesis's S_f (issue 18) - attractor-resolved basins,
the attractors continued over a (and nu), the dynamical integrity measures (GIM,
IIM, LIM, IF, Dover cliff), fractal-boundary measures, and their convergence.

config `integrity` -> roll.pipeline.integrity -> roll.mapping.profiles /
roll.mapping.integrity_study -> results/integrity/*.nc -> figures and table.

* integrity_sweep    one continuation over a (or nu): attractors, basins, integrity measures
* integrity_study    the run-length or the grid-resolution study
* integrity_figure   one figure of the stage (roll.plots.integrity)
* integrity_table    results/tables/integrity.csv: per continuation the Dover cliff,
                     full erosion, re-emergence and label stability

Without an `integrity` section nothing is added.
"""
from roll.pipeline import integrity as INTP  # noqa: E402

INT = config.get("integrity")
INT_CASES = INTP.cases(INT) if INT else {}
INT_FIGURES = (INT or {}).get("figures") or {}
check_config(INTP.check, config)
INTEGRITY_TARGETS = INTP.targets(config)


rule integrity_sweep:
    """Continue the attractors of one case over its parameter and measure each basin."""
    input:
        lib=lib_deps("workflow/scripts/integrity_sweep.py"),
        kernels=KERNELS,
    output:
        "results/integrity/{case}.nc",
    params:
        run=lambda w: INTP.sweep_run(INT, w.case),
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/integrity/{case}.log",
    benchmark:
        "results/benchmarks/integrity/{case}.tsv"
    threads: INT["threads"] if INT else 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        case=one_of(INT_CASES),
    script:
        "../scripts/integrity_sweep.py"


rule integrity_study:
    """The run-length or grid-resolution convergence of the attractors and measures."""
    input:
        lib=lib_deps("workflow/scripts/integrity_study.py"),
        kernels=KERNELS,
    output:
        "results/integrity/{study}.nc",
    params:
        run=lambda w: INTP.study_run(INT, w.study),
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/integrity/{study}.log",
    benchmark:
        "results/benchmarks/integrity/{study}.tsv"
    threads: INT["threads"] if INT else 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        study="run_length|resolution",
    script:
        "../scripts/integrity_study.py"


rule integrity_figure:
    """One figure of the integrity stage."""
    input:
        data=lambda w: INTP.figure_inputs(config, w.fig),
        claims=str(REPO / "docs" / "claims.yaml"),
        lib=lib_deps("workflow/scripts/integrity_figure.py"),
    output:
        report(
            "results/figures/{fig}.png",
            caption="../report/figure.rst",
            category=figure_category,
            subcategory=figure_subcategory,
            labels=figure_labels,
        ),
    params:
        figure=lambda w: dict(INT_FIGURES[w.fig]),
        expect=lambda w, input: INTP.expectations(config, input.data),
        caption=lambda w: caption_text(w.fig, INTP.run_note(INT, config["physics"], config["numerics"])),
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=one_of(INT_FIGURES),
    script:
        "../scripts/integrity_figure.py"


rule integrity_table:
    """Per continuation: Dover cliff, full erosion, re-emergence, label stability."""
    input:
        data=INTP.table_inputs(config) if INT else [],
        lib=lib_deps("workflow/scripts/integrity_table.py"),
    output:
        INTP.TABLE,  # in the report as an HTML table (rule html_table)
    params:
        expect=lambda w, input: INTP.expectations(config, input.data),
    log:
        "results/logs/integrity/integrity_table.log",
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/integrity_table.py"
