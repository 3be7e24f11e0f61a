"""Stage random_seas: beyond the thesis (issue 20, its For Future Research) - Monte
Carlo capsize probability in an irregular beam sea and under Poisson ice impulses,
for every impact model, with intervals, survival curves and capsize rates.

config `random_seas` -> roll.pipeline.random_seas -> roll.mapping.capsize_sweep ->
results/random_seas/*.nc -> figures.  Every sweep is one NetCDF with a `point`
dimension; with random_seas.chunks = k > 1 its trajectories are split into k chunks
(one job each, for the SLURM profile) and gathered, bit for bit the one-job result.

* random_seas_sweep    a whole sweep in one job (chunks = 1); the sweeps and first_passage
                       take FORCED_KERNELS (rule numba_forced_kernels, kernels.smk)
* random_seas_sweep_chunk    trajectories [i0, i1) of every point of a sweep (chunks > 1)
* random_seas_gather   the chunks joined and summarised (chunks > 1)
* random_seas_convergence  P of one point against n (the first n trajectories)
* random_seas_forcing  a realisation F(tau) and its Welch spectrum against S_F
* first_passage        Monte Carlo mean first-passage time against stochastic averaging
* random_seas_figure   one figure of the stage (roll.plots.random_seas)
* first_passage_figure the first-passage figure (roll.plots.first_passage)

Without a `random_seas` section nothing is added.
"""
from roll.pipeline import random_seas as RSP  # noqa: E402

RS = config.get("random_seas")
RS_SWEEPS = RSP.sweeps(RS) if RS else {}
RS_FIGURES = (RS or {}).get("figures") or {}
RS_CHUNKS = RS["chunks"] if RS else 1
check_config(RSP.check, config)
RANDOM_SEAS_TARGETS = RSP.targets(config)


if RS_CHUNKS == 1:

    rule random_seas_sweep:
        """A whole capsize-probability sweep in one job."""
        input:
            lib=lib_deps("workflow/scripts/random_seas_sweep.py"),
            kernels=FORCED_KERNELS,
        output:
            "results/random_seas/{sweep}.nc",
        params:
            run=lambda w: RSP.sweep_run(RS, w.sweep),
            physics=config["physics"],
            numerics=config["numerics"],
        log:
            "results/logs/random_seas/{sweep}.log",
        benchmark:
            "results/benchmarks/random_seas/{sweep}.tsv"
        threads: config_part("random_seas", "threads", 1)
        resources:
            mem_mb=2000,
        wildcard_constraints:
            sweep=one_of(RS_SWEEPS),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/random_seas_sweep.py"

else:

    rule random_seas_sweep_chunk:
        """Trajectories [i0, i1) of every point of a sweep (kept, not temp, so that a
        params change of a chunk stays visible to the rerun triggers)."""
        input:
            lib=lib_deps("workflow/scripts/random_seas_sweep.py"),
            kernels=FORCED_KERNELS,
        output:
            "results/random_seas/chunks/{sweep}_c{i}.nc",
        params:
            run=lambda w: RSP.chunk_run(RS, w.sweep, int(w.i)),
            physics=config["physics"],
            numerics=config["numerics"],
        log:
            "results/logs/random_seas/{sweep}_c{i}.log",
        benchmark:
            "results/benchmarks/random_seas/{sweep}_c{i}.tsv"
        threads: config_part("random_seas", "threads", 1)
        resources:
            mem_mb=2000,
        wildcard_constraints:
            sweep=one_of(RS_SWEEPS),
            i=r"\d+",
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/random_seas_sweep.py"

    rule random_seas_gather:
        """Join the chunks of a sweep and summarise them (= the one-job sweep)."""
        input:
            chunks=lambda w: [f"results/random_seas/chunks/{w.sweep}_c{i}.nc"
                              for i in range(RS_CHUNKS)],
            lib=lib_deps("workflow/scripts/random_seas_gather.py"),
        output:
            "results/random_seas/{sweep}.nc",
        params:
            run=lambda w: RSP.sweep_run(RS, w.sweep),
            physics=config["physics"],
            numerics=config["numerics"],
            expect=lambda w, input: RSP.expectations(config, input.chunks),
        log:
            "results/logs/random_seas/{sweep}_gather.log",
        threads: 1
        wildcard_constraints:
            sweep=one_of(RS_SWEEPS),
        conda:
            "../envs/roll.yaml"
        script:
            "../scripts/random_seas_gather.py"


rule random_seas_convergence:
    """P of one sweep point from its first n trajectories, for each n of a figure."""
    input:
        data=lambda w: f"results/random_seas/{RSP.convergence_run(RS, w.fig)['sweep']}.nc",
        lib=lib_deps("workflow/scripts/random_seas_convergence.py"),
    output:
        "results/random_seas/convergence_{fig}.nc",
    params:
        run=lambda w: RSP.convergence_run(RS, w.fig),
        physics=config["physics"],
        numerics=config["numerics"],
        expect=lambda w, input: RSP.expectations(config, [input.data]),
    log:
        "results/logs/random_seas/convergence_{fig}.log",
    threads: 1
    wildcard_constraints:
        fig=one_of(RSP.convergence_figures(RS) if RS else []),
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/random_seas_convergence.py"


rule random_seas_forcing:
    """A realisation F(tau) and its Welch spectrum against the target S_F."""
    input:
        lib=lib_deps("workflow/scripts/random_seas_forcing.py"),
    output:
        "results/random_seas/forcing.nc",
    params:
        run=RSP.forcing_run(RS) if RS else {},
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/random_seas/forcing.log",
    benchmark:
        "results/benchmarks/random_seas/forcing.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/random_seas_forcing.py"


rule first_passage:
    """Monte Carlo mean first-passage time against stochastic averaging of the energy."""
    input:
        lib=lib_deps("workflow/scripts/first_passage.py"),
        kernels=FORCED_KERNELS,
    output:
        "results/random_seas/first_passage.nc",
    params:
        run=RSP.first_passage_run(RS) if RS and RS.get("first_passage") else {},
        physics=config["physics"],
        numerics=config["numerics"],
    log:
        "results/logs/random_seas/first_passage.log",
    benchmark:
        "results/benchmarks/random_seas/first_passage.tsv"
    threads: config_part("random_seas", "threads", 1)
    # The longest job after the kernel compiles (about a minute in the default run):
    # start it as soon as its kernels are there, not last (at 103a942 it ran alone on
    # one of the two cores for the run's last 25 s).
    priority: 50
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/first_passage.py"


rule random_seas_figure:
    """One figure of the random-seas stage."""
    input:
        data=lambda w: RSP.figure_inputs(config, w.fig),
        lib=lib_deps("workflow/scripts/random_seas_figure.py"),
    output:
        report(
            "results/figures/{fig}.png",
            caption="../report/figure.rst",
            category=figure_category,
            subcategory=figure_subcategory,
            labels=figure_labels,
        ),
    params:
        figure=lambda w: dict(RS_FIGURES[w.fig]),
        expect=lambda w, input: RSP.expectations(config, input.data),
        caption=lambda w: caption_text(w.fig, RSP.run_note(RS, config["numerics"],
                                                           RS_FIGURES[w.fig]["kind"])),
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=one_of(f for f, e in RS_FIGURES.items() if e["kind"] != "first_passage"),
    script:
        "../scripts/random_seas_figure.py"


rule first_passage_figure:
    """The Monte Carlo against stochastic-averaging figure (roll.plots.first_passage)."""
    input:
        data=lambda w: RSP.figure_inputs(config, w.fig),
        lib=lib_deps("workflow/scripts/first_passage_figure.py"),
    output:
        report(
            "results/figures/{fig}.png",
            caption="../report/figure.rst",
            category=figure_category,
            subcategory=figure_subcategory,
            labels=figure_labels,
        ),
    params:
        figure=lambda w: dict(RS_FIGURES[w.fig]),
        expect=lambda w, input: RSP.expectations(config, input.data),
        caption=lambda w: caption_text(w.fig, RSP.run_note(RS, config["numerics"], "first_passage")),
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=one_of(f for f, e in RS_FIGURES.items() if e["kind"] == "first_passage"),
    script:
        "../scripts/first_passage_figure.py"
