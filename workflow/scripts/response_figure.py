"""Rule response_figure: draw a time-history / FFT / phase / Poincare / combined /
overlay figure from its simulations."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.pipeline.common import plain_caption  # noqa: E402
from roll.pipeline.responses import drawn_record, plot_arguments  # noqa: E402
from roll.plots.response import FIGURES  # noqa: E402

one_line_errors()
fig, sm = snakemake.params.figure, snakemake  # noqa: F821
datasets = [drawn_record(read_input(p, sm.params.expect[p]), fig) for p in sm.input.sims]
FIGURES[fig["kind"]](out=sm.output[0],
                     **plot_arguments(fig, datasets, plain_caption(sm.params.caption)))
