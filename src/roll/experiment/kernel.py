"""Kernel of the chapter-5 model (:mod:`roll.experiment.model`): field, surfaces, stepper.

Within a mode the field is smooth and integrated by classical RK4 on a grid
t_n = n h aligned with the principal wave period (h = 2 pi / Omega_1 / N).  Every
switching surface (barrier, phi' = 0, capsize at +-phi_c) is linear in the native
state; crossings are located by Brent's method on the RK4 substep (|g| <= 1e-13),
grazing crossings inside a step from the cubic Hermite interpolant of g, by the one
event machinery of :mod:`roll.integrate.events` (its Brent with the absolute
bracket tolerance ``XTOL`` = 1e-17, and its Hermite test), under the stepper
contract of :mod:`roll.integrate`.

Dry friction (stick-slip).  At phi' = 0 the body is at rest and the applied moment
M(t) = -Gamma(phi) + xi(t) is compared with N_eff: if |M| <= N_eff it *sticks*
(phi held, phi' = 0) until |M(t)| = N_eff, located by Brent with a Hermite check
for short excursions; otherwise it leaves at once in the direction of M, and the
friction term of the new mode opposes that direction.  The sign of phi' is never
decided by the integration itself, so there is no numerical chatter.  On the
barrier the body stays at rest while M <= N_eff (the barrier takes any moment
pressing into it).  Accumulating impacts (e < 1): an impact whose rebound speed
is below ``v_stick`` while M <= N_eff ends in sticking to the barrier; more than
``max_events`` events in one step also end in sticking when M <= N_eff and stop
the run with status ``event_overflow`` otherwise, so the work per run is bounded
by steps x events x Brent iterations for every input.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from roll.experiment.model import (
    FORM_RK, LAW_CONSTANT, LAW_VELOCITY, P_AQ, P_BARRIER, P_C1, P_C2, P_C3, P_C5, P_E,
    P_FORM, P_LAW, P_NEFF, P_PHICAP, P_PHII, P_RAMP, P_VSTICK, P_WN, P_ZETA,
)
from roll.integrate.events import brent, grazing_bracket, hermite_extremum, point_inside
from roll.integrate.kernel import STATUS_CAPSIZED, STATUS_OK, STATUS_OVERFLOW
from roll.models.common import sign_of

# switching surfaces
S_BARRIER, S_VELOCITY, S_CAP_POS, S_CAP_NEG = range(4)
N_SURF = 4

# absolute part of Brent's bracket tolerance here (the scalar kernel's is 1e-16:
# both are kept as they were, so that every result stays bit-identical)
XTOL = 1e-17

# integer / float state of one run (see advance_step)
I_MODE, I_STUCK, I_ON, I_NIMP, I_NSTICK, I_NEV, I_STATUS = range(7)
F_X0, F_X1, F_K, F_PHIS, F_TEND, F_STUCKT = range(6)
# stuck flags
FREE, STUCK_FRICTION, STUCK_BARRIER = 0, 1, 2
# columns of the impact log and the stick log
IMP_T, IMP_PRE, IMP_POST, IMP_E = range(4)
STK_T0, STK_T1, STK_PHI, STK_BARRIER = range(4)


@njit(cache=True)
def forcing(t, comps, p):
    """xi(t) = r(t) sum A_i cos(Omega_i t + eps_i), r the start-up ramp."""
    s = 0.0
    for i in range(comps.shape[0]):
        s += comps[i, 0] * math.cos(comps[i, 1] * t + comps[i, 2])
    tr = p[P_RAMP]
    if t < tr:
        s *= 0.5 * (1.0 - math.cos(math.pi * t / tr))
    return s


@njit(cache=True)
def forcing_rate(t, comps, p):
    """d xi / dt."""
    s = 0.0
    for i in range(comps.shape[0]):
        s -= comps[i, 0] * comps[i, 1] * math.sin(comps[i, 1] * t + comps[i, 2])
    tr = p[P_RAMP]
    if t < tr:
        c = 0.0
        for i in range(comps.shape[0]):
            c += comps[i, 0] * math.cos(comps[i, 1] * t + comps[i, 2])
        x = math.pi * t / tr
        s = s * 0.5 * (1.0 - math.cos(x)) + c * 0.5 * math.pi / tr * math.sin(x)
    return s


@njit(cache=True, inline="always")
def restoring(phi, p):
    """Gamma(phi) = omega_n^2 phi + C3 phi^3 + C5 phi^5 (eq. 5.22)."""
    f2 = phi * phi
    return phi * (p[P_WN] * p[P_WN] + f2 * (p[P_C3] + f2 * p[P_C5]))


@njit(cache=True)
def rhs(mode, x0, x1, K, t, p, comps):
    """Smooth field of the mode: eq. 5.12 (direct) or eq. 5.17 (Ivanov)."""
    xi = forcing(t, comps, p)
    if p[P_FORM] == FORM_RK:
        sv = sign_of(mode, 1)
        acc = (-2.0 * p[P_ZETA] * p[P_WN] * x1 - p[P_AQ] * x1 * abs(x1) - p[P_NEFF] * sv
               - restoring(x0, p) + xi)
        return x1, acc
    ss = sign_of(mode, 0)
    ssv = ss * sign_of(mode, 1)
    R = 1.0 - K * ssv
    phi = ss * x0 + p[P_PHII]
    moment = -restoring(phi, p) - p[P_NEFF] * ssv + xi
    dv = (-2.0 * p[P_ZETA] * p[P_WN] * x1 - p[P_AQ] * x1 * abs(R * x1)
          + ss * (1.0 + K * ssv) / (1.0 - K * K) * moment)
    return R * x1, dv


@njit(cache=True)
def to_physical(mode, x0, x1, K, p):
    """Physical (phi, phi') of the native state."""
    if p[P_FORM] == FORM_RK:
        return x0, x1
    ss = sign_of(mode, 0)
    R = 1.0 - K * ss * sign_of(mode, 1)
    return ss * x0 + p[P_PHII], ss * R * x1


@njit(cache=True)
def surface(mode, k, p):
    """Coefficients (c0, c1, c2) of g = c0 x0 + c1 x1 + c2 >= 0 inside the mode;
    (0, 0, 1) marks an inactive surface."""
    direct = p[P_FORM] == FORM_RK
    if k == S_BARRIER:
        if p[P_BARRIER] == 0.0:
            return 0.0, 0.0, 1.0
        if direct:
            return 1.0, 0.0, -p[P_PHII]
        return sign_of(mode, 0), 0.0, 0.0
    if k == S_VELOCITY:
        return 0.0, sign_of(mode, 1), 0.0
    if k == S_CAP_POS:
        if direct:
            return -1.0, 0.0, p[P_PHICAP]
        return -sign_of(mode, 0), 0.0, p[P_PHICAP] - p[P_PHII]
    if p[P_BARRIER] != 0.0:
        return 0.0, 0.0, 1.0
    return 1.0, 0.0, p[P_PHICAP]


@njit(cache=True)
def native_rest(mode, phis, sigma, at_barrier, K, p):
    """Native state at rest at phi = phis about to move in direction sigma."""
    if p[P_FORM] == FORM_RK:
        m = (mode & 1) | (2 if sigma < 0.0 else 0)
        return m, phis, 0.0
    if at_barrier:
        ss = 1.0
        m0 = 0
    else:
        ss = sign_of(mode, 0)
        m0 = mode & 1
    m = m0 | (2 if sigma * ss < 0.0 else 0)
    return m, ss * (phis - p[P_PHII]), 0.0


@njit(cache=True)
def native_moving(phi, dphi, K, p):
    """Native (mode, x0, x1) of a physical state with dphi != 0 (phi >= phi_i)."""
    if p[P_FORM] == FORM_RK:
        return (2 if dphi < 0.0 else 0), phi, dphi
    sV = 1.0 if dphi > 0.0 else -1.0
    return (2 if sV < 0.0 else 0), phi - p[P_PHII], dphi / (1.0 - K * sV)


@njit(cache=True, inline="always")
def rk4(mode, x0, x1, K, t, H, k10, k11, p, comps):
    """One classical RK4 step of length H from (x0, x1) at time t, first stage given.

    Not :func:`roll.integrate.rk4.rk4`: the wave moment is evaluated at the stage
    times (a sum of harmonics with a ramp), not read from a sine table; the stage
    arithmetic is the same."""
    hh = 0.5 * H
    k20, k21 = rhs(mode, x0 + hh * k10, x1 + hh * k11, K, t + hh, p, comps)
    k30, k31 = rhs(mode, x0 + hh * k20, x1 + hh * k21, K, t + hh, p, comps)
    k40, k41 = rhs(mode, x0 + H * k30, x1 + H * k31, K, t + H, p, comps)
    w = H / 6.0
    return (x0 + w * (k10 + 2.0 * k20 + 2.0 * k30 + k40),
            x1 + w * (k11 + 2.0 * k21 + 2.0 * k31 + k41))


@njit(cache=True)
def switching_after(theta, args):
    """The function :func:`~roll.integrate.events.brent` zeroes for a crossing: g =
    c0 x0 + c1 x1 + c2 after an RK4 substep of length theta from (x0, x1) at t0.
    ``args`` = (mode, x0, x1, K, t0, k10, k11, c0, c1, c2, p, comps)."""
    mode, x0, x1, K, t0, k10, k11, c0, c1, c2, p, comps = args
    y0, y1 = rk4(mode, x0, x1, K, t0, theta, k10, k11, p, comps)
    return c0 * y0 + c1 * y1 + c2


@njit(cache=True)
def release_margin(theta, args):
    """The function zeroed for a release: M - N_eff (kind 1) or -M - N_eff (kind 2)
    at t0 + theta for a body at rest at phis.  ``args`` = (kind, phis, t0, p, comps)."""
    kind, phis, t0, p, comps = args
    m = -restoring(phis, p) + forcing(t0 + theta, comps, p)
    return (m - p[P_NEFF]) if kind == 1 else (-m - p[P_NEFF])


@njit(cache=True)
def restitution_at(v, p):
    """Coefficient of restitution at impact speed v: constant e or eq. 5.23, in (0, 1]."""
    if p[P_LAW] == LAW_CONSTANT:
        return p[P_E]
    e = math.exp(p[P_C1] * v + p[P_C2] * v * v)
    return min(max(e, 1e-300), 1.0)


@njit(cache=True)
def release_time(stuck, phis, t0, H, p, comps):
    """Earliest theta in [0, H] at which a body at rest at phis starts to move:
    kind 1 when M - N_eff reaches 0 (moves up), kind 2 when -M - N_eff does (moves
    down; not on the barrier).  Returns (theta, kind) or (-1, 0)."""
    best_t = -1.0
    best_kind = 0
    for kind in (1, 2):
        if kind == 2 and stuck == STUCK_BARRIER:
            continue
        sg = 1.0 if kind == 1 else -1.0
        args = (kind, phis, t0, p, comps)
        f0 = release_margin(0.0, args)
        f1 = release_margin(H, args)
        d0 = sg * forcing_rate(t0, comps, p) * H
        d1 = sg * forcing_rate(t0 + H, comps, p) * H
        if f0 >= 0.0:
            if d0 > 0.0 or (d0 == 0.0 and f0 > 0.0):
                return 0.0, kind
            f0 = -1e-300  # on the threshold, moving back: look for the next crossing
        tk = -1.0
        if f1 >= 0.0:
            tk = brent(release_margin, args, 0.0, f0, H, f1, XTOL)
        elif d0 > 0.0 and d1 < 0.0:
            tm, gm = hermite_extremum(f0, f1, d0, d1, False)
            if tm > 0.0:
                ft = release_margin(tm * H, args)
                if ft >= 0.0:
                    tk = brent(release_margin, args, 0.0, f0, tm * H, ft, XTOL)
        if tk >= 0.0 and (best_t < 0.0 or tk < best_t):
            best_t = tk
            best_kind = kind
    return best_t, best_kind


@njit(cache=True)
def start_stick(ist, fst, stk, t, phis, kind):
    """Begin a sticking episode of ``kind`` at time t and angle phis (logged in stk)."""
    ist[I_STUCK] = kind
    fst[F_PHIS] = phis
    ns = ist[I_NSTICK]
    if ns < stk.shape[0]:
        stk[ns, STK_T0] = t
        stk[ns, STK_T1] = np.nan
        stk[ns, STK_PHI] = phis
        stk[ns, STK_BARRIER] = 1.0 if kind == STUCK_BARRIER else 0.0
    ist[I_NSTICK] = ns + 1


@njit(cache=True)
def advance_step(p, comps, n, h, ist, fst, imp, stk, max_events):
    """Advance one run over grid step n -> n + 1 with every event inside."""
    t_n = n * h
    mode = ist[I_MODE]
    on = ist[I_ON]
    x0 = fst[F_X0]
    x1 = fst[F_X1]
    K = fst[F_K]
    off = 0.0
    ev = 0
    status = STATUS_OK
    while off < h:
        stuck = ist[I_STUCK]
        if stuck != FREE:
            phis = fst[F_PHIS]
            H = h - off
            tk, kind = release_time(stuck, phis, t_n + off, H, p, comps)
            if tk < 0.0:
                fst[F_STUCKT] += H
                off = h
                break
            fst[F_STUCKT] += tk
            off += tk
            ns = ist[I_NSTICK] - 1
            if 0 <= ns < stk.shape[0]:
                stk[ns, STK_T1] = t_n + off
            sigma = 1.0 if kind == 1 else -1.0
            mode, x0, x1 = native_rest(mode, phis, sigma, stuck == STUCK_BARRIER, K, p)
            on = (1 << S_VELOCITY) | ((1 << S_BARRIER) if stuck == STUCK_BARRIER else 0)
            ist[I_STUCK] = FREE
            if off >= h:
                break
        H = h - off
        t0 = t_n + off
        k10, k11 = rhs(mode, x0, x1, K, t0, p, comps)
        y0, y1 = rk4(mode, x0, x1, K, t0, H, k10, k11, p, comps)
        e0, e1 = rhs(mode, y0, y1, K, t0 + H, p, comps)
        best_k = -1
        best_t = H
        for k in range(N_SURF):
            c0, c1, c2 = surface(mode, k, p)
            if c0 == 0.0 and c1 == 0.0:
                continue
            g0 = c0 * x0 + c1 * x1 + c2
            g1 = c0 * y0 + c1 * y1 + c2
            d0 = (c0 * k10 + c1 * k11) * H
            d1 = (c0 * e0 + c1 * e1) * H
            lo = 0.0
            glo = g0
            hi = -1.0
            ghi = 0.0
            if (on >> k) & 1:
                # sitting on surface k after an event: a crossing needs a point inside
                if g1 < 0.0:
                    hi = 0.0
                    # the arguments of g are packed only where needed: the tuple holds
                    # two arrays, and packing them costs two reference counts
                    args = (mode, x0, x1, K, t0, k10, k11, c0, c1, c2, p, comps)
                    inside, t_in, g_in = point_inside(switching_after, args, g0, g1, d0, d1, H)
                    if inside:
                        lo = t_in
                        glo = g_in
                        hi = H
                        ghi = g1
            elif g0 <= 0.0 and d0 < 0.0:
                hi = 0.0
            elif g1 < 0.0:
                hi = H
                ghi = g1
            elif g0 > 0.0 and d0 < 0.0 and d1 > 0.0:
                args = (mode, x0, x1, K, t0, k10, k11, c0, c1, c2, p, comps)
                hi, ghi = grazing_bracket(switching_after, args, g0, g1, d0, d1, H)
            if hi < 0.0 or lo > best_t:
                continue
            if hi == 0.0:
                tk = 0.0
            else:
                args = (mode, x0, x1, K, t0, k10, k11, c0, c1, c2, p, comps)
                tk = brent(switching_after, args, lo, glo, hi, ghi, XTOL)
            if best_k < 0 or tk < best_t:
                best_t = tk
                best_k = k
        if best_k < 0:
            x0, x1 = y0, y1
            off = h
            on = 0
            break
        if best_t > 0.0:
            x0, x1 = rk4(mode, x0, x1, K, t0, best_t, k10, k11, p, comps)
        off += best_t
        t = t_n + off
        if best_k == S_CAP_POS or best_k == S_CAP_NEG:
            status = STATUS_CAPSIZED
            fst[F_TEND] = t
            break
        ev += 1
        ist[I_NEV] += 1
        phi, dphi = to_physical(mode, x0, x1, K, p)
        if best_k == S_BARRIER:
            v = abs(dphi)
            e_n = restitution_at(v, p)
            vplus = e_n * v
            ni = ist[I_NIMP]
            if ni < imp.shape[0]:
                imp[ni, IMP_T] = t
                imp[ni, IMP_PRE] = dphi
                imp[ni, IMP_POST] = vplus
                imp[ni, IMP_E] = e_n
            ist[I_NIMP] = ni + 1
            if p[P_FORM] == FORM_RK:
                x0 = p[P_PHII]
                x1 = vplus
                mode = 0
            else:
                # flip sgn(S), snap S = 0; V keeps its sign, K of the new half-space
                mode = mode ^ 1
                if p[P_LAW] == LAW_VELOCITY:
                    K = (1.0 - e_n) / (1.0 + e_n)
                ss = sign_of(mode, 0)
                R = 1.0 - K * ss * sign_of(mode, 1)
                x0 = 0.0
                x1 = vplus / (ss * R)
            on = 1 << S_BARRIER
            m = -restoring(p[P_PHII], p) + forcing(t, comps, p)
            if m <= p[P_NEFF] and (vplus < p[P_VSTICK] or ev >= max_events):
                mode, x0, x1 = native_rest(mode, p[P_PHII], 1.0, True, K, p)
                start_stick(ist, fst, stk, t, p[P_PHII], STUCK_BARRIER)
        else:
            m = -restoring(phi, p) + forcing(t, comps, p)
            if abs(m) <= p[P_NEFF]:
                mode, x0, x1 = native_rest(mode, phi, 1.0, False, K, p)
                start_stick(ist, fst, stk, t, phi, STUCK_FRICTION)
            else:
                mode, x0, x1 = native_rest(mode, phi, 1.0 if m > 0.0 else -1.0, False, K, p)
                on = 1 << S_VELOCITY
        if ev >= max_events and ist[I_STUCK] == FREE:
            status = STATUS_OVERFLOW
            fst[F_TEND] = t
            break
    ist[I_MODE] = mode
    ist[I_ON] = on
    ist[I_STATUS] = status
    fst[F_X0] = x0
    fst[F_X1] = x1
    fst[F_K] = K


@njit(cache=True)
def integrate(p, comps, phi0, dphi0, n_steps, h, dense, imp, stk, max_events):
    """Integrate from (phi0, phi0') at t = 0 over n_steps grid steps of length h.

    ``dense`` (n_steps + 1, 3) receives (phi, phi', stuck) at every grid point
    (NaN after a capsize or overflow); ``imp`` the impacts (t, phi'_-, |phi'_+|, e)
    and ``stk`` the sticking episodes (t_start, t_end, phi, on_barrier), up to
    their capacity.  Returns (status, t_end, n_impacts, n_sticks, n_events,
    stuck_time)."""
    ist = np.zeros(7, np.int64)
    fst = np.zeros(6)
    K = (1.0 - p[P_E]) / (1.0 + p[P_E]) if p[P_LAW] == LAW_CONSTANT else 0.0
    fst[F_K] = K
    fst[F_TEND] = n_steps * h
    m0 = -restoring(phi0, p) + forcing(0.0, comps, p)
    if dphi0 != 0.0:
        mode, x0, x1 = native_moving(phi0, dphi0, K, p)
    elif abs(m0) <= p[P_NEFF] or (p[P_BARRIER] != 0.0 and phi0 <= p[P_PHII]
                                   and m0 <= p[P_NEFF]):
        at_b = p[P_BARRIER] != 0.0 and phi0 <= p[P_PHII]
        mode, x0, x1 = native_rest(0, phi0, 1.0, at_b, K, p)
        start_stick(ist, fst, stk, 0.0, phi0, STUCK_BARRIER if at_b else STUCK_FRICTION)
    else:
        mode, x0, x1 = native_rest(0, phi0, 1.0 if m0 > 0.0 else -1.0,
                                    p[P_BARRIER] != 0.0 and phi0 <= p[P_PHII], K, p)
        ist[I_ON] = 1 << S_VELOCITY
    ist[I_MODE] = mode
    fst[F_X0] = x0
    fst[F_X1] = x1
    dense[0, 0] = phi0
    dense[0, 1] = dphi0
    dense[0, 2] = 1.0 if ist[I_STUCK] != FREE else 0.0
    last = n_steps
    for n in range(n_steps):
        advance_step(p, comps, n, h, ist, fst, imp, stk, max_events)
        if ist[I_STATUS] != STATUS_OK:
            last = n
            break
        phi, dphi = to_physical(ist[I_MODE], fst[F_X0], fst[F_X1], fst[F_K], p)
        if ist[I_STUCK] != FREE:
            phi = fst[F_PHIS]
            dphi = 0.0
        dense[n + 1, 0] = phi
        dense[n + 1, 1] = dphi
        dense[n + 1, 2] = 1.0 if ist[I_STUCK] != FREE else 0.0
    for i in range(last + 1, n_steps + 1):
        for c in range(3):
            dense[i, c] = np.nan
    return (ist[I_STATUS], fst[F_TEND], ist[I_NIMP], ist[I_NSTICK], ist[I_NEV],
            fst[F_STUCKT])


