"""Convergence of the attractor-resolved basins and integrity measures (issue 18):
against the run length N (S_f at N, the attractor shares, and the fraction of
labels that change between consecutive N) and against the grid resolution n
(GIM, IIM, LIM at n = 51, 101, 201, ...).

Both studies label the grid with :func:`roll.mapping.attractor_basins.find_attractors`
(``periods`` = N, ``settle`` further periods, no seeds) and measure with
:mod:`roll.mapping.integrity`; every (a, N) or (a, n) point is independent.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from roll.io import var_attrs
from roll.mapping.attractor_basins import (KIND_CHAOTIC, KIND_PERIODIC, KINDS, find_attractors,
                                           point_set_distance)
from roll.mapping.profiles import attractor_measures
from roll.params import Numerics, ParameterError, RollParams

__all__ = ["run_length_study", "resolution_study", "dominant_attractor", "STUDIES"]

BOUNDED = (KIND_PERIODIC, KIND_CHAOTIC)
N_TOP = 3  # attractors described per point


def dominant_attractor(basin) -> tuple[str, float, int]:
    """(description, basin share, index) of the bounded attractor with the largest
    basin, ("none", 0, -1) without one."""
    n_inside = max(int(basin.inside.sum()), 1)
    for m, att in enumerate(basin.attractors):
        if att.kind in BOUNDED and att.count > 0:
            return att.describe(), att.count / n_inside, m
    return "none", 0.0, -1


def _measures(params, basin, radii):
    m = attractor_measures(params, basin, radii)
    return m["gim"], m["iim"], m["lim_main"]


def _check_list(name, values, lo, hi):
    values = [int(v) for v in values]
    if not values or any(v < lo or v > hi for v in values) or sorted(set(values)) != values:
        raise ParameterError(f"{name} = {values} is out of range: allowed increasing integers "
                             f"in [{lo}, {hi}]", name)
    return values


def run_length_study(params: RollParams, a_values, n: int, periods, settle: int,
                     numerics: Numerics = Numerics(), threads: int = 1, window: int = 64,
                     radii=(0.02, 0.05)) -> xr.Dataset:
    """S_f, GIM, IIM, LIM and the attractor shares at every (a, N) with N in
    ``periods`` (each run N + ``settle`` periods); ``label_change`` is the fraction
    of inside points whose attractor differs from the next longer N (matched by
    point-set distance; the last N: NaN)."""
    periods = _check_list("periods", periods, 1, 1_000_000)
    a_values = np.asarray(a_values, float).ravel()
    shape = (a_values.size, len(periods))
    out = {k: np.full(shape, np.nan) for k in ("sf", "gim", "lim", "share", "change")}
    iim = np.full(shape + (len(radii),), np.nan)
    desc = np.full(shape, "", dtype=object)
    n_att = np.zeros(shape, np.int32)
    for i, a in enumerate(a_values):
        p = params.replace(a=float(a))
        basins = [find_attractors(p, n, N, settle, numerics, threads, window) for N in periods]
        for j, b in enumerate(basins):
            out["sf"][i, j] = b.sf_horizon
            out["gim"][i, j], iim[i, j], out["lim"][i, j] = _measures(p, b, radii)
            d, share, _ = dominant_attractor(b)
            desc[i, j] = "; ".join(f"{x.describe()} {x.count / max(int(b.inside.sum()), 1):.3f}"
                                   for x in b.attractors[:N_TOP] if x.count > 0) or "none"
            out["share"][i, j] = share
            n_att[i, j] = sum(1 for x in b.attractors if x.kind in BOUNDED)
            if j + 1 < len(basins):
                out["change"][i, j] = _label_change(b, basins[j + 1])
    dims = ("a", "periods")
    return xr.Dataset(
        {
            "sf_horizon": (dims, out["sf"], var_attrs("1", "stability fraction S_f at N periods")),
            "gim": (dims, out["gim"], var_attrs("1", "GIM after N + settle periods")),
            "iim": (dims + ("radius",), iim, var_attrs("1", "integral integrity measure IIM")),
            "lim": (dims, out["lim"], var_attrs("1", "LIM of the largest bounded attractor, normalised")),
            "dominant_share": (dims, out["share"], var_attrs("1", "basin share of the largest bounded attractor")),
            "n_bounded": (dims, n_att, var_attrs("1", "number of periodic or chaotic attractors found")),
            "label_change": (dims, out["change"], var_attrs(
                "1", "fraction of inside points whose attractor differs at the next longer N")),
            "attractors": (dims, desc.astype(str), var_attrs("1", "largest basins: kind and share")),
        },
        coords={"a": ("a", a_values, var_attrs("1", "excitation amplitude a")),
                "periods": ("periods", np.array(periods), var_attrs("1", "run length N (forcing periods)")),
                "radius": ("radius", np.asarray(radii, float), var_attrs("1", "IIM opening radius"))},
        attrs={**{k: v for k, v in params.as_dict().items() if k != "a"}, "grid_n": n,
               "settle": settle, "attractor_window": window, "kinds": " ".join(KINDS),
               "title": f"run-length convergence of the attractor basins, model {params.model}"},
    )


def _label_change(b1, b2, tol: float = 0.05) -> float:
    """Fraction of inside points whose attractor in ``b1`` is not the one in ``b2``."""
    m1, m2 = b1.labels[b1.inside], b2.labels[b2.inside]
    same = (m1 < 0) & (m2 < 0)
    for i, a in enumerate(b1.attractors):
        best, dist = -1, tol
        for j, c in enumerate(b2.attractors):
            d = point_set_distance(a.points, c.points)
            if a.kind == c.kind and d <= dist:
                best, dist = j, d
        if best >= 0:
            same |= (m1 == i + 1) & (m2 == best + 1)
    return float(np.mean(~same)) if m1.size else float("nan")


def resolution_study(params: RollParams, a_values, n_values, periods: int, settle: int,
                     numerics: Numerics = Numerics(), threads: int = 1, window: int = 64,
                     radii=(0.02, 0.05)) -> xr.Dataset:
    """GIM, IIM (each radius) and LIM at every (a, n) with n in ``n_values``."""
    n_values = _check_list("n", n_values, 3, 4001)
    a_values = np.asarray(a_values, float).ravel()
    shape = (a_values.size, len(n_values))
    gim, lim = np.full(shape, np.nan), np.full(shape, np.nan)
    iim = np.full(shape + (len(radii),), np.nan)
    for i, a in enumerate(a_values):
        p = params.replace(a=float(a))
        for j, n in enumerate(n_values):
            b = find_attractors(p, n, periods, settle, numerics, threads, window)
            gim[i, j], iim[i, j], lim[i, j] = _measures(p, b, radii)
    dims = ("a", "n")
    return xr.Dataset(
        {"gim": (dims, gim, var_attrs("1", "GIM (= S_f after periods + settle)")),
         "iim": (dims + ("radius",), iim, var_attrs("1", "integral integrity measure IIM")),
         "lim": (dims, lim, var_attrs("1", "LIM of the largest bounded attractor, normalised"))},
        coords={"a": ("a", a_values, var_attrs("1", "excitation amplitude a")),
                "n": ("n", np.array(n_values), var_attrs("1", "grid points per axis")),
                "radius": ("radius", np.asarray(radii, float), var_attrs("1", "IIM opening radius"))},
        attrs={**{k: v for k, v in params.as_dict().items() if k != "a"}, "periods": periods,
               "settle": settle, "attractor_window": window,
               "title": f"grid-resolution dependence of the integrity measures, model {params.model}"},
    )


#: The studies by config name (rule integrity_study).
STUDIES = {"run_length": run_length_study, "resolution": resolution_study}
