"""Shared set-up of the workflow: environment, config validation, the one caption
check, the helpers every stage uses, and the code-version inputs of every rule.

Included first by the Snakefile; it defines no rules.  Each stage file
(workflow/rules/<stage>.smk) then checks its own config section with
check_config() and lists its targets for collect.smk.
"""
import ast
import functools
import os
import re
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError

REPO = Path(workflow.basedir)
SRC = REPO / "src"

# Jobs share one numba cache (roll keys its subdirectory by a hash of its source).
os.environ.setdefault("NUMBA_CACHE_DIR", str(REPO / ".numba_cache"))
# The workflow runs - and lib_deps() tracks - the library of this checkout, also
# when another copy of roll is installed: put src/ first for this process and jobs.
if str(SRC) not in sys.path:
    sys.path.insert(0, str(SRC))
_pythonpath = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
os.environ.update(PYTHONPATH=os.pathsep.join([str(SRC)] + _pythonpath))

from roll.params import ParameterError  # noqa: E402  (after the environment is set)
from roll.pipeline import common as C  # noqa: E402
from roll.pipeline import config as CFG  # noqa: E402
from roll.pipeline import report as RP  # noqa: E402


# --------------------------------------------------------------------------- #
# Config validation: schema (types, ranges, unknown keys, defaults), then the
# cross-field checks of the library, so a bad value fails before any job.
# --------------------------------------------------------------------------- #
def check_config(check, *args):
    """Run a cross-field ``check`` of the library (a stage's ``check(config)``); its
    ParameterError, which names the config key, becomes "Invalid config: ...";
    returns what ``check`` returns."""
    try:
        return check(*args)
    except ParameterError as err:
        raise WorkflowError(f"Invalid config: {err}") from None


CAPTION_DIR = REPO / "workflow" / "report"


def caption_text(name, note=""):
    """The caption file of figure ``name`` and, after a blank line, ``note`` (the
    parameters of its run, from the config)."""
    path = CAPTION_DIR / f"{name}.rst"
    if path.is_file():
        text = path.read_text(encoding="utf-8").strip()
    else:  # a study's figure (the caption check let it pass): made from its config entry
        text = CFG.default_caption(config, name)
    return f"{text}\n\n{note}" if note else text


# Every config file Snakemake read (the Snakefile's and --configfile's), strictly:
# Snakemake keeps the last of two equal keys silently.  Then the schema, with
# integer keys refusing 21.0 and the min <= max pairs checked.  (A YAML syntax
# error in a --configfile stops Snakemake itself before this file runs.)
check_config(C.check_config_files, [*workflow.configfiles, *workflow.overwrite_configfiles])

# Studies (roll.pipeline.config): the thesis replication (the default), or a study
# of your own, read alone (not over config/config.yaml) and run in its own folder
# results/<study>/ (unless -d names another), where its results/ and .snakemake are.
STUDY, _study_config = check_config(CFG.study_config, config,
                                    workflow.config_settings.overwrite_config,
                                    workflow.overwrite_configfiles, REPO)
if _study_config is not None:
    config.clear()
    config.update(_study_config)
    if Path.cwd().resolve() == REPO.resolve():  # no -d: the study's own folder

        workdir: CFG.study_dir(REPO, STUDY)


THESIS = C.is_thesis(config)
check_config(C.validate_config, config, REPO / "workflow" / "schemas" / "config.schema.yaml")
check_config(CFG.label_figures, config)
check_config(C.check_globals, config["physics"], config["numerics"])

FIGURES = config["figures"]
# The one caption check (roll.pipeline.config.check_captions, also roll check-config's):
# every figure of every section has its caption file in the thesis study.
check_config(CFG.check_captions, config, REPO)


# --------------------------------------------------------------------------- #
# Helpers of the stages' rules
# --------------------------------------------------------------------------- #
def one_of(names):
    """Wildcard constraint matching exactly ``names`` (nothing if empty)."""
    names = sorted(names)
    return "|".join(re.escape(n) for n in names) if names else "(?!)"


def config_part(section, key, default=None):
    """``config[section][key]``, or ``default`` ({} if None) when the config has no
    ``section`` (an optional stage: its rules then match nothing)."""
    block = config.get(section)
    return block[key] if block else ({} if default is None else default)


def figures_of_kind(*kinds):
    """Wildcard constraint: the ids of the config's figures of these kinds."""
    return one_of(fig for fig, entry in FIGURES.items() if entry["kind"] in kinds)


def figure_entry(wildcards):
    """The (validated, default-filled) config entry of ``{fig}``."""
    return FIGURES[wildcards.fig]


def physics_caption(wildcards):
    """Caption of ``{fig}`` for figures that depend on the coefficients only."""
    return caption_text(wildcards.fig, C.physics_note(config["physics"]))


def figure_category(wildcards):
    """Report category of ``{fig}`` (any figure section of the config): the thesis
    chapter, e.g. "Chapter 3" (a study's figures: the study's name)."""
    return RP.figure_category(config, wildcards.fig)


def figure_subcategory(wildcards):
    """Report subcategory of ``{fig}``: its thesis section, e.g. "4.3 Model 2 (...)"
    (a study's figures: their kind)."""
    return RP.figure_subcategory(config, wildcards.fig)


def figure_labels(wildcards):
    """The report gallery's label of ``{fig}``: ``{"figure": "fig3_05 (Fig. 3.5)"}``."""
    return RP.figure_labels(config, wildcards.fig)


def table_subcategory(wildcards):
    """Report subcategory of the HTML table ``{table}``: its thesis section."""
    return RP.table_subcategory(config, wildcards.table)


def table_labels(wildcards):
    """The report's label of the HTML table ``{table}``: ``{"table": "regimes.csv"}``."""
    return {"table": f"{wildcards.table}.csv"}


# --------------------------------------------------------------------------- #
# Code version: each rule lists the library files its script imports.
# --------------------------------------------------------------------------- #
def _module_file(name):
    """File of module ``name`` (e.g. "roll.plots.response") under src/, or None."""
    base = SRC.joinpath(*name.split("."))
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    return None


@functools.cache
def _imported_names(path, module):
    """Every dotted name an ``import`` in ``path`` may load (module = its own name),
    as a tuple; each file is parsed once per Snakemake run (the ~40 scripts share
    most of their modules: parsing them per script cost 8 s of every invocation)."""
    return tuple(_import_names_of(path, module))


def _import_names_of(path, module):
    """Generator behind :func:`_imported_names`.

    ``from a.b import c`` yields "a.b" and "a.b.c" (c may be a submodule);
    relative imports are resolved against ``module``.  Imports inside functions
    count: they are dependencies too.
    """
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[: len(parts) - node.level + 1])
                base = f"{base}.{node.module}" if node.module else base
            else:
                base = node.module
            yield base
            yield from (f"{base}.{alias.name}" for alias in node.names)


@functools.cache
def lib_deps(script):
    """The ``src/roll/**.py`` files that ``script`` imports, transitively (absolute
    paths, so the rules work from any working directory, ``snakemake -d DIR``).

    Parses the script and then every ``roll`` module it reaches (with ``ast``; no
    code is run), following ``import roll.x``, ``from roll.x import y`` (y a
    submodule or a name), relative imports, and the ``__init__.py`` of every
    package on the way.  Every rule lists ``lib=lib_deps(<its script>)`` as input,
    so editing a library module reruns exactly the rules that use it.
    """
    seen, todo = set(), [(REPO / script, "__main__")]
    while todo:
        path, module = todo.pop()
        for name in _imported_names(path, module):
            parts = name.split(".")
            if parts[0] != "roll":
                continue
            for i in range(1, len(parts) + 1):
                sub = ".".join(parts[:i])
                file = _module_file(sub)
                if file is not None and file not in seen:
                    seen.add(file)
                    todo.append((file, sub))
    return sorted(file.as_posix() for file in seen)  # absolute: any working directory


# The lane kernel compiled once into the numba cache by rule numba_kernels
# (workflow/rules/kernels.smk): an input of the rules that run it.  A plain input,
# not ancient(): Snakemake (9.x) skips its own rerun checks for the jobs below a
# job that must rerun, and then drops those whose only link to it is ancient, so
# an edited module of theirs would go unnoticed (snakemake/snakemake#4166).
# numba_kernels imports only modules that every one of these rules imports too
# (tests/workflow/test_workflow.py checks it), so whenever it reruns they rerun anyway.
KERNELS = "results/cache/numba_kernels.json"
# the same for the forced kernels of the random-seas stage (rule numba_forced_kernels)
FORCED_KERNELS = "results/cache/numba_forced_kernels.json"


# --------------------------------------------------------------------------- #
# Scheduler timers.  Snakemake's job-rate limiter starts a timer at every
# scheduling pass that finds ready jobs (profiles/default sets it to 10 s, see
# there); the timers are non-daemon threads, so the last ones held Snakemake's
# exit for up to 10 s after the run.  Once the run is over they have nothing left
# to wake: cancel them (only these: their function is the scheduler's
# re-evaluation callback).
# --------------------------------------------------------------------------- #
def cancel_scheduler_timers():
    import threading  # noqa: PLC0415

    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer) and "_schedule_reevalutation" in getattr(
                thread.function, "__qualname__", ""):
            thread.cancel()


onsuccess:
    cancel_scheduler_timers()


onerror:
    cancel_scheduler_timers()
