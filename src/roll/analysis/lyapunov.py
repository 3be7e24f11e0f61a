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

The final run integrates the reference and its companion one forcing period at a
time, each period a run from tau = 0 from the native state the last one ended in
(the forcing phase is zero at every period boundary), recording every
stroboscopic sample and the impacts of every period for the period test and the
0-1 test.  Two kernels compute it, bit for bit the same: the lane kernel
(:func:`roll.integrate.lanes.run_block`, default), which advances up to 32
references and their companions in one lane block and renormalises between
periods, and the scalar kernel (:func:`roll.integrate.kernel.integrate_kernel`), one
trajectory at a time, kept as its reference.  On the bifurcation sweep of Fig.
4.23 (63 amplitudes x 32 initial conditions, 400-period final runs) the lane
kernel took the sweep from 24.4 s to 7.8 s on one thread (2026-12-25).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from roll.integrate.batch import DEFAULT_LANE_WIDTH, KERNELS, set_threads
from roll.integrate.kernel import STATUS_OK, initial_state, initial_states, integrate_kernel
from roll.integrate.lanes import run_block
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
def _record_period(T, done, j, ok, t_end, ni, qf, dqf, strobe, imp_count, res):
    """Book period done + j of the reference (status ``ok``, capsize time ``t_end``
    within the period, ``ni`` impacts, physical end state): the stroboscopic sample
    and the period's impact count; on a capsize the capsize time and NaN samples to
    the end (the caller books the status).  Returns whether the reference goes on."""
    k = done + j
    imp_count[k] = ni
    if ok:
        strobe[k + 1, 0] = qf
        strobe[k + 1, 1] = dqf
        return True
    res[R_TEND] = k * T + t_end
    for r in range(k + 1, strobe.shape[0]):
        strobe[r, 0] = np.nan
        strobe[r, 1] = np.nan
    return False


@njit(cache=True)
def _seed_companion(model, p, K, u0, mode, x0, x1, parity):
    """The companion's first native state and parity: the reference's continuous
    state displaced by (u0, u0), u0 = d0 / sqrt 2."""
    s, v = to_continuous(model, mode, x0, x1, parity, K, p)
    return from_continuous(model, s + u0, v + u0, K, p)


@njit(cache=True)
def _renormalise(model, p, K, d0, u0, mode, x0, x1, parity, comp_ok, ym, y0, y1, ypar,
                 first_half, res):
    """The Benettin step at the end of an interval: the log growth of the companion's
    separation from the reference (both in the continuous state), booked in ``res``,
    and the re-seeded companion at distance d0 along it.  A lost companion
    (``comp_ok`` false) is re-seeded along (1, 1) and its interval not counted; a
    collapsed separation (< 1e-12 d0, sticking) counts as log(1e-12).
    Returns the companion's new native state and parity."""
    s, v = to_continuous(model, mode, x0, x1, parity, K, p)
    if not comp_ok:
        res[R_NLOST] += 1.0
        ds = u0
        dv = u0
        dist = d0
    else:
        ys, yv = to_continuous(model, ym, y0, y1, ypar, K, p)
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
        res[R_LOG] += g
        if first_half:
            res[R_LOG1] += g
        else:
            res[R_LOG2] += g
    return from_continuous(model, s + d0 * ds / dist, v + d0 * dv / dist, K, p)


@njit(cache=True)
def _final_run(model, p, K, q0, dq0, periods, renorm, d0, N, table, max_events,
               strobe, imp_count, res):
    """One reference trajectory from physical (q0, q0') for ``periods`` periods,
    with a Benettin companion, by the scalar kernel: the reference for
    :func:`_final_lanes`, which must agree with it bit for bit.  Both trajectories
    are integrated one period per kernel call (a run from tau = 0 from the native
    state the last one ended in) and renormalised every ``renorm`` periods; fills
    strobe (periods + 1, 2), per-period impact counts and ``res`` (see R_*)."""
    T = 2.0 * math.pi / p[P_NU]
    mode, x0, x1 = initial_state(model, q0, dq0, p)
    parity = 1.0
    u0 = d0 / math.sqrt(2.0)
    ym, y0, y1, ypar = _seed_companion(model, p, K, u0, mode, x0, x1, parity)
    seg = np.empty((2, 2))
    nostrobe = np.empty((0, 2))
    imp_t = np.empty(0)
    nodense = np.empty((0, 5))
    strobe[0, 0], strobe[0, 1] = to_physical(model, mode, x0, x1, p)
    for j in range(periods):
        imp_count[j] = 0
    res[:] = 0.0
    res[R_TEND] = periods * T
    half = periods // 2
    done = 0
    while done < periods:
        m = min(renorm, periods - done)
        comp_ok = True
        alive = True
        for j in range(m):
            out = integrate_kernel(model, p, mode, x0, x1, N, N, table,
                                   seg, imp_t, imp_t, imp_t, nodense, max_events)
            ok = out[0] == STATUS_OK
            res[R_NIMP] += out[5]
            alive = _record_period(T, done, j, ok, out[1], out[5], seg[1, 0], seg[1, 1],
                                   strobe, imp_count, res)
            if not alive:
                res[R_STATUS] = out[0]
                break
            mode, x0, x1 = out[2], out[3], out[4]
            if model == RK and out[5] % 2 == 1:
                parity = -parity
            if comp_ok:
                outy = integrate_kernel(model, p, ym, y0, y1, N, N, table,
                                        nostrobe, imp_t, imp_t, imp_t, nodense, max_events)
                if outy[0] != STATUS_OK:
                    comp_ok = False  # companion capsized or overflowed: re-seeded below
                else:
                    ym, y0, y1 = outy[2], outy[3], outy[4]
                    if model == RK and outy[5] % 2 == 1:
                        ypar = -ypar
        if not alive:
            break
        ym, y0, y1, ypar = _renormalise(model, p, K, d0, u0, mode, x0, x1, parity, comp_ok,
                                        ym, y0, y1, ypar, done + m <= half, res)
        done += m
    res[R_DONE] = done


@njit(parallel=True, cache=True)
def _final_batch(model, p, K, q0s, dq0s, periods, renorm, d0, N, table, max_events,
                 strobe, imp_count, res):
    for i in prange(q0s.shape[0]):
        _final_run(model, p, K, q0s[i], dq0s[i], periods, renorm, d0, N, table, max_events,
                   strobe[i], imp_count[i], res[i])


@njit(cache=True)
def _final_group(model, p, K, q0s, dq0s, lo, hi, periods, renorm, d0, N, table,
                 max_events, L, strobe, imp_count, res):
    """References lo .. hi - 1 and their companions in one lane block of L >= 2 (hi - lo)
    lanes (:func:`roll.integrate.lanes.run_block`), period by period: the same
    computation as :func:`_final_run` for each, bit for bit.  Lane rows 0 .. G - 1
    are the references, G .. 2 G - 1 their companions."""
    G = hi - lo
    T = 2.0 * math.pi / p[P_NU]
    u0 = d0 / math.sqrt(2.0)
    half = periods // 2
    ref = initial_states(model, q0s[lo:hi].copy(), dq0s[lo:hi].copy(), p)
    x_init = np.empty((2 * G, 3))
    parity = np.ones(G)
    ypar = np.ones(G)
    alive = np.ones(G, np.bool_)
    comp_ok = np.ones(G, np.bool_)
    for g in range(G):
        i = lo + g
        md = int(ref[g, 0])
        x_init[g, 0] = md
        x_init[g, 1] = ref[g, 1]
        x_init[g, 2] = ref[g, 2]
        ym, y0, y1, yp = _seed_companion(model, p, K, u0, md, ref[g, 1], ref[g, 2], 1.0)
        x_init[G + g, 0] = ym
        x_init[G + g, 1] = y0
        x_init[G + g, 2] = y1
        ypar[g] = yp
        strobe[i, 0, 0], strobe[i, 0, 1] = to_physical(model, md, ref[g, 1], ref[g, 2], p)
        for j in range(periods):
            imp_count[i, j] = 0
        for c in range(N_R):
            res[i, c] = 0.0
        res[i, R_TEND] = periods * T
    status = np.zeros(2 * G, np.int8)
    tau_end = np.zeros(2 * G)
    n_imp = np.zeros(2 * G, np.int64)
    n_stick = np.zeros(2 * G, np.int64)
    final = np.zeros((2 * G, 2))
    final_native = np.zeros((2 * G, 3))
    strobe_keep = np.zeros((2 * G, 0, 2))
    imp_window = np.zeros(2 * G, np.int64)
    order = np.empty(2 * G, np.int64)
    n_alive = G
    done = 0
    while done < periods and n_alive > 0:
        m = min(renorm, periods - done)
        for g in range(G):
            comp_ok[g] = True
        for j in range(m):
            n_run = 0
            for g in range(G):
                if alive[g]:
                    order[n_run] = g
                    n_run += 1
            for g in range(G):
                if alive[g] and comp_ok[g]:
                    order[n_run] = G + g
                    n_run += 1
            run_block(model, p, x_init, order, np.int64(0), np.int64(n_run), np.int64(1),
                      np.int64(N), np.int64(N), table, np.int64(max_events), np.int64(0),
                      np.int64(L), status, tau_end, n_imp, n_stick, final, final_native,
                      strobe_keep, imp_window, None)
            for g in range(G):
                if not alive[g]:
                    continue
                i = lo + g
                ok = status[g] == STATUS_OK
                res[i, R_NIMP] += n_imp[g]
                if not _record_period(T, done, j, ok, tau_end[g], n_imp[g], final[g, 0],
                                      final[g, 1], strobe[i], imp_count[i], res[i]):
                    res[i, R_STATUS] = status[g]
                    res[i, R_DONE] = done
                    alive[g] = False
                    n_alive -= 1
                    continue
                for c in range(3):
                    x_init[g, c] = final_native[g, c]
                if model == RK and n_imp[g] % 2 == 1:
                    parity[g] = -parity[g]
                if comp_ok[g]:
                    if status[G + g] != STATUS_OK:
                        comp_ok[g] = False
                    else:
                        for c in range(3):
                            x_init[G + g, c] = final_native[G + g, c]
                        if model == RK and n_imp[G + g] % 2 == 1:
                            ypar[g] = -ypar[g]
        for g in range(G):
            if not alive[g]:
                continue
            ym, y0, y1, yp = _renormalise(model, p, K, d0, u0, int(x_init[g, 0]),
                                          x_init[g, 1], x_init[g, 2], parity[g], comp_ok[g],
                                          int(x_init[G + g, 0]), x_init[G + g, 1],
                                          x_init[G + g, 2], ypar[g], done + m <= half,
                                          res[lo + g])
            x_init[G + g, 0] = ym
            x_init[G + g, 1] = y0
            x_init[G + g, 2] = y1
            ypar[g] = yp
        done += m
    for g in range(G):
        if alive[g]:
            res[lo + g, R_DONE] = done


@njit(parallel=True, cache=True)
def _final_lanes(model, p, K, q0s, dq0s, periods, renorm, d0, N, table, max_events, L,
                 strobe, imp_count, res):
    """:func:`_final_run` for every trajectory on the lane kernel: groups of L // 2
    references with their companions, one lane block each, over threads."""
    G = L // 2
    n = q0s.shape[0]
    n_groups = (n + G - 1) // G
    for b in prange(n_groups):
        lo = b * G
        _final_group(model, p, K, q0s, dq0s, lo, min(lo + G, n), periods, renorm, d0, N,
                     table, max_events, L, strobe, imp_count, res)


def _model_K(params: RollParams) -> float:
    r = restitution(params)
    return (1.0 - r) / (1.0 + r)


def continuous_state(params: RollParams, mode: int, x0: float, x1: float,
                     parity: float = 1.0) -> tuple[float, float]:
    """The continuous (s, v) the Lyapunov method uses for a native state."""
    return to_continuous(params.model_id, int(mode), float(x0), float(x1), float(parity),
                    _model_K(params), kernel_params(params))


def final_run(params: RollParams, q0, dq0, periods: int, numerics: Numerics, renorm: int,
              d0: float, threads: int = 1, kernel: str = "lanes",
              lane_width: int = DEFAULT_LANE_WIDTH):
    """Run every (q0[i], q0'[i]) for ``periods`` periods with a Benettin companion
    (module docstring), in parallel over ``threads``; no argument checks beyond
    ``kernel``.  ``kernel`` "lanes" (default) runs references and companions in
    lockstep lanes, ``lane_width`` / 2 references per block; "scalar" one
    trajectory at a time: the same numbers bit for bit.

    Returns ``(strobe, impacts, res)``: the stroboscopic physical samples
    (n, periods + 1, 2) (NaN after a capsize), impacts per period (n, periods)
    and the result matrix (n, N_R) with columns ``R_*`` (status, tau_end, periods
    done, summed log growth over the run / its first / second half, companions
    lost, impacts).
    """
    if kernel not in KERNELS:
        raise ParameterError(f"kernel = {kernel!r} is not one of {KERNELS}", "kernel")
    check_periods("lane_width", lane_width, 2, 4096)
    n = q0.size
    strobe = np.full((n, periods + 1, 2), np.nan)
    imp_count = np.zeros((n, periods), np.int64)
    res = np.zeros((n, N_R))
    if n:
        set_threads(threads)
        N = numerics.effective_steps(params)  # the step guard's m N
        args = (params.model_id, kernel_params(params), _model_K(params),
                np.ascontiguousarray(q0, float), np.ascontiguousarray(dq0, float),
                periods, renorm, d0, N, sine_table(N), numerics.max_events_per_step)
        if kernel == "scalar":
            _final_batch(*args, strobe, imp_count, res)
        else:
            _final_lanes(*args, lane_width, strobe, imp_count, res)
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
