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


@njit(cache=True)
def sin_at(n_mod, offset, h, nu):
    """sin(nu tau) at tau = n h + offset with n reduced modulo the period."""
    return math.sin(nu * (n_mod * h + offset))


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
