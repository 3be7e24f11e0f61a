"""Identification formulas of the chapter-5 ship model (thesis Secs. 5.2, 5.3, 5.5.1).

Eq. 5.1 (metacentric height from the inclining test), the timed periods and eq. 5.3
(mass moment of inertia with 20 % added inertia), the pendulum test eqs. 5.4-5.7
(vertical centre of gravity), eq. 5.8 (longitudinal centre), eq. 5.9 (tank sloshing
frequency, as printed and with the standing-wave wavenumbers m pi / L,
docs/errata.md entry 25), the free-decay formulas eqs. 5.19-5.21 (with the exact
damping ratio of a logarithmic decrement, entry 24), the restoring coefficients from
the roots of eq. 5.22, and the impact speed at which eq. 5.23 gives a restitution.

Also the thesis's measured inputs (:data:`THESIS_INPUTS`), the values it prints
(:data:`THESIS_VALUES`) and the responses it reports (:data:`THESIS_PREDICTIONS`),
the yardsticks of :mod:`roll.experiment.tables`.  Units: SI (m, N, s), angles in
degrees at the interface.  Plain arithmetic: no simulation here.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from roll.params import ParameterError, check_range

__all__ = [
    "G",
    "THESIS_INPUTS",
    "THESIS_VALUES",
    "THESIS_PREDICTIONS",
    "metacentric_height",
    "mean_period",
    "natural_frequency",
    "inertia_jg",
    "pendulum_dg",
    "longitudinal_centre",
    "sloshing_frequency",
    "damping_ratio_log",
    "damping_ratio_exact",
    "damped_frequency",
    "undamped_frequency",
    "restoring_from_roots",
    "restoring_roots",
    "restitution_speed",
]

#: Gravitational acceleration used throughout (m/s^2).
G = 9.81

#: The thesis's measured inputs of the identification (Secs. 5.2-5.5).
THESIS_INPUTS = {
    "w": 0.67,  # N, shifted weight (eq. 5.1)
    "d": 0.038,  # m, its lever
    "phi_heel_deg": 21.0,  # resulting heel
    "W": 8.6,  # N, model weight
    "roll_timings": (3.98, 3.84, 3.89),  # s, three cycles each (Sec. 5.2.2)
    "roll_cycles": 3,
    "added_inertia": 0.2,  # J_A = 0.2 J_G
    "KD": 0.079,  # m, suspension point above the keel (Sec. 5.2.3)
    "pendulum_timings": (3.24, 3.18, 3.19),  # s, "four" complete oscillations (entry 23)
    "pendulum_cycles": 4,
    "p_scale": 4.6,  # N, scale reading (eq. 5.8)
    "l_support": 0.201,  # m
    "tank_length": 3.05,  # m, outside length
    "tank_wall": 0.03175,  # m
    "water_depth": 0.89,  # m
    "phi_capsize_deg": 82.0,  # root of Gamma (Sec. 5.5.1.2)
    "phi_root2_deg": 180.0,
    "omega_n_decay": 4.2,  # rad/s identified from the free decay (Sec. 5.5.1.1)
    "zeta_decay": 0.14,
    "phi0_decay_deg": 10.0,
    "e_mean": 0.73,  # Sec. 5.5.1.3
    "c1": -0.209,  # Fig. 5.29
    "c2": -0.0296,
}

#: Values the thesis prints (the yardstick of :func:`identification_table`).
THESIS_VALUES = {
    "GM": 0.0077,
    "T_roll": 1.3,
    "omega_n_roll": 4.83,
    "J_G": 0.00237,
    "T_pendulum": 0.8,
    "omega_nD": 7.85,
    "DG": 0.019,
    "KG": 0.060,
    "x_G": 0.1075,
    "omega_slosh": 4.4,
    "zeta": 0.14,
    "omega_n": 4.2,
    "C3": -10.421,
    "C5": 0.87,
}

#: The response the thesis reports at N_m = 2.4 rad/s (Sec. 5.4): the free record
#: spans -54 to 58 deg; with the barrier at -40 deg the maximum positive roll is
#: 46 deg, at -10 deg "close 22 deg".  Other barrier angles and N_m = 2.8 rad/s are
#: shown only graphically (Fig. 5.26) and have no printed value.
THESIS_PREDICTIONS = {
    2.4: {"free_span_deg": (-54.0, 58.0), "max_pos_deg": {-40.0: 46.0, -10.0: 22.0}},
}


def _pos(name, value) -> float:
    """``value`` as a float, checked to be positive."""
    return check_range(name, value, 0.0, None, lo_open=True, hi_open=True)


def metacentric_height(w: float, d: float, phi_deg: float, W: float) -> float:
    """Eq. 5.1: GM = w d / (W tan phi) (m), from the inclining test."""
    _pos("w", w), _pos("d", d), _pos("W", W)
    check_range("phi_deg", phi_deg, 0.0, 90.0, lo_open=True, hi_open=True)
    return w * d / (W * math.tan(math.radians(phi_deg)))


def mean_period(timings: Sequence[float], cycles: int) -> float:
    """Mean of stop-watch timings of ``cycles`` complete oscillations, per cycle (s)."""
    timings = [float(_pos("timings", t)) for t in timings]
    if not timings:
        raise ParameterError("timings must not be empty", key="timings")
    check_range("cycles", cycles, 1, None, hi_open=True, integer=True)
    return float(np.mean(timings)) / cycles


def natural_frequency(period: float) -> float:
    """omega = 2 pi / T (rad/s)."""
    return 2.0 * math.pi / _pos("period", period)


def inertia_jg(W: float, gm: float, omega_n: float, added: float = 0.2) -> float:
    """Eq. 5.3: J_G = W GM / ((1 + added) omega_n^2) (kg m^2), J_A = added J_G."""
    _pos("W", W), _pos("gm", gm), _pos("omega_n", omega_n)
    check_range("added", added, 0.0, 10.0)
    return W * gm / ((1.0 + added) * omega_n**2)


def pendulum_dg(omega_nd: float, jg: float, W: float, g: float = G) -> tuple[float, float]:
    """Eq. 5.7: the roots of DG^2 - (g / omega_nD^2) DG + g J_G / W = 0 (m).

    Returns (smaller, larger); the thesis takes the smaller.  Raises
    :class:`ParameterError` (key ``omega_nd``) when there is no real root."""
    _pos("omega_nd", omega_nd), _pos("jg", jg), _pos("W", W), _pos("g", g)
    b = g / omega_nd**2
    c = g * jg / W
    disc = b * b - 4.0 * c
    if disc < 0.0:
        raise ParameterError(
            f"omega_nd = {omega_nd!r} is out of range: eq. 5.7 has no real root for "
            f"omega_nD > (g^2 W / (4 g J_G))^(1/4) = {(g * W / (4.0 * jg)) ** 0.25:.4g} rad/s",
            key="omega_nd")
    r = math.sqrt(disc)
    return 0.5 * (b - r), 0.5 * (b + r)


def longitudinal_centre(p: float, l: float, W: float) -> float:
    """Eq. 5.8: x = p l / W (m), the centre of gravity from the aft support."""
    _pos("p", p), _pos("l", l), _pos("W", W)
    return p * l / W


def sloshing_frequency(length: float, depth: float, m: int = 1, g: float = G,
                       form: str = "thesis") -> float:
    """Natural frequency of the m-th sloshing mode of a rectangular tank (rad/s).

    ``form="thesis"``: eq. 5.9 as printed, k = 2 m pi / L; ``form="standing"``: the
    standing-wave wavenumbers k = m pi / L of a tank of length L (entry 25);
    omega^2 = g k tanh(k H)."""
    _pos("length", length), _pos("depth", depth), _pos("g", g)
    check_range("m", m, 1, None, hi_open=True, integer=True)
    if form not in ("thesis", "standing"):
        raise ParameterError(f"form = {form!r} is not one of thesis, standing", key="form")
    k = (2.0 if form == "thesis" else 1.0) * m * math.pi / length
    return math.sqrt(g * k * math.tanh(k * depth))


def damping_ratio_log(phi_i: float, phi_next: float) -> float:
    """Eq. 5.19: zeta = ln(phi_i / phi_{i+1}) / (2 pi) (small-damping form)."""
    _pos("phi_i", phi_i), _pos("phi_next", phi_next)
    return math.log(phi_i / phi_next) / (2.0 * math.pi)


def damping_ratio_exact(phi_i: float, phi_next: float) -> float:
    """The exact damping ratio of the logarithmic decrement delta = ln(phi_i/phi_{i+1}):
    zeta = delta / sqrt(4 pi^2 + delta^2) (entry 24)."""
    _pos("phi_i", phi_i), _pos("phi_next", phi_next)
    delta = math.log(phi_i / phi_next)
    return delta / math.sqrt(4.0 * math.pi**2 + delta**2)


def damped_frequency(period: float) -> float:
    """Eq. 5.20: omega_nd = 2 pi / T_nd."""
    return natural_frequency(period)


def undamped_frequency(omega_nd: float, zeta: float) -> float:
    """Eq. 5.21: omega_n = omega_nd / sqrt(1 - zeta^2)."""
    _pos("omega_nd", omega_nd)
    check_range("zeta", zeta, 0.0, 1.0, hi_open=True)
    return omega_nd / math.sqrt(1.0 - zeta**2)


def restoring_from_roots(omega_n: float, phi_c_deg: float, phi_2_deg: float = 180.0
                         ) -> tuple[float, float]:
    """Eq. 5.22: C3, C5 (s^-2) such that Gamma = omega_n^2 phi + C3 phi^3 + C5 phi^5
    vanishes at phi_c and phi_2: with x = phi^2, omega_n^2 + C3 x + C5 x^2 has
    roots x1 = phi_c^2, x2 = phi_2^2, so C5 = omega_n^2/(x1 x2), C3 = -C5 (x1 + x2)."""
    _pos("omega_n", omega_n)
    check_range("phi_c_deg", phi_c_deg, 0.0, 360.0, lo_open=True)
    check_range("phi_2_deg", phi_2_deg, 0.0, 360.0, lo_open=True)
    if phi_c_deg == phi_2_deg:
        raise ParameterError("phi_2_deg must differ from phi_c_deg", key="phi_2_deg")
    x1, x2 = math.radians(phi_c_deg) ** 2, math.radians(phi_2_deg) ** 2
    c5 = omega_n**2 / (x1 * x2)
    return -c5 * (x1 + x2), c5


def restoring_roots(omega_n: float, c3: float, c5: float) -> tuple[float, float]:
    """Positive roots (deg) of Gamma(phi) = 0 other than 0, for given C3, C5."""
    disc = c3 * c3 - 4.0 * c5 * omega_n**2
    if c5 == 0.0 or disc < 0.0:
        raise ParameterError("c3, c5 give no real non-zero root of Gamma", key="c3")
    xs = sorted(((-c3 - math.sqrt(disc)) / (2 * c5), (-c3 + math.sqrt(disc)) / (2 * c5)))
    return tuple(math.degrees(math.sqrt(x)) for x in xs if x > 0)


def restitution_speed(e: float, c1: float = -0.209, c2: float = -0.0296) -> float:
    """The impact speed |phi'_-| (rad/s) at which eq. 5.23 gives restitution ``e``."""
    check_range("e", e, 0.0, 1.0, lo_open=True)
    target = -math.log(e)
    if c2 == 0.0:
        return target / -c1
    # c2 v^2 + c1 v - ln e = 0, positive root
    return (-c1 - math.sqrt(c1 * c1 + 4.0 * c2 * math.log(e))) / (2.0 * c2)
