"""Fractal basin boundaries on the basin grid: the uncertainty exponent and the
basin entropy.

The grid is that of :func:`roll.mapping.sampling.basin_grid` (axis 0 z0, axis 1
z0'); ``inside`` marks the domain H <= H_g that is integrated.

* The uncertainty exponent (McDonald, Grebogi, Ott & Yorke, Physica D 17 (1985)
  125): the fraction f(eps) of initial conditions whose outcome changes under a
  perturbation of size eps scales as f ~ eps^alpha, and the boundary's
  (box-counting) dimension is d = D - alpha with D = 2 the dimension of the plane.
  A smooth boundary has alpha = 1 (d = 1); alpha < 1 is a fractal boundary, and
  alpha near 0 means the outcome is practically unpredictable at any resolution.
  Here eps is a whole number of grid cells and the pairs are grid points, so this
  is the coarse-grained estimate of a fixed grid (eps >= one cell): structure finer
  than a cell is not seen, and an alpha below 1 says the boundary is fractal on the
  scales eps_cells spans.
* The basin entropy (Daza, Wagemakers, Georgeot, Guery-Odelin & Sanjuan, Sci. Rep.
  6 (2016) 31416): the grid is cut into boxes; each box's Gibbs entropy
  S = -sum_j p_j ln p_j over the outcome classes in it; S_b is the mean over all
  boxes and S_bb the mean over the boundary boxes (those holding more than one
  class).  The log-2 criterion: S_bb > ln 2 is sufficient for a fractal boundary
  (it is not necessary).
"""
from __future__ import annotations

import math

import numpy as np
from scipy import stats

from roll.params import ParameterError, check_range

__all__ = ["uncertainty_exponent", "basin_entropy", "LOG2"]

LOG2 = math.log(2.0)  # the threshold of the log-2 criterion


def _mask(name, m, shape=None, dtype=bool):
    m = np.asarray(m)
    ok = m.dtype == bool if dtype is bool else np.issubdtype(m.dtype, np.integer)
    if m.ndim != 2 or not ok:
        raise ParameterError(f"{name} must be a 2-d {dtype.__name__} array, got {m.dtype} "
                             f"of shape {m.shape}", name)
    if shape is not None and m.shape != tuple(shape):
        raise ParameterError(f"{name} has shape {m.shape}, expected {tuple(shape)}", name)
    return m


def _pair_fraction(safe, inside, e):
    """Fraction of the pairs of inside points e cells apart (along z0 and along
    z0') whose outcome differs; also the number of pairs."""
    differ = pairs = 0
    for axis in (0, 1):
        n = safe.shape[axis]
        a = [slice(None)] * 2
        b = [slice(None)] * 2
        a[axis], b[axis] = slice(0, n - e), slice(e, n)
        both = inside[tuple(a)] & inside[tuple(b)]
        pairs += int(np.count_nonzero(both))
        differ += int(np.count_nonzero(both & (safe[tuple(a)] != safe[tuple(b)])))
    return (differ / pairs if pairs else float("nan")), pairs


def uncertainty_exponent(safe, inside, eps_cells=(1, 2, 4, 8)) -> dict:
    """The uncertainty exponent alpha of the safe-basin boundary (McDonald et al.
    1985) on the basin grid, the coarse-grained estimate (eps >= one cell).

    ``safe`` and ``inside`` are (n, n) bool masks (outcome safe / capsized at the
    inside points).  For each eps in ``eps_cells`` (whole numbers of cells),
    f(eps) is the fraction of the pairs of inside grid points eps cells apart,
    along z0 and along z0' (both counted), whose outcomes differ.  alpha is the
    least-squares slope of log f against log eps over the eps with f > 0 (the unit
    of eps does not change the slope), its 95 % interval the t-interval of the slope
    (``scipy.stats.linregress``'s standard error, n - 2 degrees of freedom; NaN with
    fewer than three such eps).  Returns a dict: ``alpha``, ``ci`` (lo, hi),
    ``dimension`` d = 2 - alpha, ``eps_cells``, ``f``, ``pairs`` (per eps); alpha NaN
    when fewer than two eps have f > 0 (no boundary)."""
    safe = _mask("safe", safe)
    inside = _mask("inside", inside, safe.shape)
    eps = np.asarray(eps_cells)
    if eps.ndim != 1 or eps.size < 2 or not np.issubdtype(eps.dtype, np.integer) or \
            len(set(eps.tolist())) != eps.size:
        raise ParameterError("eps_cells must hold at least 2 distinct whole numbers of cells",
                             "eps_cells")
    for e in eps:
        check_range("eps_cells", int(e), 1, min(safe.shape) - 1, integer=True)
    f, pairs = zip(*(_pair_fraction(safe, inside, int(e)) for e in eps))
    f = np.array(f)
    use = np.isfinite(f) & (f > 0)
    alpha, ci = float("nan"), (float("nan"), float("nan"))
    if use.sum() >= 2:
        fit = stats.linregress(np.log(eps[use].astype(float)), np.log(f[use]))
        alpha = float(fit.slope)
        if use.sum() >= 3:
            t = stats.t.ppf(0.975, use.sum() - 2)
            ci = (alpha - t * fit.stderr, alpha + t * fit.stderr)
    return {"alpha": alpha, "ci": (float(ci[0]), float(ci[1])), "dimension": 2.0 - alpha,
            "eps_cells": eps.astype(int), "f": f, "pairs": np.array(pairs)}


def _box_entropies(labels, inside, box):
    """Gibbs entropy and class count of each box holding an inside point."""
    n0, n1 = labels.shape
    ent, ncls = [], []
    for i in range(0, n0, box):
        for j in range(0, n1, box):
            cell = labels[i:i + box, j:j + box][inside[i:i + box, j:j + box]]
            if cell.size == 0:
                continue
            _, counts = np.unique(cell, return_counts=True)
            p = counts / cell.size
            ent.append(float(-np.sum(p * np.log(p))))
            ncls.append(counts.size)
    return np.array(ent), np.array(ncls)


def _bootstrap_ci(x, n_boot, rng):
    if x.size == 0:
        return (float("nan"), float("nan"))
    means = x[rng.integers(0, x.size, (n_boot, x.size))].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return (float(lo), float(hi))


def basin_entropy(labels, inside, box=5, n_boot=1000, seed=0) -> dict:
    """The basin entropy S_b and the boundary basin entropy S_bb (Daza et al. 2016).

    ``labels`` (n, n) integer outcome per grid point (-2 outside the domain, -1
    capsized, 0 safe but unresolved, m >= 1 attractor m; each value of -1 and up is
    a class); only the ``inside`` points count.  The grid is cut into
    non-overlapping ``box`` x ``box`` boxes (those at the far edges may be smaller);
    every box holding at least one inside point (fully or partly inside) counts,
    with p_j the fraction of its inside points in class j and S = -sum p_j ln p_j.
    S_b = mean S over the boxes, S_bb = mean S over the boxes with more than one
    class.  The 95 % intervals are percentile bootstraps over boxes (``n_boot``
    resamples, ``numpy.random.default_rng(seed)``).  Returns a dict: ``S_b``,
    ``S_b_ci``, ``S_bb``, ``S_bb_ci``, ``n_boxes``, ``n_boundary_boxes``,
    ``log2_criterion`` (S_bb > ln 2: sufficient for a fractal boundary); S_bb NaN
    when no box holds two classes."""
    labels = _mask("labels", labels, dtype=int)
    inside = _mask("inside", inside, labels.shape)
    if not inside.any():
        raise ParameterError("inside holds no grid point", "inside")
    if np.any(labels[inside] < -1):
        raise ParameterError("labels must be >= -1 at the inside points", "labels")
    box = check_range("box", box, 2, min(labels.shape), integer=True)
    n_boot = check_range("n_boot", n_boot, 10, 10**6, integer=True)
    seed = check_range("seed", seed, 0, 2**32 - 1, integer=True)
    ent, ncls = _box_entropies(labels, inside, box)
    bnd = ent[ncls > 1]
    rng = np.random.default_rng(seed)
    s_bb = float(bnd.mean()) if bnd.size else float("nan")
    return {"S_b": float(ent.mean()), "S_b_ci": _bootstrap_ci(ent, n_boot, rng),
            "S_bb": s_bb, "S_bb_ci": _bootstrap_ci(bnd, n_boot, rng),
            "n_boxes": int(ent.size), "n_boundary_boxes": int(bnd.size),
            "log2_criterion": bool(s_bb > LOG2)}
