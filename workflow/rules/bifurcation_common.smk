"""Shared set-up of the bifurcation stage (workflow/rules/bifurcation.smk): validation
of the config's `bifurcation` section, its targets for rule all and the params
functions of its rules.  Included by bifurcation.smk; defines no rules.
"""
from roll.pipeline import sweeps as SW  # noqa: E402

BIF = config.get("bifurcation")
DIAGRAMS = BIF["diagrams"] if BIF else {}
if BIF:
    try:
        SW.check_block(BIF, config["physics"])
    except ParameterError as err:
        raise WorkflowError(f"Invalid config: {err}") from None
    _missing_bif = [f for f in DIAGRAMS if not (REPO / "workflow" / "report" / f"{f}.rst").is_file()]
    if _missing_bif:
        raise WorkflowError(
            "Invalid config: no caption file for "
            + ", ".join(f"bifurcation.diagrams.{f} (workflow/report/{f}.rst)" for f in _missing_bif))


def bifurcation_targets():
    """Diagram figures, their captions and the regime table."""
    if not BIF:
        return []
    return ([f"results/figures/{f}.png" for f in DIAGRAMS]
            + [f"workflow/report/{f}.rst" for f in DIAGRAMS]
            + ["results/tables/regimes.csv"])


def bifurcation_sweep_args(wildcards):
    """Keyword arguments of roll.mapping.bifurcation.bifurcation_sweep for ``{fig}``,
    as plain values (the params trigger compares them between runs)."""
    entry = DIAGRAMS[wildcards.fig]
    return {"entry": dict(entry), "n_ic": BIF["n_ic"], "seed": BIF["seed"],
            "n_samples": BIF["n_samples"], "classifier": dict(BIF["classifier"] or {})}


def bifurcation_caption(wildcards):
    """Caption file text of ``{fig}`` and the parameters of its sweep, from the config."""
    text = (REPO / "workflow" / "report" / f"{wildcards.fig}.rst").read_text(encoding="utf-8")
    note = SW.run_note(DIAGRAMS[wildcards.fig], BIF, config["physics"], config["numerics"])
    return f"{text.strip()}\n\n{note}"


def bifurcation_category(wildcards):
    return F.thesis_chapter(DIAGRAMS[wildcards.fig]["thesis"])
