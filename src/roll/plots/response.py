"""Thesis-style response figures from simulation datasets (Figs. 3.5-3.8, 3.11-3.14, ...).

A *simulation dataset* is an :class:`xarray.Dataset` with

* coordinate ``tau`` (dimension ``time``): nondimensional time ``omega_n t``;
* ``q(time)``, ``dq(time)``: roll angle and rate in the physical coordinate;
* ``q_strobe(period)``, ``dq_strobe(period)``: stroboscopic (Poincare) samples,
  one per forcing period after the transient;
* scalars ``capsized`` (0/1) and ``n_impacts``;
* attributes ``model``, ``nu``, ``a``, ``e``, ``qi`` (and optionally
  ``q_barrier``, the barrier position in ``q``; if absent the barrier is drawn
  at ``q = qi``).

Each ``*_panels`` function draws one panel per dataset - time history, FFT
amplitude spectrum, phase portrait or Poincare map - in a page-width grid
labelled (a), (b), ..., and :func:`overlay_panels` overlays several models on
the same axes for comparison figures; :data:`FIGURES` maps each figure kind of
the config to its function.  All of them share one panel loop
(:func:`roll.plots.style.panel_figure`) and the style of :mod:`roll.plots.style`.
"""
from __future__ import annotations

from collections.abc import Sequence

import matplotlib as mpl
import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from roll.plots import style
from roll.analysis.spectra import amplitude_spectrum

__all__ = [
    "FIGURES",
    "time_history_panels",
    "fft_panels",
    "phase_panels",
    "poincare_panels",
    "combined_panels",
    "overlay_panels",
    "draw_time_history",
    "draw_fft",
    "draw_phase",
    "draw_poincare",
    "LABELS",
]

#: Axis labels (all quantities are nondimensional, unit "1").
LABELS = {
    "tau": r"$\tau$ (1)",
    "q": r"$q$ (1)",
    "dq": r"$q'$ (1)",
    "q_strobe": r"$q$ (1)",
    "dq_strobe": r"$q'$ (1)",
    "omega": r"$\omega/\omega_n$ (1)",
    "amplitude": r"$|Q|$ (1)",
}

#: Upper limit of the frequency-ratio axis of FFT panels.
FFT_OMEGA_MAX = 3.0

_TextSpec = Sequence[str | None] | Sequence[Sequence[str | None]] | None


# --------------------------------------------------------------------------- #
# Dataset access
# --------------------------------------------------------------------------- #
def _finite_prefix(*arrays: np.ndarray) -> int:
    """Length of the leading run where all arrays are finite (stops at capsize/NaN)."""
    bad = ~np.logical_and.reduce([np.isfinite(a) for a in arrays])
    return int(np.argmax(bad)) if bad.any() else len(arrays[0])


def _series(ds: xr.Dataset, names: Sequence[str], t_window=None) -> list[np.ndarray]:
    """``[tau, ds[name]...]`` restricted to ``t_window`` and to finite samples."""
    tau = np.asarray(ds["tau"].values, dtype=float)
    cols = [np.asarray(ds[n].values, dtype=float) for n in names]
    keep = np.ones(tau.size, dtype=bool)
    if t_window is not None:
        t0, t1 = t_window
        keep = (tau >= (-np.inf if t0 is None else t0)) & (tau <= (np.inf if t1 is None else t1))
    tau, cols = tau[keep], [c[keep] for c in cols]
    n = _finite_prefix(tau, *cols)
    return [tau[:n], *(c[:n] for c in cols)]


def _barrier(ds: xr.Dataset) -> float | None:
    value = ds.attrs.get("q_barrier", ds.attrs.get("qi"))
    return None if value is None else float(value)


def _capsized(ds: xr.Dataset) -> bool:
    return "capsized" in ds and bool(int(np.asarray(ds["capsized"].values)))


def _default_label(ds: xr.Dataset) -> str:
    a = ds.attrs.get("a")
    return f"$a = {float(a):g}$" if a is not None else str(ds.attrs.get("model", ""))


def _labels(datasets: Sequence[xr.Dataset], labels: Sequence[str] | None) -> list[str]:
    if labels is None:
        return [_default_label(ds) for ds in datasets]
    if len(labels) != len(datasets):
        raise ValueError(f"{len(datasets)} datasets but {len(labels)} labels")
    return [str(s) for s in labels]


def _uniform_dt(tau: np.ndarray) -> float:
    if tau.size < 2:
        raise ValueError("need at least two time samples for a spectrum")
    steps = np.diff(tau)
    dt = float(np.median(steps))
    if not np.allclose(steps, dt, rtol=1e-6, atol=1e-12 * max(1.0, abs(tau[-1]))):
        raise ValueError("the FFT needs uniformly sampled tau")
    return dt


# --------------------------------------------------------------------------- #
# Shared drawing helpers
# --------------------------------------------------------------------------- #
def _barrier_line(ax, ds: xr.Dataset, orientation: str) -> None:
    """Dashed grey barrier line: horizontal (``"h"``, q on y) or vertical (``"v"``)."""
    qb = _barrier(ds)
    if qb is None:
        return
    line = ax.axhline if orientation == "h" else ax.axvline
    line(qb, color=style.REFERENCE_COLOUR, linestyle="--", linewidth=0.8, zorder=1)


def _flat_texts(texts: _TextSpec, n_rows: int, n_cols: int) -> list[str | None]:
    """Per-panel texts given flat (one per panel) or nested (rows x cols)."""
    n = n_rows * n_cols
    if texts is None:
        return [None] * n
    texts = list(texts)
    if len(texts) == n_rows and all(isinstance(t, (list, tuple)) for t in texts):
        texts = [t for row in texts for t in row]
    if len(texts) != n:
        raise ValueError(f"{n} panels but {len(texts)} texts")
    return texts


def _windows(t_window, n: int) -> list:
    """``t_window`` per dataset: a tuple ``(tau0, tau1)`` (or None) for all, or a
    list of them, one per dataset (settled records start at their own settling
    times, so each row has its own section)."""
    if not isinstance(t_window, list):
        return [t_window] * n
    if len(t_window) != n:
        raise ValueError(f"{n} datasets but {len(t_window)} time windows")
    return t_window


def _dataset_figure(datasets, labels, draw_one, *, xlabel, ylabel, out, thesis_figure,
                    caption, ncols):
    """One panel per dataset via ``draw_one(ax, i)``; capsized runs are flagged."""
    datasets = list(datasets)
    if not datasets:
        raise ValueError("need at least one dataset")
    return style.panel_figure(
        len(datasets), draw_one,
        titles=_labels(datasets, labels), xlabel=xlabel, ylabel=ylabel, out=out,
        thesis_figure=thesis_figure, caption=caption, ncols=ncols,
        flags=["capsized" if _capsized(ds) else None for ds in datasets])


# --------------------------------------------------------------------------- #
# Drawers: one panel of one dataset
# --------------------------------------------------------------------------- #
def draw_time_history(ax, ds: xr.Dataset, t_window=None) -> None:
    """``q`` against ``tau``; barrier dashed; a capsized run's last sample crossed.
    A run that capsized before ``t_window`` shows the same length of record
    before its capsize instead."""
    tau, q = _series(ds, ["q"], t_window)
    if t_window is not None and tau.size == 0 and _capsized(ds):
        t_all, _ = _series(ds, ["q"])
        if t_all.size:
            span = (t_window[1] - t_window[0]) if None not in t_window else np.inf
            tau, q = _series(ds, ["q"], (t_all[-1] - span, None))
    ax.plot(tau, q, color=style.CYCLE[0], linewidth=0.8)
    _barrier_line(ax, ds, "h")
    if _capsized(ds) and tau.size:
        ax.plot(tau[-1], q[-1], marker="x", color=style.CYCLE[1], markersize=6,
                linestyle="none")
    if tau.size:
        ax.set_xlim(tau[0], tau[-1])
    # a settled record sits at tau of 10^4 and more: plain numbers, no offset or multiplier
    ax.ticklabel_format(axis="x", style="plain", useOffset=False)


def draw_fft(ax, ds: xr.Dataset, t_window=None) -> None:
    """Amplitude spectrum of ``q`` (Hann window, mean removed) over ``t_window``;
    ``0 <= omega <= 3``; the excitation frequency dotted."""
    tau, q = _series(ds, ["q"], t_window)
    if tau.size < 8:
        ax.text(0.5, 0.5, "record too short\n(capsized)", transform=ax.transAxes,
                ha="center", va="center", fontsize=8)
        ax.set_xlim(0.0, FFT_OMEGA_MAX)
        return
    omega, amp = amplitude_spectrum(q, _uniform_dt(tau))
    shown = omega <= FFT_OMEGA_MAX
    ax.plot(omega[shown], amp[shown], color=style.CYCLE[0], linewidth=0.8)
    if ds.attrs.get("nu") is not None:
        ax.axvline(float(ds.attrs["nu"]), color=style.REFERENCE_COLOUR, linestyle=":",
                   linewidth=0.7, zorder=1)
    ax.set_xlim(0.0, FFT_OMEGA_MAX)
    ax.set_ylim(bottom=0.0)


def draw_phase(ax, ds: xr.Dataset, t_window=None) -> None:
    """``q'`` against ``q`` over ``t_window`` with the barrier line."""
    _, q, dq = _series(ds, ["q", "dq"], t_window)
    # hundreds of settled periods: a thin line, so a chaotic set shows its folds
    ax.plot(q, dq, color=style.CYCLE[0], linewidth=0.5 if q.size < 20000 else 0.2)
    _barrier_line(ax, ds, "v")


def draw_poincare(ax, ds: xr.Dataset, t_window=None) -> None:
    """Scatter of the stroboscopic samples ``(q_strobe, dq_strobe)`` (all of them:
    ``t_window`` is unused, the samples are already post-transient).  A map of one
    point (a period-1 orbit) gets a fixed span of +-0.05 around it
    (:func:`roll.plots.style.fixed_span`), not an axis offset."""
    del t_window
    q = np.asarray(ds["q_strobe"].values, dtype=float)
    dq = np.asarray(ds["dq_strobe"].values, dtype=float)
    ok = np.isfinite(q) & np.isfinite(dq)
    ax.plot(q[ok], dq[ok], linestyle="none", marker="o", markersize=1.5,
            markeredgewidth=0, color=style.CYCLE[0])
    ax.margins(x=0.08, y=0.1)  # the extreme points of a few-point map clear the frame
    _barrier_line(ax, ds, "v")
    style.fixed_span(ax, "x", q[ok])
    style.fixed_span(ax, "y", dq[ok])


#: kind -> (drawer, x label, y label, column title of combined figures)
_DRAWERS = {
    "time_history": (draw_time_history, "tau", "q", "time history"),
    "fft": (draw_fft, "omega", "amplitude", "FFT"),
    "phase": (draw_phase, "q", "dq", "phase portrait"),
    "poincare": (draw_poincare, "q", "dq", "Poincaré map"),
}


# --------------------------------------------------------------------------- #
# Public figures
# --------------------------------------------------------------------------- #
def _kind_figure(kind, datasets, labels, out, thesis_figure, caption, t_window, ncols):
    draw, xl, yl, _ = _DRAWERS[kind]
    datasets = list(datasets)
    windows = _windows(t_window, len(datasets))
    return _dataset_figure(datasets, labels, lambda ax, i: draw(ax, datasets[i], windows[i]),
                           xlabel=LABELS[xl], ylabel=LABELS[yl], out=out,
                           thesis_figure=thesis_figure, caption=caption, ncols=ncols)


def time_history_panels(datasets, labels, out, thesis_figure: str, caption: str,
                        t_window=None, ncols: int = 2):
    """Roll angle ``q`` against ``tau``, one panel per dataset (e.g. Fig. 3.5).

    ``t_window=(tau0, tau1)`` selects the section shown (either end may be
    None); a list of them gives each dataset its own.  The barrier is a dashed line; a capsized run is flagged and its last
    finite sample marked with a cross.  ``labels=None`` titles panels
    "a = <amplitude>".  Returns the written path.
    """
    return _kind_figure("time_history", datasets, labels, out, thesis_figure, caption,
                        t_window, ncols)


def fft_panels(datasets, labels, out, thesis_figure: str, caption: str,
               t_window=None, ncols: int = 2):
    """FFT amplitude spectrum of ``q`` against ``omega/omega_n`` (e.g. Fig. 3.6).

    The spectrum (:func:`roll.analysis.spectra.amplitude_spectrum`, Hann window, mean
    removed) is taken over ``t_window`` - pass the steady-state part - and
    the finite samples before any capsize.  Linear axes, ``0 <= omega <= 3``;
    a dotted line marks the excitation frequency ``nu``.
    """
    return _kind_figure("fft", datasets, labels, out, thesis_figure, caption, t_window, ncols)


def phase_panels(datasets, labels, out, thesis_figure: str, caption: str,
                 t_window=None, ncols: int = 2):
    """Phase portraits ``q'`` against ``q`` with the barrier line (e.g. Fig. 3.7)."""
    return _kind_figure("phase", datasets, labels, out, thesis_figure, caption, t_window, ncols)


def poincare_panels(datasets, labels, out, thesis_figure: str, caption: str,
                    t_window=None, ncols: int = 2):
    """Poincare maps: scatter of ``(q_strobe, dq_strobe)`` (e.g. Fig. 3.8)."""
    return _kind_figure("poincare", datasets, labels, out, thesis_figure, caption, t_window,
                        ncols)


def combined_panels(datasets, labels, out, thesis_figure: str, caption: str,
                    t_window=None, spectrum_window=None, kinds=tuple(_DRAWERS)):
    """One row per dataset - time history, FFT, phase portrait, Poincare map
    (thesis Figs. 4.2-4.8, 4.17-4.20) - each row headed "(a) <label>".

    ``t_window`` is the section of the time history (a list: one per row); the
    spectrum, the phase portrait and the Poincare map use ``spectrum_window``
    (default: the whole record, i.e. the settled window of a settled record).
    A capsized run is flagged in its row header.  Returns the written path.
    """
    datasets = list(datasets)
    if not datasets:
        raise ValueError("need at least one dataset")
    labels = _labels(datasets, labels)
    windows = _windows(t_window, len(datasets))
    kinds = list(kinds)
    style.apply()
    width = style.FIG_WIDTH_IN + 1.0
    fig = Figure(figsize=(width, len(datasets) * (width / len(kinds)) * 0.95 + 0.3),
                 layout="constrained")
    rows = fig.subfigures(len(datasets), 1, squeeze=False)[:, 0]
    for r, (sub, ds) in enumerate(zip(rows, datasets)):
        tag = f"({chr(ord('a') + r)}) " if len(datasets) > 1 else ""
        head = tag + style.thesis_text(labels[r]) + ("  [capsized]" if _capsized(ds) else "")
        sub.suptitle(head, x=0.01, ha="left", fontsize=mpl.rcParams["axes.titlesize"])
        axes = sub.subplots(1, len(kinds), squeeze=False)[0]
        for c, (ax, kind) in enumerate(zip(axes, kinds)):
            draw, xl, yl, title = _DRAWERS[kind]
            draw(ax, ds, windows[r] if kind == "time_history" else spectrum_window)
            ax.set_xlabel(LABELS[xl])
            ax.set_ylabel(LABELS[yl])
            ax.set_title(title)
    return style.save(fig, out, thesis_figure, caption)


def _xy(ds: xr.Dataset, var: str, t_window) -> tuple[np.ndarray, np.ndarray]:
    """Abscissa and values of ``var``: ``tau`` for time series, else its dimension."""
    dim = ds[var].dims[0]
    if dim == "tau":
        return tuple(_series(ds, [var], t_window))
    y = np.asarray(ds[var].values, dtype=float)
    x = np.asarray(ds[dim].values, dtype=float) if dim in ds.coords else np.arange(y.size)
    return x, y


def _var_label(ds: xr.Dataset, var: str) -> str:
    if var in LABELS:
        return LABELS[var]
    attrs = ds[var].attrs
    return f"{attrs.get('long_name', var)} ({attrs.get('units', '1')})"


def overlay_panels(groups, group_labels, series_labels, out, thesis_figure: str, caption: str,
                   variables=("q", "dq"), texts: _TextSpec = None, t_window=None,
                   texts_in_title: bool = False):
    """Comparison figure: several models overlaid on the same axes.

    Parameters
    ----------
    groups
        One entry per row of panels (e.g. one excitation amplitude), each a list
        of datasets (one per series/model, in the order of ``series_labels``).
    group_labels
        Title of each row's panels.
    series_labels
        Legend entry of each series (shown once, below the panels).
    variables
        Variables plotted against ``tau``, one column each.
    texts
        Optional text box per panel (e.g. "max |Δq| = 1.2e-3"), either a flat
        list in reading order (row by row) or one list per group; None entries
        draw nothing.
    t_window
        Optional ``(tau0, tau1)`` section.
    texts_in_title
        Write each text as a second title line instead of a box on the data.

    Series differ in colour *and* line style so they stay distinct in
    greyscale; the first is drawn widest and each later one narrower on top
    (:func:`roll.plots.style.stacked_series_style`), so models that agree to
    plotting accuracy all stay visible.  Returns the written path.
    """
    groups = [list(g) for g in groups]
    variables = list(variables)
    if not groups or not variables:
        raise ValueError("need at least one group and one variable")
    if len(group_labels) != len(groups):
        raise ValueError(f"{len(groups)} groups but {len(group_labels)} group labels")
    if any(len(g) != len(series_labels) for g in groups):
        raise ValueError("every group needs one dataset per series label")
    ncols = len(variables)
    handles = []

    def draw(ax, i):
        group, var = groups[i // ncols], variables[i % ncols]
        for j, ds in enumerate(group):
            x, y = _xy(ds, var, t_window)
            (line,) = ax.plot(x, y, **style.stacked_series_style(j, len(group)))
            if i == 0:
                handles.append(line)
        if var in ("q", "q_strobe"):
            _barrier_line(ax, group[0], "h")

    first = groups[0][0]
    dims = {first[v].dims[0] for v in variables}
    xlabel = LABELS["tau"] if dims == {"tau"} else ", ".join(sorted(dims))
    titles = [str(group_labels[i // ncols]) for i in range(len(groups) * ncols)]
    flat = _flat_texts(texts, len(groups), ncols)
    if texts_in_title:
        titles = [t if x is None else f"{t}\n{x}" for t, x in zip(titles, flat)]
        flat = None
    return style.panel_figure(
        len(groups) * ncols, draw,
        titles=titles,
        xlabel=xlabel, ylabel=[_var_label(first, variables[i % ncols])
                               for i in range(len(groups) * ncols)],
        out=out, thesis_figure=thesis_figure, caption=caption, ncols=ncols,
        texts=flat, legend=(handles, [str(s) for s in series_labels]))


#: Figure kind of the config -> the function that draws it (the registry the
#: workflow looks kinds up in; keyword arguments from roll.pipeline.responses).
FIGURES = {
    "time_history": time_history_panels,
    "fft": fft_panels,
    "phase": phase_panels,
    "poincare": poincare_panels,
    "combined": combined_panels,
    "overlay": overlay_panels,
}
