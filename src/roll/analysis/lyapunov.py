"""Largest Lyapunov exponent by the Benettin two-trajectory method, and the
classifier's final run that computes it.

Reference: G. Benettin, L. Galgani, A. Giorgilli and J.-M. Strelcyn, "Lyapunov
characteristic exponents for smooth dynamical systems and for Hamiltonian
systems; a method for computing all of them", Meccanica 15 (1980) 9-20 and
21-30.  For impacting systems the separation must be measured in a state that
is continuous through the impacts (cf. Muller, "Calculation of Lyapunov
exponents for dynamic systems with discontinuities", Chaos Solitons Fractals 5
(1995) 1671).

Reference and perturbed trajectories are advanced together, renormalised to a
separation ``d0`` every ``renorm`` periods, and the logarithmic growths are
summed; the exponent is given per forcing period.  Settings (defaults of
:class:`roll.analysis.classify.ClassifySettings`): ``lyap_d0`` = 1e-8,
``lyap_renorm`` = 1 period, ``lyap_periods`` = 1000.  A companion that capsizes
or overflows is re-seeded and its interval not counted; a separation that
collapses below 1e-12 d0 (sticking) counts as a bounded superstable step
log(1e-12).  The separation is measured in the continuous state of each model
(:func:`roll.models.to_continuous`):

* ``model2``: its native Ivanov state (s, v);
* ``elastic``, ``eqdamp``: the Zhuravlev state (z, z') (continuous, r = 1);
* ``model1`` and ``rk``: the unfolded Zhuravlev state (z, z') with the Ivanov-like
  rescaling v = z' / (1 - K sgn(z z')), K = (1 - r)/(1 + r), r the model's
  velocity factor (:func:`roll.models.restitution`).  Plain mirroring
  leaves a (1 - r) z' jump at each impact; with this v, z'_+ = r z'_- maps to a
  continuous v, and v is also continuous at turning points (v = 0 there).  For
  ``rk`` the unfolding sign is the parity of the number of impacts.

The final run is one uninterrupted native integration per trajectory
(:func:`roll.integrate.kernel.integrate_kernel`), recording every stroboscopic
sample and the impacts of every period for the period test and the 0-1 test.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from roll.integrate.batch import set_threads
from roll.integrate.kernel import STATUS_OK, initial_state, integrate_kernel
from roll.integrate.rk4 import sine_table
from roll.models import RK, from_continuous, kernel_params, restitution, to_continuous, to_physical
from roll.params import P_NU, Numerics, ParameterError, RollParams, check_periods, check_range

__all__ = ["R_STATUS", "R_TEND", "R_DONE", "R_LOG", "R_LOG1", "R_LOG2", "R_NLOST", "R_NIMP",
           "N_R", "check_initial_conditions", "final_run", "continuous_state", "lyapunov"]

#: Columns of the result matrix of :func:`final_run`.
R_STATUS, R_TEND, R_DONE, R_LOG, R_LOG1, R_LOG2, R_NLOST, R_NIMP = range(8)
N_R = 8


def check_initial_conditions(params: RollParams, q0, dq0):
    """``(q0, dq0)`` as flat float arrays, checked: same length, finite,
    q0 in [q_i, q_capsize), |q0'| <= 10; errors name the argument."""
    q0 = np.ascontiguousarray(q0, dtype=float).ravel()
    dq0 = np.ascontiguousarray(dq0, dtype=float).ravel()
    if q0.shape != dq0.shape:
        raise ParameterError("q0 and dq0 must have the same length", "q0")
    if not (np.all(np.isfinite(q0)) and np.all(np.isfinite(dq0))):
        raise ParameterError("q0 and dq0 must be finite", "q0")
    if q0.size and (np.any(q0 < params.qi) or np.any(q0 >= params.q_capsize)):
        raise ParameterError(
            f"q0 out of range: allowed [qi, q_capsize) = [{params.qi}, {params.q_capsize})", "q0")
    if q0.size and np.any(np.abs(dq0) > 10.0):
        raise ParameterError("dq0 out of range: allowed [-10, 10]", "dq0")
    return q0, dq0


@njit(cache=True)
def _final_run(model, p, K, q0, dq0, periods, renorm, d0, N, table, max_events,
               strobe, imp_count, res):
    """One reference trajectory from physical (q0, q0') for ``periods`` periods,
    with a Benettin companion; fills strobe (periods + 1, 2), per-period impact
    counts and the result vector ``res`` (see R_*)."""
    T = 2.0 * math.pi / p[P_NU]
    mode, x0, x1 = initial_state(model, q0, dq0, p)
    parity = 1.0
    s, v = to_continuous(model, mode, x0, x1, parity, K, p)
    u0 = d0 / math.sqrt(2.0)
    ym, y0, y1, ypar = from_continuous(model, s + u0, v + u0, K, p)
    cap = 4096 * renorm + 64
    seg = np.empty((renorm + 1, 2))
    nostrobe = np.empty((0, 2))
    imp_t = np.empty(cap)
    nodense = np.empty((0, 5))
    strobe[0, 0], strobe[0, 1] = to_physical(model, mode, x0, x1, p)
    for j in range(periods):
        imp_count[j] = 0
    log_sum = 0.0
    log_1 = 0.0
    log_2 = 0.0
    half = periods // 2
    n_lost = 0
    n_imp = 0
    status = STATUS_OK
    tau_end = periods * T
    done = 0
    while done < periods:
        m = min(renorm, periods - done)
        out = integrate_kernel(model, p, mode, x0, x1, m * N, N, table,
                               seg, imp_t, imp_t, imp_t, nodense, max_events)
        for j in range(1, m + 1):
            strobe[done + j, 0] = seg[j, 0]
            strobe[done + j, 1] = seg[j, 1]
        ni = out[5]
        n_imp += ni
        for j in range(min(ni, cap)):
            kk = done + int(imp_t[j] / T)
            if kk >= done + m:
                kk = done + m - 1
            imp_count[kk] += 1
        if ni > cap:  # chatter beyond the buffer: book the rest on the last period
            imp_count[done + m - 1] += ni - cap
        if out[0] != STATUS_OK:
            status = out[0]
            tau_end = done * T + out[1]
            for j in range(int(out[1] / T) + 1, m + 1):
                strobe[done + j, 0] = np.nan
                strobe[done + j, 1] = np.nan
            for j in range(done + m + 1, periods + 1):
                strobe[j, 0] = np.nan
                strobe[j, 1] = np.nan
            break
        mode, x0, x1 = out[2], out[3], out[4]
        if model == RK and ni % 2 == 1:
            parity = -parity
        outy = integrate_kernel(model, p, ym, y0, y1, m * N, N, table,
                                nostrobe, imp_t, imp_t, imp_t, nodense, max_events)
        s, v = to_continuous(model, mode, x0, x1, parity, K, p)
        if outy[0] != STATUS_OK:
            n_lost += 1  # companion capsized or overflowed: re-seed, interval not counted
            ds = u0
            dv = u0
            dist = d0
        else:
            if model == RK and outy[5] % 2 == 1:
                ypar = -ypar
            ys, yv = to_continuous(model, outy[2], outy[3], outy[4], ypar, K, p)
            ds = ys - s
            dv = yv - v
            dist = math.sqrt(ds * ds + dv * dv)
            if dist < d0 * 1e-12:  # collapsed (sticking): bounded superstable step
                g = math.log(1e-12)
                ds = u0
                dv = u0
                dist = d0
            else:
                g = math.log(dist / d0)
            log_sum += g
            if done + m <= half:
                log_1 += g
            else:
                log_2 += g
        ym, y0, y1, ypar = from_continuous(model, s + d0 * ds / dist, v + d0 * dv / dist, K, p)
        done += m
    res[R_STATUS] = status
    res[R_TEND] = tau_end
    res[R_DONE] = done
    res[R_LOG] = log_sum
    res[R_LOG1] = log_1
    res[R_LOG2] = log_2
    res[R_NLOST] = n_lost
    res[R_NIMP] = n_imp


@njit(parallel=True, cache=True)
def _final_batch(model, p, K, q0s, dq0s, periods, renorm, d0, N, table, max_events,
                 strobe, imp_count, res):
    for i in prange(q0s.shape[0]):
        _final_run(model, p, K, q0s[i], dq0s[i], periods, renorm, d0, N, table, max_events,
                   strobe[i], imp_count[i], res[i])


def _model_K(params: RollParams) -> float:
    r = restitution(params)
    return (1.0 - r) / (1.0 + r)


def continuous_state(params: RollParams, mode: int, x0: float, x1: float,
                     parity: float = 1.0) -> tuple[float, float]:
    """The continuous (s, v) the Lyapunov method uses for a native state."""
    return to_continuous(params.model_id, int(mode), float(x0), float(x1), float(parity),
                    _model_K(params), kernel_params(params))


def final_run(params: RollParams, q0, dq0, periods: int, numerics: Numerics, renorm: int,
              d0: float, threads: int = 1):
    """Run every (q0[i], q0'[i]) for ``periods`` periods with a Benettin companion
    (module docstring), in parallel over ``threads``; no argument checks.

    Returns ``(strobe, impacts, res)``: the stroboscopic physical samples
    (n, periods + 1, 2) (NaN after a capsize), impacts per period (n, periods)
    and the result matrix (n, N_R) with columns ``R_*`` (status, tau_end, periods
    done, summed log growth over the run / its first / second half, companions
    lost, impacts).
    """
    n = q0.size
    strobe = np.full((n, periods + 1, 2), np.nan)
    imp_count = np.zeros((n, periods), np.int64)
    res = np.zeros((n, N_R))
    if n:
        set_threads(threads)
        N = numerics.effective_steps(params)  # the step guard's m N
        _final_batch(params.model_id, kernel_params(params), _model_K(params),
                     np.ascontiguousarray(q0, float), np.ascontiguousarray(dq0, float),
                     periods, renorm, d0, N, sine_table(N),
                     numerics.max_events_per_step, strobe, imp_count, res)
    return strobe, imp_count, res


def lyapunov(params: RollParams, q0: float, dq0: float, periods: int,
             numerics: Numerics = Numerics(), renorm: int = 1, d0: float = 1e-8) -> dict:
    """Largest Lyapunov exponent per forcing period over ``periods`` periods from
    (q0, q0') (Benettin two-trajectory method, no transient discarded).

    Returns ``{"lyapunov", "first_half", "second_half", "status", "strobe"}``;
    the halves are the exponents of the two halves of the run.
    """
    periods = check_periods("periods", periods, 2)
    check_range("renorm", renorm, 1, 1000, integer=True)
    check_range("d0", d0, 0.0, 1e-3, lo_open=True)
    q0a, dq0a = check_initial_conditions(params, [q0], [dq0])
    strobe, _, res = final_run(params, q0a, dq0a, periods, numerics, renorm, d0, 1)
    r = res[0]
    done = max(int(r[R_DONE]), 1)
    half = periods // 2
    return {
        "lyapunov": r[R_LOG] / done,
        "first_half": r[R_LOG1] / max(min(done, half), 1),
        "second_half": r[R_LOG2] / max(done - half, 1),
        "status": int(r[R_STATUS]),
        "strobe": strobe[0],
    }
