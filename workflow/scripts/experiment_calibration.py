"""Rules experiment_calibration(_reading): wave amplitude for the reported free response span."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import write_netcdf  # noqa: E402
from roll.experiment.study import calibrate_wave_amplitude  # noqa: E402

p, sim = snakemake.params, snakemake.params.simulation  # noqa: F821
c = dict(p.calibration)
ds = calibrate_wave_amplitude(p.model, p.excitation, steps_per_period=sim["steps_per_period"],
                              phi0_deg=sim["phi0_deg"], **c)
print(ds)
write_netcdf(ds, snakemake.output[0], inputs=dict(p.items()))  # noqa: F821
