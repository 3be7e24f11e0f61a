"""Rule eqdamp_impact_arc: the undamped roll impacting the barrier, eq. 4.19 (Fig. 4.35)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.eqdamp.theory import impact_response  # noqa: E402

args = snakemake.params.args  # noqa: F821
ds = impact_response(**args)
print("arc time: eq. 4.21", ds.attrs["arc_time_formula"], "integrated", ds.attrs["arc_time_numerical"])
write_netcdf(ds, snakemake.output[0], inputs=dict(args))  # noqa: F821
