"""The whole config check of the workflow, outside Snakemake (``roll check-config``).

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
from collections.abc import Mapping, Sequence
from pathlib import Path

from roll.params import ParameterError
from roll.pipeline import basins, bifurcation, eqdamp, experiment, responses
from roll.pipeline.common import check_config_files, check_globals, validate_config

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


def caption_figures(config: Mapping) -> list[tuple[str, str]]:
    """(config section, figure id) of every figure that needs a caption file."""
    out = [("figures", f) for f in config.get("figures") or {}]
    out += [("bifurcation.diagrams", f)
            for f in (config.get("bifurcation") or {}).get("diagrams") or {}]
    for section in ("eqdamp", "experiment"):
        out += [(f"{section}.figures", f)
                for f in (config.get(section) or {}).get("figures") or {}]
    return out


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
    validate_config(config, root / SCHEMA)
    check_globals(config["physics"], config["numerics"])
    for stage in (responses, bifurcation, eqdamp, experiment):
        stage.check(config)
    basins.plan(config)
    missing = [f"{section}.{name} (workflow/report/{name}.rst)"
               for section, name in caption_figures(config)
               if not (root / CAPTIONS / f"{name}.rst").is_file()]
    if missing:
        raise ParameterError("no caption file for " + ", ".join(missing), missing[0])
    return config
