"""Rule experiment_sensitivity_table: the sensitivity dataset as a CSV table."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.io import write_frame  # noqa: E402
from roll.experiment.tables import sensitivity_table  # noqa: E402

one_line_errors()
table = sensitivity_table(read_input(snakemake.input.sensitivity,  # noqa: F821
                                              snakemake.params.expect[snakemake.input.sensitivity]))  # noqa: F821
print(table.to_string())
write_frame(snakemake.output[0], table, float_format="%.6g")  # noqa: F821
