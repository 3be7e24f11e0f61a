"""Rule eqdamp_figure: draw one figure of thesis section 4.5 (Figs. 4.36-4.54)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.pipeline.common import plain_caption  # noqa: E402
from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.plots import eqdamp as plots  # noqa: E402
from roll.pipeline.eqdamp import figure_call  # noqa: E402

one_line_errors()
sm, fig = snakemake, snakemake.params.figure  # noqa: F821
args, kw = figure_call(fig, [read_input(p, sm.params.expect[p]) for p in sm.input.data], sm.params.window_periods,
                     sm.params.ranges)
plots.FIGURES[fig["kind"]](*args, sm.output[0], fig["thesis"], plain_caption(sm.params.caption), **kw)
