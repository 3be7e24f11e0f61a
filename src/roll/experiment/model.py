"""Model ``experiment``: the dimensional roll equation of thesis chapter 5.

    phi'' + 2 zeta omega_n phi' + N_eff sgn(phi') + a phi'|phi'|
          + omega_n^2 phi + C3 phi^3 + C5 phi^5 = xi(t),        phi >= phi_i   (5.12)

with time t in seconds and phi in radians, a one-sided barrier at phi = phi_i < 0
(restitution e constant, or e = exp(c1 |phi'_-| + c2 phi'_-^2), eq. 5.23, with
phi' in rad/s), and the multi-harmonic wave moment of eqs. 5.13-5.15,

    xi(t) = alpha0 omega_n^2 pi sum_i (eta_i / lambda_i) cos(Omega_i t + eps_i),
    lambda_i = 2 pi g / Omega_i^2.                                      (5.14)

Two formulations of the same physics share one event-driven kernel:

* ``ivanov`` (the thesis's, eqs. 5.16-5.17): native state (S, V) with
  phi = |S| + phi_i and phi' = sgn(S) [1 - K sgn(S V)] V, K = (1 - e)/(1 + e).
  (Eq. 5.16 prints phi = S sgn(S) - phi_i; with phi_i = -40 deg that would put
  the barrier at +40 deg, so eq. 5.17's S sgn(S) + phi_i is the reading taken,
  docs/errata.md entry 1.)  Mode bit 0 holds sgn(S), bit 1 sgn(V); sgn(phi') =
  sgn(S) sgn(V), so the dry-friction switching surface phi' = 0 is V = 0.  The
  barrier S = 0 is crossed without a jump in (S, V) when e is constant; with the
  velocity-dependent law the K of the new half-space is set from e(|phi'_-|) and V
  is rescaled so that phi'_+ = -e phi'_- exactly.
* ``direct``: native state (phi, phi'), mode bit 1 holds sgn(phi'); the barrier
  phi = phi_i applies phi' -> -e phi'.  Used without a barrier, and as the
  reference the Ivanov form is tested against.

Within a mode the field is smooth and integrated by classical RK4 on a grid
t_n = n h aligned with the principal wave period (h = 2 pi / Omega_1 / N).  Every
switching surface (barrier, phi' = 0, capsize at +-phi_c) is linear in the native
state; crossings are located by Brent's method on the RK4 substep (|g| <= 1e-13),
grazing crossings inside a step from the cubic Hermite interpolant of g, exactly
as in :mod:`roll.integrate.kernel`.

Dry friction (stick-slip).  At phi' = 0 the body is at rest and the applied moment
M(t) = -Gamma(phi) + xi(t) is compared with N_eff: if |M| <= N_eff it *sticks*
(phi held, phi' = 0) until |M(t)| = N_eff, located by Brent with a Hermite check
for short excursions; otherwise it leaves at once in the direction of M, and the
friction term of the new mode opposes that direction.  The sign of phi' is never
decided by the integration itself, so there is no numerical chatter.  On the
barrier the body stays at rest while M <= N_eff (the barrier takes any moment
pressing into it).  Accumulating impacts (e < 1): an impact whose rebound speed
is below ``v_stick`` while M <= N_eff ends in sticking to the barrier; more than
``max_events`` events in one step also end in sticking when M <= N_eff and stop
the run with status ``event_overflow`` otherwise, so the work per run is bounded
by steps x events x Brent iterations for every input.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import xarray as xr
from numba import njit

from roll.integrate.kernel import _hermite_extremum  # the same cubic Hermite test
from roll.params import ParameterError

__all__ = [
    "FORMULATIONS",
    "LAWS",
    "STATUS_MEANINGS",
    "ExperimentParams",
    "WaveExcitation",
    "ExperimentRun",
    "check_range",
    "restitution_law",
    "restoring_moment",
    "simulate",
    "run_dataset",
]

FORMULATIONS = ("ivanov", "direct")
LAWS = ("constant", "velocity")
STATUS_OK, STATUS_CAPSIZED, STATUS_OVERFLOW = 0, 1, 2
STATUS_MEANINGS = ("completed", "capsized", "event_overflow")

# float64 parameter vector of the kernel
(P_WN, P_ZETA, P_AQ, P_NEFF, P_C3, P_C5, P_PHII, P_PHICAP, P_E, P_C1, P_C2, P_LAW,
 P_VSTICK, P_BARRIER, P_FORM, P_RAMP) = range(16)
N_P = 16
FORM_IVANOV, FORM_DIRECT = 0, 1
LAW_CONSTANT, LAW_VELOCITY = 0, 1

# switching surfaces
S_BARRIER, S_VELOCITY, S_CAP_POS, S_CAP_NEG = range(4)
N_SURF = 4

LOCATE_FTOL = 1e-13
MAX_BRENT_ITER = 100

# integer / float state of one run (see _advance_step)
I_MODE, I_STUCK, I_ON, I_NIMP, I_NSTICK, I_NEV, I_STATUS = range(7)
F_X0, F_X1, F_K, F_PHIS, F_TEND, F_STUCKT = range(6)
# stuck flags
FREE, STUCK_FRICTION, STUCK_BARRIER = 0, 1, 2
# columns of the impact log and the stick log
IMP_T, IMP_PRE, IMP_POST, IMP_E = range(4)
STK_T0, STK_T1, STK_PHI, STK_BARRIER = range(4)


def check_range(name, value, lo=None, hi=None, lo_open=False, hi_open=False):
    """Raise :class:`ParameterError` naming ``name`` and its range unless ``value`` is
    a finite number within it."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(f"{name} must be a number, got {value!r}", key=name)
    v = float(value)
    if not math.isfinite(v):
        raise ParameterError(f"{name} must be finite, got {value!r}", key=name)
    lb, rb = ("(" if lo_open else "["), (")" if hi_open else "]")
    rng = f"{lb}{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}{rb}"
    if (lo is not None and (v <= lo if lo_open else v < lo)) or (
            hi is not None and (v >= hi if hi_open else v > hi)):
        raise ParameterError(f"{name} = {value!r} is out of range: allowed {rng}", key=name)
    return v


def _check_int(name, value, lo, hi):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ParameterError(f"{name} must be an integer, got {value!r}", key=name)
    check_range(name, value, lo, hi)
    return int(value)


# --------------------------------------------------------------------------- #
# Parameters
# --------------------------------------------------------------------------- #
@dataclass(frozen=True)
class ExperimentParams:
    """Coefficients of eq. 5.12 and the barrier (SI units, angles in degrees).

    Defaults are the thesis's identified values (Sec. 5.5.1): zeta = 0.14,
    omega_n = 4.2 rad/s, C3 = -10.421 s^-2, C5 = 0.87 s^-2, a = 0.05,
    N_eff = 0.84 s^-2, e = 0.73, c1 = -0.209, c2 = -0.0296 (Fig. 5.29).
    ``barrier_deg=None`` removes the barrier.
    """

    omega_n: float = 4.2
    zeta: float = 0.14
    a: float = 0.05
    n_eff: float = 0.84
    c3: float = -10.421
    c5: float = 0.87
    barrier_deg: float | None = None
    law: str = "constant"
    e: float = 0.73
    c1: float = -0.209
    c2: float = -0.0296
    phi_capsize_deg: float = 82.0
    v_stick: float = 1e-6
    formulation: str = "ivanov"

    def __post_init__(self):
        self.validate()

    def validate(self) -> None:
        check_range("omega_n", self.omega_n, 0.0, 100.0, lo_open=True)
        check_range("zeta", self.zeta, 0.0, 10.0)
        check_range("a", self.a, 0.0, 100.0)
        check_range("n_eff", self.n_eff, 0.0, 1000.0)
        check_range("c3", self.c3, -1000.0, 1000.0)
        check_range("c5", self.c5, -1000.0, 1000.0)
        check_range("phi_capsize_deg", self.phi_capsize_deg, 0.0, 180.0, lo_open=True)
        if self.barrier_deg is not None:
            check_range("barrier_deg", self.barrier_deg, -self.phi_capsize_deg, 0.0,
                        lo_open=True, hi_open=True)
        if self.law not in LAWS:
            raise ParameterError(f"law = {self.law!r} is not one of {', '.join(LAWS)}", key="law")
        if self.formulation not in FORMULATIONS:
            raise ParameterError(f"formulation = {self.formulation!r} is not one of "
                                 f"{', '.join(FORMULATIONS)}", key="formulation")
        check_range("e", self.e, 0.0, 1.0, lo_open=True)
        check_range("c1", self.c1, -100.0, 0.0)
        check_range("c2", self.c2, -100.0, 0.0)
        if self.law == "velocity" and self.c1 == 0.0 and self.c2 == 0.0:
            raise ParameterError("c1 = c2 = 0 is out of range: the velocity law needs "
                                 "c1 < 0 or c2 < 0 (e -> 0 as |phi'| -> inf)", key="c1")
        check_range("v_stick", self.v_stick, 0.0, 0.1)

    @property
    def phi_i(self) -> float | None:
        return None if self.barrier_deg is None else math.radians(self.barrier_deg)

    @property
    def uses_ivanov(self) -> bool:
        return self.formulation == "ivanov" and self.barrier_deg is not None

    def replace(self, **kw) -> "ExperimentParams":
        from dataclasses import replace

        return replace(self, **kw)

    def kernel_params(self) -> np.ndarray:
        p = np.zeros(N_P)
        p[P_WN] = self.omega_n
        p[P_ZETA] = self.zeta
        p[P_AQ] = self.a
        p[P_NEFF] = self.n_eff
        p[P_C3] = self.c3
        p[P_C5] = self.c5
        p[P_PHII] = 0.0 if self.phi_i is None else self.phi_i
        p[P_PHICAP] = math.radians(self.phi_capsize_deg)
        p[P_E] = self.e
        p[P_C1] = self.c1
        p[P_C2] = self.c2
        p[P_LAW] = LAWS.index(self.law)
        p[P_VSTICK] = self.v_stick
        p[P_BARRIER] = 0.0 if self.barrier_deg is None else 1.0
        p[P_FORM] = FORM_IVANOV if self.uses_ivanov else FORM_DIRECT
        return p


@dataclass(frozen=True)
class WaveExcitation:
    """Multi-harmonic wave moment of eqs. 5.13-5.15.

    The principal wave frequency is Omega_1 = 2 N_m (two wave-maker strokes per
    motor revolution, Sec. 5.4).  ``components`` lists (factor, ratio, phase) per
    harmonic: Omega_i = factor Omega_1, eta_i = ratio eta, eps_i = phase (rad);
    the default is the principal component alone.  ``eta`` is the principal wave
    amplitude in metres and ``alpha0`` the effective wave slope coefficient (the
    thesis gives neither; only the product alpha0 eta is identified).
    ``ramp_periods`` > 0 switches the waves on smoothly, xi(t) times
    (1 - cos(pi t / t_r)) / 2 for t < t_r = ramp_periods 2 pi / Omega_1, as the
    waves of a wave maker build up from calm water.
    """

    motor_speed: float = 2.4
    eta: float = 0.0
    alpha0: float = 1.0
    g: float = 9.81
    components: tuple = ((1.0, 1.0, 0.0),)
    ramp_periods: float = 0.0

    def __post_init__(self):
        check_range("motor_speed", self.motor_speed, 0.0, 100.0, lo_open=True)
        check_range("eta", self.eta, 0.0, 1e4)
        check_range("alpha0", self.alpha0, 0.0, 10.0, lo_open=True)
        check_range("g", self.g, 0.0, 100.0, lo_open=True)
        check_range("ramp_periods", self.ramp_periods, 0.0, 1e6)
        comps = tuple(tuple(float(v) for v in c) for c in self.components)
        if not comps:
            raise ParameterError("components must list at least one harmonic", key="components")
        for i, c in enumerate(comps):
            if len(c) != 3:
                raise ParameterError(f"components[{i}] must be (factor, ratio, phase)",
                                     key="components")
            check_range(f"components[{i}].factor", c[0], 0.0, 100.0, lo_open=True)
            check_range(f"components[{i}].ratio", c[1], 0.0, 100.0)
            check_range(f"components[{i}].phase", c[2], -10.0, 10.0)
        object.__setattr__(self, "components", comps)

    @property
    def omega(self) -> float:
        """Principal wave frequency Omega_1 = 2 N_m (rad/s)."""
        return 2.0 * self.motor_speed

    @property
    def period(self) -> float:
        return 2.0 * math.pi / self.omega

    def wavelengths(self) -> np.ndarray:
        """lambda_i = 2 pi g / Omega_i^2 (eq. 5.14), metres."""
        om = np.array([c[0] for c in self.components]) * self.omega
        return 2.0 * math.pi * self.g / om**2

    def table(self, omega_n: float) -> np.ndarray:
        """(n, 3) array of moment amplitude A_i (s^-2), Omega_i (rad/s), eps_i (rad):
        xi(t) = sum A_i cos(Omega_i t + eps_i), A_i = alpha0 omega_n^2 pi eta_i / lambda_i."""
        out = np.zeros((len(self.components), 3))
        lam = self.wavelengths()
        for i, (factor, ratio, phase) in enumerate(self.components):
            out[i, 0] = self.alpha0 * omega_n**2 * math.pi * ratio * self.eta / lam[i]
            out[i, 1] = factor * self.omega
            out[i, 2] = phase
        return out

    def replace(self, **kw) -> "WaveExcitation":
        from dataclasses import replace

        return replace(self, **kw)


def restitution_law(speed, c1: float = -0.209, c2: float = -0.0296):
    """Eq. 5.23: e = exp(c1 |v| + c2 v^2), v the impact speed in rad/s."""
    v = np.abs(np.asarray(speed, dtype=float))
    return np.exp(c1 * v + c2 * v * v)


def restoring_moment(phi, omega_n=4.2, c3=-10.421, c5=0.87):
    """Gamma(phi) = omega_n^2 phi + C3 phi^3 + C5 phi^5 (eq. 5.22), phi in rad."""
    phi = np.asarray(phi, dtype=float)
    return phi * (omega_n**2 + phi**2 * (c3 + c5 * phi**2))


# --------------------------------------------------------------------------- #
# Kernel pieces
# --------------------------------------------------------------------------- #
@njit(cache=True, inline="always")
def _sgn(mode, bit):
    return 1.0 - 2.0 * ((mode >> bit) & 1)


@njit(cache=True)
def forcing(t, comps, p):
    """xi(t) = r(t) sum A_i cos(Omega_i t + eps_i), r the start-up ramp."""
    s = 0.0
    for i in range(comps.shape[0]):
        s += comps[i, 0] * math.cos(comps[i, 1] * t + comps[i, 2])
    tr = p[P_RAMP]
    if t < tr:
        s *= 0.5 * (1.0 - math.cos(math.pi * t / tr))
    return s


@njit(cache=True)
def forcing_rate(t, comps, p):
    """d xi / dt."""
    s = 0.0
    for i in range(comps.shape[0]):
        s -= comps[i, 0] * comps[i, 1] * math.sin(comps[i, 1] * t + comps[i, 2])
    tr = p[P_RAMP]
    if t < tr:
        c = 0.0
        for i in range(comps.shape[0]):
            c += comps[i, 0] * math.cos(comps[i, 1] * t + comps[i, 2])
        x = math.pi * t / tr
        s = s * 0.5 * (1.0 - math.cos(x)) + c * 0.5 * math.pi / tr * math.sin(x)
    return s


@njit(cache=True, inline="always")
def _gamma(phi, p):
    f2 = phi * phi
    return phi * (p[P_WN] * p[P_WN] + f2 * (p[P_C3] + f2 * p[P_C5]))


@njit(cache=True)
def rhs(mode, x0, x1, K, t, p, comps):
    """Smooth field of the mode: eq. 5.12 (direct) or eq. 5.17 (Ivanov)."""
    xi = forcing(t, comps, p)
    if p[P_FORM] == FORM_DIRECT:
        sv = _sgn(mode, 1)
        acc = (-2.0 * p[P_ZETA] * p[P_WN] * x1 - p[P_AQ] * x1 * abs(x1) - p[P_NEFF] * sv
               - _gamma(x0, p) + xi)
        return x1, acc
    ss = _sgn(mode, 0)
    ssv = ss * _sgn(mode, 1)
    R = 1.0 - K * ssv
    phi = ss * x0 + p[P_PHII]
    moment = -_gamma(phi, p) - p[P_NEFF] * ssv + xi
    dv = (-2.0 * p[P_ZETA] * p[P_WN] * x1 - p[P_AQ] * x1 * abs(R * x1)
          + ss * (1.0 + K * ssv) / (1.0 - K * K) * moment)
    return R * x1, dv


@njit(cache=True)
def to_physical(mode, x0, x1, K, p):
    if p[P_FORM] == FORM_DIRECT:
        return x0, x1
    ss = _sgn(mode, 0)
    R = 1.0 - K * ss * _sgn(mode, 1)
    return ss * x0 + p[P_PHII], ss * R * x1


@njit(cache=True)
def surface(mode, k, p):
    """Coefficients (c0, c1, c2) of g = c0 x0 + c1 x1 + c2 >= 0 inside the mode;
    (0, 0, 1) marks an inactive surface."""
    direct = p[P_FORM] == FORM_DIRECT
    if k == S_BARRIER:
        if p[P_BARRIER] == 0.0:
            return 0.0, 0.0, 1.0
        if direct:
            return 1.0, 0.0, -p[P_PHII]
        return _sgn(mode, 0), 0.0, 0.0
    if k == S_VELOCITY:
        return 0.0, _sgn(mode, 1), 0.0
    if k == S_CAP_POS:
        if direct:
            return -1.0, 0.0, p[P_PHICAP]
        return -_sgn(mode, 0), 0.0, p[P_PHICAP] - p[P_PHII]
    if p[P_BARRIER] != 0.0:
        return 0.0, 0.0, 1.0
    return 1.0, 0.0, p[P_PHICAP]


@njit(cache=True)
def _native_rest(mode, phis, sigma, at_barrier, K, p):
    """Native state at rest at phi = phis about to move in direction sigma."""
    if p[P_FORM] == FORM_DIRECT:
        m = (mode & 1) | (2 if sigma < 0.0 else 0)
        return m, phis, 0.0
    if at_barrier:
        ss = 1.0
        m0 = 0
    else:
        ss = _sgn(mode, 0)
        m0 = mode & 1
    m = m0 | (2 if sigma * ss < 0.0 else 0)
    return m, ss * (phis - p[P_PHII]), 0.0


@njit(cache=True)
def _native_moving(phi, dphi, K, p):
    """Native (mode, x0, x1) of a physical state with dphi != 0 (phi >= phi_i)."""
    if p[P_FORM] == FORM_DIRECT:
        return (2 if dphi < 0.0 else 0), phi, dphi
    sV = 1.0 if dphi > 0.0 else -1.0
    return (2 if sV < 0.0 else 0), phi - p[P_PHII], dphi / (1.0 - K * sV)


@njit(cache=True, inline="always")
def _rk4(mode, x0, x1, K, t, H, k10, k11, p, comps):
    hh = 0.5 * H
    k20, k21 = rhs(mode, x0 + hh * k10, x1 + hh * k11, K, t + hh, p, comps)
    k30, k31 = rhs(mode, x0 + hh * k20, x1 + hh * k21, K, t + hh, p, comps)
    k40, k41 = rhs(mode, x0 + H * k30, x1 + H * k31, K, t + H, p, comps)
    w = H / 6.0
    return (x0 + w * (k10 + 2.0 * k20 + 2.0 * k30 + k40),
            x1 + w * (k11 + 2.0 * k21 + 2.0 * k31 + k41))


@njit(cache=True)
def _phi(kind, mode, x0, x1, K, t0, k10, k11, c0, c1, c2, theta, p, comps):
    """Kind 0: g after an RK4 substep of length theta from (x0, x1) at t0.
    Kind 1 / 2: M - N_eff / -M - N_eff at t0 + theta for a body at rest at x0."""
    if kind == 0:
        y0, y1 = _rk4(mode, x0, x1, K, t0, theta, k10, k11, p, comps)
        return c0 * y0 + c1 * y1 + c2
    m = -_gamma(x0, p) + forcing(t0 + theta, comps, p)
    return (m - p[P_NEFF]) if kind == 1 else (-m - p[P_NEFF])


@njit(cache=True)
def _brent(kind, mode, x0, x1, K, t0, k10, k11, c0, c1, c2, p, comps, a, fa, b, fb):
    """Brent's method for _phi on [a, b] with fa * fb <= 0."""
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    c, fc = a, fa
    d = b - a
    e = d
    for _ in range(MAX_BRENT_ITER):
        if (fb > 0.0) == (fc > 0.0):
            c, fc = a, fa
            d = b - a
            e = d
        if abs(fc) < abs(fb):
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 4.4e-16 * abs(b) + 1e-17
        m = 0.5 * (c - b)
        if abs(m) <= tol or abs(fb) <= LOCATE_FTOL:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:
                pp = 2.0 * m * s
                qq = 1.0 - s
            else:
                qq = fa / fc
                r = fb / fc
                pp = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0))
                qq = (qq - 1.0) * (r - 1.0) * (s - 1.0)
            if pp > 0.0:
                qq = -qq
            else:
                pp = -pp
            if 2.0 * pp < min(3.0 * m * qq - abs(tol * qq), abs(e * qq)):
                e = d
                d = pp / qq
            else:
                d = m
                e = m
        else:
            d = m
            e = m
        a, fa = b, fb
        if abs(d) > tol:
            b += d
        else:
            b += tol if m > 0 else -tol
        fb = _phi(kind, mode, x0, x1, K, t0, k10, k11, c0, c1, c2, b, p, comps)
    return b


@njit(cache=True)
def _restitution(v, p):
    if p[P_LAW] == LAW_CONSTANT:
        return p[P_E]
    e = math.exp(p[P_C1] * v + p[P_C2] * v * v)
    return min(max(e, 1e-300), 1.0)


@njit(cache=True)
def _release_time(stuck, phis, t0, H, p, comps):
    """Earliest theta in [0, H] at which a body at rest at phis starts to move:
    kind 1 when M - N_eff reaches 0 (moves up), kind 2 when -M - N_eff does (moves
    down; not on the barrier).  Returns (theta, kind) or (-1, 0)."""
    best_t = -1.0
    best_kind = 0
    for kind in (1, 2):
        if kind == 2 and stuck == STUCK_BARRIER:
            continue
        sg = 1.0 if kind == 1 else -1.0
        f0 = _phi(kind, 0, phis, 0.0, 0.0, t0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, p, comps)
        f1 = _phi(kind, 0, phis, 0.0, 0.0, t0, 0.0, 0.0, 0.0, 0.0, 0.0, H, p, comps)
        d0 = sg * forcing_rate(t0, comps, p) * H
        d1 = sg * forcing_rate(t0 + H, comps, p) * H
        if f0 >= 0.0:
            if d0 > 0.0 or (d0 == 0.0 and f0 > 0.0):
                return 0.0, kind
            f0 = -1e-300  # on the threshold, moving back: look for the next crossing
        tk = -1.0
        if f1 >= 0.0:
            tk = _brent(kind, 0, phis, 0.0, 0.0, t0, 0.0, 0.0, 0.0, 0.0, 0.0, p, comps,
                        0.0, f0, H, f1)
        elif d0 > 0.0 and d1 < 0.0:
            tm, gm = _hermite_extremum(f0, f1, d0, d1, False)
            if tm > 0.0:
                ft = _phi(kind, 0, phis, 0.0, 0.0, t0, 0.0, 0.0, 0.0, 0.0, 0.0, tm * H, p, comps)
                if ft >= 0.0:
                    tk = _brent(kind, 0, phis, 0.0, 0.0, t0, 0.0, 0.0, 0.0, 0.0, 0.0, p, comps,
                                0.0, f0, tm * H, ft)
        if tk >= 0.0 and (best_t < 0.0 or tk < best_t):
            best_t = tk
            best_kind = kind
    return best_t, best_kind


@njit(cache=True)
def _start_stick(ist, fst, stk, t, phis, kind):
    ist[I_STUCK] = kind
    fst[F_PHIS] = phis
    ns = ist[I_NSTICK]
    if ns < stk.shape[0]:
        stk[ns, STK_T0] = t
        stk[ns, STK_T1] = np.nan
        stk[ns, STK_PHI] = phis
        stk[ns, STK_BARRIER] = 1.0 if kind == STUCK_BARRIER else 0.0
    ist[I_NSTICK] = ns + 1


@njit(cache=True)
def _advance_step(p, comps, n, h, ist, fst, imp, stk, max_events):
    """Advance one run over grid step n -> n + 1 with every event inside."""
    t_n = n * h
    mode = ist[I_MODE]
    on = ist[I_ON]
    x0 = fst[F_X0]
    x1 = fst[F_X1]
    K = fst[F_K]
    off = 0.0
    ev = 0
    status = STATUS_OK
    while off < h:
        stuck = ist[I_STUCK]
        if stuck != FREE:
            phis = fst[F_PHIS]
            H = h - off
            tk, kind = _release_time(stuck, phis, t_n + off, H, p, comps)
            if tk < 0.0:
                fst[F_STUCKT] += H
                off = h
                break
            fst[F_STUCKT] += tk
            off += tk
            ns = ist[I_NSTICK] - 1
            if 0 <= ns < stk.shape[0]:
                stk[ns, STK_T1] = t_n + off
            sigma = 1.0 if kind == 1 else -1.0
            mode, x0, x1 = _native_rest(mode, phis, sigma, stuck == STUCK_BARRIER, K, p)
            on = (1 << S_VELOCITY) | ((1 << S_BARRIER) if stuck == STUCK_BARRIER else 0)
            ist[I_STUCK] = FREE
            if off >= h:
                break
        H = h - off
        t0 = t_n + off
        k10, k11 = rhs(mode, x0, x1, K, t0, p, comps)
        y0, y1 = _rk4(mode, x0, x1, K, t0, H, k10, k11, p, comps)
        e0, e1 = rhs(mode, y0, y1, K, t0 + H, p, comps)
        best_k = -1
        best_t = H
        for k in range(N_SURF):
            c0, c1, c2 = surface(mode, k, p)
            if c0 == 0.0 and c1 == 0.0:
                continue
            g0 = c0 * x0 + c1 * x1 + c2
            g1 = c0 * y0 + c1 * y1 + c2
            d0 = (c0 * k10 + c1 * k11) * H
            d1 = (c0 * e0 + c1 * e1) * H
            lo = 0.0
            glo = g0
            hi = -1.0
            ghi = 0.0
            if (on >> k) & 1:
                # sitting on surface k after an event: a crossing needs a point inside
                if g1 < 0.0:
                    hi = 0.0
                    tm, gm = _hermite_extremum(g0, g1, d0, d1, False)
                    if tm > 0.0:
                        gt = _phi(0, mode, x0, x1, K, t0, k10, k11, c0, c1, c2, tm * H, p, comps)
                        if gt > 0.0:
                            lo = tm * H
                            glo = gt
                            hi = H
                            ghi = g1
            elif g0 <= 0.0 and d0 < 0.0:
                hi = 0.0
            elif g1 < 0.0:
                hi = H
                ghi = g1
            elif g0 > 0.0 and d0 < 0.0 and d1 > 0.0:
                tm, gm = _hermite_extremum(g0, g1, d0, d1, True)
                if tm > 0.0 and gm < 0.0:
                    gt = _phi(0, mode, x0, x1, K, t0, k10, k11, c0, c1, c2, tm * H, p, comps)
                    if gt < 0.0:
                        hi = tm * H
                        ghi = gt
            if hi < 0.0 or lo > best_t:
                continue
            if hi == 0.0:
                tk = 0.0
            else:
                tk = _brent(0, mode, x0, x1, K, t0, k10, k11, c0, c1, c2, p, comps,
                            lo, glo, hi, ghi)
            if best_k < 0 or tk < best_t:
                best_t = tk
                best_k = k
        if best_k < 0:
            x0, x1 = y0, y1
            off = h
            on = 0
            break
        if best_t > 0.0:
            x0, x1 = _rk4(mode, x0, x1, K, t0, best_t, k10, k11, p, comps)
        off += best_t
        t = t_n + off
        if best_k == S_CAP_POS or best_k == S_CAP_NEG:
            status = STATUS_CAPSIZED
            fst[F_TEND] = t
            break
        ev += 1
        ist[I_NEV] += 1
        phi, dphi = to_physical(mode, x0, x1, K, p)
        if best_k == S_BARRIER:
            v = abs(dphi)
            e_n = _restitution(v, p)
            vplus = e_n * v
            ni = ist[I_NIMP]
            if ni < imp.shape[0]:
                imp[ni, IMP_T] = t
                imp[ni, IMP_PRE] = dphi
                imp[ni, IMP_POST] = vplus
                imp[ni, IMP_E] = e_n
            ist[I_NIMP] = ni + 1
            if p[P_FORM] == FORM_DIRECT:
                x0 = p[P_PHII]
                x1 = vplus
                mode = 0
            else:
                # flip sgn(S), snap S = 0; V keeps its sign, K of the new half-space
                mode = mode ^ 1
                if p[P_LAW] == LAW_VELOCITY:
                    K = (1.0 - e_n) / (1.0 + e_n)
                ss = _sgn(mode, 0)
                R = 1.0 - K * ss * _sgn(mode, 1)
                x0 = 0.0
                x1 = vplus / (ss * R)
            on = 1 << S_BARRIER
            m = -_gamma(p[P_PHII], p) + forcing(t, comps, p)
            if m <= p[P_NEFF] and (vplus < p[P_VSTICK] or ev >= max_events):
                mode, x0, x1 = _native_rest(mode, p[P_PHII], 1.0, True, K, p)
                _start_stick(ist, fst, stk, t, p[P_PHII], STUCK_BARRIER)
        else:
            m = -_gamma(phi, p) + forcing(t, comps, p)
            if abs(m) <= p[P_NEFF]:
                mode, x0, x1 = _native_rest(mode, phi, 1.0, False, K, p)
                _start_stick(ist, fst, stk, t, phi, STUCK_FRICTION)
            else:
                mode, x0, x1 = _native_rest(mode, phi, 1.0 if m > 0.0 else -1.0, False, K, p)
                on = 1 << S_VELOCITY
        if ev >= max_events and ist[I_STUCK] == FREE:
            status = STATUS_OVERFLOW
            fst[F_TEND] = t
            break
    ist[I_MODE] = mode
    ist[I_ON] = on
    ist[I_STATUS] = status
    fst[F_X0] = x0
    fst[F_X1] = x1
    fst[F_K] = K


@njit(cache=True)
def integrate(p, comps, phi0, dphi0, n_steps, h, dense, imp, stk, max_events):
    """Integrate from (phi0, phi0') at t = 0 over n_steps grid steps of length h.

    ``dense`` (n_steps + 1, 3) receives (phi, phi', stuck) at every grid point
    (NaN after a capsize or overflow); ``imp`` the impacts (t, phi'_-, |phi'_+|, e)
    and ``stk`` the sticking episodes (t_start, t_end, phi, on_barrier), up to
    their capacity.  Returns (status, t_end, n_impacts, n_sticks, n_events,
    stuck_time)."""
    ist = np.zeros(7, np.int64)
    fst = np.zeros(6)
    K = (1.0 - p[P_E]) / (1.0 + p[P_E]) if p[P_LAW] == LAW_CONSTANT else 0.0
    fst[F_K] = K
    fst[F_TEND] = n_steps * h
    m0 = -_gamma(phi0, p) + forcing(0.0, comps, p)
    if dphi0 != 0.0:
        mode, x0, x1 = _native_moving(phi0, dphi0, K, p)
    elif abs(m0) <= p[P_NEFF] or (p[P_BARRIER] != 0.0 and phi0 <= p[P_PHII]
                                   and m0 <= p[P_NEFF]):
        at_b = p[P_BARRIER] != 0.0 and phi0 <= p[P_PHII]
        mode, x0, x1 = _native_rest(0, phi0, 1.0, at_b, K, p)
        _start_stick(ist, fst, stk, 0.0, phi0, STUCK_BARRIER if at_b else STUCK_FRICTION)
    else:
        mode, x0, x1 = _native_rest(0, phi0, 1.0 if m0 > 0.0 else -1.0,
                                    p[P_BARRIER] != 0.0 and phi0 <= p[P_PHII], K, p)
        ist[I_ON] = 1 << S_VELOCITY
    ist[I_MODE] = mode
    fst[F_X0] = x0
    fst[F_X1] = x1
    dense[0, 0] = phi0
    dense[0, 1] = dphi0
    dense[0, 2] = 1.0 if ist[I_STUCK] != FREE else 0.0
    last = n_steps
    for n in range(n_steps):
        _advance_step(p, comps, n, h, ist, fst, imp, stk, max_events)
        if ist[I_STATUS] != STATUS_OK:
            last = n
            break
        phi, dphi = to_physical(ist[I_MODE], fst[F_X0], fst[F_X1], fst[F_K], p)
        if ist[I_STUCK] != FREE:
            phi = fst[F_PHIS]
            dphi = 0.0
        dense[n + 1, 0] = phi
        dense[n + 1, 1] = dphi
        dense[n + 1, 2] = 1.0 if ist[I_STUCK] != FREE else 0.0
    for i in range(last + 1, n_steps + 1):
        for c in range(3):
            dense[i, c] = np.nan
    return (ist[I_STATUS], fst[F_TEND], ist[I_NIMP], ist[I_NSTICK], ist[I_NEV],
            fst[F_STUCKT])


# --------------------------------------------------------------------------- #
# Python front end
# --------------------------------------------------------------------------- #
@dataclass
class ExperimentRun:
    """One run of the chapter-5 model (angles in rad, time in s)."""

    params: ExperimentParams
    wave: WaveExcitation
    h: float
    status: int
    t_end: float
    n_events: int
    stuck_time: float
    phi: np.ndarray
    dphi: np.ndarray
    stuck: np.ndarray
    impacts: np.ndarray  # (n, 4): t, phi'_-, |phi'_+|, e
    sticks: np.ndarray  # (n, 4): t_start, t_end, phi, on_barrier
    n_impacts: int = 0
    n_sticks: int = 0
    inputs: dict = field(default_factory=dict)

    @property
    def t(self) -> np.ndarray:
        return np.arange(self.phi.size) * self.h

    @property
    def capsized(self) -> bool:
        return self.status == STATUS_CAPSIZED


def simulate(params: ExperimentParams, wave: WaveExcitation, periods: int,
             steps_per_period: int = 128, phi0_deg: float = 0.0, dphi0_deg: float = 0.0,
             max_events: int = 256, max_log: int = 200_000) -> ExperimentRun:
    """Integrate ``periods`` principal wave periods 2 pi / Omega_1 from (phi0, phi0').

    Raises :class:`ParameterError` (naming the key) for bad input, including an
    initial angle outside (barrier, capsize)."""
    periods = _check_int("periods", periods, 1, 10_000_000)
    steps_per_period = _check_int("steps_per_period", steps_per_period, 8, 65536)
    max_events = _check_int("max_events", max_events, 4, 100_000)
    check_range("dphi0_deg", dphi0_deg, -2000.0, 2000.0)
    lo = -params.phi_capsize_deg if params.barrier_deg is None else params.barrier_deg
    check_range("phi0_deg", phi0_deg, lo, params.phi_capsize_deg, hi_open=True)
    n_steps = periods * steps_per_period
    if n_steps > 50_000_000:
        raise ParameterError(f"periods x steps_per_period = {n_steps} is out of range: "
                             "allowed [8, 50000000]", key="periods")
    h = wave.period / steps_per_period
    p = params.kernel_params()
    p[P_RAMP] = wave.ramp_periods * wave.period
    comps = wave.table(params.omega_n)
    dense = np.empty((n_steps + 1, 3))
    imp = np.full((max_log, 4), np.nan)
    stk = np.full((max_log, 4), np.nan)
    status, t_end, n_imp, n_stk, n_ev, st = integrate(
        p, comps, math.radians(phi0_deg), math.radians(dphi0_deg), n_steps, h, dense, imp,
        stk, max_events)
    return ExperimentRun(
        params=params, wave=wave, h=h, status=int(status), t_end=float(t_end),
        n_events=int(n_ev), stuck_time=float(st), phi=dense[:, 0].copy(),
        dphi=dense[:, 1].copy(), stuck=dense[:, 2].copy(),
        impacts=imp[:min(n_imp, max_log)].copy(), sticks=stk[:min(n_stk, max_log)].copy(),
        n_impacts=int(n_imp), n_sticks=int(n_stk),
        inputs={"params": params.__dict__, "wave": wave.__dict__, "periods": periods,
                "steps_per_period": steps_per_period, "phi0_deg": phi0_deg,
                "dphi0_deg": dphi0_deg, "max_events": max_events})


def run_dataset(run: ExperimentRun, t_min: float = 0.0) -> xr.Dataset:
    """The run as a dataset (degrees, seconds) with CF attributes, from t >= t_min."""
    keep = run.t >= t_min - 1e-12
    t = run.t[keep]
    ds = xr.Dataset(
        {
            "phi": ("time", np.degrees(run.phi[keep]),
                    {"units": "degree", "long_name": "roll angle"}),
            "dphi": ("time", np.degrees(run.dphi[keep]),
                     {"units": "degree s-1", "long_name": "roll rate"}),
            "stuck": ("time", run.stuck[keep].astype(np.int8),
                      {"units": "1", "long_name": "at rest by dry friction or on the barrier",
                       "flag_values": np.array([0, 1], np.int8),
                       "flag_meanings": "moving stuck"}),
            "impact_time": ("impact", run.impacts[:, IMP_T],
                            {"units": "s", "long_name": "impact time"}),
            "impact_speed": ("impact", np.abs(run.impacts[:, IMP_PRE]),
                             {"units": "rad s-1", "long_name": "impact speed |phi'_-|"}),
            "rebound_speed": ("impact", run.impacts[:, IMP_POST],
                              {"units": "rad s-1", "long_name": "rebound speed |phi'_+|"}),
            "restitution": ("impact", run.impacts[:, IMP_E],
                            {"units": "1", "long_name": "coefficient of restitution applied"}),
            "stick_start": ("stick", run.sticks[:, STK_T0],
                            {"units": "s", "long_name": "start of a sticking episode"}),
            "stick_end": ("stick", run.sticks[:, STK_T1],
                          {"units": "s", "long_name": "end of a sticking episode (NaN: "
                           "still stuck at the end)"}),
            "stick_angle": ("stick", np.degrees(run.sticks[:, STK_PHI]),
                            {"units": "degree", "long_name": "roll angle while stuck"}),
            "stick_on_barrier": ("stick", run.sticks[:, STK_BARRIER].astype(np.int8),
                                 {"units": "1", "long_name": "sticking on the barrier",
                                  "flag_values": np.array([0, 1], np.int8),
                                  "flag_meanings": "friction barrier"}),
        },
        coords={"time": ("time", t, {"units": "s", "long_name": "time"})},
        attrs={
            "model": "experiment", "formulation": run.params.formulation,
            "law": run.params.law, "motor_speed": run.wave.motor_speed,
            "wave_frequency": run.wave.omega, "eta": run.wave.eta,
            "barrier_deg": "none" if run.params.barrier_deg is None else run.params.barrier_deg,
            "status": STATUS_MEANINGS[run.status], "t_end": run.t_end,
            "n_impacts": run.n_impacts, "n_sticks": run.n_sticks, "n_events": run.n_events,
            "stuck_time": run.stuck_time, "dt": run.h,
        },
    )
    return ds
