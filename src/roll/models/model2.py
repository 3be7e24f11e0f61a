"""Model ``model2``: the Ivanov transform (thesis eqs. 4.7-4.9).

Native state (s, v):  q = |s| + q_i,  q' = sgn(s) [1 - K sgn(s v)] v,
K = (1 - e)/(1 + e).  Mode bit 0 holds sgn(s), bit 1 holds sgn(v), so that
sgn(s v) = sgn(s) sgn(v).  With the signs frozen the field of eq. 4.9,

    s' = R v,   R = 1 - K sgn(s v)
    v' = -zeta v - gamma v |R v|
         + sgn(s) (1 + K sgn(s v)) / (1 - K^2) [-q - C3 q^3 - C5 q^5 + a sin(nu tau)],

is smooth (the thesis prints (s sgn(s) + q_i) inside the braces; with its own
eq. 4.7 that must read q = s sgn(s) - q_i, i.e. |s| + q_i in our sign convention,
docs/errata.md).  It is discontinuous across both s = 0 (the barrier) and v = 0
(turning points), so both are switching surfaces; neither crossing changes (s, v),
only the mode.  Crossing s = 0 maps q' -> -e q'.
"""
from numba import njit

from roll.models.common import continuous_side, folded_screen, folded_screened_surface, sign_of
from roll.params import P_A, P_C3, P_C5, P_GAMMA, P_K, P_M2F, P_QI, P_ZETA

N_SURFACES = 2
NATIVE_NAMES = (("s", "Ivanov coordinate s"), ("v", "Ivanov velocity v"))
#: modes 0-3: bit 0 = sgn(s), bit 1 = sgn(v)
MODE_MEANINGS = ("s_nonnegative_v_nonnegative", "s_negative_v_nonnegative",
                 "s_nonnegative_v_negative", "s_negative_v_negative")


def restitution(params) -> float:
    """Velocity factor of the impact q' -> -e q': e (applied through K, not r)."""
    return params.e


def jump_constant(params) -> float:
    """Ivanov's K = (1 - e) / (1 + e) (eq. 4.8), the kernel's P_K."""
    return (1.0 - params.e) / (1.0 + params.e)


@njit(cache=True)
def rhs(mode, s, v, sv, p):
    """Eq. 4.9 with sgn(s), sgn(v) frozen to the mode's signs."""
    ss = sign_of(mode, 0)
    ssv = ss * sign_of(mode, 1)
    K = p[P_K]
    R = 1.0 - K * ssv
    q = ss * s + p[P_QI]
    q2 = q * q
    moment = -q * (1.0 + q2 * (p[P_C3] + q2 * p[P_C5])) + p[P_A] * sv
    # ss (1 + K ssv) / (1 - K^2), precomputed per mode (a select, not a division)
    lo = p[P_M2F] if (mode & 1) == 0 else p[P_M2F + 1]
    hi = p[P_M2F + 2] if (mode & 1) == 0 else p[P_M2F + 3]
    factor = lo if (mode & 2) == 0 else hi
    dv = -p[P_ZETA] * v - p[P_GAMMA] * v * abs(R * v) + factor * moment
    return R * v, dv


@njit(cache=True)
def surface(mode, k, p):
    """k = 0: g = sgn(s) s >= 0 (barrier);  k = 1: g = sgn(v) v >= 0 (turning point)."""
    if k == 0:
        return sign_of(mode, 0), 0.0, 0.0
    if p[P_K] == 0.0:  # e = 1: the field is smooth across v = 0, nothing to locate
        return 0.0, 0.0, 1.0
    return 0.0, sign_of(mode, 1), 0.0


@njit(cache=True)
def q_coeffs(mode, p):
    """q = sgn(s) s + q_i."""
    return sign_of(mode, 0), 0.0, p[P_QI]


@njit(cache=True)
def to_physical(mode, s, v, p):
    """q = |s| + q_i, q' = sgn(s) [1 - K sgn(s v)] v (eq. 4.7)."""
    ss = sign_of(mode, 0)
    R = 1.0 - p[P_K] * ss * sign_of(mode, 1)
    return ss * s + p[P_QI], ss * R * v


@njit(cache=True)
def event(mode, k, s, v, r, p):
    """k = 0: flip sgn(s), snap s = 0 (impact).  k = 1: flip sgn(v), snap v = 0."""
    if k == 0:
        return mode ^ 1, 0.0, v
    return mode ^ 2, s, 0.0


@njit(cache=True)
def from_physical(q, dq, f0, p):
    """s = q - q_i >= 0; sgn(v) = sgn(q'), or sgn(q'') when q' = 0 (f0 = q'')."""
    if dq > 0.0 or (dq == 0.0 and f0 >= 0.0):
        return 0, q - p[P_QI], dq / (1.0 - p[P_K])
    return 2, q - p[P_QI], dq / (1.0 + p[P_K])


@njit(cache=True)
def stick_state(p):
    """On the barrier at rest: s = v = 0, moving away."""
    return 0, 0.0, 0.0


@njit(cache=True, inline="always")
def screen(mode, s, v, y0, y1, k0, k1, e0, e1, p):
    """Lane-kernel screen: barrier and capsize of the folded s
    (:func:`roll.models.common.folded_screen`) and, when K != 0, the turning
    point g = sgn(v) v."""
    f = folded_screen(mode, s, y0, k0, e0, p)
    sv = sign_of(mode, 1)
    f |= (p[P_K] != 0.0) & ((sv * y1 < 0.0) | (sv * v <= 0.0)
                            | ((sv * k1 < 0.0) & (sv * e1 > 0.0)))
    return f


@njit(cache=True)
def screened_surface(mode, k, p):
    """The surfaces :func:`screen` is written for (k = N_SURFACES: capsize)."""
    if k == 1:
        if p[P_K] != 0.0:  # the turning point
            return 0.0, sign_of(mode, 1), 0.0
        return 0.0, 0.0, 1.0
    return folded_screened_surface(mode, k, N_SURFACES, p)


@njit(cache=True)
def to_continuous(mode, s, v, parity, K, p):
    """State continuous through impacts (for Lyapunov exponents): the native
    Ivanov (s, v) itself (eqs. 4.7-4.9 make it continuous)."""
    return s, v


@njit(cache=True)
def from_continuous(s, v, K, p):
    """Native (mode, s, v) and unfolding parity (1) of a continuous (s, v)."""
    ss = continuous_side(s, v)
    mode = (0 if ss > 0.0 else 1) | (0 if v >= 0.0 else 2)
    return mode, s, v, 1.0
