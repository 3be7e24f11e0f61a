"""The forcing source of the kernels: where F(tau) comes from inside a step.

Every model's moment is ``... + p[P_A] * sv`` (:mod:`roll.models`), with ``sv`` the
forcing value at the RK4 stage time.  Two sources, told apart by numba at compile
time from the type of ``comp`` (one compiled variant each, no runtime test):

* harmonic (``comp is None``): ``sv`` = sin(nu tau) and ``p[P_A]`` = a.  On the grid
  the kernels read the one-period sine table (2 N values, :func:`roll.integrate.rk4.sine_table`)
  at the index 2 (n mod N) + {0, 1, 2} (modulo 2 N); off the grid (substeps after an
  event) :func:`roll.integrate.rk4.sin_at`.  This is the arithmetic the kernels had
  before the forced variant existed, operation for operation (bit-identical);
* forced (``comp`` = (row, ice times, ice J), one trajectory's periodic table row and
  impulses): ``sv`` = F(tau), the moment itself, and ``p[P_A]`` = 1 (so a F(tau) with
  a = 1: the harmonic amplitude is not used).  On the grid the kernels read the
  trajectory's table row (M >= 2 n_steps + 1 values, the half-step grid tau_j = j h / 2
  over one period of the record, :func:`roll.excitation.realisation.forcing_table`) at
  2 n + {0, 1, 2}; off the grid :func:`forcing_value` interpolates the row
  (:func:`table_value`).

The table index is the same expression for both: with R = len(table),
n_idx = n mod (R // 2) and the end value at (2 n_idx + 2) mod R, which is
2 (n mod N) + 2 mod 2 N for the sine table and 2 n + 2 for a row of 2 n_steps + 1
values (n < n_steps).  :func:`grid_index` is that expression.

Inside a step at an event.  Brent's method locates a crossing to |g| <= 1e-13 on
phi(theta) = g(RK4 substep theta); phi must be a smooth function of theta that agrees
with the full step at theta = h.  :func:`table_value` is the degree-10 Lagrange
polynomial through the 11 table values at half-steps 2n - 4 .. 2n + 6 (taken modulo
the row's length M: the record is periodic, so the wrapped values are F's own), in
barycentric form, exact at the step's three grid points (so a substep of length h uses
the grid values).  Its error inside the step is at most NODE_POLY_MAX (h/2)^11 / 11!
sum_k amp_k nu_k^11 (:func:`roll.excitation.realisation.interpolation_bound`, NODE_POLY_MAX
= 4805): 2e-15 for a JONSWAP sea at nu_p = 0.9, sigma_F = 0.05, N = 128, far below the
RK4 step's own local error, so the located time is the root of the same smooth
numerical solution as with the exact sum.  It costs 11 table reads and 11 divisions
per value, whatever the number of components (the exact sum cost K cosines per value
and made a sea 5 to 10 times slower than the harmonic kernel at events).  A row that
is not F's periodic record (a user's table) is interpolated the same way; its error
is then the interpolant's, and :func:`roll.integrate.forced.forced_batch` checks the
bound from the components it is given.

Ice impulses (forced runs; ``comp`` = (row, t_m, J_m)).  Arrival m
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


# the stencil of table_value: half-step nodes 2n + i - 4, i = 0 .. 10, and their
# barycentric weights 1 / prod_{m != i} (i - m) (as realisation.BARYCENTRIC)
_N_NODES = 11
_LO = 4
_BARY = np.array([1.0 / math.prod(float(i - m) for m in range(_N_NODES) if m != i)
                  for i in range(_N_NODES)])


@njit(cache=True)
def table_value(row, n, offset, h):
    """F at tau = n h + offset (0 <= offset <= h) from one periodic table row: the
    11-point Lagrange interpolant (barycentric form) on half-steps 2n - 4 .. 2n + 6
    (modulo the row length), exact at the nodes (module docstring)."""
    R = row.shape[0]
    u = offset / (0.5 * h) + _LO
    j0 = 2 * n - _LO
    wrap = j0 < 0 or j0 + _N_NODES > R
    num = 0.0
    den = 0.0
    for i in range(_N_NODES):
        f = row[(j0 + i) % R] if wrap else row[j0 + i]
        d = u - i
        if d == 0.0:
            return f
        t = _BARY[i] / d
        num += t * f
        den += t
    return num / den


@njit(cache=True)
def forcing_value(comp, n_idx, offset, h, nu):
    """The forcing value at tau = n_idx h + offset: sin(nu tau) for ``comp`` None
    (harmonic, ``n_idx`` reduced modulo the period), else the interpolant of the
    trajectory's table row ``comp[0]`` (:func:`table_value`, ``n_idx`` = n)."""
    if comp is None:
        return sin_at(n_idx, offset, h, nu)
    return table_value(comp[0], n_idx, offset, h)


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
