"""Shared set-up of the eqdamp stage (workflow/rules/eqdamp.smk): validation of the
config's `eqdamp` section, its targets for rule all and the params / input functions
of its rules.  Included by eqdamp.smk; defines no rules.
"""
from roll.eqdamp import study as EQ  # noqa: E402

EQDAMP = config.get("eqdamp")
EQDAMP_CAPTIONS = REPO / "workflow" / "report"
if EQDAMP:
    try:
        EQ.check_config(EQDAMP, config["physics"], config["numerics"])
    except ParameterError as err:
        raise WorkflowError(f"Invalid config: {err}") from None
    _missing_eq = [f for f in EQDAMP["figures"] if not (EQDAMP_CAPTIONS / f"{f}.rst").is_file()]
    if _missing_eq:
        raise WorkflowError(
            "Invalid config: no caption file for "
            + ", ".join(f"eqdamp.figures.{f} (workflow/report/{f}.rst)" for f in _missing_eq))


def eqdamp_targets():
    """Figures, captions, table and datasets of the eqdamp study (the datasets are
    listed too, so that later stages, e.g. the claims report, can rely on them)."""
    if not EQDAMP:
        return []
    figs = list(EQDAMP["figures"])
    return ([f"results/figures/{f}.png" for f in figs]
            + [f"workflow/report/{f}.rst" for f in figs]
            + [f"results/eqdamp/runs/{r}.nc" for r in EQDAMP["runs"]]
            + [f"results/eqdamp/surface_{r}.nc" for r in EQDAMP["surfaces"]["e_ranges"]]
            + ["results/eqdamp/sensitivity.nc", "results/eqdamp/zeta_eq_check.nc",
               "results/tables/eqdamp_quoted_errors.csv"])


def _eq(key):
    return EQDAMP[key] if EQDAMP else {}


def eqdamp_run(wildcards):
    """Keyword arguments of roll.eqdamp.study.compare_run for ``{run}``."""
    run = EQDAMP["runs"][wildcards.run]
    return dict(qi=run["qi"], nu=run["nu"], a=run["a"], e=run["e"], z0=EQDAMP["z0"],
                dz0=EQDAMP["dz0"], periods=EQDAMP["periods"], transient=EQDAMP["transient"],
                n_per_period=EQDAMP["n_per_period"])


def eqdamp_surface_args(wildcards):
    """Keyword arguments of roll.eqdamp.study.error_surface for ``{erange}``."""
    s = EQDAMP["surfaces"]
    lo, hi = s["e_ranges"][wildcards.erange]
    nu, e = EQ.surface_grid(s["nu_min"], s["nu_max"], s["nu_step"], lo, hi, s["n_e"])
    return dict(qi=s["qi"], a=s["a"], nu=nu.tolist(), e=e.tolist(), z0=EQDAMP["z0"],
                dz0=EQDAMP["dz0"], periods=s["periods"], transient=s["transient"],
                n_per_period=EQDAMP["n_per_period"])


def eqdamp_sensitivity_args(wildcards):
    """Keyword arguments of roll.eqdamp.study.sensitivity."""
    s = EQDAMP["sensitivity"]
    return dict(cases=EQ.quoted_cases(EQDAMP), z0=EQDAMP["z0"], dz0=EQDAMP["dz0"],
                periods=EQDAMP["periods"], transient=EQDAMP["transient"],
                n_per_period=EQDAMP["n_per_period"], record_periods=s["record_periods"],
                n_values=s["n_per_period"], ic_z0=s["z0"], ic_dz0=s["dz0"])


def eqdamp_figure_inputs(wildcards):
    """The datasets of ``{fig}``: its run, or every e range's surface."""
    entry = EQDAMP["figures"][wildcards.fig]
    if entry["kind"] in ("surface", "contour"):
        return [f"results/eqdamp/surface_{r}.nc" for r in EQDAMP["surfaces"]["e_ranges"]]
    return [f"results/eqdamp/runs/{entry['run']}.nc"]


def eqdamp_caption(wildcards):
    """Caption file text of ``{fig}`` and the settings of its run, from the config."""
    text = (EQDAMP_CAPTIONS / f"{wildcards.fig}.rst").read_text(encoding="utf-8").strip()
    entry = EQDAMP["figures"][wildcards.fig]
    n = EQDAMP["n_per_period"]
    N = config["numerics"]["steps_per_period"]
    if entry["kind"] in ("surface", "contour"):
        s = EQDAMP["surfaces"]
        note = (f"*Run:* {s['periods']} forcing periods per grid point, steady state after "
                f"{s['transient']}; ν step {s['nu_step']}, {s['n_e']} values of e per range; "
                f"error shown: {entry['error']} ({entry['window']}), n = {n} samples per period, "
                f"{N} RK4 steps per period.")
    else:
        note = (f"*Run:* {EQDAMP['periods']} forcing periods, steady state after "
                f"{EQDAMP['transient']}; n = {n} error samples per period, {N} RK4 steps per period.")
    return f"{text}\n\n{note}"
