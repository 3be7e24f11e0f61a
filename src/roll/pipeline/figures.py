"""From a figure declared in the workflow config to library calls.

The Snakemake workflow declares each thesis figure as data (``config/config.yaml``,
key ``figures``); this module holds the pure logic that turns one such entry into
the simulations it needs and the arguments of the plotting call, so that the
workflow scripts stay ten lines long and the logic is tested like the rest of the
library.  Nothing here imports Snakemake, and on purpose nothing here imports the
integrator or the plotting code either: the workflow reruns a rule whenever a
module it imports (transitively) changes, and a script that only needs to name a
case must not be rerun because a plot module was edited.

Vocabulary
----------
*figure entry*
    One value of the ``figures`` mapping of the config (after schema validation,
    so every optional key holds its default).  Response figures (``kind`` in
    :data:`RESPONSE_KINDS`) have figure-level ``model``, ``nu``, ``e``,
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
import re
from collections.abc import Callable, Mapping, Sequence

import numpy as np

from roll.params import Numerics, ParameterError, RollParams, check_periods
from roll.analysis.regimes import check_target

__all__ = [
    "RESPONSE_KINDS",
    "UNPERTURBED_KINDS",
    "PLOT_FUNCTIONS",
    "format_number",
    "case_name",
    "figure_cases",
    "check_globals",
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
    "plain_caption",
    "run_note",
    "thesis_chapter",
    "level_set_curves",
    "orbit_curves",
]

#: Figure kinds drawn from simulations, and the :mod:`roll.plots.response`
#: function that draws each.
PLOT_FUNCTIONS = {
    "time_history": "time_history_panels",
    "fft": "fft_panels",
    "phase": "phase_panels",
    "poincare": "poincare_panels",
    "combined": "combined_panels",
    "overlay": "overlay_panels",
}
RESPONSE_KINDS = tuple(PLOT_FUNCTIONS)
#: Figure kinds computed directly from :mod:`roll.physics` (thesis Sec. 3.3).
UNPERTURBED_KINDS = ("potential", "orbits")

_PHYSICS_KEYS = tuple(k for k in RollParams.field_names() if k not in ("model", "nu", "a", "e"))
_NUMERICS_KEYS = ("steps_per_period", "max_events_per_step")


# --------------------------------------------------------------------------- #
# Cases
# --------------------------------------------------------------------------- #
def format_number(x) -> str:
    """Shortest text that round-trips ``x``, without exponent or trailing zeros.

    ``0.094 -> "0.094"``, ``1.0 -> "1"``, ``-0.0 -> "0"``, ``1e-7 -> "0.0000001"``.
    Distinct floats give distinct texts, so names built from them are unique.
    """
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"cannot name a case after the non-finite number {x!r}")
    if x == 0.0:
        return "0"
    return np.format_float_positional(x, trim="-")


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
            case.update({k: physics[k] for k in _PHYSICS_KEYS})
            if panel.get("search") is not None:
                if search is None:
                    raise ParameterError("a panel with search needs the panel_search block")
                case.update(search=dict(panel["search"]), search_n_ic=int(search["n_ic"]),
                            search_seed=int(search["seed"]),
                            classifier=dict(search.get("classifier") or {}))
            else:
                case.update(z0=panel["z0"], dz0=panel["dz0"])
            case.update(periods=entry["periods"])
            case.update({k: numerics[k] for k in _NUMERICS_KEYS})
            cases.append(case)
    return cases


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
    numerics = Numerics(**{k: case[k] for k in _NUMERICS_KEYS})
    return params, q0, dq0, periods, numerics


def check_globals(physics: Mapping, numerics: Mapping) -> None:
    """Cross-field checks of the ``physics`` and ``numerics`` blocks (e.g. the
    barrier must lie above ``-q_capsize``); raises
    :class:`~roll.params.ParameterError` naming the block and key."""
    try:
        RollParams(**{k: physics[k] for k in _PHYSICS_KEYS})
    except ParameterError as err:
        raise ParameterError(f"physics: {err}") from None
    try:
        Numerics(**{k: numerics[k] for k in _NUMERICS_KEYS})
    except ParameterError as err:
        raise ParameterError(f"numerics: {err}") from None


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
    if entry["kind"] not in RESPONSE_KINDS:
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
    if "time" in ds.dims:
        out = out.isel(time=slice((transient - done) * int(ds.attrs["steps_per_period"]), None))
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


def plot_arguments(entry: Mapping, datasets: Sequence, caption: str) -> tuple[str, dict]:
    """The :mod:`roll.plots.response` function of a response figure and its keyword
    arguments (all but ``out``), from the entry and its datasets (one per case of
    :func:`figure_cases`, transient dropped).  The caption gets :func:`data_note`."""
    kind = entry["kind"]
    datasets = list(datasets)
    titles = panel_titles(entry, datasets)
    note = data_note(entry, datasets)
    caption = f"{caption} {note}".strip()
    common = {"thesis_figure": entry["thesis"], "caption": caption,
              "t_window": plot_window(entry)}
    if kind == "combined":
        return PLOT_FUNCTIONS[kind], {"datasets": datasets, "labels": titles, **common}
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
        return PLOT_FUNCTIONS[kind], {"groups": groups, "group_labels": titles,
                                      "series_labels": labels, "variables": variables,
                                      "texts": texts, "texts_in_title": True, **common}
    return PLOT_FUNCTIONS[kind], {"datasets": datasets, "labels": titles,
                                  "ncols": entry["ncols"], **common}


def plain_caption(rst: str) -> str:
    """Plain one-paragraph text of an RST caption (for PNG metadata).

    Drops ``**``/``*`` emphasis, unwraps ``:role:`text``` and ````literal````,
    and joins all lines and paragraphs with single spaces.
    """
    text = rst.replace("\\ ", "")  # RST escaped space, as in q\ :sub:`i`
    text = re.sub(r":[a-z]+:`([^`]*)`", r"\1", text)
    text = re.sub(r"``([^`]*)``", r"\1", text)
    text = re.sub(r"\*\*([^*]+)\*\*", r"\1", text)
    text = re.sub(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])", r"\1", text)
    return " ".join(text.split())


def run_note(entry: Mapping, physics: Mapping, numerics: Mapping) -> str:
    """One RST sentence stating the parameters a figure was made with, taken from
    the config so that the caption cannot drift from the run."""
    f = format_number
    coeffs = (f"q\\ :sub:`i` = {f(physics['qi'])}, C\\ :sub:`3` = {f(physics['c3'])}, "
              f"C\\ :sub:`5` = {f(physics['c5'])}")
    if entry["kind"] not in RESPONSE_KINDS:
        return f"*Parameters:* {coeffs}."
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


def thesis_chapter(thesis: str) -> str:
    """Report category of a thesis figure number: ``"3.5" -> "Chapter 3"``."""
    return f"Chapter {str(thesis).split('.')[0]}"


# --------------------------------------------------------------------------- #
# Unperturbed orbits (thesis Fig. 3.3)
# --------------------------------------------------------------------------- #
def _bisect(f: Callable, lo: float, hi: float, iterations: int = 80) -> float:
    """Root of ``f`` in ``[lo, hi]`` given ``f(lo) > 0 >= f(hi)`` (or reversed)."""
    flo = f(lo)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def level_set_curves(H: float, potential: Callable, z_min: float, z_max: float,
                     n: int = 801, scan: int = 4001) -> tuple[np.ndarray, np.ndarray]:
    """The level set ``z'^2 / 2 + potential(z) = H`` as drawable curves.

    Every interval of ``[z_min, z_max]`` where ``potential(z) < H`` gives one
    curve: its turning points are located by bisection (so the curve reaches
    ``z' = 0`` exactly, with no gap), ``n`` cosine-spaced points resolve them, and
    the upper (``z' > 0``) and lower branches are joined into a closed loop.  An
    interval that runs into ``z_min`` or ``z_max`` (an unbounded orbit) is left
    open there.  Curves are separated by NaN.

    Parameters
    ----------
    H
        Energy level.
    potential
        Vectorised ``Pi(z)``, e.g. ``lambda z: roll.physics.zhuravlev_potential(z, qi)``.
    z_min, z_max
        The range searched and drawn.
    n
        Points per branch.
    scan
        Points of the grid on which sign changes of ``H - Pi`` are bracketed.

    Returns
    -------
    z, dz
        Equal-length arrays (NaN-separated curves); empty if ``Pi >= H`` everywhere.
    """
    if not z_min < z_max:
        raise ValueError("need z_min < z_max")
    if n < 3 or scan < 3:
        raise ValueError("need n >= 3 and scan >= 3")

    def f(z):
        return H - float(np.asarray(potential(np.asarray(z, dtype=float))))

    grid = np.linspace(z_min, z_max, scan)
    inside = (H - np.asarray(potential(grid), dtype=float)) > 0.0
    zs, dzs = [], []
    i = 0
    while i < scan:
        if not inside[i]:
            i += 1
            continue
        j = i
        while j + 1 < scan and inside[j + 1]:
            j += 1
        left_open, right_open = i == 0, j == scan - 1
        lo = grid[0] if left_open else _bisect(f, grid[i], grid[i - 1])
        hi = grid[-1] if right_open else _bisect(f, grid[j], grid[j + 1])
        theta = np.linspace(0.0, math.pi, n)
        z = 0.5 * (lo + hi) - 0.5 * (hi - lo) * np.cos(theta)  # lo -> hi, dense at the ends
        dz = np.sqrt(np.clip(2.0 * (H - np.asarray(potential(z), dtype=float)), 0.0, None))
        if not left_open:
            dz[0] = 0.0
        if not right_open:
            dz[-1] = 0.0
        if left_open or right_open:  # open orbit: two branches
            zs += [z, [np.nan], z[::-1]]
            dzs += [dz, [np.nan], -dz[::-1]]
        else:  # closed loop: upper left -> right, lower right -> left
            zs.append(np.concatenate([z, z[-2::-1]]))
            dzs.append(np.concatenate([dz, -dz[-2::-1]]))
        zs.append([np.nan])
        dzs.append([np.nan])
        i = j + 1
    if not zs:
        return np.empty(0), np.empty(0)
    return np.concatenate(zs[:-1]).astype(float), np.concatenate(dzs[:-1]).astype(float)


def orbit_curves(orbits: Sequence[Mapping], potential: Callable, grazing_energy: float,
                 z_range: Sequence[float], n: int = 801) -> list[dict]:
    """Arguments of :func:`roll.plots.unperturbed.fig3_03` for the config's orbits.

    Each orbit entry has ``H`` (a number, or ``"grazing"`` for the grazing
    energy ``grazing_energy``) and a ``label``; the grazing orbit is dashed.
    Returns dicts with ``H``, ``z``, ``dz``, ``label``, ``linestyle``.
    """
    out = []
    for orbit in orbits:
        grazing = orbit["H"] == "grazing"
        H = float(grazing_energy) if grazing else float(orbit["H"])
        z, dz = level_set_curves(H, potential, z_range[0], z_range[1], n=n)
        out.append({"H": H, "z": z, "dz": dz, "label": orbit.get("label") or None,
                    "linestyle": "--" if grazing else "-"})
    return out
