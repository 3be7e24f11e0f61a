"""Lockstep lanes: many trajectories advanced together, one grid step at a time.

All lanes of a block share the forcing phase (the step index modulo N), so the
stage values of sin(nu tau) are scalars read once from the table and the RK4
stage arithmetic runs as a vectorisable loop over lanes (the *fast path*).  A
lane goes through the scalar event-handling step :func:`roll.integrate.kernel.advance_step`
(the *slow path*) whenever the scalar kernel's own candidate test
(:func:`_exact_candidate`) says an event could happen in the step.  Two cheaper
tests, each a superset of it, pick the lanes to test: a branch-free screen in the
fast path (the model's :func:`roll.models.screen`, signs only) and, for the lanes it flags, a scalar bound
on the Hermite minimum (:func:`_maybe_candidate`).  So a lane's result is
bit-identical to the scalar kernel's whatever the lane width or thread count.
Lanes that capsize or finish are retired and refilled with the next initial
condition at the next period boundary (tau = k T, where a new trajectory's
forcing phase is zero).

Layout.  The L lanes of a block are grouped in chunks of :data:`W` lanes (a
compile-time constant, so that the lane loop of a chunk is straight-line SIMD
code; L is rounded up to whole chunks, the extra lanes stay idle).  The whole lane
state of a block lives in one float64 array ``S``: chunk c holds :data:`NFIELD`
fields of W values each: two state buffers (x, first RK stage k) that swap roles
every step, and the mode (as a float).  One array with fields at constant offsets
lets LLVM prove that the loads and stores of a chunk step never alias, so no
runtime alias checks run per step, and the step is inlined in the block loop: no
call, no reference counting, no argument unpacking.  The screen returns the
flagged lanes of a chunk as a bit mask, so a step with no flagged lane costs one
test.  Lanes that are idle or have finished hold NaN states, which no screen test
flags.  When no initial conditions are left, the live lanes are packed into the
first chunks at each period boundary, so that the tail of a block does not step
empty chunks.  The block loop asks LLVM for 512-bit vectors where the CPU has
them (:func:`_prefer_wide_vectors`).

Forced runs (:mod:`roll.integrate.forced`).  With a per-trajectory forcing the lanes
no longer share stage values: each lane's F[2n + 1], F[2n + 2] are gathered into two
more fields of its chunk (FLD_F2, FLD_F3) before the chunk step, and the fast path
reads them there (a compile-time variant of the same loop; the harmonic loop reads
the two scalars as before).  A lane with an ice arrival in the step takes the slow
path.  The source of the forcing is :mod:`roll.integrate.forcing`.
"""
from __future__ import annotations

import numpy as np
from numba import carray, njit, prange, types
from numba.cpython.unsafe.numbers import trailing_zeros
from numba.extending import intrinsic

from roll import models as M
from roll.integrate.events import hermite_extremum, surface_coeffs, surface_values
from roll.integrate.kernel import (
    F_K0, F_K1, F_TEND, F_X0, F_X1, I_MODE, I_NIMP, I_NSTICK, I_STATUS, I_STUCK,
    STATUS_OK, advance_step, init_state,
)
from roll.integrate.forcing import arrival_step
from roll.integrate.rk4 import rk4
from roll.params import P_NU

W = 16  # lanes per chunk (4 AVX2 / 2 AVX-512 vectors of float64)
# fields of a chunk in S, W values each: two (x0, x1, k0, k1) buffers, mode, and the
# per-lane forcing at the step's mid and end (forced runs only)
BUF_A, BUF_B, FLD_MODE, FLD_F2, FLD_F3 = 0, 4, 8, 9, 10
NFIELD = 11
CHUNK = NFIELD * W


@intrinsic
def _prefer_wide_vectors(typingctx):
    """Ask LLVM to vectorise the calling function with 512-bit vectors where the
    CPU has them (the x86 default for AVX-512 CPUs is 256 bits).  Lanes compute
    the same IEEE operations at any width, so this changes timing only."""
    def codegen(context, builder, signature, args):
        try:  # a string attribute; llvmlite's attribute set only knows enum attributes
            set.add(builder.function.attributes, '"prefer-vector-width"="512"')
        except Exception:  # pragma: no cover - an llvmlite without this layout
            pass
        return context.get_dummy_value()
    return types.none(), codegen


@intrinsic
def _data_pointer(typingctx, arr):
    """Pointer to the data of a contiguous array (see :func:`_unowned`)."""
    if not isinstance(arr, types.Array) or arr.layout != "C":
        return None

    def codegen(context, builder, signature, args):
        return context.make_array(signature.args[0])(context, builder, args[0]).data
    return types.CPointer(arr.dtype)(arr), codegen


@njit(cache=True, inline="always")
def _unowned(arr):
    """A flat view of the C-contiguous ``arr`` that holds no reference to it.

    Passing an array to a jitted function increments and decrements its
    reference count, two atomic operations (which also drain the store buffer)
    per array and call; for the slow-path step they cost as much as a fifth of
    the event handling, and an inlined function taking an array costs them at
    every call too.  A view without an owner makes them no-ops.  The caller keeps
    ``arr`` alive past the last use of the view (:func:`_keep_alive`)."""
    return carray(_data_pointer(arr), arr.size)


@njit(cache=True)
def _keep_alive(a, b, c):
    """A use of the owners of :func:`_unowned` views, after the last use of the views."""
    return a.size + b.size + c.size


@njit(cache=True)
def _screen_valid(model, p):
    """Whether the model's switching surfaces are, in every mode, those its screen
    (:func:`roll.models.screen`) is written for (:func:`roll.models.screened_surface`).
    If not (a model was changed), the lane kernel puts every lane through the exact
    test at every step: slower, still exact."""
    ns = M.n_surfaces(model)
    for mode in range(4):
        for k in range(ns + 1):
            c = surface_coeffs(model, mode, k, ns, p)
            w = M.screened_surface(model, mode, k, p)
            if c[0] != w[0] or c[1] != w[1] or c[2] != w[2]:
                return False
    return True


@njit(cache=True, inline="always")
def _maybe_candidate(model, mode, ns, x0, x1, y0, y1, k0, k1, e0, e1, H, p):
    """False only if :func:`_exact_candidate` is false for every surface; cheap.

    It is the exact test with the cubic Hermite minimum replaced by a bound: with
    d0 < 0 < d1 the Hermite basis gives g(t) >= min(g0, g1) - (4/27)(|d0| + |d1|)
    on [0, 1], and the rounding error of evaluating the cubic in
    :func:`roll.integrate.events.hermite_extremum` is below 1e-13 (|g0| + |g1| + |d0| +
    |d1|), so where min(g0, g1) > (|d0| + |d1|) / 4 + 1e-12 (|g0| + |g1|) the
    computed minimum is positive and the exact test is false.  This rejects the
    turning points of q far from both surfaces (screened, as the screen only
    looks at signs) without the Hermite root solve."""
    for k in range(ns + 1):
        _, _, _, g0, g1, d0, d1 = surface_values(model, mode, k, ns, x0, x1, y0, y1,
                                                  k0, k1, e0, e1, H, p)
        if (g0 <= 0.0 and d0 < 0.0 and k < ns) or g1 < 0.0:
            return True
        if d0 < 0.0 and d1 > 0.0 and g0 > 0.0:
            if not (min(g0, g1) > 0.25 * (d1 - d0) + 1e-12 * (g0 + abs(g1))):
                return True
    return False


@njit(cache=True)
def _exact_candidate(model, mode, k, ns, x0, x1, y0, y1, k0, k1, e0, e1, H, p):
    """The scalar kernel's own test for a crossing candidate on surface k."""
    _, _, _, g0, g1, d0, d1 = surface_values(model, mode, k, ns, x0, x1, y0, y1,
                                              k0, k1, e0, e1, H, p)
    if (g0 <= 0.0 and d0 < 0.0 and k < ns) or g1 < 0.0:
        return True
    if d0 < 0.0 and d1 > 0.0 and g0 > 0.0:
        tm, gm = hermite_extremum(g0, g1, d0, d1, True)
        return tm > 0.0 and gm < 0.0
    return False


@njit(cache=True, inline="always")
def _chunk_loop(model, p, S, b, src, dst, H, s2, s3, lane_f):
    """RK4 over the W lanes of the chunk at offset b, from buffer src to buffer dst,
    plus the event screen; returns the flagged lanes as a bit mask.  The stage
    forcing is the scalars s2, s3 (harmonic) or, with the constant ``lane_f`` true,
    each lane's own values in the chunk's fields FLD_F2, FLD_F3 (forced runs)."""
    nf = 0
    for j in range(W):
        if lane_f:
            a2 = S[b + FLD_F2 * W + j]
            a3 = S[b + FLD_F3 * W + j]
        else:
            a2 = s2
            a3 = s3
        m = int(S[b + FLD_MODE * W + j])
        x0 = S[b + src * W + j]
        x1 = S[b + (src + 1) * W + j]
        k0 = S[b + (src + 2) * W + j]
        k1 = S[b + (src + 3) * W + j]
        y0, y1 = rk4(model, m, x0, x1, H, k0, k1, a2, a3, p)
        e0, e1 = M.rhs(model, m, y0, y1, a3, p)
        S[b + dst * W + j] = y0
        S[b + (dst + 1) * W + j] = y1
        S[b + (dst + 2) * W + j] = e0
        S[b + (dst + 3) * W + j] = e1
        f = M.screen(model, m, x0, x1, y0, y1, k0, k1, e0, e1, p)
        nf |= (1 << j) if f else 0
    return nf


@njit(cache=True, inline="always")
def _chunk_step(model, p, S, b, par, H, s2, s3, lane_f):
    """One grid step of a chunk; the model is dispatched here, outside the lane
    loop, with a constant id (and constant buffer offsets) per branch, so that each
    inlined loop is branch-free and LLVM vectorises it.  ``lane_f`` (per-lane
    forcing) is a literal at each call site, so it is a constant too."""
    if model == M.MODEL2:
        if par == 0:
            return _chunk_loop(M.MODEL2, p, S, b, BUF_A, BUF_B, H, s2, s3, lane_f)
        return _chunk_loop(M.MODEL2, p, S, b, BUF_B, BUF_A, H, s2, s3, lane_f)
    if model == M.RK:
        if par == 0:
            return _chunk_loop(M.RK, p, S, b, BUF_A, BUF_B, H, s2, s3, lane_f)
        return _chunk_loop(M.RK, p, S, b, BUF_B, BUF_A, H, s2, s3, lane_f)
    if par == 0:
        return _chunk_loop(M.ELASTIC, p, S, b, BUF_A, BUF_B, H, s2, s3, lane_f)
    return _chunk_loop(M.ELASTIC, p, S, b, BUF_B, BUF_A, H, s2, s3, lane_f)


NO_ICE = np.iinfo(np.int64).max  # no ice arrival left


@njit(cache=True)
def _next_ice(times, n, H):
    """The step of the first arrival at or after step n (:func:`roll.integrate.forcing.
    arrival_step`, the scalar kernel's rule), or NO_ICE - nothing is added to it."""
    i0 = np.searchsorted(times, n * H, side="left")
    if i0 >= times.shape[0]:
        return NO_ICE // 2
    return arrival_step(times[i0], H)


@njit(cache=True, inline="always")
def _chunk_min(a, c):
    """The least of a[c W:(c + 1) W]."""
    v = a[c * W]
    for j in range(1, W):
        v = min(v, a[c * W + j])
    return v


@njit(cache=True, inline="always")
def _at(l, fld):
    """Index in S of field fld of lane l."""
    return (l // W) * CHUNK + fld * W + l % W


@njit(cache=True, inline="always")
def _park(S, l, cur):
    """Give lane l a NaN state (idle or finished: never flagged)."""
    for f in range(4):
        S[_at(l, cur + f)] = np.nan
    S[_at(l, FLD_MODE)] = 0.0


@njit(cache=True, inline="always")
def _move_lane(S, cur, src, dst, ist, fst, lane_traj, lane_n0, lane_imp0, special, ice_abs):
    for f in range(4):
        S[_at(dst, cur + f)] = S[_at(src, cur + f)]
    S[_at(dst, FLD_MODE)] = S[_at(src, FLD_MODE)]
    for c in range(6):
        ist[dst, c] = ist[src, c]
        fst[dst, c] = fst[src, c]
    lane_traj[dst] = lane_traj[src]
    lane_n0[dst] = lane_n0[src]
    lane_imp0[dst] = lane_imp0[src]
    special[dst] = special[src]
    ice_abs[dst] = ice_abs[src]
    lane_traj[src] = -1
    special[src] = True
    _park(S, src, cur)


@njit(cache=True)
def run_block(model, p, x_init, order, start, stop, stride, n_steps, N, table,
              max_events, keep, L, status, tau_end, n_imp, n_stick, final, final_native,
              strobe_keep, imp_window, forcing):
    """Integrate trajectories order[start:stop:stride] in L lockstep lanes (one thread).

    Trajectory i starts at tau = 0 from the native state ``x_init[i]`` = (mode, x0, x1)
    (:func:`roll.integrate.kernel.initial_states` makes them from physical ones) and,
    where it completes, leaves its physical end state in ``final[i]`` and its native
    one in ``final_native[i]`` (the scalar kernel's (mode, x0, x1) return values), so
    that a caller can go on from it (:mod:`roll.analysis.lyapunov`'s final run).

    The lane state lives in ``S`` (see the module docstring); ``ist``/``fst`` rows
    hold the rest of a lane's scalar-kernel state and are synchronised with ``S``
    only around slow-path steps and at period boundaries.

    ``forcing`` None: the harmonic forcing of the sine ``table``.  Else
    (table, ice_t, ice_J, ice_n), C-contiguous: (n, R) (each row one period of the
    trajectory's record, R >= 2 n_steps + 1), two (n, M) (row i's first ice_n[i] arrivals,
    sorted) and (n,):
    trajectory i's own forcing (:mod:`roll.integrate.forcing`); numba compiles the
    two as separate variants (``forcing is None`` is pruned at compile time).  At
    each period boundary every lane's table index is set (``lane_base``), and before
    each chunk step the chunk's two W-vectors of stage values F[2n + 1], F[2n + 2]
    are gathered into its FLD_F2/FLD_F3 fields, so that the fast path's loads are
    contiguous and provably unaliased.  (A block buffer laid out (stage, lane),
    filled once a period, was measured slower: the copies, not memory, cost.)  A lane whose next ice arrival (``ice_abs``,
    a block step; ``ice_min`` per chunk skips the test) falls in the step takes the
    slow path, where the scalar step applies it."""
    _prefer_wide_vectors()
    H = 2.0 * np.pi / p[P_NU] / N
    ns = M.n_surfaces(model)
    n_periods = n_steps // N
    nch = (L + W - 1) // W
    Lp = nch * W
    S_owner = np.zeros(nch * CHUNK)
    S = _unowned(S_owner)  # inlined steps take S as an argument: no counting
    ist = np.zeros((Lp + 1, 6), np.int64)
    fst = np.zeros((Lp + 1, 6))
    lane_traj = np.full(Lp, -1, np.int64)
    lane_n0 = np.zeros(Lp, np.int64)  # block step at which the lane's trajectory began
    lane_imp0 = np.zeros(Lp, np.int64)  # impacts before the kept window (-1: not reached)
    special = np.ones(Lp, np.bool_)  # stuck, ended or idle: never the fast result
    n_stuck = np.zeros(nch, np.int64)  # stuck live lanes per chunk: always slow
    for l in range(Lp):
        _park(S, l, BUF_A)
        _park(S, l, BUF_B)
    k_window = n_periods + 1 - keep if keep > 1 else n_periods + 1
    force = not _screen_valid(model, p)  # exact test for every lane at every step
    # owner-less views (no reference counting in calls): the rows of ist/fst, a
    # scratch row for the slow path (row Lp), an empty array and the sine table
    ist_v = _unowned(ist)
    fst_v = _unowned(fst)
    ist1 = ist_v[6 * Lp:6 * Lp + 6]
    fst1 = fst_v[6 * Lp:6 * Lp + 6]
    none = fst_v[:0]
    tbl = _unowned(table)
    # forced runs: the block's forcing buffer and each lane's next ice step
    ice_abs = np.full(Lp, NO_ICE // 2, np.int64)  # block step of the lane's next arrival
    ice_min = np.full(nch, NO_ICE // 2, np.int64)  # the least of a chunk's ice_abs
    lane_base = np.zeros(Lp, np.int64)  # lane's table index at the period's start
    if forcing is None:
        R = 0
        MI = 0
    else:
        R = forcing[0].shape[1]
        MI = forcing[1].shape[1]

    nxt = start
    n_active = 0
    n_live_ch = nch  # chunks holding live lanes
    nb = 0  # block step count
    par = 0  # buffer holding the current state: 0 -> BUF_A, 1 -> BUF_B
    m = 0  # shared phase: step index modulo N
    while True:
        if m == 0:
            cur = BUF_A if par == 0 else BUF_B
            for l in range(Lp):
                i = lane_traj[l]
                ln = nb - lane_n0[l]
                if i < 0:
                    pass
                elif ist[l, I_STATUS] != STATUS_OK or ln == n_steps:
                    # retire: write the outcome
                    ok = ist[l, I_STATUS] == STATUS_OK
                    md = int(S[_at(l, FLD_MODE)])
                    x0 = S[_at(l, cur)]
                    x1 = S[_at(l, cur + 1)]
                    if ok and keep > 0:
                        qs, dqs = M.to_physical(model, md, x0, x1, p)
                        strobe_keep[i, keep - 1, 0] = qs
                        strobe_keep[i, keep - 1, 1] = dqs
                    status[i] = ist[l, I_STATUS]
                    tau_end[i] = n_steps * H if ok else fst[l, F_TEND]
                    n_imp[i] = ist[l, I_NIMP]
                    n_stick[i] = ist[l, I_NSTICK]
                    if keep > 1 and lane_imp0[l] >= 0:
                        imp_window[i] = ist[l, I_NIMP] - lane_imp0[l]
                    if ok:
                        qf, dqf = M.to_physical(model, md, x0, x1, p)
                        final[i, 0] = qf
                        final[i, 1] = dqf
                        final_native[i, 0] = md
                        final_native[i, 1] = x0
                        final_native[i, 2] = x1
                    if ist[l, I_STUCK] != 0 and ok:
                        n_stuck[l // W] -= 1
                    lane_traj[l] = -1
                    special[l] = True
                    ice_abs[l] = NO_ICE // 2
                    _park(S, l, cur)
                    n_active -= 1
                elif ln > 0:
                    kk = ln // N
                    if kk == k_window:
                        lane_imp0[l] = ist[l, I_NIMP]
                    k = keep - 1 - (n_periods - kk)
                    if k >= 0:
                        qs, dqs = M.to_physical(model, int(S[_at(l, FLD_MODE)]),
                                                S[_at(l, cur)], S[_at(l, cur + 1)], p)
                        strobe_keep[i, k, 0] = qs
                        strobe_keep[i, k, 1] = dqs
                if lane_traj[l] < 0 and l < L and nxt < stop:
                    # refill at the period boundary, where the forcing phase is zero
                    i = order[nxt]
                    nxt += stride
                    m0 = int(x_init[i, 0])
                    a0 = x_init[i, 1]
                    a1 = x_init[i, 2]
                    if forcing is None:
                        init_state(model, p, m0, a0, a1, tbl, ist_v[6 * l:6 * l + 6],
                                   fst_v[6 * l:6 * l + 6])
                    else:
                        ftab = _unowned(forcing[0])
                        init_state(model, p, m0, a0, a1, ftab[i * R:(i + 1) * R],
                                   ist_v[6 * l:6 * l + 6], fst_v[6 * l:6 * l + 6])
                        ice_abs[l] = nb + _next_ice(_unowned(forcing[1])[i * MI:i * MI
                                                                         + forcing[3][i]],
                                                    0, H)
                    S[_at(l, FLD_MODE)] = ist[l, I_MODE]
                    S[_at(l, cur)] = fst[l, F_X0]
                    S[_at(l, cur + 1)] = fst[l, F_X1]
                    S[_at(l, cur + 2)] = fst[l, F_K0]
                    S[_at(l, cur + 3)] = fst[l, F_K1]
                    lane_traj[l] = i
                    lane_n0[l] = nb
                    lane_imp0[l] = 0 if k_window == 0 else -1
                    special[l] = ist[l, I_STUCK] != 0
                    if special[l]:
                        n_stuck[l // W] += 1
                    n_active += 1
                    k = keep - 1 - n_periods
                    if k >= 0:
                        qs, dqs = M.to_physical(model, ist[l, I_MODE], fst[l, F_X0],
                                                fst[l, F_X1], p)
                        strobe_keep[i, k, 0] = qs
                        strobe_keep[i, k, 1] = dqs
            if n_active == 0:
                break
            if nxt >= stop:
                # no more refills: pack the live lanes into the first chunks
                lo = 0
                hi = Lp - 1
                while True:
                    while lo < hi and lane_traj[lo] >= 0:
                        lo += 1
                    while hi > lo and lane_traj[hi] < 0:
                        hi -= 1
                    if lo >= hi:
                        break
                    if ist[hi, I_STUCK] != 0 and ist[hi, I_STATUS] == STATUS_OK:
                        n_stuck[hi // W] -= 1
                        n_stuck[lo // W] += 1
                    _move_lane(S, cur, hi, lo, ist, fst, lane_traj, lane_n0, lane_imp0,
                               special, ice_abs)
                n_live_ch = (n_active + W - 1) // W
            if forcing is not None:
                # where each live lane's period starts in the table; idle lanes read
                # row 0 (their NaN state ignores it); each chunk's first ice step
                for l in range(Lp):
                    i = lane_traj[l]
                    lane_base[l] = i * R + 2 * (nb - lane_n0[l]) if i >= 0 else 0
                for c in range(nch):
                    ice_min[c] = _chunk_min(ice_abs, c)
        if forcing is None:
            s2 = table[2 * m + 1]
            s3 = table[(2 * m + 2) % (2 * N)]
        else:
            s2 = 0.0
            s3 = 0.0
        cur = BUF_A if par == 0 else BUF_B
        nxt_buf = BUF_B if par == 0 else BUF_A
        for c in range(n_live_ch):
            b = c * CHUNK
            if forcing is None:
                mask = _chunk_step(model, p, S, b, par, H, s2, s3, False)
            else:
                ftab = _unowned(forcing[0])
                for j in range(W):  # gather the chunk's stage values into S
                    o = lane_base[c * W + j] + 2 * m
                    S[b + FLD_F2 * W + j] = ftab[o + 1]
                    S[b + FLD_F3 * W + j] = ftab[o + 2]
                mask = _chunk_step(model, p, S, b, par, H, s2, s3, True)
                if ice_min[c] <= nb:
                    for j in range(W):
                        if ice_abs[c * W + j] == nb:
                            mask |= 1 << j  # an ice arrival in this step: slow path
            if n_stuck[c] > 0 or force:
                mask = (1 << W) - 1  # stuck lanes take the slow path at every step
            while mask != 0:
                j = trailing_zeros(mask)
                mask &= mask - 1
                l = c * W + j
                if special[l]:
                    if lane_traj[l] < 0 or ist[l, I_STATUS] != STATUS_OK:
                        continue
                    slow = True
                elif forcing is not None and ice_abs[l] == nb:
                    slow = True
                else:
                    slow = False
                    md = int(S[b + FLD_MODE * W + j])
                    x0 = S[b + cur * W + j]
                    x1 = S[b + (cur + 1) * W + j]
                    k0 = S[b + (cur + 2) * W + j]
                    k1 = S[b + (cur + 3) * W + j]
                    y0 = S[b + nxt_buf * W + j]
                    y1 = S[b + (nxt_buf + 1) * W + j]
                    e0 = S[b + (nxt_buf + 2) * W + j]
                    e1 = S[b + (nxt_buf + 3) * W + j]
                    if not _maybe_candidate(model, md, ns, x0, x1, y0, y1, k0, k1, e0, e1,
                                            H, p):
                        continue
                    for k in range(ns + 1):
                        if _exact_candidate(model, md, k, ns, x0, x1, y0, y1, k0, k1, e0,
                                            e1, H, p):
                            slow = True
                            break
                if slow:
                    # through the scratch row: a view of the lane's row would be one
                    # more reference to count
                    for c6 in range(6):
                        ist1[c6] = ist[l, c6]
                        fst1[c6] = fst[l, c6]
                    was_stuck = ist1[I_STUCK] != 0
                    ist1[I_MODE] = int(S[b + FLD_MODE * W + j])
                    fst1[F_X0] = S[b + cur * W + j]
                    fst1[F_X1] = S[b + (cur + 1) * W + j]
                    fst1[F_K0] = S[b + (cur + 2) * W + j]
                    fst1[F_K1] = S[b + (cur + 3) * W + j]
                    if forcing is None:
                        advance_step(model, p, nb - lane_n0[l], N, tbl, ist1, fst1, none,
                                     none, none, max_events, None)
                    else:
                        i = lane_traj[l]
                        ftab = _unowned(forcing[0])
                        ice_t = _unowned(forcing[1])[i * MI:i * MI + forcing[3][i]]
                        ice_j = _unowned(forcing[2])[i * MI:i * MI + forcing[3][i]]
                        ln = nb - lane_n0[l]
                        row = ftab[i * R:(i + 1) * R]
                        advance_step(model, p, ln, N, row, ist1, fst1, none, none, none,
                                     max_events, (row, ice_t, ice_j))
                        if ice_abs[l] == nb:
                            ice_abs[l] = lane_n0[l] + _next_ice(ice_t, ln + 1, H)
                            ice_min[c] = _chunk_min(ice_abs, c)
                    for c6 in range(6):
                        ist[l, c6] = ist1[c6]
                        fst[l, c6] = fst1[c6]
                    S[b + FLD_MODE * W + j] = ist1[I_MODE]
                    S[b + nxt_buf * W + j] = fst1[F_X0]
                    S[b + (nxt_buf + 1) * W + j] = fst1[F_X1]
                    S[b + (nxt_buf + 2) * W + j] = fst1[F_K0]
                    S[b + (nxt_buf + 3) * W + j] = fst1[F_K1]
                    ok = ist1[I_STATUS] == STATUS_OK
                    stuck = ist1[I_STUCK] != 0 and ok
                    n_stuck[c] += (1 if stuck else 0) - (1 if was_stuck else 0)
                    special[l] = stuck or not ok
                    if not ok:
                        _park(S, l, nxt_buf)
        par ^= 1
        nb += 1
        m = m + 1
        if m == N:
            m = 0
    _keep_alive(S_owner, ist, fst)  # the owners of the views, up to here
    _keep_alive(table, table, table)


@njit(parallel=True, cache=True)
def lanes_kernel(model, p, x_init, order, n_steps, N, table, max_events, keep, L,
                 n_blocks, status, tau_end, n_imp, n_stick, final, final_native, strobe_keep,
                 imp_window, forcing=None):
    """Deal ``order`` round-robin into ``n_blocks`` blocks (which balances blocks
    whose trajectories differ in length, e.g. where capsizes cluster on the grid),
    one lane block each.  ``x_init``: native initial states (n, 3); ``forcing``:
    None (harmonic, the sine ``table``) or each trajectory's own forcing (see
    :func:`run_block`)."""
    n = order.shape[0]
    for b in prange(n_blocks):
        run_block(model, p, x_init, order, np.int64(b), n, np.int64(n_blocks), n_steps,
                  N, table, max_events, keep, L, status, tau_end, n_imp, n_stick, final,
                  final_native, strobe_keep, imp_window, forcing)
