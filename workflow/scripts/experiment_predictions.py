"""Rule experiment_predictions: maximum positive roll and % reduction beside the thesis."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_inputs  # noqa: E402
from roll.io import write_frame  # noqa: E402
from roll.experiment.tables import predictions_table  # noqa: E402

one_line_errors()
table = predictions_table(read_inputs(snakemake.input.responses, snakemake.params.expect))  # noqa: F821
print(table.to_string())
write_frame(snakemake.output[0], table, float_format="%.6g")  # noqa: F821
