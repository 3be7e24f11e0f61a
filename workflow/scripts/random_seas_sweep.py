"""Rules random_seas_sweep / random_seas_sweep_chunk: one capsize-probability sweep, or
trajectories [i0, i1) of every point of it (roll.mapping.capsize_sweep)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.integrate.batch import set_threads  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.mapping.capsize_sweep import capsize_sweep, sweep_trajectories  # noqa: E402
from roll.pipeline.random_seas import inputs_hash, sweep_arguments  # noqa: E402

sm = snakemake  # noqa: F821
args = sweep_arguments(sm.params.run, sm.params.physics, sm.params.numerics)
threads = set_threads(sm.threads)
if "rows" in args:
    ds = sweep_trajectories(**args, threads=threads)
    print("rows:", args["rows"])
else:
    ds = capsize_sweep(**args, threads=threads)
    print("P:", [round(float(x), 4) for x in ds.capsize_probability.values])
write_netcdf(ds, sm.output[0], inputs=inputs_hash(sm.params.run, sm.params.physics, sm.params.numerics))
