"""Rule random_seas_gather: the chunks of a sweep joined and summarised
(roll.mapping.capsize_sweep.gather_sweep; equal to the one-job sweep)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_inputs  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.mapping.capsize_sweep import gather_sweep  # noqa: E402
from roll.pipeline.random_seas import inputs_hash  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
ds = gather_sweep(read_inputs(sm.input.chunks, sm.params.expect))
print("P:", [round(float(x), 4) for x in ds.capsize_probability.values])
write_netcdf(ds, sm.output[0], inputs=inputs_hash(sm.params.run, sm.params.physics, sm.params.numerics))
