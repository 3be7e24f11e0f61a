"""Rule bifurcation_sweep: classify a grazing-orbit sample along one diagram's sweep."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.integrate.batch import set_threads  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.pipeline.common import hashed_inputs  # noqa: E402
from roll.mapping.bifurcation import bifurcation_sweep  # noqa: E402
from roll.pipeline.bifurcation import sweep_arguments  # noqa: E402

sm = snakemake  # noqa: F821
args = sweep_arguments(sm.params.sweep["entry"], sm.params.sweep, sm.params.physics, sm.params.numerics)
ds = bifurcation_sweep(**args, threads=set_threads(sm.threads))
print({name: int(n) for name, n in zip(ds["regime_id"].attrs["flag_meanings"].split(),
                                       ds["regime_count"].values.sum(axis=0))})
write_netcdf(ds, sm.output[0], inputs=hashed_inputs(sm.params.sweep, sm.params.physics, sm.params.numerics))
