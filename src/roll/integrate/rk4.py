"""Classical RK4 on the forcing-aligned grid of the scalar and lane kernels.

The step is h = (2 pi / nu) / N, N = ``steps_per_period``, so grid point n sits at
tau_n = n h and the RK4 stage times of a full step fall on the half-step grid
tau = j h / 2.  :func:`sine_table` holds sin(nu tau) there for one period (the
forcing a sin(nu tau) of thesis eq. 3.3), and :func:`sin_at` evaluates it off the
grid (substeps after an event).  :func:`rk4` is one RK4 step of any model of
:mod:`roll.models` given its first stage, which the caller reuses as the end
slope of the previous step.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from roll import models as M


def sine_table(steps_per_period: int) -> np.ndarray:
    """sin(nu tau) at the half-step grid tau = j h / 2, j = 0 .. 2N-1 (one period)."""
    j = np.arange(2 * steps_per_period)
    return np.sin(np.pi * j / steps_per_period)


# fdlibm's kernels (k_sin.c, k_cos.c: sin and cos on [-pi/4, pi/4], error < 1 ulp)
# and its two-part pi/2 (e_rem_pio2.c: pio2_1 holds 33 bits, so q pio2_1 is exact)
_S1, _S2, _S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
_S4, _S5, _S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
_C1, _C2, _C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
_C4, _C5, _C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11
_PIO2_1, _PIO2_1T = 1.57079632673412561417e+00, 6.07710050650619224932e-11
_TWO_OVER_PI = 6.36619772367581382433e-01


@njit(cache=True, inline="always")
def sin_small(x):
    """sin(x) for 0 <= x <= 8 (the phase nu tau within one period, and a little past
    it): reduction by the nearest multiple q pi/2 (q <= 5, Cody-Waite in two parts)
    and fdlibm's minimax kernels; within 1 ulp of libm's sine, or 1.5e-26 absolute
    next to its zeros at pi and 2 pi (the reduction's error), tested in
    tests/integrate/test_step_guard.py.  It replaces libm's sin in the in-step
    forcing of the event steps (every Brent iteration evaluates it twice): the lane
    kernel ran 21-23 % more steps/s with it (elastic, Model 2; 2026-12-25)."""
    q = math.floor(x * _TWO_OVER_PI + 0.5)
    r = (x - q * _PIO2_1) - q * _PIO2_1T
    z = r * r
    sr = r + z * r * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))))
    cr_ = z * z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
    hz = 0.5 * z
    w = 1.0 - hz
    cr = w + (((1.0 - w) - hz) + cr_)
    k = int(q)
    v = cr if k & 1 else sr
    return -v if k & 2 else v


@njit(cache=True)
def sin_at(n_mod, offset, h, nu):
    """sin(nu tau) at tau = n h + offset with n reduced modulo the period
    (:func:`sin_small`; nu tau stays in [0, 2 pi + nu h])."""
    return sin_small(nu * (n_mod * h + offset))


@njit(cache=True, inline="always")
def rk4(model, mode, x0, x1, H, k10, k11, s2, s3, p):
    """One classical RK4 step of length H from (x0, x1) given its first stage
    (k10, k11); ``s2``, ``s3`` are sin(nu tau) at the mid and end of the step."""
    hh = 0.5 * H
    k20, k21 = M.rhs(model, mode, x0 + hh * k10, x1 + hh * k11, s2, p)
    k30, k31 = M.rhs(model, mode, x0 + hh * k20, x1 + hh * k21, s2, p)
    k40, k41 = M.rhs(model, mode, x0 + H * k30, x1 + H * k31, s3, p)
    w = H / 6.0
    return (x0 + w * (k10 + 2.0 * k20 + 2.0 * k30 + k40),
            x1 + w * (k11 + 2.0 * k21 + 2.0 * k31 + k41))
