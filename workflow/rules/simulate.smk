"""Stage: one trajectory per simulation case (shared by every figure that needs it)."""


rule simulate:
    """Integrate one case of the config (see roll.pipeline.figures.case_name for the name)."""
    input:
        lib=lib_deps("workflow/scripts/simulate.py"),
    output:
        "results/sims/{case}.nc",
    params:
        case=case_params,
    log:
        "results/logs/simulate/{case}.log",
    benchmark:
        "results/benchmarks/simulate/{case}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        case=case_constraint(),
    script:
        "../scripts/simulate.py"


rule panel_search:
    """Classify the seeded grazing-orbit sample at one panel's (model, nu, a, e) and
    pick the first initial condition with the panel's target regime."""
    input:
        lib=lib_deps("workflow/scripts/panel_search.py"),
        kernels=KERNELS,
    output:
        "results/search/{search}.nc",
    params:
        case=search_params,
    log:
        "results/logs/search/{search}.log",
    benchmark:
        "results/benchmarks/search/{search}.tsv"
    threads: config["panel_search"]["threads"]
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        search=search_constraint(),
    script:
        "../scripts/panel_search.py"


rule simulate_searched:
    """Integrate a searched panel: its chosen initial condition, settled, then the record."""
    input:
        search=case_search,
        lib=lib_deps("workflow/scripts/simulate_searched.py"),
    output:
        "results/sims/{case}.nc",
    params:
        case=case_params,
    log:
        "results/logs/simulate/{case}.log",
    benchmark:
        "results/benchmarks/simulate/{case}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        case=search_case_constraint(),
    script:
        "../scripts/simulate_searched.py"


rule panel_search_table:
    """The outcome of every regime search: target, found or not, the initial
    condition chosen and the regimes the candidates showed."""
    input:
        searches=expand("results/search/{search}.nc", search=sorted(SEARCHES)),
        lib=lib_deps("workflow/scripts/panel_search_table.py"),
    output:
        report("results/tables/panel_search.csv", caption="../report/panel_search.rst",
               category="Tables"),
    log:
        "results/logs/tables/panel_search.log",
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/panel_search_table.py"
