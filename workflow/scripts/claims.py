"""Rule claims: the claims registry evaluated against the pipeline's outputs."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

from roll.checks import one_line_errors  # noqa: E402
from roll.replication import claims  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
rows = claims.evaluate(claims.load_registry(sm.input.registry), {p: p for p in sm.input.data},
                      expect=sm.params.expect)
claims.write_reports(rows, sm.output.csv, sm.output.md, sm.output.html, sm.output.summary)
print(claims.status_counts(rows))
