"""Rule random_seas_figure: one figure of the random-seas stage (roll.plots.random_seas)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_inputs  # noqa: E402
from roll.pipeline.common import plain_caption  # noqa: E402
from roll.plots.random_seas import FIGURES  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
entry = sm.params.figure
FIGURES[entry["kind"]](read_inputs(sm.input.data, sm.params.expect), entry, out=sm.output[0],
                       thesis_figure=entry["thesis"], caption=plain_caption(sm.params.caption))
