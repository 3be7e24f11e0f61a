"""Rules basin_sweep / basin_sweep_sf / basin_sweep_sf_chunk: safe basins of one (model, nu, e) at a
list of a (the variables in params.drop left out); for an S_f sweep with a long-run twin
(params.run_long), the twin too, continuing the sweep's trajectories (output long)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.mapping.basins import basin_sweep, basin_sweep_pair  # noqa: E402
from roll.params import Numerics, RollParams  # noqa: E402

sm = snakemake  # noqa: F821
run, long = sm.params.run, getattr(sm.params, "run_long", None)
args = (RollParams(**run["params"]), run["a"], run["n"], run["periods"])
kw = dict(numerics=Numerics(**run["numerics"]), threads=sm.threads, window=run["window"],
          max_attractors=run["max_attractors"])
if long is None:
    results = [(basin_sweep(*args, **kw), run)]
else:  # outputs sf, long, in this order
    results = zip(basin_sweep_pair(*args, long["a"], long["periods"], **kw), (run, long))
for (ds, inputs), out in zip(results, sm.output):
    ds = ds.drop_vars(sm.params.drop)
    print(ds.stability_fraction.to_series().to_string())
    write_netcdf(ds, out, inputs=inputs)
