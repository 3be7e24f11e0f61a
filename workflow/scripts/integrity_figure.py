"""Rule integrity_figure: one figure of the integrity stage (roll.plots.integrity)."""
import sys

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)  # noqa: F821

import yaml  # noqa: E402

from roll.checks import one_line_errors, read_inputs  # noqa: E402
from roll.pipeline.common import plain_caption  # noqa: E402
from roll.pipeline.integrity import thesis_thresholds  # noqa: E402
from roll.plots.integrity import FIGURES  # noqa: E402

one_line_errors()
sm = snakemake  # noqa: F821
entry = sm.params.figure
datasets = read_inputs(sm.input.data, sm.params.expect)
claims = yaml.safe_load(open(sm.input.claims, encoding="utf-8"))["claims"]
nu = entry.get("nu", datasets[0].attrs.get("nu"))
FIGURES[entry["kind"]](datasets, entry, out=sm.output[0], thesis_figure=entry["thesis"],
                       caption=plain_caption(sm.params.caption),
                       thresholds=thesis_thresholds(claims, nu) if nu is not None else {})
