"""Rule figure_list: every thesis figure of chapters 3-5, drawn by which figure or why not."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.replication.figure_list import write_table  # noqa: E402

sm = snakemake  # noqa: F821
rows = write_table(sm.params.figures, sm.input.registry, sm.output[0])
print(sum(r["status"] != "not regenerated" for r in rows), "of", len(rows), "thesis figures regenerated")
