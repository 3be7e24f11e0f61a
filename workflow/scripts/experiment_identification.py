"""Rule experiment_identification: the chapter-5 identification table (CSV)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.experiment.study import identification_table  # noqa: E402

table = identification_table()
print(table.to_string())
table.to_csv(snakemake.output[0], index=False, float_format="%.6g")  # noqa: F821
