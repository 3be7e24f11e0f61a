"""Energy and the energy error of the equivalent damping method (thesis eqs. 4.32-4.34).

:func:`energy` is E(q, q') of eq. 4.32; :func:`sample_indices` picks the n points per
forcing period tau_i = i T / n, i = 1 .. n_max, from the integrator's dense grid
(eq. 4.33); :func:`error_printed` is eq. 4.34 *as printed* (root of a sum over a
root-mean-square, so it grows like sqrt(n_max), docs/errata.md entry 14) and
:func:`error_relative_rms` the relative RMS error RMS(E_I - E_eq) / RMS(E_I).
:func:`record_errors` evaluates both over the whole record and over the steady state
only (tau_i > transient T); :func:`steady_impacts` counts the impacts there.

Errors are fractions (units "1"); figures and tables show percent.  Model 2 (the
Ivanov transform, exact) is the reference E_I (section 4.5.3, errata entry 15).
"""
from __future__ import annotations

import math

import numpy as np

from roll.params import ParameterError, check_periods

__all__ = [
    "ERROR_DEFINITIONS",
    "WINDOWS",
    "DEFINITION_TEXT",
    "WINDOW_TEXT",
    "energy",
    "rms",
    "error_printed",
    "error_relative_rms",
    "sample_indices",
    "record_errors",
    "steady_impacts",
]

#: Error readings: eq. 4.34 as printed, and the relative RMS error.
ERROR_DEFINITIONS = ("printed", "rms")
#: Sample windows: the whole record, and the steady state (tau > transient T).
WINDOWS = ("whole", "steady")
#: Long names of the error readings and windows (dataset attributes).
DEFINITION_TEXT = {"printed": "eq. 4.34 as printed (root of sum over RMS)",
                   "rms": "relative RMS error RMS(E_I - E_eq)/RMS(E_I)"}
WINDOW_TEXT = {"whole": "whole record", "steady": "steady state (after the transient)"}


def energy(q, dq, c3: float = -1.1, c5: float = 0.1):
    """Total energy of the free undamped system, eq. 4.32:

        E(q, q') = q'^2 / 2 + (q^2 / 2)(1 + C3 q^2 / 2 + C5 q^4 / 3).
    """
    q = np.asarray(q, dtype=float)
    dq = np.asarray(dq, dtype=float)
    q2 = q * q
    out = 0.5 * dq * dq + 0.5 * q2 * (1.0 + 0.5 * c3 * q2 + c5 * q2 * q2 / 3.0)
    return float(out) if out.ndim == 0 else out


def _pair(E_ref, E_test):
    E_ref = np.asarray(E_ref, dtype=float).ravel()
    E_test = np.asarray(E_test, dtype=float).ravel()
    if E_ref.size == 0:
        raise ParameterError("E_ref must hold at least one sample: allowed length [1, inf)",
                             "E_ref")
    if E_test.shape != E_ref.shape:
        raise ParameterError(
            f"E_test has {E_test.size} samples, E_ref {E_ref.size}: allowed equal lengths",
            "E_test")
    return E_ref, E_test


def rms(E) -> float:
    """Root mean square of the samples, eq. 4.33 (NaN if any sample is NaN)."""
    E = np.asarray(E, dtype=float).ravel()
    if E.size == 0:
        raise ParameterError("E must hold at least one sample: allowed length [1, inf)", "E")
    return float(np.sqrt(np.mean(E * E)))


def _ratio(num: float, den: float) -> float:
    if not (math.isfinite(num) and math.isfinite(den)):
        return math.nan
    if den == 0.0:
        return 0.0 if num == 0.0 else math.inf
    return num / den


def error_printed(E_ref, E_test) -> float:
    """Eq. 4.34 as printed: sqrt(sum_i (E_I - E_eq)^2) / RMS(E_I).

    The numerator is the root of a *sum*, the denominator a root *mean* square, so
    this equals sqrt(n_max) x :func:`error_relative_rms` (errata entry 14).
    """
    E_ref, E_test = _pair(E_ref, E_test)
    d = E_ref - E_test
    return _ratio(float(np.sqrt(np.sum(d * d))), rms(E_ref))


def error_relative_rms(E_ref, E_test) -> float:
    """Relative RMS error RMS(E_I - E_eq) / RMS(E_I) (eq. 4.34 with the sum read as a mean)."""
    E_ref, E_test = _pair(E_ref, E_test)
    return _ratio(rms(E_ref - E_test), rms(E_ref))


_ERROR_FUNCTIONS = {"printed": error_printed, "rms": error_relative_rms}


def sample_indices(steps_per_period: int, n_per_period: int, periods: int,
                   start_period: int = 0) -> np.ndarray:
    """Dense-grid indices of the error samples tau_i = i T / n (eq. 4.33).

    The integrator's dense grid is tau_k = k T / N (N = ``steps_per_period``); the
    samples are i = 1 .. n_max with n_max = n x ``periods`` (tau_max = periods T),
    i.e. k = i N / n, so n must divide N.  ``start_period`` keeps only the samples
    with tau_i > start_period T (the steady state).
    """
    N = check_periods("steps_per_period", steps_per_period, 1, 1 << 20)
    n = check_periods("n_per_period", n_per_period, 1, N)
    if N % n:
        raise ParameterError(
            f"n_per_period = {n} must divide steps_per_period = {N}: allowed the divisors of {N}",
            "n_per_period")
    periods = check_periods("periods", periods, 1)
    start = check_periods("start_period", start_period, 0, periods - 1)
    return np.arange(start * n + 1, periods * n + 1) * (N // n)


def record_errors(E_ref, E_test, steps_per_period: int, n_per_period: int, periods: int,
                  transient: int) -> dict[str, float]:
    """Both error readings over the whole record and over the steady state.

    ``E_ref``, ``E_test``: energies on the dense grid tau_k = k T / N,
    k = 0 .. periods N.  Returns ``{"printed_whole", "printed_steady", "rms_whole",
    "rms_steady"}`` (fractions; NaN where a record holds NaN, e.g. after a capsize).
    """
    out = {}
    for window, start in (("whole", 0), ("steady", transient)):
        idx = sample_indices(steps_per_period, n_per_period, periods, start)
        for name, fn in _ERROR_FUNCTIONS.items():
            out[f"{name}_{window}"] = fn(np.asarray(E_ref)[idx], np.asarray(E_test)[idx])
    return out


def steady_impacts(traj, transient: int) -> tuple[int, float]:
    """Impacts after ``transient`` forcing periods: (count, count per period).

    For rk and model2 these are the physical impacts q -> q_i (q' -> -e q'); for
    eqdamp (the elastic Zhuravlev field with added damping) the barrier
    crossings z = 0, which are its (elastic) impacts.
    """
    transient = check_periods("transient", transient, 0, traj.periods - 1)
    t0 = transient * traj.params.period
    count = int(np.count_nonzero(traj.impact_time >= t0))
    return count, count / (traj.periods - transient)
