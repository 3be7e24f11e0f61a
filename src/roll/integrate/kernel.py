"""The scalar stepper: event-aligned fixed-step RK4 over any model of :mod:`roll.models`.

The step is h = (2 pi / nu) / N with N = ``steps_per_period``, so that grid point
n sits at tau_n = n h and every N-th point is a stroboscopic (Poincare) sample
(:mod:`roll.integrate.rk4`).  Crossings are located by :mod:`roll.integrate.events`.

Within a step the mode is frozen and the smooth field of that mode is integrated.
After each (sub)step every switching function g_k (linear in the native state,
``g >= 0`` inside the mode) is checked:

* ``g(end) < 0``: the step left the region; the crossing offset theta is found
  by Brent's method on phi(theta) = g(RK4 substep of length theta)
  (:func:`switching_after`), to ``|phi| <= LOCATE_FTOL`` (1e-13);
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
from roll.integrate.events import XTOL, brent, grazing_bracket, point_inside, surface_values
from roll.integrate.forcing import arrivals_in_step, forcing_value, grid_index, kicked
from roll.integrate.rk4 import rk4
from roll.models.common import restoring
from roll.params import P_A, P_NU, P_QI, P_R, P_VSTICK

STATUS_OK, STATUS_CAPSIZED, STATUS_OVERFLOW = 0, 1, 2
STATUS_MEANINGS = ("completed", "capsized", "event_overflow")

# dense output columns
D_Q, D_DQ, D_X0, D_X1, D_MODE = range(5)


@njit(cache=True)
def switching_after(theta, args):
    """The function :func:`~roll.integrate.events.brent` zeroes for a crossing: the
    switching function g = c0 x0 + c1 x1 + c2 after an RK4 substep of length theta.
    ``args`` = (model, mode, x0, x1, k10, k11, c0, c1, c2, n_mod, off, h, p, comp)
    (``comp``: the forcing source, :mod:`roll.integrate.forcing`)."""
    model, mode, x0, x1, k10, k11, c0, c1, c2, n_mod, off, h, p, comp = args
    nu = p[P_NU]
    s2 = forcing_value(comp, n_mod, off + 0.5 * theta, h, nu)
    s3 = forcing_value(comp, n_mod, off + theta, h, nu)
    y0, y1 = rk4(model, mode, x0, x1, theta, k10, k11, s2, s3, p)
    return c0 * y0 + c1 * y1 + c2


@njit(cache=True)
def pressing_at(theta, args):
    """The function zeroed for a release from the barrier: the net moment at rest
    on the barrier at offset off + theta.  ``args`` = (n_mod, off, h, p, comp)."""
    n_mod, off, h, p, comp = args
    return -restoring(p[P_QI], p) + p[P_A] * forcing_value(comp, n_mod, off + theta, h,
                                                           p[P_NU])


# integer and float per-trajectory state vectors used by advance_step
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
def advance_step(model, p, n, N, table, ist, fst, imp_t, imp_pre, imp_post, max_events,
                 comp=None):
    """Advance one trajectory over grid step n -> n + 1, with every event inside.

    ``ist``/``fst`` hold (mode, stuck, n_impacts, n_sticks, n_events, status) and
    (x0, x1, first RK stage at x, stuck time, tau_end); they are updated in place.
    ``table``/``comp``: the forcing source (:mod:`roll.integrate.forcing`): the
    one-period sine table and None (harmonic), or the trajectory's periodic forcing
    table row and (that row, ice times t_m, ice J_m), each ice arrival a forced
    event inside its step.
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
    n_mod, j, j_end = grid_index(n, table.shape[0])
    s_mid_grid = table[j + 1]
    s_end = table[j_end]
    off = 0.0
    ia = 0  # ice arrivals of this step: [ia, ia_end) (forced runs)
    ia_end = 0
    if comp is not None:
        ia, ia_end = arrivals_in_step(comp[1], n_mod, h)
    ev_this_step = 0
    status = STATUS_OK
    while off < h:
        if stuck:
            # stay on the barrier until the net moment at rest turns positive
            f_end = -restoring(p[P_QI], p) + p[P_A] * s_end
            f_mid = -restoring(p[P_QI], p) + p[P_A] * forcing_value(comp, n_mod,
                                                                   0.5 * (off + h), h, nu)
            stays = f_end < 0.0 and f_mid < 0.0
            t_rel = h
            if not stays:
                if f_mid >= 0.0 and f_end < 0.0:
                    hi = 0.5 * (off + h)
                    fhi = f_mid
                else:
                    hi = h
                    fhi = f_end
                f_off = -restoring(p[P_QI], p) + p[P_A] * forcing_value(comp, n_mod, off, h,
                                                                       nu)
                if f_off >= 0.0:
                    t_rel = off
                else:
                    t_rel = off + brent(pressing_at, (n_mod, off, h, p, comp), 0.0, f_off,
                                        hi - off, fhi, XTOL)
            kick = 0.0
            if comp is not None:
                # ice while stuck: the first impulse away from the barrier releases
                while ia < ia_end:
                    ta = min(comp[1][ia] - n_mod * h, h)
                    if ta >= t_rel:
                        break
                    ia += 1
                    if comp[2][ia - 1] > 0.0 and ta >= off:
                        kick = comp[2][ia - 1]
                        t_rel = ta
                        stays = False
                        break
            if stays:
                fst[F_STUCKT] += h - off
                off = h
                break
            fst[F_STUCKT] += t_rel - off
            off = t_rel
            stuck = False
            mode, x0, x1 = M.stick_state(model, p)
            sv = forcing_value(comp, n_mod, off, h, nu)
            if comp is not None:
                if kick != 0.0:
                    mode, x0, x1 = kicked(model, mode, x0, x1, kick, sv, p)
            k10, k11 = M.rhs(model, mode, x0, x1, sv, p)
            if off >= h:
                break
        H = h - off
        if off == 0.0:
            s2 = s_mid_grid
        else:
            s2 = forcing_value(comp, n_mod, off + 0.5 * H, h, nu)
        y0, y1 = rk4(model, mode, x0, x1, H, k10, k11, s2, s_end, p)
        e0, e1 = M.rhs(model, mode, y0, y1, s_end, p)
        # find the earliest crossing among the switching surfaces and capsize
        best_k = -1
        best_t = H
        for k in range(ns + 1):
            c0, c1, c2, g0, g1, d0, d1 = surface_values(model, mode, k, ns, x0, x1, y0, y1,
                                                         k10, k11, e0, e1, H, p)
            args = (model, mode, x0, x1, k10, k11, c0, c1, c2, n_mod, off, h, p, comp)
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
                    hi = 0.0
                    inside, t_in, g_in = point_inside(switching_after, args, g0, g1, d0, d1, H)
                    if inside:
                        lo = t_in
                        glo = g_in
                        hi = H
            elif d0 < 0.0 and d1 > 0.0 and g0 > 0.0:
                hi, ghi = grazing_bracket(switching_after, args, g0, g1, d0, d1, H)
            if hi < 0.0 or lo > best_t:
                continue
            if hi == 0.0:
                tk = 0.0
            else:
                tk = brent(switching_after, args, lo, glo, hi, ghi, XTOL)
            if tk < best_t or best_k < 0:
                best_t = tk
                best_k = k
        ice_now = False
        if comp is not None:
            # the next ice arrival is a forced event if it comes first
            if ia < ia_end:
                ta = max(min(comp[1][ia] - n_mod * h, h) - off, 0.0)
                if ta <= best_t:
                    best_t = ta
                    ice_now = True
        if best_k < 0 and not ice_now:
            x0, x1 = y0, y1
            k10, k11 = e0, e1
            off = h
            break
        # advance exactly to the crossing
        if best_t > 0.0:
            s2c = forcing_value(comp, n_mod, off + 0.5 * best_t, h, nu)
            s3c = forcing_value(comp, n_mod, off + best_t, h, nu)
            x0, x1 = rk4(model, mode, x0, x1, best_t, k10, k11, s2c, s3c, p)
        off = off + best_t
        tau = n * h + off
        if comp is not None:
            if ice_now:
                sv = forcing_value(comp, n_mod, off, h, nu) if off < h else s_end
                mode, x0, x1 = kicked(model, mode, x0, x1, comp[2][ia], sv, p)
                ia += 1
                k10, k11 = M.rhs(model, mode, x0, x1, sv, p)
                continue
        if best_k == ns:
            status = STATUS_CAPSIZED
            fst[F_TEND] = tau
            break
        ist[I_NEV] += 1
        ev_this_step += 1
        qb, dqb = M.to_physical(model, mode, x0, x1, p)
        mode, x0, x1 = M.event(model, mode, best_k, x0, x1, r, p)
        sv = forcing_value(comp, n_mod, off, h, nu) if off < h else s_end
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
                     strobe, imp_t, imp_pre, imp_post, dense, max_events, comp=None):
    """Integrate one trajectory over ``n_steps`` grid steps from tau = 0.

    Outputs are written in place: ``strobe[k]`` = physical (q, q') at tau = k T
    (rows after a capsize are NaN), impact times and pre/post-impact physical
    velocities up to the arrays' capacity, and, when ``dense`` has n_steps / s + 1
    rows for a divisor s of n_steps, (q, q', x0, x1, mode) at every s-th grid
    point (s = 1: every grid point; s = m: the requested grid of a run the step
    guard refined by m, see :meth:`roll.params.Numerics.refinement`).
    ``table``/``comp`` are the forcing source (:func:`advance_step`).

    Returns (status, tau_end, mode, x0, x1, n_impacts, n_sticks, stuck_time, n_events).
    """
    h = 2.0 * math.pi / p[P_NU] / N
    ist = np.zeros(6, np.int64)
    fst = np.zeros(6)
    init_state(model, p, mode, x0, x1, table, ist, fst)
    fst[F_TEND] = n_steps * h
    n_dense = dense.shape[0] - 1
    want_dense = n_dense > 0 and n_steps % n_dense == 0
    stride = n_steps // n_dense if want_dense else 1
    n_strobe = strobe.shape[0]
    q, dq = M.to_physical(model, ist[I_MODE], fst[F_X0], fst[F_X1], p)
    if n_strobe > 0:
        strobe[0, 0] = q
        strobe[0, 1] = dq
    if want_dense:
        record_dense(dense, 0, q, dq, ist, fst)
    for n in range(n_steps):
        if comp is None:  # one signature of advance_step for every harmonic caller
            advance_step(model, p, n, N, table, ist, fst, imp_t, imp_pre, imp_post,
                         max_events, None)
        else:
            advance_step(model, p, n, N, table, ist, fst, imp_t, imp_pre, imp_post,
                         max_events, comp)
        if ist[I_STATUS] != STATUS_OK:
            break
        at_dense = want_dense and (n + 1) % stride == 0
        if at_dense or (n + 1) % N == 0:
            q, dq = M.to_physical(model, ist[I_MODE], fst[F_X0], fst[F_X1], p)
            if at_dense:
                record_dense(dense, (n + 1) // stride, q, dq, ist, fst)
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
            nlast = int(tau_end // h) // stride + 1
            for i in range(nlast, n_dense + 1):
                for c in range(5):
                    dense[i, c] = np.nan
    return (ist[I_STATUS], tau_end, ist[I_MODE], fst[F_X0], fst[F_X1], ist[I_NIMP],
            ist[I_NSTICK], fst[F_STUCKT], ist[I_NEV])


@njit(cache=True, inline="always")
def record_dense(dense, i, q, dq, ist, fst):
    """Row i of the dense output: (q, q', x0, x1, mode) of the state vectors."""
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


@njit(cache=True)
def initial_states(model, q0s, dq0s, p):
    """Native states (n, 3) = (mode, x0, x1) of physical (q0s[i], dq0s[i]), by
    :func:`initial_state`: the starting states the lane kernel takes."""
    out = np.empty((q0s.shape[0], 3))
    for i in range(q0s.shape[0]):
        mode, x0, x1 = initial_state(model, q0s[i], dq0s[i], p)
        out[i, 0] = mode
        out[i, 1] = x0
        out[i, 2] = x1
    return out
