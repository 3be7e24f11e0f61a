"""Confidence intervals of measured fractions (S_f, capsized fractions, capsize
probabilities): the Wilson score interval of a binomial proportion, from
:meth:`scipy.stats.binomtest` (E. B. Wilson, J. Am. Stat. Assoc. 22, 209, 1927).

Unlike the normal-approximation standard error sqrt(p (1 - p) / n), it does not
collapse to zero width at p = 0 or 1, where erosion thresholds are read.  No
numerics of roll here (the pipeline and plotting layers use it).
"""
from __future__ import annotations

import numpy as np

__all__ = ["wilson_interval"]


def wilson_interval(k, n, level: float = 0.95) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper ends of the ``level`` Wilson score interval of k / n, element
    by element (arrays of the broadcast shape of ``k`` and ``n``; NaN where n = 0)."""
    from scipy.stats import binomtest  # noqa: PLC0415 - scipy.stats is slow to import

    k, n = np.broadcast_arrays(np.asarray(k, dtype=np.int64), np.asarray(n, dtype=np.int64))
    lo = np.full(k.shape, np.nan)
    hi = np.full(k.shape, np.nan)
    for idx in np.ndindex(k.shape):
        if n[idx] > 0:
            ci = binomtest(int(k[idx]), int(n[idx])).proportion_ci(level, method="wilson")
            lo[idx], hi[idx] = ci.low, ci.high
    return lo, hi
