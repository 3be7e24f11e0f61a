"""Rule eqdamp_table: thesis value and reproduced value of the three quoted errors."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.io import read_netcdf  # noqa: E402
from roll.eqdamp.study import quoted_errors_table  # noqa: E402

table = quoted_errors_table(read_netcdf(snakemake.input.sensitivity))  # noqa: F821
print(table.to_string())
table.to_csv(snakemake.output[0], index=False)  # noqa: F821
