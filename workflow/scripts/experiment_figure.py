"""Rule experiment_figure: one figure of thesis chapter 5 from the predictions."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.pipeline.common import plain_caption  # noqa: E402
from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.plots.experiment import draw_figure  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
data = {k: [read_input(f, sm.params.expect[f]) for f in sm.input[k]] for k in ("responses", "sensitivity", "free_decay")}
draw_figure(sm.params.figure, data, sm.params.settings, sm.output[0],
            plain_caption(sm.params.caption))
