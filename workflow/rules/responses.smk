"""Stage responses: one trajectory per simulation case (shared by every figure that
needs it), the regime searches of the panels the thesis gives only a regime for,
and the figures drawn from simulations (thesis Secs. 3.4, 4.2-4.4).

config `figures` (kinds time_history, fft, phase, poincare, combined, overlay) ->
roll.pipeline.responses -> results/search/*.nc, results/sims/*.nc -> figures and
results/tables/panel_search.csv.

* simulate             integrate one overlay case from its initial condition
                       (see roll.pipeline.responses.case_name)
* simulate_settled     classify one case's initial condition and record the settled
                       window the classifier classified (roll.mapping.records)
* panel_search         find the initial condition of a panel with a target regime
* simulate_searched    the settled record of a searched panel's chosen initial condition
* panel_search_table   the outcome of every regime search
* response_figure      any response figure of the config
"""
from roll.pipeline import responses as R  # noqa: E402

check_config(R.check, config)
RESPONSES = R.plan(config)
RESPONSE_TARGETS = R.targets(config)


rule simulate:
    """Integrate one overlay case of the config from its initial condition (see
    roll.pipeline.responses.case_name for the name)."""
    input:
        lib=lib_deps("workflow/scripts/simulate.py"),
    output:
        "results/sims/{case}.nc",
    params:
        case=lambda w: RESPONSES.case(w.case),
    log:
        "results/logs/simulate/{case}.log",
    benchmark:
        "results/benchmarks/simulate/{case}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        case=one_of(RESPONSES.cases),
    script:
        "../scripts/simulate.py"


rule simulate_settled:
    """Classify one case's initial condition and record periods forcing periods from
    the classifier's settling time on (the window the row's regime names)."""
    input:
        lib=lib_deps("workflow/scripts/simulate_settled.py"),
        kernels=KERNELS,
    output:
        "results/sims/{case}.nc",
    params:
        case=lambda w: RESPONSES.case(w.case),
    log:
        "results/logs/simulate/{case}.log",
    benchmark:
        "results/benchmarks/simulate/{case}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        case=one_of(RESPONSES.settled_cases),
    script:
        "../scripts/simulate_settled.py"


rule panel_search:
    """Classify the seeded grazing-orbit sample at one panel's (model, nu, a, e) and
    pick the first initial condition with the panel's target regime."""
    input:
        lib=lib_deps("workflow/scripts/panel_search.py"),
        kernels=KERNELS,
    output:
        "results/search/{search}.nc",
    params:
        case=lambda w: RESPONSES.searches[w.search],
    log:
        "results/logs/search/{search}.log",
    benchmark:
        "results/benchmarks/search/{search}.tsv"
    threads: config["panel_search"]["threads"]
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        search=one_of(RESPONSES.searches),
    script:
        "../scripts/panel_search.py"


rule simulate_searched:
    """The settled record of a searched panel: its chosen initial condition classified
    again (the search's settings; checked against the search) and recorded from the
    classifier's settling time on."""
    input:
        search=lambda w: "results/search/{}.nc".format(
            R.search_name(RESPONSES.search_cases[w.case])),
        lib=lib_deps("workflow/scripts/simulate_searched.py"),
    output:
        "results/sims/{case}.nc",
    params:
        case=lambda w: RESPONSES.case(w.case),
        expect=lambda w, input: R.expectations(RESPONSES, [input.search]),
    log:
        "results/logs/simulate/{case}.log",
    benchmark:
        "results/benchmarks/simulate/{case}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        case=one_of(RESPONSES.search_cases),
    script:
        "../scripts/simulate_searched.py"


rule panel_search_table:
    """The outcome of every regime search: target, found or not, the initial
    condition chosen and the regimes the candidates showed."""
    input:
        searches=expand("results/search/{search}.nc", search=sorted(RESPONSES.searches)),
        lib=lib_deps("workflow/scripts/panel_search_table.py"),
    output:
        "results/tables/panel_search.csv",  # in the report as an HTML table (rule html_table)
    params:
        expect=lambda w, input: R.expectations(RESPONSES, input.searches),
    log:
        "results/logs/tables/panel_search.log",
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/panel_search_table.py"


rule response_figure:
    """Panels of the figure's simulations (kinds time_history, fft, phase, poincare)."""
    input:
        sims=lambda w: [f"results/sims/{n}.nc" for n in RESPONSES.by_figure[w.fig]],
        lib=lib_deps("workflow/scripts/response_figure.py"),
    output:
        report(
            "results/figures/{fig}.png",
            caption="../report/figure.rst",
            category=figure_category,
            subcategory=figure_subcategory,
            labels=figure_labels,
        ),
    params:
        figure=figure_entry,
        caption=lambda w: caption_text(
            w.fig, R.run_note(FIGURES[w.fig], config["physics"], config["numerics"])),
        expect=lambda w, input: R.expectations(RESPONSES, input.sims),
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=figures_of_kind(*R.KINDS),
    script:
        "../scripts/response_figure.py"
