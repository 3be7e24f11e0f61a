"""Rule unperturbed_orbits: phase portraits of unperturbed orbits (thesis Fig. 3.3)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll import physics  # noqa: E402
from roll.pipeline.common import plain_caption  # noqa: E402
from roll.pipeline.unperturbed import orbit_curves  # noqa: E402
from roll.plots import unperturbed  # noqa: E402

fig, p, sm = snakemake.params.figure, snakemake.params.physics, snakemake  # noqa: F821
kw = {"qi": p["qi"], "c3": p["c3"], "c5": p["c5"]}
orbits = orbit_curves(fig["orbits"], lambda z: physics.zhuravlev_potential(z, **kw),
                      physics.grazing_energy(**kw), fig["z_range"], fig["n"])
unperturbed.fig3_03(orbits, sm.output[0], plain_caption(sm.params.caption))
