"""Stage: compile the lane kernel into the numba cache, once.

The lane kernel (roll.integrate.lanes, through roll.integrate.batch.run_batch) is compiled on first use
and cached on disk; two jobs that start together on an empty cache would both
compile it (about 20 s each).  The rules that run it therefore take KERNELS
(common.smk) as an input: Snakemake runs this job first and meanwhile starts jobs
that do not need it (single simulations, the experiment and eqdamp stages).
The forced kernels of the random-seas stage (roll.integrate.forced, a compile-time
variant of the same kernels) are compiled the same way by rule numba_forced_kernels
(FORCED_KERNELS), which only that stage's rules take."""


rule numba_kernels:
    """Run the lane kernel on a tiny batch (roll.integrate.batch.compile_lanes_kernel) so that
    it is compiled into the cache; writes which signatures were compiled or loaded."""
    input:
        lib=lib_deps("workflow/scripts/numba_kernels.py"),
    output:
        "results/cache/numba_kernels.json",
    log:
        "results/logs/cache/numba_kernels.log",
    benchmark:
        "results/benchmarks/cache/numba_kernels.tsv"
    threads: 1
    priority: 100
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/numba_kernels.py"


rule numba_forced_kernels:
    """Run the forced lane and scalar kernels on a tiny sea (roll.integrate.forced.
    compile_forced_kernels) so that they are compiled into the cache."""
    input:
        lib=lib_deps("workflow/scripts/numba_forced_kernels.py"),
    output:
        "results/cache/numba_forced_kernels.json",
    log:
        "results/logs/cache/numba_forced_kernels.log",
    benchmark:
        "results/benchmarks/cache/numba_forced_kernels.tsv"
    threads: 1
    priority: 100
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/numba_forced_kernels.py"
