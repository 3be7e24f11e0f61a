"""Rule random_seas_convergence: P of one sweep point from its first n trajectories,
for each n of the figure (roll.mapping.capsize_sweep.prefix_estimates)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_inputs  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.mapping.capsize_sweep import prefix_estimates  # noqa: E402
from roll.pipeline.random_seas import inputs_hash  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
run = sm.params.run
(sweep,) = read_inputs([sm.input.data], sm.params.expect)
ds = prefix_estimates(sweep, run["point"], run["n"])
ds.attrs["sweep"] = run["sweep"]
print("P:", [round(float(x), 5) for x in ds.capsize_probability.values])
write_netcdf(ds, sm.output[0], inputs=inputs_hash(run, sm.params.physics, sm.params.numerics))
