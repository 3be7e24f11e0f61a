"""An automated check of a drawn figure: what a referee would flag at a glance.

:func:`check_figure` draws the figure once with matplotlib's Agg renderer at the
resolution it is saved at (rcParams ``savefig.dpi`` unless told otherwise) and
measures every artist with matplotlib's own extents (``get_window_extent``,
``get_tightbbox``, in display pixels).  It returns one readable line per problem
(an empty list: the figure passes).  :func:`roll.plots.style.save` runs it on every
figure it writes (see there for ``ROLL_FIGURE_CHECK``).

Rules (all in display pixels of the saved image):

1. **Inside the canvas.**  Every visible, non-empty text artist - titles,
   suptitles, axis labels, tick labels of the ticks inside the view limits,
   legend texts and titles, annotations, ``fig.text`` footers, offset texts -
   lies inside the figure canvas, with a tolerance of 1 px on each side.  A text
   with a box (``bbox=``) is measured with its box.
2. **Boxes never over data.**  No legend frame (axes and figure legends, also
   when ``frameon=False``: the frame is still where the entries sit), no text
   with a bbox patch and no ``AnchoredOffsetbox`` (``AnchoredText``) overlaps the
   data of the axes it belongs to (a figure-level box: of any axes), the box
   first intersected with the axes frame and shrunk by 1 px.  *Data* are:

   * the vertices of every ``Line2D`` drawn in data coordinates
     (``transform is ax.transData``) that has a marker, and the segments between
     consecutive finite vertices of such a line that has a line style (a box
     crossed by a curve overlaps it even between two vertices);
   * the offsets of a ``PathCollection`` (scatter) placed in data coordinates,
     and the segments of a ``LineCollection`` in data coordinates (error bars);
   * the whole drawn extent of images (``imshow``), ``QuadMesh``
     (``pcolormesh``) and filled contour sets (``contourf``), clipped to the axes:
     a box on a colour map hides values whatever their colour, so masked (NaN)
     cells inside that extent count too.

   Not data: lines in axes or blended coordinates (``axhline``, ``axvline``:
   reference lines), patches and ``PolyCollection`` areas (``axvspan``,
   ``fill_between`` shading), unfilled contour lines, and everything in 3-D axes
   (their projection is not checked).
3. **No axis offsets.**  No visible axis of a visible axes (colour bars
   included) shows an offset or multiplier: after the draw,
   ``axis.get_major_formatter().get_offset()`` is empty.
4. **Every axis labelled.**  Every visible axes that holds data
   (``ax.has_data()``, axis lines on) has a non-empty x and y label (and z label
   in 3-D).  An unlabelled axis passes if it is shared (``sharex``/``sharey``)
   with an axes whose same axis carries a label, or if its (sub)figure has a
   ``supxlabel``/``supylabel``.  A colour bar needs the label of its long side
   only.
5. **No lone panel tag.**  A figure with one data axes has no text starting
   with "(a)".
6. **Thesis vocabulary.**  No text shows a code id of a model (``model1``,
   ``model2``, ``eqdamp``, ``eqdamp_pi``, ``rk``...) instead of its name, and no
   thesis symbol is written in plain text outside math (``nu``, ``zeta``,
   ``S_f``, ``omega_n``, or ``a =``/``e =`` followed by a number).

7. **Titles clear of tags.**  The title of an axes does not overlap (by more than
   1 px) a text or annotation placed in that axes (e.g. its "(a)" tag).

What it does not catch: other texts overlapping each other or a plot frame; tick
labels colliding; text over data without a box (e.g. a bare annotation or a
panel tag); boxes over shaded regions or reference lines; data hidden by other
data; clipping of data by the axis limits; anything in 3-D projections beyond
rules 1, 3, 4 and 6; misleading content (wrong quantity, wrong caption).
"""
from __future__ import annotations

import re

import matplotlib as mpl
import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PathCollection, QuadMesh
from matplotlib.contour import ContourSet
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.lines import Line2D
from matplotlib.offsetbox import AnchoredOffsetbox
from matplotlib.text import Text
from matplotlib.transforms import Bbox

__all__ = ["FigureCheckError", "check_drawn", "check_figure", "TOLERANCE_PX"]

#: Allowed overhang of a text past the canvas, and shrink of a box before the
#: overlap test, in pixels.
TOLERANCE_PX = 1.0

_CODE_IDS = re.compile(r"(?<![\w.])(model1|model2|eqdamp(?:_\w+)?|rk)(?![\w])")
_PLAIN_SYMBOL = re.compile(r"(?<![\w\\])(nu|zeta|S_f|omega_n)(?![\w])")
_PLAIN_AE = re.compile(r"(?<![\w\\])([ae])\s*=\s*[-+]?\.?\d")
_MATH = re.compile(r"(?<!\\)\$.*?(?<!\\)\$")


class FigureCheckError(RuntimeError):
    """A figure failed :func:`check_figure` (the message: one line per problem)."""


# --------------------------------------------------------------------------- #
# Small helpers
# --------------------------------------------------------------------------- #
def _short(text: str, n: int = 60) -> str:
    one = " ".join(str(text).split())
    return repr(one if len(one) <= n else one[: n - 3] + "...")


def _usable(bb: Bbox | None) -> bool:
    return bb is not None and np.all(np.isfinite(bb.extents)) and (bb.width > 0 or bb.height > 0)


def _axes_name(ax: Axes, index: dict) -> str:
    title = ax.get_title() or ax.get_title("left") or ax.get_title("right")
    name = f"axes {index.get(id(ax), '?')}"
    return f"{name} {_short(title, 40)}" if title else name


def _is_colorbar(ax: Axes) -> bool:
    return ax.get_label() == "<colorbar>"


def _axis_objects(ax: Axes) -> list:
    return [a for a in (getattr(ax, n, None) for n in ("xaxis", "yaxis", "zaxis")) if a is not None]


def _shown(artist) -> bool:
    """Visible, and so are the axes (with axis lines on) / legend it sits in."""
    if not artist.get_visible():
        return False
    ax = getattr(artist, "axes", None)
    return ax is None or ax.get_visible()


# --------------------------------------------------------------------------- #
# Rule 1: texts inside the canvas
# --------------------------------------------------------------------------- #
def _tick_labels(ax: Axes) -> tuple[list[Text], set[int]]:
    """The tick labels drawn (ticks inside the view limits) and the ids of all."""
    shown, every = [], set()
    for axis in _axis_objects(ax):
        lo, hi = sorted(axis.get_view_interval())
        slack = 1e-9 * max(1.0, abs(hi - lo))
        for locs, ticks in ((axis.get_majorticklocs(), axis.get_major_ticks()),
                            (axis.get_minorticklocs(), axis.get_minor_ticks())):
            for loc, tick in zip(locs, ticks):
                for lab in (tick.label1, tick.label2):
                    every.add(id(lab))
                    if lo - slack <= loc <= hi + slack and ax.axison and axis.get_visible():
                        shown.append(lab)
            for tick in ticks[len(locs):]:
                every.update((id(tick.label1), id(tick.label2)))
    return shown, every


def _text_extent(text: Text, renderer) -> Bbox:
    bb = text.get_window_extent(renderer)
    patch = text.get_bbox_patch()
    if patch is not None:
        bb = Bbox.union([bb, patch.get_window_extent(renderer)])
    return bb


def _visible_texts(fig: Figure) -> list[Text]:
    """Every text drawn: tick labels of ticks in view, and all other texts."""
    ticks, every_tick = [], set()
    axis_texts = set()
    for ax in fig.get_axes():
        shown, every = _tick_labels(ax)
        every_tick |= every
        if ax.get_visible():
            ticks += shown
        if not ax.axison:  # axis labels and offset texts are not drawn
            for axis in _axis_objects(ax):
                axis_texts.update((id(axis.label), id(axis.get_offset_text())))
    others = [t for t in fig.findobj(Text)
              if id(t) not in every_tick and id(t) not in axis_texts and _shown(t)]
    return [t for t in ticks + others if t.get_visible() and t.get_text().strip()]


def _canvas_problems(fig: Figure, renderer, texts: list[Text]) -> list[str]:
    W, H = fig.bbox.width, fig.bbox.height
    tol = TOLERANCE_PX
    out = []
    for t in texts:
        bb = _text_extent(t, renderer)
        if not _usable(bb):
            continue
        over = {"left": -bb.x0, "right": bb.x1 - W, "bottom": -bb.y0, "top": bb.y1 - H}
        sides = [f"{v:.0f} px past the {k} edge" for k, v in over.items() if v > tol]
        if sides:
            out.append(f"text {_short(t.get_text())} runs off the canvas: " + ", ".join(sides))
    return out


# --------------------------------------------------------------------------- #
# Rule 2: boxes over data
# --------------------------------------------------------------------------- #
def _is_data(transform, ax: Axes) -> bool:
    return transform == ax.transData


def _has_linestyle(line: Line2D) -> bool:
    return line.get_linestyle() not in ("None", "none", "", " ") and line.get_linewidth() > 0


def _has_marker(line: Line2D) -> bool:
    return line.get_marker() not in (None, "None", "none", "", " ")


def _data_geometry(ax: Axes, renderer):
    """(points (n, 2), segments (m, 2, 2), areas [Bbox]) of ``ax``'s data, in pixels."""
    pts, segs, areas = [np.empty((0, 2))], [np.empty((0, 2, 2))], []
    for line in ax.get_lines():
        if not line.get_visible() or not _is_data(line.get_transform(), ax):
            continue
        xy = ax.transData.transform(np.asarray(line.get_xydata(), dtype=float))
        if _has_marker(line):
            pts.append(xy[np.all(np.isfinite(xy), axis=1)])
        if _has_linestyle(line) and len(xy) > 1:
            s = np.stack([xy[:-1], xy[1:]], axis=1)
            segs.append(s[np.all(np.isfinite(s), axis=(1, 2))])
    for coll in ax.collections:
        if not coll.get_visible():
            continue
        if isinstance(coll, ContourSet):
            if coll.filled:
                areas.append(coll.get_window_extent(renderer))
        elif isinstance(coll, QuadMesh):
            areas.append(coll.get_window_extent(renderer))
        elif isinstance(coll, PathCollection) and _is_data(coll.get_offset_transform(), ax):
            off = coll.get_offset_transform().transform(np.asarray(coll.get_offsets(), float))
            pts.append(off[np.all(np.isfinite(off), axis=1)])
        elif isinstance(coll, LineCollection) and _is_data(coll.get_transform(), ax):
            for seg in coll.get_segments():
                seg = ax.transData.transform(np.asarray(seg, dtype=float))
                if len(seg) > 1:
                    s = np.stack([seg[:-1], seg[1:]], axis=1)
                    segs.append(s[np.all(np.isfinite(s), axis=(1, 2))])
    for im in ax.get_images():
        if im.get_visible():
            areas.append(im.get_window_extent(renderer))
    return np.concatenate(pts), np.concatenate(segs), [a for a in areas if _usable(a)]


def _segments_hit(segs: np.ndarray, box: Bbox) -> int:
    """Number of segments crossing or inside ``box`` (Liang-Barsky clipping)."""
    if segs.size == 0:
        return 0
    p0, d = segs[:, 0, :], segs[:, 1, :] - segs[:, 0, :]
    t0, t1 = np.zeros(len(segs)), np.ones(len(segs))
    ok = np.ones(len(segs), dtype=bool)
    for k, (lo, hi) in enumerate(((box.x0, box.x1), (box.y0, box.y1))):
        for p, q in ((-d[:, k], p0[:, k] - lo), (d[:, k], hi - p0[:, k])):
            par = p == 0
            ok &= ~(par & (q < 0))
            with np.errstate(divide="ignore", invalid="ignore"):
                r = np.where(par, 0.0, q / np.where(par, 1.0, p))
            t0 = np.where(~par & (p < 0), np.maximum(t0, r), t0)
            t1 = np.where(~par & (p > 0), np.minimum(t1, r), t1)
    return int(np.count_nonzero(ok & (t0 <= t1)))


def _boxes(fig: Figure, renderer) -> list[tuple[str, Bbox, Axes | None]]:
    """(description, frame in pixels, owner axes or None) of every box drawn."""
    out = []
    for leg in fig.findobj(Legend):
        if not leg.get_visible():
            continue
        labels = [t.get_text() for t in leg.get_texts()]
        desc = "legend " + _short(", ".join(labels), 50)
        out.append((desc, leg.get_frame().get_window_extent(renderer),
                    leg.axes if isinstance(leg.parent, Axes) else None))
    for t in fig.findobj(Text):
        if t.get_bbox_patch() is not None and _shown(t) and t.get_text().strip():
            out.append((f"text box {_short(t.get_text(), 50)}",
                        t.get_bbox_patch().get_window_extent(renderer), t.axes))
    for box in fig.findobj(AnchoredOffsetbox):
        if box.get_visible():
            out.append(("anchored box", box.get_window_extent(renderer), box.axes))
    return [(d, bb, ax) for d, bb, ax in out if _usable(bb)]


def _overlap_problems(fig: Figure, renderer, data_axes: list[Axes], index: dict) -> list[str]:
    tol = TOLERANCE_PX
    geometry = {id(ax): _data_geometry(ax, renderer) for ax in data_axes
                if ax.name != "3d"}
    out = []
    for desc, frame, owner in _boxes(fig, renderer):
        for ax in data_axes if owner is None else [owner]:
            if id(ax) not in geometry:
                continue
            box = Bbox.intersection(frame, ax.bbox)
            if box is None or box.width <= 2 * tol or box.height <= 2 * tol:
                continue
            box = Bbox.from_extents(box.x0 + tol, box.y0 + tol, box.x1 - tol, box.y1 - tol)
            pts, segs, areas = geometry[id(ax)]
            inside = pts[(pts[:, 0] >= box.x0) & (pts[:, 0] <= box.x1)
                         & (pts[:, 1] >= box.y0) & (pts[:, 1] <= box.y1)]
            what = []
            if len(inside):
                what.append(f"{len(inside)} data points")
            n_seg = _segments_hit(segs, box)
            if n_seg:
                what.append(f"{n_seg} line segments")
            for area in areas:
                hit = Bbox.intersection(area, Bbox.intersection(box, ax.bbox) or box)
                if hit is not None and hit.width > tol and hit.height > tol:
                    what.append("a colour map")
                    break
            if what:
                out.append(f"{desc} lies over {' and '.join(what)} of {_axes_name(ax, index)}")
    return out


# --------------------------------------------------------------------------- #
# Rules 3-6
# --------------------------------------------------------------------------- #
def _offset_problems(fig: Figure, index: dict) -> list[str]:
    out = []
    for ax in fig.get_axes():
        if not (ax.get_visible() and ax.axison):
            continue
        for axis in _axis_objects(ax):
            off = axis.get_major_formatter().get_offset() if axis.get_visible() else ""
            if off.strip():
                kind = "colour bar" if _is_colorbar(ax) else _axes_name(ax, index)
                out.append(f"{axis.axis_name} axis of {kind} uses an offset/multiplier "
                           f"{_short(off)}")
    return out


def _has_label(ax: Axes, name: str) -> bool:
    axis = getattr(ax, f"{name}axis")
    if axis.label.get_visible() and axis.label.get_text().strip():
        return True
    if name in ("x", "y"):
        shared = getattr(ax, f"get_shared_{name}_axes")().get_siblings(ax)
        if any(o is not ax and getattr(o, f"get_{name}label")().strip() for o in shared):
            return True
        sub = ax.get_figure(root=False)
        sup = getattr(sub, f"get_sup{name}label", lambda: "")()
        if sup and sup.strip():
            return True
    return False


def _label_problems(fig: Figure, data_axes: list[Axes], index: dict) -> list[str]:
    out = []
    for ax in fig.get_axes():
        if not (ax.get_visible() and ax.axison):
            continue
        if _is_colorbar(ax):
            long = "y" if ax.bbox.height >= ax.bbox.width else "x"
            if not _has_label(ax, long):
                out.append("colour bar has no label")
            continue
        if ax not in data_axes:
            continue
        names = ("x", "y", "z") if ax.name == "3d" else ("x", "y")
        missing = [n for n in names if not _has_label(ax, n)]
        if missing:
            out.append(f"{_axes_name(ax, index)} has no {' or '.join(missing)} label")
    return out


def _title_problems(fig: Figure, renderer, index: dict) -> list[str]:
    out = []
    tol = TOLERANCE_PX
    for ax in fig.get_axes():
        title = ax.title
        if not (ax.get_visible() and title.get_visible() and title.get_text().strip()):
            continue
        tb = title.get_window_extent(renderer)
        for t in ax.texts:
            if not (t.get_visible() and t.get_text().strip()):
                continue
            bb = _text_extent(t, renderer)
            hit = Bbox.intersection(tb, bb) if _usable(bb) else None
            if hit is not None and hit.width > tol and hit.height > tol:
                out.append(f"title of {_axes_name(ax, index)} overlaps the text "
                           f"{_short(t.get_text(), 30)}")
    return out


def _text_problems(texts: list[Text], n_data_axes: int) -> list[str]:
    out = []
    for t in texts:
        s = t.get_text()
        if n_data_axes == 1 and s.lstrip().startswith("(a)"):
            out.append(f"single-panel figure carries the panel tag {_short(s)}")
        plain = _MATH.sub(" ", s)
        for m in _CODE_IDS.finditer(plain):
            out.append(f"text {_short(s)} shows the code id {m.group(1)!r}, not the model name")
        for m in _PLAIN_SYMBOL.finditer(plain):
            out.append(f"text {_short(s)} writes the symbol {m.group(1)!r} in plain text "
                       "(use math text)")
        for m in _PLAIN_AE.finditer(plain):
            out.append(f"text {_short(s)} writes {m.group(1)!r} in plain text (use math text)")
    return out


# --------------------------------------------------------------------------- #
# The check
# --------------------------------------------------------------------------- #
def check_figure(fig: Figure, dpi: float | None = None) -> list[str]:
    """Problems of ``fig`` by the rules of this module, one line each (none: passes).

    The figure is drawn at ``dpi`` (default: rcParams ``savefig.dpi``, which
    :func:`roll.plots.style.apply` sets to the resolution figures are saved at)
    with the Agg renderer; its
    dpi is restored afterwards, and a figure without an Agg canvas gets one.
    """
    return check_drawn(fig, dpi)[0]


def check_drawn(fig: Figure, dpi: float | None = None) -> tuple[list[str], np.ndarray]:
    """:func:`check_figure`, and the RGBA pixels (height, width, 4) of its draw.

    The pixels are copied right after the draw, before any artist is measured:
    measuring is not drawing, but it touches some artists (a text's bbox patch is
    placed again) and so marks the figure stale, though nothing drawn changed.
    They are the drawing ``fig.savefig(..., dpi=dpi)`` makes (pixel for pixel for
    the test's figure; under constrained layout a second draw may move a text by a
    fraction of a pixel: fig3_09 differs in 0.12 % of its pixels, by at most 4/255),
    so :func:`roll.plots.style.save` writes a PNG from them instead of drawing the
    figure a second time.
    """
    if dpi is None:
        saved = mpl.rcParams["savefig.dpi"]
        dpi = fig.dpi if saved == "figure" else float(saved)
    if not hasattr(fig.canvas, "get_renderer"):
        FigureCanvasAgg(fig)
    old = fig.dpi
    if old != dpi:  # set_dpi marks the figure stale even when the value is unchanged
        fig.set_dpi(dpi)
    try:
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        pixels = np.asarray(renderer.buffer_rgba()).copy()
        axes = fig.get_axes()
        index = {id(ax): i + 1 for i, ax in enumerate(axes)}
        data_axes = [ax for ax in axes if ax.get_visible() and ax.axison
                     and not _is_colorbar(ax) and ax.has_data()]
        texts = _visible_texts(fig)
        problems = _canvas_problems(fig, renderer, texts)
        problems += _overlap_problems(fig, renderer, data_axes, index)
        problems += _offset_problems(fig, index)
        problems += _label_problems(fig, data_axes, index)
        problems += _text_problems(texts, len(data_axes))
        problems += _title_problems(fig, renderer, index)
    finally:
        if fig.dpi != old:
            fig.set_dpi(old)
    return list(dict.fromkeys(problems)), pixels
