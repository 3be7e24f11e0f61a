"""roll: replication of Grace (2012), ship roll with impacts against a one-sided barrier.

    snakemake -j2 all                                  # every figure of config/config.yaml
    snakemake -j2 all --configfile config/smoke.yaml   # tiny grids
    snakemake --report results/report.html             # figures with thesis captions

Targets are derived from the `figures` of the config; see workflow/rules/common.smk.
"""
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/kernels.smk"
include: "workflow/rules/unperturbed.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/common_basins.smk"
include: "workflow/rules/basins.smk"
include: "workflow/rules/experiment.smk"
include: "workflow/rules/eqdamp.smk"
include: "workflow/rules/bifurcation.smk"
include: "workflow/rules/common_report.smk"
include: "workflow/rules/report.smk"


localrules:
    all,


rule all:
    """Every figure listed in the config, and its caption."""
    input:
        figure_targets(),
        caption_files(),
        basin_extra_targets(),
        experiment_targets(),
        eqdamp_targets(),
        bifurcation_targets(),
        search_targets(),
        rules.claims.output,
    default_target: True
