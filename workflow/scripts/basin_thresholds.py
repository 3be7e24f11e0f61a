"""Rule basin_thresholds: erosion-onset and full-erosion amplitudes as CSV."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.pipeline.basins import write_thresholds  # noqa: E402

write_thresholds(snakemake.input.sf, snakemake.input.maps, snakemake.output[0])  # noqa: F821
