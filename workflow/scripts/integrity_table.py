"""Rule integrity_table: results/tables/integrity.csv from every integrity dataset."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_inputs  # noqa: E402
from roll.io import write_csv  # noqa: E402
from roll.mapping.integrity_summary import SUMMARY_COLUMNS, summary_rows  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
rows = summary_rows(read_inputs(sm.input.data, sm.params.expect))
print(f"{len(rows)} rows")
write_csv(sm.output[0], rows, SUMMARY_COLUMNS)
