"""roll.pipeline.config and ``roll check-config``: the workflow's whole config check
outside Snakemake, with the file and line of a YAML syntax error (which Snakemake
itself reports without either)."""
from __future__ import annotations

from pathlib import Path

import pytest

from roll.cli import main
from roll.params import ParameterError
from roll.pipeline.config import check_workflow_config, merge

ROOT = Path(__file__).resolve().parents[2]


def test_merge_is_snakemakes():
    base = {"a": {"x": 1, "y": {"p": 1}}, "b": [1, 2], "c": 3}
    over = {"a": {"y": {"q": 2}}, "b": [9], "d": 4}
    assert merge(base, over) == {"a": {"x": 1, "y": {"p": 1, "q": 2}}, "b": [9], "c": 3, "d": 4}
    assert base["a"]["y"] == {"p": 1}  # not modified


def test_smoke_and_paper_configs_pass():
    for name in ("smoke", "paper"):
        config = check_workflow_config([ROOT / "config" / f"{name}.yaml"], ROOT)
        assert config["basins"]["n"] >= 3
    assert check_workflow_config([], ROOT)["basins"]["n"] == 101


@pytest.mark.parametrize("text, words", [
    ("physics:\n  zeta: 0.01\n  c3: [1, 2\nfoo: bar\n", ["line 4, column 4", "YAML syntax error"]),
    ("physics:\n\tzeta: 0.01\n", ["line 2", "YAML syntax error"]),
    ("basins:\n  n: 21\n  n: 31\n", ["given twice", "lines 2 and 3"]),
    ("basins:\n  n: 21.0\n", ["basins.n", "write 21, not 21.0"]),
    ("physics:\n  zeta: -1\n", ["physics.zeta"]),
    ("- 1\n- 2\n", ["not a mapping"]),
    ("figures:\n  fig9_99: {kind: potential, thesis: '9.99'}\n", ["fig9_99", "caption"]),
])
def test_bad_config_one_line(tmp_path, capsys, text, words):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(ParameterError):
        check_workflow_config([f], ROOT)
    with pytest.raises(SystemExit) as info:
        main(["check-config", str(f), "--workflow-dir", str(ROOT)])
    assert info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith("roll check-config: error: config: "), err
    for w in words:
        assert w in err, (w, err)


def test_cli_valid_and_bad_arguments(tmp_path, capsys):
    assert main(["check-config", str(ROOT / "config" / "smoke.yaml"),
                 "--workflow-dir", str(ROOT)]) == 0
    assert "valid (" in capsys.readouterr().out
    for argv, opt in ([str(tmp_path / "missing.yaml"), "--workflow-dir", str(ROOT)], "FILE"), \
                     (["--workflow-dir", str(tmp_path)], "--workflow-dir"):
        with pytest.raises(SystemExit) as info:
            main(["check-config", *argv])
        assert info.value.code == 2
        assert f"error: {opt}: " in capsys.readouterr().err
