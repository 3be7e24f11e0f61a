"""Trust in the workflow's outputs: determinism across reruns and -j1 / -j2,
selective reruns after a config change, and recovery from an interrupted run.

Uses the session's smoke run (tests/conftest.py) as the reference."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

from conftest import SMOKE, copy_repo, numba_cache_env, output, snakemake
from roll.io import read_netcdf

pytestmark = pytest.mark.workflow

TARGETS = ("results/basins/elastic_nu0.88_e1.nc", "results/sf/model1_nu0.88_e0.8.nc",
           "results/maps/elastic_e1.nc", "results/eqdamp/surface_wide.nc")
# the sweep jobs among TARGETS (one job each in the smoke config) and their logs:
# results/{stage}/{name}.nc is logged to results/logs/{stage}/{name}.log
SWEEP_LOGS = {t: t.replace("results/", "results/logs/", 1).removesuffix(".nc") + ".log"
              for t in TARGETS if t.split("/")[1] in ("basins", "sf", "maps")}


def assert_same_data(a_path, b_path):
    a, b = read_netcdf(a_path), read_netcdf(b_path)
    assert set(a.variables) == set(b.variables), a_path
    for v in a.variables:
        x, y = a[v].values, b[v].values
        if x.dtype.kind == "f":
            assert np.array_equal(x, y, equal_nan=True), (a_path, v)
        else:
            assert np.array_equal(x, y), (a_path, v)


def test_j1_rerun_is_bit_identical_to_the_j2_smoke_run(smoke_run, tmp_path_factory):
    """A fresh -j1 run of a few stages gives the same numbers, bit for bit, as the
    -j2 smoke run (different scheduling, thread counts and processes)."""
    work = copy_repo(tmp_path_factory.mktemp("j1"))
    res = snakemake(work, "-j1", *TARGETS, *SMOKE, timeout=1200)
    assert res.returncode == 0, output(res)
    for t in TARGETS:
        assert_same_data(work / t, smoke_run / t)


def test_changing_one_study_parameter_reruns_only_its_jobs(smoke_run):
    """basins.sf.periods changes only the S_f sweeps and what is drawn from them."""
    cfg = yaml.safe_load((smoke_run / "config" / "smoke.yaml").read_text())
    cfg["basins"]["sf"]["periods"] = cfg["basins"]["sf"]["periods"] + 1
    # same key order as the original: params dicts are compared with their order
    (smoke_run / "config" / "smoke_changed.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    try:
        res = snakemake(smoke_run, "-n", "--configfile", "config/smoke_changed.yaml")
        assert res.returncode == 0, output(res)
        text = output(res)
        planned = {line.split()[1].rstrip(":") for line in text.splitlines()
                   if line.startswith(("rule ", "localrule "))}
        assert "basin_sweep_sf" in planned, planned  # one job per sweep in the smoke config
        # html_table: the report's HTML view of the changed thresholds table
        allowed = {"basin_sweep_sf", "basin_figure", "basin_thresholds", "html_table", "claims",
                   "all"}
        assert planned <= allowed, planned - allowed
        assert "wildcards: fig=fig3_09" not in text  # basin panels are not S_f sweeps
    finally:
        (smoke_run / "config" / "smoke_changed.yaml").unlink()


def _netcdf_files(root):
    return sorted(p for p in (root / "results").rglob("*.nc") if not p.name.startswith("."))


def test_interrupted_run_finishes_with_the_same_datasets(smoke_run, tmp_path_factory):
    """Kill snakemake (and its jobs) in the middle of the sweeps: no truncated NetCDF
    is left under a final name, and a restart finishes with identical datasets."""
    work = copy_repo(tmp_path_factory.mktemp("interrupted"))
    env = numba_cache_env()
    env["PYTHONPATH"] = "src"
    proc = subprocess.Popen([sys.executable, "-m", "snakemake", "-j2", *TARGETS, *SMOKE],
                            cwd=work, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    # Kill while a sweep job is in flight: its script has opened its log, and its
    # dataset is not there yet. (Waiting for a file under results/sf/ raced: with one
    # chunk per sweep that file is a final target, and it can be the last to finish.)
    in_flight = None
    deadline = time.time() + 600
    try:
        while time.time() < deadline and proc.poll() is None and in_flight is None:
            in_flight = next((t for t, log in SWEEP_LOGS.items()
                              if (work / log).is_file() and not (work / t).exists()), None)
            if in_flight is None:
                time.sleep(0.05)
        assert proc.poll() is None, "the run ended before it could be interrupted"
        os.killpg(proc.pid, signal.SIGKILL)
        assert in_flight is not None, "no sweep job started within 600 s"
    finally:
        proc.wait(timeout=60)
    for path in _netcdf_files(work):  # every file under a final name is complete
        read_netcdf(path)
    assert not (work / in_flight).exists(), f"{in_flight} finished before the kill"
    res = snakemake(work, "--unlock", *SMOKE)
    assert res.returncode == 0, output(res)
    res = snakemake(work, "-j2", "--rerun-incomplete", *TARGETS, *SMOKE, timeout=1200)
    assert res.returncode == 0, output(res)
    for t in TARGETS:
        assert_same_data(work / t, smoke_run / t)
