"""Figures of the equivalent viscous damping study (thesis section 4.5).

* :func:`overlay_figure` - Figs. 4.36-4.40: rk, Model 2 and eqdamp overlaid, (a)
  amplitude history, (b) velocity history, (c) phase plot, and a panel stating
  whether each model impacts in the steady state.
* :func:`history_figure` - Figs. 4.41-4.46: Model 2 against eqdamp, roll angle
  (``var="q"``) or total energy E(q, q') of eq. 4.32 (``var="energy"``), one panel
  per time window, with the energy errors written on each panel.
* :func:`surface_figure` - Figs. 4.47-4.50: the error over (e, nu) as colour maps
  with a colour bar (the thesis draws 3-D surfaces, whose values cannot be read).
* :func:`impact_arc_figure` - Fig. 4.35: the undamped roll impacting the barrier
  (eq. 4.19), (a) phi / phi_A with the motion without the barrier and the period of
  eq. 4.21, (b) the rate, reversed at every impact.
* :func:`contour_figure` - Figs. 4.51-4.54: contour maps, black (0 %) to white
  (100 %) as in the thesis; capsized cells hatched in blue, not white.

Inputs are datasets of :func:`roll.eqdamp.study.compare_run` and
:func:`roll.eqdamp.study.error_surface` (Fig. 4.35: of
:func:`roll.eqdamp.theory.impact_response`); these functions only draw.  :data:`FIGURES`
maps each figure kind of the config to its function.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib as mpl
import numpy as np
import xarray as xr
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from roll.plots import style

__all__ = ["overlay_figure", "history_figure", "surface_figure", "contour_figure",
           "impact_arc_figure", "percent_text",
           "impact_statement", "SERIES_STYLE", "series_label", "FIGURES"]

#: Legend text of each series of a comparison dataset.
LABELS = {
    "rk": "R.K. (direct)",
    "model2": "Model 2",
    "eqdamp_pi": r"eq. damping $(1-e^2)\nu/\pi$",
    "eqdamp_2pi": r"eq. damping $(1-e^2)\nu/(2\pi)$",
}
SHORT = {"rk": "R.K.", "model2": "Model 2", "eqdamp_pi": r"eq. d. $\pi$",
         "eqdamp_2pi": r"eq. d. $2\pi$"}
#: Line style of each series: distinct in colour, dash and width (greyscale-safe).
SERIES_STYLE = {
    "rk": {"color": style.CYCLE[2], "linestyle": "none", "marker": ".", "markersize": 2.0,
           "markevery": 4},
    "model2": {"color": style.OKABE_ITO[0], "linestyle": "-", "linewidth": 1.1},
    "eqdamp_pi": {"color": style.CYCLE[1], "linestyle": "--", "linewidth": 1.0},
    "eqdamp_2pi": {"color": style.CYCLE[0], "linestyle": ":", "linewidth": 1.2},
}
READING_TEXT = {"pi": r"$(1-e^2)\nu/\pi$", "2pi": r"$(1-e^2)\nu/(2\pi)$"}
DEFINITION_TEXT = {"rms": "relative RMS error", "printed": "eq. 4.34 as printed"}
WINDOW_TEXT = {"whole": "whole record", "steady": "steady state"}


def series_label(name: str) -> str:
    """Legend text of series ``name`` of a comparison dataset."""
    return LABELS.get(name, name)


def _series(ds: xr.Dataset, wanted: Sequence[str] | None) -> list[str]:
    have = [str(s) for s in ds["series"].values]
    if wanted is None:
        return have
    missing = [s for s in wanted if s not in have]
    if missing:
        raise ValueError(f"dataset has no series {missing}; it has {have}")
    return list(wanted)


def _window(ds: xr.Dataset, window) -> np.ndarray:
    """Boolean mask of ``tau`` within ``window`` = (start, end) in forcing periods."""
    T = 2.0 * np.pi / float(ds.attrs["nu"])
    tau = np.asarray(ds["tau"].values)
    t0, t1 = window
    return (tau >= float(t0) * T - 1e-9) & (tau <= float(t1) * T + 1e-9)


def _plot_series(ax, ds, names, x_var, y_var, mask):
    handles = []
    for s in names:
        row = ds.sel(series=s)
        x = np.asarray(row[x_var].values if x_var != "tau" else ds["tau"].values)[mask]
        y = np.asarray(row[y_var].values)[mask]
        kw = dict(SERIES_STYLE.get(s, {}))
        if kw.get("marker") and x_var != "tau":
            kw["markevery"] = 2
        (h,) = ax.plot(x, y, label=series_label(s), **kw)
        handles.append(h)
    return handles


def _barrier(ax, qi, orientation):
    line = ax.axhline if orientation == "h" else ax.axvline
    line(qi, color=style.REFERENCE_COLOUR, linestyle="--", linewidth=0.7, zorder=0)


def _params_text(ds: xr.Dataset) -> str:
    a = ds.attrs
    return (rf"$q_i = {a['qi']:g}$, $\nu = {a['nu']:g}$, $a = {a['a']:g}$, $e = {a['e']:g}$, "
            rf"$(z_0, z_0') = ({a['z0']:g}, {a['dz0']:g})$")


def impact_statement(ds: xr.Dataset, name: str) -> str:
    """"impacts (1.00 per period)" or "no impact (gap 0.062)" for one series."""
    row = ds.sel(series=name)
    if int(row["capsized"]):
        return "capsized"
    rate = float(row["impacts_per_period_steady"])
    if int(row["impacts_in_steady_state"]):
        return f"impacts ({rate:.2f} per period)"
    gap = float(row["q_min_steady"]) - float(ds.attrs["qi"])
    return rf"no impact (min $q - q_i$ = {gap:.3f})"


def overlay_figure(ds: xr.Dataset, out, thesis_figure: str, caption: str,
                   history_window: Sequence[float], phase_window: Sequence[float],
                   series: Sequence[str] | None = None):
    """Figs. 4.36-4.40: (a) q(tau), (b) q'(tau) over ``history_window``, (c) the
    phase plot over ``phase_window`` (forcing periods), (d) the legend and whether
    each series impacts after the transient (``impacts_in_steady_state``)."""
    names = _series(ds, series)
    fig, axes = style.panel_grid(4, ncols=2, panel_aspect=0.66)
    qi = float(ds.attrs["qi"])
    hmask, pmask = _window(ds, history_window), _window(ds, phase_window)
    handles = _plot_series(axes[0], ds, names, "tau", "q", hmask)
    _barrier(axes[0], qi, "h")
    _plot_series(axes[1], ds, names, "tau", "dq", hmask)
    _plot_series(axes[2], ds, names, "q", "dq", pmask)
    _barrier(axes[2], qi, "v")
    titles = ["Amplitude history record", "Velocity history record",
              rf"Phase plot, $\tau/T$ = {phase_window[0]:g}-{phase_window[1]:g}"]
    labels = [(r"$\tau$ (1)", r"$q$ (1)"), (r"$\tau$ (1)", r"$q'$ (1)"), (r"$q$ (1)", r"$q'$ (1)")]
    for i, ax in enumerate(axes[:3]):
        ax.set_title(titles[i])
        ax.set_xlabel(labels[i][0])
        ax.set_ylabel(labels[i][1])
        style.panel_label(ax, i)
    tau = np.asarray(ds["tau"].values)[hmask]
    if tau.size:
        for ax in axes[:2]:
            ax.set_xlim(tau[0], tau[-1])
    info = axes[3]
    info.axis("off")
    info.legend(handles, [series_label(s) for s in names], loc="upper left",
                bbox_to_anchor=(0.0, 1.02), frameon=False)
    lines = [f"Steady state, $\\tau/T$ > {int(ds.attrs['transient'])} "
             f"(of {int(ds.attrs['periods'])}):"]
    lines += [f"{SHORT.get(s, s)}: {impact_statement(ds, s)}" for s in names]
    info.text(0.0, 0.38, "\n".join(lines), transform=info.transAxes, ha="left", va="top",
              fontsize=7.5, linespacing=1.4)
    fig.suptitle(_params_text(ds), fontsize=8)
    return style.save(fig, out, thesis_figure, caption)


def percent_text(fraction: float) -> str:
    """A relative error as a percentage, two significant digits, always in math text
    (one typeface for every value of a footer): 0.0123 -> "$1.2$ %", 0.68 ->
    "$68$ %", 94.4 -> "$9.4 \\times 10^{3}$ %", NaN -> "n/a"."""
    x = 100.0 * float(fraction)
    if not np.isfinite(x):
        return "n/a"
    if x == 0.0 or 0.01 <= abs(x) < 1000.0:
        return f"${x:.2g}$ %"
    exp = int(np.floor(np.log10(abs(x))))
    mant = x / 10.0 ** exp
    if round(abs(mant), 1) >= 10.0:
        mant, exp = mant / 10.0, exp + 1
    return rf"${mant:.1f} \times 10^{{{exp}}}$ %"


def _error_text(ds: xr.Dataset, names: Sequence[str]) -> str:
    rows = []
    for s in names:
        if s == "model2":
            continue
        row = ds.sel(series=s)
        rows.append(
            f"{SHORT.get(s, s)}: relative RMS {percent_text(row['error_rms_whole'])} "
            f"(steady state {percent_text(row['error_rms_steady'])}); "
            f"eq. (4.34) as printed {percent_text(row['error_printed_whole'])} "
            f"(steady state {percent_text(row['error_printed_steady'])})")
    return "\n".join(rows)


def history_figure(ds: xr.Dataset, var: str, out, thesis_figure: str, caption: str,
                   windows: Sequence[Sequence[float]], window_names: Sequence[str] | None = None,
                   series: Sequence[str] = ("model2", "eqdamp_pi", "eqdamp_2pi")):
    """Figs. 4.41-4.46: ``var`` ("q" or "energy") of Model 2 against eqdamp, one
    panel per window (forcing periods), the energy errors of the whole record and
    of the steady state written below the panels."""
    if var not in ("q", "energy"):
        raise ValueError(f"var must be 'q' or 'energy', got {var!r}")
    names = _series(ds, series)
    windows = [tuple(w) for w in windows]
    if not windows:
        raise ValueError("need at least one window")
    window_names = list(window_names) if window_names is not None else [None] * len(windows)
    fig, axes = style.panel_grid(len(windows), ncols=1, panel_aspect=0.3)
    ylabel = r"$q$ (1)" if var == "q" else r"$E(q, q')$ (1)"
    handles = []
    for i, (ax, w) in enumerate(zip(axes, windows)):
        mask = _window(ds, w)
        handles = _plot_series(ax, ds, names, "tau", var, mask)
        if var == "q":
            _barrier(ax, float(ds.attrs["qi"]), "h")
        tau = np.asarray(ds["tau"].values)[mask]
        if tau.size:
            ax.set_xlim(tau[0], tau[-1])
        name = f" ({window_names[i]})" if window_names[i] else ""
        ax.set_title(rf"$\tau/T$ = {w[0]:g}-{w[1]:g}{name}")
        ax.set_xlabel(r"$\tau$ (1)")
        ax.set_ylabel(ylabel)
        if len(windows) > 1:
            style.panel_label(ax, i)
    text = (_params_text(ds) + f"; errors against Model 2 (n = {int(ds.attrs['n_per_period'])} "
            f"per period, steady state $\\tau/T$ > {int(ds.attrs['transient'])}):\n"
            + _error_text(ds, names))
    fig.legend(handles, [series_label(s) for s in names], loc="outside upper center",
               ncols=len(names))
    fig.text(0.01, 0.0, text, ha="left", va="bottom", fontsize=6.5)
    fig.get_layout_engine().set(rect=(0, 0.09 + 0.012 * len(names), 1, 0.91 - 0.012 * len(names)))
    return style.save(fig, out, thesis_figure, caption)


def _surface_values(ds: xr.Dataset, qi: float, reading: str, error: str, window: str):
    sel = ds.sel(qi=qi)
    z = 100.0 * np.asarray(sel[f"error_{error}_{window}_{reading}"].values, dtype=float)
    return np.asarray(ds["nu"].values), np.asarray(ds["e"].values), z  # z: (nu, e)


def _grid_layout(surfaces: Mapping[str, xr.Dataset], readings: Sequence[str]):
    if not surfaces:
        raise ValueError("need at least one surface dataset")
    if not readings:
        raise ValueError("need at least one reading")
    return list(surfaces), list(readings)


def _panel_title(ds, reading, error, window):
    e = np.asarray(ds["e"].values)
    return (rf"$e$ = {e.min():g}-{e.max():g}, {READING_TEXT[reading]}" + "\n"
            + f"{DEFINITION_TEXT[error]}, {WINDOW_TEXT[window]}")


#: Fill of the capsized cells of the error maps: no error is defined there, so
#: they must not look like any error value (white would read as 100 %).
CAPSIZED_STYLE = {"facecolor": style.OKABE_ITO[2], "edgecolor": "0.2", "hatch": "////"}


def _capsized_cells(ax, e, nu, z):
    """Hatch the grid cells of ``z`` (nu, e) that are NaN (capsized runs)."""
    bad = ~np.isfinite(z)
    if bad.any():
        ax.pcolor(e, nu, np.ma.masked_where(~bad, np.ones_like(z)), shading="nearest",
                  cmap=mpl.colors.ListedColormap([CAPSIZED_STYLE["facecolor"]]),
                  edgecolor=CAPSIZED_STYLE["edgecolor"], hatch=CAPSIZED_STYLE["hatch"],
                  linewidth=0.0)


def _capsized_between(ax, e, nu, z):
    """Hatch every grid cell between four nodes of ``z`` (nu, e) with a NaN corner:
    exactly the area filled contours leave empty about a capsized run, so no empty
    (white, i.e. "100 %") area is left beside it; the axes end at the grid."""
    bad = ~np.isfinite(z)
    cell = bad[:-1, :-1] | bad[1:, :-1] | bad[:-1, 1:] | bad[1:, 1:]
    if cell.any():
        ax.pcolor(e, nu, np.ma.masked_where(~cell, np.ones(cell.shape)), shading="flat",
                  cmap=mpl.colors.ListedColormap([CAPSIZED_STYLE["facecolor"]]),
                  edgecolor=CAPSIZED_STYLE["edgecolor"], hatch=CAPSIZED_STYLE["hatch"],
                  linewidth=0.0)
    ax.set_xlim(e[0], e[-1])
    ax.set_ylim(nu[0], nu[-1])


def _capsized_patch():
    return Patch(**CAPSIZED_STYLE, label="capsized (no error defined)")


def _amplitude(ds, qi):
    return float(ds["a"].sel(qi=qi))


def surface_figure(surfaces: Mapping[str, xr.Dataset], qi: float, out, thesis_figure: str,
                   caption: str, error: str = "rms", window: str = "whole",
                   readings: Sequence[str] = ("pi", "2pi"), zmax: float = 100.0):
    """Figs. 4.47-4.50: the error over (e, nu) at barrier ``qi`` as a colour map,
    one panel per (reading, e range), with one colour bar; values above ``zmax``
    percent take the top colour (the bar's arrow), capsized grid points (NaN) are
    hatched blue (no error defined)."""
    ranges, readings = _grid_layout(surfaces, readings)
    fig, axes = style.panel_grid(len(ranges) * len(readings), ncols=len(ranges),
                                 panel_aspect=0.8)
    cmap = mpl.colormaps["viridis"]
    mesh, capsized = None, False
    i = 0
    for r in readings:
        for name in ranges:
            ax, ds = axes[i], surfaces[name]
            nu, e, z = _surface_values(ds, qi, r, error, window)
            mesh = ax.pcolormesh(e, nu, np.ma.masked_invalid(z), cmap=cmap, vmin=0.0,
                                 vmax=zmax, shading="nearest")
            _capsized_cells(ax, e, nu, z)
            _label_panel(ax, _panel_title(ds, r, error, window), i, len(axes))
            capsized |= bool(np.any(~np.isfinite(z)))
            i += 1
    cb = fig.colorbar(mesh, ax=axes, shrink=0.8, label="error (%)", extend="max")
    cb.ax.tick_params(labelsize=7)
    if capsized:
        fig.legend(handles=[_capsized_patch()], loc="outside lower center")
    first = surfaces[ranges[0]]
    fig.suptitle(rf"$q_i = {qi:g}$, $a = {_amplitude(first, qi):g}$, "
                 rf"$(z_0, z_0') = ({first.attrs['z0']:g}, {first.attrs['dz0']:g})$, "
                 f"{int(first.attrs['periods'])} periods", fontsize=8)
    return style.save(fig, out, thesis_figure, caption)


def _label_panel(ax, title: str, i: int, n: int) -> None:
    """Axis labels, tick density and title of one (e, nu) error panel."""
    ax.set_xlabel(r"$e$ (1)")
    ax.set_ylabel(r"$\nu$ (1)")
    ax.xaxis.set_major_locator(mpl.ticker.MaxNLocator(4))
    style.title_panel(ax, title, i, n, fontsize=7.5)


def contour_figure(surfaces: Mapping[str, xr.Dataset], qi: float, out, thesis_figure: str,
                   caption: str, error: str = "rms", window: str = "whole",
                   readings: Sequence[str] = ("pi", "2pi"), levels: int = 11,
                   floor_threshold: float = 0.01):
    """Figs. 4.51-4.54: filled contours of the error over (e, nu), black = 0 %,
    white = 100 % (and above); capsized grid points are hatched, and grid points
    where R.K. and Model 2 (the same physics) already differ by more than
    ``floor_threshold`` (the dataset's ``floor_*``: chaotic motion) are marked."""
    ranges, readings = _grid_layout(surfaces, readings)
    fig, axes = style.panel_grid(len(ranges) * len(readings), ncols=len(ranges),
                                 panel_aspect=0.8)
    bounds = np.linspace(0.0, 100.0, levels)
    cmap = mpl.colormaps["gray"]
    norm = mpl.colors.BoundaryNorm(bounds, cmap.N, extend="max")
    cs, capsized = None, False
    i = 0
    for r in readings:
        for name in ranges:
            ax, ds = axes[i], surfaces[name]
            nu, e, z = _surface_values(ds, qi, r, error, window)
            cs = ax.contourf(e, nu, np.ma.masked_invalid(z), levels=bounds, cmap=cmap,
                             norm=norm, extend="max")
            _capsized_between(ax, e, nu, z)
            ax.contour(e, nu, np.ma.masked_invalid(z), levels=bounds[1:-1], colors="0.5",
                       linewidths=0.3)
            floor_var = f"floor_{error}_{window}"
            if floor_var in ds:
                fl = np.asarray(ds[floor_var].sel(qi=qi).values, dtype=float)
                jj, kk = np.nonzero(fl > floor_threshold)
                ax.plot(e[kk], nu[jj], linestyle="none", marker="x", markersize=3.5,
                        markeredgewidth=0.8, color=style.CYCLE[1], zorder=5)
            _label_panel(ax, _panel_title(ds, r, error, window), i, len(axes))
            capsized |= bool(np.any(~np.isfinite(z)))
            i += 1
    cb = fig.colorbar(cs, ax=axes, shrink=0.8, label="error (%)", ticks=bounds[::2])
    cb.ax.tick_params(labelsize=7)
    first = surfaces[ranges[0]]
    handles = [_capsized_patch()] * capsized + [
               Line2D([], [], linestyle="none", marker="x", markersize=4,
                                color=style.CYCLE[1],
                                label=f"R.K. vs Model 2 > {100 * floor_threshold:g} % (chaotic)")]
    fig.legend(handles=handles, loc="outside lower center", ncols=2)
    fig.suptitle(rf"$q_i = {qi:g}$, $a = {_amplitude(first, qi):g}$, "
                 rf"$(z_0, z_0') = ({first.attrs['z0']:g}, {first.attrs['dz0']:g})$, "
                 f"{int(first.attrs['periods'])} periods", fontsize=8)
    return style.save(fig, out, thesis_figure, caption)


def impact_arc_figure(ds: xr.Dataset, out, thesis_figure: str, caption: str):
    """Fig. 4.35: (a) phi / phi_A against omega_n t, arc after arc, with the barrier
    phi_i = eps phi_A, the motion it cuts off (dotted) and the arc duration T
    of eq. 4.21; (b) phi' / (omega_n phi_A), reversed at each impact (dots)."""
    eps, tau = float(ds.attrs["eps"]), np.asarray(ds["tau"].values)
    hits = np.asarray(ds["tau_impact"].values)
    fig, (ax, bx) = style.panel_grid(2, ncols=1, panel_aspect=0.3)
    ax.plot(tau, ds["phi_free"].values, color=style.REFERENCE_COLOUR, linestyle=":",
            linewidth=0.9, label="cut off by the barrier")
    ax.plot(tau, ds["phi"].values, color=style.OKABE_ITO[0], linewidth=1.3,
            label=r"with barrier, eq. 4.19")
    ax.plot(hits, np.full(hits.shape, eps), "o", color=style.CYCLE[1], markersize=4,
            label="impact", zorder=5)
    ax.axhspan(-1.25, eps, color="0.85", zorder=0, linewidth=0)
    ax.axhline(eps, color="0.3", linewidth=1.0, zorder=1)
    ax.axhline(1.0, color=style.REFERENCE_COLOUR, linestyle="--", linewidth=0.6, zorder=0)
    ax.text(0.02 * tau[-1], eps - 0.12, r"barrier $\phi_i = %g\,\phi_A$" % eps,
            ha="left", va="top", fontsize=7)
    ax.text(hits[0] / 2, 1.04, r"$\phi_A$", ha="center", va="bottom", fontsize=8)
    if hits.size > 1:  # the duration of the second arc, eq. 4.21
        y = eps + 0.12
        ax.annotate("", xy=(hits[1], y), xytext=(hits[0], y),
                    arrowprops={"arrowstyle": "<->", "linewidth": 0.7, "color": "0.2"})
        ax.text(hits[0] + 0.5 * (hits[1] - hits[0]), y + 0.04,
                r"$T$ (eq. 4.21)", ha="center",
                va="bottom", fontsize=7)
    ax.set_ylim(-1.25, 1.3)
    ax.set_ylabel(r"$\phi/\phi_A$ (1)")
    e = float(ds.attrs["e"])
    bx.plot(tau, ds["dphi"].values, color=style.OKABE_ITO[0], linewidth=1.3)
    for t, v in zip(hits, np.asarray(ds["speed_impact"].values)):
        bx.plot([t, t], [-v, e * v], color=style.CYCLE[1], linewidth=0.8, linestyle="--")
        bx.plot([t], [-v], "o", color=style.CYCLE[1], markersize=4, zorder=5)
    bx.axhline(0.0, color=style.REFERENCE_COLOUR, linewidth=0.5, zorder=0)
    bx.set_ylim(-1.25, 1.25)
    bx.set_ylabel(r"$\dot\phi/(\omega_n\phi_A)$ (1)")
    for i, axis in enumerate((ax, bx)):
        axis.set_xlim(0.0, tau[-1] + 0.25)
        axis.set_xlabel(r"$\omega_n t$ (1)")
        style.panel_label(axis, i)
    fig.legend(*ax.get_legend_handles_labels(), loc="outside upper center", ncols=3)
    bx.set_title(rf"$e = {e:g}$, impact: $\dot\phi_+ = -e\,\dot\phi_-$; first arc: "
                 rf"$\omega_n T$ = {float(ds.attrs['arc_time_formula']):.4f} (eq. 4.21), "
                 rf"{float(ds.attrs['arc_time_numerical']):.4f} (integrated)", fontsize=7.5)
    return style.save(fig, out, thesis_figure, caption)


#: The function drawing each figure kind of ``eqdamp.figures`` (the registry that
#: :func:`roll.pipeline.eqdamp.figure_call` prepares the arguments for).
FIGURES = {
    "overlay": overlay_figure,
    "history": history_figure,
    "energy": history_figure,
    "surface": surface_figure,
    "contour": contour_figure,
    "impact_arc": impact_arc_figure,
}
