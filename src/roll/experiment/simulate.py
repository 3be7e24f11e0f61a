"""Runs of the chapter-5 model: :func:`simulate` (parameters and wave in, one
:class:`ExperimentRun` out, through :func:`roll.experiment.kernel.integrate`) and
:func:`run_dataset` (the run as a CF dataset in degrees and seconds).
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
from roll.params import ParameterError, check_range

__all__ = ["ExperimentRun", "simulate", "run_dataset"]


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
        """Grid times (s)."""
        return np.arange(self.phi.size) * self.h

    @property
    def capsized(self) -> bool:
        """Whether the run ended in a capsize."""
        return self.status == STATUS_CAPSIZED


def simulate(params: ExperimentParams, wave: WaveExcitation, periods: int,
             steps_per_period: int = 128, phi0_deg: float = 0.0, dphi0_deg: float = 0.0,
             max_events: int = 256, max_log: int = 200_000) -> ExperimentRun:
    """Integrate ``periods`` principal wave periods 2 pi / Omega_1 from (phi0, phi0').

    Raises :class:`ParameterError` (naming the key) for bad input, including an
    initial angle outside (barrier, capsize)."""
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
        },
    )
    return ds
