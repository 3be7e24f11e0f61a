"""Basin-type figures: the grid of initial conditions (Fig. 3.4), safe basins
(Figs. 3.9, 3.15, 3.21, 3.24, 4.10, 4.11, 4.13, 4.15, 4.21, 4.22, 4.25, 4.28),
stability fraction curves (Figs. 3.23, 4.24, 4.27, 4.30), stability boundaries
with the integrity chart (Fig. 4.31) and the convergence study.

Basin panels follow the thesis: black = bounded (safe) motion, white = rollover;
the grazing orbit is drawn as the boundary of the domain.  :data:`FIGURES` maps
each figure kind of the config to its function.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from roll.physics import grazing_orbit
from roll.plots import style

Z_LABEL = r"$z_0 = q_0 - q_i$ (1)"
DZ_LABEL = r"$z_0'$ (1)"
A_LABEL = r"excitation amplitude $a$ (1)"
NU_LABEL = r"frequency ratio $\nu$ (1)"
SF_LABEL = r"stability fraction $S_f$ (1)"
# outside the orbit, safe, capsized
BASIN_CMAP = ListedColormap(["#ffffff", "#000000", "#ffffff"])


class _LegendFrom:
    """A figure legend read from ``handles`` (label -> artist) only when the shared
    panel loop unpacks it, i.e. after every panel has been drawn."""

    def __init__(self, handles: dict):
        self.handles = handles

    def __iter__(self):
        return iter((list(self.handles.values()), list(self.handles.keys())))


def _orbit(ax, qi, c3, c5):
    z, dz = grazing_orbit(qi, c3, c5)
    ax.plot(z, dz, color=style.REFERENCE_COLOUR, lw=0.8)
    ax.plot(z, -dz, color=style.REFERENCE_COLOUR, lw=0.8)


def grid_figure(z0, dz0, inside, qi, c3, c5, out, thesis_figure, caption):
    """Fig. 3.4: the grazing orbit and the initial conditions inside it."""
    Z, D = np.meshgrid(z0, dz0, indexing="ij")

    def draw(ax, i):
        _orbit(ax, qi, c3, c5)
        ax.plot(Z[inside], D[inside], ".", ms=1.2, color="black")
        ax.set_aspect("auto")

    n = int(inside.sum())
    return style.panel_figure(1, draw, titles=[f"{len(z0)} x {len(dz0)} grid, {n} points inside"],
                         xlabel=Z_LABEL, ylabel=DZ_LABEL, out=out,
                         thesis_figure=thesis_figure, caption=caption, ncols=1)


def basin_panels(panels: Sequence[dict], out, thesis_figure, caption, ncols=2):
    """One safe-basin panel per entry ``{"basin": 2-D array (z0, dz0) of flag
    values 0/1/2, "z0", "dz0", "title", "qi", "c3", "c5", "sf"}``; S_f is written
    in the panel title (a box would hide part of the basin)."""
    panels = list(panels)

    def draw(ax, i):
        p = panels[i]
        z0, dz0 = p["z0"], p["dz0"]
        dz = 0.5 * (z0[1] - z0[0])
        dv = 0.5 * (dz0[1] - dz0[0])
        ax.imshow(np.asarray(p["basin"]).T, origin="lower", cmap=BASIN_CMAP, vmin=0, vmax=2,
                  interpolation="nearest", aspect="auto",
                  extent=(z0[0] - dz, z0[-1] + dz, dz0[0] - dv, dz0[-1] + dv))
        _orbit(ax, p["qi"], p["c3"], p["c5"])

    titles = [f"{style.thesis_text(p['title'])}, $S_f {style.fraction_text(p['sf'])}$" for p in panels]
    return style.panel_figure(len(panels), draw, titles=titles,
                         xlabel=Z_LABEL, ylabel=DZ_LABEL, out=out, thesis_figure=thesis_figure,
                         caption=caption, ncols=ncols)


def sf_panels(panels: Sequence[dict], out, thesis_figure, caption, ncols=1):
    """Stability fraction against a.  Each panel ``{"title", "curves": [{"a", "sf",
    "lo", "hi", "label"}]}``, the 95 % Wilson interval [lo, hi] of the grid's
    sampling error (which does not vanish at S_f = 0 or 1) drawn as a band.  A curve
    with a long-run twin (``"periods"`` and ``"long": {"a", "sf", "lo", "hi",
    "periods"}``) is drawn solid after its ``periods`` and dashed, same colour, after
    the twin's; the legend then names both run lengths.  Without twins each curve
    gets the next colour and line style.  Every curve carries its own marker every
    few points, offset per curve, so curves that coincide (Model 2 and R.K.) stay
    distinguishable."""
    panels = list(panels)
    handles: dict = {}
    lengths: dict = {}
    twins = any("long" in c for p in panels for c in p["curves"])

    def band(ax, c, color, ls, lw=1.2, alpha=1.0, label=None, marks=None):
        ax.fill_between(c["a"], c["lo"], c["hi"], color=color, alpha=0.2 * alpha, lw=0)
        (h,) = ax.plot(c["a"], c["sf"], color=color, linestyle=ls, lw=lw, alpha=alpha,
                       label=label, **(marks or {}))
        return h

    def draw(ax, i):
        for j, c in enumerate(panels[i]["curves"]):
            st = style.series_style(j)
            ls = "-" if twins else st["linestyle"]
            marks = style.marked_series_style(j, len(c["a"]))
            handles.setdefault(c["label"], band(ax, c, st["color"], ls, label=c["label"],
                                                marks=marks))
            if twins:
                lengths.setdefault(("-", c["periods"]), None)
            if "long" in c:
                band(ax, c["long"], st["color"], "--", lw=1.0, alpha=0.75)
                lengths.setdefault(("--", c["long"]["periods"]), None)
        ax.set_ylim(-0.03, 1.03)
        if i == len(panels) - 1:  # the legend's run lengths and band, after the curves
            for ls, n in lengths:
                handles[f"$N = {n}$ periods"] = Line2D([], [], color="black", linestyle=ls, lw=1.0)
            handles["95 % Wilson interval"] = Patch(color="0.6", alpha=0.5, lw=0)

    return style.panel_figure(len(panels), draw, titles=[p["title"] for p in panels], xlabel=A_LABEL,
                         ylabel=SF_LABEL, out=out, thesis_figure=thesis_figure, caption=caption,
                         ncols=ncols, legend=_LegendFrom(handles))


def boundary_figure(models: Sequence[dict], out, thesis_figure, caption):
    """Fig. 4.31 plus the integrity chart.  Each model ``{"label", "nu", "onset",
    "full", "a", "sf" (nu x a)}``: panel (a) erosion-onset (solid) and
    full-erosion (dashed) amplitudes against nu, the region above full erosion
    of the first model shaded (legend below the panels, off the curves); then one
    S_f(nu, a) map per model."""
    models = [dict(m, label=style.thesis_text(m["label"])) for m in models]
    n = 1 + len(models)
    handles = {}

    def draw(ax, i):
        if i == 0:
            for j, m in enumerate(models):
                c = style.CYCLE[j % len(style.CYCLE)]
                (h1,) = ax.plot(m["nu"], m["onset"], color=c, lw=1.2, marker=".", ms=3)
                (h2,) = ax.plot(m["nu"], m["full"], color=c, lw=1.0, ls="--")
                handles[f"{m['label']}: erosion starts"] = h1
                handles[f"{m['label']}: fully eroded"] = h2
            top = max(float(np.nanmax(m["a"])) for m in models)
            m0 = models[0]
            full = np.where(np.isfinite(m0["full"]), m0["full"], top)
            handles[f"unbounded ({m0['label']})"] = ax.fill_between(
                m0["nu"], full, top, color="0.85", lw=0, zorder=0)
            ax.set_ylim(0, top)
            return
        m = models[i - 1]
        im = ax.pcolormesh(m["nu"], m["a"], np.asarray(m["sf"]).T, cmap="cividis", vmin=0,
                           vmax=1, shading="nearest")
        ax.figure.colorbar(im, ax=ax, label=SF_LABEL)

    titles = ["stability boundaries"] + [f"$S_f(\\nu, a)$, {m['label']}" for m in models]
    return style.panel_figure(n, draw, titles=titles, xlabel=NU_LABEL, ylabel=r"amplitude $a$ (1)",
                              out=out,
                         thesis_figure=thesis_figure, caption=caption, ncols=2,
                         legend=_LegendFrom(handles))


def convergence_figure(studies: Sequence[dict], out, thesis_figure, caption):
    """S_f against a numerical resolution, one panel per study ``{"title",
    "xlabel", "x", "curves": [{"label", "sf", "se"}]}``."""
    studies = list(studies)
    fig, axes = style.panel_grid(len(studies), ncols=min(3, len(studies)), panel_aspect=0.9)
    for i, (ax, s) in enumerate(zip(axes, studies)):
        for j, c in enumerate(s["curves"]):
            st = style.series_style(j)
            ax.errorbar(s["x"], c["sf"], yerr=c["se"], marker="o", ms=3, lw=1.0, capsize=1.5,
                        color=st["color"], linestyle=st["linestyle"], label=c["label"])
        ax.set_xscale("log", base=2)
        ax.set_xticks(s["x"], [str(x) for x in s["x"]])
        ax.set_ylim(-0.03, 1.03)
        style.title_panel(ax, s["title"], i, len(studies))
        ax.set_xlabel(s["xlabel"])
        ax.set_ylabel(SF_LABEL)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, [style.thesis_text(lab) for lab in labels], loc="outside lower center",
               ncols=style.legend_columns(labels))
    return style.save(fig, out, thesis_figure, caption)


#: Figure kind of the config -> the function that draws it (the registry the
#: workflow looks kinds up in; keyword arguments from roll.pipeline.basins).
FIGURES = {
    "grid": grid_figure,
    "basins": basin_panels,
    "stability_fraction": sf_panels,
    "stability_boundary": boundary_figure,
    "convergence": convergence_figure,
}
