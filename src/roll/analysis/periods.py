"""Period detection from stroboscopic samples x_j = (q, q')(jT): the one home of
both period tests of :mod:`roll`.

Two tests, for two jobs, on the same idea (recurrence x_j = x_{j-k}, smallest k
first; recurrence plots and their use for period detection: Marwan et al.,
Phys. Rep. 438 (2007) 237):

* :func:`window_period` / :func:`window_periods` - *fixed-window recurrence*.
  The smallest k <= k_max for which every sample of the window recurs within
  ``tol = max(abs_tol, rel_tol * extent)``; a single pass, no settling, no
  exponent.  Used to label the attractors of a basin grid
  (:func:`roll.mapping.attractors.label_attractors`), where thousands of
  trajectories share one fixed run length and a label conditional on that
  window is what is wanted.
* :func:`recurrence_residuals` and :func:`period_test` - *residuals with a
  contraction test*.  The residuals d_k = max_j |x_j - x_{j-k}|_inf over the
  last ``window`` samples, scaled by the size of the sampled set, tested at a
  round-off tolerance or, looser, when they are measured to shrink (a decaying
  transient).  Used by the regime classifier
  (:func:`roll.analysis.classify.classify_batch`), which settles each trajectory
  adaptively until this test can decide (see that module's docstring for why a
  fixed tolerance mislabels the lightly damped orbits of the thesis).
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from roll.params import ParameterError

if TYPE_CHECKING:
    from roll.analysis.classify import ClassifySettings

__all__ = ["window_period", "window_periods", "recurrence_residuals", "period_test"]


# --------------------------------------------------------------------------- #
# Fixed-window recurrence (basin labelling)
# --------------------------------------------------------------------------- #
@njit(cache=True)
def _window_period(x, k_max, rel_tol, abs_tol):
    K = x.shape[0]
    if K < 2:
        return 0
    lo0 = hi0 = x[0, 0]
    lo1 = hi1 = x[0, 1]
    for j in range(K):
        if not (np.isfinite(x[j, 0]) and np.isfinite(x[j, 1])):
            return 0
        lo0 = min(lo0, x[j, 0])
        hi0 = max(hi0, x[j, 0])
        lo1 = min(lo1, x[j, 1])
        hi1 = max(hi1, x[j, 1])
    tol = max(abs_tol, rel_tol * max(hi0 - lo0, hi1 - lo1))
    for k in range(1, min(k_max, K // 2) + 1):
        ok = True
        for j in range(k, K):
            if abs(x[j, 0] - x[j - k, 0]) > tol or abs(x[j, 1] - x[j - k, 1]) > tol:
                ok = False
                break
        if ok:
            return k
    return 0


@njit(cache=True)
def _window_periods(strobe, safe, k_max, rel_tol, abs_tol):
    out = np.zeros(strobe.shape[0], np.int32)
    for i in range(strobe.shape[0]):
        if safe[i]:
            out[i] = _window_period(strobe[i], k_max, rel_tol, abs_tol)
    return out


def window_period(samples: np.ndarray, k_max: int = 32, rel_tol: float = 1e-3,
                  abs_tol: float = 1e-4) -> int:
    """Smallest k <= k_max with |x_j - x_{j-k}| <= tol for every j in the window,
    or 0; tol = max(abs_tol, rel_tol * extent of the samples).  ``samples`` is
    (K, 2); periods up to K // 2 can be detected; any non-finite sample gives 0."""
    return int(_window_period(np.ascontiguousarray(samples, dtype=float), k_max, rel_tol,
                              abs_tol))


def window_periods(strobe: np.ndarray, safe: np.ndarray, k_max: int = 32,
                   rel_tol: float = 1e-3, abs_tol: float = 1e-4) -> np.ndarray:
    """:func:`window_period` of every trajectory ``strobe[i]`` ((n, K, 2)) where
    ``safe[i]``, 0 elsewhere; int32 array of length n (one compiled loop)."""
    return _window_periods(np.ascontiguousarray(strobe, dtype=float),
                           np.asarray(safe, dtype=bool), k_max, rel_tol, abs_tol)


# --------------------------------------------------------------------------- #
# Residuals with a contraction test (regime classification)
# --------------------------------------------------------------------------- #
def recurrence_residuals(samples: np.ndarray, k_max: int, window: int,
                         size_floor: float = 1e-3):
    """Residuals d_k (k = 1 .. k_max) and scale of the last ``window`` samples.

    ``samples`` is (n, K, 2) (or (K, 2)) with K >= window + k_max; returns
    ``(d, scale)`` with d of shape (n, k_max) (NaN where samples are not finite)
    and scale = max(|q|, |q'|, ptp q, ptp q', ``size_floor``) over the window.
    """
    x = np.asarray(samples, dtype=float)
    single = x.ndim == 2
    if single:
        x = x[None]
    n, K, _ = x.shape
    if K < window + k_max:
        raise ParameterError(f"samples: {K} samples, need window + k_max = {window + k_max}",
                             "samples")
    tail = x[:, K - window:]
    d = np.empty((n, k_max))
    for k in range(1, k_max + 1):
        d[:, k - 1] = np.max(np.abs(tail - x[:, K - window - k:K - k]), axis=(1, 2))
    scale = np.maximum(np.max(np.abs(tail), axis=(1, 2)),
                       np.max(np.ptp(tail, axis=1), axis=1))
    scale = np.maximum(scale, size_floor)
    bad = ~np.all(np.isfinite(x[:, K - window - k_max:]), axis=(1, 2))
    d[bad] = np.nan
    scale[bad] = np.nan
    return (d[0], scale[0]) if single else (d, scale)


def period_test(d_now, d_prev, scale, span: int, s: "ClassifySettings", lyap=None):
    """Smallest k passing the classifier's period test, per trajectory.

    k passes if d_k <= ``s.conv_tol`` x scale (converged), or if d_k <=
    ``s.loose_tol`` x scale and d_k shrank over ``span`` periods at least at the
    rate ``s.min_contraction`` per period (or the exponent vouches for it, below)
    while no smaller k is shrinking: a decaying transient of a period-j orbit
    shrinks every d_k, so a shrinking d_j with j < k means "period j, not yet
    settled".  Only residuals below ``s.transient_tol`` x scale count as shrinking.

    ``d_now``, ``d_prev``: (n, k_max) residuals (:func:`recurrence_residuals`) now
    and ``span`` periods earlier (``d_prev`` may be None: only the converged test
    is then applied).  ``s``: a :class:`roll.analysis.classify.ClassifySettings`.
    ``lyap`` (optional, per trajectory): the largest exponent; a clearly negative
    one (< -min_contraction) vouches for contraction where the residual sits at a
    noise floor above ``conv_tol`` (e.g. orbits with a near-grazing impact).
    Returns ``(k, converged, contracting)``: k = 0 where no k passes;
    ``contracting`` is the smallest k whose residual is shrinking at the
    ``min_contraction`` rate (0 if none) - "still converging".
    """
    d_now = np.atleast_2d(d_now)
    n, kmax = d_now.shape
    scale = np.atleast_1d(scale)
    if d_prev is not None:
        d_prev = np.atleast_2d(d_prev)
    k_out = np.zeros(n, np.int64)
    conv = np.zeros(n, bool)
    contracting = np.zeros(n, np.int64)
    shrink = math.exp(-s.min_contraction * span)
    for i in range(n):
        if not np.isfinite(scale[i]):
            continue
        tight = s.conv_tol * scale[i]
        loose = s.loose_tol * scale[i]
        small = s.transient_tol * scale[i]
        attracting = lyap is not None and np.atleast_1d(lyap)[i] < -s.min_contraction
        first = 0  # smallest k whose residual is shrinking
        for k in range(1, kmax + 1):
            dk = d_now[i, k - 1]
            shrinking = (d_prev is not None and tight < dk <= small
                         and dk <= shrink * d_prev[i, k - 1])
            if shrinking and first == 0:
                first = k
            if first and first < k:
                break  # a transient of a shorter period is still decaying
            if dk <= tight:
                k_out[i] = k
                conv[i] = True
                break
            if d_prev is not None and dk <= loose and (shrinking or attracting):
                k_out[i] = k
                break
        contracting[i] = first
    return k_out, conv, contracting
