"""Rules map_sweep / map_sweep_chunk: S_f over a (nu, a) grid for one model."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.mapping.charts import stability_map  # noqa: E402
from roll.params import Numerics, RollParams  # noqa: E402

run = snakemake.params.run  # noqa: F821
ds = stability_map(RollParams(**run["params"]), run["nu"], run["a"], run["n"], run["periods"],
                   Numerics(**run["numerics"]), snakemake.threads)  # noqa: F821
write_netcdf(ds, snakemake.output[0], inputs=run)  # noqa: F821
