"""Rule simulate: integrate one case of the config and store it as NetCDF."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

import numba  # noqa: E402

from roll.integrate.trajectory import simulate, trajectory_dataset  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.pipeline.responses import case_arguments  # noqa: E402

numba.set_num_threads(snakemake.threads)  # noqa: F821  (rule threads bound numba's)
case = dict(snakemake.params.case)  # noqa: F821
traj = simulate(*case_arguments(case))
print(f"status {traj.status}, {traj.n_impacts} impacts, capsized {traj.capsized}")
write_netcdf(trajectory_dataset(traj), snakemake.output[0], inputs=case)  # noqa: F821
