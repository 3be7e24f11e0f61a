"""Rule panel_search_table: the outcome of every regime search as CSV."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors, read_inputs  # noqa: E402
from roll.mapping.search import search_table, write_search_table  # noqa: E402

one_line_errors()
rows = search_table(read_inputs(snakemake.input.searches, snakemake.params.expect))  # noqa: F821
print(f"{sum(r['found'] == 'yes' for r in rows)} of {len(rows)} target regimes found")
write_search_table(rows, snakemake.output[0])  # noqa: F821
