"""Rule experiment_identification: the chapter-5 identification table (CSV)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.experiment.tables import identification_table  # noqa: E402
from roll.io import write_frame  # noqa: E402

table = identification_table()
print(table.to_string())
write_frame(snakemake.output[0], table, float_format="%.6g")  # noqa: F821
