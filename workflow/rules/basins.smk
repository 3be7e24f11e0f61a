"""Stage: safe basins, stability fractions, integrity charts, thresholds (thesis
chapters 3 and 4).  Which sweeps exist is derived from the basin-type figures of
the config by roll.pipeline.basins; every sweep is one NetCDF (dimension a, or
(nu, a) for an integrity chart), computed in config-set chunks that are
concatenated exactly (chunking never changes the data); a sweep of one chunk is
a single job (sf_sweep / map_sweep) with nothing to gather."""


rule basin_sweep:
    """Basins over the grazing orbit at the amplitudes the basin figures show."""
    input:
        lib=lib_deps("workflow/scripts/basin_sweep.py"),
        kernels=KERNELS,
    output:
        "results/basins/{sweep}.nc",
    params:
        run=lambda w: _sweep_params(
            BASIN_SWEEPS[w.sweep], a=list(BASIN_SWEEPS[w.sweep]["a"]), n=BASINS["n"],
            periods=BASINS["periods"], window=BASINS["window"],
            max_attractors=BASINS["max_attractors"]),
        drop=[],
    log:
        "results/logs/basins/{sweep}.log",
    benchmark:
        "results/benchmarks/basins/{sweep}.tsv"
    threads: BASINS["threads"]
    resources:
        mem_mb=1000,
    wildcard_constraints:
        sweep=one_of(BASIN_SWEEPS),
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/basin_sweep.py"


if BASINS["sf"]["chunks"] == 1:

    rule sf_sweep:
        """A whole S_f(a) sweep in one job (basins.sf.chunks = 1: nothing to gather;
        the same data as the chunks gathered, per-cell maps dropped)."""
        input:
            lib=lib_deps("workflow/scripts/basin_sweep.py"),
            kernels=KERNELS,
        output:
            "results/sf/{sweep}.nc",
        params:
            run=lambda w: _sf_run(w, SF_A.tolist()),
            drop=SF_DROP,
        log:
            "results/logs/sf/{sweep}.log",
        benchmark:
            "results/benchmarks/sf/{sweep}.tsv"
        threads: BASINS["threads"]
        resources:
            mem_mb=1000,
        wildcard_constraints:
            sweep=one_of(SF_SWEEPS),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/basin_sweep.py"

else:

    rule sf_chunk:
        """One chunk of an S_f(a) sweep (kept, not temp: a params change of a chunk
        must stay visible to the rerun triggers after the sweep is gathered)."""
        input:
            lib=lib_deps("workflow/scripts/basin_sweep.py"),
            kernels=KERNELS,
        output:
            "results/sf/chunks/{sweep}_c{i}.nc",
        params:
            run=lambda w: _sf_run(w, BF.chunk(SF_A, int(w.i), BASINS["sf"]["chunks"]).tolist()),
            drop=[],
        log:
            "results/logs/sf/{sweep}_c{i}.log",
        benchmark:
            "results/benchmarks/sf/{sweep}_c{i}.tsv"
        threads: BASINS["threads"]
        resources:
            mem_mb=1000,
        wildcard_constraints:
            sweep=one_of(SF_SWEEPS),
            i=r"\d+",
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/basin_sweep.py"

    rule sf_gather:
        """Concatenate the chunks of an S_f sweep (basin maps dropped)."""
        input:
            chunks=lambda w: [f"results/sf/chunks/{w.sweep}_c{i}.nc"
                              for i in range(BASINS["sf"]["chunks"])],
            lib=lib_deps("workflow/scripts/gather.py"),
        output:
            "results/sf/{sweep}.nc",
        params:
            dim="a",
            drop=SF_DROP,
        log:
            "results/logs/sf/{sweep}_gather.log",
        wildcard_constraints:
            sweep=one_of(SF_SWEEPS),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/gather.py"


if BASINS["map"]["chunks"] == 1:

    rule map_sweep:
        """A whole integrity chart S_f(nu, a) in one job (basins.map.chunks = 1)."""
        input:
            lib=lib_deps("workflow/scripts/stability_map.py"),
            kernels=KERNELS,
        output:
            "results/maps/{map}.nc",
        params:
            run=lambda w: _map_run(w, MAP_NU.tolist()),
        log:
            "results/logs/maps/{map}.log",
        benchmark:
            "results/benchmarks/maps/{map}.tsv"
        threads: BASINS["threads"]
        resources:
            mem_mb=1000,
        wildcard_constraints:
            map=one_of(MAPS),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/stability_map.py"

else:

    rule map_chunk:
        """A chunk (in nu) of an integrity chart S_f(nu, a)."""
        input:
            lib=lib_deps("workflow/scripts/stability_map.py"),
            kernels=KERNELS,
        output:
            "results/maps/chunks/{map}_c{i}.nc",
        params:
            run=lambda w: _map_run(w, BF.chunk(MAP_NU, int(w.i), BASINS["map"]["chunks"]).tolist()),
        log:
            "results/logs/maps/{map}_c{i}.log",
        benchmark:
            "results/benchmarks/maps/{map}_c{i}.tsv"
        threads: BASINS["threads"]
        resources:
            mem_mb=1000,
        wildcard_constraints:
            map=one_of(MAPS),
            i=r"\d+",
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/stability_map.py"

    rule map_gather:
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
        log:
            "results/logs/maps/{map}_gather.log",
        wildcard_constraints:
            map=one_of(MAPS),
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
        run=lambda w: _sweep_params(
            CONVERGENCE[w.case], n=BASINS["convergence"]["base_n"],
            periods=BASINS["convergence"]["base_periods"],
            n_values=BASINS["convergence"]["n"], periods_values=BASINS["convergence"]["periods"],
            steps_values=BASINS["convergence"]["steps_per_period"]),
    log:
        "results/logs/convergence/{case}.log",
    benchmark:
        "results/benchmarks/convergence/{case}.tsv"
    threads: BASINS["threads"]
    resources:
        mem_mb=1000,
    wildcard_constraints:
        case=one_of(CONVERGENCE),
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/convergence.py"


rule basin_figure:
    """Figures of kinds grid, basins, stability_fraction, stability_boundary, convergence."""
    input:
        data=_basin_figure_inputs,
        lib=lib_deps("workflow/scripts/basin_figure.py"),
    output:
        report(
            "results/figures/{fig}.png",
            caption="../report/figure.rst",
            category=figure_category,
        ),
    params:
        figure=figure_entry,
        caption=figure_caption,
        physics=config["physics"],
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    wildcard_constraints:
        fig=figures_of_kind(*BF.BASIN_KINDS),
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/basin_figure.py"


rule convergence_figure:
    """S_f against periods, grid size and steps (not a thesis figure)."""
    input:
        data=[f"results/convergence/{c}.nc" for c in CONVERGENCE],
        lib=lib_deps("workflow/scripts/basin_figure.py"),
    output:
        report(
            "results/figures/extra_basin_convergence.png",
            caption="../report/extra_basin_convergence.rst",
            category="Numerics",
        ),
    params:
        figure={"kind": "convergence", "thesis": "convergence"},
        caption=lambda w: (CAPTION_DIR / "extra_basin_convergence.rst").read_text(encoding="utf-8"),
        physics=config["physics"],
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
        sf=[f"results/sf/{n}.nc" for n in sorted(SF_SWEEPS)],
        maps=[f"results/maps/{n}.nc" for n in sorted(MAPS)],
        lib=lib_deps("workflow/scripts/basin_thresholds.py"),
    output:
        "results/tables/basin_thresholds.csv",
    log:
        "results/logs/tables/basin_thresholds.log",
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/basin_thresholds.py"
