"""The summary table of the integrity stage (results/tables/integrity.csv): per
continuation the amplitudes where the integrity measures vanish, the Dover cliff,
the re-emergence of a safe set above full erosion, the attractor events and the
label stability; per run-length point what carries S_f.  One row per (case,
quantity), so every dataset adds rows of the same columns.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from roll.mapping.attractor_basins import KINDS

__all__ = ["SUMMARY_COLUMNS", "summary_rows", "first_zero", "reemergence", "erosion_evidence"]

SUMMARY_COLUMNS = ["case", "model", "e", "fixed", "quantity", "value", "comment"]


def first_zero(x, y) -> float:
    """The first x at which y is 0 (NaN if never)."""
    hit = np.flatnonzero(np.asarray(y) <= 0)
    return float(np.asarray(x)[hit[0]]) if hit.size else float("nan")


def reemergence(x, y) -> tuple[float, float]:
    """After the first zero of y: the first x with y > 0 again and the largest y
    beyond it ((NaN, NaN) if y never returns)."""
    x, y = np.asarray(x), np.asarray(y)
    hit = np.flatnonzero(y <= 0)
    if not hit.size:
        return float("nan"), float("nan")
    back = np.flatnonzero((y > 0) & (np.arange(y.size) > hit[0]))
    if not back.size:
        return float("nan"), float("nan")
    return float(x[back[0]]), float(y[back[0]:].max())


def _carrier(ds: xr.Dataset, k: int) -> str:
    """The attractors with a basin at index k of the parameter, largest first."""
    frac = ds.attractor_fraction.values[k]
    kinds = ds.attractor_kind.values[k]
    order = [int(g) for g in np.argsort(-frac) if frac[g] > 0]
    parts = []
    for g in order[:3]:
        kind = KINDS[int(kinds[g])]
        if kind == "periodic":
            kind = (f"period-{int(ds.attractor_period.values[k, g])}, "
                    f"{float(ds.attractor_impacts_per_period.values[k, g]):g} impacts/period")
        elif kind == "chaotic":
            kind = f"chaotic, lambda = {float(ds.attractor_lyapunov.values[k, g]):.3f}/period"
        parts.append(f"#{g + 1} {kind}: {frac[g]:.3f}")
    return "; ".join(parts) or "none"


def _continuation_rows(ds: xr.Dataset, name: str) -> list[dict]:
    par = ds.attrs["continued_parameter"]
    x = ds[par].values
    fixed = "a" if par == "nu" else "nu"
    base = {"case": name, "model": ds.attrs["model"], "e": ds.attrs["e"],
            "fixed": f"{fixed} = {ds.attrs[fixed]:g}"}
    rows = []

    def add(q, v, c=""):
        rows.append({**base, "quantity": q, "value": v, "comment": c})

    add(f"first {par} with S_f = 0 at N = {ds.attrs['periods']}", first_zero(x, ds.sf_horizon.values))
    add(f"first {par} with GIM = 0 (after {ds.attrs['periods'] + ds.attrs['settle']} periods)",
        first_zero(x, ds.gim.values))
    for j, r in enumerate(ds.radius.values):
        add(f"first {par} with IIM = 0 (r = {r:g})", first_zero(x, ds.iim.values[:, j]))
        add(f"Dover cliff of IIM (r = {r:g})", float(ds.dover_cliff.values[j]),
            f"fall {float(ds.dover_cliff_fall.values[j]):.3f} over width "
            f"{float(ds.dover_cliff_width.values[j]):.3g}")
    back, top = reemergence(x, ds.gim.values)
    k = int(np.flatnonzero(x == back)[0]) if np.isfinite(back) else -1
    add(f"re-emergence: first {par} with GIM > 0 above full erosion", back,
        f"largest GIM beyond {top:.3f}; carried by {_carrier(ds, k)}" if k >= 0 else "")
    events = [e for e in ds.attrs.get("events", "").split("; ") if e]
    for kind in ("birth", "death", "merge", "bifurcation"):
        add(f"attractor {kind}s", sum(e.startswith(kind) for e in events))
    lc = ds.label_change.values
    if np.any(np.isfinite(lc)):
        k = int(np.nanargmax(lc))
        add("largest fraction of labels changed by doubling the run", float(lc[k]),
            f"at {par} = {x[k]:g}")
    return rows


def _study_rows(ds: xr.Dataset, study: str, dim: str, quantity: str, value, comment) -> list[dict]:
    """One row per (a, ``dim``) point of a study: ``value(i, j)`` and ``comment(i, j)``."""
    base = {"case": study, "model": ds.attrs["model"], "e": ds.attrs["e"]}
    return [{**base, "fixed": f"a = {a:g}", "quantity": f"{quantity} = {int(n)}",
             "value": float(value(i, j)), "comment": comment(i, j)}
            for i, a in enumerate(ds.a.values) for j, n in enumerate(ds[dim].values)]


def _run_length_rows(ds: xr.Dataset) -> list[dict]:
    return _study_rows(
        ds, "run_length", "periods", "S_f at N", lambda i, j: ds.sf_horizon.values[i, j],
        lambda i, j: (f"labels changed at the next N: {ds.label_change.values[i, j]:.3f}; "
                      f"{ds.attractors.values[i, j]}"))


def _resolution_rows(ds: xr.Dataset) -> list[dict]:
    radii = ", ".join(f"{r:g}" for r in ds.radius.values)
    return _study_rows(
        ds, "resolution", "n", "GIM at n", lambda i, j: ds.gim.values[i, j],
        lambda i, j: (f"IIM (r = {radii}): " + ", ".join(f"{v:.3f}" for v in ds.iim.values[i, j])
                      + f"; LIM {float(ds.lim.values[i, j]):.3f}"))


def summary_rows(datasets) -> list[dict]:
    """The rows of every integrity dataset (continuations and studies)."""
    rows = []
    for ds in datasets:
        if "continued_parameter" in ds.attrs:
            par = ds.attrs["continued_parameter"]
            fixed = "a" if par == "nu" else "nu"
            name = f"{ds.attrs['model']}_{fixed}{ds.attrs[fixed]:g}_e{ds.attrs['e']:g}"
            rows += _continuation_rows(ds, name)
        elif "periods" in ds.dims:
            rows += _run_length_rows(ds)
        else:
            rows += _resolution_rows(ds)
    return rows


def erosion_evidence(ds: xr.Dataset, a_full: float) -> str:
    """One sentence for a full-erosion claim from an integrity continuation over a:
    GIM and the surviving attractors at (the nearest computed value to) ``a_full``,
    where IIM first vanishes, the Dover cliff, and what carries a re-emergence."""
    a = ds.a.values
    r = float(ds.radius.values[0])
    iim = ds.iim.values[:, 0]
    parts = [f"attractor-resolved basins ({ds.attrs['grid_n']}^2 grid, "
             f"{ds.attrs['periods'] + ds.attrs['settle']} periods)"]
    if np.isfinite(a_full):
        k = int(np.argmin(np.abs(a - a_full)))
        parts.append(f"at a = {a[k]:g} GIM = {float(ds.gim.values[k]):.3f}, IIM (r = {r:g}) = "
                     f"{iim[k]:.3f}, surviving: {_carrier(ds, k)}")
    parts.append(f"IIM first 0 at a = {first_zero(a, iim):g}, Dover cliff at a = "
                 f"{float(ds.dover_cliff.values[0]):.3g}")
    back, top = reemergence(a, ds.gim.values)
    if np.isfinite(back):
        k = int(np.flatnonzero(a == back)[0])
        parts.append(f"a safe set re-emerges at a = {back:g} (GIM up to {top:.3f}), carried by "
                     f"{_carrier(ds, k)}")
    return "; ".join(parts)
