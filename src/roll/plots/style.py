"""The one shared figure style for :mod:`roll` plots.

* :func:`apply` sets matplotlib rcParams for print-readable figures: 9 pt text
  (8 pt ticks and legends), thin lines, 200 dpi PNG, and the colour-blind-safe
  Okabe-Ito palette as the axes colour cycle.
* :func:`panel_grid` makes a page-width figure with a grid of panels and
  :func:`panel_label` writes the "(a)", "(b)", ... tags used in the thesis;
  :func:`panel_figure` is the panel loop every multi-panel figure shares.
* :func:`save` writes the PNG atomically (:func:`roll.io.atomic_write`) with the
  thesis figure number and caption in its metadata, then closes the figure.

Figures are created with :class:`matplotlib.figure.Figure` directly rather than
through :mod:`matplotlib.pyplot`, so they never touch a GUI backend (safe on
headless cluster nodes, identical to the Agg backend) and are not kept alive by
pyplot's figure registry.
"""
from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from pathlib import Path

import matplotlib as mpl
from cycler import cycler
from matplotlib.figure import Figure

from roll.io import atomic_write

__all__ = [
    "OKABE_ITO",
    "CYCLE",
    "LINESTYLES",
    "FIG_WIDTH_IN",
    "DPI",
    "apply",
    "series_style",
    "panel_grid",
    "panel_label",
    "corner_text",
    "panel_figure",
    "save",
]

#: Okabe & Ito (2008) colour-blind-safe palette, in its usual order:
#: black, orange, sky blue, bluish green, yellow, blue, vermillion, reddish purple.
OKABE_ITO: list[str] = [
    "#000000", "#E69F00", "#56B4E9", "#009E73",
    "#F0E442", "#0072B2", "#D55E00", "#CC79A7",
]

#: The same colours in the order used for successive lines: high-contrast
#: colours first, the pale yellow (hard to see on white) last.
CYCLE: list[str] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7",
    "#E69F00", "#56B4E9", "#000000", "#F0E442",
]

#: Line styles paired with :data:`CYCLE` when series must stay distinguishable
#: in greyscale print.
LINESTYLES: list = ["-", "--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1, 1, 1)),
                    (0, (1, 1)), (0, (6, 2, 1, 2))]

#: Text width of a US-letter thesis / journal page, inches.
FIG_WIDTH_IN = 6.5
#: Resolution of saved PNG files.
DPI = 200
#: Colour of reference lines (barrier, grazing level).
REFERENCE_COLOUR = "#555555"

_RC = {
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "legend.fontsize": 8,
    "legend.frameon": False,
    "lines.linewidth": 1.0,
    "lines.markersize": 3,
    "axes.linewidth": 0.6,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
    "axes.prop_cycle": cycler(color=CYCLE),
    "axes.grid": False,
    "axes.formatter.limits": (-3, 4),
    "axes.formatter.use_mathtext": True,
    "mathtext.fontset": "dejavusans",
    "figure.dpi": 100,
    "savefig.dpi": DPI,
    "savefig.format": "png",
    "savefig.facecolor": "white",
    "figure.facecolor": "white",
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
}


def apply() -> None:
    """Set the shared rcParams (idempotent; call before creating a figure)."""
    mpl.rcParams.update(_RC)


def series_style(i: int) -> dict:
    """Colour and line style of the ``i``-th series (cycles after 8)."""
    return {"color": CYCLE[i % len(CYCLE)], "linestyle": LINESTYLES[i % len(LINESTYLES)]}


def panel_grid(n_panels: int, ncols: int = 2, *, width: float = FIG_WIDTH_IN,
               panel_aspect: float = 0.62) -> tuple[Figure, list]:
    """Page-width figure holding ``n_panels`` axes in rows of ``ncols``.

    Parameters
    ----------
    n_panels
        Number of axes wanted; unused cells of the last row are removed.
    ncols
        Panels per row (1, 2 or 3 fit a page; capped at ``n_panels``).
    width
        Figure width in inches (default :data:`FIG_WIDTH_IN`).
    panel_aspect
        Height / width of one panel cell.

    Returns
    -------
    fig, axes
        The figure (constrained layout) and a flat list of ``n_panels`` axes in
        reading order.
    """
    if n_panels < 1:
        raise ValueError("n_panels must be >= 1")
    if ncols < 1:
        raise ValueError("ncols must be >= 1")
    apply()
    ncols = min(ncols, n_panels)
    nrows = math.ceil(n_panels / ncols)
    height = nrows * (width / ncols) * panel_aspect + 0.25
    fig = Figure(figsize=(width, height), layout="constrained")
    grid = fig.subplots(nrows, ncols, squeeze=False)
    cells = [ax for row in grid for ax in row]
    for ax in cells[n_panels:]:
        ax.remove()
    return fig, cells[:n_panels]


def panel_label(ax, letter: str | int) -> None:
    """Write an "(a)"-style tag at the top-left corner of ``ax`` (int 0 -> "a").

    The tag sits just above the axes frame, level with the title, so it never
    hides data.
    """
    if isinstance(letter, int):
        letter = chr(ord("a") + letter)
    ax.annotate(f"({letter})", xy=(0.0, 1.0), xycoords="axes fraction",
                xytext=(0.0, 3.0), textcoords="offset points", ha="left", va="bottom",
                fontweight="bold", annotation_clip=False)


def corner_text(ax, text: str, corner: str) -> None:
    """A small boxed note in the upper or lower right corner of ``ax``."""
    x, ha = (0.975, "right")
    y, va = (0.975, "top") if corner == "upper" else (0.03, "bottom")
    ax.text(x, y, text, transform=ax.transAxes, ha=ha, va=va, fontsize=7, zorder=10,
            bbox={"boxstyle": "round,pad=0.25", "facecolor": "white",
                  "edgecolor": "0.6", "linewidth": 0.5, "alpha": 0.9})


def panel_figure(n: int, draw: Callable[[object, int], None], *, titles: Sequence[str],
                 xlabel: str, ylabel: str | Sequence[str], out, thesis_figure: str,
                 caption: str, ncols: int = 2, texts: Sequence[str | None] | None = None,
                 flags: Sequence[str | None] | None = None, legend=None):
    """The common panel loop of every multi-panel figure of :mod:`roll.plots`.

    ``draw(ax, i)`` fills panel ``i``; this function then adds its title, axis
    labels, "(a)" tag, an optional ``flags[i]`` note (upper right, e.g.
    "capsized") and ``texts[i]`` box (lower right), an optional figure legend
    ``legend=(handles, labels)`` below the panels, and saves the figure.
    """
    fig, axes = panel_grid(n, ncols=ncols)
    ylabels = [ylabel] * n if isinstance(ylabel, str) else list(ylabel)
    for i, ax in enumerate(axes):
        draw(ax, i)
        if "\n" in titles[i]:  # a two-line title carries its own "(a)" tag
            ax.set_title(f"({chr(ord('a') + i)}) {titles[i]}")
        else:
            ax.set_title(titles[i])
            panel_label(ax, i)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabels[i])
        if flags and flags[i]:
            corner_text(ax, flags[i], "upper")
        if texts and texts[i]:
            corner_text(ax, texts[i], "lower")
    if legend is not None:
        handles, labels = legend
        fig.legend(handles, labels, loc="outside lower center", ncols=min(len(labels), 4))
    return save(fig, out, thesis_figure, caption)


def _close(fig: Figure) -> None:
    manager = getattr(fig.canvas, "manager", None)
    if manager is not None:  # created through pyplot: drop it from the registry
        import matplotlib.pyplot as plt  # noqa: PLC0415

        plt.close(fig)
    fig.clear()


def _metadata(fmt: str, thesis_figure: str, caption: str) -> dict:
    title = f"Fig. {thesis_figure}"
    if fmt == "png":
        return {"Title": title, "Description": caption, "Software": "roll"}
    if fmt == "pdf":
        return {"Title": title, "Subject": caption, "Creator": "roll"}
    if fmt == "svg":
        return {"Title": title, "Description": caption, "Creator": "roll"}
    raise ValueError(f"unsupported figure format {fmt!r} (use .png, .pdf or .svg)")


def save(fig: Figure, path: str | os.PathLike, thesis_figure: str, caption: str) -> Path:
    """Write ``fig`` atomically to ``path`` with thesis metadata, then close it.

    The PNG gets ``{"Title": "Fig. <thesis_figure>", "Description": caption,
    "Software": "roll"}`` as text chunks (PDF/SVG get the equivalent keys).
    The image is written with :func:`roll.io.atomic_write` (complete or not at
    all).  The figure is closed in all cases.
    """
    path = Path(path)
    fmt = path.suffix.lstrip(".").lower() or "png"
    try:
        metadata = _metadata(fmt, str(thesis_figure), str(caption))
        atomic_write(path, lambda tmp: fig.savefig(tmp, format=fmt, dpi=DPI, metadata=metadata))
    finally:
        _close(fig)
    return path
