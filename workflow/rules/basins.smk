"""Stage basins: safe basins, stability fractions, integrity charts, thresholds
(thesis chapters 3 and 4).

config `figures` (kinds grid, basins, stability_fraction, stability_boundary) and
`basins` -> roll.pipeline.basins -> results/{basins,sf,maps,convergence}/*.nc ->
figures and results/tables/basin_thresholds.csv.  Every sweep is one NetCDF
(dimension a, or (nu, a) for an integrity chart), computed in config-set chunks
that are concatenated exactly (chunking never changes the data); a sweep of one
chunk is a single job (basin_sweep_sf / map_sweep) with nothing to gather.
Every S_f sweep <sweep> (basins.sf.periods) has a long-run twin <sweep>_N<P>
(P = basins.sf.periods_long), made by the same job (its trajectories continue the
sweep's from their states after basins.sf.periods), drawn beside it.

* basin_sweep               basins at the amplitudes the basin figures show
* basin_sweep_sf            an S_f(a) sweep and its long-run twin in one job (script basin_sweep.py)
* basin_sweep_sf_chunk      one chunk of an S_f(a) sweep and of its twin (script basin_sweep.py)
* gather_sf / gather_map    concatenate the chunks (script gather.py)
* map_sweep                 an integrity chart S_f(nu, a) in one job
* map_sweep_chunk           one nu-chunk of an integrity chart (script map_sweep.py)
* convergence               S_f of one case against periods, grid size and steps
* basin_figure              any basin-type figure of the config
* basin_figure_convergence  the convergence study (script basin_figure.py)
* basin_thresholds          erosion-onset and full-erosion amplitudes (CSV)
"""
from roll.pipeline import basins as BF  # noqa: E402

BASINS = config["basins"]
BASIN_PLAN = check_config(BF.plan, config)
BASIN_TARGETS = BF.targets(config)


rule basin_sweep:
    """Basins over the grazing orbit at the amplitudes the basin figures show."""
    input:
        lib=lib_deps("workflow/scripts/basin_sweep.py"),
        kernels=KERNELS,
    output:
        "results/basins/{sweep}.nc",
    params:
        run=lambda w: BF.basin_run(config, BASIN_PLAN, w.sweep),
        drop=[],
    log:
        "results/logs/basins/{sweep}.log",
    benchmark:
        "results/benchmarks/basins/{sweep}.tsv"
    threads: BASINS["threads"]
    resources:
        mem_mb=1000,
    wildcard_constraints:
        sweep=one_of(BASIN_PLAN.basin_sweeps),
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/basin_sweep.py"


if BASINS["sf"]["chunks"] == 1:

    rule basin_sweep_sf:
        """A whole S_f(a) sweep in one job (basins.sf.chunks = 1: nothing to gather;
        the same data as the chunks gathered, per-cell maps dropped), and its long-run
        twin, whose trajectories continue the sweep's (output long)."""
        input:
            lib=lib_deps("workflow/scripts/basin_sweep.py"),
            kernels=KERNELS,
        output:
            **BF.sf_outputs(BASIN_PLAN),
        params:
            run=lambda w: BF.sf_run(config, BASIN_PLAN, w.sweep, BASIN_PLAN.sf_values(w.sweep).tolist()),
            run_long=lambda w: BF.sf_long_run(config, BASIN_PLAN, w.sweep),
            drop=BF.SF_DROP,
        log:
            "results/logs/sf/{sweep}.log",
        benchmark:
            "results/benchmarks/sf/{sweep}.tsv"
        threads: BASINS["threads"]
        resources:
            mem_mb=1000,
        wildcard_constraints:
            sweep=one_of(BASIN_PLAN.sf_sweeps),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/basin_sweep.py"

else:

    rule basin_sweep_sf_chunk:
        """One chunk of an S_f(a) sweep and of its long-run twin (the twin's
        amplitudes in the chunk's range, continued; kept, not temp: a params change
        of a chunk must stay visible to the rerun triggers after the sweep is gathered)."""
        input:
            lib=lib_deps("workflow/scripts/basin_sweep.py"),
            kernels=KERNELS,
        output:
            **BF.sf_outputs(BASIN_PLAN, "results/sf/chunks", "_c{i}"),
        params:
            run=lambda w: BF.sf_run(config, BASIN_PLAN, w.sweep, BASIN_PLAN.sf_chunk(
                w.sweep, int(w.i), BASINS["sf"]["chunks"])),
            run_long=lambda w: BF.sf_long_run(config, BASIN_PLAN, w.sweep, int(w.i)),
            drop=[],
        log:
            "results/logs/sf/{sweep}_c{i}.log",
        benchmark:
            "results/benchmarks/sf/{sweep}_c{i}.tsv"
        threads: BASINS["threads"]
        resources:
            mem_mb=1000,
        wildcard_constraints:
            sweep=one_of(BASIN_PLAN.sf_sweeps),
            i=r"\d+",
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/basin_sweep.py"

    rule gather_sf:
        """Concatenate the chunks of an S_f sweep (basin maps dropped)."""
        input:
            chunks=lambda w: [f"results/sf/chunks/{w.sweep}_c{i}.nc"
                              for i in range(BASINS["sf"]["chunks"])],
            lib=lib_deps("workflow/scripts/gather.py"),
        output:
            "results/sf/{sweep}.nc",
        params:
            dim="a",
            drop=BF.SF_DROP,
            expect=lambda w, input: BF.expectations(config, BASIN_PLAN, input.chunks),
        log:
            "results/logs/sf/{sweep}_gather.log",
        wildcard_constraints:
            sweep=one_of(BASIN_PLAN.sf_all()),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/gather.py"


if BASINS["map"]["chunks"] == 1:

    rule map_sweep:
        """A whole integrity chart S_f(nu, a) in one job (basins.map.chunks = 1)."""
        input:
            lib=lib_deps("workflow/scripts/map_sweep.py"),
            kernels=KERNELS,
        output:
            "results/maps/{map}.nc",
        params:
            run=lambda w: BF.map_run(config, BASIN_PLAN, w.map, BASIN_PLAN.map_nu.tolist()),
        log:
            "results/logs/maps/{map}.log",
        benchmark:
            "results/benchmarks/maps/{map}.tsv"
        threads: BASINS["threads"]
        resources:
            mem_mb=1000,
        wildcard_constraints:
            map=one_of(BASIN_PLAN.maps),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/map_sweep.py"

else:

    rule map_sweep_chunk:
        """A chunk (in nu) of an integrity chart S_f(nu, a)."""
        input:
            lib=lib_deps("workflow/scripts/map_sweep.py"),
            kernels=KERNELS,
        output:
            "results/maps/chunks/{map}_c{i}.nc",
        params:
            run=lambda w: BF.map_run(config, BASIN_PLAN, w.map, BF.chunk(
                BASIN_PLAN.map_nu, int(w.i), BASINS["map"]["chunks"]).tolist()),
        log:
            "results/logs/maps/{map}_c{i}.log",
        benchmark:
            "results/benchmarks/maps/{map}_c{i}.tsv"
        threads: BASINS["threads"]
        resources:
            mem_mb=1000,
        wildcard_constraints:
            map=one_of(BASIN_PLAN.maps),
            i=r"\d+",
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/map_sweep.py"

    rule gather_map:
        """Concatenate the nu-chunks of an integrity chart."""
        input:
            chunks=lambda w: [f"results/maps/chunks/{w.map}_c{i}.nc"
                              for i in range(BASINS["map"]["chunks"])],
            lib=lib_deps("workflow/scripts/gather.py"),
        output:
            "results/maps/{map}.nc",
        params:
            dim="nu",
            drop=[],
            expect=lambda w, input: BF.expectations(config, BASIN_PLAN, input.chunks),
        log:
            "results/logs/maps/{map}_gather.log",
        wildcard_constraints:
            map=one_of(BASIN_PLAN.maps),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/gather.py"


rule convergence:
    """S_f of one case against periods, grid size and steps per period."""
    input:
        lib=lib_deps("workflow/scripts/convergence.py"),
        kernels=KERNELS,
    output:
        "results/convergence/{case}.nc",
    params:
        run=lambda w: BF.convergence_run(config, BASIN_PLAN, w.case),
    log:
        "results/logs/convergence/{case}.log",
    benchmark:
        "results/benchmarks/convergence/{case}.tsv"
    threads: BASINS["threads"]
    resources:
        mem_mb=1000,
    wildcard_constraints:
        case=one_of(BASIN_PLAN.convergence),
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/convergence.py"


rule basin_figure:
    """Figures of kinds grid, basins, stability_fraction, stability_boundary, convergence."""
    input:
        data=lambda w: BF.figure_inputs(FIGURES[w.fig], BASINS["sf"]["periods_long"]),
        lib=lib_deps("workflow/scripts/basin_figure.py"),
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
        caption=physics_caption,
        physics=config["physics"],
        expect=lambda w, input: BF.expectations(config, BASIN_PLAN, input.data),
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    wildcard_constraints:
        fig=figures_of_kind(*BF.KINDS),
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/basin_figure.py"


rule basin_figure_convergence:
    """S_f against periods, grid size and steps (not a thesis figure)."""
    input:
        data=[f"results/convergence/{c}.nc" for c in BASIN_PLAN.convergence],
        lib=lib_deps("workflow/scripts/basin_figure.py"),
    output:
        report(
            "results/figures/extra_basin_convergence.png",
            caption="../report/extra_basin_convergence.rst",
            category="Numerics",
            subcategory="Convergence of the stability fraction",
            labels={"figure": "extra: S_f convergence"},
        ),
    params:
        figure={"kind": "convergence", "thesis": "convergence"},
        caption=lambda w: caption_text("extra_basin_convergence"),
        physics=config["physics"],
        expect=lambda w, input: BF.expectations(config, BASIN_PLAN, input.data),
    log:
        "results/logs/figures/extra_basin_convergence.log",
    benchmark:
        "results/benchmarks/figures/extra_basin_convergence.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/basin_figure.py"


rule basin_thresholds:
    """Erosion-onset and full-erosion amplitudes per model and nu."""
    input:
        sf=[f"results/sf/{n}.nc" for n in sorted(BASIN_PLAN.sf_sweeps)],
        maps=[f"results/maps/{n}.nc" for n in sorted(BASIN_PLAN.maps)],
        lib=lib_deps("workflow/scripts/basin_thresholds.py"),
    output:
        "results/tables/basin_thresholds.csv",
    params:
        expect=lambda w, input: BF.expectations(config, BASIN_PLAN, [*input.sf, *input.maps]),
    log:
        "results/logs/tables/basin_thresholds.log",
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/basin_thresholds.py"
