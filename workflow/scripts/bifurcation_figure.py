"""Rule bifurcation_figure: draw one bifurcation diagram from its sweep."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import read_netcdf  # noqa: E402
from roll.pipeline.common import plain_caption  # noqa: E402
from roll.plots.bifurcation import bifurcation_figure  # noqa: E402

sm = snakemake  # noqa: F821
bifurcation_figure(read_netcdf(sm.input.sweep), sm.output[0], sm.params.thesis,
                   plain_caption(sm.params.caption))
