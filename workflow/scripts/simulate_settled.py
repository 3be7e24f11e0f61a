"""Rule simulate_settled: classify one case's initial condition and record its settled window."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

import numba  # noqa: E402

from roll.io import write_netcdf  # noqa: E402
from roll.mapping.records import record_arguments, settled_record  # noqa: E402

numba.set_num_threads(snakemake.threads)  # noqa: F821  (rule threads bound numba's)
case = dict(snakemake.params.case)  # noqa: F821
ds = settled_record(**record_arguments(case))
print(f"{ds.attrs['regime']}: record from period {ds.attrs['record_start_period']} "
      f"({ds.attrs['periods_classified']} periods classified)")
write_netcdf(ds, snakemake.output[0], inputs=case)  # noqa: F821
