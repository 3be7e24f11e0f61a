"""The package: metadata, no Snakemake in the library, and an import of roll that
leaves the process environment alone (the numba cache keyed by the source all the same)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tomllib

import yaml

from conftest import ROOT


def _python(code: str, **env) -> dict:
    base = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "ROLL_NUMBA_CACHE_BASE")}
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                         env={**base, "PYTHONPATH": str(ROOT / "src"), **env})
    assert res.returncode == 0, res.stderr[-3000:]
    return json.loads(res.stdout.strip().splitlines()[-1])


def test_import_roll_leaves_the_environment_alone_and_keys_the_numba_cache(tmp_path):
    code = """
import json, os, sys
before = dict(os.environ)
import roll
from roll.numba_cache import source_hash
numba_loaded = "numba" in sys.modules
import roll.integrate.kernel as k
import numba
print(json.dumps({"same_env": dict(os.environ) == before, "numba_at_import": numba_loaded,
                  "dir": roll.NUMBA_CACHE_DIR, "config": numba.config.CACHE_DIR,
                  "kernel": k.advance_step._cache._cache_path, "hash": source_hash()}))
"""
    out = _python(code, NUMBA_CACHE_DIR=str(tmp_path))
    assert out["same_env"] and not out["numba_at_import"]
    assert out["dir"] == out["config"] == str(tmp_path / out["hash"])
    assert out["kernel"].startswith(out["dir"] + os.sep)  # the kernels cache under the keyed dir
    # numba imported before roll: its live config is updated, the environment still not
    code = ("import json, os, numba; before = dict(os.environ); import roll; "
            "print(json.dumps([dict(os.environ) == before, numba.config.CACHE_DIR, roll.NUMBA_CACHE_DIR]))")
    same, config, keyed = _python(code, ROLL_NUMBA_CACHE_BASE=str(tmp_path))
    assert same and config == keyed == str(tmp_path / out["hash"])


def test_the_library_imports_without_snakemake():
    code = """
import json, pkgutil, importlib, sys
import roll
names = [m.name for m in pkgutil.walk_packages(roll.__path__, "roll.")
         if not m.name.endswith(".__main__")]  # runs the command line
for name in names:
    importlib.import_module(name)
print(json.dumps({"modules": len(names), "snakemake": sorted(m for m in sys.modules if m.startswith("snakemake"))}))
"""
    out = _python(code)
    assert out["modules"] > 40 and out["snakemake"] == [], out
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert not any(d.lower().startswith("snakemake") for d in meta["dependencies"])
    extras = meta["optional-dependencies"]
    assert any(d.startswith("snakemake") for d in extras["workflow"]) and "pygments" in extras["workflow"]
    assert "roll[workflow]" in extras["test"] and "pytest" in extras["test"]


def test_metadata_license_and_citation():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert meta["requires-python"] == ">=3.11" and meta["license"] == "MIT"
    assert meta["readme"] == "README.md" and meta["authors"] == [{"name": "roll developers"}]
    assert meta["classifiers"] and meta["keywords"]
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0" and cff["version"] == meta["version"]
    thesis = cff["preferred-citation"]
    assert thesis["type"] == "thesis" and thesis["year"] == 2012
    assert thesis["authors"][0]["family-names"] == "Grace"
    assert thesis["institution"]["name"] == "Wayne State University"
    assert thesis["title"].startswith("Analytical and experimental investigations of ships impact")
    changelog = (ROOT / "CHANGELOG.md").read_text()
    assert "## [0.2.0] - unreleased" in changelog and "## [0.1.0]" in changelog


def test_a_copy_of_the_source_elsewhere_loads_the_kernels_another_copy_compiled(tmp_path):
    """numba's default locator keys the cache by the absolute source directory; ours
    (roll.numba_cache.PackageCacheLocator) by the path inside the package, so a clone
    or a scratch copy of the same source reuses what was compiled (one shared base)."""
    import shutil
    copy = tmp_path / "elsewhere" / "src"
    shutil.copytree(ROOT / "src", copy, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    code = """
import json
import roll.integrate.rk4 as rk4
v = rk4.sin_at(3, 0.25, 0.1, 0.88)
s = rk4.sin_at.stats
print(json.dumps({"v": v, "file": rk4.__file__, "path": rk4.sin_at._cache._cache_path,
                  "hits": sum(s.cache_hits.values()), "misses": sum(s.cache_misses.values())}))
"""
    base = str(tmp_path / "cache")
    first = _python(code, ROLL_NUMBA_CACHE_BASE=base)
    second = _python(code, ROLL_NUMBA_CACHE_BASE=base, PYTHONPATH=str(copy))
    assert first["file"].startswith(str(ROOT / "src")) and second["file"].startswith(str(copy))
    assert first["path"] == second["path"] and first["path"].endswith(os.path.join("roll", "integrate"))
    assert (first["misses"], first["hits"]) == (1, 0)
    assert (second["misses"], second["hits"]) == (0, 1)
    assert second["v"] == first["v"]
    # an edited copy is another source: another keyed directory, compiled afresh
    (copy / "roll" / "integrate" / "rk4.py").write_text(
        (copy / "roll" / "integrate" / "rk4.py").read_text() + "\n# edited\n")
    third = _python(code, ROLL_NUMBA_CACHE_BASE=base, PYTHONPATH=str(copy))
    assert third["path"] != first["path"] and (third["misses"], third["hits"]) == (1, 0)
