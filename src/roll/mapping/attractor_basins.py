"""Attractor-resolved basins: every initial condition of the basin grid labelled by
the attractor it reaches, periodic or chaotic, with capsize as the attractor at
infinity (issue 18; Attractors.jl's ``AttractorsViaFeaturizing`` in spirit).

Method, for one parameter point:

1. Integrate every inside grid point (:func:`roll.mapping.sampling.basin_grid`),
   plus optional *seeds* (points of attractors known at a neighbouring parameter,
   used by the continuation), for ``periods + settle`` forcing periods with the
   lane kernel, keeping the last ``window`` stroboscopic samples.  A capsize at
   any time is the attractor at infinity; S_f at the thesis's horizon
   (``periods``) is read from the capsize times of the same run.
2. Periodic attractors: the window recurrence test and the representative point
   of :func:`roll.mapping.attractors.label_attractors` (period <= 32, impacts
   per period) at an absolute tolerance of ``match_tol / 2`` (the lightly damped
   orbits contract by only a few per cent a period, so a run of a few hundred
   periods leaves a residual transient of 1e-3; the recurrence must accept it);
   each attractor keeps its cycle points.
3. The safe trajectories that are not periodic in the window are grouped by
   their features over the window (mean and standard deviation of q and q',
   impacts per period): two trajectories are one group when their means differ
   by less than half the larger spread plus ``feature_tol`` and their spreads
   by less than a factor 2.  For one member per group the largest Lyapunov
   exponent is computed (Benettin, :func:`roll.analysis.lyapunov.lyapunov`, from
   the member's final state, ``lyap_periods`` periods): the group is a
   *chaotic* attractor when the exponent and the exponents of both halves of
   the run exceed ``lyap_min`` per period; it is a *transient* when the member
   capsizes during that run (a chaotic transient, not an attractor: the run was
   too short to see the capsize), else it is *unsettled* (a long transient or a
   quasi-periodic motion: the run is too short to say).
4. Attractors whose points lie within ``match_tol`` (point-set distance) of an
   attractor with a larger basin are merged into it: a slowly contracting
   transient about a fixed point passes the recurrence test at the period at
   which its strobes come round (7 or 8 periods at nu = 0.88, zeta = 0.01).
   Non-periodic groups of one kind whose clouds lie within ``CLOUD_MERGE`` (0.25)
   times the larger cloud's spread are one attractor (step 3's features of a
   64-sample window split an intermittent chaotic attractor).
5. Optionally (``check_doubling``) every safe trajectory is continued for another
   ``periods + settle`` periods and labelled again; the fraction of inside
   points whose attractor changes (matched by point-set distance, capsize
   included) is returned: the labels are converged when it is small.

Attractors are numbered by decreasing basin share; an attractor reached only
from seeds has share 0 (its basin is below the grid's resolution).
Coordinates of attractor points are physical (q, q'); the grid is
(z0, z0') = (q0 - q_i, q0').
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from roll.analysis.lyapunov import lyapunov
from roll.integrate.batch import run_batch
from roll.mapping.attractors import label_attractors
from roll.mapping.sampling import basin_grid
from roll.params import Numerics, ParameterError, RollParams, check_periods, check_range

__all__ = ["KINDS", "KIND_PERIODIC", "KIND_CHAOTIC", "KIND_UNSETTLED", "KIND_TRANSIENT", "Attractor",
           "AttractorBasin", "find_attractors", "default_window", "point_set_distance", "max_points"]

KINDS = ("periodic", "chaotic", "unsettled", "transient")
KIND_PERIODIC, KIND_CHAOTIC, KIND_UNSETTLED, KIND_TRANSIENT = 0, 1, 2, 3
MAX_POINTS = 64  # points kept per attractor (a cycle of period <= 32, or a cloud sample)
CLOUD_MERGE = 0.25  # two clouds of one kind closer than this x their spread are one attractor


def default_window(periods: int, settle: int) -> int:
    """The attractor window for a run of ``periods + settle`` periods when none is
    given: its last quarter, between 2 and :data:`MAX_POINTS` samples (so the window
    never reaches back into the transient at the start)."""
    return min(MAX_POINTS, max(2, (periods + settle) // 4 + 1))


def max_points() -> int:
    """The number of stroboscopic points kept per attractor."""
    return MAX_POINTS


@dataclass
class Attractor:
    """One attractor: kind (index into :data:`KINDS`), period (0 unless periodic),
    impacts per period, its stroboscopic points (k, 2) in (q, q'), the largest
    Lyapunov exponent per period (NaN where not computed), and the number of grid
    points in its basin."""

    kind: int
    period: int
    impacts_per_period: float
    points: np.ndarray
    lyapunov: float = float("nan")
    count: int = 0
    from_seed: bool = False

    def describe(self) -> str:
        """A short legend text: "period-2, 1 impact/period" or "chaotic (lambda = 0.05)"."""
        if self.kind == KIND_PERIODIC:
            imp = self.impacts_per_period
            return f"period-{self.period}, {imp:g} impact{'s' if imp != 1 else ''}/period"
        if self.kind == KIND_CHAOTIC:
            return f"chaotic (λ = {self.lyapunov:.3f}/period)"
        if self.kind == KIND_TRANSIENT:
            return "transient (capsizes later)"
        return "unsettled (not periodic, λ ≤ 0)"


@dataclass
class AttractorBasin:
    """Outcome of :func:`find_attractors` on a grid: ``labels`` (n, n) with -2 outside
    the grazing orbit, -1 capsized, m >= 1 the attractor ``attractors[m - 1]``;
    ``sf_horizon`` the stability fraction at the thesis horizon ``periods``,
    ``sf_total`` at the end of the run, ``label_change`` the fraction of inside
    points whose label changed when the run was doubled (NaN if not checked)."""

    z0: np.ndarray
    dz0: np.ndarray
    inside: np.ndarray
    labels: np.ndarray
    attractors: list[Attractor]
    sf_horizon: float
    sf_total: float
    label_change: float = float("nan")
    seed_labels: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))

    @property
    def safe(self) -> np.ndarray:
        """Safe mask (inside and not capsized at the end of the run)."""
        return self.labels >= 0


def point_set_distance(p: np.ndarray, r: np.ndarray) -> float:
    """Symmetric mean nearest-point distance between two point sets (k, 2) and
    (l, 2): the average, over both sets, of each point's distance to the other
    set.  Zero for equal sets whatever the order of the points (so a cycle's
    starting point does not matter)."""
    p = np.asarray(p, float)[np.all(np.isfinite(p), axis=1)]
    r = np.asarray(r, float)[np.all(np.isfinite(r), axis=1)]
    if not len(p) or not len(r):
        return float("inf")
    d = np.hypot(p[:, None, 0] - r[None, :, 0], p[:, None, 1] - r[None, :, 1])
    return 0.5 * (float(d.min(axis=1).mean()) + float(d.min(axis=0).mean()))


def _features(strobe: np.ndarray, impacts: np.ndarray, span: int) -> np.ndarray:
    return np.column_stack([strobe[:, :, 0].mean(1), strobe[:, :, 1].mean(1),
                            strobe[:, :, 0].std(1), strobe[:, :, 1].std(1), impacts / span])


def _group(feat: np.ndarray, tol: float) -> np.ndarray:
    """Greedy grouping of feature rows (module docstring, step 3)."""
    group = np.full(len(feat), -1, np.int64)
    heads: list[int] = []
    for i, f in enumerate(feat):
        for g, h in enumerate(heads):
            r = feat[h]
            spread = 0.5 * np.maximum(f[2:4], r[2:4]) + tol
            ratio_ok = np.all((np.minimum(f[2:4], r[2:4]) * 2.0 + tol >= np.maximum(f[2:4], r[2:4])))
            if np.all(np.abs(f[:2] - r[:2]) <= spread) and ratio_ok and abs(f[4] - r[4]) <= 0.25:
                group[i] = g
                break
        else:
            heads.append(i)
            group[i] = len(heads) - 1
    return group


def _label(params, res, safe, window, numerics, lyap_periods, lyap_min, feature_tol,
           merge_tol):
    """Attractors and per-trajectory attractor index (0-based, -1 capsized)."""
    span = max(window - 1, 1)
    lab, _, _, table = label_attractors(res.strobe, res.impacts_window, safe,
                                        abs_tol=0.5 * merge_tol, match_tol=merge_tol)
    out = np.full(len(safe), -1, np.int64)
    atts: list[Attractor] = []
    for m in range(len(table.count)):
        members = np.flatnonzero(lab == m + 1)
        k = int(table.period[m])
        atts.append(Attractor(KIND_PERIODIC, k, float(table.impacts_per_period[m]),
                              res.strobe[members[0], -k:].copy()))
        out[members] = len(atts) - 1
    loose = np.flatnonzero(safe & (lab == 0))
    if loose.size:
        feat = _features(res.strobe[loose], res.impacts_window[loose], span)
        group = _group(feat, feature_tol)
        for g in range(int(group.max()) + 1):
            members = loose[group == g]
            med = np.median(feat[group == g], axis=0)
            rep = members[int(np.argmin(np.abs(feat[group == g] - med).sum(axis=1)))]
            q, dq = res.final[rep]
            lyap = lyapunov(params, float(max(q, params.qi)), float(dq), lyap_periods, numerics)
            chaotic = (lyap["status"] == 0 and lyap["lyapunov"] > lyap_min
                       and lyap["first_half"] > lyap_min and lyap["second_half"] > lyap_min)
            cloud = res.strobe[rep, -MAX_POINTS:].copy()
            kind = (KIND_CHAOTIC if chaotic else
                    KIND_TRANSIENT if lyap["status"] != 0 else KIND_UNSETTLED)
            atts.append(Attractor(kind, 0,
                                  float(np.mean(feat[group == g, 4])), cloud,
                                  float(lyap["lyapunov"])))
            out[members] = len(atts) - 1
    return _merge(out, atts, merge_tol)


def _spread(att: Attractor) -> float:
    """Size of an attractor's point cloud: the norm of its standard deviations."""
    return float(np.hypot(*np.nanstd(att.points, axis=0)))


def _merge(out: np.ndarray, atts: list[Attractor], tol: float):
    """Merge every attractor whose points lie within ``tol`` (point-set distance)
    of an attractor with a larger basin: a slowly contracting transient about a
    fixed point passes the recurrence test at some period k (its k strobes circle
    the point) but is the same attractor.  Two non-periodic groups of one kind
    merge when their clouds lie within :data:`CLOUD_MERGE` times the larger spread:
    an intermittent chaotic attractor sampled by 64 strobes can fall into two
    feature groups (at nu = 0.88, a = 0.13 the spreads of q' differ by 2.4x in
    64-sample windows and agree within 10 % over 500 samples)."""
    counts = np.bincount(out[out >= 0], minlength=len(atts))
    order = sorted(range(len(atts)), key=lambda m: (-counts[m], atts[m].period))
    kept: list[int] = []
    target = np.arange(len(atts))
    for m in order:
        for k in kept:
            d = point_set_distance(atts[m].points, atts[k].points)
            if d <= tol or (atts[m].kind == atts[k].kind != KIND_PERIODIC
                            and d <= CLOUD_MERGE * max(_spread(atts[m]), _spread(atts[k]))):
                target[m] = k
                break
        else:
            kept.append(m)
    new_index = {m: i for i, m in enumerate(sorted(kept))}
    lut = np.array([new_index[target[m]] for m in range(len(atts))] + [-1], np.int64)
    return np.where(out >= 0, lut[np.clip(out, 0, None)], -1), [atts[m] for m in sorted(kept)]


def _match(old: list[Attractor], new: list[Attractor], tol: float) -> np.ndarray:
    """For each old attractor the index of the nearest new one of the same kind
    within ``tol`` (point-set distance), else -1."""
    idx = np.full(len(old), -1, np.int64)
    for i, a in enumerate(old):
        best, dist = -1, tol
        for j, b in enumerate(new):
            if a.kind == b.kind and a.period == b.period:
                d = point_set_distance(a.points, b.points)
                if d <= dist:
                    best, dist = j, d
        idx[i] = best
    return idx


def find_attractors(params: RollParams, n: int, periods: int, settle: int,
                    numerics: Numerics = Numerics(), threads: int = 1, window: int = 64,
                    seeds: np.ndarray | None = None, check_doubling: bool = False,
                    lyap_periods: int = 200, lyap_min: float = 0.01,
                    feature_tol: float = 1e-2, match_tol: float = 2e-2,
                    progress=None) -> AttractorBasin:
    """The attractor-resolved basin of ``params`` on the n x n grid (module
    docstring).  ``seeds`` (k, 2) physical points (q, q') are integrated beside
    the grid; their labels are returned in ``seed_labels`` and the attractors only
    they reach are added with ``count`` 0 and ``from_seed`` set."""
    periods = check_periods("periods", periods, 1)
    settle = check_periods("settle", settle, 0)
    window = check_periods("window", window, 2, MAX_POINTS + 1)
    if window > periods + settle + 1:
        raise ParameterError(f"window = {window} is out of range: allowed [2, periods + settle + 1 = "
                             f"{periods + settle + 1}]", "window")
    lyap_periods = check_periods("lyap_periods", lyap_periods, 2)
    check_range("lyap_min", lyap_min, 0.0, 1.0)
    check_range("match_tol", match_tol, 0.0, 1.0, lo_open=True)
    z0, dz0, inside = basin_grid(params, n)
    iz, iv = np.nonzero(inside)
    q0, dq0 = z0[iz] + params.qi, dz0[iv]
    seeds = np.zeros((0, 2)) if seeds is None else np.asarray(seeds, float).reshape(-1, 2)
    seeds = seeds[np.all(np.isfinite(seeds), axis=1)]
    seeds = seeds[(seeds[:, 0] >= params.qi) & (seeds[:, 0] < params.q_capsize)]
    n_grid = q0.size
    q_all = np.concatenate([q0, seeds[:, 0]])
    dq_all = np.concatenate([dq0, seeds[:, 1]])
    total = periods + settle
    res = run_batch(params, q_all, dq_all, total, numerics, threads, keep_periods=window,
                    progress=progress)
    horizon = periods * 2.0 * np.pi / params.nu
    cap_h = res.capsized[:n_grid] & (res.tau_end[:n_grid] <= horizon * (1 + 1e-12))
    safe = res.status == 0
    idx, atts = _label(params, res, safe, window, numerics, lyap_periods, lyap_min, feature_tol,
                       match_tol)
    change = float("nan")
    if check_doubling:
        s_idx = np.flatnonzero(safe[:n_grid])
        res2 = run_batch(params, np.maximum(res.final[s_idx, 0], params.qi), res.final[s_idx, 1],
                         total, numerics, threads, keep_periods=window)
        idx2, atts2 = _label(params, res2, res2.status == 0, window, numerics, lyap_periods,
                             lyap_min, feature_tol, match_tol)
        mapping = _match(atts, atts2, match_tol)
        before = idx[s_idx]
        after = idx2
        same = (after >= 0) & (mapping[before] == after)
        change = float(np.sum(~same)) / max(n_grid, 1)
    counts = np.bincount(idx[:n_grid][idx[:n_grid] >= 0], minlength=len(atts))
    for m, a in enumerate(atts):
        a.count = int(counts[m])
        a.from_seed = a.count == 0
    order = sorted(range(len(atts)), key=lambda m: (-atts[m].count, atts[m].kind, atts[m].period,
                                                    float(np.nanmin(atts[m].points[:, 0]))))
    rank = np.full(len(atts) + 1, -1, np.int64)
    for new, m in enumerate(order):
        rank[m] = new + 1
    ids = np.where(idx >= 0, rank[idx], -1).astype(np.int32)
    labels = np.full(inside.shape, -2, np.int32)
    labels[iz, iv] = ids[:n_grid]
    n_inside = max(n_grid, 1)
    return AttractorBasin(z0, dz0, inside, labels, [atts[m] for m in order],
                          sf_horizon=1.0 - float(cap_h.sum()) / n_inside,
                          sf_total=float(safe[:n_grid].sum()) / n_inside,
                          label_change=change, seed_labels=ids[n_grid:])
