"""Rules experiment_response(_reading): free response and every barrier angle, one motor speed."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.io import write_netcdf  # noqa: E402
from roll.experiment.model import DEFAULT_READING  # noqa: E402
from roll.experiment.study import predict_responses  # noqa: E402

one_line_errors()
sm, p = snakemake, snakemake.params  # noqa: F821
eta = float(read_input(sm.input.calibration, p.expect[sm.input.calibration])["eta"])
ds = predict_responses(p.model, p.excitation, float(sm.wildcards.motor), eta, p.barriers,
                       sm.wildcards.law, **p.simulation,
                       reading=sm.wildcards.get("reading", DEFAULT_READING))
print(ds[["phi_max", "phi_min", "reduction", "n_impacts", "status"]].to_dataframe())
write_netcdf(ds, sm.output[0], inputs={**{k: v for k, v in p.items() if k != "expect"}, "eta": eta, **dict(sm.wildcards)})
