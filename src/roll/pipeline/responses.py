"""From a response figure declared in the workflow config to library calls.

The Snakemake workflow declares each thesis figure as data (``config/config.yaml``,
key ``figures``); this module holds the pure logic that turns one response-figure
entry (time history, FFT, phase portrait, Poincare map, combined, overlay: thesis
Secs. 3.4, 4.2-4.4) into the simulations it needs, the regime searches of panels
the thesis gives only a regime for, and the arguments of its plotting call.  The
workflow scripts stay ten lines long and the logic is tested like the rest of the
library.  Nothing here imports Snakemake, the integrator or the plotting code
(see :mod:`roll.pipeline`).

Vocabulary
----------
*figure entry*
    One value of the ``figures`` mapping of the config (after schema validation,
    so every optional key holds its default).  Response figures (``kind`` in
    :data:`KINDS`) have figure-level ``model``, ``nu``, ``e``,
    ``periods``, ``transient``, ``window``, ``ncols`` and a list of ``panels``, each
    with ``a``, ``z0``, ``dz0`` and optional ``model`` / ``e`` overrides.
*case*
    One simulation: a flat dict of every :class:`~roll.params.RollParams` field,
    the Zhuravlev initial condition ``z0``, ``dz0`` (physical ``q0 = qi + z0``,
    ``q0' = dz0``), ``periods`` and the :class:`~roll.params.Numerics` fields.
    :func:`case_name` names it; several figures that need the same case (thesis
    Figs. 3.5-3.8 show the same runs) share one simulation.
*settled record*
    What a response row of every kind but ``overlay`` draws: the initial condition
    is classified (:mod:`roll.analysis.classify`, settings of the config's
    ``responses.classifier``, or ``panel_search.classifier`` for a searched panel)
    and ``periods`` forcing periods are recorded from the classifier's settling
    time on (:func:`roll.mapping.records.settled_record`); the row title names the
    regime classified and the periods discarded (:func:`regime_note`).  A settled
    case carries ``classifier``; an overlay case (Figs. 4.32-4.34 compare models from
    the same initial condition) is recorded from the initial condition and drops
    the figure's ``transient``.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from roll.analysis.regimes import check_target
from roll.params import PHYSICS_KEYS, Numerics, ParameterError, RollParams, check_periods
from roll.pipeline.common import NUMERICS_KEYS, format_number
from roll.pipeline.response_drawing import (
    data_note,
    max_deviation,
    panel_titles,
    plot_arguments,
    plot_window,
    plot_windows,
    regime_note,
    run_note,
    search_note,
)

__all__ = [
    "KINDS",
    "Plan",
    "plan",
    "targets",
    "case_name",
    "figure_cases",
    "check",
    "check_figure",
    "case_arguments",
    "initial_condition",
    "steady_state",
    "plot_window",
    "panel_titles",
    "plot_arguments",
    "max_deviation",
    "data_note",
    "search_note",
    "search_name",
    "search_params",
    "is_search_case",
    "is_settled_case",
    "run_note",
    "regime_note",
    "drawn_record",
    "plot_windows",
]

#: Figure kinds drawn from simulations (each drawn by ``roll.plots.response.FIGURES[kind]``).
KINDS = ("time_history", "fft", "phase", "poincare", "combined", "overlay")


# --------------------------------------------------------------------------- #
# Cases
# --------------------------------------------------------------------------- #
def _search_tag(case: Mapping) -> str:
    t = case["search"]
    return (f"S{t['regime']}-k{int(t['period'])}-i{int(t['impacts_per_cycle'])}"
            f"-n{int(case['search_n_ic'])}-s{int(case['search_seed'])}")


def is_search_case(case: Mapping) -> bool:
    """Is ``case`` a panel whose initial condition comes from a regime search?"""
    return case.get("search") is not None


def is_settled_case(case: Mapping) -> bool:
    """Is ``case`` a settled record of a given initial condition (not searched, not
    an overlay series recorded from the initial condition)?"""
    return not is_search_case(case) and case.get("classifier") is not None


def case_name(case: Mapping) -> str:
    """Readable, deterministic file stem of a simulation case.

    ``{model}_nu{nu}_a{a}_e{e}_z{z0}_dz{dz0}_P{periods}_N{steps}_M{events}``, e.g.
    ``elastic_nu0.88_a0.094_e1_z0.2_dz0_P400_N128_M256`` for a record from the
    initial condition; a settled record has ``R{periods}`` (periods recorded after
    settling) in place of ``P{periods}``; a searched panel (always settled) has
    ``S{regime}-k{period}-i{impacts}-n{n_ic}-s{seed}`` in place of the initial
    condition.  The physics block (damping, stiffness, barrier, ...) and the
    classifier settings are global to a workflow config and are not part of the
    name; they are recorded in the file's ``inputs_json`` attribute and a change of
    them reruns the simulation through Snakemake's params trigger.
    """
    f = format_number
    ic = _search_tag(case) if is_search_case(case) else f"z{f(case['z0'])}_dz{f(case['dz0'])}"
    record = "P" if case.get("classifier") is None else "R"
    return (f"{case['model']}_nu{f(case['nu'])}_a{f(case['a'])}_e{f(case['e'])}"
            f"_{ic}_{record}{int(case['periods'])}"
            f"_N{int(case['steps_per_period'])}_M{int(case['max_events_per_step'])}")


def search_name(case: Mapping) -> str:
    """File stem of the regime search a searched case needs (no record length)."""
    f = format_number
    return (f"{case['model']}_nu{f(case['nu'])}_a{f(case['a'])}_e{f(case['e'])}"
            f"_{_search_tag(case)}"
            f"_N{int(case['steps_per_period'])}_M{int(case['max_events_per_step'])}")


def search_params(case: Mapping) -> dict:
    """The search's part of a searched case: everything but ``periods``."""
    return {k: v for k, v in case.items() if k != "periods"}


def _override(panel: Mapping, key: str, entry: Mapping):
    """A panel's own ``key`` if set (not None), else the figure's."""
    value = panel.get(key)
    return entry[key] if value is None else value


def figure_cases(entry: Mapping, physics: Mapping, numerics: Mapping,
                 search: Mapping | None = None, responses: Mapping | None = None) -> list[dict]:
    """The simulation cases of a response figure entry, in panel order.

    One case per panel; for ``overlay`` figures one per (panel, series), series
    innermost.  A panel with ``search`` (a target regime) gets its initial
    condition from the regime search configured by ``search`` (the config's
    ``panel_search`` block: ``n_ic``, ``seed``, ``classifier``).  Every other panel
    of a figure that is not an overlay is a settled record classified with
    ``responses["classifier"]`` (the config's ``responses`` block; None: the
    library's default settings)."""
    series = entry.get("series") if entry["kind"] == "overlay" else None
    settle = dict((responses or {}).get("classifier") or {})
    cases = []
    for panel in entry["panels"]:
        for s in (series or [{}]):
            case = {
                "model": s.get("model") or _override(panel, "model", entry),
                "nu": entry["nu"],
                "a": panel["a"],
                "e": s.get("e") if s.get("e") is not None else _override(panel, "e", entry),
            }
            case.update({k: physics[k] for k in PHYSICS_KEYS})
            if panel.get("search") is not None:
                if search is None:
                    raise ParameterError("a panel with search needs the panel_search block")
                case.update(search=dict(panel["search"]), search_n_ic=int(search["n_ic"]),
                            search_seed=int(search["seed"]),
                            classifier=dict(search.get("classifier") or {}))
            else:
                case.update(z0=panel["z0"], dz0=panel["dz0"])
                if series is None:
                    case.update(classifier=settle)
            case.update(periods=entry["periods"])
            case.update({k: numerics[k] for k in NUMERICS_KEYS})
            cases.append(case)
    return cases


def check(config: Mapping) -> None:
    """:func:`check_figure` for every response figure of a (schema-validated) config.
    (The cross-field rules of ``responses.classifier``, like those of
    ``panel_search.classifier``, are checked by the job that classifies, so that this
    module, imported by every response rule, pulls in no integrator.)"""
    for fig, entry in config["figures"].items():
        check_figure(fig, entry, config["physics"], config["numerics"], config["panel_search"],
                     config.get("responses"))


@dataclass
class Plan:
    """The jobs the response figures of a config need, by file stem."""

    #: Simulations with a given initial condition recorded from it (overlays): name -> case.
    cases: dict = field(default_factory=dict)
    #: Settled records of a given initial condition: case name -> case.
    settled_cases: dict = field(default_factory=dict)
    #: Simulations of searched panels: case name -> case.
    search_cases: dict = field(default_factory=dict)
    #: Regime searches: search name -> its parameters (:func:`search_params`).
    searches: dict = field(default_factory=dict)
    #: Case names of each response figure, in panel order.
    by_figure: dict = field(default_factory=dict)

    def case(self, name: str) -> dict:
        """The case dict of simulation ``name`` (given, settled or searched)."""
        for cases in (self.cases, self.settled_cases, self.search_cases):
            if name in cases:
                return cases[name]
        raise KeyError(name)


def plan(config: Mapping) -> Plan:
    """Every simulation and regime search of the config's response figures; several
    figures that need the same case share it."""
    out = Plan()
    for fig, entry in config["figures"].items():
        if entry["kind"] not in KINDS:
            continue
        out.by_figure[fig] = []
        for case in figure_cases(entry, config["physics"], config["numerics"],
                                 config["panel_search"], config.get("responses")):
            name = case_name(case)
            if is_search_case(case):
                out.search_cases[name] = case
                out.searches[search_name(case)] = search_params(case)
            elif is_settled_case(case):
                out.settled_cases[name] = case
            else:
                out.cases[name] = case
            out.by_figure[fig].append(name)
    return out


def targets(config: Mapping) -> list[str]:
    """The response figures of the config and, if any panel is searched, the table
    of the searches' outcomes."""
    figs = [f"results/figures/{fig}.png" for fig, entry in config["figures"].items()
            if entry["kind"] in KINDS]
    return figs + (["results/tables/panel_search.csv"] if plan(config).searches else [])


def initial_condition(params: RollParams, z0: float, dz0: float) -> tuple[float, float]:
    """Physical initial state ``(q0, q0') = (qi + z0, z0')`` of a Zhuravlev pair.

    Raises :class:`~roll.params.ParameterError` unless ``0 <= z0 < q_capsize - qi``
    (the state must lie between the barrier and the capsize angle) and
    ``|z0'| <= 10``, the bounds :func:`roll.integrate.trajectory.check_initial_condition`
    enforces at run time.
    """
    for name, v in (("z0", z0), ("dz0", dz0)):
        if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)) \
                or not math.isfinite(v):
            raise ParameterError(f"{name} must be a finite number, got {v!r}")
    zmax = params.q_capsize - params.qi
    if not 0.0 <= z0 < zmax:
        raise ParameterError(
            f"z0 = {z0!r} is out of range: allowed [0, q_capsize - qi) = [0, {zmax:g})")
    if abs(dz0) > 10.0:
        raise ParameterError(f"dz0 = {dz0!r} is out of range: allowed [-10, 10]")
    return params.qi + float(z0), float(dz0)


def case_arguments(case: Mapping) -> tuple[RollParams, float, float, int, Numerics]:
    """Positional arguments of :func:`roll.integrate.trajectory.simulate` for ``case``:
    ``(params, q0, dq0, periods, numerics)``; every value is range-checked.
    (For a searched case, use :func:`search_arguments`.)"""
    params = RollParams(**{k: case[k] for k in RollParams.field_names()})
    q0, dq0 = initial_condition(params, case["z0"], case["dz0"])
    periods = check_periods("periods", case["periods"], 1)
    numerics = Numerics(**{k: case[k] for k in NUMERICS_KEYS})
    return params, q0, dq0, periods, numerics


def check_figure(fig_id: str, entry: Mapping, physics: Mapping, numerics: Mapping,
                 search: Mapping | None = None, responses: Mapping | None = None) -> None:
    """Cross-field checks of one figure entry that a JSON schema cannot express.

    For a response figure, checks ``transient < periods`` (and ``transient = 0``
    unless the figure is an overlay: the other kinds start after the classifier's
    settling time), ``0 <= window[0] < window[1] <= periods`` and builds every case,
    so that
    :class:`~roll.params.RollParams`, the initial condition and
    :class:`~roll.params.Numerics` validate their ranges.  Raises
    :class:`~roll.params.ParameterError` whose message starts with the config path
    of the offending entry, e.g. ``figures.fig3_05.panels[2]: z0 = 2 is out of range ...``.
    """
    where = f"figures.{fig_id}"
    if entry["kind"] not in KINDS:
        return
    periods, transient, window = entry["periods"], entry["transient"], entry.get("window")
    if not 0 <= transient < periods:
        raise ParameterError(
            f"{where}.transient = {transient!r} is out of range: allowed [0, periods = {periods})")
    if transient and entry["kind"] != "overlay":
        raise ParameterError(
            f"{where}.transient = {transient!r}: only overlay figures drop a fixed transient; "
            f"the other kinds record periods = {periods} forcing periods after the regime "
            "classifier's settling time (responses.classifier), drop transient")
    if window is not None and not (0 <= window[0] < window[1] <= periods):
        raise ParameterError(
            f"{where}.window = {list(window)!r} must satisfy 0 <= start < end <= periods = {periods}")
    if entry["kind"] == "overlay" and not entry.get("series"):
        raise ParameterError(f"{where}.series: an overlay figure needs at least one series")
    per_panel = len(entry.get("series") or []) if entry["kind"] == "overlay" else 1
    for i, panel in enumerate(entry["panels"]):
        has_ic = panel.get("z0") is not None and panel.get("dz0") is not None
        if panel.get("search") is not None:
            if panel.get("z0") is not None or panel.get("dz0") is not None:
                raise ParameterError(f"{where}.panels[{i}]: give either search or z0 and dz0, "
                                     "not both")
            if search is None:
                raise ParameterError(f"{where}.panels[{i}].search needs the panel_search "
                                     "block of the config")
            try:
                check_target(panel["search"])
            except ParameterError as err:
                raise ParameterError(f"{where}.panels[{i}].{err}") from None
        elif not has_ic:
            raise ParameterError(f"{where}.panels[{i}]: needs z0 and dz0 (the initial "
                                 "condition) or search (a target regime)")
    for j, case in enumerate(figure_cases(entry, physics, numerics, search, responses)):
        i = j // per_panel
        try:
            if is_search_case(case):
                RollParams(**{k: case[k] for k in RollParams.field_names()})
                check_periods("periods", case["periods"], 1)
            else:
                case_arguments(case)
        except ParameterError as err:
            raise ParameterError(f"{where}.panels[{i}]: {err}") from None


# --------------------------------------------------------------------------- #
# Drawing arguments
# --------------------------------------------------------------------------- #
def steady_state(ds, transient: int):
    """The part of a simulation dataset from forcing period ``transient`` on.

    Keeps the dense series from ``tau = transient T``, the stroboscopic samples
    with ``period >= transient`` and the impacts after ``transient T``, and sets
    the ``transient`` attribute.  ``ds`` is a dataset of
    :func:`roll.integrate.trajectory.trajectory_dataset` (possibly with a transient already
    dropped, which must not exceed ``transient``).
    """
    transient = int(transient)
    done = int(ds.attrs.get("transient", 0))
    if transient < done:
        raise ValueError(f"dataset starts at period {done}, cannot start it at {transient}")
    if "capsize_time" in ds and np.isfinite(float(ds["capsize_time"].values)):
        t_cap = float(ds["capsize_time"].values)
        if t_cap < transient * 2.0 * math.pi / float(ds.attrs["nu"]):
            # capsized during the transient: the whole (finite) record is what there is
            return ds.assign_attrs(transient=done, capsized_before_transient=1)
    out = ds.sel(period=slice(transient, None))
    if "tau" in ds.dims:
        out = out.isel(tau=slice((transient - done) * int(ds.attrs["steps_per_period"]), None))
    if "impact" in ds.dims:
        tau0 = transient * 2.0 * math.pi / float(ds.attrs["nu"])
        out = out.isel(impact=np.flatnonzero(np.asarray(ds["impact_time"].values) >= tau0))
    out.attrs = {**ds.attrs, "transient": transient}  # a new dict: ds keeps its attrs
    return out


def drawn_record(ds, entry: Mapping):
    """The part of a simulation dataset that a response figure draws: a settled
    record whole (it starts at the classifier's settling time, its ``transient``
    attribute), a record from the initial condition after the figure's ``transient``
    (:func:`steady_state`)."""
    return steady_state(ds, max(int(entry["transient"]), int(ds.attrs.get("transient", 0))))


#: Variables a response figure needs of a simulation, and a table of a search.
SIM_NEEDED = ["q_strobe", "dq_strobe", "q", "impact_time", "status"]
SEARCH_NEEDED = ["regime", "period", "impacts_per_cycle"]


def expectations(p: Plan, paths) -> dict:
    """``{path: expectation}`` (:func:`roll.checks.expectation`) of the response-stage
    datasets ``paths`` (``results/sims/<case>.nc``, ``results/search/<name>.nc``) from
    the arguments their producing rules get: the ``expect`` param of their readers."""
    from roll.checks import expectation  # noqa: PLC0415 - xarray only here

    out = {}
    for path in map(str, paths):
        name = path.rsplit("/", 1)[-1].removesuffix(".nc")
        if "/search/" in path:
            case = p.searches[name]
            out[path] = expectation("panel_search", case, variables=SEARCH_NEEDED)
        elif name in p.search_cases:
            out[path] = expectation("simulate_searched", p.search_cases[name],
                                    variables=SIM_NEEDED)
        elif name in p.settled_cases:
            out[path] = expectation("simulate_settled", p.settled_cases[name],
                                    variables=SIM_NEEDED)
        else:
            out[path] = expectation("simulate", p.cases[name], variables=SIM_NEEDED)
    return out
