"""Model ``experiment``: the dimensional roll equation of thesis chapter 5, its
parameters and wave excitation.

    phi'' + 2 zeta omega_n phi' + N_eff sgn(phi') + a phi'|phi'|
          + omega_n^2 phi + C3 phi^3 + C5 phi^5 = xi(t),        phi >= phi_i   (5.12)

with time t in seconds and phi in radians, a one-sided barrier at phi = phi_i < 0
(restitution e constant, or e = exp(c1 |phi'_-| + c2 phi'_-^2), eq. 5.23, with
phi' in rad/s), and the multi-harmonic wave moment of eqs. 5.13-5.15,

    xi(t) = alpha0 omega_n^2 pi sum_i (eta_i / lambda_i) cos(Omega_i t + eps_i),
    lambda_i = 2 pi g / Omega_i^2.                                      (5.14)

Two formulations of the same physics share one event-driven kernel:

* ``model2`` (the thesis's, eqs. 5.16-5.17; Model 2 of chapter 4 in dimensional
  form, named as there): native state (S, V) with phi = |S| + phi_i and phi' = sgn(S) [1 - K sgn(S V)] V, K = (1 - e)/(1 + e).
  (Eq. 5.16 prints phi = S sgn(S) - phi_i; with phi_i = -40 deg that would put
  the barrier at +40 deg, so eq. 5.17's S sgn(S) + phi_i is the reading taken,
  docs/errata.md entry 1.)  Mode bit 0 holds sgn(S), bit 1 sgn(V); sgn(phi') =
  sgn(S) sgn(V), so the dry-friction switching surface phi' = 0 is V = 0.  The
  barrier S = 0 is crossed without a jump in (S, V) when e is constant; with the
  velocity-dependent law the K of the new half-space is set from e(|phi'_-|) and V
  is rescaled so that phi'_+ = -e phi'_- exactly.
* ``rk`` (direct integration with the impact map, R.K. of chapter 4): native
  state (phi, phi'), mode bit 1 holds sgn(phi'); the barrier phi = phi_i applies phi' -> -e phi'.  Used without a barrier, and as the
  reference the Ivanov form is tested against.

The kernel is :mod:`roll.experiment.kernel`; :mod:`roll.experiment.simulate` runs it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from roll.params import ParameterError, check_range

__all__ = [
    "DEFAULT_READING",
    "FORMULATIONS",
    "LAWS",
    "ExperimentParams",
    "WaveExcitation",
    "restitution_law",
    "restoring_moment",
]

FORMULATIONS = ("model2", "rk")
LAWS = ("constant", "velocity")
#: Name of the reading of the model that is the config's ``model`` block as it is
#: (Sec. 5.5.1's identified coefficients by default); other readings of the thesis's
#: numbers (e.g. Sec. 5.2.2's omega_n = 4.83 rad/s, errata 24 and 32) are run beside it.
DEFAULT_READING = "identified"

# float64 parameter vector of the kernel (:mod:`roll.experiment.kernel`); its
# indices are frozen into the compiled kernel, so :mod:`roll.numba_cache` hashes this file
(P_WN, P_ZETA, P_AQ, P_NEFF, P_C3, P_C5, P_PHII, P_PHICAP, P_E, P_C1, P_C2, P_LAW,
 P_VSTICK, P_BARRIER, P_FORM, P_RAMP) = range(16)
N_P = 16
FORM_MODEL2, FORM_RK = 0, 1
LAW_CONSTANT, LAW_VELOCITY = 0, 1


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
    formulation: str = "model2"

    def __post_init__(self):
        self.validate()

    def validate(self) -> None:
        """Raise :class:`ParameterError` naming the first key out of range."""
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
        """Barrier angle in rad (None without a barrier)."""
        return None if self.barrier_deg is None else math.radians(self.barrier_deg)

    @property
    def uses_model2(self) -> bool:
        """Whether the kernel runs the Ivanov form of ``model2`` (it needs a barrier)."""
        return self.formulation == "model2" and self.barrier_deg is not None

    def replace(self, **kw) -> "ExperimentParams":
        """A copy with the fields in ``kw`` changed (validated)."""
        from dataclasses import replace

        return replace(self, **kw)

    def kernel_params(self) -> np.ndarray:
        """The float64 parameter vector of the kernel (``P_*`` of :mod:`roll.experiment.kernel`)."""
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
        p[P_FORM] = FORM_MODEL2 if self.uses_model2 else FORM_RK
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
        """Principal wave period 2 pi / Omega_1 (s)."""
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
        """A copy with the fields in ``kw`` changed (validated)."""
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
