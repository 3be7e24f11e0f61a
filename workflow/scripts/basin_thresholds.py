"""Rule basin_thresholds: erosion-onset and full-erosion amplitudes as CSV."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors  # noqa: E402
from roll.pipeline.basins import write_thresholds  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
write_thresholds(sm.input.sf, sm.input.maps, sm.output[0], sm.params.expect)
