"""The equivalent viscous damping study of thesis section 4.5.

Three layers, each usable on its own:

1. **Derivation checkpoints** (eqs. 4.14-4.29).  :func:`zeta_eq` is eq. 4.28 for a
   given epsilon = phi_i / phi_A, :func:`zeta_eq_limit` its small-epsilon limit
   (1 - e^2) / (2 pi) (eq. 4.29), :func:`zeta_eq_from_amplitude` eq. 4.27 (with the
   sign of eq. 4.26 corrected, docs/errata.md entry 12), and :func:`energy_balance`
   checks them by a *direct numerical* energy balance of the linear oscillator
   phi'' + 2 zeta omega_n phi' + omega_n^2 phi = 0 restricted by a barrier at
   phi = phi_i: one impacting arc is integrated numerically (scipy, event at the
   barrier), the impact loss (1/2) v_-^2 (e^2 - 1) is set against
   -2 zeta omega_n int phi'^2 dt over the undamped arc (the thesis's assumption), and
   also against the loss of the *damped* arc (the exact equivalent damping).

2. **Energy and error** (eqs. 4.32-4.34).  :func:`energy` is E(q, q') of eq. 4.32;
   :func:`sample_indices` picks the n points per forcing period tau_i = i T / n,
   i = 1 .. n_max, from the integrator's dense grid; :func:`error_printed` is
   eq. 4.34 *as printed* (root of a sum over a root-mean-square, so it grows like
   sqrt(n_max), errata entry 14) and :func:`error_relative_rms` the relative RMS
   error RMS(E_I - E_eq) / RMS(E_I).  :func:`record_errors` evaluates both over the
   whole record and over the steady state only (tau_i > transient T).

3. **Studies.**  :func:`compare_run` integrates rk, model2 and eqdamp under both
   readings of the equivalent damping (``eqdamp_reading`` "pi": (1-e^2) nu / pi,
   "2pi": eq. 4.31's (1-e^2) nu / (2 pi)) from one initial condition and stores the
   records, energies, steady-state impact counts and errors (Figs. 4.36-4.46);
   :func:`error_surface` maps the errors over (q_i, nu, e) (Figs. 4.47-4.54);
   :func:`sensitivity` varies the initial condition, the record length and n for
   the three errors the thesis quotes; :func:`quoted_errors_table` tabulates them.

Errors are stored as fractions (units "1"); figures and tables show percent.
Model 2 (the Ivanov transform, exact) is the reference E_I throughout, as in
section 4.5.3 (errata entry 15).  Nothing here knows of Snakemake.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr

from roll.params import EQDAMP_READINGS, Numerics, ParameterError, RollParams, check_periods

__all__ = [
    "SERIES",
    "REFERENCE",
    "ERROR_DEFINITIONS",
    "WINDOWS",
    "zeta_eq",
    "zeta_eq_limit",
    "zeta_eq_from_amplitude",
    "EnergyBalance",
    "energy_balance",
    "zeta_eq_check",
    "energy",
    "rms",
    "error_printed",
    "error_relative_rms",
    "sample_indices",
    "record_errors",
    "steady_impacts",
    "run_params",
    "compare_run",
    "error_surface",
    "surface_grid",
    "sensitivity",
    "quoted_errors_table",
    "check_config",
    "quoted_cases",
    "window_periods",
    "figure_call",
    "PLOT_FUNCTIONS",
]

#: Series of a comparison run: name -> (model, eqdamp_reading).
SERIES: dict[str, tuple[str, str]] = {
    "rk": ("rk", "pi"),
    "model2": ("model2", "pi"),
    "eqdamp_pi": ("eqdamp", "pi"),
    "eqdamp_2pi": ("eqdamp", "2pi"),
}
#: The reference solution E_I of eqs. 4.33-4.34.
REFERENCE = "model2"
#: Error readings: eq. 4.34 as printed, and the relative RMS error.
ERROR_DEFINITIONS = ("printed", "rms")
#: Sample windows: the whole record, and the steady state (tau > transient T).
WINDOWS = ("whole", "steady")

_PHYSICS_KEYS = ("zeta", "gamma", "c3", "c5", "q_capsize", "v_stick")


def _attrs(units: str, long_name: str, **kw) -> dict:
    return {"units": units, "long_name": long_name, **kw}


def _number(name: str, value, lo=None, hi=None, lo_open=False, hi_open=False) -> float:
    """``float(value)`` after a range check that raises :class:`ParameterError`."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(f"{name} must be a number, got {value!r}", name)
    v = float(value)
    lb = "(" if lo_open or lo is None else "["
    rb = ")" if hi_open or hi is None else "]"
    rng = f"{lb}{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}{rb}"
    bad = not math.isfinite(v) or (
        (lo is not None and (v <= lo if lo_open else v < lo))
        or (hi is not None and (v >= hi if hi_open else v > hi))
    )
    if bad:
        raise ParameterError(f"{name} = {value!r} is out of range: allowed {rng}", name)
    return v


def _restitution(e, name="e"):
    e = np.asarray(e, dtype=float)
    if e.size == 0 or not np.all(np.isfinite(e)) or np.any(e <= 0.0) or np.any(e > 1.0):
        raise ParameterError(f"{name} = {e!r} is out of range: allowed (0, 1]", name)
    return e


# =========================================================================== #
# 1. Derivation checkpoints (eqs. 4.14-4.29)
# =========================================================================== #
def zeta_eq(e, eps):
    """Equivalent damping ratio of eq. 4.28 for restitution ``e`` and
    epsilon = phi_i / phi_A (barrier angle over response amplitude):

        zeta_eq = (1 - eps^2)(1 - e^2) / (4 [arccos(eps) - eps sqrt(1 - eps^2)]).

    ``e`` in (0, 1], ``eps`` in (-1, 1) (negative when the barrier is on the
    negative side, as in the thesis's examples); both broadcast.
    """
    e = _restitution(e)
    eps = np.asarray(eps, dtype=float)
    if eps.size == 0 or not np.all(np.isfinite(eps)) or np.any(np.abs(eps) >= 1.0):
        raise ParameterError(f"eps = {eps!r} is out of range: allowed (-1, 1)", "eps")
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
    phi_a = _number("phi_a", phi_a, 0.0, None, lo_open=True)
    phi_i = _number("phi_i", phi_i, -phi_a, phi_a, lo_open=True, hi_open=True)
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
    e = float(_restitution(_number("e", e, 0.0, 1.0, lo_open=True)))
    eps = _number("eps", eps, -1.0, 1.0, lo_open=True, hi_open=True)
    omega_n = _number("omega_n", omega_n, 0.0, None, lo_open=True)
    phi_a = _number("phi_a", phi_a, 0.0, None, lo_open=True)
    rtol = _number("rtol", rtol, 1e-14, 1e-3)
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
    e_values = np.asarray(_restitution(e_values, "e_values"), dtype=float).ravel()
    eps_values = np.asarray(eps_values, dtype=float).ravel()
    if eps_values.size == 0 or np.any(np.abs(eps_values) >= 1.0):
        raise ParameterError(f"eps_values = {eps_values!r} is out of range: allowed (-1, 1)",
                             "eps_values")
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
            "zeta_eq_formula": (dims, out["formula"], _attrs("1", "equivalent damping ratio, eq. 4.28")),
            "zeta_eq_quadrature": (dims, out["quadrature"], _attrs(
                "1", "equivalent damping ratio from the numerically integrated undamped arc (eq. 4.18)")),
            "zeta_eq_damped": (dims, out["damped"], _attrs(
                "1", "damping ratio for which the damped elastic arc loses the impact loss exactly")),
            "zeta_eq_limit": (dims, out["limit"], _attrs("1", "small-epsilon limit (1-e^2)/(2 pi), eq. 4.29")),
        },
        coords={
            "e": ("e", e_values, _attrs("1", "coefficient of restitution")),
            "eps": ("eps", eps_values, _attrs("1", "epsilon = phi_i / phi_A")),
        },
        attrs={"title": "equivalent damping ratio: eqs. 4.28-4.29 against a numerical energy balance",
               "omega_n": omega_n},
    )


# =========================================================================== #
# 2. Energy and error (eqs. 4.32-4.34)
# =========================================================================== #
def energy(q, dq, c3: float = -1.1, c5: float = 0.1):
    """Total energy of the free undamped system, eq. 4.32:

        E(q, q') = q'^2 / 2 + (q^2 / 2)(1 + C3 q^2 / 2 + C5 q^4 / 3).
    """
    q = np.asarray(q, dtype=float)
    dq = np.asarray(dq, dtype=float)
    q2 = q * q
    out = 0.5 * dq * dq + 0.5 * q2 * (1.0 + 0.5 * c3 * q2 + c5 * q2 * q2 / 3.0)
    return float(out) if out.ndim == 0 else out


def _pair(E_ref, E_test):
    E_ref = np.asarray(E_ref, dtype=float).ravel()
    E_test = np.asarray(E_test, dtype=float).ravel()
    if E_ref.size == 0:
        raise ParameterError("E_ref must hold at least one sample: allowed length [1, inf)",
                             "E_ref")
    if E_test.shape != E_ref.shape:
        raise ParameterError(
            f"E_test has {E_test.size} samples, E_ref {E_ref.size}: allowed equal lengths",
            "E_test")
    return E_ref, E_test


def rms(E) -> float:
    """Root mean square of the samples, eq. 4.33 (NaN if any sample is NaN)."""
    E = np.asarray(E, dtype=float).ravel()
    if E.size == 0:
        raise ParameterError("E must hold at least one sample: allowed length [1, inf)", "E")
    return float(np.sqrt(np.mean(E * E)))


def _ratio(num: float, den: float) -> float:
    if not (math.isfinite(num) and math.isfinite(den)):
        return math.nan
    if den == 0.0:
        return 0.0 if num == 0.0 else math.inf
    return num / den


def error_printed(E_ref, E_test) -> float:
    """Eq. 4.34 as printed: sqrt(sum_i (E_I - E_eq)^2) / RMS(E_I).

    The numerator is the root of a *sum*, the denominator a root *mean* square, so
    this equals sqrt(n_max) x :func:`error_relative_rms` (errata entry 14).
    """
    E_ref, E_test = _pair(E_ref, E_test)
    d = E_ref - E_test
    return _ratio(float(np.sqrt(np.sum(d * d))), rms(E_ref))


def error_relative_rms(E_ref, E_test) -> float:
    """Relative RMS error RMS(E_I - E_eq) / RMS(E_I) (eq. 4.34 with the sum read as a mean)."""
    E_ref, E_test = _pair(E_ref, E_test)
    return _ratio(rms(E_ref - E_test), rms(E_ref))


_ERROR_FUNCTIONS = {"printed": error_printed, "rms": error_relative_rms}


def sample_indices(steps_per_period: int, n_per_period: int, periods: int,
                   start_period: int = 0) -> np.ndarray:
    """Dense-grid indices of the error samples tau_i = i T / n (eq. 4.33).

    The integrator's dense grid is tau_k = k T / N (N = ``steps_per_period``); the
    samples are i = 1 .. n_max with n_max = n x ``periods`` (tau_max = periods T),
    i.e. k = i N / n, so n must divide N.  ``start_period`` keeps only the samples
    with tau_i > start_period T (the steady state).
    """
    N = check_periods("steps_per_period", steps_per_period, 1, 1 << 20)
    n = check_periods("n_per_period", n_per_period, 1, N)
    if N % n:
        raise ParameterError(
            f"n_per_period = {n} must divide steps_per_period = {N}: allowed the divisors of {N}",
            "n_per_period")
    periods = check_periods("periods", periods, 1)
    start = check_periods("start_period", start_period, 0, periods - 1)
    return np.arange(start * n + 1, periods * n + 1) * (N // n)


def _energy_of(traj, c3, c5):
    return energy(traj.dense[:, 0], traj.dense[:, 1], c3, c5)


def record_errors(E_ref, E_test, steps_per_period: int, n_per_period: int, periods: int,
                  transient: int) -> dict[str, float]:
    """Both error readings over the whole record and over the steady state.

    ``E_ref``, ``E_test``: energies on the dense grid tau_k = k T / N,
    k = 0 .. periods N.  Returns ``{"printed_whole", "printed_steady", "rms_whole",
    "rms_steady"}`` (fractions; NaN where a record holds NaN, e.g. after a capsize).
    """
    out = {}
    for window, start in (("whole", 0), ("steady", transient)):
        idx = sample_indices(steps_per_period, n_per_period, periods, start)
        for name, fn in _ERROR_FUNCTIONS.items():
            out[f"{name}_{window}"] = fn(np.asarray(E_ref)[idx], np.asarray(E_test)[idx])
    return out


def steady_impacts(traj, transient: int) -> tuple[int, float]:
    """Impacts after ``transient`` forcing periods: (count, count per period).

    For rk and model2 these are the physical impacts q -> q_i (q' -> -e q'); for
    eqdamp (the elastic Zhuravlev field with added damping) the barrier
    crossings z = 0, which are its (elastic) impacts.
    """
    transient = check_periods("transient", transient, 0, traj.periods - 1)
    t0 = transient * traj.params.period
    count = int(np.count_nonzero(traj.impact_time >= t0))
    return count, count / (traj.periods - transient)


# =========================================================================== #
# 3. Studies
# =========================================================================== #
def run_params(physics: Mapping | None, model: str, qi: float, nu: float, a: float, e: float,
               reading: str = "pi") -> RollParams:
    """:class:`RollParams` of one run: the shared ``physics`` coefficients (zeta,
    gamma, c3, c5, q_capsize, v_stick; defaults where absent) with this study's
    q_i, nu, a, e and equivalent-damping reading."""
    physics = {} if physics is None else physics
    kw = {k: physics[k] for k in _PHYSICS_KEYS if k in physics}
    return RollParams(model=model, nu=nu, a=a, e=e, qi=qi, eqdamp_reading=reading, **kw)


def _simulate(params, z0, dz0, periods, numerics):
    from roll.integrate.trajectory import simulate  # noqa: PLC0415 - keeps the config layer light

    q0 = params.qi + z0
    return simulate(params, q0, dz0, periods, numerics, dense=True)


def _check_run(z0, dz0, periods, transient, n_per_period, numerics):
    _number("z0", z0, 0.0, None)
    _number("dz0", dz0, -10.0, 10.0)
    periods = check_periods("periods", periods, 2)
    transient = check_periods("transient", transient, 0, periods - 1)
    sample_indices(numerics.steps_per_period, n_per_period, periods)
    return periods, transient


def compare_run(qi: float, nu: float, a: float, e: float, z0: float = 0.01, dz0: float = 0.01,
                periods: int = 600, transient: int = 300, n_per_period: int = 32,
                physics: Mapping | None = None, numerics: Numerics = Numerics(),
                series: Sequence[str] = tuple(SERIES)) -> xr.Dataset:
    """rk, model2 and eqdamp (both readings) from one initial condition.

    The initial condition is the thesis's (z0, z0'): q0 = q_i + z0, q0' = z0'.
    Returns a dataset with dims (series, time): ``q``, ``dq``, ``energy`` (eq. 4.32)
    on the dense grid, and per series the steady-state impact count and rate, an
    ``impacts_in_steady_state`` flag, the steady-state range of q, the resulting
    epsilon = q_i / max q and eq. 4.28's zeta_eq at it, and the four errors of
    the series' energy against Model 2's (:func:`record_errors`).
    """
    periods, transient = _check_run(z0, dz0, periods, transient, n_per_period, numerics)
    series = list(series)
    unknown = [s for s in series if s not in SERIES]
    if not series or unknown:
        raise ParameterError(f"series = {series!r}: allowed a non-empty subset of {tuple(SERIES)}",
                             "series")
    if REFERENCE not in series:
        series.insert(0, REFERENCE)
    N = numerics.steps_per_period
    trajs = {}
    for name in series:
        model, reading = SERIES[name]
        trajs[name] = _simulate(run_params(physics, model, qi, nu, a, e, reading), z0, dz0,
                                periods, numerics)
    p0 = trajs[REFERENCE].params
    c3, c5 = p0.c3, p0.c5
    E = {s: _energy_of(t, c3, c5) for s, t in trajs.items()}
    n_t = periods * N + 1
    k0 = transient * N
    per = {key: [] for key in ("imp", "rate", "qmin", "qmax", "caps", "zeff", "err")}
    for s in series:
        t = trajs[s]
        count, rate = steady_impacts(t, transient)
        q_ss = t.dense[k0:, 0]
        per["imp"].append(count)
        per["rate"].append(rate)
        per["qmin"].append(float(np.min(q_ss)) if np.all(np.isfinite(q_ss)) else math.nan)
        per["qmax"].append(float(np.max(q_ss)) if np.all(np.isfinite(q_ss)) else math.nan)
        per["caps"].append(int(t.capsized))
        per["zeff"].append(t.params.zeta_effective)
        per["err"].append(record_errors(E[REFERENCE], E[s], N, n_per_period, periods, transient))
    qmax = np.asarray(per["qmax"])
    eps = np.where(qmax > abs(qi), qi / np.where(qmax > 0, qmax, np.nan), np.nan)
    zeq = np.array([zeta_eq(e, x) if np.isfinite(x) else np.nan for x in eps])
    ds = xr.Dataset(
        {
            "q": (("series", "time"), np.stack([trajs[s].dense[:n_t, 0] for s in series]),
                  _attrs("1", "roll angle q = phi / phi_c")),
            "dq": (("series", "time"), np.stack([trajs[s].dense[:n_t, 1] for s in series]),
                   _attrs("1", "roll rate q' = dq/dtau")),
            "energy": (("series", "time"), np.stack([E[s][:n_t] for s in series]),
                       _attrs("1", "total energy E(q, q') of the free undamped system, eq. 4.32")),
            "impacts_steady": ("series", np.asarray(per["imp"], dtype=np.int64), _attrs(
                "1", "number of impacts after the transient")),
            "impacts_per_period_steady": ("series", np.asarray(per["rate"]), _attrs(
                "1", "impacts per forcing period after the transient")),
            "impacts_in_steady_state": ("series", (np.asarray(per["imp"]) > 0).astype(np.int8),
                                        _attrs("1", "the series impacts after the transient",
                                               flag_values=np.array([0, 1], np.int8),
                                               flag_meanings="no_impact impacts")),
            "q_min_steady": ("series", np.asarray(per["qmin"]),
                             _attrs("1", "smallest roll angle after the transient")),
            "q_max_steady": ("series", np.asarray(per["qmax"]),
                             _attrs("1", "largest roll angle after the transient (amplitude phi_A)")),
            "epsilon_steady": ("series", eps, _attrs(
                "1", "epsilon = q_i / max q after the transient (NaN if max q <= |q_i|)")),
            "zeta_eq_steady": ("series", zeq, _attrs(
                "1", "eq. 4.28 at epsilon_steady (to compare with the limit (1-e^2)/(2 pi))")),
            "zeta_effective": ("series", np.asarray(per["zeff"]), _attrs(
                "1", "linear damping coefficient of the integrated equation (zeta-bar + equivalent term)")),
            "capsized": ("series", np.asarray(per["caps"], dtype=np.int8), _attrs(
                "1", "capsize flag", flag_values=np.array([0, 1], np.int8),
                flag_meanings="safe capsized")),
        },
        coords={
            "series": ("series", np.array(series), _attrs("1", "model and equivalent-damping reading")),
            "tau": ("time", np.arange(n_t) * p0.period / N,
                    _attrs("1", "nondimensional time tau = omega_n t")),
        },
    )
    for key in per["err"][0]:
        definition, window = key.split("_")
        ds[f"error_{key}"] = ("series", np.array([err[key] for err in per["err"]]), _attrs(
            "1", f"energy error against Model 2, {_DEF_TEXT[definition]}, {_WIN_TEXT[window]}"))
    ds.attrs = {
        "title": "equivalent damping study: rk, Model 2 and eqdamp from one initial condition",
        "qi": float(qi), "nu": float(nu), "a": float(a), "e": float(e), "z0": float(z0),
        "dz0": float(dz0), "q0": float(qi + z0), "dq0": float(dz0), "periods": periods,
        "transient": transient, "n_per_period": int(n_per_period), "steps_per_period": N,
        "zeta_eq_limit": zeta_eq_limit(e),
        **{k: getattr(p0, k) for k in _PHYSICS_KEYS},
    }
    return ds


_DEF_TEXT = {"printed": "eq. 4.34 as printed (root of sum over RMS)",
             "rms": "relative RMS error RMS(E_I - E_eq)/RMS(E_I)"}
_WIN_TEXT = {"whole": "whole record", "steady": "steady state (after the transient)"}


def surface_grid(nu_min: float, nu_max: float, nu_step: float, e_min: float, e_max: float,
                 n_e: int) -> tuple[np.ndarray, np.ndarray]:
    """The (nu, e) grid of an error surface: nu from nu_min to nu_max in steps of
    nu_step (end included when it lies on the grid), n_e values of e, evenly
    spaced over [e_min, e_max]."""
    nu_min = _number("nu_min", nu_min, 0.0, 10.0, lo_open=True)
    nu_max = _number("nu_max", nu_max, nu_min, 10.0)
    nu_step = _number("nu_step", nu_step, 0.0, 10.0, lo_open=True)
    e_min = _number("e_min", e_min, 0.0, 1.0, lo_open=True)
    e_max = _number("e_max", e_max, e_min, 1.0)
    n_e = check_periods("n_e", n_e, 1, 10000)
    if n_e > 1 and e_max == e_min:
        raise ParameterError(f"e_max = {e_max} must exceed e_min = {e_min} when n_e > 1", "e_max")
    k = int(math.floor((nu_max - nu_min) / nu_step + 1e-9))
    nu = np.round(nu_min + nu_step * np.arange(k + 1), 12)
    e = np.round(np.linspace(e_min, e_max, n_e), 12) if n_e > 1 else np.array([e_min])
    return nu, e


_SURFACE_SERIES = ("model2", "eqdamp_pi", "eqdamp_2pi")


def error_surface(qi: Sequence[float], a: Sequence[float], nu: Sequence[float],
                  e: Sequence[float], z0: float = 0.01, dz0: float = 0.01, periods: int = 400,
                  transient: int = 200, n_per_period: int = 32,
                  physics: Mapping | None = None, numerics: Numerics = Numerics(),
                  numerical_floor: bool = True, progress=None) -> xr.Dataset:
    """Energy error of eqdamp against Model 2 over (q_i, nu, e) (Figs. 4.47-4.54).

    ``a[k]`` is the excitation amplitude used with ``qi[k]`` (the thesis uses 0.08,
    and 0.06 for q_i = -0.4).  Every grid point integrates Model 2 and eqdamp under
    both readings from (z0, z0') and stores, with dims (qi, nu, e),
    ``error_<printed|rms>_<whole|steady>_<pi|2pi>`` (fractions), the steady-state
    impacts per period of each model and capsize flags (errors are NaN where a
    run capsized).  With ``numerical_floor`` R.K. is integrated too and
    ``floor_<printed|rms>_<whole|steady>`` holds its error against Model 2: the two
    are the same physics, so this is the numerical floor of the comparison - large
    where the motion is chaotic and rounding-level differences grow.
    ``progress(i, n)`` is called after each grid point if given.
    """
    qi = np.asarray(qi, dtype=float).ravel()
    a = np.asarray(a, dtype=float).ravel()
    nu = np.asarray(nu, dtype=float).ravel()
    e = np.asarray(e, dtype=float).ravel()
    for name, arr in (("qi", qi), ("a", a), ("nu", nu), ("e", e)):
        if arr.size == 0:
            raise ParameterError(f"{name} must hold at least one value: allowed length [1, inf)", name)
    if a.size != qi.size:
        raise ParameterError(f"a has {a.size} values for {qi.size} values of qi: allowed equal lengths", "a")
    periods, transient = _check_run(z0, dz0, periods, transient, n_per_period, numerics)
    for k in range(qi.size):  # validate every parameter before the first run
        for x in nu:
            for y in e:
                run_params(physics, "model2", float(qi[k]), float(x), float(a[k]), float(y))
    N = numerics.steps_per_period
    shape = (qi.size, nu.size, e.size)
    err = {f"{d}_{w}_{r}": np.full(shape, np.nan)
           for d in ERROR_DEFINITIONS for w in WINDOWS for r in EQDAMP_READINGS}
    series = _SURFACE_SERIES + (("rk",) if numerical_floor else ())
    floor = {f"{d}_{w}": np.full(shape, np.nan) for d in ERROR_DEFINITIONS for w in WINDOWS}
    rate = {s: np.full(shape, np.nan) for s in series}
    caps = {s: np.zeros(shape, np.int8) for s in series}
    total, done = qi.size * nu.size * e.size, 0
    for i in range(qi.size):
        for j in range(nu.size):
            for k in range(e.size):
                E, idx = {}, (i, j, k)
                for s in series:
                    model, reading = SERIES[s]
                    t = _simulate(run_params(physics, model, float(qi[i]), float(nu[j]),
                                             float(a[i]), float(e[k]), reading),
                                  z0, dz0, periods, numerics)
                    E[s] = _energy_of(t, t.params.c3, t.params.c5)
                    rate[s][idx] = steady_impacts(t, transient)[1]
                    caps[s][idx] = int(t.capsized)
                for r in EQDAMP_READINGS:
                    res = record_errors(E[REFERENCE], E[f"eqdamp_{r}"], N, n_per_period,
                                        periods, transient)
                    for key, val in res.items():
                        err[f"{key}_{r}"][idx] = val
                if numerical_floor:
                    res = record_errors(E[REFERENCE], E["rk"], N, n_per_period, periods, transient)
                    for key, val in res.items():
                        floor[key][idx] = val
                done += 1
                if progress is not None:
                    progress(done, total)
    dims = ("qi", "nu", "e")
    data = {}
    for key, arr in err.items():
        d, w, r = key.split("_")
        data[f"error_{key}"] = (dims, arr, _attrs(
            "1", f"energy error of eqdamp ({_READING_TEXT[r]}) against Model 2, "
                 f"{_DEF_TEXT[d]}, {_WIN_TEXT[w]}", eqdamp_reading=r, error_definition=d,
            window=w))
    if numerical_floor:
        for key, arr in floor.items():
            d, w = key.split("_")
            data[f"floor_{key}"] = (dims, arr, _attrs(
                "1", f"energy error of R.K. against Model 2 (numerical floor), {_DEF_TEXT[d]}, "
                     f"{_WIN_TEXT[w]}", error_definition=d, window=w))
    for s in series:
        data[f"impacts_per_period_{s}"] = (dims, rate[s], _attrs(
            "1", f"impacts per forcing period after the transient, {s}"))
        data[f"capsized_{s}"] = (dims, caps[s], _attrs(
            "1", f"capsize flag, {s}", flag_values=np.array([0, 1], np.int8),
            flag_meanings="safe capsized"))
    p0 = run_params(physics, "model2", float(qi[0]), float(nu[0]), float(a[0]), float(e[0]))
    return xr.Dataset(
        data,
        coords={
            "qi": ("qi", qi, _attrs("1", "barrier angle q_i")),
            "nu": ("nu", nu, _attrs("1", "excitation frequency ratio nu = Omega / omega_n")),
            "e": ("e", e, _attrs("1", "coefficient of restitution")),
            "a": ("qi", a, _attrs("1", "excitation amplitude used with each q_i")),
        },
        attrs={
            "title": "energy error of the equivalent damping method against Model 2 (eqs. 4.32-4.34)",
            "z0": float(z0), "dz0": float(dz0), "periods": periods, "transient": transient,
            "n_per_period": int(n_per_period), "steps_per_period": N,
            **{k: getattr(p0, k) for k in _PHYSICS_KEYS},
        },
    )


_READING_TEXT = {"pi": "(1-e^2) nu / pi", "2pi": "(1-e^2) nu / (2 pi), eq. 4.31"}


def sensitivity(cases: Mapping[str, Mapping], z0: float = 0.01, dz0: float = 0.01,
                periods: int = 600, transient: int = 300, n_per_period: int = 32,
                record_periods: Sequence[int] = (10, 20, 50, 100, 200, 600, 1000),
                n_values: Sequence[int] = (1, 4, 16, 32),
                ic_z0: Sequence[float] = (0.01,), ic_dz0: Sequence[float] = (0.01,),
                physics: Mapping | None = None,
                numerics: Numerics = Numerics()) -> xr.Dataset:
    """How the quoted errors depend on record length, n and initial condition.

    ``cases`` maps a name to ``{qi, nu, a, e, window, thesis_percent}`` (window
    "whole" or "steady": the record part the thesis's statement refers to).  For
    each case and reading:

    * ``record_*`` (dim ``record``): the nominal initial condition over records of
      ``record_periods`` periods; the steady state is the part after
      round(P x transient / periods) periods (the nominal transient fraction);
    * ``nsamp_*`` (dim ``n``): the nominal record sampled with n points per period;
    * ``ic_*`` (dims ``ic_z0``, ``ic_dz0``): the nominal record from other initial
      conditions, with the steady-state impact rates of Model 2 and eqdamp;
    * ``nominal_*``: the nominal record, initial condition and n;
    * ``floor_*``: R.K. against Model 2 over the nominal record (the same physics:
      the numerical floor of the comparison);
    * ``upright_*``: the nominal record from q0 = z0 (measured from the upright
      position) instead of q0 = q_i + z0 - a reading of the thesis's initial
      condition that would put the ship near upright rather than at the barrier.
    """
    periods, transient = _check_run(z0, dz0, periods, transient, n_per_period, numerics)
    names = list(cases)
    if not names:
        raise ParameterError("cases must hold at least one case: allowed length [1, inf)", "cases")
    rec = [check_periods("record_periods", int(p), 2) for p in record_periods]
    nvals = [int(n) for n in n_values]
    for n in nvals:
        sample_indices(numerics.steps_per_period, n, periods)
    if not rec or not nvals:
        raise ParameterError("record_periods and n_values must not be empty", "record_periods")
    z0s = [_number("ic_z0", x, 0.0, None) for x in ic_z0]
    dz0s = [_number("ic_dz0", x, -10.0, 10.0) for x in ic_dz0]
    if not z0s or not dz0s:
        raise ParameterError("ic_z0 and ic_dz0 must not be empty", "ic_z0")
    for name in names:
        c = cases[name]
        if c.get("window") not in WINDOWS:
            raise ParameterError(f"cases.{name}.window = {c.get('window')!r} is not one of {WINDOWS}",
                                 f"cases.{name}.window")
        run_params(physics, "model2", c["qi"], c["nu"], c["a"], c["e"])
    N = numerics.steps_per_period
    R = EQDAMP_READINGS
    nc, nr = len(names), len(R)
    keys = [f"{d}_{w}" for d in ERROR_DEFINITIONS for w in WINDOWS]
    out = {f"record_{k}": np.full((nc, nr, len(rec)), np.nan) for k in keys}
    out.update({f"nsamp_{k}": np.full((nc, nr, len(nvals)), np.nan) for k in keys})
    out.update({f"ic_{k}": np.full((nc, nr, len(z0s), len(dz0s)), np.nan) for k in keys})
    out.update({f"nominal_{k}": np.full((nc, nr), np.nan) for k in keys})
    out.update({f"upright_{k}": np.full((nc, nr), np.nan) for k in keys})
    up_rate = np.full((nc, 1 + nr), np.nan)
    floor = {k: np.full(nc, np.nan) for k in keys}
    ic_rate_ref = np.full((nc, len(z0s), len(dz0s)), np.nan)
    ic_rate_eq = np.full((nc, nr, len(z0s), len(dz0s)), np.nan)
    nom_rate = np.full((nc, 1 + nr), np.nan)
    p_long = max(max(rec), periods)

    def runs(c, zz, dd, P):
        trajs = {}
        for s in _SURFACE_SERIES:
            model, reading = SERIES[s]
            trajs[s] = _simulate(run_params(physics, model, c["qi"], c["nu"], c["a"], c["e"],
                                            reading), zz, dd, P, numerics)
        return trajs

    for ci, name in enumerate(names):
        c = cases[name]
        trajs = runs(c, z0, dz0, p_long)
        E = {s: _energy_of(t, t.params.c3, t.params.c5) for s, t in trajs.items()}
        for ri, r in enumerate(R):
            Eq = E[f"eqdamp_{r}"]
            for pi_, P in enumerate(rec):
                tr = int(round(P * transient / periods))
                tr = min(max(tr, 0), P - 1)
                res = record_errors(E[REFERENCE], Eq, N, n_per_period, P, tr)
                for k in keys:
                    out[f"record_{k}"][ci, ri, pi_] = res[k]
            for ni, n in enumerate(nvals):
                res = record_errors(E[REFERENCE], Eq, N, n, periods, transient)
                for k in keys:
                    out[f"nsamp_{k}"][ci, ri, ni] = res[k]
            res = record_errors(E[REFERENCE], Eq, N, n_per_period, periods, transient)
            for k in keys:
                out[f"nominal_{k}"][ci, ri] = res[k]
        # steady-state impact rates of the nominal record (its first `periods` periods)
        t0 = transient * trajs[REFERENCE].params.period
        t1 = periods * trajs[REFERENCE].params.period
        for si, s in enumerate(_SURFACE_SERIES):
            it = trajs[s].impact_time
            nom_rate[ci, si] = np.count_nonzero((it >= t0) & (it < t1)) / (periods - transient)
        rk = _simulate(run_params(physics, "rk", c["qi"], c["nu"], c["a"], c["e"]), z0, dz0,
                       periods, numerics)
        res = record_errors(E[REFERENCE][: periods * N + 1], _energy_of(rk, rk.params.c3, rk.params.c5),
                            N, n_per_period, periods, transient)
        for k in keys:
            floor[k][ci] = res[k]
        tr_up = runs(c, z0 - c["qi"], dz0, periods)
        Eu = {s: _energy_of(t, t.params.c3, t.params.c5) for s, t in tr_up.items()}
        for ri, r in enumerate(R):
            res = record_errors(Eu[REFERENCE], Eu[f"eqdamp_{r}"], N, n_per_period, periods, transient)
            for k in keys:
                out[f"upright_{k}"][ci, ri] = res[k]
        for si, s in enumerate(_SURFACE_SERIES):
            up_rate[ci, si] = steady_impacts(tr_up[s], transient)[1]
        for zi, zz in enumerate(z0s):
            for di, dd in enumerate(dz0s):
                tr_ic = runs(c, zz, dd, periods)
                Ei = {s: _energy_of(t, t.params.c3, t.params.c5) for s, t in tr_ic.items()}
                ic_rate_ref[ci, zi, di] = steady_impacts(tr_ic[REFERENCE], transient)[1]
                for ri, r in enumerate(R):
                    res = record_errors(Ei[REFERENCE], Ei[f"eqdamp_{r}"], N, n_per_period,
                                        periods, transient)
                    for k in keys:
                        out[f"ic_{k}"][ci, ri, zi, di] = res[k]
                    ic_rate_eq[ci, ri, zi, di] = steady_impacts(tr_ic[f"eqdamp_{r}"], transient)[1]
    data = {}
    dims = {"record": ("case", "reading", "record"), "nsamp": ("case", "reading", "n"),
            "ic": ("case", "reading", "ic_z0", "ic_dz0"), "nominal": ("case", "reading"),
            "upright": ("case", "reading")}
    what = {"record": "against record length", "nsamp": "against samples per period",
            "ic": "against initial condition", "nominal": "nominal record and initial condition",
            "upright": "nominal record from q0 = z0 instead of q_i + z0"}
    for key, arr in out.items():
        part, d, w = key.split("_")
        data[f"{part}_error_{d}_{w}"] = (dims[part], arr, _attrs(
            "1", f"energy error against Model 2 ({what[part]}), {_DEF_TEXT[d]}, {_WIN_TEXT[w]}"))
    data["ic_impacts_per_period_model2"] = (("case", "ic_z0", "ic_dz0"), ic_rate_ref, _attrs(
        "1", "Model 2 impacts per forcing period after the transient"))
    data["ic_impacts_per_period_eqdamp"] = (("case", "reading", "ic_z0", "ic_dz0"), ic_rate_eq,
                                            _attrs("1", "eqdamp impacts per forcing period after the transient"))
    data["nominal_impacts_per_period"] = (("case", "model"), nom_rate, _attrs(
        "1", "impacts per forcing period after the transient, nominal run"))
    for k, arr in floor.items():
        d, w = k.split("_")
        data[f"floor_error_{d}_{w}"] = ("case", arr, _attrs(
            "1", f"energy error of R.K. against Model 2 (numerical floor), nominal run, "
                 f"{_DEF_TEXT[d]}, {_WIN_TEXT[w]}"))
    data["upright_impacts_per_period"] = (("case", "model"), up_rate, _attrs(
        "1", "impacts per forcing period after the transient, run from q0 = z0"))
    data["thesis_error"] = ("case", np.array([float(cases[n]["thesis_percent"]) / 100 for n in names]),
                            _attrs("1", "error quoted by the thesis (section 4.5.3.1)"))
    data["steady_window"] = ("case", np.array([int(cases[n]["window"] == "steady") for n in names],
                                              np.int8),
                             _attrs("1", "record part of the thesis statement",
                                    flag_values=np.array([0, 1], np.int8),
                                    flag_meanings="whole_record steady_state"))
    for key in ("qi", "nu", "a", "e"):
        data[f"case_{key}"] = ("case", np.array([float(cases[n][key]) for n in names]),
                               _attrs("1", f"{key} of the case"))
    p0 = run_params(physics, "model2", cases[names[0]]["qi"], cases[names[0]]["nu"],
                    cases[names[0]]["a"], cases[names[0]]["e"])
    return xr.Dataset(
        data,
        coords={
            "case": ("case", np.array(names), _attrs("1", "quoted error (thesis section 4.5.3.1)")),
            "reading": ("reading", np.array(R), _attrs("1", "equivalent damping reading")),
            "record": ("record", np.array(rec), _attrs("1", "record length in forcing periods")),
            "n": ("n", np.array(nvals), _attrs("1", "error samples per forcing period")),
            "ic_z0": ("ic_z0", np.array(z0s), _attrs("1", "initial z0 = q0 - q_i")),
            "ic_dz0": ("ic_dz0", np.array(dz0s), _attrs("1", "initial z0' = q0'")),
            "model": ("model", np.array(_SURFACE_SERIES), _attrs("1", "model and reading")),
        },
        attrs={
            "title": "sensitivity of the quoted equivalent-damping errors",
            "z0": float(z0), "dz0": float(dz0), "periods": periods, "transient": transient,
            "n_per_period": int(n_per_period), "steps_per_period": N,
            **{k: getattr(p0, k) for k in _PHYSICS_KEYS},
        },
    )


def _pct(x) -> str:
    return "nan" if not np.isfinite(x) else f"{100 * x:.3g}"


def _range(arr) -> str:
    arr = np.asarray(arr, dtype=float).ravel()
    arr = arr[np.isfinite(arr)]
    if arr.size == 0:
        return "nan"
    return f"{_pct(arr.min())}-{_pct(arr.max())}"


def quoted_errors_table(sens: xr.Dataset):
    """The thesis's three quoted errors against the reproduced ones (a DataFrame).

    One row per case: the thesis value and window, the nominal value of each
    reading (eq. 4.34 as printed and relative RMS, percent), the ranges of the
    relative RMS error over the initial conditions and the record lengths of
    :func:`sensitivity`, the record length whose relative RMS error comes closest to
    the thesis value, the nominal steady-state impact rates, and the relative RMS
    error and impact rates of the run from q0 = z0 (``upright``).
    """
    import pandas as pd  # noqa: PLC0415

    rows = []
    for case in sens["case"].values:
        c = sens.sel(case=case)
        w = "steady" if int(c["steady_window"]) else "whole"
        row = {"case": str(case),
               "parameters": (f"qi={float(c['case_qi']):g} nu={float(c['case_nu']):g} "
                              f"a={float(c['case_a']):g} e={float(c['case_e']):g}"),
               "window": w, "thesis_percent": round(100 * float(c["thesis_error"]), 6)}
        for r in sens["reading"].values:
            cr = c.sel(reading=r)
            for d in ERROR_DEFINITIONS:
                row[f"{d}_{r}_percent"] = _pct(float(cr[f"nominal_error_{d}_{w}"]))
        for r in sens["reading"].values:
            cr = c.sel(reading=r)
            row[f"rms_{r}_ic_range_percent"] = _range(cr[f"ic_error_rms_{w}"].values)
            rec = np.asarray(cr[f"record_error_rms_{w}"].values, dtype=float)
            row[f"rms_{r}_record_range_percent"] = _range(rec)
            gap = np.abs(rec - float(c["thesis_error"]))
            best = int(np.nanargmin(gap)) if np.any(np.isfinite(gap)) else None
            row[f"rms_{r}_closest_record_periods"] = (
                "nan" if best is None else int(sens["record"].values[best]))
        for m, rate in zip(sens["model"].values, c["nominal_impacts_per_period"].values):
            row[f"impacts_per_period_{m}"] = f"{float(rate):.3g}"
        if "floor_error_rms_whole" in sens:
            row["rms_rk_vs_model2_percent"] = _pct(float(c[f"floor_error_rms_{w}"]))
        if "upright_error_rms_whole" in sens:
            for r in sens["reading"].values:
                row[f"rms_{r}_upright_percent"] = _pct(float(c.sel(reading=r)[f"upright_error_rms_{w}"]))
            for m, rate in zip(sens["model"].values, c["upright_impacts_per_period"].values):
                row[f"upright_impacts_per_period_{m}"] = f"{float(rate):.3g}"
        rows.append(row)
    return pd.DataFrame(rows)


# =========================================================================== #
# Config layer (used by the workflow; no Snakemake here)
# =========================================================================== #
WINDOW_NAMES = ("start", "end", "whole")
FIGURE_KINDS = ("overlay", "history", "energy", "surface", "contour")


def window_periods(name: str, periods: int, length: int) -> tuple[float, float]:
    """A named plot window in forcing periods: "start" = [0, length], "end" =
    [periods - length, periods], "whole" = [0, periods]."""
    if name not in WINDOW_NAMES:
        raise ParameterError(f"window = {name!r} is not one of {WINDOW_NAMES}", "window")
    length = min(int(length), int(periods))
    if name == "start":
        return 0.0, float(length)
    if name == "end":
        return float(periods - length), float(periods)
    return 0.0, float(periods)


def check_config(cfg: Mapping, physics: Mapping, numerics: Mapping) -> None:
    """Cross-field checks of the workflow's ``eqdamp`` section (the schema has
    checked types and ranges); raises :class:`ParameterError` naming the key."""
    num = Numerics(**{k: numerics[k] for k in ("steps_per_period", "max_events_per_step")
                      if k in numerics})

    def where(key, err):
        return ParameterError(f"eqdamp.{key}: {err}", f"eqdamp.{key}")

    try:
        _check_run(cfg["z0"], cfg["dz0"], cfg["periods"], cfg["transient"], cfg["n_per_period"], num)
    except ParameterError as err:
        raise where(err.key, err) from None
    if cfg["window_periods"] > cfg["periods"] - cfg["transient"]:
        raise where("window_periods", ParameterError(
            f"window_periods = {cfg['window_periods']} must lie in the steady state: allowed "
            f"[1, periods - transient] = [1, {cfg['periods'] - cfg['transient']}]"))
    for name, run in cfg["runs"].items():
        try:
            run_params(physics, "model2", run["qi"], run["nu"], run["a"], run["e"])
            _number("z0", cfg["z0"], 0.0, physics.get("q_capsize", 1.0) - run["qi"], hi_open=True)
        except ParameterError as err:
            raise where(f"runs.{name}.{err.key}", err) from None
    s = cfg["surfaces"]
    if len(s["a"]) != len(s["qi"]):
        raise where("surfaces.a", ParameterError(
            f"{len(s['a'])} amplitudes for {len(s['qi'])} barrier angles: allowed one a per qi"))
    try:
        _check_run(cfg["z0"], cfg["dz0"], s["periods"], s["transient"], cfg["n_per_period"], num)
        for rng, (lo, hi) in s["e_ranges"].items():
            surface_grid(s["nu_min"], s["nu_max"], s["nu_step"], lo, hi, s["n_e"])
    except ParameterError as err:
        raise where(f"surfaces.{err.key}", err) from None
    sens = cfg["sensitivity"]
    for name, case in sens["quoted"].items():
        if case["run"] not in cfg["runs"]:
            raise where(f"sensitivity.quoted.{name}.run", ParameterError(
                f"run = {case['run']!r} is not one of eqdamp.runs ({', '.join(cfg['runs'])})"))
    for n in sens["n_per_period"]:
        try:
            sample_indices(num.steps_per_period, n, cfg["periods"])
        except ParameterError as err:
            raise where("sensitivity.n_per_period", err) from None
    for fig, entry in cfg["figures"].items():
        kind = entry["kind"]
        own = entry.get("window_periods")
        if own is not None and own > cfg["periods"] - cfg["transient"]:
            raise where(f"figures.{fig}.window_periods", ParameterError(
                f"window_periods = {own} is out of range: allowed "
                f"[1, periods - transient] = [1, {cfg['periods'] - cfg['transient']}]"))
        if kind in ("overlay", "history", "energy"):
            if entry.get("run") not in cfg["runs"]:
                raise where(f"figures.{fig}.run", ParameterError(
                    f"run = {entry.get('run')!r} is not one of eqdamp.runs ({', '.join(cfg['runs'])})"))
        elif entry.get("qi") not in s["qi"]:
            raise where(f"figures.{fig}.qi", ParameterError(
                f"qi = {entry.get('qi')!r} is not one of eqdamp.surfaces.qi {s['qi']}"))


def quoted_cases(cfg: Mapping) -> dict[str, dict]:
    """The sensitivity cases of the config: each quoted error with its run's parameters."""
    out = {}
    for name, case in cfg["sensitivity"]["quoted"].items():
        run = cfg["runs"][case["run"]]
        out[name] = {**{k: run[k] for k in ("qi", "nu", "a", "e")}, "window": case["window"],
                     "thesis_percent": case["thesis_percent"]}
    return out


#: Plot function of :mod:`roll.plots.eqdamp` drawing each figure kind.
PLOT_FUNCTIONS = {"overlay": "overlay_figure", "history": "history_figure",
                  "energy": "history_figure", "surface": "surface_figure",
                  "contour": "contour_figure"}
_WINDOW_LABELS = {"start": "transient", "end": "steady state", "whole": "whole record"}


def figure_call(entry: Mapping, datasets: Sequence, window_length: int,
                range_names: Sequence[str] = ()) -> tuple[str, tuple, dict]:
    """The plotting call of one ``eqdamp.figures`` entry: (function name, leading
    positional arguments, keyword arguments); the caller appends ``out``,
    ``thesis_figure`` and ``caption``.

    ``datasets``: the run's :func:`compare_run` dataset (kinds overlay, history,
    energy) or the :func:`error_surface` datasets in the order of ``range_names``
    (kinds surface, contour).
    """
    kind = entry["kind"]
    if kind not in PLOT_FUNCTIONS:
        raise ParameterError(f"kind = {kind!r} is not one of {tuple(PLOT_FUNCTIONS)}", "kind")
    name = PLOT_FUNCTIONS[kind]
    if kind in ("surface", "contour"):
        if len(datasets) != len(range_names):
            raise ValueError(f"{len(datasets)} surface datasets for ranges {list(range_names)}")
        kw = {k: entry[k] for k in ("error", "window", "readings") if k in entry}
        return name, (dict(zip(range_names, datasets)), float(entry["qi"])), kw
    (ds,) = datasets
    P = int(ds.attrs["periods"])
    if entry.get("window_periods") is not None:  # the figure's own window length
        window_length = int(entry["window_periods"])
    series = entry.get("series")
    if kind == "overlay":
        return name, (ds,), {
            "history_window": window_periods(entry["history_window"], P, window_length),
            "phase_window": window_periods(entry["phase_window"], P, window_length),
            "series": series}
    windows = list(entry["windows"])
    kw = {"windows": [window_periods(w, P, window_length) for w in windows],
          "window_names": [_WINDOW_LABELS[w] for w in windows]}
    if series is not None:
        kw["series"] = series
    return name, (ds, "q" if kind == "history" else "energy"), kw
