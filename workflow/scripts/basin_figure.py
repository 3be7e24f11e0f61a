"""Rule basin_figure: grid, basins, S_f curves, stability boundaries, convergence."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.pipeline.basins import draw_figure  # noqa: E402
from roll.pipeline.figures import plain_caption  # noqa: E402

sm = snakemake  # noqa: F821
draw_figure(sm.params.figure, sm.input.data, sm.params.physics, sm.output[0],
            plain_caption(sm.params.caption))
