# SLURM profile: `snakemake --workflow-profile profiles/slurm all`
# (needs `pip install -c constraints.txt -e '.[slurm]'`; the plugin queries job
# states with sacct, so the cluster needs accounting - slurmdbd).
# Sweeps are split into chunks by config (basins.sf.chunks, basins.map.chunks,
# random_seas.chunks: the Monte Carlo trajectories of every random-seas sweep):
# raise them to fan a sweep out over more jobs; chunking never changes results.
# With 1 chunk a sweep is one job (basin_sweep_sf / map_sweep) and nothing is gathered.
# Partition: the cluster's default one (marked * by sinfo), or the one named by
# $ROLL_SLURM_PARTITION (a YTE expression; the environment variable is read when
# the profile is loaded, so the per-rule resources below stay untouched).
# Opt-in integration test on a one-node localhost cluster: tests/workflow/test_slurm.py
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
# No cpus_per_task here: the plugin then asks for --cpus-per-task = the job's
# threads (rule threads, or set-threads below, or a config value such as
# panel_search.threads), and numba's threads follow the same number; a default
# cpus_per_task would override that for every rule and under-allocate.
set-resources:
  basin_sweep: {runtime: 60, mem_mb: 1000}
  basin_sweep_sf: {runtime: 60, mem_mb: 1000}
  basin_sweep_sf_chunk: {runtime: 60, mem_mb: 1000}
  map_sweep: {runtime: 120, mem_mb: 1000}
  map_sweep_chunk: {runtime: 120, mem_mb: 1000}
  convergence: {runtime: 60, mem_mb: 1000}
  simulate: {runtime: 10, mem_mb: 500}
  random_seas_sweep: {runtime: 120, mem_mb: 2000}
  random_seas_sweep_chunk: {runtime: 60, mem_mb: 2000}
  first_passage: {runtime: 60, mem_mb: 1000}
set-threads:
  basin_sweep: 2
  basin_sweep_sf: 2
  basin_sweep_sf_chunk: 2
  map_sweep: 2
  map_sweep_chunk: 2
  convergence: 2
  random_seas_sweep: 2
  random_seas_sweep_chunk: 2
