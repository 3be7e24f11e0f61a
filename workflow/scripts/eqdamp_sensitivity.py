"""Rule eqdamp_sensitivity: the quoted errors against initial condition, record and n."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.pipeline.common import hashed_inputs  # noqa: E402
from roll.params import Numerics  # noqa: E402
from roll.eqdamp.study import sensitivity  # noqa: E402

sm = snakemake  # noqa: F821
ds = sensitivity(**sm.params.study, physics=sm.params.physics, numerics=Numerics(**sm.params.numerics))
write_netcdf(ds, sm.output[0], inputs=hashed_inputs(sm.params.study, sm.params.physics, sm.params.numerics))
