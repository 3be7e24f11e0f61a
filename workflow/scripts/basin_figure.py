"""Rules basin_figure / basin_figure_convergence: grid, basins, S_f curves, stability
boundaries, convergence."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors  # noqa: E402
from roll.pipeline.basins import by_name, figure_arguments  # noqa: E402
from roll.pipeline.common import plain_caption  # noqa: E402
from roll.plots.basins import FIGURES  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
entry = sm.params.figure
FIGURES[entry["kind"]](out=sm.output[0],
                       **figure_arguments(entry, by_name(sm.input.data, sm.params.expect),
                                          sm.params.physics, plain_caption(sm.params.caption)))
