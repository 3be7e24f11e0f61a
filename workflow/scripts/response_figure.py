"""Rule response_figure: draw a time-history / FFT / phase / Poincare / combined /
overlay figure from its simulations."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.pipeline import figures  # noqa: E402
from roll.io import read_netcdf  # noqa: E402
from roll.plots import response  # noqa: E402

fig, sm = snakemake.params.figure, snakemake  # noqa: F821
datasets = [figures.steady_state(read_netcdf(p), fig["transient"]) for p in sm.input.sims]
name, kwargs = figures.plot_arguments(fig, datasets, figures.plain_caption(sm.params.caption))
getattr(response, name)(out=sm.output[0], **kwargs)
