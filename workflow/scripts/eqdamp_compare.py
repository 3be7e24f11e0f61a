"""Rule eqdamp_compare: rk, Model 2 and eqdamp (both readings) for one run."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.pipeline.common import hashed_inputs  # noqa: E402
from roll.params import Numerics  # noqa: E402
from roll.eqdamp.study import compare_run  # noqa: E402

sm = snakemake  # noqa: F821
ds = compare_run(**sm.params.run, physics=sm.params.physics, numerics=Numerics(**sm.params.numerics))
print(ds[["impacts_per_period_steady", "error_rms_whole", "error_rms_steady"]].to_dataframe())
write_netcdf(ds, sm.output[0], inputs=hashed_inputs(sm.params.run, sm.params.physics, sm.params.numerics))
