"""The memory estimates the CLI refuses runs by (roll.cli.common.check_memory) against
the peak resident memory measured for the same runs: an estimate must not be below
the measured peak (a run it admits must fit) and at most twice it (a run it refuses
must really be large).  Each case runs in its own process; the peak is that
process's VmHWM.  Sizes are chosen so the arrays (100-600 MiB) dominate the
process's own ~220 MiB."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from roll.params import RollParams

# VmHWM (the peak resident memory of this process image), not ru_maxrss: Linux keeps
# ru_maxrss across fork and exec, so a child of a large pytest process would report
# the parent's size.
PROBE = """
import json, sys
from roll.cli import main
try:
    main(sys.argv[1:] + ["--quiet"])
except SystemExit as exc:
    if exc.code:
        raise
hwm = next(line for line in open("/proc/self/status") if line.startswith("VmHWM:"))
print(json.dumps(int(hwm.split()[1]) * 1024))
"""


def _peak(argv, tmp_path) -> int:
    out = tmp_path / "run.nc"
    r = subprocess.run([sys.executable, "-c", PROBE, *argv, "--out", str(out)],
                       capture_output=True, text=True, env=dict(os.environ), check=False)
    assert r.returncode == 0, r.stderr[-2000:]
    assert out.is_file()
    return json.loads(r.stdout.strip().splitlines()[-1])


def _basin_estimate(n, n_a, keep):
    from roll.cli.basin import memory

    return memory(RollParams(model="elastic", nu=0.88, a=0.1), n, n_a, keep)


CASES = {
    # name: (argv, estimate)
    "basin n=1001, 2 periods": (["basin", "--a", "0.1", "--n", "1001", "--periods", "2"],
                                lambda: _basin_estimate(1001, 1, 3)),
    "basin n=701, 63 periods (64 strobes kept)": (
        ["basin", "--a", "0.1", "--n", "701", "--periods", "63", "--steps-per-period", "32"],
        lambda: _basin_estimate(701, 1, 64)),
    "sf n=401, 21 amplitudes": (
        ["sf", "--a-min", "0", "--a-max", "0.2", "--a-step", "0.01", "--n", "401",
         "--periods", "1"], lambda: _basin_estimate(401, 21, 2)),
    "simulate 2.56e6 dense rows": (
        ["simulate", "--a", "0.1", "--periods", "20000", "--steps-per-period", "128"],
        lambda: __import__("roll.cli.simulate", fromlist=["memory"]).memory(20000, 128)),
}


@pytest.mark.parametrize("name", list(CASES))
def test_estimate_bounds_measured_peak(name, tmp_path):
    argv, estimate = CASES[name]
    peak, est = _peak(argv, tmp_path), estimate()
    print(f"{name}: measured {peak / 2**20:.0f} MiB, estimated {est / 2**20:.0f} MiB "
          f"(ratio {est / peak:.2f})")
    assert peak <= est <= 2.0 * peak, (name, peak / 2**20, est / 2**20)
