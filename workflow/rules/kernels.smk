"""Stage: compile the shared batch kernels into the numba cache, once.

The lane kernel, the classifier and the attractor detection are compiled on first
use and cached on disk; two jobs that start together on an empty cache would both
compile them (about 30 s each).  The rules that run these kernels therefore take
KERNELS as an input: Snakemake runs this job first and meanwhile starts jobs that
do not need it (single simulations, the experiment and eqdamp stages).  KERNELS is
ancient(): it orders the jobs but never makes a result out of date; what the
results depend on is each rule's own lib input."""


rule numba_kernels:
    """Run the kernels' entry points on tiny problems (roll.warmup) so that they are
    compiled into the cache; writes which signatures were compiled or loaded."""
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
