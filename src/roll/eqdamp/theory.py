"""Derivation checkpoints of the equivalent viscous damping (thesis eqs. 4.14-4.29).

:func:`zeta_eq` is eq. 4.28 for a given epsilon = phi_i / phi_A, :func:`zeta_eq_limit`
its small-epsilon limit (1 - e^2) / (2 pi) (eq. 4.29), :func:`zeta_eq_from_amplitude`
eq. 4.27 (with the sign of eq. 4.26 corrected, docs/errata.md entry 12).
:func:`energy_balance` checks them by a *direct numerical* energy balance of the
linear oscillator phi'' + 2 zeta omega_n phi' + omega_n^2 phi = 0 restricted by a
barrier at phi = phi_i: one impacting arc is integrated numerically (scipy, event at
the barrier), the impact loss (1/2) v_-^2 (e^2 - 1) is set against
-2 zeta omega_n int phi'^2 dt over the undamped arc (the thesis's assumption, eq. 4.18),
and also against the loss of the *damped* arc (the exact equivalent damping).
:func:`zeta_eq_check` tabulates both over a grid of (e, eps).
:func:`impact_response` is the motion the derivation starts from (Fig. 4.35, eq. 4.19):
the undamped oscillator impacting the barrier, arc after arc.

The model that uses the result, eqdamp (eqs. 4.30-4.31), is :mod:`roll.models.eqdamp`.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr

from roll.io import var_attrs
from roll.params import ParameterError, check_range

__all__ = [
    "zeta_eq",
    "zeta_eq_limit",
    "zeta_eq_from_amplitude",
    "EnergyBalance",
    "energy_balance",
    "zeta_eq_check",
    "impact_response",
]


def _check_values(name: str, values, lo, hi, lo_open=False, hi_open=False) -> np.ndarray:
    """``values`` as a float array after :func:`~roll.params.check_range` of every element."""
    arr = np.asarray(values, dtype=float)
    if arr.size == 0:
        raise ParameterError(f"{name} must hold at least one value: allowed length [1, inf)", name)
    for v in arr.ravel():
        check_range(name, float(v), lo, hi, lo_open, hi_open)
    return arr


def _restitution(e, name="e") -> np.ndarray:
    return _check_values(name, e, 0, 1, lo_open=True)


def zeta_eq(e, eps):
    """Equivalent damping ratio of eq. 4.28 for restitution ``e`` and
    epsilon = phi_i / phi_A (barrier angle over response amplitude):

        zeta_eq = (1 - eps^2)(1 - e^2) / (4 [arccos(eps) - eps sqrt(1 - eps^2)]).

    ``e`` in (0, 1], ``eps`` in (-1, 1) (negative when the barrier is on the
    negative side, as in the thesis's examples); both broadcast.
    """
    e = _restitution(e)
    eps = _check_values("eps", eps, -1, 1, lo_open=True, hi_open=True)
    root = np.sqrt(1.0 - eps**2)
    out = (1.0 - eps**2) * (1.0 - e**2) / (4.0 * (np.arccos(eps) - eps * root))
    return float(out) if out.ndim == 0 else out


def zeta_eq_limit(e):
    """The small-epsilon limit (1 - e^2) / (2 pi) of eq. 4.29 (``e`` in (0, 1])."""
    e = _restitution(e)
    out = (1.0 - e**2) / (2.0 * math.pi)
    return float(out) if out.ndim == 0 else out


def zeta_eq_from_amplitude(e, phi_a, phi_i):
    """Eq. 4.27 with the sign of eq. 4.26 corrected (errata entry 12):

        zeta_eq = (phi_A^2 - phi_i^2)(1 - e^2) / (4 phi_A^2 {arccos(eps) - eps sqrt(1-eps^2)}),

    eps = phi_i / phi_A; needs phi_A > 0 and |phi_i| < phi_A.
    """
    phi_a = check_range("phi_a", phi_a, 0.0, None, lo_open=True, hi_open=True)
    phi_i = check_range("phi_i", phi_i, -phi_a, phi_a, lo_open=True, hi_open=True)
    eps = phi_i / phi_a
    e = _restitution(e)
    root = math.sqrt(1.0 - eps**2)
    out = ((phi_a**2 - phi_i**2) * (1.0 - e**2)
           / (4.0 * phi_a**2 * (math.acos(eps) - eps * root)))
    return float(out) if np.ndim(out) == 0 else out


@dataclass(frozen=True)
class EnergyBalance:
    """One impacting arc of the linear oscillator with a barrier (eqs. 4.14-4.28).

    ``*_formula`` are the thesis's closed forms, the other values come from the
    numerical integration of the arc.
    """

    e: float
    eps: float
    omega_n: float
    phi_a: float
    arc_time: float  # numerical: from leaving the barrier to the return
    arc_time_formula: float  # eq. 4.21
    impact_speed: float  # numerical |phi'| at the return
    impact_speed_formula: float  # omega_n sqrt(phi_A^2 - phi_i^2)
    velocity_integral: float  # numerical int_0^T phi'^2 dt over the undamped arc
    loss_impact: float  # (1/2) v_-^2 (e^2 - 1) (eqs. 4.24-4.26, negative)
    loss_per_zeta_formula: float  # Delta E_eq / zeta_eq of eq. 4.23
    zeta_quadrature: float  # balance with the undamped arc (thesis's assumption)
    zeta_damped: float  # exact: the damped elastic arc returns with speed e v_-
    zeta_formula: float  # eq. 4.28
    zeta_limit: float  # eq. 4.29


def _arc(omega_n, phi_i, v0, zeta, rtol):
    """Integrate phi'' + 2 zeta omega_n phi' + omega_n^2 phi = 0 from the barrier
    (phi_i, v0 > 0) until it returns to phi_i; returns (time, speed, int phi'^2)."""
    from scipy.integrate import solve_ivp  # noqa: PLC0415 - only this checkpoint needs scipy

    def rhs(_t, y):
        return [y[1], -2.0 * zeta * omega_n * y[1] - omega_n**2 * y[0], y[1] ** 2]

    def back(_t, y):
        return y[0] - phi_i

    back.terminal, back.direction = True, -1.0
    t_max = 4.0 * math.pi / omega_n
    sol = solve_ivp(rhs, (0.0, t_max), [phi_i, v0, 0.0], method="DOP853", rtol=rtol,
                    atol=rtol * max(1.0, abs(v0)) * 1e-3, events=back)
    if sol.t_events[0].size == 0:
        return math.nan, math.nan, math.nan
    y = sol.y_events[0][0]
    return float(sol.t_events[0][0]), float(-y[1]), float(y[2])


def energy_balance(e: float, eps: float, omega_n: float = 1.0, phi_a: float = 1.0,
                   rtol: float = 1e-12) -> EnergyBalance:
    """Direct numerical energy balance of one impacting arc (checks eqs. 4.21-4.29).

    The undamped oscillator leaves the barrier phi_i = eps phi_A with speed
    v = omega_n sqrt(phi_A^2 - phi_i^2) (so that its amplitude is phi_A), is
    integrated numerically until it returns, and

    * ``zeta_quadrature`` solves Delta E_in = -2 zeta omega_n int phi'^2 dt with the
      numerically integrated int phi'^2 dt and impact speed: the thesis's balance
      (eq. 4.18: small damping, undamped arc), which must equal eq. 4.28;
    * ``zeta_damped`` is the damping for which the *damped* elastic arc returns to
      the barrier with speed e v, i.e. loses exactly the impact loss; it tends to
      eq. 4.28 as e -> 1, with a relative difference of order zeta.
    """
    e = check_range("e", e, 0.0, 1.0, lo_open=True)
    eps = check_range("eps", eps, -1.0, 1.0, lo_open=True, hi_open=True)
    omega_n = check_range("omega_n", omega_n, 0.0, None, lo_open=True, hi_open=True)
    phi_a = check_range("phi_a", phi_a, 0.0, None, lo_open=True, hi_open=True)
    rtol = check_range("rtol", rtol, 1e-14, 1e-3)
    phi_i = eps * phi_a
    v0 = omega_n * math.sqrt(phi_a**2 - phi_i**2)
    t_arc, v_back, integral = _arc(omega_n, phi_i, v0, 0.0, rtol)
    loss = 0.5 * v_back**2 * (e**2 - 1.0)
    zeta_quad = -loss / (2.0 * omega_n * integral)
    zeta_damped = 0.0
    if e < 1.0:
        from scipy.optimize import brentq  # noqa: PLC0415

        def mismatch(z):
            _, v, _ = _arc(omega_n, phi_i, v0, z, rtol)
            return (v if math.isfinite(v) else 0.0) - e * v0

        hi = 0.05
        while mismatch(hi) > 0.0 and hi < 0.9:
            hi = min(2.0 * hi, 0.9)
        zeta_damped = (brentq(mismatch, 0.0, hi, xtol=1e-14, rtol=1e-12)
                       if mismatch(hi) <= 0.0 else math.nan)
    root = math.sqrt(1.0 - eps**2)
    return EnergyBalance(
        e=e, eps=eps, omega_n=omega_n, phi_a=phi_a,
        arc_time=t_arc, arc_time_formula=(math.pi - 2.0 * math.asin(eps)) / omega_n,
        impact_speed=v_back, impact_speed_formula=v0, velocity_integral=integral,
        loss_impact=loss,
        loss_per_zeta_formula=-2.0 * phi_a**2 * omega_n**2 * (math.acos(eps) - eps * root),
        zeta_quadrature=zeta_quad, zeta_damped=float(zeta_damped),
        zeta_formula=zeta_eq(e, eps), zeta_limit=zeta_eq_limit(e),
    )


def zeta_eq_check(e_values: Sequence[float], eps_values: Sequence[float],
                  omega_n: float = 1.0) -> xr.Dataset:
    """:func:`energy_balance` over a grid: dims (e, eps), formula vs numerics."""
    e_values = _restitution(e_values, "e_values").ravel()
    eps_values = _check_values("eps_values", eps_values, -1, 1, lo_open=True, hi_open=True).ravel()
    shape = (e_values.size, eps_values.size)
    out = {k: np.full(shape, np.nan) for k in ("formula", "quadrature", "damped", "limit")}
    for i, e in enumerate(e_values):
        for j, eps in enumerate(eps_values):
            b = energy_balance(float(e), float(eps), omega_n)
            out["formula"][i, j] = b.zeta_formula
            out["quadrature"][i, j] = b.zeta_quadrature
            out["damped"][i, j] = b.zeta_damped
            out["limit"][i, j] = b.zeta_limit
    dims = ("e", "eps")
    return xr.Dataset(
        {
            "zeta_eq_formula": (dims, out["formula"], var_attrs("1", "equivalent damping ratio, eq. 4.28")),
            "zeta_eq_quadrature": (dims, out["quadrature"], var_attrs(
                "1", "equivalent damping ratio from the numerically integrated undamped arc (eq. 4.18)")),
            "zeta_eq_damped": (dims, out["damped"], var_attrs(
                "1", "damping ratio for which the damped elastic arc loses the impact loss exactly")),
            "zeta_eq_limit": (dims, out["limit"], var_attrs("1", "small-epsilon limit (1-e^2)/(2 pi), eq. 4.29")),
        },
        coords={
            "e": ("e", e_values, var_attrs("1", "coefficient of restitution")),
            "eps": ("eps", eps_values, var_attrs("1", "epsilon = phi_i / phi_A")),
        },
        attrs={"title": "equivalent damping ratio: eqs. 4.28-4.29 against a numerical energy balance",
               "omega_n": omega_n},
    )



def impact_response(eps: float, e: float = 1.0, arcs: int = 3, n_per_arc: int = 400,
                    rtol: float = 1e-12) -> xr.Dataset:
    """Fig. 4.35: the undamped linear oscillator impacting a barrier at phi_i = eps phi_A
    (eqs. 4.19-4.21, omega_n t and phi / phi_A, phi_A the amplitude of the first arc).

    Each arc leaves the barrier with speed v_k, phi = A_k sin(t + arcsin(eps / A_k))
    with A_k = sqrt(eps^2 + v_k^2) (eq. 4.19), and returns after T_k = pi -
    2 arcsin(eps / A_k) (eq. 4.21) with speed -v_k; the impact sends it back with
    v_{k+1} = e v_k (e = 1: every arc the same).  ``phi_free`` is what the barrier
    cuts off: each arc continued below the barrier, A_k sin(t - t_k + arcsin(eps / A_k)),
    from its impact until it would have come back up to phi_i (NaN elsewhere).  The
    attributes give T_0 by eq. 4.21 and by integrating the first arc numerically (scipy
    DOP853, event at the barrier), and the first impact's loss (1/2) v_-^2 (e^2 - 1) of
    eqs. 4.24-4.26 (sign as in errata entry 12) per unit phi_A^2 omega_n^2."""
    e = check_range("e", e, 0.0, 1.0, lo_open=True)
    eps = check_range("eps", eps, -1.0, 1.0, lo_open=True, hi_open=True)
    arcs = int(check_range("arcs", arcs, 1, 100))
    n_per_arc = int(check_range("n_per_arc", n_per_arc, 8, 100000))
    v = math.sqrt(1.0 - eps**2)
    t0, taus, phis, dphis, impacts, speeds, starts = 0.0, [], [], [], [], [], []
    for _ in range(arcs):
        amp = math.hypot(eps, v)
        shift = math.asin(eps / amp)
        T = math.pi - 2.0 * shift
        s = np.linspace(0.0, T, n_per_arc)
        taus.append(t0 + s)
        phis.append(amp * np.sin(s + shift))
        dphis.append(amp * np.cos(s + shift))
        starts.append((t0, T, amp, shift))
        t0 += T
        impacts.append(t0)
        speeds.append(v)
        v *= e
    tau = np.concatenate(taus)
    free = np.full(tau.shape, np.nan)
    for start, T, amp, shift in starts:
        s = tau - start
        cut = (s >= T) & (s <= 2.0 * math.pi)
        free[cut] = amp * np.sin(s[cut] + shift)
    t_num, v_num, _ = _arc(1.0, eps, math.sqrt(1.0 - eps**2), 0.0, rtol)
    imp = ("impact",)
    return xr.Dataset(
        {
            "phi": (("tau",), np.concatenate(phis),
                    var_attrs("1", "roll angle phi / phi_A (eq. 4.19)")),
            "dphi": (("tau",), np.concatenate(dphis),
                     var_attrs("1", "roll rate phi' / (omega_n phi_A) (eq. 4.20)")),
            "phi_free": (("tau",), free, var_attrs(
                "1", "each arc continued below the barrier (the motion the barrier cuts off)")),
            "tau_impact": (imp, np.array(impacts), var_attrs("1", "omega_n t of each impact")),
            "speed_impact": (imp, np.array(speeds),
                             var_attrs("1", "impact speed |phi'_-| / (omega_n phi_A)")),
        },
        coords={"tau": ("tau", tau, var_attrs("1", "omega_n t"))},
        attrs={"title": "undamped roll impacting a one-sided barrier (thesis Fig. 4.35, eq. 4.19)",
               "eps": eps, "e": e, "arcs": arcs,
               "arc_time_formula": math.pi - 2.0 * math.asin(eps),
               "arc_time_numerical": t_num, "impact_speed_numerical": v_num,
               "impact_loss_formula": 0.5 * (1.0 - eps**2) * (e**2 - 1.0)},
    )
