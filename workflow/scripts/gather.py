"""Rules gather_sf / gather_map: concatenate chunk datasets along one dimension."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import gather_netcdf  # noqa: E402

gather_netcdf(snakemake.input.chunks, snakemake.output[0], snakemake.params.dim,  # noqa: F821
              drop=snakemake.params.drop)  # noqa: F821
