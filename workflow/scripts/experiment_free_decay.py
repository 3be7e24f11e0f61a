"""Rule experiment_free_decay: free vibration from rest (thesis Fig. 5.28)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.experiment.study import free_decay_records  # noqa: E402

p, f = snakemake.params, snakemake.params.free_decay  # noqa: F821
ds = free_decay_records(p.model, f["phi0_deg"], f["duration_s"], f["dt_s"])
print(ds.attrs)
write_netcdf(ds, snakemake.output[0], inputs=dict(p.items()))  # noqa: F821
