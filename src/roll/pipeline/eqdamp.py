"""The config-to-library layer of the eqdamp stage (thesis section 4.5).

From the workflow config's ``eqdamp`` section (after schema validation) to the
library: :func:`check` (cross-field checks a schema cannot express, errors naming the
config key), :func:`targets` (the stage's final files), the keyword arguments of
:func:`roll.eqdamp.study.compare_run` (:func:`run_args`),
:func:`~roll.eqdamp.study.error_surface` (:func:`surface_args`) and
:func:`~roll.eqdamp.study.sensitivity` (:func:`sensitivity_args`), the datasets of a
figure (:func:`figure_inputs`), the arguments of Fig. 4.35's
:func:`~roll.eqdamp.theory.impact_response` (:func:`impact_arc_args`), the arguments of
its plotting call (:func:`figure_call`) and the run note of its caption (:func:`run_note`).

No numba and no plotting imports: the workflow's code inputs of a rule are the modules
its script imports, and naming a figure's arguments must not depend on the integrator.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

from roll.eqdamp.errors import sample_indices
from roll.eqdamp.series import check_run, run_params, surface_grid
from roll.params import Numerics, ParameterError, check_range
from roll.pipeline.common import hashed_inputs

__all__ = [
    "dataset_expectation",
    "expectations",
    "WINDOW_NAMES",
    "FIGURE_KINDS",
    "window_periods",
    "check",
    "check_block",
    "quoted_cases",
    "targets",
    "run_args",
    "surface_args",
    "sensitivity_args",
    "impact_arc_args",
    "impact_arc_figures",
    "figure_inputs",
    "figure_call",
    "run_note",
]

#: Named plot windows of a figure entry (:func:`window_periods`).
WINDOW_NAMES = ("start", "end", "whole")
#: Figure kinds of ``eqdamp.figures``; :data:`roll.plots.eqdamp.FIGURES` draws each.
FIGURE_KINDS = ("overlay", "history", "energy", "surface", "contour", "impact_arc")
_SURFACE_KINDS = ("surface", "contour")


def window_periods(name: str, periods: int, length: int) -> tuple[float, float]:
    """A named plot window in forcing periods: "start" = [0, length], "end" =
    [periods - length, periods], "whole" = [0, periods]."""
    if name not in WINDOW_NAMES:
        raise ParameterError(f"window = {name!r} is not one of {WINDOW_NAMES}", "window")
    length = min(int(length), int(periods))
    if name == "start":
        return 0.0, float(length)
    if name == "end":
        return float(periods - length), float(periods)
    return 0.0, float(periods)


def check(config: Mapping) -> None:
    """:func:`check_block` of the config's ``eqdamp`` section, if it has one."""
    if config.get("eqdamp"):
        check_block(config["eqdamp"], config["physics"], config["numerics"])


def check_block(cfg: Mapping, physics: Mapping, numerics: Mapping) -> None:
    """Cross-field checks of the workflow's ``eqdamp`` section (the schema has
    checked types and ranges); raises :class:`ParameterError` whose message starts
    with the config path of the offending key."""
    num = Numerics(**{k: numerics[k] for k in ("steps_per_period", "max_events_per_step")
                      if k in numerics})

    def where(key, err):
        return ParameterError(f"eqdamp.{key}: {err}", f"eqdamp.{key}")

    try:
        check_run(cfg["z0"], cfg["dz0"], cfg["periods"], cfg["transient"], cfg["n_per_period"], num)
    except ParameterError as err:
        raise where(err.key, err) from None
    if cfg["window_periods"] > cfg["periods"] - cfg["transient"]:
        raise where("window_periods", ParameterError(
            f"window_periods = {cfg['window_periods']} must lie in the steady state: allowed "
            f"[1, periods - transient] = [1, {cfg['periods'] - cfg['transient']}]"))
    for name, run in cfg["runs"].items():
        try:
            run_params(physics, "model2", run["qi"], run["nu"], run["a"], run["e"])
            check_range("z0", cfg["z0"], 0.0, physics.get("q_capsize", 1.0) - run["qi"],
                        hi_open=True)
        except ParameterError as err:
            raise where(f"runs.{name}.{err.key}", err) from None
    s = cfg["surfaces"]
    if len(s["a"]) != len(s["qi"]):
        raise where("surfaces.a", ParameterError(
            f"{len(s['a'])} amplitudes for {len(s['qi'])} barrier angles: allowed one a per qi"))
    try:
        check_run(cfg["z0"], cfg["dz0"], s["periods"], s["transient"], cfg["n_per_period"], num)
        for lo, hi in s["e_ranges"].values():
            surface_grid(s["nu_min"], s["nu_max"], s["nu_step"], lo, hi, s["n_e"])
    except ParameterError as err:
        raise where(f"surfaces.{err.key}", err) from None
    sens = cfg["sensitivity"]
    for name, case in sens["quoted"].items():
        if case["run"] not in cfg["runs"]:
            raise where(f"sensitivity.quoted.{name}.run", ParameterError(
                f"run = {case['run']!r} is not one of eqdamp.runs ({', '.join(cfg['runs'])})"))
    for n in sens["n_per_period"]:
        try:
            sample_indices(num.steps_per_period, n, cfg["periods"])
        except ParameterError as err:
            raise where("sensitivity.n_per_period", err) from None
    for fig, entry in cfg["figures"].items():
        kind = entry["kind"]
        own = entry.get("window_periods")
        if own is not None and own > cfg["periods"] - cfg["transient"]:
            raise where(f"figures.{fig}.window_periods", ParameterError(
                f"window_periods = {own} is out of range: allowed "
                f"[1, periods - transient] = [1, {cfg['periods'] - cfg['transient']}]"))
        if kind == "impact_arc":  # the ranges of eps, e, arcs: checked by the schema
            if entry.get("eps") is None:
                raise where(f"figures.{fig}.eps", ParameterError(
                    "eps is required by kind impact_arc (allowed: -1 < eps < 1, phi_i / phi_A)"))
            continue
        if kind in ("overlay", "history", "energy"):
            if entry.get("run") not in cfg["runs"]:
                raise where(f"figures.{fig}.run", ParameterError(
                    f"run = {entry.get('run')!r} is not one of eqdamp.runs ({', '.join(cfg['runs'])})"))
        elif entry.get("qi") not in s["qi"]:
            raise where(f"figures.{fig}.qi", ParameterError(
                f"qi = {entry.get('qi')!r} is not one of eqdamp.surfaces.qi {s['qi']}"))


def quoted_cases(cfg: Mapping) -> dict[str, dict]:
    """The sensitivity cases of the config: each quoted error with its run's parameters."""
    out = {}
    for name, case in cfg["sensitivity"]["quoted"].items():
        run = cfg["runs"][case["run"]]
        out[name] = {**{k: run[k] for k in ("qi", "nu", "a", "e")}, "window": case["window"],
                     "thesis_percent": case["thesis_percent"]}
    return out


_WINDOW_LABELS = {"start": "transient", "end": "steady state", "whole": "whole record"}


def figure_call(entry: Mapping, datasets: Sequence, window_length: int,
                range_names: Sequence[str] = ()) -> tuple[tuple, dict]:
    """The plotting call of one ``eqdamp.figures`` entry: (leading positional
    arguments, keyword arguments) of the function ``roll.plots.eqdamp.FIGURES[kind]``;
    the caller appends ``out``, ``thesis_figure`` and ``caption``.

    ``datasets``: the run's :func:`roll.eqdamp.study.compare_run` dataset (kinds
    overlay, history, energy) or the :func:`~roll.eqdamp.study.error_surface` datasets
    in the order of ``range_names`` (kinds surface, contour).
    """
    kind = entry["kind"]
    if kind not in FIGURE_KINDS:
        raise ParameterError(f"kind = {kind!r} is not one of {FIGURE_KINDS}", "kind")
    if kind == "impact_arc":
        (ds,) = datasets
        return (ds,), {}
    if kind in _SURFACE_KINDS:
        if len(datasets) != len(range_names):
            raise ValueError(f"{len(datasets)} surface datasets for ranges {list(range_names)}")
        kw = {k: entry[k] for k in ("error", "window", "readings") if k in entry}
        return (dict(zip(range_names, datasets)), float(entry["qi"])), kw
    (ds,) = datasets
    P = int(ds.attrs["periods"])
    if entry.get("window_periods") is not None:  # the figure's own window length
        window_length = int(entry["window_periods"])
    series = entry.get("series")
    if kind == "overlay":
        return (ds,), {
            "history_window": window_periods(entry["history_window"], P, window_length),
            "phase_window": window_periods(entry["phase_window"], P, window_length),
            "series": series}
    windows = list(entry["windows"])
    kw = {"windows": [window_periods(w, P, window_length) for w in windows],
          "window_names": [_WINDOW_LABELS[w] for w in windows]}
    if series is not None:
        kw["series"] = series
    return (ds, "q" if kind == "history" else "energy"), kw


def targets(config: Mapping) -> list[str]:
    """Figures, table and datasets of the eqdamp study (the datasets are listed too,
    so that later stages, e.g. the claims report, can rely on them); none without an
    ``eqdamp`` section."""
    cfg = config.get("eqdamp")
    if not cfg:
        return []
    return ([f"results/figures/{f}.png" for f in cfg["figures"]]
            + [f"results/eqdamp/runs/{r}.nc" for r in cfg["runs"]]
            + [f"results/eqdamp/surface_{r}.nc" for r in cfg["surfaces"]["e_ranges"]]
            + ["results/eqdamp/sensitivity.nc", "results/eqdamp/zeta_eq_check.nc",
               "results/tables/eqdamp_quoted_errors.csv"])


def run_args(cfg: Mapping, run: str) -> dict:
    """Keyword arguments of :func:`roll.eqdamp.study.compare_run` for run ``run``."""
    r = cfg["runs"][run]
    return dict(qi=r["qi"], nu=r["nu"], a=r["a"], e=r["e"], z0=cfg["z0"], dz0=cfg["dz0"],
                periods=cfg["periods"], transient=cfg["transient"],
                n_per_period=cfg["n_per_period"])


def surface_args(cfg: Mapping, erange: str) -> dict:
    """Keyword arguments of :func:`roll.eqdamp.study.error_surface` for e range ``erange``."""
    s = cfg["surfaces"]
    lo, hi = s["e_ranges"][erange]
    nu, e = surface_grid(s["nu_min"], s["nu_max"], s["nu_step"], lo, hi, s["n_e"])
    return dict(qi=s["qi"], a=s["a"], nu=nu.tolist(), e=e.tolist(), z0=cfg["z0"],
                dz0=cfg["dz0"], periods=s["periods"], transient=s["transient"],
                n_per_period=cfg["n_per_period"])


def sensitivity_args(cfg: Mapping) -> dict:
    """Keyword arguments of :func:`roll.eqdamp.study.sensitivity`."""
    s = cfg["sensitivity"]
    return dict(cases=quoted_cases(cfg), z0=cfg["z0"], dz0=cfg["dz0"],
                periods=cfg["periods"], transient=cfg["transient"],
                n_per_period=cfg["n_per_period"], record_periods=s["record_periods"],
                n_values=s["n_per_period"], ic_z0=s["z0"], ic_dz0=s["dz0"])


def impact_arc_args(cfg: Mapping, fig: str) -> dict:
    """Keyword arguments of :func:`roll.eqdamp.theory.impact_response` for figure
    ``fig`` (kind impact_arc, Fig. 4.35)."""
    entry = cfg["figures"][fig]
    return {"eps": float(entry["eps"]), "e": float(entry.get("e", 1.0)),
            "arcs": int(entry.get("arcs", 3))}


def impact_arc_figures(cfg: Mapping | None) -> list[str]:
    """The figures of kind impact_arc (each has its dataset
    ``results/eqdamp/impact_arc_<fig>.nc``)."""
    return [f for f, e in ((cfg or {}).get("figures") or {}).items() if e["kind"] == "impact_arc"]


def figure_inputs(cfg: Mapping, fig: str) -> list[str]:
    """The datasets of figure ``fig``: its run, every e range's surface, or (kind
    impact_arc) its arcs of eq. 4.19."""
    entry = cfg["figures"][fig]
    if entry["kind"] == "impact_arc":
        return [f"results/eqdamp/impact_arc_{fig}.nc"]
    if entry["kind"] in _SURFACE_KINDS:
        return [f"results/eqdamp/surface_{r}.nc" for r in cfg["surfaces"]["e_ranges"]]
    return [f"results/eqdamp/runs/{entry['run']}.nc"]


def run_note(cfg: Mapping, fig: str, numerics: Mapping) -> str:
    """The caption sentence (RST) with the settings of figure ``fig``'s runs, from the
    ``eqdamp`` section and the ``numerics`` block of the config."""
    steps_per_period = numerics["steps_per_period"]
    entry = cfg["figures"][fig]
    n = cfg["n_per_period"]
    if entry["kind"] == "impact_arc":
        args = impact_arc_args(cfg, fig)
        return (f"*Computed:* eq. 4.19 arc after arc (ε = φ\\ :sub:`i`/φ\\ :sub:`A` = "
                f"{args['eps']:g}, e = {args['e']:g}, {args['arcs']} arcs), no damping; "
                "the first arc's duration also by integrating it numerically (scipy DOP853).")
    if entry["kind"] in _SURFACE_KINDS:
        s = cfg["surfaces"]
        return (f"*Run:* {s['periods']} forcing periods per grid point, steady state after "
                f"{s['transient']}; ν step {s['nu_step']}, {s['n_e']} values of e per range; "
                f"error shown: {entry['error']} ({entry['window']}), n = {n} samples per period, "
                f"{steps_per_period} RK4 steps per period.")
    return (f"*Run:* {cfg['periods']} forcing periods, steady state after "
            f"{cfg['transient']}; n = {n} error samples per period, {steps_per_period} RK4 "
            "steps per period.")


def dataset_expectation(config: Mapping, path: str) -> dict:
    """What a consumer expects of the eqdamp-stage dataset ``path`` (a compare run
    ``results/eqdamp/runs/<run>.nc``, a surface ``results/eqdamp/surface_<range>.nc``,
    ``results/eqdamp/sensitivity.nc`` or Fig. 4.35's ``impact_arc_<fig>.nc``, whose
    hash is its own arguments only): the :func:`roll.checks.expectation` of the run
    arguments its producing rule hashes (:func:`~roll.pipeline.common.hashed_inputs`
    of its study arguments; the attributes are the study's own)."""
    from pathlib import Path  # noqa: PLC0415

    from roll.checks import expectation, expected_attrs  # noqa: PLC0415 - xarray only here

    def attrs(args):  # the run's own q_i, nu, a, e (the physics block's q_i is hashed over them)
        return {**expected_attrs(args), "steps_per_period": config["numerics"]["steps_per_period"]}

    cfg, physics, num = config["eqdamp"], config["physics"], config["numerics"]
    stem = Path(path).stem
    if stem.startswith("impact_arc_"):
        fig = stem[len("impact_arc_"):]
        if fig not in impact_arc_figures(cfg):
            raise ParameterError(f"{path}: no figure {fig!r} of kind impact_arc in eqdamp.figures",
                                 "figures")
        return expectation("eqdamp_impact_arc", impact_arc_args(cfg, fig))
    if str(path).startswith("results/eqdamp/runs/"):
        if stem not in cfg["runs"]:
            raise ParameterError(f"{path}: no run {stem!r} in eqdamp.runs", "runs")
        args = run_args(cfg, stem)
        return expectation("eqdamp_compare", hashed_inputs(args, physics, num), attrs=attrs(args))
    if stem.startswith("surface_"):
        erange = stem[len("surface_"):]
        if erange not in cfg["surfaces"]["e_ranges"]:
            raise ParameterError(f"{path}: no e range {erange!r} in eqdamp.surfaces.e_ranges",
                                 "e_ranges")
        args = surface_args(cfg, erange)
        return expectation("eqdamp_surface", hashed_inputs(args, physics, num), attrs=attrs(args))
    if stem == "sensitivity":
        args = sensitivity_args(cfg)
        return expectation("eqdamp_sensitivity", hashed_inputs(args, physics, num), attrs=attrs(args))
    raise ParameterError(f"{path}: not a dataset of the eqdamp stage", "eqdamp")


def expectations(config: Mapping, paths) -> dict:
    """``{path: dataset_expectation}`` of those of ``paths`` that this stage makes and
    a consumer reads (``results/eqdamp/*.nc`` but the zeta check; others are left
    out): the ``expect`` param of a rule reading them."""
    return {str(p): dataset_expectation(config, str(p)) for p in paths
            if str(p).startswith("results/eqdamp/") and str(p).endswith(".nc")
            and not str(p).endswith("zeta_eq_check.nc")}
