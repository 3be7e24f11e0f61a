"""``roll check-config [FILE ...]``: check workflow config files before a run.

Runs :func:`roll.pipeline.config.check_workflow_config`: the files as Snakemake's
``--configfile`` would take them, merged over the workflow's config/config.yaml,
with every check of the workflow.  Unlike Snakemake, a YAML syntax error is
reported with its file, line and column.  Needs the ``workflow`` extra (PyYAML,
jsonschema).
"""
from __future__ import annotations

from pathlib import Path

from roll.cli import common as c

HELP = "check workflow config files (as --configfile takes them) before a run"


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("check-config", help=HELP, description=HELP + ".")
    p.add_argument("files", nargs="*", metavar="FILE",
                   help="config files merged, in order, over config/config.yaml")
    p.add_argument("--workflow-dir", default=".",
                   help="the workflow's directory, with config/ and workflow/ (default .)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")


def run(args, ui: c.Reporter):
    """Check; return (None, summary line)."""
    root = Path(args.workflow_dir)
    if not (root / "workflow" / "schemas" / "config.schema.yaml").is_file():
        raise c.CliError("--workflow-dir", f"{args.workflow_dir} holds no workflow "
                         "(no workflow/schemas/config.schema.yaml): give the repository root")
    for f in args.files:
        if not Path(f).is_file():
            raise c.CliError("FILE", f"{f} does not exist or is not a file")
    try:
        from roll.pipeline.config import check_workflow_config  # noqa: PLC0415
    except ImportError as exc:
        raise c.CliError("check-config", f"needs the workflow extra ({exc}): "
                         "pip install 'roll[workflow]'") from None
    from roll.params import ParameterError  # noqa: PLC0415

    try:
        config = check_workflow_config(args.files, root)
    except ParameterError as err:
        raise c.CliError("config", str(err)) from None
    n_fig = len(config.get("figures") or {})
    study = config.get("study", "grace2012")
    if study == "grace2012":
        names = " + ".join(["config/config.yaml", *args.files])
        return None, f"{names}: valid ({n_fig} figures)"
    return None, (f"study {study} ({' + '.join(args.files)}): valid ({n_fig} figures; outputs "
                  f"under results/{study}/)")
