"""Stage report: the replication report - every claim of the registry
(docs/claims.yaml) beside the value the pipeline reproduces
(results/report/claims.csv and claims.md).

* claims   evaluate the registry against the datasets and tables

Included after the stages whose files the registry reads; a claim whose input
this configuration does not make is reported "not computable".
"""
import roll.replication.claims as CL  # noqa: E402

CLAIMS_REGISTRY = str(REPO / "docs" / "claims.yaml")  # absolute: any working directory
CLAIMS = CL.load_registry(CLAIMS_REGISTRY)
#: Every dataset and table of the stages the registry reads, for this configuration.
CLAIM_SOURCES = set(BF.datasets(config) + BASIN_TARGETS + EQDAMP_TARGETS + EXPERIMENT_TARGETS
                    + BIFURCATION_TARGETS + RESPONSE_TARGETS)
#: The registry's inputs that this configuration produces (the others make their
#: claims "not computable" in the report, and say so).
CLAIM_INPUTS = [p for p in CL.inputs_of(CLAIMS) if p in CLAIM_SOURCES]
#: The claims compare with the thesis: its study only.
REPORT_TARGETS = ["results/report/claims.csv", "results/report/claims.md"] if THESIS else []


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
            **EXP.expectations(config, input.data)},
    output:
        csv="results/report/claims.csv",
        md=report("results/report/claims.md", caption="../report/claims.rst", category="Claims"),
    log:
        "results/logs/report/claims.log",
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/claims.py"
