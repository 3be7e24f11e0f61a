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
# Snakemake 9's job-rate limiter (default 100/1s) starts a one-second timer at every
# scheduling pass that finds ready jobs, and each timer's wake-up is such a pass, so
# the timers multiply with every finished job: 899 passes for 60 one-second jobs at
# -j2 (a toy Snakefile), each pass sampling and stat-ing the ready jobs' inputs.  A
# limit this workflow never reaches, over ten seconds, makes them ten times rarer:
# Snakemake's own process 150 -> 39 CPU-s in the smoke run (289 jobs, 429 -> 423 s,
# 2026-12-25).  The timers are non-daemon threads; the workflow cancels them when the
# run ends (workflow/rules/common.smk), so they do not hold Snakemake's exit.
max-jobs-per-timespan: "1000/10s"
rerun-triggers: [mtime, params, input, software-env, code]
printshellcmds: true
keep-going: false
