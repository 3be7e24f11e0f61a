"""Rule convergence: S_f of one case against periods, grid size and step."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.mapping.basins import convergence_study  # noqa: E402
from roll.params import Numerics, RollParams  # noqa: E402

run = snakemake.params.run  # noqa: F821
ds = convergence_study(RollParams(**run["params"]), run["n"], run["periods"],
                       Numerics(**run["numerics"]), run["n_values"], run["periods_values"],
                       run["steps_values"], snakemake.threads)  # noqa: F821
write_netcdf(ds, snakemake.output[0], inputs=run)  # noqa: F821
