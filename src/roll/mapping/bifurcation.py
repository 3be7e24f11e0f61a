"""Bifurcation sweeps: stroboscopic roll angle against a control parameter, with the
regime of every trajectory (thesis Figs. 3.10, 3.16, 3.22, 3.25, 4.12, 4.14, 4.16,
4.23, 4.26, 4.29).

For every value of the control parameter (``a`` or ``nu``) the same seeded,
space-filling sample of initial conditions inside the grazing orbit
(:func:`roll.mapping.sampling.grazing_sample`) is classified by :func:`roll.analysis.classify.classify_batch`
(bulk integration by :func:`roll.integrate.batch.run_batch`, adaptive settling, a final run
with the Lyapunov exponent and the 0-1 test); the last ``n_samples`` stroboscopic
samples q(kT) of each trajectory are kept for the diagram, and the response
amplitude of the thesis's diagrams ("on the plane of response-excitation
amplitudes", Sec. 3.4.1.1): both extremes of q in each of ``n_samples`` forcing
periods, from a run that continues the settled trajectory from its last sample
(:func:`period_extremes`).  Every value is
computed independently, so a sweep split into pieces and concatenated along the
parameter is identical to the whole sweep, for any thread count.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from roll.analysis.classify import TRANSIENT_KINDS, ClassifySettings, classify_batch
from roll.analysis.regimes import REGIMES
from roll.integrate.kernel import STATUS_MEANINGS
from roll.io import flag_attrs, var_attrs
from roll.mapping.sampling import grazing_sample
from roll.params import Numerics, ParameterError, RollParams, check_periods
from roll.models import restitution

__all__ = ["SWEEP_PARAMETERS", "bifurcation_sweep", "period_extremes", "regime_counts", "onset"]

#: Control parameters a sweep may vary.
SWEEP_PARAMETERS = ("a", "nu")
_LONG_NAMES = {"a": "excitation amplitude a", "nu": "excitation frequency ratio nu = Omega / omega_n"}


def bifurcation_sweep(params: RollParams, parameter: str, values, n_ic: int = 32, seed: int = 0,
                      numerics: Numerics = Numerics(),
                      settings: ClassifySettings = ClassifySettings(), threads: int = 1,
                      n_samples: int = 64, progress=None) -> xr.Dataset:
    """Classify ``n_ic`` grazing-orbit initial conditions at every value of
    ``parameter`` ("a" or "nu"; the other parameters are those of ``params``).

    Returns a dataset with dimensions (parameter, ic, sample): stroboscopic
    ``q``/``dq`` samples after settling, and per trajectory ``regime`` (flag
    variable, :data:`roll.analysis.regimes.REGIMES`), ``period``, ``impacts_per_cycle``,
    ``impacts_per_period``, ``lyapunov``, ``zero_one`` and the settling record;
    per value ``regime_count`` and ``rollover_fraction``.  ``progress``, if given,
    is called with 1 after each value of the sweep.
    """
    if parameter not in SWEEP_PARAMETERS:
        raise ParameterError(f"parameter = {parameter!r} is not one of {SWEEP_PARAMETERS}",
                             "parameter")
    values = np.asarray(values, dtype=float).ravel()
    if values.size == 0:
        raise ParameterError(f"{parameter}: the sweep needs at least one value", parameter)
    n_samples = check_periods("n_samples", n_samples, 1, settings.lyap_periods + 1)
    z0, dz0 = grazing_sample(params, n_ic, seed)
    runs, q_max, q_min = [], [], []
    for v in values:
        p = params.replace(**{parameter: float(v)})  # validates the value's range
        run = classify_batch(p, z0 + p.qi, dz0, numerics, settings, threads, n_samples)
        runs.append(run)
        hi, lo = period_extremes(p, run.samples[:, -1, 0], run.samples[:, -1, 1], n_samples,
                                 numerics)
        q_max.append(hi)
        q_min.append(lo)
        if progress is not None:
            progress(1)

    def stack(name, dtype=None):
        arr = np.stack([getattr(r, name) for r in runs])
        return arr.astype(dtype) if dtype is not None else arr

    P = parameter
    per_traj = (P, "ic")
    regime = stack("regime", np.int8)
    n_reg = len(REGIMES)
    counts = np.stack([np.bincount(r.astype(np.int64), minlength=n_reg) for r in regime])
    data = {
        "q": ((P, "ic", "sample"), stack("samples")[..., 0], var_attrs(
            "1", "stroboscopic roll angle q(kT) after settling (NaN: capsized)")),
        "dq": ((P, "ic", "sample"), stack("samples")[..., 1], var_attrs(
            "1", "stroboscopic roll rate q'(kT) after settling (NaN: capsized)")),
        "q_max": ((P, "ic", "sample"), np.stack(q_max), var_attrs(
            "1", "largest roll angle q in each of n_samples forcing periods after settling "
            "(on the RK4 grid; NaN: capsized)")),
        "q_min": ((P, "ic", "sample"), np.stack(q_min), var_attrs(
            "1", "smallest roll angle q in each of n_samples forcing periods after settling "
            "(q_i at an impact; NaN: capsized)")),
        "regime": (per_traj, regime, var_attrs("1", "response regime",
                                            **flag_attrs(range(n_reg), REGIMES))),
        "period": (per_traj, stack("period", np.int16), var_attrs(
            "1", "period k in forcing periods of a periodic response (0: not periodic)")),
        "impacts_per_cycle": (per_traj, stack("impacts_per_cycle", np.int32), var_attrs(
            "1", "impacts per k forcing periods of a period-k response (-1: not periodic)")),
        "impacts_per_period": (per_traj, stack("impacts_per_period"), var_attrs(
            "1", "impacts per forcing period at the end of the final run")),
        "lyapunov": (per_traj, stack("lyapunov"), var_attrs(
            "1", "largest Lyapunov exponent per forcing period (Benettin, continuous state)")),
        "lyapunov_spread": (per_traj, stack("lyapunov_spread"), var_attrs(
            "1", "difference of the exponents of the two halves of the final run")),
        "zero_one": (per_traj, stack("zero_one"), var_attrs(
            "1", "0-1 test for chaos K (Gottwald-Melbourne; ~0 regular, ~1 chaotic)")),
        "residual": (per_traj, stack("residual"), var_attrs(
            "1", "recurrence residual d_k / attractor size at the end of the final run")),
        "contraction": (per_traj, stack("contraction"), var_attrs(
            "1", "measured log-rate of the recurrence residual per forcing period")),
        "settle_periods": (per_traj, stack("settle_periods", np.int32), var_attrs(
            "1", "forcing periods from the initial condition to the final run")),
        "periods_total": (per_traj, stack("periods_total", np.int32), var_attrs(
            "1", "forcing periods integrated in all")),
        "converged": (per_traj, stack("converged", np.int8), var_attrs(
            "1", "period found at the round-off tolerance (not only contracting)",
            **flag_attrs([0, 1], ["false", "true"]))),
        "transient_kind": (per_traj, stack("transient_kind", np.int8), var_attrs(
            "1", "what preceded the final regime", **flag_attrs(range(len(TRANSIENT_KINDS)),
                                                                 TRANSIENT_KINDS))),
        "transient_lyapunov": (per_traj, stack("transient_lyapunov"), var_attrs(
            "1", "exponent per forcing period of a non-converging transient (NaN: none)")),
        "status": (per_traj, stack("status", np.int8), var_attrs(
            "1", "integrator outcome of the last run",
            **flag_attrs(range(len(STATUS_MEANINGS)), STATUS_MEANINGS))),
        "capsize_time": (per_traj, stack("capsize_time"), var_attrs(
            "1", "nondimensional time of capsize (NaN: safe)")),
        "regime_count": ((P, "regime_id"), counts.astype(np.int32), var_attrs(
            "1", "number of initial conditions in each regime")),
        "rollover_fraction": (P, counts[:, 0] / float(n_ic), var_attrs(
            "1", "fraction of the initial conditions that capsize")),
    }
    coords = {
        P: (P, values, var_attrs("1", _LONG_NAMES[P])),
        "ic": ("ic", np.arange(n_ic, dtype=np.int32), var_attrs("1", "initial condition index")),
        "z0": ("ic", z0, var_attrs("1", "initial Zhuravlev coordinate z0 = q0 - q_i")),
        "dz0": ("ic", dz0, var_attrs("1", "initial roll rate z0' = q0'")),
        "sample": ("sample", np.arange(n_samples, dtype=np.int32), var_attrs(
            "1", "stroboscopic sample index (last n_samples periods of the final run)")),
        "regime_id": ("regime_id", np.arange(n_reg, dtype=np.int8), var_attrs(
            "1", "regime code", **flag_attrs(range(n_reg), REGIMES))),
    }
    attrs = {k: v for k, v in params.as_dict().items() if k != parameter}
    attrs.update(
        sweep_parameter=P, n_ic=int(n_ic), seed=int(seed), n_samples=int(n_samples),
        steps_per_period=numerics.steps_per_period,
        max_events_per_step=numerics.max_events_per_step,
        classifier=settings.as_dict(), restitution_applied=restitution(params),
        title=f"bifurcation sweep over {P}, model {params.model}",
    )
    return xr.Dataset(data, coords=coords, attrs=attrs)


def period_extremes(params: RollParams, q0, dq0, periods: int,
                    numerics: Numerics = Numerics()) -> tuple[np.ndarray, np.ndarray]:
    """Largest and smallest q in each of ``periods`` forcing periods of the runs that
    start at tau = 0 (forcing phase zero) from each (q0[i], dq0[i]): arrays
    (n, periods), NaN where q0 is NaN (capsized) or the run capsizes.

    The extremes are taken on the RK4 grid of N points per period, which puts a
    smooth turning point within (pi / N)^2 / 2 of its value relative to the
    amplitude (3e-4 at N = 128); a period with an impact has q_min = q_i (the
    barrier), where the impact puts it exactly."""
    from roll.integrate.trajectory import simulate  # noqa: PLC0415

    q0 = np.asarray(q0, dtype=float)
    dq0 = np.asarray(dq0, dtype=float)
    hi = np.full((q0.size, periods), np.nan)
    lo = np.full((q0.size, periods), np.nan)
    N = numerics.steps_per_period
    for i in range(q0.size):
        if not (np.isfinite(q0[i]) and np.isfinite(dq0[i])):
            continue
        traj = simulate(params, float(q0[i]), float(dq0[i]), periods, numerics)
        if traj.status != 0:
            continue
        q = traj.dense[:, 0]
        per = np.lib.stride_tricks.sliding_window_view(q, N + 1)[::N][:periods]
        hi[i] = per.max(axis=1)
        lo[i] = per.min(axis=1)
        if traj.impact_time.size:
            k = np.floor(traj.impact_time / params.period).astype(np.int64)
            lo[i, np.unique(k[(k >= 0) & (k < periods)])] = params.qi
    return hi, lo


def regime_counts(ds: xr.Dataset, value: float, tol: float = 1e-9) -> dict[str, int]:
    """{regime name: count} at the sweep value nearest to ``value`` (within ``tol``)."""
    P = ds.attrs["sweep_parameter"]
    vals = ds[P].values
    i = int(np.argmin(np.abs(vals - value)))
    if abs(vals[i] - value) > tol:
        raise ParameterError(f"{P} = {value} is not a value of the sweep", P)
    counts = ds["regime_count"].values[i]
    return {REGIMES[k]: int(c) for k, c in enumerate(counts) if c}


def onset(ds: xr.Dataset, regime: str = "rollover") -> float:
    """Smallest sweep value at which some initial condition shows ``regime``
    (NaN if none): e.g. the thesis's "rollover motion exists for a >= ...".
    """
    if regime not in REGIMES:
        raise ParameterError(f"regime = {regime!r} is not one of {', '.join(REGIMES)}", "regime")
    P = ds.attrs["sweep_parameter"]
    k = REGIMES.index(regime)
    hit = ds["regime_count"].values[:, k] > 0
    return float(ds[P].values[np.argmax(hit)]) if hit.any() else float("nan")
