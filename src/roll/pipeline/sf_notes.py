"""What the caption of a ``stability_fraction`` figure says, read from the data it
draws: the dip and rebound of each S_f(a) curve, full erosion and the re-emergence of
basins above it, and where the long-run twin falls below the short run's interval.

Split from :mod:`roll.pipeline.basins` (which re-exports ``sf_features``,
``sf_curve_note`` and ``sf_note``), so that each stays one concept: the basin stage's
jobs there, the S_f captions here.  Imports no numba and no plotting code.
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from roll.pipeline.common import format_number

__all__ = ["sf_features", "sf_curve_note", "sf_note"]


def _values_at(run: Mapping, a: float) -> float:
    """S_f of ``run`` at amplitude ``a`` (NaN if its grid lacks it)."""
    hit = np.flatnonzero(np.isclose(np.asarray(run["a"], float), a, rtol=0, atol=1e-9))
    return float(run["sf"][hit[0]]) if hit.size else float("nan")


def sf_features(run: Mapping) -> dict:
    """What a caption says of one S_f(a) run ``{"a", "sf", "lo", "hi"}``: the deepest
    dip below full erosion that a rise beyond both Wilson intervals follows (``dip``,
    ``rebound``: amplitudes, NaN if none), the first full erosion (``full``), the
    first amplitude above it with S_f > 0 again (``back``, from
    :mod:`roll.mapping.charts`) and the largest S_f above it (``peak``; NaN if none)."""
    from roll.mapping.charts import erosion_recovery, erosion_thresholds  # noqa: PLC0415

    a, sf = np.asarray(run["a"], float), np.asarray(run["sf"], float)
    lo, hi = np.asarray(run["lo"], float), np.asarray(run["hi"], float)
    _, full = erosion_thresholds(a, sf)
    end = int(np.flatnonzero(sf == 0.0)[0]) if np.any(sf == 0.0) else a.size
    best, dip, rebound = 0.0, float("nan"), float("nan")
    for j in range(1, end):
        i = int(np.argmin(sf[:j]))
        if lo[j] > hi[i] and sf[j] - sf[i] > best and np.any(sf[:i] > sf[i]):
            best, dip, rebound = sf[j] - sf[i], float(a[i]), float(a[j])
    back = erosion_recovery(a, sf)
    peak = float(a[end + int(np.argmax(sf[end:]))]) if np.isfinite(back) else float("nan")
    return dict(dip=dip, rebound=rebound, full=full, back=back, peak=peak)


def _sf_text(value: float) -> str:
    """S_f in a caption: 3 decimals, 4 below 0.01 (one grid point is about 0.0005)."""
    return f"{value:.4f}" if 0 < value < 0.01 else f"{value:.3f}"


def sf_curve_note(curve: Mapping) -> str:
    """One plain-text clause on a curve of :func:`sf_figure_panels` with a long-run
    twin: where S_f after N_long periods falls below the Wilson interval of the N
    run (most at which a), the dip and rebound (:func:`sf_features` of the N run,
    with the N_long values there), full erosion and where basins re-emerge above it."""
    f, run, twin = format_number, curve, curve["long"]
    n, m = run["periods"], twin["periods"]
    feat, feat_long = sf_features(run), sf_features(twin)

    def both(a):
        long = _values_at(twin, a)
        return (f"{_sf_text(_values_at(run, a))} (N = {n}) / "
                + (f"{_sf_text(long)} (N = {m})" if np.isfinite(long)
                   else f"not on the N = {m} grid"))

    def pair(key):
        return " / ".join(f"{f(x[key]) if np.isfinite(x[key]) else 'none on the grid'} (N = {k})"
                          for x, k in ((feat, n), (feat_long, m)))

    below = [(_values_at(run, a) - _values_at(twin, a), a)
             for a, lo in zip(run["a"], run["lo"]) if _values_at(twin, a) < lo]
    if below:
        a_fall = max(below)[1]
        parts = [f"after N = {m} periods S_f lies below the N = {n} Wilson interval at "
                 f"{len(below)} of {len(run['a'])} amplitudes, most at a = {f(a_fall)}: "
                 f"{both(a_fall)}"]
    else:
        parts = [f"S_f after N = {m} periods lies within the N = {n} Wilson interval at every a"]
    if np.isfinite(feat["dip"]):
        parts.append(f"dip at a = {f(feat['dip'])} to {both(feat['dip'])}, rebound at "
                     f"a = {f(feat['rebound'])} to {both(feat['rebound'])}")
    if np.isfinite(feat["full"]) or np.isfinite(feat_long["full"]):
        text = f"S_f = 0 first at a = {pair('full')}"
        if np.isfinite(feat["back"]) or np.isfinite(feat_long["back"]):
            top = feat["peak"] if np.isfinite(feat["peak"]) else feat_long["peak"]
            text += (f", S_f > 0 again above it (basins re-emerge above full erosion) from "
                     f"a = {pair('back')}, at most {both(top)} at a = {f(top)}")
        parts.append(text)
    return f"{curve['label']}: " + "; ".join(parts)


def sf_note(panels: list[dict]) -> str:
    """Plain-text sentences appended to the caption of a ``stability_fraction``
    figure, read from the data it draws (:func:`sf_curve_note` of every curve with a
    long-run twin; empty if none has one)."""
    notes = [sf_curve_note(c) for p in panels for c in p["curves"] if "long" in c]
    return ("From the data drawn: " + ". ".join(notes) + ".") if notes else ""
