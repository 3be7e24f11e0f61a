"""Figures of the dynamical-integrity stage (issue 18): attractors with their
basins, integrity profiles, continuation and convergence.

* :func:`profile_figure` - integrity profiles of one nu, all models: (a) GIM,
  S_f at the thesis horizon and IIM (one line style per opening radius) with the
  thesis's erosion thresholds and the Dover cliff of IIM, (b) LIM and IF, (c) the
  uncertainty exponent and the boundary basin entropy with their intervals and
  the log-2 criterion;
* :func:`shares_figure` - each attractor's basin share against the parameter,
  stacked, the capsize share on top;
* :func:`continuation_figure` - the bifurcation diagram coloured by attractor
  identity, with the births, deaths, merges and bifurcations of the continuation;
* :func:`basins_figure` - attractor-coloured basins at chosen parameter values
  (the companions of the thesis's black-and-white safe basins);
* :func:`run_length_figure`, :func:`resolution_figure` - the measures against the
  run length N and against the grid resolution n.

One global attractor id has one colour and one legend text in every figure
(:mod:`roll.plots.attractor_legend`); capsize is white.  Inputs are the datasets
of :func:`roll.mapping.profiles.integrity_sweep` and
:mod:`roll.mapping.integrity_study`; these functions only draw.  Every function
of :data:`FIGURES` takes ``(datasets, entry, out, thesis_figure, caption,
thresholds=None)``: ``entry`` is the figure's config entry, ``thresholds`` maps a
model id to the thesis's erosion amplitudes ``{"onset": a, "full": a}``.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import xarray as xr
from matplotlib.colors import to_rgb
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from roll.physics import grazing_orbit
from roll.plots import style
from roll.plots.attractor_legend import (BOUNDED_KINDS, CAPSIZE_FACE, OUTSIDE_FACE,
                                        attractor_colour, attractor_hatch, attractor_marker,
                                        attractor_text, carried_text,
                                        kind_names, model_name, parse_events, present_ids,
                                        wrap_text)
from roll.plots.basins import DZ_LABEL, Z_LABEL

__all__ = ["profile_figure", "shares_figure", "continuation_figure",
           "basins_figure", "run_length_figure", "resolution_figure", "FIGURES"]

#: Width (in) of a panel title beside a legend on the right of its axes.
LEGEND_AXES_IN = 0.62 * style.FIG_WIDTH_IN
#: Characters per line of a legend text on the right of a panel.
LEGEND_WRAP = 50
#: Characters per line of a legend text in a two-column legend below the panels.
BOTTOM_WRAP = 58
PARAM_LABEL = {"a": r"excitation amplitude $a$ (1)", "nu": r"frequency ratio $\nu$ (1)"}
PARAM_SYMBOL = {"a": "a", "nu": r"\nu"}
#: Line style of each quantity of the profile's panel (a) (IIM radii follow).
PROFILE_STYLE = {"gim": "-", "sf_horizon": (0, (1, 1.2))}
IIM_STYLES = ["--", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (3, 2))]
#: Events of the continuation: marker, filled.
EVENT_MARKERS = {"birth": ("^", True), "death": ("x", True), "merge": ("v", False),
                 "bifurcation": ("*", True)}


def _parameter(ds: xr.Dataset) -> tuple[str, np.ndarray]:
    name = str(ds.attrs.get("continued_parameter", "a"))
    return name, np.asarray(ds[name].values, float)


def _fixed_text(ds: xr.Dataset) -> str:
    """"$\\nu = 0.88$" (over a) or "$a = 0.08$" (over nu)."""
    name, _ = _parameter(ds)
    other = "a" if name == "nu" else "nu"
    if other not in ds.attrs:
        return ""
    return f"${PARAM_SYMBOL[other]} = {float(ds.attrs[other]):g}$"


def _right_legend(ax, handles, labels, title=None) -> None:
    """A legend to the right of ``ax`` (outside the data; constrained layout
    makes room for it)."""
    ax.legend(handles, [style.thesis_text(lab) for lab in labels], loc="center left",
              bbox_to_anchor=(1.02, 0.5), fontsize=7, handlelength=1.4, title=title,
              title_fontsize=7, borderaxespad=0.0, labelspacing=0.35)


def _title(ax, text, i, n, width_in=None) -> None:
    """Panel title with its "(a)" tag written first (``n > 1``), wrapped to
    ``width_in`` (default: the panel cell; narrower beside a right legend)."""
    if width_in is None:
        style.title_panel(ax, text, i, n)
        return
    text = style.thesis_text(text)
    style.fit_title(ax, f"({chr(ord('a') + i)}) {text}" if n > 1 else text, width_in=width_in)


def _figure_legend(fig, handles, labels) -> None:
    labels = [style.thesis_text(lab) for lab in labels]
    fig.legend(handles, labels, loc="outside lower center", ncols=style.legend_columns(labels))


# --------------------------------------------------------------------------- #
# Integrity profiles
# --------------------------------------------------------------------------- #
def _threshold(thresholds: Mapping | None, model: str, key: str) -> float:
    value = ((thresholds or {}).get(model) or {}).get(key)
    try:
        value = float(value)
    except (TypeError, ValueError):
        return float("nan")
    return value


def profile_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                   caption: str, thresholds: Mapping | None = None):
    """Integrity profiles of one nu, one colour per model (one dataset each): (a)
    GIM, S_f at the thesis horizon and IIM per opening radius, the thesis's erosion
    onset / full-erosion amplitudes as markers above the curves and the Dover
    cliff of each IIM curve; (b) LIM of the largest bounded attractor and IF; (c)
    the uncertainty exponent alpha and the boundary basin entropy S_bb with their
    95 % intervals, and the ln 2 line of the log-2 criterion."""
    datasets = list(datasets)
    name, _ = _parameter(datasets[0])
    fig, axes = style.panel_grid(3, ncols=1, panel_aspect=0.34)
    handles: dict = {}  # models, then the quantities, then the markers
    marks: dict = {}
    span = [np.inf, -np.inf]
    for j, ds in enumerate(datasets):
        _, x = _parameter(ds)
        span = [min(span[0], x.min()), max(span[1], x.max())]
        colour = style.CYCLE[j % len(style.CYCLE)]
        handles[model_name(ds, with_e=True)] = Patch(color=colour)
        ax = axes[0]
        ax.plot(x, ds["gim"].values, color=colour, lw=1.3, ls=PROFILE_STYLE["gim"])
        ax.plot(x, ds["sf_horizon"].values, color=colour, lw=1.0, ls=PROFILE_STYLE["sf_horizon"])
        radii = np.atleast_1d(ds["radius"].values)
        for r, radius in enumerate(radii):
            iim = ds["iim"].values[:, r]
            ax.plot(x, iim, color=colour, lw=1.0, ls=IIM_STYLES[r % len(IIM_STYLES)])
            # the Dover cliff comes with the dataset (integrity_sweep); without the
            # variable none is drawn (a figure does not compute)
            if "dover_cliff" in ds and np.isfinite(cliff := float(ds["dover_cliff"].values[r])):
                ax.plot([cliff], [np.interp(cliff, x, iim)], ls="none", marker="D", ms=4,
                        mfc="white", mec=colour, mew=1.0)
                marks.setdefault("Dover cliff of IIM", Line2D(
                    [], [], ls="none", marker="D", ms=4, mfc="white", mec="black"))
        model = str(ds.attrs.get("model", ""))
        for key, fill, text in (("onset", True, "erosion onset (thesis)"),
                                ("full", False, "full erosion (thesis)")):
            a = _threshold(thresholds, model, key)
            if x.min() <= a <= x.max():  # NaN or outside the computed range: not marked
                ax.plot([a], [1.06 + 0.035 * j], ls="none", marker="v", ms=5, mec=colour,
                        mfc=colour if fill else "white", mew=1.0)
                marks.setdefault(text, Line2D([], [], ls="none", marker="v", ms=5, mec="black",
                                                mfc="black" if fill else "white"))
        axes[1].plot(x, ds["lim"].values, color=colour, lw=1.3)
        axes[1].plot(x, ds["integrity_factor"].values, color=colour, lw=1.0, ls="--")
        ax = axes[2]
        ax.fill_between(x, ds["uncertainty_exponent_lower"].values,
                        ds["uncertainty_exponent_upper"].values, color=colour, alpha=0.18, lw=0)
        ax.plot(x, ds["uncertainty_exponent"].values, color=colour, lw=1.3, marker=".", ms=2.5)
        ax.fill_between(x, ds["boundary_basin_entropy_lower"].values,
                        ds["boundary_basin_entropy_upper"].values, color=colour, alpha=0.12,
                        lw=0, hatch="///", edgecolor=colour)
        ax.plot(x, ds["boundary_basin_entropy"].values, color=colour, lw=1.0, ls="--")
    ds0 = datasets[0]
    quantities = {"(a) GIM": PROFILE_STYLE["gim"],
                  f"(a) $S_f$ at the thesis horizon ($N = {int(ds0.attrs.get('periods', 0))}$)":
                      PROFILE_STYLE["sf_horizon"]}
    for r, radius in enumerate(np.atleast_1d(ds0["radius"].values)):
        quantities[f"(a) IIM, opening radius $r = {float(radius):g}$"] = \
            IIM_STYLES[r % len(IIM_STYLES)]
    quantities.update({"(b) LIM (largest bounded attractor)": "-", "(b) IF": "--"})
    for label, ls in quantities.items():
        handles[label] = Line2D([], [], color="black", ls=ls, lw=1.0)
    handles[r"(c) uncertainty exponent $\alpha$ (95 % interval)"] = Line2D(
        [], [], color="black", lw=1.3, marker=".", ms=2.5)
    handles[r"(c) $S_{bb}$ (95 % interval, hatched)"] = Line2D([], [], color="black", lw=1.0,
                                                               ls="--")
    axes[2].axhline(np.log(2.0), color=style.REFERENCE_COLOUR, lw=0.8, ls=":")
    handles[r"(c) $\ln 2$: $S_{bb}$ above it, fractal boundary"] = Line2D(
        [], [], color=style.REFERENCE_COLOUR, lw=0.8, ls=":")
    for key in ("erosion onset (thesis)", "full erosion (thesis)", "Dover cliff of IIM"):
        if key in marks:
            handles[key] = marks[key]
    fixed = _fixed_text(ds0)
    titles = [f"GIM, $S_f$ and IIM, {fixed}", "LIM and IF",
              "fractal safe-basin boundary: uncertainty exponent and basin entropy"]
    ylabels = ["GIM, $S_f$, IIM (1)", "LIM, IF (1)", r"$\alpha$, $S_{bb}$ (1)"]
    top = 1.06 + 0.035 * len(datasets)
    axes[0].set_ylim(-0.03, max(1.05, top))
    axes[1].set_ylim(bottom=-0.03)
    pad = 0.015 * (span[1] - span[0])  # markers at the ends of the range stay whole
    for i, ax in enumerate(axes):
        if span[1] > span[0]:
            ax.set_xlim(span[0] - pad, span[1] + pad)
        _title(ax, titles[i], i, 3)
        ax.set_xlabel(PARAM_LABEL[name])
        ax.set_ylabel(ylabels[i])
    _figure_legend(fig, list(handles.values()), list(handles.keys()))
    return style.save(fig, out, thesis_figure, caption)


# --------------------------------------------------------------------------- #
# Attractor shares and continuation
# --------------------------------------------------------------------------- #
def _panel_title(ds: xr.Dataset, what: str) -> str:
    fixed = _fixed_text(ds)
    return f"{what}, {model_name(ds, with_e=True)}" + (f", {fixed}" if fixed else "")


def _legend_panels(n: int, legends: Sequence[tuple[list, list]], base_aspect: float):
    """Page-width figure of ``n`` panels in one column, each tall enough for its
    legend on the right (``legends[i] = (handles, labels)``, labels may wrap)."""
    tallest = max((sum(0.152 + 0.117 * lab.count("\n") for lab in labels)
                   for _, labels in legends), default=0.0)
    aspect = max(base_aspect, (tallest + 0.75) / style.FIG_WIDTH_IN)
    return style.panel_grid(n, ncols=1, panel_aspect=aspect)


def _share_rows(ds: xr.Dataset) -> tuple[list[int], np.ndarray]:
    _, x = _parameter(ds)
    frac = ds["attractor_fraction"]
    ids = [g for g in present_ids(ds) if np.nanmax(frac.sel(attractor_id=g).values) > 0]
    rows = np.nan_to_num(np.stack([frac.sel(attractor_id=g).values for g in ids])) if ids \
        else np.zeros((0, x.size))
    return ids, rows


def shares_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                  caption: str, thresholds: Mapping | None = None, min_share: float = 0.01):
    """Each attractor's basin share against the parameter, stacked by global id
    (one panel per dataset), the capsize share 1 - GIM on top (white, hatched) and
    S_f at the thesis horizon as a line.  Attractors whose share stays below
    ``min_share`` are drawn in their colours but named together in the legend."""
    datasets = list(datasets)
    hatch = {"facecolor": CAPSIZE_FACE, "edgecolor": "0.55", "hatch": "////"}
    dotted = {"color": "black", "lw": 1.0, "ls": (0, (1, 1.2))}
    legends = []
    for ds in datasets:
        ids, rows = _share_rows(ds)
        big = [g for g, row in zip(ids, rows) if row.max() >= min_share]
        small = [g for g in ids if g not in big]
        handles = [Patch(facecolor=attractor_colour(g), hatch=attractor_hatch(g), edgecolor="white")
                   for g in big]
        labels = [attractor_text(ds, g, LEGEND_WRAP) for g in big]
        if small:  # drawn in their colours, named together
            handles.append(Patch(facecolor="none", edgecolor="none"))
            labels.append(wrap_text(f"{', '.join(map(str, small))}: below {100 * min_share:g} % "
                                "each", LEGEND_WRAP))
        legends.append((handles, labels))
    fig, axes = _legend_panels(len(datasets), legends, 0.36)
    _figure_legend(fig, [Patch(lw=0.5, **hatch), Line2D([], [], **dotted)],
                   ["capsize (1 \u2212 GIM)", "$S_f$ at the thesis horizon"])
    for i, (ax, ds) in enumerate(zip(axes, datasets)):
        name, x = _parameter(ds)
        ids, rows = _share_rows(ds)
        if ids:
            areas = ax.stackplot(x, rows, colors=[attractor_colour(g) for g in ids], lw=0.3,
                                 edgecolor="white")
            for area, g in zip(areas, ids):
                area.set_hatch(attractor_hatch(g))
        total = rows.sum(axis=0)
        ax.fill_between(x, total, total + 1.0 - np.asarray(ds["gim"].values, float), lw=0,
                        **hatch)
        ax.plot(x, ds["sf_horizon"].values, **dotted)
        ax.set_ylim(0, 1)
        if x.size > 1:
            ax.set_xlim(x.min(), x.max())
        _right_legend(ax, *legends[i])
        _title(ax, _panel_title(ds, "basin share of each attractor"), i, len(datasets),
               LEGEND_AXES_IN)
        ax.set_xlabel(PARAM_LABEL[name])
        ax.set_ylabel("basin share (1)")
    return style.save(fig, out, thesis_figure, caption)


def _events(ds: xr.Dataset, ids: Sequence[int]) -> list[dict]:
    """The events of ``ds`` after its first parameter value, of the ``ids`` drawn."""
    _, x = _parameter(ds)
    start = x.min() if x.size else np.inf
    return [ev for ev in parse_events(ds.attrs.get("events", ""))
            if ev["value"] > start and ev["attractor"] in ids]


def continuation_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out,
                        thesis_figure: str, caption: str, thresholds: Mapping | None = None):
    """Bifurcation diagram by attractor identity: the stroboscopic roll angles of
    each periodic or chaotic attractor against the parameter, one colour per global
    id (hollow where its basin share is 0: followed from the seeds only), one panel
    per dataset; births, deaths, merges and bifurcations (after the first value)
    marked at the panel top in the colour of the attractor."""
    datasets = list(datasets)
    legends, common = [], {}
    for ds in datasets:
        ids = present_ids(ds, BOUNDED_KINDS)
        legends.append(([Line2D([], [], ls="none", marker=attractor_marker(g), ms=4,
                                color=attractor_colour(g))
                         for g in ids], [attractor_text(ds, g, LEGEND_WRAP) for g in ids]))
        kinds = {ev["kind"] for ev in _events(ds, ids)}
        for kind in (k for k in EVENT_MARKERS if k in kinds):
            marker, fill = EVENT_MARKERS[kind]
            common[kind] = Line2D([], [], ls="none", marker=marker, ms=4, mec="black",
                                  mfc="black" if fill else "none")
        if any(float(ds["attractor_fraction"].sel(attractor_id=g).where(
                ds["attractor_kind"].sel(attractor_id=g) >= 0).min()) == 0 for g in ids):
            common["basin share 0 (followed from seeds)"] = Line2D(
                [], [], ls="none", marker="o", ms=4, mec="black", mfc="none")
    fig, axes = _legend_panels(len(datasets), legends, 0.4)
    order = [*EVENT_MARKERS, "basin share 0 (followed from seeds)"]
    if common:
        _figure_legend(fig, [common[k] for k in order if k in common],
                       [k for k in order if k in common])
    for i, (ax, ds) in enumerate(zip(axes, datasets)):
        name, x = _parameter(ds)
        bounded = [c for c, s in kind_names(ds).items() if s in BOUNDED_KINDS]
        ids = present_ids(ds, BOUNDED_KINDS)
        for g in ids:
            row = ds.sel(attractor_id=g)
            ok = np.isin(row["attractor_kind"].values, bounded)
            q = row["attractor_q"].values[ok]
            xs = np.repeat(x[ok][:, None], q.shape[1], axis=1)
            share = row["attractor_fraction"].values[ok]
            colour = attractor_colour(g)
            for filled in (True, False):
                sel = (share > 0) == filled
                if sel.any():
                    ax.scatter(xs[sel].ravel(), q[sel].ravel(), s=5, marker=attractor_marker(g), lw=0.6,
                               facecolors=colour if filled else "none", edgecolors=colour)
        ax.margins(y=0.18)
        stacked: dict = {}
        for ev in _events(ds, ids):
            marker, fill = EVENT_MARKERS[ev["kind"]]
            colour = attractor_colour(ev["attractor"])
            k = stacked[ev["value"]] = stacked.get(ev["value"], -1) + 1
            ax.plot([ev["value"]], [0.96 - 0.05 * k], transform=ax.get_xaxis_transform(),
                    ls="none", marker=marker, ms=4, mec=colour, mfc=colour if fill else "none")
        _right_legend(ax, *legends[i])
        _title(ax, _panel_title(ds, "attractors along the continuation"), i, len(datasets),
               LEGEND_AXES_IN)
        ax.set_xlabel(PARAM_LABEL[name])
        ax.set_ylabel(r"stroboscopic roll angle $q(kT)$ (1)")
    return style.save(fig, out, thesis_figure, caption)


# --------------------------------------------------------------------------- #
# Attractor-coloured basins
# --------------------------------------------------------------------------- #
def _rgb(labels: np.ndarray) -> np.ndarray:
    img = np.empty(labels.shape + (3,))
    for value in np.unique(labels):
        img[labels == value] = to_rgb(attractor_colour(int(value)))
    return img


def basins_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                  caption: str, thresholds: Mapping | None = None):
    """Attractor-coloured basins of one dataset at the parameter values
    ``entry["a"]`` (``entry["nu"]`` over nu; the nearest values on the dataset's
    axis; without either, four values spread over the axis): capsize white,
    outside the grazing orbit light grey, the grazing orbit drawn, each attractor's
    basin in its colour and its stroboscopic points marked (z = q - q_i); the
    value used and S_f at the thesis horizon in each panel title."""
    ds = datasets[0]
    name, x = _parameter(ds)
    wanted = entry.get(name) if isinstance(entry.get(name), (list, tuple)) else entry.get("a")
    if wanted is None:
        wanted = x[np.linspace(0, x.size - 1, min(4, x.size)).round().astype(int)]
    index = list(dict.fromkeys(int(np.argmin(np.abs(x - float(v)))) for v in wanted))
    z0, dz0 = ds["z0"].values, ds["dz0"].values
    hz, hv = 0.5 * (z0[1] - z0[0]), 0.5 * (dz0[1] - dz0[0])
    qi = float(ds.attrs["qi"])
    oz, odz = grazing_orbit(qi, float(ds.attrs["c3"]), float(ds.attrs["c5"]))
    bounded = [c for c, s in kind_names(ds).items() if s in BOUNDED_KINDS]
    fig, axes = style.panel_grid(len(index), ncols=2, panel_aspect=0.66)
    seen: dict = {}
    for i, (ax, k) in enumerate(zip(axes, index)):
        lab = ds["attractor"].values[k]
        ax.set_facecolor(OUTSIDE_FACE)  # beyond the grid: outside the grazing orbit too
        ax.imshow(_rgb(lab).transpose(1, 0, 2), origin="lower", interpolation="nearest",
                  aspect="auto", extent=(z0[0] - hz, z0[-1] + hz, dz0[0] - hv, dz0[-1] + hv))
        ax.plot(oz, odz, color=style.REFERENCE_COLOUR, lw=0.8)
        ax.plot(oz, -odz, color=style.REFERENCE_COLOUR, lw=0.8)
        seen.update((int(g), None) for g in np.unique(lab) if g >= 1)
        for j, g in enumerate(ds["attractor_id"].values):
            q, dq = ds["attractor_q"].values[k, j], ds["attractor_dq"].values[k, j]
            ok = np.isfinite(q) & np.isfinite(dq)
            if int(ds["attractor_kind"].values[k, j]) in bounded and ok.any():
                ax.plot(q[ok] - qi, dq[ok], ls="none", marker="o", ms=3.5,
                        mfc=attractor_colour(int(g)), mec="black", mew=0.6)
                seen[int(g)] = None
        sf = float(ds["sf_horizon"].values[k])
        _title(ax, f"${PARAM_SYMBOL[name]} = {x[k]:g}$, $S_f {style.fraction_text(sf)}$", i, len(index))
        ax.set_xlabel(Z_LABEL)
        ax.set_ylabel(DZ_LABEL)
    for axis in "xy":  # one view for every panel: the union of their extents
        lims = np.array([getattr(ax, f"get_{axis}lim")() for ax in axes])
        for ax in axes:
            getattr(ax, f"set_{axis}lim")(lims[:, 0].min(), lims[:, 1].max())
    fixed = _fixed_text(ds)
    fig.suptitle(model_name(ds, with_e=True) + (f", {fixed}" if fixed else ""), fontsize=9)
    handles = [Patch(color=attractor_colour(g)) for g in sorted(seen)]
    labels = [attractor_text(ds, g, BOTTOM_WRAP) for g in sorted(seen)]
    handles += [Patch(facecolor=CAPSIZE_FACE, edgecolor="0.4", lw=0.5),
                Patch(facecolor=OUTSIDE_FACE, edgecolor="0.4", lw=0.5),
                Line2D([], [], ls="none", marker="o", ms=3.5, mfc="white", mec="black", mew=0.6)]
    labels += ["capsized", "outside the grazing orbit", "attractor points (stroboscopic)"]
    fig.legend(handles, [style.thesis_text(t) for t in labels], loc="outside lower center",
               ncols=2 if len(labels) > 4 else 1, fontsize=7, labelspacing=0.35)
    return style.save(fig, out, thesis_figure, caption)


# --------------------------------------------------------------------------- #
# Convergence: run length and grid resolution
# --------------------------------------------------------------------------- #
def _heading(fig, ds: xr.Dataset) -> None:
    """The model, e and nu of a study dataset as the figure's heading."""
    nu = f", $\\nu = {float(ds.attrs['nu']):g}$" if "nu" in ds.attrs else ""
    fig.suptitle(model_name(ds, with_e=True) + nu, fontsize=9)


def _log_axis(ax, values, base=10) -> None:
    ax.set_xscale("log", base=base)
    ax.set_xticks(values, [str(int(v)) for v in values])
    ax.minorticks_off()
    ax.set_xlim(min(values) / 1.2, max(values) * 1.2)


def run_length_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                      caption: str, thresholds: Mapping | None = None):
    """Convergence in the run length N (:func:`roll.mapping.integrity_study.run_length_study`),
    one colour per a: (a) S_f at N, (b) the basin share of the largest bounded
    attractor, (c) the fraction of labels that change from N to the next longer N;
    the legend says which attractors carry S_f at each a, at the shortest and the
    longest N (the two largest basins)."""
    ds = datasets[0]
    a, N = ds["a"].values, ds["periods"].values
    labels = []
    for i, av in enumerate(a):
        ends = [0, N.size - 1] if N.size > 1 else [0]
        groups = [f"$N = {int(N[j])}$: {carried_text(ds['attractors'].values[i, j])}" for j in ends]
        groups[0] = f"$a = {float(av):g}$. {groups[0]}"
        labels.append("\n".join(wrap_text(g, 120) for g in groups))
    lines = sum(lab.count("\n") + 1 for lab in labels)
    cell = style.FIG_WIDTH_IN / 3
    fig, axes = style.panel_grid(3, ncols=3, panel_aspect=1.0 + (0.12 * lines + 0.06 * len(labels)
                                                                 + 0.1) / cell)
    handles = []
    for i, av in enumerate(a):
        st = style.series_style(i)
        kw = {"color": st["color"], "ls": st["linestyle"], "marker": "o", "ms": 3, "lw": 1.1}
        axes[0].plot(N, ds["sf_horizon"].values[i], **kw)
        axes[1].plot(N, ds["dominant_share"].values[i], **kw)
        axes[2].plot(N, ds["label_change"].values[i], **kw)
        handles.append(Line2D([], [], **kw))
    titles = ["$S_f$ at $N$ periods", "share of the largest bounded attractor",
              "labels changed at the next $N$"]
    ylabels = ["$S_f$ (1)", "basin share (1)", "fraction of the grid (1)"]
    for i, ax in enumerate(axes):
        _log_axis(ax, N)
        ax.set_ylim(-0.03, 1.03)
        _title(ax, titles[i], i, 3)
        ax.set_xlabel("run length $N$ (periods)")
        ax.set_ylabel(ylabels[i])
    fig.legend(handles, [style.thesis_text(lab) for lab in labels], loc="outside lower center",
               ncols=1, fontsize=7, labelspacing=0.4)
    _heading(fig, ds)
    return style.save(fig, out, thesis_figure, caption)


def resolution_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                      caption: str, thresholds: Mapping | None = None):
    """Dependence on the grid resolution n (:func:`roll.mapping.integrity_study.resolution_study`),
    one colour per a: (a) GIM, (b) IIM (one line style per opening radius), (c) LIM."""
    ds = datasets[0]
    a, n = ds["a"].values, ds["n"].values
    radii = np.atleast_1d(ds["radius"].values)
    fig, axes = style.panel_grid(3, ncols=3, panel_aspect=1.25)
    handles: dict = {}
    for i, av in enumerate(a):
        colour = style.CYCLE[i % len(style.CYCLE)]
        kw = {"color": colour, "marker": "o", "ms": 3, "lw": 1.1}
        axes[0].plot(n, ds["gim"].values[i], **kw)
        for r in range(radii.size):
            axes[1].plot(n, ds["iim"].values[i, :, r], ls=IIM_STYLES[r % len(IIM_STYLES)], **kw)
        axes[2].plot(n, ds["lim"].values[i], **kw)
        handles[f"$a = {float(av):g}$"] = Line2D([], [], **kw)
    for r, radius in enumerate(radii):
        handles[f"IIM, opening radius $r = {float(radius):g}$"] = Line2D(
            [], [], color="black", lw=1.1, ls=IIM_STYLES[r % len(IIM_STYLES)])
    titles = ["GIM", "IIM", "LIM"]
    for i, ax in enumerate(axes):
        _log_axis(ax, n, base=2)
        ax.set_ylim(bottom=-0.03, top=max(1.03, ax.get_ylim()[1]))
        _title(ax, titles[i], i, 3)
        ax.set_xlabel("grid points per axis $n$")
        ax.set_ylabel(f"{titles[i]} (1)")
    _figure_legend(fig, list(handles.values()), list(handles.keys()))
    _heading(fig, ds)
    return style.save(fig, out, thesis_figure, caption)


#: Figure kind of the config -> the function that draws it (the registry the
#: workflow looks kinds up in; every function takes (datasets, entry, out,
#: thesis_figure, caption, thresholds=None)).
FIGURES = {
    "profile": profile_figure,
    "shares": shares_figure,
    "continuation": continuation_figure,
    "basins": basins_figure,
    "run_length": run_length_figure,
    "resolution": resolution_figure,
}
