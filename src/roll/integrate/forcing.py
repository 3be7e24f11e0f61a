"""The forcing source of the kernels: where F(tau) comes from inside a step.

Every model's moment is ``... + p[P_A] * sv`` (:mod:`roll.models`), with ``sv`` the
forcing value at the RK4 stage time.  Two sources, told apart by numba at compile
time from the type of ``comp`` (one compiled variant each, no runtime test):

* harmonic (``comp is None``): ``sv`` = sin(nu tau) and ``p[P_A]`` = a.  On the grid
  the kernels read the one-period sine table (2 N values, :func:`roll.integrate.rk4.sine_table`)
  at the index 2 (n mod N) + {0, 1, 2} (modulo 2 N); off the grid (substeps after an
  event) :func:`roll.integrate.rk4.sin_at`.  This is the arithmetic the kernels had
  before the forced variant existed, operation for operation (bit-identical);
* forced (``comp`` = (nu_k, amp_k, phase_k), one trajectory's 1-d component arrays):
  ``sv`` = F(tau), the moment itself, and ``p[P_A]`` = 1 (so a F(tau) with a = 1:
  the harmonic amplitude is not used).  On the grid the kernels read the
  trajectory's table row (2 n_steps + 1 values, the half-step grid tau_j = j h / 2,
  :func:`roll.excitation.realisation.forcing_table`) at 2 n + {0, 1, 2}; off the
  grid :func:`forcing_value` sums the K cosines exactly (the excitation contract's
  option 3).

The table index is the same expression for both: with R = len(table),
n_idx = n mod (R // 2) and the end value at (2 n_idx + 2) mod R, which is
2 (n mod N) + 2 mod 2 N for the sine table and 2 n + 2 for a row of 2 n_steps + 1
values (n < n_steps).  :func:`grid_index` is that expression.

Why the exact sum inside a step.  Brent's method locates a crossing to
|g| <= 1e-13 on phi(theta) = g(RK4 substep theta); phi must be a smooth function
of theta that agrees with the full step at theta = h.  The exact sum is F itself
(rounding only: |error| <= K eps sum_k amp_k, ~1e-16 for sigma_F ~ 0.1), so the
located impact time is as exact as in the harmonic case (~1e-12) whatever the
sea, and the end of a substep of length h equals the grid value to rounding.  The
4-point interpolant of the table (error (3/128) (h/2)^4 sum amp_k nu_k^4, ~1e-12
for h = 2 pi / 128 and a JONSWAP sea at nu_p = 0.9) would be cheaper but adds a
forcing error above LOCATE_FTOL's scale near the spectrum's tail.  Cost: K cosines
per value, i.e. 2 K per Brent iteration (the substep's mid and end), some 20 values
per event.  With libm's cos that is 2.4 us per value at K = 256, which made a sea 20x
slower than the harmonic kernel; :func:`exact_sum` uses its own branch-free cos
(:func:`cos_poly`), which LLVM vectorises: 0.37 us per value at K = 256 (within
2.2e-16 absolute of libm for |x| < 1e5).  Only steps with an event pay it; the fast
path reads the table.  It still dominates a forced run's cost (docs/random_seas.md,
section 8).

Ice impulses (forced runs; ``comp`` = (nu_k, amp_k, phase_k, t_m, J_m)).  Arrival m
belongs to the step n with n h <= t_m < (n + 1) h (:func:`arrival_step`, the same
comparisons in both kernels); the scalar step ends its substep exactly at
t_m - n h (a forced event, like an impact: a substep of that length, then the
jump), applies q' -> q' + J_m in physical coordinates (:func:`kicked`: through
to_physical / from_physical, so each model's native state - Zhuravlev z, Ivanov
(s, v), physical (q, q') - gets it right, modes included) and goes on.  An arrival
while stuck on the barrier releases the state if J_m > 0 (away from the barrier)
and is absorbed by the barrier otherwise.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from roll import models as M
from roll.integrate.rk4 import sin_at
from roll.models.common import restoring
from roll.params import P_A


@njit(cache=True, inline="always")
def grid_index(n, table_len):
    """(n_idx, j, j_end): the reduced step index, its half-step index 2 n_idx and the
    end's (2 n_idx + 2) mod ``table_len`` (see the module docstring)."""
    n_idx = n % (table_len // 2)
    j = 2 * n_idx
    return n_idx, j, (j + 2) % table_len


# cos by Cody-Waite reduction modulo pi/2 (fdlibm's 33 + 33 + 53-bit split of pi/2,
# exact products k * PIO2_1 for |k| < 2^20) and fdlibm's kernel polynomials on
# [-pi/4, pi/4]: within 2 ulp of cos for |x| < COS_POLY_MAX, branch-free, so the
# sum over components vectorises (libm's cos is a call per component)
_TWO_OVER_PI = 6.36619772367581382433e-01
_PIO2_1 = 1.57079632673412561417e+00
_PIO2_2 = 6.07710050650619224932e-11
_PIO2_3 = 2.02226624879595063154e-21
_S1, _S2, _S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
_S4, _S5, _S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
_C1, _C2, _C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
_C4, _C5, _C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11
COS_POLY_MAX = 1.0e6


@njit(cache=True, inline="always")
def cos_poly(x):
    """cos(x) for |x| < COS_POLY_MAX (see the comment above; no branch)."""
    k = math.floor(x * _TWO_OVER_PI + 0.5)
    r = ((x - k * _PIO2_1) - k * _PIO2_2) - k * _PIO2_3
    z = r * r
    sn = r + r * z * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))))
    cs = 1.0 - 0.5 * z + z * z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
    q = int(k) & 3
    v = cs if (q & 1) == 0 else sn
    return v if ((q + 1) & 2) == 0 else -v


@njit(cache=True)
def exact_sum(nu, amp, phase, tau):
    """F(tau) = sum_k amp_k cos(nu_k tau + phase_k) (one trajectory's components):
    the terms by :func:`cos_poly` in one branch-free (vectorised) loop, summed in four
    interleaved partial sums; libm's cos if an argument reaches COS_POLY_MAX."""
    K = nu.shape[0]
    buf = np.empty(K)
    bad = 0
    for k in range(K):
        x = nu[k] * tau + phase[k]
        bad += 1 if abs(x) >= COS_POLY_MAX else 0
        buf[k] = amp[k] * cos_poly(x)
    if bad > 0:
        s = 0.0
        for k in range(K):
            s += amp[k] * math.cos(nu[k] * tau + phase[k])
        return s
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    k4 = K - K % 4
    for k in range(0, k4, 4):
        s0 += buf[k]
        s1 += buf[k + 1]
        s2 += buf[k + 2]
        s3 += buf[k + 3]
    for k in range(k4, K):
        s0 += buf[k]
    return (s0 + s1) + (s2 + s3)


@njit(cache=True)
def forcing_value(comp, n_idx, offset, h, nu):
    """The forcing value at tau = n_idx h + offset: sin(nu tau) for ``comp`` None
    (harmonic, ``n_idx`` reduced modulo the period), else the exact sum of the
    components ``comp`` = (nu_k, amp_k, phase_k) (``n_idx`` = n)."""
    if comp is None:
        return sin_at(n_idx, offset, h, nu)
    return exact_sum(comp[0], comp[1], comp[2], n_idx * h + offset)


@njit(cache=True)
def arrival_step(t, h):
    """The step n with n h <= t < (n + 1) h (t >= 0)."""
    k = int(t / h)
    while k > 0 and k * h > t:
        k -= 1
    while (k + 1) * h <= t:
        k += 1
    return k


@njit(cache=True)
def arrivals_in_step(times, n, h):
    """Index range [i0, i1) of the sorted arrival ``times`` inside step n."""
    return (np.searchsorted(times, n * h, side="left"),
            np.searchsorted(times, (n + 1) * h, side="left"))


@njit(cache=True)
def kicked(model, mode, x0, x1, J, sv, p):
    """The native state after an impulse q' -> q' + J at forcing value ``sv``
    (q'' there decides the mode of a state left at q' = 0)."""
    q, dq = M.to_physical(model, mode, x0, x1, p)
    return M.from_physical(model, q, dq + J, -restoring(q, p) + p[P_A] * sv, p)
