"""Rule experiment_sensitivity: maximum positive roll at reduced wave amplitudes."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.experiment.study import excitation_sensitivity  # noqa: E402

one_line_errors()
sm, p = snakemake, snakemake.params  # noqa: F821
eta = float(read_input(sm.input.calibration, p.expect[sm.input.calibration])["eta"])
sim = {k: v for k, v in p.simulation.items() if k != "max_events"}
ds = excitation_sensitivity(p.model, p.excitation, eta=eta, barriers_deg=p.barriers,
                            **p.sensitivity, **sim)
write_netcdf(ds, sm.output[0], inputs={**{k: v for k, v in p.items() if k != "expect"}, "eta": eta})
