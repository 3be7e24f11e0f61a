"""Target rules: one per stage, so that a stage can be built alone, e.g.
``snakemake -j2 basins``.  Each stage file lists its targets (<STAGE>_TARGETS) from
its roll.pipeline module; a stage without a config section has none.  Included
last by the Snakefile, whose `rule all` takes every stage's targets (it stays in
the Snakefile: Snakemake takes the default target from the main file only).
"""


localrules:
    kernels,
    unperturbed,
    responses,
    basins,
    bifurcation,
    eqdamp,
    experiment,
    integrity,
    random_seas,
    replication,


rule kernels:
    """The lane kernel compiled into the numba cache."""
    input:
        KERNELS,


rule unperturbed:
    """Figs. 3.2-3.3 (thesis Sec. 3.3)."""
    input:
        UNPERTURBED_TARGETS,


rule responses:
    """The response figures and the table of the panels' regime searches."""
    input:
        RESPONSE_TARGETS,


rule basins:
    """The basin-type figures, the thresholds table and the convergence figure."""
    input:
        BASIN_TARGETS,


rule bifurcation:
    """The bifurcation diagrams and the regime table."""
    input:
        BIFURCATION_TARGETS,


rule eqdamp:
    """The equivalent-damping study: figures, table and datasets."""
    input:
        EQDAMP_TARGETS,


rule experiment:
    """The chapter-5 experiment: figures and tables."""
    input:
        EXPERIMENT_TARGETS,


rule integrity:
    """Beyond the thesis: attractors, integrity profiles, continuation, their convergence."""
    input:
        INTEGRITY_TARGETS,


rule random_seas:
    """Beyond the thesis: capsize probability in random seas and under ice loads."""
    input:
        RANDOM_SEAS_TARGETS,


rule replication:
    """The claims report (and every file it reads)."""
    input:
        REPORT_TARGETS,
