"""Stage report: the replication report - every claim of the registry
(docs/claims.yaml) beside the value the pipeline reproduces
(results/report/claims.csv and claims.md).

* claims       evaluate the registry against the datasets and tables; also the
               report's claims table (claims.html) and the landing page's summary
               (claims_summary.rst, included by workflow/report/workflow.rst)
* figure_list  every thesis figure of chapters 3-5: drawn by which figure entry, or
               why not (docs/figures_not_regenerated.yaml), as
               results/tables/thesis_figures.csv (the thesis study only)
* html_table   every CSV table of results/tables/ as an HTML table, shown inline in
               the report (results/tables/<table>.html)

Included after the stages whose files the registry reads; a claim whose input
this configuration does not make is reported "not computable".  Where each
output sits in the report (category, subcategory): roll.pipeline.report (RP,
imported by common.smk for its report helpers).
"""
import roll.replication.claims as CL  # noqa: E402

CLAIMS_REGISTRY = str(REPO / "docs" / "claims.yaml")  # absolute: any working directory
CLAIMS = CL.load_registry(CLAIMS_REGISTRY)
#: Every dataset and table of the stages the registry reads, for this configuration.
CLAIM_SOURCES = set(BF.datasets(config) + BASIN_TARGETS + EQDAMP_TARGETS + EXPERIMENT_TARGETS
                    + BIFURCATION_TARGETS + RESPONSE_TARGETS
                    + (INTP.table_inputs(config) if INT else [])
                    + [f"results/bifurcation/{fig}.nc" for fig in DIAGRAMS]
                    + (["results/experiment/free_decay.nc"] if config.get("experiment") else []))
#: The registry's inputs that this configuration produces (the others make their
#: claims "not computable" in the report, and say so).
CLAIM_INPUTS = [p for p in CL.inputs_of(CLAIMS) if p in CLAIM_SOURCES]
#: The claims compare with the thesis: its study only.
CLAIMS_TARGETS = ["results/report/claims.csv", "results/report/claims.md",
                  "results/report/claims.html", "results/report/claims_summary.rst"]
#: The table of the thesis's figures (drawn, or why not): the thesis study only.
FIGURE_LIST_TARGETS = [RP.FIGURE_TABLE] if THESIS else []
#: Every CSV table of the stages, as an HTML table for the report.
TABLE_TARGETS = RP.table_targets(UNPERTURBED_TARGETS + RESPONSE_TARGETS + BASIN_TARGETS
                                 + BIFURCATION_TARGETS + EQDAMP_TARGETS + EXPERIMENT_TARGETS
                                 + INTEGRITY_TARGETS + FIGURE_LIST_TARGETS)
REPORT_TARGETS = (CLAIMS_TARGETS if THESIS else []) + FIGURE_LIST_TARGETS + TABLE_TARGETS


rule claims:
    """Evaluate docs/claims.yaml against the datasets and tables."""
    input:
        registry=CLAIMS_REGISTRY,
        data=CLAIM_INPUTS,
        lib=lib_deps("workflow/scripts/claims.py"),
    params:
        expect=lambda w, input: {
            **BF.expectations(config, BASIN_PLAN, [p for p in input.data if p.endswith(".nc")
                                                   and p.split("/")[1] in BF.NEEDED]),
            **BIFP.expectations(config, input.data), **EQ.expectations(config, input.data),
            **EXP.expectations(config, input.data), **INTP.expectations(config, input.data)},
    output:
        csv="results/report/claims.csv",
        md="results/report/claims.md",
        html=report("results/report/claims.html", caption="../report/claims.rst",
                    category="Claims", subcategory="Thesis chapters 3-5",
                    labels={"table": "claims"}),
        summary="results/report/claims_summary.rst",
    log:
        "results/logs/report/claims.log",
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/claims.py"


rule figure_list:
    """Every thesis figure of chapters 3-5: the figure that draws it, or why none does."""
    input:
        registry=str(REPO / RP.FIGURE_REGISTRY),
        captions=[str(CAPTION_DIR / f"{name}.rst") for _, name in CFG.caption_figures(config)
                  if (CAPTION_DIR / f"{name}.rst").is_file()],
        lib=lib_deps("workflow/scripts/figure_list.py"),
    output:
        RP.FIGURE_TABLE,  # in the report: rule html_table
    params:
        figures=RP.drawn_figures(config, CAPTION_DIR),
    log:
        "results/logs/report/figure_list.log",
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/figure_list.py"


rule html_table:
    """One CSV table of results/tables/ as an HTML table, shown inline in the report."""
    input:
        csv="results/tables/{table}.csv",
        lib=lib_deps("workflow/scripts/html_table.py"),
    output:
        report(RP.TABLE_HTML, caption="../report/table.rst", category=RP.table_category(config),
               subcategory=table_subcategory, labels=table_labels),
    params:
        title=lambda w: f"{w.table}.csv",
        caption=lambda w: RP.table_caption(CAPTION_DIR, w.table),
    log:
        "results/logs/tables/html_{table}.log",
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/html_table.py"
