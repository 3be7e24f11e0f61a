"""Rule bifurcation_figure: draw one bifurcation diagram from its sweep."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.pipeline.common import plain_caption  # noqa: E402
from roll.plots.bifurcation import bifurcation_figure  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
bifurcation_figure(read_input(sm.input.sweep, sm.params.expect[sm.input.sweep]), sm.output[0], sm.params.thesis,
                   plain_caption(sm.params.caption), capsize_periods=sm.params.capsize_periods)
