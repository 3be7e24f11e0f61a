"""Rule regime_table: the regime claims as CSV (regimes found, does the thesis's occur)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_input  # noqa: E402
from roll.replication.regime_table import claims_table, write_table  # noqa: E402

one_line_errors()
rows = claims_table(read_input(snakemake.input.claims, snakemake.params.expect[snakemake.input.claims]))  # noqa: F821
print(f"{sum(r['occurs'] == 'yes' for r in rows)} of {len(rows)} thesis regimes occur")
write_table(rows, snakemake.output[0])  # noqa: F821
