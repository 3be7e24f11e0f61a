"""Model ``elastic``: the Zhuravlev transform, thesis eqs. 3.4-3.5.

Native state (z, z'), q = |z| + q_i, q' = sgn(z) z'.  Mode bit 0 holds sgn(z).
In mode sigma the field is eq. 3.5 with sgn(z) frozen,

    z'' = -zeta z' - gamma z'|z'| - z - sigma [q_i + C3 q^3 + C5 q^5] + sigma a sin(nu tau),

with q = sigma z + q_i; it is smooth (polynomial).  The only switching surface is
z = 0 (the barrier); crossing it flips sigma and leaves (z, z') unchanged, which is
an elastic impact q' -> -q' in physical coordinates.  ``eqdamp`` uses the same
field with a larger linear damping (see :mod:`roll.models.eqdamp`).
"""
from numba import njit

from roll.models.common import fold, folded_screen, folded_screened_surface, sign_of, unfold
from roll.params import P_A, P_C3, P_C5, P_GAMMA, P_QI, P_ZETA

N_SURFACES = 1
NATIVE_NAMES = (("z", "Zhuravlev coordinate z"), ("dz", "Zhuravlev velocity z'"))
MODE_MEANINGS = ("z_nonnegative", "z_negative")  # mode 0, 1: bit 0 = sgn(z)


def restitution(params) -> float:
    """Velocity factor r of the jump map (1: elastic)."""
    return 1.0


def jump_constant(params) -> float:
    """The model's jump constant P_K (none here: 0)."""
    return 0.0


@njit(cache=True)
def rhs(mode, z, dz, sv, p):
    """Eq. 3.5 with sgn(z) frozen to the mode's sign."""
    s = sign_of(mode, 0)
    q = s * z + p[P_QI]
    q2 = q * q
    nl = p[P_QI] + q * q2 * (p[P_C3] + q2 * p[P_C5])
    return dz, -p[P_ZETA] * dz - p[P_GAMMA] * dz * abs(dz) - z - s * nl + s * p[P_A] * sv


@njit(cache=True)
def surface(mode, k, p):
    """g = sigma z >= 0 inside the mode."""
    return sign_of(mode, 0), 0.0, 0.0


@njit(cache=True)
def q_coeffs(mode, p):
    """q = sigma z + q_i."""
    return sign_of(mode, 0), 0.0, p[P_QI]


@njit(cache=True)
def to_physical(mode, z, dz, p):
    """q = sigma z + q_i, q' = sigma z'."""
    s = sign_of(mode, 0)
    return s * z + p[P_QI], s * dz


@njit(cache=True)
def event(mode, k, z, dz, r, p):
    """Crossing z = 0: flip sgn(z), snap z to the surface, scale z' by r (r = 1 here)."""
    return mode ^ 1, 0.0, dz * r


@njit(cache=True)
def from_physical(q, dq, f0, p):
    """Start in mode sigma = +1: z = q - q_i >= 0, z' = q'."""
    return 0, q - p[P_QI], dq


@njit(cache=True)
def stick_state(p):
    """On the barrier at rest, in the mode that moves away from it."""
    return 0, 0.0, 0.0


@njit(cache=True, inline="always")
def screen(mode, z, dz, y0, y1, k0, k1, e0, e1, p):
    """Lane-kernel screen: barrier z = 0 and capsize (:func:`roll.models.common.folded_screen`)."""
    return folded_screen(mode, z, y0, k0, e0, p)


@njit(cache=True)
def screened_surface(mode, k, p):
    """The surfaces :func:`screen` is written for."""
    return folded_screened_surface(mode, k, N_SURFACES, p)


@njit(cache=True)
def to_continuous(mode, z, dz, parity, K, p):
    """State (s, v) continuous through impacts (for Lyapunov exponents): the
    Zhuravlev (z, z') itself for r = 1 (elastic, eqdamp), rescaled by
    :func:`roll.models.common.unfold` for model1 (r < 1); ``parity`` is unused."""
    return unfold(z, dz, sign_of(mode, 0), K)


@njit(cache=True)
def from_continuous(s, v, K, p):
    """Native (mode, z, z') and unfolding parity (1) of a continuous (s, v)."""
    ss, zd = fold(s, v, K)
    return (0 if ss > 0.0 else 1), s, zd, 1.0
