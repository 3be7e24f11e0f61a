"""What a response figure draws and says: the time-history window of each row,
the row titles (the regime classified and the settling time discarded), the
caption notes and the keyword arguments of the plotting call.

Split from :mod:`roll.pipeline.responses` (which re-exports every name here), so
that each stays one concept: cases and jobs there, drawing arguments here.
Imports no numba, no integrator and no plotting code.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from roll.analysis.regimes import REGIMES
from roll.pipeline.common import coefficients_text, format_number

__all__ = [
    "plot_window",
    "plot_windows",
    "regime_note",
    "panel_titles",
    "search_note",
    "data_note",
    "max_deviation",
    "plot_arguments",
    "run_note",
]

_WINDOWED_KINDS = ("time_history", "combined", "overlay")


def plot_window(entry: Mapping, start: int = 0) -> tuple[float, float] | None:
    """``t_window`` (in ``tau``) of the plotting call: the entry's ``window``
    (given in forcing periods from the start of the record, ``start``: the
    classifier's settling time of a settled record, 0 for a record from the
    initial condition) for time histories (also the time-history column of
    combined figures and overlays), else None (whole record)."""
    window = entry.get("window")
    if entry["kind"] not in _WINDOWED_KINDS or window is None:
        return None
    period = 2.0 * math.pi / float(entry["nu"])
    return ((int(start) + float(window[0])) * period, (int(start) + float(window[1])) * period)


def plot_windows(entry: Mapping, datasets: Sequence) -> list | None:
    """:func:`plot_window` of every dataset (each settled record starts at its own
    settling time, ``record_start_period``); None where the kind draws whole records."""
    if plot_window(entry) is None:
        return None
    return [plot_window(entry, int(ds.attrs.get("record_start_period", 0))) for ds in datasets]


def _thousands(n) -> str:
    return f"{int(n):,}"


def _capsize_ordinal(attrs: Mapping) -> str:
    """The forcing period in which the record capsized, counted from 1 (period k
    runs from (k - 1) T to k T; ``capsize_period`` is the 0-based floor(t_c / T))."""
    return _thousands(int(attrs["capsize_period"]) + 1)


def regime_note(attrs: Mapping) -> str:
    """The line a row title shows of a settled record
    (:func:`roll.mapping.records.settled_record`): the regime the classifier found
    and the settling time discarded, e.g. ``period-4, 1 impact per 4 T; chaotic
    transient, 2,000 periods discarded``, ``rollover in period 37`` or ``not settled
    in 2,400 periods``.  Empty for a record from the initial condition."""
    if "regime_code" not in attrs:
        return ""
    name = REGIMES[int(attrs["regime_code"])]
    if name == "rollover":
        return f"rollover in period {_capsize_ordinal(attrs)}"
    if name == "unresolved":
        return f"not settled in {_thousands(attrs['periods_classified'])} periods"
    regime = str(attrs["regime"])
    if name in ("chaotic", "modulated"):
        regime += rf", $\lambda = {float(attrs['regime_lyapunov']):.2f}$"
    what = {"chaotic_transient": "chaotic transient, ",
            "modulated_transient": "modulated transient, "}.get(str(attrs["transient_kind"]), "")
    return f"{regime}; {what}{_thousands(attrs['record_start_period'])} periods discarded"


def _ic_text(z0, dz0) -> str:
    f = format_number
    return rf"$(z_0, z_0') = ({f(z0)}, {f(dz0)})$"


def _short(x: float) -> str:
    return f"{float(x):.3g}"


def panel_titles(entry: Mapping, datasets: Sequence | None = None) -> list[str]:
    """Panel titles ``a = ..., (z0, z0') = (..)`` (plus model / e when a panel
    overrides them), in mathtext; a panel's ``label`` replaces the model / e part.

    With ``datasets`` (one per case of :func:`figure_cases`, in order) the title of
    a settled record ends with :func:`regime_note` (the regime classified and the
    settling time discarded); a searched panel's initial condition is read from its
    dataset and its title says when the thesis's regime was not found.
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
        elif ds is not None and regime_note(ds.attrs):
            title += "\n" + regime_note(ds.attrs)
        titles.append(title)
    return titles


def search_note(attrs: Mapping) -> str:
    """The lines on a searched panel: the regime classified and the settling time
    discarded (:func:`regime_note`), after a line saying so where the thesis's
    regime was not found."""
    note = regime_note(attrs) or str(attrs["search_regime"])
    if int(attrs["search_found"]):
        return note
    target = str(attrs["search_target"]).split(",")[0]
    return f"{target} not found ({int(attrs['search_n_ic'])} ICs); shown:\n{note}"


def _record_note(attrs: Mapping) -> str:
    """Plain words on the window a settled record shows."""
    name = REGIMES[int(attrs["regime_code"])]
    start, n = int(attrs["record_start_period"]), int(attrs["periods"])
    span = f"periods {_thousands(start)}-{_thousands(start + n)} drawn"
    if name == "rollover":
        return f"rollover in period {_capsize_ordinal(attrs)} (counted from 1), {span}"
    if name == "unresolved":
        return (f"not settled in the {_thousands(attrs['periods_classified'])} periods "
                f"classified, {span}")
    return (f"{attrs['regime']}, classified after {_thousands(start)} periods "
            f"({str(attrs['transient_kind']).replace('_', ' ')}), {span}")


def data_note(entry: Mapping, datasets: Sequence) -> str:
    """Plain-text sentences on what the data say (appended to the figure's caption):
    the regime the classifier found for each settled row and the window drawn, and
    which searched panels show the thesis's regime and which do not."""
    per_panel = len(entry.get("series") or []) if entry["kind"] == "overlay" else 1
    rows = [f"({chr(ord('a') + i)}) {_record_note(datasets[i * per_panel].attrs)}"
            for i in range(len(entry["panels"])) if "regime_code" in datasets[i * per_panel].attrs]
    regimes = ("Regimes as classified (roll.analysis.classify; the record drawn starts at "
               "its settling time): " + "; ".join(rows) + ".") if rows else ""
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
        return regimes
    search = "Initial-condition search (seeded grazing-orbit sample, first match): " + \
        "; ".join(notes) + "."
    return f"{regimes} {search}".strip()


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
              "t_window": plot_window(entry) if kind == "overlay"
              else plot_windows(entry, datasets)}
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
            f"{int(numerics['steps_per_period'])} RK4 steps")
    if entry["kind"] == "overlay":
        text += f" from the initial condition, the first {int(entry['transient'])} not drawn"
    else:
        text += (" recorded per row after the regime classifier's settling time "
                 "(roll.analysis.classify; each row's title names the regime and the "
                 "periods discarded): time histories, spectra, phase portraits and "
                 "Poincaré maps show that settled window only")
    if entry["kind"] in _WINDOWED_KINDS and entry.get("window") is not None:
        w0, w1 = entry["window"]
        text += (f"; the time-history section shown is periods {f(w0)} to {f(w1)} of the "
                 "record")
    if entry["kind"] == "overlay":
        text += "; series: " + ", ".join(s.get("label") or s["model"] for s in entry["series"])
    return text + "."
