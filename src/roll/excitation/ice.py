"""Ice loads: Poisson arrivals of impulsive roll moments (thesis, For Future Research).

Each arrival jumps the roll velocity q' by J (an impulse per unit inertia, in the
nondimensional units of eq. 3.3).  Arrivals form a Poisson process of rate ``rate``
per ``per`` time unit: ``"tau"`` (nondimensional time), ``"period"`` (a forcing
period T_ref = 2 pi / nu, ``nu`` given) or ``"second"`` (the dimensional model,
tau = omega_n t, ``omega_n`` given).  |J| follows ``distribution``: ``"exponential"``
(mean ``mean``), ``"lognormal"`` (mean ``mean``, coefficient of variation ``cv``) or
``"constant"`` (= ``mean``); the sign is ``"positive"``, ``"negative"`` or ``"both"``
(+/- with probability 1/2).  Trajectory i draws from its ice stream
(:mod:`roll.excitation.seeding`), split into three generators: the inter-arrival
gaps, the magnitudes and the signs, so the first arrivals of a longer horizon are
those of a shorter one.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from roll.excitation.seeding import check_seed, check_trajectories, sub_rngs
from roll.params import ParameterError, check_range

__all__ = ["DISTRIBUTIONS", "SIGNS", "UNITS", "IceLoads", "arrivals"]

DISTRIBUTIONS = ("exponential", "lognormal", "constant")
SIGNS = ("positive", "negative", "both")
UNITS = ("tau", "period", "second")


def _one_of(key, value, allowed):
    if value not in allowed:
        raise ParameterError(f"{key} = {value!r} is not one of {', '.join(allowed)}", key)


@dataclass(frozen=True)
class IceLoads:
    """Poisson ice impulses (see the module docstring).  ``rate`` in [0, 1e3] arrivals
    per ``per``; ``mean`` (mean |J|) in (0, 10]; ``cv`` in (0, 10] (lognormal only);
    ``nu`` in (0, 10] with ``per="period"``; ``omega_n`` in (0, 100] rad/s with
    ``per="second"``."""

    rate: float = 0.1
    mean: float = 0.05
    distribution: str = "exponential"
    sign: str = "both"
    cv: float = 0.5
    per: str = "period"
    nu: float | None = 0.9
    omega_n: float | None = None

    def __post_init__(self):
        check_range("rate", self.rate, 0.0, 1e3)
        check_range("mean", self.mean, 0.0, 10.0, lo_open=True)
        _one_of("distribution", self.distribution, DISTRIBUTIONS)
        _one_of("sign", self.sign, SIGNS)
        _one_of("per", self.per, UNITS)
        if self.distribution == "lognormal":
            check_range("cv", self.cv, 0.0, 10.0, lo_open=True)
        if self.per == "period":
            if self.nu is None:
                raise ParameterError("nu must be given with per = 'period' (allowed (0, 10])",
                                     "nu")
            check_range("nu", self.nu, 0.0, 10.0, lo_open=True)
        if self.per == "second":
            if self.omega_n is None:
                raise ParameterError("omega_n must be given with per = 'second' "
                                     "(allowed (0, 100])", "omega_n")
            check_range("omega_n", self.omega_n, 0.0, 100.0, lo_open=True)

    @property
    def rate_per_tau(self) -> float:
        """The arrival rate per unit of nondimensional time tau."""
        if self.per == "period":
            return self.rate * self.nu / (2.0 * math.pi)
        if self.per == "second":
            return self.rate / self.omega_n
        return float(self.rate)

    def moments(self) -> tuple[float, float]:
        """(E[J], E[J^2]) of one impulse."""
        m = self.mean
        second = {"exponential": 2.0 * m * m, "constant": m * m,
                  "lognormal": m * m * (1.0 + self.cv**2)}[self.distribution]
        first = {"positive": m, "negative": -m, "both": 0.0}[self.sign]
        return first, second

    def _magnitudes(self, rng, n):
        if self.distribution == "exponential":
            return rng.exponential(self.mean, n)
        if self.distribution == "lognormal":
            s2 = math.log1p(self.cv**2)
            return rng.lognormal(math.log(self.mean) - 0.5 * s2, math.sqrt(s2), n)
        return np.full(n, float(self.mean))

    def _signs(self, rng, n):
        if self.sign == "both":
            return np.where(rng.random(n) < 0.5, -1.0, 1.0)
        return np.full(n, 1.0 if self.sign == "positive" else -1.0)


def arrivals(ice: IceLoads, seed: int, trajectories, horizon: float):
    """Arrival times (in tau, within [0, horizon)) and impulses J of each trajectory:
    a list of (times, J) array pairs, one per trajectory (count or indices);
    ``horizon`` in (0, 1e9] tau."""
    if not isinstance(ice, IceLoads):
        raise ParameterError(f"ice must be an IceLoads, got {type(ice).__name__}", "ice")
    seed = check_seed(seed)
    idx = check_trajectories(trajectories)
    horizon = check_range("horizon", horizon, 0.0, 1e9, lo_open=True)
    lam = ice.rate_per_tau
    out = []
    for i in idx:
        g_gap, g_mag, g_sign = sub_rngs(seed, int(i), "ice", 3)
        if lam == 0.0:
            out.append((np.empty(0), np.empty(0)))
            continue
        parts, t_last = [], 0.0
        while t_last < horizon:
            new = t_last + np.cumsum(g_gap.exponential(1.0 / lam, 64))
            parts.append(new)
            t_last = new[-1]
        times = np.concatenate(parts)
        times = times[times < horizon]
        n = times.size
        out.append((times, ice._signs(g_sign, n) * ice._magnitudes(g_mag, n)))
    return out
