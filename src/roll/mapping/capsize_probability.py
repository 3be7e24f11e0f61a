"""Monte Carlo capsize probability in a random sea and under ice impulses (issue 20).

n trajectories, each under its own realisation of the excitation (an irregular sea of
spectrum S_F, Poisson ice impulses, or both: :class:`roll.integrate.forced.ForcedExcitation`,
trajectory i's forcing from ``SeedSequence(seed)`` child i), are integrated for an
exposure of ``periods`` peak periods T_p = 2 pi / nu_p by the irregular-forcing lane
kernel (:func:`roll.integrate.forced.forced_batch`).  From the capsize times:

* the probability of capsize within the exposure, P = k / n, with its Wilson 95 %
  interval (:func:`roll.analysis.intervals.wilson_interval`), which does not collapse at
  k = 0; the smallest probability the run resolves is stated as the upper end of that
  interval at k = 0 (z^2 / (n + z^2), about 3.84 / n at 95 %: a sweep point with no capsize says
  "P < that", not "P = 0");
* the survival curve: the fraction not capsized by the end of each period k T_p,
  k = 1 .. periods, each with its Wilson interval;
* the capsize rate: capsizes per unit of exposure time (the maximum-likelihood rate of
  an exponential first-passage law, k / sum of the times at risk), with its exact
  Poisson (chi-square) 95 % interval; it is per forcing period, as lambda of the ice
  loads.

Initial states: ``start="rest"`` puts every trajectory at the upright equilibrium
(q, q') = (0, 0); ``start="basin"`` draws each one uniformly from the calm-water safe
set inside the grazing orbit H <= H_g, from the trajectory's own "start" stream, so
that results never depend on chunks, lanes or threads.  Trajectories are run in
chunks of ``chunk`` (the forcing tables take chunk x (2 n_steps + 1) x 8 bytes).

Two steps, so that a sweep can be split over jobs (:mod:`roll.mapping.capsize_sweep`):
:func:`run_trajectories` integrates trajectories [i0, i1) (each depends on its index
only), :func:`summarise` turns the capsize flags and times of all n into the estimates;
:func:`capsize_probability` is the two in one call.
"""
from __future__ import annotations

import math

import numpy as np
import xarray as xr

from roll.analysis.intervals import wilson_interval
from roll.excitation.ice import IceLoads
from roll.excitation.seeding import check_seed, trajectory_rng
from roll.excitation.spectrum import ForcingSpectrum
from roll.integrate.forced import ForcedExcitation, forced_batch, forced_grid
from roll.integrate.kernel import STATUS_CAPSIZED, STATUS_MEANINGS, STATUS_OK
from roll.io import flag_attrs, var_attrs
from roll.params import Numerics, ParameterError, RollParams, check_periods, check_range
from roll.physics import grazing_energy, potential

__all__ = ["STARTS", "initial_states", "capsize_probability", "capsize_rate_interval",
           "smallest_resolved", "table_bytes", "run_trajectories", "summarise",
           "summary_attrs", "TRAJECTORY_KEYS"]

#: Where the trajectories start.
STARTS = ("rest", "basin")
#: Most memory the forcing tables of one chunk may take.
MAX_TABLE_BYTES = 2 * 1024**3


def initial_states(params: RollParams, seed: int, trajectories, start: str = "rest"):
    """(q0, dq0) of ``trajectories`` (indices): the upright rest state, or points
    drawn uniformly inside the grazing orbit H <= H_g (rejection from the enclosing
    box, trajectory i's "start" stream)."""
    idx = np.asarray(trajectories, dtype=np.int64).ravel()
    if start not in STARTS:
        raise ParameterError(f"start = {start!r} is not one of {', '.join(STARTS)}", "start")
    if start == "rest":
        return np.zeros(idx.size), np.zeros(idx.size)
    hg = grazing_energy(params.qi, params.c3, params.c5)
    vmax = math.sqrt(2.0 * hg)
    q0, dq0 = np.empty(idx.size), np.empty(idx.size)
    for m, i in enumerate(idx):
        rng = trajectory_rng(seed, int(i), "start")
        while True:
            z, v = rng.random() * (-2.0 * params.qi), (2.0 * rng.random() - 1.0) * vmax
            q = z + params.qi
            if 0.5 * v * v + float(potential(q, params.c3, params.c5)) <= hg:
                q0[m], dq0[m] = q, v
                break
    return q0, dq0


def smallest_resolved(n: int, level: float = 0.95) -> float:
    """The upper end of the Wilson interval of 0 capsizes in ``n`` runs: the smallest
    capsize probability a run of n trajectories can tell from zero."""
    return float(wilson_interval(0, int(n), level)[1])


def capsize_rate_interval(k: int, exposure: float, level: float = 0.95) -> tuple[float, float]:
    """Exact Poisson interval of a rate from ``k`` events in ``exposure`` time at risk
    (Garwood: chi-square quantiles 2k and 2k + 2 degrees of freedom)."""
    from scipy.stats import chi2  # noqa: PLC0415 - scipy.stats is slow to import

    if exposure <= 0.0:
        return float("nan"), float("nan")
    alpha = 1.0 - level
    lo = 0.0 if k == 0 else 0.5 * chi2.ppf(alpha / 2.0, 2 * k) / exposure
    hi = 0.5 * chi2.ppf(1.0 - alpha / 2.0, 2 * k + 2) / exposure
    return float(lo), float(hi)


def table_bytes(chunk: int, params: RollParams, periods: int, numerics: Numerics) -> int:
    """Bytes of the forcing table of one chunk, float64, at least 2 n_steps + 1 values per
    trajectory (the record rounds that up to an FFT length, a few per cent more)."""
    _, n_steps = forced_grid(params, periods, numerics)
    return int(chunk) * (2 * n_steps + 1) * 8


def _check(params, spectrum, ice, n, periods, chunk, numerics):
    if not isinstance(params, RollParams):
        raise ParameterError("params must be a RollParams", "params")
    if spectrum is None and ice is None:
        raise ParameterError("sea and ice are both missing: give a spectrum, ice loads or "
                             "both", "sea")
    if spectrum is not None and not isinstance(spectrum, ForcingSpectrum):
        raise ParameterError("spectrum must be a ForcingSpectrum", "sea")
    if ice is not None and not isinstance(ice, IceLoads):
        raise ParameterError("ice must be IceLoads", "ice")
    if ice is not None and ice.per == "period" and abs(ice.nu - params.nu) > 1e-12 * params.nu:
        raise ParameterError(f"ice.nu = {ice.nu}: a rate per forcing period needs the period of "
                             f"the run (allowed: nu = {params.nu})", "ice.nu")
    check_periods("n", n, 1, 10_000_000)
    check_periods("periods", periods, 1, 100_000)
    check_periods("chunk", chunk, 1, 1_000_000)
    need = table_bytes(min(chunk, n), params, periods, numerics)
    if need > MAX_TABLE_BYTES:
        raise ParameterError(f"chunk = {chunk}: one chunk's forcing tables would take "
                             f"{need / 1024**3:.1f} GiB (allowed <= "
                             f"{MAX_TABLE_BYTES / 1024**3:.0f} GiB): lower chunk", "chunk")


#: The per-trajectory arrays of :func:`run_trajectories`.
TRAJECTORY_KEYS = ("status", "tau_end", "impacts", "periods_completed", "q0", "dq0")


def _prepared(params, spectrum, ice, seed, n, periods, chunk, numerics, level):
    seed = check_seed(seed)
    check_range("level", level, 0.5, 0.9999)
    if spectrum is not None:
        params = params.replace(nu=float(spectrum.nu_p))
    _check(params, spectrum, ice, n, periods, chunk, numerics)
    return params, seed


def run_trajectories(params: RollParams, spectrum: ForcingSpectrum | None, seed: int,
                     rows, periods: int, numerics: Numerics = Numerics(),
                     ice: IceLoads | None = None, start: str = "rest",
                     n_components: int = 256, chunk: int = 256, threads: int = 1,
                     progress=None) -> dict:
    """Integrate trajectories ``rows`` = (i0, i1) (indices i0 .. i1 - 1, each from its
    own seed child) for ``periods`` peak periods: a dict of the arrays
    :data:`TRAJECTORY_KEYS` (status, tau_end, impacts, periods_completed, q0, dq0).
    ``params.nu`` is replaced by the spectrum's nu_p.  A trajectory stopped by an event
    overflow raises :class:`ParameterError` (its capsize count would be wrong)."""
    i0, i1 = (int(r) for r in rows)
    if not 0 <= i0 < i1:
        raise ParameterError(f"rows = ({i0}, {i1}): allowed 0 <= i0 < i1", "rows")
    params, seed = _prepared(params, spectrum, ice, seed, i1 - i0, periods, chunk, numerics, 0.95)
    sea = spectrum if spectrum is not None else ForcingSpectrum(
        "pierson_moskowitz", nu_p=params.nu, sigma_f=0.0, gamma=1.0)
    m = i1 - i0
    out = {"status": np.zeros(m, np.int8), "tau_end": np.zeros(m),
           "impacts": np.zeros(m, np.int64), "periods_completed": np.zeros(m, np.int32),
           "q0": np.zeros(m), "dq0": np.zeros(m)}
    for s in range(i0, i1, chunk):
        rows_ = np.arange(s, min(s + chunk, i1))
        q0, dq0 = initial_states(params, seed, rows_, start)
        forcing = ForcedExcitation.from_sea(sea, seed, rows_, params, periods, numerics,
                                            n_components, ice, workers=threads)
        res = forced_batch(params, q0, dq0, forcing, periods, numerics, threads)
        at = rows_ - i0
        out["status"][at], out["tau_end"][at], out["impacts"][at] = (
            res.status, res.tau_end, res.n_impacts)
        out["periods_completed"][at], out["q0"][at], out["dq0"][at] = res.periods_completed, q0, dq0
        if progress is not None:
            progress(len(rows_))
    status = out["status"]
    overflow = int(np.sum(status != STATUS_OK) - np.sum(status == STATUS_CAPSIZED))
    if overflow:
        raise ParameterError(f"{overflow} of {m} trajectories stopped on an event overflow "
                             "(numerics.max_events_per_step): the capsize count would be "
                             "wrong; raise max_events_per_step or steps_per_period",
                             "max_events_per_step")
    return out


def summarise(capsized, tau_end, periods: int, nu: float, level: float = 0.95) -> dict:
    """The estimates from the capsize flags and end times of n trajectories run for
    ``periods`` periods 2 pi / nu: ``p``, ``p_lower``, ``p_upper`` (Wilson),
    ``survival``, ``survival_lower``, ``survival_upper`` (per period k = 1 .. periods),
    ``rate``, ``rate_lower``, ``rate_upper`` (per period at risk, Garwood),
    ``exposure`` (periods at risk), ``k`` and ``n``."""
    capsized = np.asarray(capsized, dtype=bool)
    tau_end = np.asarray(tau_end, dtype=float)
    n = capsized.size
    T = 2.0 * math.pi / nu
    k = int(capsized.sum())
    p_lo, p_hi = wilson_interval(k, n, level)
    t_period = np.where(capsized, np.floor(tau_end / T).astype(np.int64) + 1, periods + 1)
    lost = np.bincount(np.minimum(t_period, periods + 1), minlength=periods + 2)[1:periods + 1]
    alive = n - np.cumsum(lost)
    s_lo, s_hi = wilson_interval(alive, np.full(periods, n), level)
    exposure = float(np.sum(np.where(capsized, tau_end, periods * T))) / T  # in periods
    r_lo, r_hi = capsize_rate_interval(k, exposure, level)
    return {"k": k, "n": n, "p": k / n, "p_lower": float(p_lo), "p_upper": float(p_hi),
            "survival": alive / n, "survival_lower": s_lo, "survival_upper": s_hi,
            "rate": k / exposure if exposure > 0 else np.nan, "rate_lower": r_lo,
            "rate_upper": r_hi, "exposure": exposure}


def summary_attrs(level: float) -> dict:
    """CF attributes (units, long_name) of each estimate of :func:`summarise`, keyed by
    the dataset variable it becomes."""
    pct = f"{level:.0%}"
    return {
        "survival": var_attrs("1", "fraction of trajectories not capsized by the end of period k"),
        "survival_lower": var_attrs("1", f"{pct} Wilson interval of the survival, lower end"),
        "survival_upper": var_attrs("1", f"{pct} Wilson interval of the survival, upper end"),
        "capsize_probability": var_attrs("1", "probability of capsize within the exposure"),
        "capsize_probability_lower": var_attrs("1", f"{pct} Wilson interval, lower end"),
        "capsize_probability_upper": var_attrs("1", f"{pct} Wilson interval, upper end"),
        "capsize_rate": var_attrs("1", "capsizes per peak period at risk (exponential MLE)"),
        "capsize_rate_lower": var_attrs("1", f"{pct} exact Poisson interval, lower end"),
        "capsize_rate_upper": var_attrs("1", f"{pct} exact Poisson interval, upper end"),
    }


def capsize_probability(params: RollParams, spectrum: ForcingSpectrum | None, seed: int,
                        n: int, periods: int, numerics: Numerics = Numerics(),
                        ice: IceLoads | None = None, start: str = "rest",
                        n_components: int = 256, chunk: int = 256, threads: int = 1,
                        level: float = 0.95, progress=None) -> xr.Dataset:
    """Capsize probability, survival curve and capsize rate of ``params`` (any model)
    under ``spectrum`` (None: calm sea, ice only) and/or ``ice`` over ``periods`` peak
    periods, from ``n`` trajectories (module docstring).  ``params.nu`` is replaced by
    the spectrum's nu_p (the grid and the period T_p; with ice only it is kept);
    ``params.a`` is not used.  ``progress`` (optional) is called with the number of
    trajectories done after each chunk."""
    params, seed = _prepared(params, spectrum, ice, seed, n, periods, chunk, numerics, level)
    tr = run_trajectories(params, spectrum, seed, (0, n), periods, numerics, ice, start,
                          n_components, chunk, threads, progress)
    status, tau_end, impacts = tr["status"], tr["tau_end"], tr["impacts"]
    capsized = status == STATUS_CAPSIZED
    sm = summarise(capsized, tau_end, periods, params.nu, level)
    at = summary_attrs(level)
    traj = ("trajectory",)
    ds = xr.Dataset(
        {
            "capsized": (traj, capsized.astype(np.int8), var_attrs(
                "1", "capsized within the exposure", **flag_attrs([0, 1], ["survived", "capsized"],
                                                                   dtype=np.int8))),
            "status": (traj, status, var_attrs("1", "integration status", **flag_attrs(
                list(range(len(STATUS_MEANINGS))), list(STATUS_MEANINGS), dtype=np.int8))),
            "capsize_time": (traj, np.where(capsized, tau_end, np.nan), var_attrs(
                "1", "capsize time tau (NaN: survived the exposure)")),
            "impacts": (traj, impacts, var_attrs("1", "impacts on the barrier")),
            "q0": (traj, tr["q0"], var_attrs("1", "initial roll angle q0")),
            "dq0": (traj, tr["dq0"], var_attrs("1", "initial roll rate q0'")),
            **{v: (("period",), sm[v], at[v]) for v in ("survival", "survival_lower", "survival_upper")},
            **{f"capsize_{name}{end}": ((), sm[f"{key}{end}"], at[f"capsize_{name}{end}"])
               for name, key in (("probability", "p"), ("rate", "rate"))
               for end in ("", "_lower", "_upper")},
        },
        coords={"trajectory": ("trajectory", np.arange(n), var_attrs("1", "trajectory index (its seed child)")),
                "period": ("period", np.arange(1, periods + 1), var_attrs("1", "exposure in peak periods T_p"))},
        attrs={
            **params.as_dict(), "seed": seed, "n_trajectories": n, "periods": periods,
            "start": start, "n_components": n_components, "level": level,
            "steps_per_period": numerics.steps_per_period,
            "smallest_resolved_probability": smallest_resolved(n, level),
            "sea": "none" if spectrum is None else spectrum.name,
            **({} if spectrum is None else {"nu_p": spectrum.nu_p, "sigma_f": spectrum.sigma_f,
                                            "gamma_spectrum": spectrum.gamma}),
            **({} if ice is None else {"ice_rate": ice.rate, "ice_mean": ice.mean,
                                       "ice_distribution": ice.distribution, "ice_sign": ice.sign,
                                       "ice_per": ice.per}),
            "title": f"Monte Carlo capsize probability, model {params.model}",
        },
    )
    return ds
