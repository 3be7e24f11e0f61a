# SLURM profile: `snakemake --workflow-profile workflow/profiles/slurm all`
# (needs `pip install -c constraints.txt -e '.[slurm]'`; the plugin queries job
# states with sacct, so the cluster needs accounting - slurmdbd).
# Sweeps are split into chunks by config (basins.sf.chunks, basins.map.chunks):
# raise them to fan a sweep out over more jobs; chunking never changes results.
# Partition: the cluster's default one (marked * by sinfo), or the one named by
# $ROLL_SLURM_PARTITION (a YTE expression; the environment variable is read when
# the profile is loaded, so the per-rule resources below stay untouched).
# Opt-in integration test on a one-node localhost cluster: tests/test_slurm.py
# (pytest -m slurm; see its docstring).
__use_yte__: true
__definitions__:
  - import os
executor: slurm
jobs: 100
latency-wait: 60
rerun-triggers: [mtime, params, input, software-env, code]
printshellcmds: true
keep-going: false
default-resources:
  ?if os.environ.get("ROLL_SLURM_PARTITION"):
    slurm_partition: ?os.environ["ROLL_SLURM_PARTITION"]
  runtime: 30          # minutes
  mem_mb: 1000
  cpus_per_task: 1
set-resources:
  basin_sweep: {runtime: 60, mem_mb: 1000, cpus_per_task: 2}
  sf_chunk: {runtime: 60, mem_mb: 1000, cpus_per_task: 2}
  map_chunk: {runtime: 120, mem_mb: 1000, cpus_per_task: 2}
  convergence: {runtime: 60, mem_mb: 1000, cpus_per_task: 2}
  simulate: {runtime: 10, mem_mb: 500}
set-threads:
  basin_sweep: 2
  sf_chunk: 2
  map_chunk: 2
  convergence: 2
