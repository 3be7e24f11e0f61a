"""Rule first_passage: Monte Carlo mean first-passage time against stochastic averaging
of the energy (roll.mapping.first_passage.first_passage_comparison)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.integrate.batch import set_threads  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.mapping.first_passage import first_passage_comparison  # noqa: E402
from roll.pipeline.random_seas import first_passage_arguments, inputs_hash  # noqa: E402

sm = snakemake  # noqa: F821
ds = first_passage_comparison(**first_passage_arguments(sm.params.run, sm.params.physics,
                                                        sm.params.numerics),
                              threads=set_threads(sm.threads))
write_netcdf(ds, sm.output[0], inputs=inputs_hash(sm.params.run, sm.params.physics, sm.params.numerics))
