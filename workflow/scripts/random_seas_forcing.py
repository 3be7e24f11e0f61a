"""Rule random_seas_forcing: a realisation F(tau) and its Welch spectrum against the
target S_F (roll.mapping.capsize_sweep.forcing_sample)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.mapping.capsize_sweep import forcing_sample  # noqa: E402
from roll.pipeline.random_seas import forcing_arguments, inputs_hash  # noqa: E402

sm = snakemake  # noqa: F821
ds = forcing_sample(**forcing_arguments(sm.params.run, sm.params.numerics))
print("95 % band:", ds.attrs["band_lower"], ds.attrs["band_upper"],
      "largest deviation:", ds.attrs["band_max_deviation"])
write_netcdf(ds, sm.output[0], inputs=inputs_hash(sm.params.run, sm.params.physics, sm.params.numerics))
