"""Rule eqdamp_surface: energy error over (q_i, nu, e) for one e range."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.pipeline.common import hashed_inputs  # noqa: E402
from roll.params import Numerics  # noqa: E402
from roll.eqdamp.study import error_surface  # noqa: E402

sm = snakemake  # noqa: F821
ds = error_surface(**sm.params.surface, physics=sm.params.physics, numerics=Numerics(**sm.params.numerics),
                   progress=lambda i, n: print(f"{i}/{n} grid points") if i % 100 == 0 else None)
write_netcdf(ds, sm.output[0], inputs=hashed_inputs(sm.params.surface, sm.params.physics, sm.params.numerics))
