"""Runs of the chapter-5 model: :func:`simulate` (parameters and wave in, one
:class:`ExperimentRun` out, through :func:`roll.experiment.kernel.integrate`) and
:func:`run_dataset` (the run as a CF dataset in degrees and seconds).

The step guard (as :meth:`roll.params.Numerics.refinement` for eq. 3.3): the RK4 step
is bounded by the natural time scale 2 pi / rho of eq. 5.12 (:func:`spectral_radius`)
as well as by the wave period, h <= 2 pi / (GUARD_STEPS_PER_NATURAL_PERIOD rho).  Where
T / N exceeds it, the grid is refined by the least integer factor m that meets it
and every m-th point is kept, so the output grid is unchanged; m = 1 (every
configured run: omega_n = 4.2 rad/s at motor speeds 2.2-2.8) leaves the run bit for
bit as it was.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from roll.experiment.kernel import (
    IMP_E, IMP_POST, IMP_PRE, IMP_T, P_RAMP, STK_BARRIER, STK_PHI, STK_T0, STK_T1, integrate,
)
from roll.experiment.model import ExperimentParams, WaveExcitation
from roll.integrate.kernel import STATUS_CAPSIZED, STATUS_MEANINGS
from roll.params import GUARD_STEPS_PER_NATURAL_PERIOD, ParameterError, check_range

__all__ = ["ExperimentRun", "simulate", "run_dataset", "spectral_radius", "refinement"]

#: The most RK4 steps one run may take (the dense record holds each of them).
MAX_STEPS = 50_000_000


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
    steps_per_period_effective: int = 0  # RK4 steps per wave period taken (m N, the guard)

    @property
    def t(self) -> np.ndarray:
        """Grid times (s)."""
        return np.arange(self.phi.size) * self.h

    @property
    def capsized(self) -> bool:
        """Whether the run ended in a capsize."""
        return self.status == STATUS_CAPSIZED


def spectral_radius(params: ExperimentParams) -> float:
    """The largest |lambda| (rad/s) of eq. 5.12 linearised at rest: the roots of
    lambda^2 + 2 zeta omega_n lambda + k = 0, k the largest restoring stiffness
    dGamma/dphi = omega_n^2 + 3 C3 phi^2 + 5 C5 phi^4 over the reachable angles
    (barrier or -phi_capsize to phi_capsize; at least omega_n^2).  Under-damped it
    is sqrt k, over-damped the damping root.  Dry friction and the quadratic damping
    are zero at rest and not counted (as :func:`roll.params.spectral_radius`)."""
    cap = math.radians(params.phi_capsize_deg)
    lo = params.phi_i if params.phi_i is not None else -cap
    s_max = max(lo * lo, cap * cap)
    cands = [0.0, s_max]
    if params.c5 != 0.0:
        s_v = -3.0 * params.c3 / (10.0 * params.c5)
        if 0.0 < s_v < s_max:
            cands.append(s_v)
    w2 = params.omega_n ** 2
    k = max(w2, max(w2 + 3.0 * params.c3 * s + 5.0 * params.c5 * s * s for s in cands))
    damping = 2.0 * params.zeta * params.omega_n
    disc = damping * damping - 4.0 * k
    return math.sqrt(k) if disc <= 0.0 else 0.5 * (damping + math.sqrt(disc))


def refinement(params: ExperimentParams, wave: WaveExcitation, steps_per_period: int) -> int:
    """The guard's factor m >= 1: the least integer with h = T / (m N) <=
    2 pi / (GUARD_STEPS_PER_NATURAL_PERIOD rho), T the principal wave period; 1
    where T / N already meets the bound."""
    n_min = GUARD_STEPS_PER_NATURAL_PERIOD * spectral_radius(params) * wave.period / (2 * math.pi)
    return max(1, math.ceil(n_min / steps_per_period * (1.0 - 1e-12)))


def simulate(params: ExperimentParams, wave: WaveExcitation, periods: int,
             steps_per_period: int = 128, phi0_deg: float = 0.0, dphi0_deg: float = 0.0,
             max_events: int = 256, max_log: int = 200_000) -> ExperimentRun:
    """Integrate ``periods`` principal wave periods 2 pi / Omega_1 from (phi0, phi0').

    The output grid is h = T / ``steps_per_period``; the RK4 step is h / m with the
    step guard's m (:func:`refinement`), recorded as ``steps_per_period_effective``.
    Raises :class:`ParameterError` (naming the key) for bad input, including an
    initial angle outside (barrier, capsize), or a run the guard would make longer
    than ``MAX_STEPS`` steps."""
    periods = check_range("periods", periods, 1, 10_000_000, integer=True)
    steps_per_period = check_range("steps_per_period", steps_per_period, 8, 65536, integer=True)
    max_events = check_range("max_events", max_events, 4, 100_000, integer=True)
    check_range("dphi0_deg", dphi0_deg, -2000.0, 2000.0)
    lo = -params.phi_capsize_deg if params.barrier_deg is None else params.barrier_deg
    check_range("phi0_deg", phi0_deg, lo, params.phi_capsize_deg, hi_open=True)
    n_steps = periods * steps_per_period
    if n_steps > 50_000_000:
        raise ParameterError(f"periods x steps_per_period = {n_steps} is out of range: "
                             "allowed [8, 50000000]", key="periods")
    m = refinement(params, wave, steps_per_period)
    if n_steps * m > MAX_STEPS:
        raise ParameterError(
            f"steps_per_period = {steps_per_period} is out of range for the step guard: the "
            f"wave period {wave.period:.4g} s needs {m * steps_per_period} RK4 steps (natural "
            f"time scale {2 * math.pi / spectral_radius(params):.4g} s / "
            f"{GUARD_STEPS_PER_NATURAL_PERIOD}), {n_steps * m} in all (at most {MAX_STEPS}); "
            f"allowed periods x steps_per_period <= {MAX_STEPS // m}", key="steps_per_period")
    h = wave.period / steps_per_period
    p = params.kernel_params()
    p[P_RAMP] = wave.ramp_periods * wave.period
    comps = wave.table(params.omega_n)
    dense = np.empty((n_steps * m + 1, 3))
    imp = np.full((max_log, 4), np.nan)
    stk = np.full((max_log, 4), np.nan)
    status, t_end, n_imp, n_stk, n_ev, st = integrate(
        p, comps, math.radians(phi0_deg), math.radians(dphi0_deg), n_steps * m,
        h if m == 1 else wave.period / (m * steps_per_period), dense, imp, stk, max_events)
    if m > 1:
        dense = dense[::m]
    return ExperimentRun(
        params=params, wave=wave, h=h, status=int(status), t_end=float(t_end),
        n_events=int(n_ev), stuck_time=float(st), phi=dense[:, 0].copy(),
        dphi=dense[:, 1].copy(), stuck=dense[:, 2].copy(),
        impacts=imp[:min(n_imp, max_log)].copy(), sticks=stk[:min(n_stk, max_log)].copy(),
        n_impacts=int(n_imp), n_sticks=int(n_stk), steps_per_period_effective=m * steps_per_period,
        inputs={"params": params.__dict__, "wave": wave.__dict__, "periods": periods,
                "steps_per_period": steps_per_period, "phi0_deg": phi0_deg,
                "dphi0_deg": dphi0_deg, "max_events": max_events})


def run_dataset(run: ExperimentRun, t_min: float = 0.0) -> xr.Dataset:
    """The run as a dataset (degrees, seconds) with CF attributes, from t >= t_min."""
    keep = run.t >= t_min - 1e-12
    t = run.t[keep]
    ds = xr.Dataset(
        {
            "phi": ("t", np.degrees(run.phi[keep]),
                    {"units": "degree", "long_name": "roll angle"}),
            "dphi": ("t", np.degrees(run.dphi[keep]),
                     {"units": "degree s-1", "long_name": "roll rate"}),
            "stuck": ("t", run.stuck[keep].astype(np.int8),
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
        coords={"t": ("t", t, {"units": "s", "long_name": "time t since the start of the run"})},
        attrs={
            "title": f"chapter-5 model run ({run.params.formulation}, {run.params.law} law)",
            "model": "experiment", "formulation": run.params.formulation,
            "law": run.params.law, "motor_speed": run.wave.motor_speed,
            "wave_frequency": run.wave.omega, "eta": run.wave.eta,
            "barrier_deg": "none" if run.params.barrier_deg is None else run.params.barrier_deg,
            "status": STATUS_MEANINGS[run.status], "t_end": run.t_end,
            "n_impacts": run.n_impacts, "n_sticks": run.n_sticks, "n_events": run.n_events,
            "stuck_time": run.stuck_time, "dt": run.h,
            "steps_per_period_effective": run.steps_per_period_effective,
        },
    )
    return ds
