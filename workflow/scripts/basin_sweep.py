"""Rules basin_sweep / basin_sweep_sf / basin_sweep_sf_chunk: safe basins of one (model, nu, e) at a
list of a (the variables in params.drop left out)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.mapping.basins import basin_sweep  # noqa: E402
from roll.params import Numerics, RollParams  # noqa: E402

run = snakemake.params.run  # noqa: F821
ds = basin_sweep(RollParams(**run["params"]), run["a"], run["n"], run["periods"],
                 Numerics(**run["numerics"]), snakemake.threads, run["window"],  # noqa: F821
                 run["max_attractors"]).drop_vars(snakemake.params.drop)  # noqa: F821
print(ds.stability_fraction.to_series().to_string())
write_netcdf(ds, snakemake.output[0], inputs=run)  # noqa: F821
