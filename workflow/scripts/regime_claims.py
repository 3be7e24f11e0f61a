"""Rule regime_claims: classify every regime the thesis names in words."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.integrate.batch import set_threads  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.pipeline.common import hashed_inputs  # noqa: E402
from roll.replication.regime_claims import check_claims  # noqa: E402
from roll.pipeline.bifurcation import claims_arguments  # noqa: E402

sm = snakemake  # noqa: F821
block = {"table": sm.params.table, "classifier": sm.params.classifier}
ds = check_claims(**claims_arguments(block, sm.params.physics, sm.params.numerics),
                  threads=set_threads(sm.threads))
write_netcdf(ds, sm.output[0], inputs=hashed_inputs(block, sm.params.physics, sm.params.numerics))
