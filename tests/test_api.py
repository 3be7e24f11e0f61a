"""The top-level API of ``roll`` (issue 17): light to import, every name documented,
and the README's example runs as printed."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import roll

ROOT = Path(__file__).resolve().parents[1]


def test_import_roll_loads_no_numba_and_no_xarray():
    code = ("import sys, os; env = dict(os.environ); import roll; "
            "assert 'numba' not in sys.modules and 'xarray' not in sys.modules; "
            "assert dict(os.environ) == env; print(len(roll.__all__))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert int(out.stdout) == len(roll.__all__)


def test_every_api_name_resolves_and_has_a_docstring():
    for name in roll.__all__:
        if name == "__version__":
            continue
        obj = getattr(roll, name)
        assert obj.__doc__ and obj.__doc__.strip(), name
    assert set(roll.__all__) <= set(dir(roll))


def test_unknown_attribute_is_an_attribute_error():
    try:
        roll.no_such_thing  # noqa: B018
    except AttributeError as exc:
        assert "no_such_thing" in str(exc)
    else:
        raise AssertionError("roll.no_such_thing did not raise")


def test_readme_example_runs(tmp_path):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    m = re.search(r"<!-- api-example: tests/test_api.py runs this block -->\n```python\n(.*?)```",
                  text, re.S)
    assert m, "README has no API example block"
    script = tmp_path / "example.py"
    script.write_text(m.group(1))
    out = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True,
                         text=True, env=dict(os.environ), timeout=600)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].split()[0] in ("safe", "capsized")
    sf = float(lines[1].split("=")[1])
    assert 0.0 <= sf <= 1.0
    assert (tmp_path / "case.nc").stat().st_size > 0
    assert (tmp_path / "basin.png").stat().st_size > 10_000
    # the regime name is one of the classifier's words
    from roll.analysis.regimes import REGIMES
    assert lines[3] in REGIMES + ("modulated", "chaotic", "unresolved")
