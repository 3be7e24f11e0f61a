"""Stage: compile the lane kernel into the numba cache, once.

The lane kernel (roll.integrate.lanes, through roll.integrate.batch.run_batch) is compiled on first use
and cached on disk; two jobs that start together on an empty cache would both
compile it (about 20 s each).  The rules that run it therefore take KERNELS
(common.smk) as an input: Snakemake runs this job first and meanwhile starts jobs
that do not need it (single simulations, the experiment and eqdamp stages)."""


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
