"""How the figures of the integrity stage name and colour attractors (issue 18).

One global attractor id (the numbering of :func:`roll.mapping.profiles.integrity_sweep`
along the continuation) has one colour (:func:`attractor_colour`) and one legend
text (:func:`attractor_text`) in every figure of :mod:`roll.plots.integrity`;
capsize is white and the outside of the grazing orbit light grey.  Also here: the
model names, the attractor kinds of a dataset, the continuation's events
(:func:`parse_events`) and the run-length study's "attractors" text as legend text
(:func:`carried_text`).
"""
from __future__ import annotations

import re
import textwrap
from collections.abc import Sequence

import numpy as np
import xarray as xr

from roll.plots import style

__all__ = ["PALETTE", "CAPSIZE_FACE", "OUTSIDE_FACE", "BOUNDED_KINDS", "attractor_colour",
           "attractor_marker", "attractor_hatch", "MARKERS", "HATCHES",
           "model_name", "kind_names", "impacts_text", "describe", "wrap_text",
           "attractor_text", "parse_events", "present_ids", "carried_text"]

#: Colours of the global attractor ids 1, 2, ... (cycling after the last): the
#: Okabe-Ito colours first, then distinct darker and paler tones; no white, no
#: light grey (capsize and the outside of the grazing orbit).
PALETTE: list[str] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
    "#882255", "#117733", "#332288", "#999933", "#AA4499", "#44AA99", "#661100",
    "#6699CC", "#DDCC77", "#000000", "#88CCEE", "#EE8866", "#AAAA00",
]
CAPSIZE_FACE = "white"
OUTSIDE_FACE = "0.86"
#: The attractor kinds that are attractors in the strict sense (continued, drawn).
BOUNDED_KINDS = ("periodic", "chaotic")
_EVENT = re.compile(r"(birth|death|merge|bifurcation) of (\d+)(?: into (\d+))? at \S+ = "
                    r"([-+0-9.eE]+)")
_LAMBDA = re.compile(r"λ\s*=\s*([-+0-9.eE]+)")
_PERIODIC = re.compile(r"period-(\d+), ([0-9.eE+-]+) impacts?/period")


def attractor_colour(gid: int) -> str:
    """The colour of global attractor id ``gid`` (>= 1) in every figure of
    :mod:`roll.plots.integrity` (:data:`PALETTE`, cycling); -1 (capsized) white,
    -2 (outside the grazing orbit) light grey."""
    gid = int(gid)
    if gid < 1:
        return CAPSIZE_FACE if gid == -1 else OUTSIDE_FACE
    return PALETTE[(gid - 1) % len(PALETTE)]


#: Markers (continuation diagram) and hatches (basin shares) of the successive passes
#: through :data:`PALETTE`, so ids that share a colour (1 and 21, ...) still differ.
MARKERS = ("o", "s", "D", "^", "v")
HATCHES = ("", "////", "....", "xxxx", "\\\\")


def attractor_marker(gid: int) -> str:
    """The marker of global attractor id ``gid`` (>= 1): "o" for ids 1-20, then "s", ..."""
    return MARKERS[((max(int(gid), 1) - 1) // len(PALETTE)) % len(MARKERS)]


def attractor_hatch(gid: int) -> str:
    """The hatch of global attractor id ``gid`` in filled areas: none for ids 1-20, then
    one hatch per further pass through the palette."""
    return HATCHES[((max(int(gid), 1) - 1) // len(PALETTE)) % len(HATCHES)]


def model_name(ds: xr.Dataset, with_e: bool = False) -> str:
    """The thesis's name of the model of ``ds`` ("elastic", "Model 1", "Model 2",
    "R.K.", "equivalent damping"), optionally with its restitution."""
    model = str(ds.attrs.get("model", "?"))
    name = style.MODEL_NAMES.get(model, model)
    if with_e and "e" in ds.attrs:
        name += f" ($e = {float(ds.attrs['e']):g}$)"
    return name


def kind_names(ds: xr.Dataset) -> dict[int, str]:
    """Flag value -> meaning of ``ds.attractor_kind`` (-1 "absent", 0 "periodic", ...)."""
    at = ds["attractor_kind"].attrs
    values = np.atleast_1d(at["flag_values"]).tolist()
    return dict(zip((int(v) for v in values), str(at["flag_meanings"]).split()))


def impacts_text(ipp: float, period: int) -> str:
    """"2 impacts/period", "1 impact/3 periods" or "no impacts" for ``ipp``
    impacts per forcing period of a period-``period`` orbit."""
    if not np.isfinite(ipp):
        return ""
    if period <= 1:
        if round(ipp, 3) == 0:
            return "no impacts"
        return f"{ipp:.3g} impact{'s' if round(ipp, 3) != 1 else ''}/period"
    n = int(round(ipp * period))
    if n == 0:
        return "no impacts"
    return f"{n} impact{'s' if n != 1 else ''}/{period} periods"


def describe(kind: str, period: int, ipp: float, lyap: float, short: bool = False) -> str:
    """One attractor state as text: "period-2, 1 impact/2 periods", "chaotic,
    $\\lambda = 0.25$, 0.3 impacts/period", "unsettled (...)", "transient (...)";
    ``short``: the kind alone for chaotic, unsettled and transient."""
    if kind == "periodic":
        return f"period-{period}, {impacts_text(ipp, period)}"
    if kind == "chaotic":
        if short:
            return "chaotic"
        lam = f"$\\lambda = {lyap:.2f}$" if np.isfinite(lyap) else "$\\lambda > 0$"
        return f"chaotic, {lam}, {impacts_text(ipp, 1)}"
    if kind == "unsettled":
        return "unsettled" if short else "unsettled (not periodic, $\\lambda \\leq 0$)"
    if kind == "transient":
        return "transient" if short else "transient (capsizes later)"
    return kind


def wrap_text(text: str, width: int | None) -> str:
    """``text`` wrapped at about ``width`` characters (None: not wrapped), never
    inside math and never between a number and its "impacts" or "share"."""
    if not width:
        return text
    parts = re.split(r"(\$[^$]*\$)", text)
    protected = "".join(p.replace(" ", "\x00") if p.startswith("$") else p for p in parts)
    protected = re.sub(r"(\S) (impacts?/)", "\\1\x00\\2", protected)  # "2 impacts/..." whole
    protected = re.sub(r"share (\S)", "share\x00\\1", protected)
    protected = re.sub(r"/(\d+) periods", "/\\1\x00periods", protected)
    lines = textwrap.wrap(protected, width, break_long_words=False, break_on_hyphens=False)
    return "\n".join(lines).replace("\x00", " ")


def attractor_text(ds: xr.Dataset, gid: int, width: int | None = None) -> str:
    """Legend text of global attractor ``gid``: its kind, period and impacts
    ("3: period-2, 1 impact/2 periods"; chaotic: its Lyapunov exponent, read where
    its basin share is largest).  Where the kind or period changes along the
    continuation, the states in parameter order ("1: period-1, no impacts ->
    chaotic -> period-6, 2 impacts/6 periods"; more than four: the first two, "...",
    the last).  ``width``: wrapped at about that many characters."""
    names = kind_names(ds)
    row = ds.sel(attractor_id=gid)
    kinds = row["attractor_kind"].values.astype(int)
    periods = row["attractor_period"].values.astype(int)
    ipp = row["attractor_impacts_per_period"].values
    lyap = row["attractor_lyapunov"].values
    present = np.flatnonzero(kinds >= 0)
    if present.size == 0:
        return f"{gid}: absent"
    runs: list = []
    for j in present:
        if not runs or runs[-1][0] != (kinds[j], periods[j]):
            runs.append(((kinds[j], periods[j]), j))
    if len(runs) == 1:
        frac = np.nan_to_num(row["attractor_fraction"].values[present], nan=-1.0)
        k = int(present[np.argmax(frac)])
        text = describe(names.get(int(kinds[k]), "?"), int(periods[k]), float(ipp[k]),
                        float(lyap[k]))
    else:
        parts = [describe(names.get(int(kd), "?"), int(pd), float(ipp[j]), np.nan, short=True)
                 for (kd, pd), j in runs]
        if len(parts) > 4:
            parts = parts[:2] + ["\u2026"] + parts[-1:]
        text = " \u2192 ".join(parts)
    return wrap_text(f"{gid}: {text}", width)


def parse_events(text: str) -> list[dict]:
    """The events of a dataset's ``events`` attribute: ``[{"kind", "attractor",
    "into", "value"}]`` (``into`` -1 unless a merge)."""
    out = []
    for m in _EVENT.finditer(str(text or "")):
        out.append({"kind": m.group(1), "attractor": int(m.group(2)),
                    "into": int(m.group(3)) if m.group(3) else -1, "value": float(m.group(4))})
    return out


def present_ids(ds: xr.Dataset, kinds: Sequence[str] | None = None) -> list[int]:
    """The global ids present at some parameter value of ``ds`` (of the given
    kinds, e.g. ("periodic", "chaotic"); default any)."""
    names = kind_names(ds)
    codes = [c for c, n in names.items() if c >= 0 and (kinds is None or n in kinds)]
    k = ds["attractor_kind"].values
    ids = ds["attractor_id"].values
    return [int(g) for j, g in enumerate(ids) if np.isin(k[:, j], codes).any()]


def carried_text(text: str, top: int = 2) -> str:
    """The ``attractors`` text of a run-length point (the library's "period-3,
    0.666667 impacts/period 0.490; ..."), as legend text: the ``top`` largest
    basins, "period-3, 2 impacts/3 periods, share 0.490"."""
    parts = []
    for piece in [p.strip() for p in str(text).split(";") if p.strip()][:top]:
        desc, _, share = piece.rpartition(" ")
        if not desc:
            desc, share = piece, ""
        desc = _LAMBDA.sub(lambda m: f"$\\lambda = {float(m.group(1)):.2f}$", desc)
        desc = desc.replace("λ ≤ 0", r"$\lambda \leq 0$").replace("λ", r"$\lambda$")
        desc = _PERIODIC.sub(lambda m: f"period-{m.group(1)}, "
                             + impacts_text(float(m.group(2)), int(m.group(1))), desc)
        parts.append(f"{desc}, share {share}" if share else desc)
    return "; ".join(parts) or "none"
