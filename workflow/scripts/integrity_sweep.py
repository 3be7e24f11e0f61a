"""Rule integrity_sweep: one continuation of attractors with its integrity measures."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.integrate.batch import set_threads  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.mapping.profiles import integrity_sweep  # noqa: E402
from roll.pipeline.integrity import inputs_hash, sweep_arguments  # noqa: E402

sm = snakemake  # noqa: F821
ds = integrity_sweep(**sweep_arguments(sm.params.run, sm.params.physics, sm.params.numerics),
                     threads=set_threads(sm.threads))
print("GIM:", [round(float(x), 3) for x in ds.gim.values])
print("events:", ds.attrs["events"])
write_netcdf(ds, sm.output[0], inputs=inputs_hash(sm.params.run, sm.params.physics, sm.params.numerics))
