# Local execution profile: Snakemake reads it by itself for every run from the
# repository root (`profiles/default` beside the Snakefile); command-line options
# override it (`snakemake -j1 ...`), `--workflow-profile none` turns it off.
# Every rule declares threads: 1 (numba threads follow `threads:`).
cores: 2
# The greedy scheduler: with two cores the ILP scheduler (Snakemake's default when
# pulp is installed, as it is with Snakemake) has nothing to optimise, and on this
# workflow its solves left the cores idle between jobs: 64 figure jobs took 139-146 s
# with it against 88 s greedy, same jobs, same machine (2026-12-21).
scheduler: greedy
# Snakemake's own process used 440-460 CPU-s of a default run (2026-12-21, py-spy):
# at every selection the scheduler stats every input of every ready job (each rule
# lists the library files its script imports) and sums their sizes into a reward.
# With 2 cores a random sample of the ready jobs is as good a choice, and the
# size-based reward orders nothing here (no temp files).
scheduler-subsample: 16
scheduler-greedy-omit-prioritize-by-temp-and-input: true
rerun-triggers: [mtime, params, input, software-env, code]
printshellcmds: true
keep-going: false
