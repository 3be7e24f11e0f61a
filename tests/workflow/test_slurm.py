"""Opt-in SLURM integration test (issue 8): the smoke workflow run through the
Snakemake SLURM executor with ``profiles/slurm`` on a one-node cluster on
localhost must reproduce the datasets of the local smoke run exactly.

Deselected by default (marker ``slurm``).  Run it, as root on Debian/Ubuntu, with::

    pip install -c constraints.txt -e '.[test,slurm]'
    python -m pytest -m slurm tests/workflow/test_slurm.py

It runs ``tools/slurm_localhost.sh start`` (apt-installs slurm-wlm, slurmdbd,
munge and mariadb-server if missing, starts munged, MariaDB, slurmdbd,
slurmctld and slurmd, state under /tmp/roll-slurm), the smoke workflow locally
(as the ``smoke_run`` fixture of conftest.py does) and through SLURM, each in a
scratch copy; checks with ``sacct`` that every non-local job ran as a SLURM job
that completed in the expected partition; and compares every NetCDF file under
``results/`` of the two runs with :func:`roll.golden.compare` at zero tolerance
(provenance attributes aside).  A cluster that this test started is stopped
again at the end; one that was already up is left running.

The two copies live in a ``roll-slurm-test-*`` directory of the system temporary
directory, not in pytest's numbered ``pytest-N`` base directories: any later
pytest session of the same user deletes all but the newest three of those, which
on a shared machine removed a run's files during this long test.  The directory
is removed when the test passes and kept (its path is in the failure) otherwise.
"""
from __future__ import annotations

import importlib.util
import os
import re
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

from conftest import ROOT, SMOKE, copy_repo, job_stats, output, snakemake  # shared helpers
from roll.golden import compare
from roll.io import read_netcdf

pytestmark = pytest.mark.slurm

SCRIPT = ROOT / "tools" / "slurm_localhost.sh"
STATE_DIR = os.environ.get("ROLL_SLURM_DIR", "/tmp/roll-slurm")
PARTITION = os.environ.get("ROLL_SLURM_PARTITION", "debug")
INSTALL = "pip install -c constraints.txt -e '.[test,slurm]'"
# Exact: same code, same threads, so the same floating-point operations.
EXACT = {"rtol": 0.0, "atol": 0.0}


def _slurm_env() -> dict[str, str]:
    return {**os.environ, "SLURM_CONF": f"{STATE_DIR}/etc/slurm.conf",
            "ROLL_SLURM_PARTITION": PARTITION}


def _cluster_up(env) -> bool:
    if not (shutil.which("sinfo") and shutil.which("sacct")):
        return False
    try:
        return all(subprocess.run(cmd, env=env, capture_output=True, timeout=20).returncode == 0
                   for cmd in (["sinfo", "-h"], ["sacct", "-n", "-X", "-S", "now-1hours"]))
    except subprocess.TimeoutExpired:
        return False


def _script(*args: str, env, timeout: float) -> subprocess.CompletedProcess:
    cmd = ["bash", str(SCRIPT), *args]
    if os.geteuid() != 0:
        if not shutil.which("sudo"):
            pytest.fail("tools/slurm_localhost.sh must run as root (apt-get, daemons) and "
                        "sudo is not available: run the test as root")
        cmd = ["sudo", "-n", "--preserve-env=ROLL_SLURM_DIR,ROLL_SLURM_PARTITION", *cmd]
    return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def slurm_cluster():
    """The one-node cluster of tools/slurm_localhost.sh, up; yields the client env."""
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        pytest.fail("snakemake-executor-plugin-slurm is not installed; install it with "
                    f"`{INSTALL}` (from the repository root) and rerun")
    env = _slurm_env()
    was_up = _cluster_up(env)
    res = _script("start", env=env, timeout=1800)
    assert res.returncode == 0, f"tools/slurm_localhost.sh start failed:\n{res.stdout}{res.stderr}"
    assert _cluster_up(env), f"cluster not answering after start:\n{res.stdout}{res.stderr}"
    yield env
    if not was_up:
        _script("stop", env=env, timeout=300)


def _sacct_jobs(run_id: str, env) -> list[dict[str, str]]:
    """The SLURM allocations named ``run_id`` (the executor names every job after its
    run ID), as dicts of the sacct fields."""
    fields = ["JobID", "State", "Partition", "ExitCode", "Comment"]
    res = subprocess.run(
        ["sacct", "-n", "-X", "-P", "--name", run_id, "-S", "now-2days",
         "-o", ",".join(fields)],
        env=env, capture_output=True, text=True, timeout=60, check=True)
    return [dict(zip(fields, line.split("|", len(fields) - 1)))
            for line in res.stdout.splitlines() if line.strip()]


def _netcdfs(repo: Path) -> set[Path]:
    return {p.relative_to(repo) for p in (repo / "results").rglob("*.nc")}


def test_smoke_workflow_through_slurm_matches_local_run(slurm_cluster, monkeypatch):
    scratch = Path(tempfile.mkdtemp(prefix="roll-slurm-test-"))
    print(f"scratch directory (kept if the test fails): {scratch}")
    (scratch / "local").mkdir()
    (scratch / "slurm").mkdir()
    local = copy_repo(scratch / "local")
    t0 = time.monotonic()
    res = snakemake(local, "-j2", *SMOKE, timeout=1800)  # as the smoke_run fixture
    assert res.returncode == 0, output(res)
    t_local = time.monotonic() - t0

    for key in ("SLURM_CONF", "ROLL_SLURM_PARTITION"):
        monkeypatch.setenv(key, slurm_cluster[key])
    work = copy_repo(scratch / "slurm")
    args = ("--workflow-profile", "profiles/slurm", *SMOKE,
            # sacct explicitly (the plugin's default when sacct exists); a short first
            # wait before status checks keeps the test's wall time down.
            "--slurm-status-command", "sacct",
            "--slurm-init-seconds-before-status-checks", "10")
    t0 = time.monotonic()
    try:
        res = snakemake(work, *args, timeout=5400)
    except subprocess.TimeoutExpired as exc:
        text = (exc.stdout or "") + (exc.stderr or "")
        text = text.decode() if isinstance(text, bytes) else text
        m = re.search(r"SLURM run ID: (\S+)", text)
        if m:
            subprocess.run(["scancel", "--name", m.group(1)], env=slurm_cluster)
        raise
    t_slurm = time.monotonic() - t0
    log = output(res)
    m = re.search(r"SLURM run ID: (\S+)", log)
    if res.returncode != 0 and m:
        subprocess.run(["scancel", "--name", m.group(1)], env=slurm_cluster)
    assert res.returncode == 0, log[-20000:]
    assert m, "no 'SLURM run ID' in the log: did the SLURM executor run?\n" + log[-5000:]

    # Every non-local job went through SLURM, completed, in the expected partition.
    submitted = dict(re.findall(r"Job (\d+) has been submitted with SLURM jobid (\d+)", log))
    jobs = _sacct_jobs(m.group(1), slurm_cluster)
    counts = job_stats(log)
    remote = sum(counts.values()) - counts.get("all", 0)  # `all` is the only local rule
    assert len(submitted) == remote > 0, (len(submitted), counts)
    assert {j["JobID"] for j in jobs} == set(submitted.values())
    bad = [j for j in jobs if (j["State"], j["ExitCode"], j["Partition"])
           != ("COMPLETED", "0:0", PARTITION)]
    assert not bad, bad
    rules = {re.match(r"rule_(\w+?)(?:_wildcards_.*)?$", j["Comment"]) for j in jobs}
    assert None not in rules, [j["Comment"] for j in jobs]  # AccountingStoreFlags=job_comment
    assert {r.group(1) for r in rules} == set(counts) - {"all"}

    # The SLURM run's datasets equal the local run's, bit for bit (provenance aside).
    names = _netcdfs(local)
    assert names and _netcdfs(work) == names, sorted(_netcdfs(work) ^ names)
    problems = []
    for name in sorted(names):
        try:
            compare(read_netcdf(work / name), read_netcdf(local / name), EXACT)
        except AssertionError as exc:
            problems.append(f"{name}: {exc}")
    assert not problems, "\n".join(problems)
    print(f"SLURM run {m.group(1)}: {len(jobs)} SLURM jobs completed "
          f"({len(counts) - 1} rules) in {t_slurm:.0f} s; {len(names)} datasets identical "
          f"to the local run ({t_local:.0f} s)")
    shutil.rmtree(scratch)
