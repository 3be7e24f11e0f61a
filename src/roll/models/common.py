"""Pieces shared by every model kernel.

A *mode* is a small integer whose bits hold the signs that select a smooth branch
of a piecewise-smooth vector field: bit 0 set means the first sign is -1, bit 1
set means the second sign is -1.  Every switching surface is linear in the native
state inside a mode, ``g = c0 x0 + c1 x1 + c2``, with ``g >= 0`` inside the mode's
region; this is what lets the integrator locate crossings exactly and detect
grazing crossings from a cubic Hermite interpolant of ``g``.
"""
import numpy as np
from numba import njit

from roll.params import P_A, P_C3, P_C5, P_GAMMA, P_QCAP, P_QI, P_ZETA


@njit(cache=True, inline="always")
def sign_of(mode, bit):
    """+1.0 or -1.0 from bit ``bit`` of ``mode``."""
    return 1.0 - 2.0 * ((mode >> bit) & 1)


@njit(cache=True, inline="always")
def restoring(q, p):
    """R(q) = q + C3 q^3 + C5 q^5."""
    q2 = q * q
    return q * (1.0 + q2 * (p[P_C3] + q2 * p[P_C5]))


@njit(cache=True, inline="always")
def force(q, dq, sv, p):
    """Right-hand side of eq. 3.3 per unit inertia: q'' = force(q, q', sin(nu tau))."""
    return -p[P_ZETA] * dq - p[P_GAMMA] * dq * abs(dq) - restoring(q, p) + p[P_A] * sv


@njit(cache=True, inline="always")
def folded_screen(mode, x0, y0, k0, e0, p):
    """Lane-kernel screen of the barrier and capsize surfaces of the folded
    coordinates (Zhuravlev z, Ivanov s; q = sigma x0 + q_i): g = sigma x0 and
    g = (q_cap - q_i) - sigma x0, sigma = sign bit 0 of the mode.  The contract of a
    screen is in :mod:`roll.models`."""
    s = sign_of(mode, 0)
    c2 = p[P_QCAP] - p[P_QI]
    a0 = s * x0
    a1 = s * y0
    return ((a1 < 0.0) | (a0 <= 0.0) | (a1 > c2) | (a0 >= c2)
            | ((s * k0 < 0.0) ^ (s * e0 < 0.0)))


@njit(cache=True)
def folded_screened_surface(mode, k, n_surfaces, p):
    """(c0, c1, c2) of barrier (k = 0) and capsize (k = n_surfaces) that
    :func:`folded_screen` is written for; NaN for any other k."""
    s = sign_of(mode, 0)
    if k == 0:
        return s, 0.0, 0.0
    if k == n_surfaces:
        return -s, 0.0, p[P_QCAP] - p[P_QI]
    return np.nan, np.nan, np.nan


# --------------------------------------------------------------------------- #
# Continuous state for Lyapunov exponents (roll.analysis.lyapunov)
# --------------------------------------------------------------------------- #
@njit(cache=True)
def sgn(x):
    """sign(x) as -1.0, 0.0 or +1.0."""
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@njit(cache=True)
def continuous_side(s, v):
    """sgn(s) of a continuous state (s, v), with sgn(v) (+1 at v = 0) on s = 0."""
    return 1.0 if s > 0.0 else (-1.0 if s < 0.0 else (1.0 if v >= 0.0 else -1.0))


@njit(cache=True)
def unfold(z, dz, side, K):
    """Continuous (s, v) of an unfolded Zhuravlev state (z, z'): s = z and the
    Ivanov-like rescaling v = z' / (1 - K sgn(z z')), sgn(z) taken as ``side`` at
    z = 0.  An impact z'_+ = r z'_- (K = (1 - r)/(1 + r)) leaves v continuous, and
    so does a turning point (v = 0 there)."""
    sz = sgn(z) if z != 0.0 else side
    szv = sz * sgn(dz)
    return z, dz / (1.0 - K * szv)


@njit(cache=True)
def fold(s, v, K):
    """Inverse of :func:`unfold`: (sgn s, z') of a continuous (s, v), z = s,
    sgn s from :func:`continuous_side`."""
    ss = continuous_side(s, v)
    return ss, v * (1.0 - K * ss * sgn(v))
