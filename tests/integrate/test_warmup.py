"""roll.integrate.batch.compile_lanes_kernel (rule numba_kernels): one job compiles the lane
kernel, and the sweep, basin, bifurcation and search jobs then load it from the
cache instead of compiling it again."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import roll

from conftest import ROOT

# The workloads of the rules that take the numba_kernels output, at smoke-like
# settings and three models (other sizes, settings and models than the warm-up).
CHECK = """
import json
from roll.integrate.batch import cache_stats
from roll.analysis.classify import ClassifySettings
from roll.mapping.basins import basin_sweep, convergence_study
from roll.mapping.charts import stability_map
from roll.mapping.bifurcation import bifurcation_sweep
from roll.mapping.search import search_initial_condition
from roll.params import Numerics, RollParams

num = Numerics(steps_per_period=64)
s = ClassifySettings(settle_max=600, lyap_periods=200, zero_one_c=8)
for model in ("elastic", "model1", "model2"):
    p = RollParams(model=model, nu=0.88, a=0.06, e=0.8)
    bifurcation_sweep(p, "a", [0.02, 0.1], n_ic=2, numerics=num, settings=s, n_samples=8)
    basin_sweep(p, [0.05, 0.1], 5, 4, num, 1, 8, 4)
    stability_map(p, [0.8, 1.0], [0.05], 5, 4, num, 1)
    search_initial_condition(p, {"regime": "period_one"}, n_ic=2, numerics=num, settings=s)
convergence_study(RollParams(model="elastic", nu=0.88, a=0.1), 5, 4, num, [3, 5], [2, 4], [32, 64])
print(json.dumps(cache_stats()))
"""


def _run(code: str, cache_base) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "ROLL_NUMBA_CACHE_BASE")}
    env.update(ROLL_NUMBA_CACHE_BASE=str(cache_base), PYTHONPATH=str(ROOT / "src"))
    res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=900)
    assert res.returncode == 0, res.stderr[-3000:]
    return json.loads(res.stdout.strip().splitlines()[-1])


def test_after_the_warm_up_no_job_compiles_the_lane_kernel(tmp_path):
    record = _run("import json; from roll.integrate.batch import compile_lanes_kernel; "
                  "print(json.dumps(compile_lanes_kernel()))", tmp_path)
    assert record["cache_dir"].startswith(str(tmp_path))
    compiled = {k for k, v in record["dispatchers"].items() if v["misses"]}
    assert {"roll.integrate.lanes.lanes_kernel", "roll.integrate.lanes.run_block", "roll.integrate.kernel.advance_step"} <= compiled
    # The workloads also use the classifier (roll/analysis), which the warm-up does not
    # compile: copy what this session has cached of it (same source, so the same keyed
    # directory name), so that the check does not spend its time compiling that; if
    # nothing is cached yet, the check compiles it, as a job would.
    keyed = Path(record["cache_dir"])
    session = Path(roll.NUMBA_CACHE_DIR)
    assert keyed.name == session.name  # the same source hash
    if (session / "roll" / "analysis").is_dir():
        shutil.copytree(session / "roll" / "analysis", keyed / "roll" / "analysis",
                        dirs_exist_ok=True)
    stats = _run(CHECK, tmp_path)
    # what the warm-up compiled is only loaded now; the rest (classifier, attractor
    # detection, scalar kernel) is compiled by the first job that needs it
    recompiled = {k for k in compiled if stats.get(k, {}).get("misses")}
    assert recompiled == set(), recompiled
    assert stats["roll.integrate.lanes.lanes_kernel"] == {"hits": 1, "misses": 0}
