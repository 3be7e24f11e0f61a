"""Rule simulate_searched: the record of a panel whose initial condition was searched."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

import numba  # noqa: E402

from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.mapping.search import panel_arguments, panel_dataset  # noqa: E402

one_line_errors()
numba.set_num_threads(snakemake.threads)  # noqa: F821  (rule threads bound numba's)
case = dict(snakemake.params.case)  # noqa: F821
sm = snakemake  # noqa: F821
ds = panel_dataset(search=read_input(sm.input.search, sm.params.expect[sm.input.search]),
                   **panel_arguments(case))
print(f"record from period {ds.attrs['record_start_period']}: {ds.attrs['search_regime']}")
write_netcdf(ds, snakemake.output[0], inputs=case)  # noqa: F821
