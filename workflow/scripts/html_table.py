"""Rule html_table: one CSV table of results/tables/ as an HTML table for the report."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.replication.html import write_csv_html  # noqa: E402

sm = snakemake  # noqa: F821
write_csv_html(sm.input.csv, sm.output[0], sm.params.title)
