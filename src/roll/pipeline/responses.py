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
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from roll.analysis.regimes import check_target
from roll.params import PHYSICS_KEYS, Numerics, ParameterError, RollParams, check_periods
from roll.pipeline.common import NUMERICS_KEYS, coefficients_text, format_number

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
    "run_note",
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


def case_name(case: Mapping) -> str:
    """Readable, deterministic file stem of a simulation case.

    ``{model}_nu{nu}_a{a}_e{e}_z{z0}_dz{dz0}_P{periods}_N{steps}_M{events}``, e.g.
    ``elastic_nu0.88_a0.094_e1_z0.2_dz0_P400_N128_M256``; a searched panel has
    ``S{regime}-k{period}-i{impacts}-n{n_ic}-s{seed}`` in place of the initial
    condition.  The physics block (damping, stiffness, barrier, ...) and the
    classifier settings are global to a workflow config and are not part of the
    name; they are recorded in the file's ``inputs_json`` attribute and a change of
    them reruns the simulation through Snakemake's params trigger.
    """
    f = format_number
    ic = _search_tag(case) if is_search_case(case) else f"z{f(case['z0'])}_dz{f(case['dz0'])}"
    return (f"{case['model']}_nu{f(case['nu'])}_a{f(case['a'])}_e{f(case['e'])}"
            f"_{ic}_P{int(case['periods'])}"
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
                 search: Mapping | None = None) -> list[dict]:
    """The simulation cases of a response figure entry, in panel order.

    One case per panel; for ``overlay`` figures one per (panel, series), series
    innermost.  A panel with ``search`` (a target regime) gets its initial
    condition from the regime search configured by ``search`` (the config's
    ``panel_search`` block: ``n_ic``, ``seed``, ``classifier``)."""
    series = entry.get("series") if entry["kind"] == "overlay" else None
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
            case.update(periods=entry["periods"])
            case.update({k: numerics[k] for k in NUMERICS_KEYS})
            cases.append(case)
    return cases


def check(config: Mapping) -> None:
    """:func:`check_figure` for every response figure of a (schema-validated) config."""
    for fig, entry in config["figures"].items():
        check_figure(fig, entry, config["physics"], config["numerics"], config["panel_search"])


@dataclass
class Plan:
    """The jobs the response figures of a config need, by file stem."""

    #: Simulations with a given initial condition: case name -> case.
    cases: dict = field(default_factory=dict)
    #: Simulations of searched panels: case name -> case.
    search_cases: dict = field(default_factory=dict)
    #: Regime searches: search name -> its parameters (:func:`search_params`).
    searches: dict = field(default_factory=dict)
    #: Case names of each response figure, in panel order.
    by_figure: dict = field(default_factory=dict)

    def case(self, name: str) -> dict:
        """The case dict of simulation ``name`` (given or searched)."""
        return self.cases[name] if name in self.cases else self.search_cases[name]


def plan(config: Mapping) -> Plan:
    """Every simulation and regime search of the config's response figures; several
    figures that need the same case share it."""
    out = Plan()
    for fig, entry in config["figures"].items():
        if entry["kind"] not in KINDS:
            continue
        out.by_figure[fig] = []
        for case in figure_cases(entry, config["physics"], config["numerics"],
                                 config["panel_search"]):
            name = case_name(case)
            if is_search_case(case):
                out.search_cases[name] = case
                out.searches[search_name(case)] = search_params(case)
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
                 search: Mapping | None = None) -> None:
    """Cross-field checks of one figure entry that a JSON schema cannot express.

    For a response figure, checks ``transient < periods`` and
    ``0 <= window[0] < window[1] <= periods`` and builds every case, so that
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
    for j, case in enumerate(figure_cases(entry, physics, numerics, search)):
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


_WINDOWED_KINDS = ("time_history", "combined", "overlay")


def plot_window(entry: Mapping) -> tuple[float, float] | None:
    """``t_window`` (in ``tau``) of the plotting call: the entry's ``window``
    (given in forcing periods) for time histories (also the time-history column
    of combined figures and overlays), else None (whole record)."""
    window = entry.get("window")
    if entry["kind"] not in _WINDOWED_KINDS or window is None:
        return None
    period = 2.0 * math.pi / float(entry["nu"])
    return (float(window[0]) * period, float(window[1]) * period)


def _ic_text(z0, dz0) -> str:
    f = format_number
    return rf"$(z_0, z_0') = ({f(z0)}, {f(dz0)})$"


def _short(x: float) -> str:
    return f"{float(x):.3g}"


def panel_titles(entry: Mapping, datasets: Sequence | None = None) -> list[str]:
    """Panel titles ``a = ..., (z0, z0') = (..)`` (plus model / e when a panel
    overrides them), in mathtext; a panel's ``label`` replaces the model / e part.

    A searched panel's initial condition is read from its dataset (``datasets``,
    one per case of :func:`figure_cases`, in order) and its title ends with the
    regime found - or says the thesis's regime was not found.
    """
    titles = []
    per_panel = len(entry.get("series") or []) if entry["kind"] == "overlay" else 1
    for i, panel in enumerate(entry["panels"]):
        f = format_number
        ds = datasets[i * per_panel] if datasets is not None else None
        if panel.get("search") is not None:
            if ds is None:
                ic = r"$(z_0, z_0')$ from the regime search"
            else:
                ic = _ic_text(_short(ds.attrs["z0"]), _short(ds.attrs["dz0"]))
        else:
            ic = _ic_text(panel["z0"], panel["dz0"])
        title = rf"$a = {f(panel['a'])}$,  {ic}"
        extra = []
        if panel.get("label"):
            extra.append(str(panel["label"]))
        else:
            if panel.get("model") is not None:
                extra.append(str(panel["model"]))
            if panel.get("e") is not None:
                extra.append(rf"$e = {f(panel['e'])}$")
        if panel.get("label"):
            title = f"{panel['label']}\n{title}"
        elif extra:
            title = title + ", " + ", ".join(extra)
        if panel.get("search") is not None and ds is not None:
            title += "\n" + search_note(ds.attrs)
        titles.append(title)
    return titles


def search_note(attrs: Mapping) -> str:
    """One line on a searched panel: the regime found, or that the thesis's
    regime was not found and what is shown instead."""
    if int(attrs["search_found"]):
        return f"{attrs['search_regime']}"
    target = str(attrs["search_target"]).split(",")[0]
    return (f"{target} not found ({int(attrs['search_n_ic'])} ICs); "
            f"shown: {attrs['search_regime']}")


def data_note(entry: Mapping, datasets: Sequence) -> str:
    """Plain-text sentences on what the data say about searched panels (appended
    to the figure's caption): which panels show the thesis's regime and which
    do not."""
    notes = []
    for i, panel in enumerate(entry["panels"]):
        if panel.get("search") is None:
            continue
        a = datasets[i].attrs
        tag = f"({chr(ord('a') + i)})"
        ic = f"(z0, z0') = ({_short(a['z0'])}, {_short(a['dz0'])})"
        start = f"record from {int(a['record_start_period'])} T"
        if int(a["search_found"]):
            notes.append(f"{tag} {a['search_regime']} at {ic}, candidate "
                         f"{int(a['search_chosen']) + 1} of {int(a['search_n_ic'])}, {start}")
        else:
            notes.append(f"{tag} the thesis's regime ({a['search_target']}) was NOT found among "
                         f"{int(a['search_n_ic'])} initial conditions; shown: "
                         f"{a['search_regime']} at {ic}, {start}")
    if not notes:
        return ""
    return "Initial-condition search (seeded grazing-orbit sample, first match): " + \
        "; ".join(notes) + "."


def max_deviation(ref, ds, var: str, t_window=None) -> float:
    """Largest ``|ds[var] - ref[var]|`` over the common finite samples of two runs
    on the same time grid (within ``t_window``, in tau); NaN if none."""
    t0, t1 = t_window if t_window is not None else (-np.inf, np.inf)
    tau_r = np.asarray(ref["tau"].values, dtype=float)
    tau_d = np.asarray(ds["tau"].values, dtype=float)
    n = min(tau_r.size, tau_d.size)
    if n == 0 or not np.allclose(tau_r[:n], tau_d[:n], rtol=0, atol=1e-9 * max(1.0, tau_r[n - 1])):
        raise ValueError("max_deviation needs runs on the same time grid")
    y_r = np.asarray(ref[var].values, dtype=float)[:n]
    y_d = np.asarray(ds[var].values, dtype=float)[:n]
    keep = (tau_r[:n] >= t0) & (tau_r[:n] <= t1) & np.isfinite(y_r) & np.isfinite(y_d)
    return float(np.max(np.abs(y_d[keep] - y_r[keep]))) if keep.any() else float("nan")


_VAR_SYMBOL = {"q": "q", "dq": "q'"}


def plot_arguments(entry: Mapping, datasets: Sequence, caption: str) -> dict:
    """Keyword arguments (all but ``out``) of ``roll.plots.response.FIGURES[kind]`` for
    a response figure, from the entry and its datasets (one per case of
    :func:`figure_cases`, transient dropped).  The caption gets :func:`data_note`."""
    kind = entry["kind"]
    datasets = list(datasets)
    titles = panel_titles(entry, datasets)
    note = data_note(entry, datasets)
    caption = f"{caption} {note}".strip()
    common = {"thesis_figure": entry["thesis"], "caption": caption,
              "t_window": plot_window(entry)}
    if kind == "combined":
        return {"datasets": datasets, "labels": titles, **common}
    if kind == "overlay":
        series = entry["series"]
        k = len(series)
        groups = [datasets[i * k:(i + 1) * k] for i in range(len(entry["panels"]))]
        variables = ("q", "dq")
        texts = []
        for g in groups:
            row = []
            for var in variables:
                parts = []
                for j in range(1, k):
                    dev = max_deviation(g[0], g[j], var, common["t_window"])
                    parts.append(f"{series[j].get('label') or series[j]['model']} {dev:.1e}")
                row.append(f"max |Δ{_VAR_SYMBOL[var]}|: " + ", ".join(parts) if k > 1 else None)
            texts.append(row)
        labels = [s.get("label") or s["model"] for s in series]
        return {"groups": groups, "group_labels": titles, "series_labels": labels,
                "variables": variables, "texts": texts, "texts_in_title": True, **common}
    return {"datasets": datasets, "labels": titles, "ncols": entry["ncols"], **common}


def run_note(entry: Mapping, physics: Mapping, numerics: Mapping) -> str:
    """One RST sentence stating the parameters a response figure was made with, taken
    from the config so that the caption cannot drift from the run."""
    f = format_number
    coeffs = coefficients_text(physics)
    mixed = entry["kind"] == "overlay" or any(
        panel.get("model") is not None or panel.get("e") is not None for panel in entry["panels"])
    models = ("model and e as in the panel titles, " if mixed
              else f"model {entry['model']}, e = {f(entry['e'])}, ")
    text = (f"*Parameters:* {models}ν = {f(entry['nu'])}, "
            f"ζ̄ = {f(physics['zeta'])}, γ = {f(physics['gamma'])}, {coeffs}; "
            f"{int(entry['periods'])} forcing periods T = 2π/ν of "
            f"{int(numerics['steps_per_period'])} RK4 steps, the first "
            f"{int(entry['transient'])} discarded as transient")
    if entry["kind"] in _WINDOWED_KINDS and entry.get("window") is not None:
        w0, w1 = entry["window"]
        text += f"; the time-history section shown is τ/T = {f(w0)} to {f(w1)}"
    if entry["kind"] == "overlay":
        text += "; series: " + ", ".join(s.get("label") or s["model"] for s in entry["series"])
    return text + "."


#: Variables a response figure needs of a simulation, and a table of a search.
SIM_NEEDED = ["q_strobe", "dq_strobe", "q", "impact_time", "status"]
SEARCH_NEEDED = ["regime", "period", "impacts_per_cycle"]


def expectations(p: Plan, paths) -> dict:
    """``{path: expectation}`` (:func:`roll.checks.expectation`) of the response-stage
    datasets ``paths`` (``results/sims/<case>.nc``, ``results/search/<name>.nc``) from
    the arguments their producing rules get: the ``expect`` param of their readers."""
    from roll.checks import expectation, expected_attrs  # noqa: PLC0415 - xarray only here

    out = {}
    for path in map(str, paths):
        name = path.rsplit("/", 1)[-1].removesuffix(".nc")
        if "/search/" in path:
            case = p.searches[name]
            out[path] = expectation("panel_search", case, variables=SEARCH_NEEDED)
        elif name in p.search_cases:  # its record starts after settling: no periods attr check
            case = p.search_cases[name]
            attrs = {k: v for k, v in expected_attrs(case).items()
                     if k in ("model", "nu", "e", "qi", "a")}
            out[path] = expectation("simulate_searched", case, variables=SIM_NEEDED, attrs=attrs)
        else:
            out[path] = expectation("simulate", p.cases[name], variables=SIM_NEEDED)
    return out
