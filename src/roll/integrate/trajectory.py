"""One trajectory of any model, from physical initial conditions to a dataset.

:func:`simulate` runs the scalar kernel (:mod:`roll.integrate.kernel`) with dense
output; :func:`trajectory_dataset` writes the result with CF attributes, the
native state under the model's own names (:func:`roll.models.native_names`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from roll.integrate.kernel import (
    STATUS_CAPSIZED,
    STATUS_MEANINGS,
    initial_state,
    integrate_kernel,
)
from roll.integrate.rk4 import sine_table
from roll.io import flag_attrs, var_attrs
from roll.models import kernel_params, mode_meanings, native_names, restitution, to_physical
from roll.params import Numerics, ParameterError, RollParams, check_periods


@dataclass
class Trajectory:
    """One integrated trajectory: outcome, Poincare samples, impacts, dense output."""

    params: RollParams
    numerics: Numerics
    q0: float
    dq0: float
    periods: int
    status: int
    tau_end: float
    n_impacts: int
    n_sticks: int
    stuck_time: float
    n_events: int
    final_native: tuple
    strobe: np.ndarray  # (periods + 1, 2) physical (q, q') at tau = k T
    impact_time: np.ndarray
    impact_pre: np.ndarray
    impact_post: np.ndarray
    dense: np.ndarray | None = field(default=None, repr=False)  # (periods N + 1, 5)
    steps_per_period_effective: int = 0  # RK4 steps per period taken (m N, the step guard)

    @property
    def impacts_truncated(self) -> bool:
        """Whether the impact record was cut at its capacity (``n_impacts`` counts all)."""
        return self.n_impacts > self.impact_time.size

    @property
    def capsized(self) -> bool:
        """Whether the trajectory capsized."""
        return self.status == STATUS_CAPSIZED

    @property
    def h(self) -> float:
        """The output grid step (2 pi / nu) / N: spacing of the dense output."""
        return self.params.period / self.numerics.steps_per_period

    @property
    def h_step(self) -> float:
        """The integrator's step (2 pi / nu) / (m N) (the step guard's refinement m)."""
        return self.params.period / (self.steps_per_period_effective
                                     or self.numerics.steps_per_period)

    @property
    def tau(self) -> np.ndarray:
        """Times of the dense output rows."""
        return np.arange(self.dense.shape[0]) * self.h


def check_initial_condition(params: RollParams, q0: float, dq0: float) -> None:
    """Raise :class:`ParameterError` unless q0 in [qi, q_capsize) and |dq0| <= 10."""
    for name, v in (("q0", q0), ("dq0", dq0)):
        if not np.isfinite(v):
            raise ParameterError(f"{name} must be finite, got {v!r}")
    if not (params.qi <= q0 < params.q_capsize):
        raise ParameterError(
            f"q0 = {q0} is out of range: allowed [qi, q_capsize) = [{params.qi}, {params.q_capsize})"
        )
    if abs(dq0) > 10.0:
        raise ParameterError(f"dq0 = {dq0} is out of range: allowed [-10, 10]")


def simulate(
    params: RollParams,
    q0: float,
    dq0: float,
    periods: int,
    numerics: Numerics = Numerics(),
    dense: bool = True,
    max_impacts: int = 200_000,
    native0: tuple | None = None,
) -> Trajectory:
    """Integrate one trajectory for ``periods`` forcing periods from tau = 0.

    ``native0 = (mode, x0, x1)``, when given, starts from that native state instead
    of (q0, q0') (which must then be its physical image); since the forcing is
    T-periodic, a run restarted from the native state at the end of a previous
    run continues it exactly (used for Lyapunov exponents and adaptive settling).

    The kernel takes m N steps per period (the step guard,
    :meth:`roll.params.Numerics.refinement`); the dense output keeps every m-th
    point, i.e. the grid of N per period asked for.  At most ``max_impacts``
    impacts are recorded (:attr:`Trajectory.impacts_truncated` says when more
    occurred; ``n_impacts`` counts them all).
    """
    periods = check_periods("periods", periods, 1)
    p = kernel_params(params)
    if native0 is not None:
        mode, x0, x1 = int(native0[0]), float(native0[1]), float(native0[2])
        q0, dq0 = to_physical(params.model_id, mode, x0, x1, p)
    check_initial_condition(params, q0, dq0)
    check_periods("max_impacts", max_impacts, 0, 100_000_000)
    N = numerics.steps_per_period
    N_eff = numerics.effective_steps(params)
    n_steps = periods * N_eff
    if native0 is None:
        mode, x0, x1 = initial_state(params.model_id, float(q0), float(dq0), p)
    strobe = np.full((periods + 1, 2), np.nan)
    imp_t = np.empty(max_impacts)
    imp_pre = np.empty(max_impacts)
    imp_post = np.empty(max_impacts)
    dense_arr = np.empty((periods * N + 1, 5)) if dense else np.empty((0, 5))
    out = integrate_kernel(
        params.model_id, p, mode, x0, x1, n_steps, N_eff, sine_table(N_eff),
        strobe, imp_t, imp_pre, imp_post, dense_arr, numerics.max_events_per_step,
    )
    status, tau_end, mode, x0, x1, n_imp, n_stick, stuck_time, n_events = out
    k = min(n_imp, max_impacts)
    return Trajectory(
        params=params, numerics=numerics, q0=float(q0), dq0=float(dq0), periods=periods,
        status=int(status), tau_end=float(tau_end), n_impacts=int(n_imp),
        n_sticks=int(n_stick), stuck_time=float(stuck_time), n_events=int(n_events),
        final_native=(int(mode), float(x0), float(x1)), strobe=strobe,
        impact_time=imp_t[:k].copy(), impact_pre=imp_pre[:k].copy(),
        impact_post=imp_post[:k].copy(), dense=dense_arr if dense else None,
        steps_per_period_effective=N_eff,
    )


def trajectory_dataset(traj: Trajectory, transient: int = 0) -> xr.Dataset:
    """CF-style dataset of a trajectory; dense series and Poincare samples keep
    only the periods after ``transient``.

    Attributes record the step guard (``steps_per_period_effective`` = m N, the
    steps per period the kernel took; ``time_step`` is the output grid T / N) and
    whether the impact record was cut (``impacts_truncated`` 0/1, with
    ``n_impacts_total`` impacts of which the ``impact`` dimension holds the first)."""
    transient = check_periods("transient", transient, 0, traj.periods - 1)
    P, num = traj.params, traj.numerics
    N = num.steps_per_period
    i0 = transient * N
    data_vars = {
        "q_strobe": ("period", traj.strobe[transient:, 0],
                     var_attrs("1", "roll angle q at tau = k T (Poincare section)")),
        "dq_strobe": ("period", traj.strobe[transient:, 1],
                      var_attrs("1", "roll rate q' at tau = k T (Poincare section)")),
        "impact_time": ("impact", traj.impact_time, var_attrs("1", "nondimensional time of impact")),
        "impact_velocity_pre": ("impact", traj.impact_pre,
                                var_attrs("1", "roll rate just before impact")),
        "impact_velocity_post": ("impact", traj.impact_post,
                                 var_attrs("1", "roll rate just after impact")),
        "status": ((), np.int8(traj.status), var_attrs(
            "1", "trajectory outcome", flag_values=np.arange(3, dtype=np.int8),
            flag_meanings=" ".join(STATUS_MEANINGS))),
        "capsized": ((), np.int8(traj.capsized), var_attrs(
            "1", "capsize flag", flag_values=np.array([0, 1], dtype=np.int8),
            flag_meanings="safe capsized")),
        "capsize_time": ((), traj.tau_end if traj.capsized else np.nan,
                         var_attrs("1", "nondimensional time of capsize")),
        "n_impacts": ((), np.int64(traj.n_impacts), var_attrs("1", "number of impacts")),
        "n_sticks": ((), np.int64(traj.n_sticks), var_attrs("1", "number of sticking episodes")),
        "stuck_time": ((), traj.stuck_time, var_attrs("1", "total time stuck on the barrier")),
    }
    coords = {
        "period": ("period", np.arange(transient, traj.periods + 1),
                   var_attrs("1", "forcing period index k (tau = k T)")),
    }
    if traj.dense is not None:
        d = traj.dense[i0:]
        (n0, l0), (n1, l1) = native_names(P.model)
        coords["tau"] = ("tau", np.arange(i0, traj.dense.shape[0]) * traj.h,
                         var_attrs("1", "nondimensional time tau = omega_n t"))
        modes = mode_meanings(P.model)
        data_vars.update({
            "q": ("tau", d[:, 0], var_attrs("1", "roll angle q = phi / phi_c")),
            "dq": ("tau", d[:, 1], var_attrs("1", "roll rate q' = dq/dtau")),
            n0: ("tau", d[:, 2], var_attrs("1", l0)),
            n1: ("tau", d[:, 3], var_attrs("1", l1)),
            "mode": ("tau", np.nan_to_num(d[:, 4], nan=-1).astype(np.int8), var_attrs(
                "1", "mode of the piecewise-smooth field (sign bits; -1 after capsize)",
                **flag_attrs(range(-1, len(modes)), ("capsized", *modes)))),
        })
    attrs = {k: v for k, v in P.as_dict().items()}
    attrs.update(
        q0=traj.q0, dq0=traj.dq0, z0=traj.q0 - P.qi, periods=traj.periods,
        transient=transient, steps_per_period=N,
        steps_per_period_effective=traj.steps_per_period_effective,
        max_events_per_step=num.max_events_per_step, time_step=traj.h,
        impacts_truncated=int(traj.impacts_truncated), n_impacts_total=traj.n_impacts,
        zeta_effective=P.zeta_effective, restitution_applied=restitution(P),
        title=f"roll trajectory, model {P.model}",
    )
    return xr.Dataset(data_vars, coords=coords, attrs=attrs)
