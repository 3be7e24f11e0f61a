"""Rule unperturbed_potential: restoring moment and potential (thesis Fig. 3.2)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

import numpy as np  # noqa: E402

from roll import physics  # noqa: E402
from roll.pipeline.common import plain_caption  # noqa: E402
from roll.plots import unperturbed  # noqa: E402

fig, p, sm = snakemake.params.figure, snakemake.params.physics, snakemake  # noqa: F821
kw = {"qi": p["qi"], "c3": p["c3"], "c5": p["c5"]}
z = np.linspace(*fig["z_range"], fig["n"])
unperturbed.fig3_02(z, physics.zhuravlev_restoring(z, **kw), physics.zhuravlev_potential(z, **kw),
                    p["qi"], sm.output[0], plain_caption(sm.params.caption),
                    grazing_level=physics.grazing_energy(**kw))
