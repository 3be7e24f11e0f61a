"""The workflow's config: studies, and the whole config check outside Snakemake
(``roll check-config``).

**Studies.**  A study is a named config: the thesis replication is the study
:data:`THESIS_STUDY` (``config/config.yaml``, with ``config/smoke.yaml`` or
``config/paper.yaml`` merged over it), the default.  Any other study is read
*alone*, not over the thesis config, so that it plans only what it asks for:
``--config study=NAME`` reads ``config/studies/NAME.yaml`` (then any
``--configfile`` files over it), and a ``--configfile`` that sets ``study: NAME``
is a study by itself.  Keys the study leaves out take the schema's defaults (the
physics of the thesis ship, the numerics, the basin settings); it has no
equivalent-damping or chapter-5 stage unless it declares one, and it is never
compared with the thesis's claims.  Its outputs live in its own working
directory, :func:`study_dir` (``results/NAME/``), with the thesis's layout inside
(``results/figures/...``) and its own ``.snakemake``, so it never touches another
study's files and two studies can run at once.

Snakemake parses every ``--configfile`` itself before the Snakefile runs, so a YAML
syntax error there stops it with "Config file is not valid JSON or YAML" and no
file or line.  :func:`check_workflow_config` runs the same chain as
workflow/rules/common.smk and the stage files, on the same files, without
Snakemake: each file read strictly (:func:`~roll.pipeline.common.check_config_files`:
syntax errors with their line and column, keys given twice), merged over the
Snakefile's ``config/config.yaml`` as Snakemake merges them (mappings key by key,
any other value replaced), the schema, the cross-field checks of the physics and
numerics blocks and of every stage, and the caption file of every figure.
"""
from __future__ import annotations

import copy
import re
from collections.abc import Mapping, Sequence
from pathlib import Path

from roll.params import ParameterError
from roll.pipeline import (basins, bifurcation, eqdamp, experiment, integrity, random_seas,
                           responses)
from roll.pipeline.common import (THESIS_STUDY, check_config_files, check_globals, is_thesis,
                                  study_of, validate_config)

STUDIES = Path("config") / "studies"
#: A study name: a folder name that is safe everywhere.
STUDY_NAME = re.compile(r"^[a-z][a-z0-9_]{0,40}$")
#: The folders of the thesis study's results/: no study may be named like one, so a
#: study's folder results/NAME/ never mixes with them (tests/workflow/test_studies.py
#: checks that the thesis writes nowhere else).
THESIS_RESULT_FOLDERS = frozenset({
    "basins", "benchmarks", "bifurcation", "cache", "convergence", "eqdamp", "experiment",
    "figures", "integrity", "logs", "maps", "random_seas", "report", "search", "sf", "sims",
    "tables"})
#: The config file of the Snakefile (``configfile:``), relative to the workflow directory.
BASE_CONFIG = Path("config") / "config.yaml"
SCHEMA = Path("workflow") / "schemas" / "config.schema.yaml"
CAPTIONS = Path("workflow") / "report"


def merge(base: Mapping, over: Mapping) -> dict:
    """``over`` merged into a copy of ``base`` as Snakemake merges config files:
    mappings key by key, recursively; any other value of ``over`` replaces."""
    out = copy.deepcopy(dict(base))
    for key, value in over.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load(path) -> dict:
    """The mapping of one config file (already checked by check_config_files)."""
    import yaml  # noqa: PLC0415 - the workflow extra

    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    if data is None:
        return {}
    if not isinstance(data, Mapping):
        raise ParameterError(f"{path}: the top level is a {type(data).__name__}, not a "
                             "mapping (allowed: 'key: value' lines)", str(path))
    return dict(data)


def figure_entries(config: Mapping):
    """(config section, figure id, entry) of every figure of the config: ``figures``,
    ``bifurcation.diagrams``, ``eqdamp.figures``, ``experiment.figures``,
    ``integrity.figures`` and ``random_seas.figures``."""
    out = [("figures", f, e) for f, e in (config.get("figures") or {}).items()]
    out += [("bifurcation.diagrams", f, e)
            for f, e in ((config.get("bifurcation") or {}).get("diagrams") or {}).items()]
    for section in ("eqdamp", "experiment", "integrity", "random_seas"):
        out += [(f"{section}.figures", f, e)
                for f, e in ((config.get(section) or {}).get("figures") or {}).items()]
    return out


def caption_figures(config: Mapping) -> list[tuple[str, str]]:
    """(config section, figure id) of every figure that needs a caption file."""
    return [(section, name) for section, name, _ in figure_entries(config)]


def label_figures(config: Mapping) -> None:
    """Give every figure its ``thesis`` label, in place: the thesis study's figures
    must name their thesis figure (ParameterError naming the key); a study's figure
    without one is labelled by its id."""
    thesis = is_thesis(config)
    for section, name, entry in figure_entries(config):
        if "thesis" not in entry:
            if thesis:
                raise ParameterError(f"{section}.{name}.thesis: is required in the thesis "
                                     "study (allowed: a thesis figure number, e.g. \"3.5\")",
                                     f"{section}.{name}.thesis")
            entry["thesis"] = name


def default_caption(config: Mapping, name: str) -> str:
    """The caption of a study's figure that has no caption file: what it is and the
    settings of its config entry (RST)."""
    entry = next((e for _, f, e in figure_entries(config) if f == name), {})
    settings = "; ".join(f"{k} = {v}" for k, v in entry.items()
                         if k not in ("kind", "thesis") and not isinstance(v, (list, dict)))
    what = str(entry.get("kind", "figure")).replace("_", " ")
    text = (f"**{name}**: {what} of the study *{study_of(config)}*, drawn by roll from its "
            "config (no caption file; workflow/report/<figure>.rst would replace this text).")
    return f"{text} *Settings:* {settings}." if settings else text


def study_dir(workflow_dir, name: str) -> Path:
    """The working directory of study ``name`` (the thesis: the workflow directory)."""
    root = Path(workflow_dir)
    return root if name == THESIS_STUDY else root / "results" / name


def available_studies(workflow_dir) -> list[str]:
    """The study names of ``config/studies/*.yaml``, and the thesis's."""
    found = sorted(f.stem for f in (Path(workflow_dir) / STUDIES).glob("*.yaml"))
    return [THESIS_STUDY, *found]


def study_config(config: Mapping, overwrite: Mapping, configfiles: Sequence,
                 workflow_dir) -> tuple[str, dict | None]:
    """(study name, its config) from what Snakemake read: ``config`` (config.yaml with
    the ``configfiles`` and the ``--config`` values ``overwrite`` merged over it).

    For the thesis study the config is left as it is (None is returned for it).  For
    any other study the config is built again without config/config.yaml under it:
    ``config/studies/NAME.yaml`` (if there is one), each of ``configfiles`` and
    ``overwrite``, merged in that order.  Raises :class:`ParameterError` naming the
    ``study`` key for a bad name or a study with no file."""
    name = str(overwrite.get("study") or config.get("study") or THESIS_STUDY)
    if not STUDY_NAME.match(name):
        raise ParameterError(f"study: {name!r} is not a study name (allowed: lower-case "
                             "letters, digits and _, starting with a letter, at most 41)",
                             "study")
    if name in THESIS_RESULT_FOLDERS:
        raise ParameterError(f"study: {name!r} is the name of a folder of the thesis's results/ "
                             f"(allowed: any other name; taken: "
                             f"{', '.join(sorted(THESIS_RESULT_FOLDERS))})", "study")
    if name == THESIS_STUDY:
        return name, None
    root = Path(workflow_dir)
    layers = [Path(f) for f in configfiles]
    own = root / STUDIES / f"{name}.yaml"
    if own.is_file():
        layers = [own, *[f for f in layers if f.resolve() != own.resolve()]]
    elif not any(load(f).get("study") == name for f in layers):
        raise ParameterError(f"study: no study {name!r}: no {STUDIES / (name + '.yaml')} and "
                             "no --configfile that sets 'study: " + name + "' (allowed: "
                             + ", ".join(available_studies(root)) + ")", "study")
    check_config_files(layers)
    out: dict = {}
    for f in layers:
        out = merge(out, load(f))
    out = merge(out, overwrite)
    out["study"] = name
    # the schema's default convergence cases are the thesis's: a study asks for its own
    out.setdefault("basins", {}).setdefault("convergence", {}).setdefault("cases", [])
    return name, out


def check_workflow_config(files: Sequence, workflow_dir=".") -> dict:
    """Check ``files`` (passed to Snakemake with ``--configfile``) as the workflow in
    ``workflow_dir`` would, and return the merged, validated config (schema
    defaults filled in).  The first problem raises
    :class:`~roll.params.ParameterError`, one line naming the file (and line) or the
    config key and what is allowed."""
    root = Path(workflow_dir)
    base = root / BASE_CONFIG
    paths = [base, *[Path(f) for f in files]]
    check_config_files(paths)
    config: dict = {}
    for path in paths:
        config = merge(config, load(path))
    _, own = study_config(config, {}, files, root)
    config = own if own is not None else config
    validate_config(config, root / SCHEMA)
    label_figures(config)
    check_globals(config["physics"], config["numerics"])
    for stage in (responses, bifurcation, eqdamp, experiment, integrity, random_seas):
        stage.check(config)
    basins.plan(config)
    check_captions(config, root)
    return config


def missing_captions(config: Mapping, root) -> list[str]:
    """``"<section>.<id> (workflow/report/<id>.rst)"`` for every figure of the config
    whose caption file is missing under the repository ``root``."""
    return [f"{section}.{name} (workflow/report/{name}.rst)"
            for section, name in caption_figures(config)
            if not (Path(root) / CAPTIONS / f"{name}.rst").is_file()]


def check_captions(config: Mapping, root) -> None:
    """The one caption check (the workflow's and ``roll check-config``'s): in the
    thesis study every figure has its caption file (ParameterError naming the
    first missing); a study's figures without one get :func:`default_caption`."""
    missing = missing_captions(config, root)
    if missing and is_thesis(config):
        raise ParameterError("no caption file for " + ", ".join(missing), missing[0])
