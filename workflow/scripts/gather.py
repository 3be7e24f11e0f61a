"""Rules gather_sf / gather_map: concatenate chunk datasets along one dimension."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_inputs  # noqa: E402
from roll.io import gather_netcdf  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
gather_netcdf(read_inputs(sm.input.chunks, sm.params.expect), sm.output[0], sm.params.dim,
              drop=sm.params.drop)
