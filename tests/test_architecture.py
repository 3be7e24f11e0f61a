"""The house rules of docs/architecture.md, checked on the source tree (issue 14).

- no module of the library is longer than MAX_LINES lines;
- no module imports an underscore name from another module;
- every public function, class and method of the library has a docstring;
- every package of src/roll/ is on the map in docs/architecture.md;
- the pipeline layer imports no numba (it keeps the rules' code inputs narrow);
- every rule's name is the name of the script it runs (``<script>`` or, where one
  script serves several rules, ``<script>_<variant>``).
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "roll"
MAX_LINES = 600
MODULES = sorted(SRC.rglob("*.py"))


def _module_name(path: Path) -> str:
    rel = path.relative_to(SRC.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_module_length(path):
    n = len(path.read_text(encoding="utf-8").splitlines())
    assert n <= MAX_LINES, f"{path.relative_to(ROOT)} has {n} lines (at most {MAX_LINES})"


def _underscore_imports(path: Path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("roll"):
            for alias in node.names:
                if alias.name.startswith("_") and not alias.name.startswith("__"):
                    yield f"{node.module}.{alias.name}"
            if any(part.startswith("_") for part in node.module.split(".")):
                yield node.module


def test_no_underscore_imports_across_modules():
    files = MODULES + sorted((ROOT / "workflow" / "scripts").glob("*.py")) + sorted(
        (ROOT / "tests").rglob("*.py"))
    bad = {str(p.relative_to(ROOT)): sorted(set(_underscore_imports(p))) for p in files}
    bad = {k: v for k, v in bad.items() if v}
    assert not bad, f"underscore names imported across modules: {bad}"


def _missing_docstrings(path: Path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    if ast.get_docstring(tree) is None:
        yield "<module>"

    def visit(body, prefix):
        for node in body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                if node.name.startswith("_"):
                    continue
                if ast.get_docstring(node) is None:
                    yield prefix + node.name
                if isinstance(node, ast.ClassDef):
                    yield from visit(node.body, f"{prefix}{node.name}.")

    yield from visit(tree.body, "")


def test_every_public_function_has_a_docstring():
    bad = {_module_name(p): list(_missing_docstrings(p)) for p in MODULES}
    bad = {k: v for k, v in bad.items() if v}
    assert not bad, f"public names without a docstring: {bad}"


def test_architecture_map_names_every_package():
    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 200
    packages = sorted(p.parent.name for p in SRC.glob("*/__init__.py"))
    missing = [p for p in packages if f"{p}/" not in text]
    assert not missing, f"docs/architecture.md does not map the packages {missing}"


def test_pipeline_layer_imports_no_numba():
    for path in sorted((SRC / "pipeline").glob("*.py")):
        text = path.read_text(encoding="utf-8")
        assert not re.search(r"^\s*(from|import) numba", text, re.M), path.name


def test_rule_names_are_script_names():
    bad = []
    for smk in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        text = smk.read_text(encoding="utf-8")
        for m in re.finditer(r"^\s*rule (\w+):(.*?)(?=^\s*rule \w+:|\Z)", text, re.M | re.S):
            name, body = m.group(1), m.group(2)
            s = re.search(r"script:\s*\n\s*\"([^\"]+)\"", body)
            stem = s and Path(s.group(1)).stem
            if s and not (name == stem or name.startswith(stem + "_")):
                bad.append(f"{smk.name}: rule {name} runs {s.group(1)}")
    assert not bad, bad
