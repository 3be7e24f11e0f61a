"""Event-aligned fixed-step RK4 over any model of :mod:`roll.models`.

The step is h = (2 pi / nu) / N with N = ``steps_per_period``, so that grid point
n sits at tau_n = n h and every N-th point is a stroboscopic (Poincare) sample.

Within a step the mode is frozen and the smooth field of that mode is integrated.
After each (sub)step every switching function g_k (linear in the native state,
``g >= 0`` inside the mode) is checked:

* ``g(end) < 0``: the step left the region; the crossing offset theta is found
  by Brent's method on phi(theta) = g(RK4 substep of length theta), to
  ``|phi| <= LOCATE_FTOL`` (1e-13);
* ``g(end) >= 0`` but the cubic Hermite interpolant of g (values and slopes at
  both ends, the end slope reused as the next step's first stage) dips below
  zero: a grazing crossing inside the step, bracketed at the interpolant's
  minimum after checking phi there.

The state is advanced exactly to the crossing, the model's jump map is applied,
the surface coordinate is snapped to the surface, and the rest of the step is
integrated in the new mode, so the grid stays aligned.

Accumulating impacts (e < 1): after an impact whose post-impact speed is below
``v_stick`` while the net moment at rest on the barrier presses into it, the
state sticks to the barrier (q = q_i, q' = 0) until that moment changes sign; the
release time is located the same way.  More than ``max_events_per_step`` events
in one step also end in sticking when pressed, and otherwise stop the trajectory
with status OVERFLOW, so no input can hang the integrator: the work per
trajectory is bounded by steps x events per step x root-finder iterations.

Crossing q = q_capsize stops the trajectory (status CAPSIZED) with the capsize
time located to the same tolerance.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from roll import models as M
from roll.models.common import restoring
from roll.params import P_A, P_NU, P_QCAP, P_QI, P_R, P_VSTICK

STATUS_OK, STATUS_CAPSIZED, STATUS_OVERFLOW = 0, 1, 2
STATUS_MEANINGS = ("completed", "capsized", "event_overflow")
LOCATE_FTOL = 1e-13
MAX_BRENT_ITER = 100

# dense output columns
D_Q, D_DQ, D_X0, D_X1, D_MODE = range(5)


def sine_table(steps_per_period: int) -> np.ndarray:
    """sin(nu tau) at the half-step grid tau = j h / 2, j = 0 .. 2N-1 (one period)."""
    j = np.arange(2 * steps_per_period)
    return np.sin(np.pi * j / steps_per_period)


@njit(cache=True)
def _sin_at(n_mod, offset, h, nu):
    """sin(nu tau) at tau = n h + offset with n reduced modulo the period."""
    return math.sin(nu * (n_mod * h + offset))


@njit(cache=True, inline="always")
def _rk4(model, mode, x0, x1, H, k10, k11, s2, s3, p):
    """One classical RK4 step of length H from (x0, x1) given its first stage."""
    hh = 0.5 * H
    k20, k21 = M.rhs(model, mode, x0 + hh * k10, x1 + hh * k11, s2, p)
    k30, k31 = M.rhs(model, mode, x0 + hh * k20, x1 + hh * k21, s2, p)
    k40, k41 = M.rhs(model, mode, x0 + H * k30, x1 + H * k31, s3, p)
    w = H / 6.0
    return (x0 + w * (k10 + 2.0 * k20 + 2.0 * k30 + k40),
            x1 + w * (k11 + 2.0 * k21 + 2.0 * k31 + k41))


@njit(cache=True)
def _phi(kind, model, mode, x0, x1, k10, k11, c0, c1, c2, n_mod, off, theta, h, p):
    """Switching function after a substep of length theta (kind 0), or the net
    moment at rest on the barrier at offset off + theta (kind 1)."""
    nu = p[P_NU]
    if kind == 1:
        return -restoring(p[P_QI], p) + p[P_A] * _sin_at(n_mod, off + theta, h, nu)
    s2 = _sin_at(n_mod, off + 0.5 * theta, h, nu)
    s3 = _sin_at(n_mod, off + theta, h, nu)
    y0, y1 = _rk4(model, mode, x0, x1, theta, k10, k11, s2, s3, p)
    return c0 * y0 + c1 * y1 + c2


@njit(cache=True)
def _brent(kind, model, mode, x0, x1, k10, k11, c0, c1, c2, n_mod, off, h, p, a, fa, b, fb):
    """Brent's root finder for _phi on a bracket [a, b] with fa * fb <= 0."""
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    c, fc = a, fa
    d = b - a
    e = d
    for _ in range(MAX_BRENT_ITER):
        if (fb > 0.0) == (fc > 0.0):
            c, fc = a, fa
            d = b - a
            e = d
        if abs(fc) < abs(fb):
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 4.4e-16 * abs(b) + 1e-16
        m = 0.5 * (c - b)
        if abs(m) <= tol or abs(fb) <= LOCATE_FTOL:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:
                pp = 2.0 * m * s
                qq = 1.0 - s
            else:
                qq = fa / fc
                r = fb / fc
                pp = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0))
                qq = (qq - 1.0) * (r - 1.0) * (s - 1.0)
            if pp > 0.0:
                qq = -qq
            else:
                pp = -pp
            if 2.0 * pp < min(3.0 * m * qq - abs(tol * qq), abs(e * qq)):
                e = d
                d = pp / qq
            else:
                d = m
                e = m
        else:
            d = m
            e = m
        a, fa = b, fb
        if abs(d) > tol:
            b += d
        else:
            b += tol if m > 0 else -tol
        fb = _phi(kind, model, mode, x0, x1, k10, k11, c0, c1, c2, n_mod, off, b, h, p)
    return b


@njit(cache=True)
def _hermite_extremum(g0, g1, m0, m1, want_min):
    """Interior extremum of the cubic Hermite g(t), t in (0, 1), with values g0, g1
    and slopes m0, m1 (per unit t).  Returns (t, g(t)), or (-1, 0) if none."""
    A = 2.0 * g0 + m0 - 2.0 * g1 + m1
    B = -3.0 * g0 - 2.0 * m0 + 3.0 * g1 - m1
    C = m0
    best_t = -1.0
    best_g = 0.0
    # roots of 3A t^2 + 2B t + C
    qa = 3.0 * A
    qb = 2.0 * B
    if abs(qa) < 1e-300:
        cand0 = -C / qb if qb != 0.0 else -1.0
        cand1 = -1.0
    else:
        disc = qb * qb - 4.0 * qa * C
        if disc < 0.0:
            return -1.0, 0.0
        sq = math.sqrt(disc)
        qv = -0.5 * (qb + (sq if qb >= 0.0 else -sq))
        cand0 = qv / qa
        cand1 = C / qv if qv != 0.0 else -1.0
    for t in (cand0, cand1):
        if 0.0 < t < 1.0:
            g = ((A * t + B) * t + C) * t + g0
            if best_t < 0.0 or (want_min and g < best_g) or ((not want_min) and g > best_g):
                best_t = t
                best_g = g
    return best_t, best_g


@njit(cache=True)
def _surface_coeffs(model, mode, k, ns, p):
    if k < ns:
        return M.surface(model, mode, k, p)
    a0, a1, a2 = M.q_coeffs(model, mode, p)
    return -a0, -a1, p[P_QCAP] - a2


@njit(cache=True, inline="always")
def _surface_values(model, mode, k, ns, x0, x1, y0, y1, k0, k1, e0, e1, H, p):
    """Surface k over a step of length H from (x0, x1) with slope (k0, k1) to
    (y0, y1) with slope (e0, e1): its coefficients (c0, c1, c2), values g0, g1
    and scaled slopes d0, d1 at both ends (g = c0 x0 + c1 x1 + c2 > 0 inside).
    The one place these are evaluated: the scalar kernel and the lane kernel's
    screens must see the same numbers."""
    c0, c1, c2 = _surface_coeffs(model, mode, k, ns, p)
    g0 = c0 * x0 + c1 * x1 + c2
    g1 = c0 * y0 + c1 * y1 + c2
    d0 = (c0 * k0 + c1 * k1) * H
    d1 = (c0 * e0 + c1 * e1) * H
    return c0, c1, c2, g0, g1, d0, d1


# integer and float per-trajectory state vectors used by _advance_step
I_MODE, I_STUCK, I_NIMP, I_NSTICK, I_NEV, I_STATUS = range(6)
F_X0, F_X1, F_K0, F_K1, F_STUCKT, F_TEND = range(6)


@njit(cache=True)
def init_state(model, p, mode, x0, x1, table, ist, fst):
    """Fill the state vectors for a start at tau = 0 from native (mode, x0, x1).

    A start on the barrier moving into it (or at rest, pressed against it) with
    restitution < 1 and a post-impact speed below v_stick starts stuck."""
    r = p[P_R]
    q, dq = M.to_physical(model, mode, x0, x1, p)
    ist[:] = 0
    fst[:] = 0.0
    pressing0 = -restoring(p[P_QI], p) + p[P_A] * table[0]
    if q <= p[P_QI] and dq <= 0.0 and r < 1.0 and (-r * dq < p[P_VSTICK]) and pressing0 < 0.0:
        ist[I_STUCK] = 1
        ist[I_NSTICK] = 1
        mode, x0, x1 = M.stick_state(model, p)
    k10, k11 = M.rhs(model, mode, x0, x1, table[0], p)
    ist[I_MODE] = mode
    fst[F_X0] = x0
    fst[F_X1] = x1
    fst[F_K0] = k10
    fst[F_K1] = k11


@njit(cache=True)
def _advance_step(model, p, n, N, table, ist, fst, imp_t, imp_pre, imp_post, max_events):
    """Advance one trajectory over grid step n -> n + 1, with every event inside.

    ``ist``/``fst`` hold (mode, stuck, n_impacts, n_sticks, n_events, status) and
    (x0, x1, first RK stage at x, stuck time, tau_end); they are updated in place.
    """
    h = 2.0 * math.pi / p[P_NU] / N
    nu = p[P_NU]
    ns = M.n_surfaces(model)
    r = p[P_R]
    can_stick = r < 1.0
    vstick = p[P_VSTICK]
    cap_imp = imp_t.shape[0]
    mode = ist[I_MODE]
    stuck = ist[I_STUCK] != 0
    x0 = fst[F_X0]
    x1 = fst[F_X1]
    k10 = fst[F_K0]
    k11 = fst[F_K1]
    n_mod = n % N
    j = 2 * n_mod
    s_mid_grid = table[j + 1]
    s_end = table[(j + 2) % (2 * N)]
    off = 0.0
    ev_this_step = 0
    status = STATUS_OK
    while off < h:
        if stuck:
            # stay on the barrier until the net moment at rest turns positive
            f_end = -restoring(p[P_QI], p) + p[P_A] * s_end
            f_mid = -restoring(p[P_QI], p) + p[P_A] * _sin_at(n_mod, 0.5 * (off + h), h, nu)
            if f_end < 0.0 and f_mid < 0.0:
                fst[F_STUCKT] += h - off
                off = h
                break
            if f_mid >= 0.0 and f_end < 0.0:
                hi = 0.5 * (off + h)
                fhi = f_mid
            else:
                hi = h
                fhi = f_end
            f_off = -restoring(p[P_QI], p) + p[P_A] * _sin_at(n_mod, off, h, nu)
            if f_off >= 0.0:
                t_rel = off
            else:
                t_rel = off + _brent(1, model, mode, x0, x1, 0.0, 0.0, 0.0, 0.0, 0.0,
                                     n_mod, off, h, p, 0.0, f_off, hi - off, fhi)
            fst[F_STUCKT] += t_rel - off
            off = t_rel
            stuck = False
            mode, x0, x1 = M.stick_state(model, p)
            sv = _sin_at(n_mod, off, h, nu)
            k10, k11 = M.rhs(model, mode, x0, x1, sv, p)
            if off >= h:
                break
        H = h - off
        if off == 0.0:
            s2 = s_mid_grid
        else:
            s2 = _sin_at(n_mod, off + 0.5 * H, h, nu)
        y0, y1 = _rk4(model, mode, x0, x1, H, k10, k11, s2, s_end, p)
        e0, e1 = M.rhs(model, mode, y0, y1, s_end, p)
        # find the earliest crossing among the switching surfaces and capsize
        best_k = -1
        best_t = H
        for k in range(ns + 1):
            c0, c1, c2, g0, g1, d0, d1 = _surface_values(model, mode, k, ns, x0, x1, y0, y1,
                                                         k10, k11, e0, e1, H, p)
            lo = 0.0
            glo = g0
            hi = -1.0
            ghi = 0.0
            if g0 <= 0.0 and d0 < 0.0 and k < ns:
                # on the surface moving out of the region: cross at once
                hi = 0.0
            elif g1 < 0.0:
                hi = H
                ghi = g1
                if g0 <= 0.0:
                    # just left this surface (after an event): need a point inside
                    tm, gm = _hermite_extremum(g0, g1, d0, d1, False)
                    hi = 0.0
                    if tm > 0.0:
                        gt = _phi(0, model, mode, x0, x1, k10, k11, c0, c1, c2,
                                  n_mod, off, tm * H, h, p)
                        if gt > 0.0:
                            lo = tm * H
                            glo = gt
                            hi = H
            elif d0 < 0.0 and d1 > 0.0 and g0 > 0.0:
                tm, gm = _hermite_extremum(g0, g1, d0, d1, True)
                if tm > 0.0 and gm < 0.0:
                    gt = _phi(0, model, mode, x0, x1, k10, k11, c0, c1, c2,
                              n_mod, off, tm * H, h, p)
                    if gt < 0.0:
                        hi = tm * H
                        ghi = gt
            if hi < 0.0 or lo > best_t:
                continue
            if hi == 0.0:
                tk = 0.0
            else:
                tk = _brent(0, model, mode, x0, x1, k10, k11, c0, c1, c2,
                            n_mod, off, h, p, lo, glo, hi, ghi)
            if tk < best_t or best_k < 0:
                best_t = tk
                best_k = k
        if best_k < 0:
            x0, x1 = y0, y1
            k10, k11 = e0, e1
            off = h
            break
        # advance exactly to the crossing
        if best_t > 0.0:
            s2c = _sin_at(n_mod, off + 0.5 * best_t, h, nu)
            s3c = _sin_at(n_mod, off + best_t, h, nu)
            x0, x1 = _rk4(model, mode, x0, x1, best_t, k10, k11, s2c, s3c, p)
        off = off + best_t
        tau = n * h + off
        if best_k == ns:
            status = STATUS_CAPSIZED
            fst[F_TEND] = tau
            break
        ist[I_NEV] += 1
        ev_this_step += 1
        qb, dqb = M.to_physical(model, mode, x0, x1, p)
        mode, x0, x1 = M.event(model, mode, best_k, x0, x1, r, p)
        sv = _sin_at(n_mod, off, h, nu) if off < h else s_end
        if best_k == 0:
            qa, dqa = M.to_physical(model, mode, x0, x1, p)
            ni = ist[I_NIMP]
            if ni < cap_imp:
                imp_t[ni] = tau
                imp_pre[ni] = dqb
                imp_post[ni] = dqa
            ist[I_NIMP] = ni + 1
            pressing = -restoring(p[P_QI], p) + p[P_A] * sv
            if can_stick and pressing < 0.0 and (abs(dqa) < vstick or ev_this_step >= max_events):
                stuck = True
                ist[I_NSTICK] += 1
                mode, x0, x1 = M.stick_state(model, p)
        if ev_this_step >= max_events and not stuck:
            status = STATUS_OVERFLOW
            fst[F_TEND] = tau
            break
        k10, k11 = M.rhs(model, mode, x0, x1, sv, p)
    if stuck and status == STATUS_OK:
        # grid point reached while stuck: rest state, first stage for the release
        k10, k11 = M.rhs(model, mode, x0, x1, s_end, p)
    ist[I_MODE] = mode
    ist[I_STUCK] = 1 if stuck else 0
    ist[I_STATUS] = status
    fst[F_X0] = x0
    fst[F_X1] = x1
    fst[F_K0] = k10
    fst[F_K1] = k11


@njit(cache=True)
def integrate_kernel(model, p, mode, x0, x1, n_steps, N, table,
                     strobe, imp_t, imp_pre, imp_post, dense, max_events):
    """Integrate one trajectory over ``n_steps`` grid steps from tau = 0.

    Outputs are written in place: ``strobe[k]`` = physical (q, q') at tau = k T
    (rows after a capsize are NaN), impact times and pre/post-impact physical
    velocities up to the arrays' capacity, and, when ``dense`` has n_steps + 1
    rows, (q, q', x0, x1, mode) at every grid point.

    Returns (status, tau_end, mode, x0, x1, n_impacts, n_sticks, stuck_time, n_events).
    """
    h = 2.0 * math.pi / p[P_NU] / N
    ist = np.zeros(6, np.int64)
    fst = np.zeros(6)
    init_state(model, p, mode, x0, x1, table, ist, fst)
    fst[F_TEND] = n_steps * h
    want_dense = dense.shape[0] == n_steps + 1
    n_strobe = strobe.shape[0]
    q, dq = M.to_physical(model, ist[I_MODE], fst[F_X0], fst[F_X1], p)
    if n_strobe > 0:
        strobe[0, 0] = q
        strobe[0, 1] = dq
    if want_dense:
        _record_dense(dense, 0, q, dq, ist, fst)
    for n in range(n_steps):
        _advance_step(model, p, n, N, table, ist, fst, imp_t, imp_pre, imp_post, max_events)
        if ist[I_STATUS] != STATUS_OK:
            break
        if want_dense or (n + 1) % N == 0:
            q, dq = M.to_physical(model, ist[I_MODE], fst[F_X0], fst[F_X1], p)
            if want_dense:
                _record_dense(dense, n + 1, q, dq, ist, fst)
            kk = (n + 1) // N
            if (n + 1) % N == 0 and kk < n_strobe:
                strobe[kk, 0] = q
                strobe[kk, 1] = dq
    tau_end = fst[F_TEND]
    if ist[I_STATUS] != STATUS_OK:
        last = int(tau_end // (h * N)) + 1
        for kk in range(last, n_strobe):
            strobe[kk, 0] = np.nan
            strobe[kk, 1] = np.nan
        if want_dense:
            nlast = int(tau_end // h) + 1
            for i in range(nlast, n_steps + 1):
                for c in range(5):
                    dense[i, c] = np.nan
    return (ist[I_STATUS], tau_end, ist[I_MODE], fst[F_X0], fst[F_X1], ist[I_NIMP],
            ist[I_NSTICK], fst[F_STUCKT], ist[I_NEV])


@njit(cache=True, inline="always")
def _record_dense(dense, i, q, dq, ist, fst):
    dense[i, D_Q] = q
    dense[i, D_DQ] = dq
    dense[i, D_X0] = fst[F_X0]
    dense[i, D_X1] = fst[F_X1]
    dense[i, D_MODE] = ist[I_MODE]


@njit(cache=True)
def initial_state(model, q0, dq0, p):
    """Native (mode, x0, x1) from physical (q0, q0')."""
    f0 = -restoring(q0, p) + 0.0
    return M.from_physical(model, q0, dq0, f0, p)
