"""Stage eqdamp: the equivalent viscous damping study of thesis section 4.5.

config `eqdamp` -> roll.pipeline.eqdamp -> roll.eqdamp.study -> results/eqdamp/*.nc ->
Figs. 4.35-4.54 and the table of the three errors the thesis quotes
(results/tables/eqdamp_quoted_errors.csv).

* eqdamp_zeta_check   eqs. 4.27-4.29 against a numerical energy balance (one NetCDF)
* eqdamp_compare      rk, Model 2 and eqdamp (both readings) for one run of eqdamp.runs
* eqdamp_surface      the error over (q_i, nu, e) for one e range of eqdamp.surfaces
* eqdamp_sensitivity  the three quoted errors against initial condition, record, n
* eqdamp_table        the quoted errors: thesis value against each reading
* eqdamp_impact_arc   the undamped motion against the barrier, eq. 4.19 (kind
                      impact_arc, Fig. 4.35)
* eqdamp_figure       any figure of eqdamp.figures (kinds overlay, history, energy,
                      surface, contour, impact_arc)

Without an `eqdamp` section in the config nothing is added.
"""
from roll.pipeline import eqdamp as EQ  # noqa: E402

EQDAMP = config.get("eqdamp")
if EQDAMP:
    check_config(EQ.check_block, EQDAMP, config["physics"], config["numerics"])


EQDAMP_TARGETS = EQ.targets(config)


rule eqdamp_zeta_check:
    """Eqs. 4.28-4.29 against the numerical energy balance of one impacting arc."""
    input:
        lib=lib_deps("workflow/scripts/eqdamp_zeta_check.py"),
    output:
        "results/eqdamp/zeta_eq_check.nc",
    params:
        check=config_part("eqdamp", "zeta_check"),
    log:
        "results/logs/eqdamp/zeta_eq_check.log",
    benchmark:
        "results/benchmarks/eqdamp/zeta_eq_check.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/eqdamp_zeta_check.py"


rule eqdamp_compare:
    """rk, Model 2 and eqdamp (both readings) for one run (Figs. 4.36-4.46)."""
    input:
        lib=lib_deps("workflow/scripts/eqdamp_compare.py"),
    output:
        "results/eqdamp/runs/{run}.nc",
    params:
        run=lambda w: EQ.run_args(EQDAMP, w.run),
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/eqdamp/runs/{run}.log",
    benchmark:
        "results/benchmarks/eqdamp/runs/{run}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        run=one_of(config_part("eqdamp", "runs")),
    script:
        "../scripts/eqdamp_compare.py"


rule eqdamp_surface:
    """Energy error over (q_i, nu, e) for one e range (Figs. 4.47-4.54)."""
    input:
        lib=lib_deps("workflow/scripts/eqdamp_surface.py"),
    output:
        "results/eqdamp/surface_{erange}.nc",
    params:
        surface=lambda w: EQ.surface_args(EQDAMP, w.erange),
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/eqdamp/surface_{erange}.log",
    benchmark:
        "results/benchmarks/eqdamp/surface_{erange}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        erange=one_of(config_part("eqdamp", "surfaces").get("e_ranges", {})),
    script:
        "../scripts/eqdamp_surface.py"


rule eqdamp_sensitivity:
    """The three quoted errors against initial condition, record length and n."""
    input:
        lib=lib_deps("workflow/scripts/eqdamp_sensitivity.py"),
    output:
        "results/eqdamp/sensitivity.nc",
    params:
        study=lambda w: EQ.sensitivity_args(EQDAMP),
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/eqdamp/sensitivity.log",
    benchmark:
        "results/benchmarks/eqdamp/sensitivity.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/eqdamp_sensitivity.py"


rule eqdamp_table:
    """Thesis value and reproduced value (each reading) of the three quoted errors."""
    input:
        sensitivity="results/eqdamp/sensitivity.nc",
        lib=lib_deps("workflow/scripts/eqdamp_table.py"),
    output:
        "results/tables/eqdamp_quoted_errors.csv",  # in the report: rule html_table
    params:
        expect=lambda w, input: EQ.expectations(config, [input.sensitivity]),
    log:
        "results/logs/eqdamp/table.log",
    benchmark:
        "results/benchmarks/eqdamp/table.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/eqdamp_table.py"


rule eqdamp_impact_arc:
    """Eq. 4.19 arc after arc: the undamped roll impacting the barrier (Fig. 4.35)."""
    input:
        lib=lib_deps("workflow/scripts/eqdamp_impact_arc.py"),
    output:
        "results/eqdamp/impact_arc_{fig}.nc",
    params:
        args=lambda w: EQ.impact_arc_args(EQDAMP, w.fig),
    log:
        "results/logs/eqdamp/impact_arc_{fig}.log",
    benchmark:
        "results/benchmarks/eqdamp/impact_arc_{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=one_of(EQ.impact_arc_figures(EQDAMP)),
    script:
        "../scripts/eqdamp_impact_arc.py"


rule eqdamp_figure:
    """One figure of eqdamp.figures from its run or surfaces."""
    input:
        data=lambda w: EQ.figure_inputs(EQDAMP, w.fig),
        lib=lib_deps("workflow/scripts/eqdamp_figure.py"),
    output:
        report("results/figures/{fig}.png", caption="../report/figure.rst",
               category=figure_category, subcategory=figure_subcategory, labels=figure_labels),
    params:
        figure=lambda wildcards: EQDAMP["figures"][wildcards.fig],
        caption=lambda w: caption_text(
            w.fig, EQ.run_note(EQDAMP, w.fig, config["numerics"])),
        window_periods=lambda wildcards: EQDAMP["window_periods"],
        ranges=lambda wildcards: list(EQDAMP["surfaces"]["e_ranges"]),
        expect=lambda w, input: EQ.expectations(config, input.data),
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=one_of(config_part("eqdamp", "figures")),
    script:
        "../scripts/eqdamp_figure.py"
