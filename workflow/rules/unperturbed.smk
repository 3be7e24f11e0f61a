"""Stage unperturbed: the unperturbed (undamped, unforced) dynamics of thesis
Sec. 3.3, Figs. 3.2-3.3, computed straight from roll.physics (no simulation).

config `figures` (kinds potential, orbits) -> roll.pipeline.unperturbed -> figures.

* unperturbed_potential   restoring moment and potential (kind potential)
* unperturbed_orbits      constant-energy orbits, grazing orbit dashed (kind orbits)
"""
from roll.pipeline import unperturbed as UP  # noqa: E402

UNPERTURBED_TARGETS = UP.targets(config)


rule unperturbed_potential:
    """Restoring moment and potential in Zhuravlev's coordinate (kind: potential, Fig. 3.2)."""
    input:
        lib=lib_deps("workflow/scripts/unperturbed_potential.py"),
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
        physics=config["physics"],
        caption=physics_caption,
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=figures_of_kind("potential"),
    script:
        "../scripts/unperturbed_potential.py"


rule unperturbed_orbits:
    """Phase portraits of constant-energy orbits, grazing orbit dashed (kind: orbits, Fig. 3.3)."""
    input:
        lib=lib_deps("workflow/scripts/unperturbed_orbits.py"),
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
        physics=config["physics"],
        caption=physics_caption,
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=figures_of_kind("orbits"),
    script:
        "../scripts/unperturbed_orbits.py"
