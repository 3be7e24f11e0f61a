"""Shared test set-up: src/ on the path, and the smoke workflow run used by
tests/workflow/test_workflow.py and tests/workflow/test_golden.py (one run per session)."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "src") not in sys.path:  # allow running without an editable install
    sys.path.insert(0, str(ROOT / "src"))

COPIED = ("Snakefile", "workflow", "config", "src", "docs", "profiles")
SMOKE = ("--configfile", "config/smoke.yaml")
#: The browser of the report tests (marker ``browser``; Debian's chromium package).
CHROMIUM = Path("/usr/bin/chromium")
_DESELECTED_BROWSER = pytest.StashKey[int]()


def pytest_collection_modifyitems(config, items):
    """Group the tests for pytest-xdist, and deselect the ``browser`` tests where
    /usr/bin/chromium is missing (and say so in the summary,
    :func:`pytest_terminal_summary`): not skipped, not passed.

    The suite runs on two processes (``-n 2 --dist loadgroup``, pyproject.toml's
    addopts; ``-n 0`` runs it in one).  A group runs whole on one process: every
    module that uses the session's smoke workflow run (:func:`smoke_run`) is in the
    group ``smoke``, so that run is made once; every other module is a group of its
    own, so its module-scoped fixtures are made once."""
    uses_smoke = {item.module.__name__ for item in items
                  if "smoke_run" in getattr(item, "fixturenames", ())}
    for item in items:
        module = item.module.__name__
        item.add_marker(pytest.mark.xdist_group("smoke" if module in uses_smoke else module))
    if CHROMIUM.exists():
        return
    browser = [item for item in items if item.get_closest_marker("browser")]
    if browser:
        items[:] = [item for item in items if not item.get_closest_marker("browser")]
        config.hook.pytest_deselected(items=browser)
        config.stash[_DESELECTED_BROWSER] = len(browser)


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    """The note on deselected browser tests."""
    n = config.stash.get(_DESELECTED_BROWSER, 0)
    if not n and not CHROMIUM.exists() and getattr(config.option, "numprocesses", None):
        n = "the"  # pytest-xdist: the workers deselected them, this process did not count
    if n:
        terminalreporter.write_line(
            f"NOTE: {n} browser test(s) deselected: {CHROMIUM} is not installed "
            "(apt-get install chromium; .ci/run installs it)", yellow=True, bold=True)


def copy_repo(dst: Path) -> Path:
    """Copy what the workflow needs into ``dst`` (no caches, no results)."""
    ignore = shutil.ignore_patterns("__pycache__", "*.egg-info", "*.pyc")
    for name in COPIED:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dst / name, ignore=ignore)
        else:
            shutil.copy2(src, dst / name)
    return dst


def numba_cache_env() -> dict[str, str]:
    """os.environ with one numba cache base for every child process of the session:
    ``$ROLL_NUMBA_CACHE_BASE``, else ``$NUMBA_CACHE_DIR``, else ``<repo>/.numba_cache``
    (as NUMBA_CACHE_DIR; roll keys it by the source hash)."""
    base = (os.environ.get("ROLL_NUMBA_CACHE_BASE") or os.environ.get("NUMBA_CACHE_DIR")
            or str(ROOT / ".numba_cache"))
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "ROLL_NUMBA_CACHE_BASE")}
    env["NUMBA_CACHE_DIR"] = base
    return env


def snakemake(repo: Path, *args: str, timeout: float = 600,
              env: dict | None = None) -> subprocess.CompletedProcess:
    """Run snakemake in ``repo`` (PYTHONPATH=src, as a user without an install;
    ``env``: extra environment variables).

    The run shares this session's numba cache (:func:`numba_cache_env`): the kernels
    are cached by their path inside the package (roll.numba_cache), so a scratch copy
    of the same source loads what another copy compiled instead of compiling again.
    """
    run_env = numba_cache_env()
    run_env.update(env or {})
    run_env["PYTHONPATH"] = "src"
    return subprocess.run(
        [sys.executable, "-m", "snakemake", *args], cwd=repo, env=run_env,
        capture_output=True, text=True, timeout=timeout,
    )


def output(res: subprocess.CompletedProcess) -> str:
    return res.stdout + res.stderr


def job_stats(text: str) -> dict[str, int]:
    """The "Job stats" table of a (dry) run as {rule: count}, without "total"."""
    if "Nothing to be done" in text:
        return {}
    block = text.split("Job stats:", 1)[1]
    stats = {}
    for line in block.splitlines()[3:]:
        m = re.fullmatch(r"\s*(\w+)\s+(\d+)\s*", line)
        if not m:
            break
        stats[m.group(1)] = int(m.group(2))
    stats.pop("total", None)
    return stats


@pytest.fixture(scope="session")
def smoke_run(tmp_path_factory):
    """The smoke workflow (config/smoke.yaml) run once in a scratch copy, with the
    figure check on (ROLL_FIGURE_CHECK=1: a figure that fails roll.plots.quality
    fails its job, and so this run)."""
    work = copy_repo(tmp_path_factory.mktemp("smoke"))
    res = snakemake(work, "-j2", *SMOKE, timeout=1800, env={"ROLL_FIGURE_CHECK": "1"})
    assert res.returncode == 0, output(res)
    return work


