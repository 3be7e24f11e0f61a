"""Rule eqdamp_table: thesis value and reproduced value of the three quoted errors."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.io import write_frame  # noqa: E402
from roll.eqdamp.tables import quoted_errors_table  # noqa: E402

one_line_errors()
table = quoted_errors_table(read_input(snakemake.input.sensitivity,  # noqa: F821
                                                 snakemake.params.expect[snakemake.input.sensitivity]))  # noqa: F821
print(table.to_string())
write_frame(snakemake.output[0], table)  # noqa: F821
