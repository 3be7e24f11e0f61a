"""Model ``rk``: direct integration of eq. 4.10 in (q, q') (thesis section 4.4.1).

The thesis's eq. 4.11 drops the linear restoring term -q; it is restored here
(docs/errata.md).  One mode; the switching surface is q = q_i, where the impact
map q' -> -e q' is applied with q snapped to q_i.
"""
import numpy as np
from numba import njit

from roll.models.common import fold, force, unfold
from roll.params import P_QCAP, P_QI

N_SURFACES = 1
NATIVE_NAMES = (("q_native", "roll angle q (native)"), ("dq_native", "roll rate q' (native)"))
MODE_MEANINGS = ("smooth",)  # one mode


def restitution(params) -> float:
    """Velocity factor r of the impact map q' -> -r q': the restitution e."""
    return params.e


def jump_constant(params) -> float:
    """The model's jump constant P_K (none here: 0)."""
    return 0.0


@njit(cache=True)
def rhs(mode, q, dq, sv, p):
    """Eq. 4.10: (q', force(q, q'))."""
    return dq, force(q, dq, sv, p)


@njit(cache=True)
def surface(mode, k, p):
    """g = q - q_i >= 0."""
    return 1.0, 0.0, -p[P_QI]


@njit(cache=True)
def q_coeffs(mode, p):
    """q = x0."""
    return 1.0, 0.0, 0.0


@njit(cache=True)
def to_physical(mode, q, dq, p):
    """The native state is physical."""
    return q, dq


@njit(cache=True)
def event(mode, k, q, dq, r, p):
    """Impact q' -> -r q' with q snapped to q_i."""
    return mode, p[P_QI], -r * dq


@njit(cache=True)
def from_physical(q, dq, f0, p):
    """The native state is physical (one mode)."""
    return 0, q, dq


@njit(cache=True)
def stick_state(p):
    """q = q_i, q' = 0."""
    return 0, p[P_QI], 0.0


@njit(cache=True, inline="always")
def screen(mode, q, dq, y0, y1, k0, k1, e0, e1, p):
    """Lane-kernel screen: g = q - q_i (barrier), q_cap - q (capsize); q' = k0."""
    qcap = p[P_QCAP]
    return ((y0 < p[P_QI]) | (q <= p[P_QI]) | (y0 > qcap) | (q >= qcap)
            | ((k0 < 0.0) ^ (e0 < 0.0)))


@njit(cache=True)
def screened_surface(mode, k, p):
    """The surfaces :func:`screen` is written for (k = N_SURFACES: capsize)."""
    if k == 0:
        return 1.0, 0.0, -p[P_QI]
    if k == N_SURFACES:
        return -1.0, 0.0, p[P_QCAP]
    return np.nan, np.nan, np.nan


@njit(cache=True)
def to_continuous(mode, q, dq, parity, K, p):
    """State (s, v) continuous through impacts (for Lyapunov exponents): the
    Zhuravlev state unfolded by the impact ``parity`` (-1 after an odd number of
    impacts), z = parity (q - q_i), z' = parity q', rescaled by
    :func:`roll.models.common.unfold` (K = (1 - e)/(1 + e))."""
    return unfold(parity * (q - p[P_QI]), parity * dq, parity, K)


@njit(cache=True)
def from_continuous(s, v, K, p):
    """Native (mode, q, q') and unfolding parity sgn(s) of a continuous (s, v)."""
    ss, zd = fold(s, v, K)
    return 0, ss * s + p[P_QI], ss * zd, ss
