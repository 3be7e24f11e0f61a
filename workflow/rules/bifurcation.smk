"""Stage bifurcation: bifurcation diagrams with regime classification (thesis Figs.
3.10, 3.16, 3.22, 3.25, 4.12, 4.14, 4.16, 4.23, 4.26, 4.29) and the table of the
regimes the thesis names in words (results/tables/regimes.csv).

config `bifurcation` -> roll.pipeline.bifurcation -> roll.mapping.bifurcation /
roll.replication.regime_table -> results/bifurcation/*.nc -> figures and table.

* bifurcation_sweep    one diagram's sweep over a (or nu): regime, exponent, 0-1
                       statistic, impacts and stroboscopic samples per initial condition
* bifurcation_figure   the diagram (roll.plots.bifurcation)
* regime_claims        every regime claim of roll.replication.regime_table classified
* regime_table         the claims as CSV: regimes found, does the thesis's occur

Without a `bifurcation` section nothing is added.
"""
from roll.pipeline import bifurcation as BIFP  # noqa: E402

BIF = config.get("bifurcation")
DIAGRAMS = BIF["diagrams"] if BIF else {}
check_config(BIFP.check, config)
BIFURCATION_TARGETS = BIFP.targets(config)


rule bifurcation_sweep:
    """Classify the grazing-orbit sample at every value of one diagram's sweep."""
    input:
        lib=lib_deps("workflow/scripts/bifurcation_sweep.py"),
        kernels=KERNELS,
    output:
        "results/bifurcation/{fig}.nc",
    params:
        sweep=lambda w: BIFP.sweep_params(w.fig, BIF),
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/bifurcation/{fig}.log",
    benchmark:
        "results/benchmarks/bifurcation/{fig}.tsv"
    threads: BIF["threads"] if BIF else 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=one_of(DIAGRAMS),
    script:
        "../scripts/bifurcation_sweep.py"


rule bifurcation_figure:
    """The bifurcation diagram of one sweep, markers by regime, rollover range marked."""
    input:
        sweep="results/bifurcation/{fig}.nc",
        lib=lib_deps("workflow/scripts/bifurcation_figure.py"),
    output:
        report(
            "results/figures/{fig}.png",
            caption="../report/figure.rst",
            category=figure_category,
            subcategory=figure_subcategory,
            labels=figure_labels,
        ),
    params:
        thesis=lambda wildcards: DIAGRAMS[wildcards.fig]["thesis"],
        expect=lambda w, input: BIFP.expectations(config, [input.sweep]),
        capsize_periods=config["basins"]["periods"],
        caption=lambda w: caption_text(w.fig, BIFP.run_note(
            DIAGRAMS[w.fig], BIF, config["physics"], config["numerics"],
            config["basins"]["periods"])),
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=one_of(DIAGRAMS),
    script:
        "../scripts/bifurcation_figure.py"


rule regime_claims:
    """Classify the stated initial condition and a grazing-orbit sample of every
    regime the thesis names in words (sections 3.4.1, 4.2.2, 4.3.2)."""
    input:
        lib=lib_deps("workflow/scripts/regime_claims.py"),
        kernels=KERNELS,
    output:
        "results/bifurcation/regime_claims.nc",
    params:
        table=lambda wildcards: dict(BIF["table"]),
        classifier=lambda wildcards: dict(BIF["classifier"] or {}),
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/bifurcation/regime_claims.log",
    benchmark:
        "results/benchmarks/bifurcation/regime_claims.tsv"
    threads: BIF["threads"] if BIF else 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/regime_claims.py"


rule regime_table:
    """The regime claims as a table: regimes found, whether the thesis's occurs."""
    input:
        claims="results/bifurcation/regime_claims.nc",
        lib=lib_deps("workflow/scripts/regime_table.py"),
    output:
        "results/tables/regimes.csv",  # in the report as an HTML table (rule html_table)
    params:
        expect=lambda w, input: BIFP.expectations(config, [input.claims]),
    log:
        "results/logs/bifurcation/regime_table.log",
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/regime_table.py"
