"""Restoring moment, potential, energy and the grazing orbit (thesis sections 3.2-3.3).

All quantities are nondimensional (roll angle scaled by the capsize angle, time by
the natural period).  The barrier stands at ``q = qi < 0``; the Zhuravlev
coordinate is ``z`` with ``q = |z| + qi`` (thesis eq. 3.4, sign corrected).
"""
from __future__ import annotations

import numpy as np


def restoring_moment(q, c3=-1.1, c5=0.1):
    """R(q) = q + C3 q^3 + C5 q^5 (left-hand side of eq. 3.3 without damping)."""
    q = np.asarray(q, dtype=float)
    return q + c3 * q**3 + c5 * q**5


def potential(q, c3=-1.1, c5=0.1):
    """V(q) = q^2/2 + C3 q^4/4 + C5 q^6/6, the integral of R from 0."""
    q = np.asarray(q, dtype=float)
    return 0.5 * q**2 + 0.25 * c3 * q**4 + c5 * q**6 / 6.0


def energy(q, dq, c3=-1.1, c5=0.1):
    """Total energy of the free undamped system, thesis eq. 4.32."""
    return 0.5 * np.asarray(dq, dtype=float) ** 2 + potential(q, c3, c5)


def grazing_energy(qi=-0.4, c3=-1.1, c5=0.1) -> float:
    """H_g = V(q_i): the energy of the orbit that just touches the barrier."""
    return float(potential(qi, c3, c5))


def vanishing_stability_angle(c3=-1.1, c5=0.1) -> float:
    """Smallest positive root of R(q) (q = 1 for the thesis's C3, C5)."""
    roots = np.roots([c5, 0.0, c3, 0.0, 1.0])
    pos = sorted(r.real for r in roots if abs(r.imag) < 1e-12 and r.real > 0)
    if not pos:
        return float("inf")
    return float(pos[0])


def zhuravlev_restoring(z, qi=-0.4, c3=-1.1, c5=0.1):
    """Gamma(z) = sgn(z) R(|z| + qi): the restoring term of eq. 3.6."""
    z = np.asarray(z, dtype=float)
    s = np.where(z >= 0, 1.0, -1.0)
    return s * restoring_moment(np.abs(z) + qi, c3, c5)


def zhuravlev_potential(z, qi=-0.4, c3=-1.1, c5=0.1):
    """Pi(z) = V(|z| + qi): maximum H_g at z = 0, minimum 0 at |z| = -qi (eq. 3.7)."""
    z = np.asarray(z, dtype=float)
    return potential(np.abs(z) + qi, c3, c5)


def grazing_orbit(qi=-0.4, c3=-1.1, c5=0.1, n=801):
    """The grazing orbit H = H_g in the (z, z') plane, z in [0, -2 qi].

    Returns (z, dz_upper); the lower branch is -dz_upper.
    """
    hg = grazing_energy(qi, c3, c5)
    z = np.linspace(0.0, -2.0 * qi, n)
    dz = np.sqrt(np.clip(2.0 * (hg - zhuravlev_potential(z, qi, c3, c5)), 0.0, None))
    return z, dz

