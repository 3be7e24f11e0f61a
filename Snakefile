"""roll: replication of Grace (2012), ship roll with impacts against a one-sided barrier.

    snakemake -j2 all                                  # every figure of config/config.yaml
    snakemake -j2 all --configfile config/smoke.yaml   # tiny grids
    snakemake -j2 basins                               # one stage alone (collect.smk)
    snakemake --report results/report.html             # figures with thesis captions

One file per stage in workflow/rules/ (common.smk first, collect.smk with one
target rule per stage last); each stage derives its targets from its config
section through roll.pipeline.<stage>; rule all collects them all.
"""
import os

from snakemake.utils import min_version

min_version("9.0")


# Absolute, so that `snakemake -d OTHER_DIR` (and a study's own folder) find it.
configfile: os.path.join(workflow.basedir, "config", "config.yaml")


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/kernels.smk"
include: "workflow/rules/unperturbed.smk"
include: "workflow/rules/responses.smk"
include: "workflow/rules/basins.smk"
include: "workflow/rules/bifurcation.smk"
include: "workflow/rules/eqdamp.smk"
include: "workflow/rules/experiment.smk"
include: "workflow/rules/integrity.smk"
include: "workflow/rules/random_seas.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/collect.smk"


localrules:
    all,


rule all:
    """Every figure, table and dataset of the config, and the claims report."""
    input:
        UNPERTURBED_TARGETS,
        RESPONSE_TARGETS,
        BASIN_TARGETS,
        BIFURCATION_TARGETS,
        EQDAMP_TARGETS,
        EXPERIMENT_TARGETS,
        INTEGRITY_TARGETS,
        RANDOM_SEAS_TARGETS,
        REPORT_TARGETS,
    default_target: True
