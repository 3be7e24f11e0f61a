"""Attractor labels from stroboscopic samples (a featuriser in the Attractors.jl sense).

For each safe trajectory the last K stroboscopic samples x_j = (q, q')(jT) are
tested for recurrence x_j = x_{j-k}, k = 1 .. k_max in increasing order, at a
tolerance ``tol = max(abs_tol, rel_tol * extent)`` where ``extent`` is the size of
the sampled set; the smallest k that passes over the whole window is the period
(:func:`roll.analysis.periods.window_periods`).
A periodic trajectory is represented by the cycle point with the smallest q
(a canonical choice), its period and its impacts per period; trajectories with
the same period, impact count and representative point (to ``match_tol``) are
one attractor.  Trajectories with no recurrence in the window are labelled
``unresolved`` (quasi-periodic, chaotic or not yet settled: the regime
classifier decides which).  Labels are therefore *conditional on the window*:
the thesis's lightly damped orbits contract by only 0.03-0.11 per period, so a
short run leaves a residual transient, which the tolerance must exceed.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roll.analysis.periods import window_periods

__all__ = ["LABEL_OUTSIDE", "LABEL_CAPSIZED", "LABEL_UNRESOLVED", "AttractorTable",
           "label_attractors"]

LABEL_OUTSIDE = -2
LABEL_CAPSIZED = -1
LABEL_UNRESOLVED = 0


@dataclass
class AttractorTable:
    """The distinct periodic attractors found by :func:`label_attractors` (label m + 1
    is row m)."""

    period: np.ndarray  # (M,) int
    impacts_per_period: np.ndarray  # (M,) float
    q: np.ndarray  # (M,) representative stroboscopic point
    dq: np.ndarray
    count: np.ndarray  # (M,) number of initial conditions in the basin


def label_attractors(strobe: np.ndarray, impacts_window: np.ndarray, safe: np.ndarray,
                     k_max: int = 32, rel_tol: float = 1e-3, abs_tol: float = 1e-4,
                     match_tol: float = 1e-2):
    """Label every trajectory: >= 1 attractor index, 0 unresolved, -1 capsized.

    ``strobe`` is (n, K, 2), ``impacts_window`` the impacts over the K - 1 periods
    between the first and last sample.  Returns (labels, period, impacts_per_period,
    AttractorTable).
    """
    n, K, _ = strobe.shape
    labels = np.full(n, LABEL_CAPSIZED, np.int32)
    period = np.zeros(n, np.int32)
    ipp = np.full(n, np.nan)
    reps: list[tuple[int, float, float, float]] = []
    counts: list[int] = []
    span = max(K - 1, 1)
    safe = np.asarray(safe, dtype=bool)
    periods = window_periods(strobe, safe, k_max, rel_tol, abs_tol)
    labels[safe] = LABEL_UNRESOLVED
    period[:] = periods
    ipp[safe] = np.asarray(impacts_window)[safe] / span
    for i in np.flatnonzero(periods > 0):
        k = int(periods[i])
        cyc = strobe[i, -k:]
        j = int(np.argmin(cyc[:, 0]))
        rq, rdq = float(cyc[j, 0]), float(cyc[j, 1])
        rate = round(impacts_window[i] * k / span) / k  # impacts per period on the cycle
        for m, (pk, pr, pq, pdq) in enumerate(reps):
            if pk == k and pr == rate and abs(pq - rq) <= match_tol and abs(pdq - rdq) <= match_tol:
                labels[i] = m + 1
                counts[m] += 1
                break
        else:
            reps.append((k, rate, rq, rdq))
            counts.append(1)
            labels[i] = len(reps)
    table = AttractorTable(
        period=np.array([r[0] for r in reps], np.int32),
        impacts_per_period=np.array([r[1] for r in reps], float),
        q=np.array([r[2] for r in reps], float),
        dq=np.array([r[3] for r in reps], float),
        count=np.array(counts, np.int64),
    )
    return labels, period, ipp, table
