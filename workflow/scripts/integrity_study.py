"""Rule integrity_study: the run-length or grid-resolution study of the integrity stage."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.integrate.batch import set_threads  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.mapping.integrity_study import STUDIES  # noqa: E402
from roll.pipeline.integrity import inputs_hash, study_arguments  # noqa: E402

sm = snakemake  # noqa: F821
run = sm.params.run
ds = STUDIES[run["study"]](**study_arguments(run, sm.params.physics, sm.params.numerics),
                           threads=set_threads(sm.threads))
print(ds)
write_netcdf(ds, sm.output[0], inputs=inputs_hash(run, sm.params.physics, sm.params.numerics))
