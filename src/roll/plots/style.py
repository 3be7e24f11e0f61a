"""The one shared figure style for :mod:`roll` plots.

* :func:`apply` sets matplotlib rcParams for print-readable figures: 9 pt text
  (8 pt ticks and legends), thin lines, 200 dpi PNG, and the colour-blind-safe
  Okabe-Ito palette as the axes colour cycle.
* :func:`thesis_text` writes model names and symbols as the thesis does ("Model 1",
  "$\\nu = 0.88$"), :func:`fit_title` wraps a title to its panel, :func:`fixed_span`
  gives an axis holding one value a readable span (no offset);
* :func:`panel_grid` makes a page-width figure with a grid of panels and
  :func:`panel_label` writes the "(a)", "(b)", ... tags used in the thesis;
  :func:`panel_figure` is the panel loop every multi-panel figure shares.
* :func:`save` checks the figure (:func:`roll.plots.quality.check_figure`), writes
  the PNG atomically (:func:`roll.io.atomic_write`) with the thesis figure number
  and caption in its metadata, then closes the figure.

Figures are created with :class:`matplotlib.figure.Figure` directly rather than
through :mod:`matplotlib.pyplot`, so they never touch a GUI backend (safe on
headless cluster nodes, identical to the Agg backend) and are not kept alive by
pyplot's figure registry.
"""
from __future__ import annotations

import math
import os
import re
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import matplotlib as mpl
import numpy as np
from cycler import cycler
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from roll.io import atomic_write
from roll.plots.quality import FigureCheckError, check_drawn

__all__ = [
    "OKABE_ITO",
    "CYCLE",
    "LINESTYLES",
    "SERIES_MARKERS",
    "FIG_WIDTH_IN",
    "DPI",
    "apply",
    "series_style",
    "stacked_series_style",
    "marked_series_style",
    "panel_grid",
    "fraction_text",
    "panel_label",
    "unify_panel_tags",
    "TAG_GID",
    "corner_text",
    "thesis_text",
    "fit_title",
    "title_panel",
    "fixed_span",
    "panel_figure",
    "legend_columns",
    "save",
    "CHECK_ENV",
    "FigureCheckError",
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

#: Marker shapes paired with :data:`CYCLE` for curves that may lie on each other
#: (models that agree): each curve marks every few points, offset per curve.
SERIES_MARKERS: list[str] = ["o", "s", "^", "v", "D", "P", "X", "*"]

#: Text width of a US-letter thesis / journal page, inches.
FIG_WIDTH_IN = 6.5
#: Resolution of saved PNG files.
DPI = 200
#: Environment variable: "1" makes :func:`save` refuse a figure that fails the check.
CHECK_ENV = "ROLL_FIGURE_CHECK"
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


def stacked_series_style(i: int, n: int, base_width: float = 0.9) -> dict:
    """Style of the ``i``-th of ``n`` series that may coincide (models that agree to
    1e-12): :func:`series_style`, the first series drawn widest and each later one
    narrower and on top, so a series hidden under another still shows as a coloured
    edge."""
    widen = 1.1 * (n - 1 - i) / max(n - 1, 1)
    return {**series_style(i), "linewidth": base_width + widen, "zorder": 2 + i}


def marked_series_style(i: int, n_points: int, marks: int = 8) -> dict:
    """Marker keywords of the ``i``-th curve of ``n_points`` points that may lie on
    another: about ``marks`` markers of :data:`SERIES_MARKERS`, offset per curve so
    coinciding curves show each other's marks."""
    step = max(n_points // marks, 1)
    return {"marker": SERIES_MARKERS[i % len(SERIES_MARKERS)], "markersize": 3.2,
            "markevery": ((i * max(step // 4, 1)) % step, step)}


def fraction_text(x: float, digits: int = 3) -> str:
    """``= 0.412``: a fraction in [0, 1] with its relation, for a math-mode title,
    to ``digits`` decimals, that never rounds a value strictly between 0 and 1 to 0
    or 1: 0.9996 reads ``> 0.999`` and 0.0004 ``< 0.001`` (an S_f of 1 must mean
    that nothing capsized)."""
    x = float(x)
    step = 10.0 ** -digits
    if 0.0 < x < 1.0:
        if round(x, digits) >= 1.0:
            return f"> {1.0 - step:.{digits}f}"
        if round(x, digits) <= 0.0:
            return f"< {step:.{digits}f}"
    return f"= {x:.{digits}f}"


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
    # constrained layout ignores the width of x tick labels: keep 0.06 in on the
    # right for a last tick label at the edge of the last column
    fig.get_layout_engine().set(rect=(0.0, 0.0, 1.0 - 0.06 / width, 1.0))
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
                fontweight="bold", annotation_clip=False, gid=TAG_GID)


#: gid of the corner tags :func:`panel_label` writes (found again by
#: :func:`unify_panel_tags`).
TAG_GID = "roll-panel-tag"
_INLINE_TAG = re.compile(r"^\([a-z]\) ")


def unify_panel_tags(fig: Figure) -> None:
    """One tag placement per figure: when some panel carries its "(b)" at the start
    of its title (:func:`title_panel`, a title too wide for a corner tag) and others
    a bold corner tag, the corner tags move into their titles too, so every panel of
    the figure is tagged the same way.  :func:`save` calls it."""
    axes = fig.get_axes()
    if not any(_INLINE_TAG.match(ax.get_title()) for ax in axes):
        return
    for ax in axes:
        for child in list(ax.texts):
            if child.get_gid() == TAG_GID:
                tag = child.get_text()
                child.remove()
                fit_title(ax, f"{tag} {ax.get_title()}".rstrip(),
                          fontsize=ax.title.get_fontsize())


def corner_text(ax, text: str, corner: str) -> None:
    """A small boxed note in the upper or lower right corner of ``ax``."""
    x, ha = (0.975, "right")
    y, va = (0.975, "top") if corner == "upper" else (0.03, "bottom")
    ax.text(x, y, text, transform=ax.transAxes, ha=ha, va=va, fontsize=7, zorder=10,
            bbox={"boxstyle": "round,pad=0.25", "facecolor": "white",
                  "edgecolor": "0.6", "linewidth": 0.5, "alpha": 0.9})


#: Code ids of the models -> their names in the thesis's figures.
MODEL_NAMES = {"model1": "Model 1", "model2": "Model 2", "rk": "R.K.", "RK": "R.K.",
               "eqdamp": "equivalent damping"}
_MATH_SPLIT = re.compile(r"((?<!\\)\$.*?(?<!\\)\$)")
_NUM = r"[-+\u2212]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_PLAIN_RULES = [
    (re.compile(r"(?<![\w.])(model1|model2|eqdamp|rk|RK)(?![\w])"),
     lambda m: MODEL_NAMES[m.group(1)]),
    (re.compile(rf"(?<![\w\\])(?:nu|\u03bd)\s*=\s*({_NUM})"), lambda m: rf"$\nu = {m.group(1)}$"),
    (re.compile(rf"(?<![\w\\])([ae])\s*=\s*({_NUM})"),
     lambda m: f"${m.group(1)} = {m.group(2)}$"),
    (re.compile(r"(?<![\w\\])S_f(?![\w])"), lambda m: "$S_f$"),
    (re.compile(r"(?<![\w\\])(?:nu|\u03bd)(?![\w])"), lambda m: r"$\nu$"),
]


def thesis_text(text: str) -> str:
    """``text`` with model code ids replaced by their names (:data:`MODEL_NAMES`)
    and the thesis symbols outside math text written as math: "nu = 0.88" and
    "ν = 0.88" -> "$\\nu = 0.88$", "e = 0.8" -> "$e = 0.8$", "S_f" -> "$S_f$".
    Math segments (``$...$``) are left alone."""
    parts = _MATH_SPLIT.split(str(text))
    for k in range(0, len(parts), 2):  # even entries: outside math
        for pattern, repl in _PLAIN_RULES:
            parts[k] = pattern.sub(repl, parts[k])
    return "".join(parts)


def _split_points(line: str, marks: str = ",;") -> list[str]:
    """``line`` cut after each of ``marks`` followed by a space ("" : at every
    space), outside math (pieces keep their mark)."""
    pieces, depth, start = [], False, 0
    for i, ch in enumerate(line):
        if ch == "$" and (i == 0 or line[i - 1] != "\\"):
            depth = not depth
        elif not depth and line[i + 1:i + 2] == " " and (ch in marks if marks else True):
            pieces.append(line[start:i + 1])
            start = i + 2
    pieces.append(line[start:])
    return [p for p in pieces if p]


def fit_title(ax, text: str, width_in: float | None = None, **kw) -> None:
    """Set ``text`` as the title of ``ax``, each line wrapped (after ", " or "; ",
    never inside math) so that it is at most ``width_in`` inches wide (default:
    the width of one panel cell of the axes' grid, less 0.35 in of tick labels)."""
    fig = ax.get_figure(root=True)
    if width_in is None:
        width_in = _cell_width_in(ax)
    if not hasattr(fig.canvas, "get_renderer"):
        FigureCanvasAgg(fig)
    renderer = fig.canvas.get_renderer()
    title = ax.set_title("", **kw)
    limit = width_in * fig.dpi

    def width(s):
        title.set_text(s)
        return title.get_window_extent(renderer).width

    lines = []
    for line in str(text).split("\n"):
        current = ""
        pieces = _split_points(line)
        if width(line) > limit and any(width(p) > limit for p in pieces):
            pieces = _split_points(line, "")  # a piece too wide alone: cut between words
        for piece in pieces:
            trial = f"{current} {piece}" if current else piece
            if current and width(trial) > limit:
                lines.append(current)
                current = piece
            else:
                current = trial
        lines.append(current)
    title.set_text("\n".join(lines))


def _cell_width_in(ax) -> float:
    fig = ax.get_figure(root=True)
    spec = ax.get_subplotspec()
    ncols = spec.get_gridspec().ncols if spec is not None else 1
    return fig.get_figwidth() / ncols - 0.35


def title_panel(ax, title: str, i: int, n: int, **kw) -> None:
    """Title of panel ``i`` of ``n``: :func:`thesis_text`, wrapped by :func:`fit_title`,
    and for ``n > 1`` the "(a)" tag - bold at the top-left corner
    (:func:`panel_label`) when the one-line title leaves room for it, else written
    at the start of the title (so tag and title never overlap).  ``kw`` go to
    ``ax.set_title`` (e.g. ``fontsize``)."""
    title = thesis_text(title)
    fit_title(ax, title, **kw)
    if n <= 1:
        return
    fig = ax.get_figure(root=True)
    text_w = ax.title.get_window_extent(fig.canvas.get_renderer()).width / fig.dpi
    room = 0.5 * (_cell_width_in(ax) - 0.1 - text_w)  # free width left of the title
    if "\n" in ax.get_title() or room < 0.32:
        fit_title(ax, f"({chr(ord('a') + i)}) {title}", **kw)
    else:
        panel_label(ax, i)


def fixed_span(ax, axis: str, values, half: float = 0.05) -> None:
    """If the finite ``values`` drawn on ``axis`` ("x" or "y") of ``ax`` span less
    than 1e-6 of their size (one point, e.g. a period-1 Poincare map), show them
    in ``centre +- half`` instead of the autoscaled sliver that needs an offset."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return
    centre = 0.5 * (v.min() + v.max())
    if v.max() - v.min() <= 1e-6 * max(1.0, abs(centre)):
        lo, hi = getattr(ax, f"get_{axis}lim")()
        lo, hi = min(lo, centre - half), max(hi, centre + half)
        if hi - lo > 1e-6 * max(1.0, abs(centre)) and (hi - lo) < 10 * half:
            getattr(ax, f"set_{axis}lim")(lo, hi)
        else:
            getattr(ax, f"set_{axis}lim")(centre - half, centre + half)


def panel_figure(n: int, draw: Callable[[object, int], None], *, titles: Sequence[str],
                 xlabel: str, ylabel: str | Sequence[str], out, thesis_figure: str,
                 caption: str, ncols: int = 2, texts: Sequence[str | None] | None = None,
                 flags: Sequence[str | None] | None = None, legend=None):
    """The common panel loop of every multi-panel figure of :mod:`roll.plots`.

    ``draw(ax, i)`` fills panel ``i``; this function then adds its title (through
    :func:`thesis_text`, wrapped to the panel by :func:`fit_title`), axis labels,
    the "(a)" tag when there is more than one panel, an optional ``flags[i]``
    (e.g. "capsized", in brackets after the title) and ``texts[i]`` (a last title
    line: notes never sit on the data), an optional figure legend
    ``legend=(handles, labels)`` below the panels, and saves the figure.
    """
    fig, axes = panel_grid(n, ncols=ncols)
    ylabels = [ylabel] * n if isinstance(ylabel, str) else list(ylabel)
    for i, ax in enumerate(axes):
        draw(ax, i)
        title = titles[i]
        if flags and flags[i]:
            title += f"  [{flags[i]}]"
        if texts and texts[i]:
            title += "\n" + texts[i]
        title_panel(ax, title, i, n)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabels[i])
    if legend is not None:
        handles, labels = legend
        labels = [thesis_text(lab) for lab in labels]
        fig.legend(handles, labels, loc="outside lower center", ncols=legend_columns(labels))
    return save(fig, out, thesis_figure, caption)


def legend_columns(labels: Sequence[str], width: float = FIG_WIDTH_IN) -> int:
    """Columns of a page-width legend below the panels: as many as fit ``width``
    inches at about 0.055 in per character (math markup not counted), at most 4."""
    longest = max((len(re.sub(r"[\\${}_^]|\\[a-zA-Z]+", "", str(s))) for s in labels), default=1)
    fit = int(width // (0.055 * longest + 0.45))
    return max(1, min(len(labels), 4, fit))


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
    """Check ``fig``, write it atomically to ``path`` with thesis metadata, close it.

    The figure is first checked with :func:`roll.plots.quality.check_figure`.
    With the environment variable ``ROLL_FIGURE_CHECK=1`` a failing figure is not
    written: :class:`~roll.plots.quality.FigureCheckError` is raised, one line per
    problem, each naming ``path``.  Otherwise the same lines go to stderr (the job
    log of a workflow rule) as warnings and the figure is written.  A figure
    that passes leaves the line "figure check passed: <path>" on stderr.

    A PNG is written from the pixels the check drew at :data:`DPI`
    (:func:`roll.plots.quality.check_drawn`; the drawing ``savefig`` would make),
    not drawn a second time: the draw is about half of a figure job.
    The PNG gets ``{"Title": "Fig. <thesis_figure>", "Description": caption,
    "Software": "roll"}`` as text chunks (PDF/SVG get the equivalent keys).
    The image is written with :func:`roll.io.atomic_write` (complete or not at
    all).  The figure is closed in all cases.
    """
    path = Path(path)
    fmt = path.suffix.lstrip(".").lower() or "png"
    try:
        unify_panel_tags(fig)
        metadata = _metadata(fmt, str(thesis_figure), str(caption))
        found, rgba = check_drawn(fig, dpi=DPI)
        problems = [f"{path}: {p}" for p in found]
        if problems and os.environ.get(CHECK_ENV) == "1":
            raise FigureCheckError("\n".join(problems))
        for line in problems:
            print(f"figure check warning: {line}", file=sys.stderr)
        if not problems:
            print(f"figure check passed: {path}", file=sys.stderr)
        if fmt == "png":  # the check drew it at DPI already: write those pixels
            from matplotlib.image import imsave  # noqa: PLC0415

            atomic_write(path, lambda tmp: imsave(tmp, rgba, format="png", dpi=DPI,
                                                  metadata=metadata))
        else:
            atomic_write(path, lambda tmp: fig.savefig(tmp, format=fmt, dpi=DPI,
                                                       metadata=metadata))
    finally:
        _close(fig)
    return path
