"""From the workflow config's ``integrity`` block to library calls (issue 18:
attractor-resolved basins, integrity profiles, continuation, fractal boundaries).

The block (validated by workflow/schemas/config.schema.yaml, so every optional key
holds its default) is::

    integrity:
      threads, n, periods, settle, window, radii, match_distance, check_doubling, entropy_box
      profiles: {models: [{model, e}], nu: [...], a_min, a_max, a_step}   # over a
      nu_sweeps: [{model, e, a, nu_min, nu_max, nu_step}]                 # over nu
      run_length: {model, e, nu, a: [...], periods: [...]}                # S_f and labels vs N
      resolution: {model, e, nu, a: [...], n: [...]}                      # IIM, LIM vs grid
      figures: {<id>: {kind, thesis, nu | case, ...}}

Every case is a ``results/integrity/<case>.nc`` written by rule ``integrity_sweep``
(:func:`roll.mapping.profiles.integrity_sweep`); the studies by rule
``integrity_study`` (:mod:`roll.mapping.integrity_study`); figures by rule
``integrity_figure`` (:mod:`roll.plots.integrity`); the summary table
``results/tables/integrity.csv`` by rule ``integrity_table``.  Pure functions, no
numba imports.
"""
from __future__ import annotations

from collections.abc import Mapping

from roll.params import ParameterError
from roll.pipeline.basins import grid
from roll.pipeline.common import format_number, hashed_inputs, numerics, roll_params

__all__ = ["KINDS", "case_name", "nu_case_name", "cases", "check", "targets", "sweep_run",
           "study_run", "figure_inputs", "sweep_arguments", "study_arguments", "run_note",
           "inputs_hash", "dataset_expectation", "expectations", "thesis_thresholds",
           "table_inputs", "TABLE"]

KINDS = ("profile", "shares", "continuation", "basins", "run_length", "resolution")
TABLE = "results/tables/integrity.csv"
STUDIES = ("run_length", "resolution")


def case_name(model: str, nu: float, e: float) -> str:
    """The dataset name of a continuation over a: ``elastic_nu0.88_e1``."""
    return f"{model}_nu{format_number(nu)}_e{format_number(e)}"


def nu_case_name(model: str, a: float, e: float) -> str:
    """The dataset name of a continuation over nu: ``elastic_a0.08_e1_nu``."""
    return f"{model}_a{format_number(a)}_e{format_number(e)}_nu"


def cases(block: Mapping) -> dict[str, dict]:
    """Every continuation of the block: name -> {model, e, parameter, fixed value,
    values}."""
    out = {}
    prof = block.get("profiles")
    if prof:
        a_values = [float(x) for x in grid(prof["a_min"], prof["a_max"], prof["a_step"])]
        for m in prof["models"]:
            for nu in prof["nu"]:
                out[case_name(m["model"], nu, m["e"])] = {
                    "model": m["model"], "e": float(m["e"]), "nu": float(nu),
                    "parameter": "a", "values": a_values}
    for s in block.get("nu_sweeps") or []:
        out[nu_case_name(s["model"], s["a"], s["e"])] = {
            "model": s["model"], "e": float(s["e"]), "a": float(s["a"]), "parameter": "nu",
            "values": [float(x) for x in grid(s["nu_min"], s["nu_max"], s["nu_step"])]}
    return out


def _params(spec: Mapping, physics: Mapping):
    fixed = {k: spec[k] for k in ("nu", "a") if k in spec}
    first = {spec["parameter"]: spec["values"][0]} if "values" in spec else {}
    return roll_params(physics, model=spec["model"], e=spec["e"], **fixed, **first)


def check(config: Mapping) -> None:
    """Cross-field checks: every case builds valid parameters at every value, every
    figure names a case or nu the block computes."""
    block = config.get("integrity")
    if not block:
        return
    physics = config["physics"]
    all_cases = cases(block)
    for name, spec in all_cases.items():
        try:
            p = _params(spec, physics)
            for v in spec["values"]:
                p.replace(**{spec["parameter"]: v})
        except ParameterError as err:
            raise ParameterError(f"integrity.{name}: {err}", err.key) from None
    if block["window"] > block["periods"] + block["settle"] + 1:
        raise ParameterError(f"integrity.window = {block['window']} is out of range: allowed "
                             f"[2, periods + settle + 1 = {block['periods'] + block['settle'] + 1}]",
                             "window")
    nus = {float(x) for x in (block.get("profiles") or {}).get("nu", [])}
    for fig, entry in (block.get("figures") or {}).items():
        kind = entry["kind"]
        if kind in STUDIES and not block.get(kind):
            raise ParameterError(f"integrity.figures.{fig}: kind {kind} needs the integrity.{kind} block", "kind")
        if kind in ("profile", "shares", "continuation", "basins") and "case" not in entry \
                and float(entry.get("nu", -1)) not in nus:
            raise ParameterError(f"integrity.figures.{fig}.nu = {entry.get('nu')} is not one of "
                                 f"integrity.profiles.nu {sorted(nus)}", "nu")
        if "case" in entry and entry["case"] not in all_cases:
            raise ParameterError(f"integrity.figures.{fig}.case = {entry['case']!r} is not one of "
                                 f"{sorted(all_cases)}", "case")


def figure_inputs(config: Mapping, fig: str) -> list[str]:
    """The datasets figure ``fig`` draws."""
    block = config["integrity"]
    entry = block["figures"][fig]
    if entry["kind"] in STUDIES:
        return [f"results/integrity/{entry['kind']}.nc"]
    if "case" in entry:
        return [f"results/integrity/{entry['case']}.nc"]
    nu = float(entry["nu"])
    names = [n for n, s in cases(block).items() if s["parameter"] == "a" and s["nu"] == nu]
    if entry.get("models"):
        names = [case_name(m, nu, e) for m, e in ((m["model"], m["e"]) for m in entry["models"])]
    return [f"results/integrity/{n}.nc" for n in names]


def targets(config: Mapping) -> list[str]:
    """Every figure of the block and the summary table (nothing without a block)."""
    block = config.get("integrity")
    if not block:
        return []
    figs = [f"results/figures/{f}.png" for f in (block.get("figures") or {})]
    return figs + ([TABLE] if cases(block) else [])


def _common(block: Mapping) -> dict:
    return {k: block[k] for k in ("n", "periods", "settle", "window", "radii", "match_distance",
                                  "check_doubling", "entropy_box")}


def table_inputs(config: Mapping) -> list[str]:
    """The datasets the summary table reads: every continuation and study."""
    block = config["integrity"]
    return ([f"results/integrity/{n}.nc" for n in cases(block)]
            + [f"results/integrity/{s}.nc" for s in STUDIES if block.get(s)])


def sweep_run(block: Mapping, case: str) -> dict:
    """The run params of rule integrity_sweep for ``case`` (plain values: the params
    trigger compares them between runs)."""
    all_cases = cases(block)
    if case not in all_cases:
        raise ParameterError(f"integrity: no case {case!r}", "case")
    return {"case": dict(all_cases[case]), **_common(block)}


def study_run(block: Mapping, study: str) -> dict:
    """The run params of rule integrity_study for ``study`` (run_length, resolution)."""
    if study not in STUDIES or not block.get(study):
        raise ParameterError(f"integrity: no study {study!r}", "study")
    return {"study": study, "spec": dict(block[study]), **_common(block)}


def sweep_arguments(run: Mapping, physics: Mapping, numerics_cfg: Mapping) -> dict:
    """Keyword arguments of :func:`roll.mapping.profiles.integrity_sweep` (all but threads)."""
    spec = run["case"]
    return {"params": _params(spec, physics), "parameter": spec["parameter"],
            "values": spec["values"], "n": int(run["n"]), "periods": int(run["periods"]),
            "settle": int(run["settle"]), "radii": [float(r) for r in run["radii"]],
            "numerics": numerics(numerics_cfg), "window": int(run["window"]),
            "match_distance": float(run["match_distance"]),
            "check_doubling": bool(run["check_doubling"]), "entropy_box": int(run["entropy_box"])}


def study_arguments(run: Mapping, physics: Mapping, numerics_cfg: Mapping) -> dict:
    """Keyword arguments of the study function of :mod:`roll.mapping.integrity_study`."""
    spec = run["spec"]
    p = roll_params(physics, model=spec["model"], e=spec["e"], nu=spec["nu"], a=spec["a"][0])
    out = {"params": p, "a_values": [float(a) for a in spec["a"]], "settle": int(run["settle"]),
           "numerics": numerics(numerics_cfg), "window": int(run["window"]),
           "radii": [float(r) for r in run["radii"]]}
    if run["study"] == "run_length":
        out.update(n=int(run["n"]), periods=[int(x) for x in spec["periods"]])
    else:
        out.update(n_values=[int(x) for x in spec["n"]], periods=int(run["periods"]))
    return out


def run_note(block: Mapping, physics: Mapping, numerics_cfg: Mapping) -> str:
    """One RST sentence with the settings every integrity figure was made with."""
    radii = ", ".join(format_number(r) for r in block["radii"])
    return (f"*Settings:* {int(block['n'])} × {int(block['n'])} grid over the grazing orbit; "
            f"S_f at the thesis horizon of {int(block['periods'])} forcing periods, attractors read "
            f"after {int(block['periods']) + int(block['settle'])} periods from the last "
            f"{int(block['window'])} stroboscopic samples; IIM opening radii {radii}; attractors "
            f"matched along the continuation within a point-set distance of "
            f"{format_number(block['match_distance'])}; "
            + ("labels checked by doubling the run; " if block["check_doubling"] else "")
            + f"{int(numerics_cfg['steps_per_period'])} RK4 steps per period; "
            f"ζ̄ = {format_number(physics['zeta'])}, q_i = {format_number(physics['qi'])}.")


def inputs_hash(run: Mapping, physics: Mapping, numerics_cfg: Mapping) -> dict:
    """What rule integrity_sweep / integrity_study hash (:func:`hashed_inputs`)."""
    return hashed_inputs(run, physics, numerics_cfg)


#: Variables the figures and the table read.
SWEEP_NEEDED = ["attractor", "attractor_kind", "attractor_fraction", "gim", "iim", "lim"]
STUDY_NEEDED = {"run_length": ["sf_horizon", "label_change", "attractors"],
                "resolution": ["gim", "iim", "lim"]}


def dataset_expectation(config: Mapping, path: str) -> dict:
    """What a consumer expects of ``results/integrity/<name>.nc``: the
    :func:`roll.checks.expectation` of the run arguments its producing rule hashes."""
    from roll.checks import expectation  # noqa: PLC0415 - xarray only here

    block, physics, num = config["integrity"], config["physics"], config["numerics"]
    name = str(path).rsplit("/", 1)[-1].removesuffix(".nc")
    if name in STUDIES:
        return expectation("integrity_study", inputs_hash(study_run(block, name), physics, num),
                           variables=STUDY_NEEDED[name])
    return expectation("integrity_sweep", inputs_hash(sweep_run(block, name), physics, num),
                       variables=SWEEP_NEEDED)


def expectations(config: Mapping, paths) -> dict:
    """``{path: dataset_expectation}`` of the integrity datasets among ``paths``."""
    return {str(p): dataset_expectation(config, str(p)) for p in paths
            if str(p).startswith("results/integrity/") and str(p).endswith(".nc")}


def thesis_thresholds(claims: list, nu: float) -> dict:
    """The thesis's erosion onset and full-erosion amplitudes at ``nu`` per model,
    from the claims registry (rows ``onset_<model>_nu<nu>``, ``full_<model>_nu<nu>``
    of docs/claims.yaml, read by the caller): ``{model: {"onset": a, "full": a}}``."""
    out: dict = {}
    tag = f"_nu{format_number(nu)}"
    for row in claims:
        cid = str(row.get("id", ""))
        for key, prefix in (("onset", "onset_"), ("full", "full_")):
            if cid.startswith(prefix) and cid.endswith(tag):
                model = cid[len(prefix):-len(tag)]
                value = row.get("thesis_value")
                if isinstance(value, (int, float)):
                    out.setdefault(model, {})[key] = float(value)
    return out
