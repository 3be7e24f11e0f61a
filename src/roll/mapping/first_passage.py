"""Monte Carlo mean first-passage times against stochastic averaging (issue 20).

The check of :mod:`roll.excitation.averaging` by brute force: n trajectories of
q'' + zeta q' + q + C3 q^3 + C5 q^5 = F(tau) (linear damping only, gamma = 0), each under
its own random-phase sea F_i (:meth:`roll.integrate.forced.ForcedExcitation.from_sea`,
trajectory i's sea from ``SeedSequence(seed)`` child i, so any chunking gives the same
numbers), all starting at rest (q, q') = (0, 0), are integrated by the forced scalar
kernel with dense output at every grid step (:func:`roll.integrate.forced.forced_record`,
stride 1).  Per trajectory two times are measured:

* the first passage of the energy H = q'^2/2 + V(q) to H_c = V(q_c) (q_c =
  ``params.q_capsize``): the first grid step with H >= H_c, the crossing located by
  linear interpolation of H between that step and the one before (grid h = T_p / N;
  an error O(h^2) in time where the crossing is transversal, and at most one step h
  otherwise), and never later than the capsize time (at which H >= V(q_c));
* the capsize time, when q actually passes q_c (the kernel's event, located to
  ~1e-12): longer, since near the separatrix many orbits fall back.

Cases (dimension ``case``): ``smooth`` (no barrier) and one impacting case ``e=<e>`` per
restitution, a barrier at ``qi`` with the Newtonian impact q'+ = -e q'- (Model 1 with
``model1_jump="restitution"``), which loses (1 - e^2)(H - V(q_i)) per impact.

No barrier.  :class:`roll.params.RollParams` asks for a barrier with qi > -q_capsize, and
the kernel tests capsize at q = +q_c only.  The smooth case puts the barrier at
q_s = -q_c (1 - 1e-9), elastic: H >= V(q) always, so q can reach q_s only once
H >= V(q_s) = H_c - O(1e-18); the barrier is never touched before the energy passage,
which is therefore exactly that of the smooth system.  The smooth potential and the
Gaussian sea are symmetric (q, F) -> (-q, -F), so the first arrival at q_s is the
capsize to the other side: the smooth capsize time is min(q passes +q_c, first impact
on q_s).  (An orbit that reaches q_s and would have turned back within the last 1e-9 of
angle needs |q'| below ~1e-5 there: negligible.)

Censoring.  A trajectory that reaches neither level within ``max_periods`` peak periods
is censored at tau_max.  The mean is the integral of the Kaplan-Meier survival up to
tau_max (with a common cap that is the empirical survival) plus the exponential tail
S(tau_max) / lambda beyond it, lambda the maximum-likelihood rate of the passages in
the second half of the run (the first-passage law of a quasi-stationary escape is
exponential in its tail).  Without censoring it is the plain sample mean.  Its 95 %
interval is mean +- 1.96 SE, SE^2 = var(min(T, tau_max)) / n + tail^2 / k_tail
(k_tail the passages in the fitted half).  Size ``max_periods`` so that the censored
fraction stays below ~1e-3 and the tail term is negligible.

The averaged reference is :func:`roll.excitation.averaging.capsize_mean_first_passage`
of :func:`roll.excitation.averaging.energy_diffusion` with the same spectrum, zeta,
C3, C5, and for the impacting cases qi and e (its drift has the impact loss), from H0 = 0.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import xarray as xr

from roll.excitation.averaging import capsize_mean_first_passage, energy_diffusion
from roll.excitation.seeding import check_seed, check_trajectories
from roll.excitation.spectrum import ForcingSpectrum
from roll.integrate.forced import ForcedExcitation, forced_grid, forced_record
from roll.integrate.kernel import STATUS_CAPSIZED, STATUS_OK
from roll.io import var_attrs
from roll.params import Numerics, ParameterError, RollParams, check_periods, check_range
from roll.physics import potential, vanishing_stability_angle

__all__ = ["SMOOTH_GAP", "case_params", "case_names", "passage_times", "censored_mean",
           "first_passage_comparison"]

#: The smooth case's barrier sits at -q_c (1 - SMOOTH_GAP): never touched below H_c.
SMOOTH_GAP = 1e-9
#: Most memory the forcing tables of one chunk may take.
MAX_CHUNK_BYTES = 256 * 1024**2
MAX_CHUNK = 64


def case_names(restitution: Sequence[float]) -> list[str]:
    """The ``case`` labels: ``smooth`` then ``e=<e>`` per restitution coefficient."""
    return ["smooth"] + [f"e={float(e):g}" for e in restitution]


def case_params(params: RollParams, nu_p: float, e: float | None) -> RollParams:
    """The RollParams of one case: gamma = 0, nu = nu_p; ``e`` None is the smooth case
    (elastic, barrier at -q_c (1 - :data:`SMOOTH_GAP`)), else Model 1 with the
    restitution jump q'+ = -e q'- on the barrier ``params.qi``."""
    common = {"nu": float(nu_p), "a": 0.0, "gamma": 0.0}
    if e is None:
        return params.replace(model="elastic", e=1.0,
                              qi=-params.q_capsize * (1.0 - SMOOTH_GAP), **common)
    return params.replace(model="model1", model1_jump="restitution", e=float(e), **common)


def passage_times(params: RollParams, spectrum: ForcingSpectrum, seed: int, trajectories,
                  max_periods: int, numerics: Numerics = Numerics(), n_components: int = 256,
                  smooth: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(energy passage time, capsize time) in tau of the given trajectories (a count or
    indices) of one case (``params`` from :func:`case_params`), from rest; NaN where
    censored at ``max_periods`` peak periods.  ``smooth``: the first impact on the
    barrier counts as the capsize to the other side (module docstring).  Each row
    depends only on (seed, index), never on which trajectories come with it."""
    idx = check_trajectories(trajectories)
    h_c = float(potential(params.q_capsize, params.c3, params.c5))
    h, n_steps = forced_grid(params, max_periods, numerics)
    row_bytes = (2 * n_steps + 1) * 8
    chunk = max(1, min(MAX_CHUNK, MAX_CHUNK_BYTES // row_bytes))
    t_energy = np.full(idx.size, np.nan)
    t_cap = np.full(idx.size, np.nan)
    for s in range(0, idx.size, chunk):
        rows = idx[s:s + chunk]
        forcing = ForcedExcitation.from_sea(spectrum, seed, rows, params, max_periods,
                                            numerics, n_components)
        for r in range(rows.size):
            rec = forced_record(params, 0.0, 0.0, forcing, r, max_periods, numerics, 1,
                                max_impacts=1)
            if rec.status not in (STATUS_OK, STATUS_CAPSIZED):
                raise ParameterError(f"trajectory {int(rows[r])} stopped on an event overflow "
                                     "(numerics.max_events_per_step): raise it or "
                                     "steps_per_period", "max_events_per_step")
            tc = rec.tau_end if rec.status == STATUS_CAPSIZED else math.inf
            if smooth and rec.impact_time.size:
                tc = min(tc, float(rec.impact_time[0]))
            energy = 0.5 * rec.dense[:, 1] ** 2 + potential(rec.dense[:, 0], params.c3,
                                                              params.c5)
            above = np.nonzero(energy >= h_c)[0]  # NaN rows (after a capsize) compare false
            te = math.inf
            if above.size:
                j = int(above[0])
                te = float(rec.tau[j])
                if j > 0:
                    lo, hi = energy[j - 1], energy[j]
                    te = float(rec.tau[j - 1] + h * (h_c - lo) / (hi - lo))
            te = min(te, tc)
            t_energy[s + r] = te if math.isfinite(te) else np.nan
            t_cap[s + r] = tc if math.isfinite(tc) else np.nan
    return t_energy, t_cap


def censored_mean(times, tau_max: float, level: float = 0.95) -> tuple[float, float, float, float]:
    """(mean, lower, upper, censored fraction) of passage times with NaN = censored at
    ``tau_max``: the empirical survival integrated to tau_max plus the exponential tail
    beyond it, with a normal interval (module docstring)."""
    from scipy.stats import norm  # noqa: PLC0415 - scipy.stats is slow to import

    t = np.asarray(times, dtype=float)
    check_range("tau_max", tau_max, 0.0, None, lo_open=True)
    n = t.size
    if n == 0:
        return (math.nan,) * 4
    cens = np.isnan(t)
    tc = np.where(cens, tau_max, np.minimum(t, tau_max))
    frac = float(cens.mean())
    mean = float(tc.mean())
    var = float(tc.var(ddof=1)) / n if n > 1 else math.nan
    if frac > 0.0:
        half = 0.5 * tau_max
        k_tail = int(np.sum(~cens & (t >= half)))
        at_risk = float(np.sum(np.maximum(tc - half, 0.0)))
        tail = frac * at_risk / max(k_tail, 1)  # S(tau_max) / lambda
        mean += tail
        var += tail * tail / max(k_tail, 1)
    z = float(norm.ppf(0.5 + 0.5 * level))
    se = math.sqrt(var) if math.isfinite(var) else math.nan
    return mean, mean - z * se, mean + z * se, frac


def _check(params, spectrum, n, max_periods, restitution, threads):
    if not isinstance(params, RollParams):
        raise ParameterError("params must be a RollParams", "params")
    if not isinstance(spectrum, ForcingSpectrum):
        raise ParameterError("spectrum must be a ForcingSpectrum", "spectrum")
    check_periods("n", n, 2, 10_000_000)
    check_periods("max_periods", max_periods, 1, 100_000)
    check_periods("threads", threads, 1, 1024)
    check_range("sigma_f", spectrum.sigma_f, 0.0, 10.0, lo_open=True)
    q_v = vanishing_stability_angle(params.c3, params.c5)
    if not math.isfinite(q_v):
        raise ParameterError("the restoring moment has no vanishing angle (C3, C5): allowed "
                             "only a softening restoring moment with a root in (0, 1]", "c3")
    check_range("q_capsize", params.q_capsize, 0.0, min(1.0, q_v * (1 + 1e-12)), lo_open=True)
    if isinstance(restitution, (str, bytes)) or not isinstance(restitution, Sequence):
        raise ParameterError(f"restitution must be a sequence of numbers in (0, 1], got "
                             f"{restitution!r}", "restitution")
    for e in restitution:
        check_range("restitution", e, 0.0, 1.0, lo_open=True)
    if len(set(case_names(restitution))) != len(restitution) + 1:
        raise ParameterError(f"restitution = {list(restitution)} repeats a value (allowed: "
                             "distinct values in (0, 1])", "restitution")


def first_passage_comparison(params: RollParams, spectrum: ForcingSpectrum, seed: int, n: int,
                             max_periods: int, restitution: Sequence[float] = (1.0, 0.95),
                             numerics: Numerics = Numerics(), threads: int = 1,
                             n_components: int = 256, progress=None) -> xr.Dataset:
    """Monte Carlo mean first-passage times to H_c and capsize times of the smooth system
    and of the barrier ``params.qi`` with each ``restitution`` e, beside the averaged
    mean first-passage time (module docstring), as one CF dataset with dimensions
    ``case`` and ``trajectory``.  From ``params`` it takes zeta, C3, C5, q_capsize and
    qi; gamma is set to 0 (linear damping only), nu to the spectrum's nu_p, the model
    per case (:func:`case_params`).  ``threads`` (>= 1) is checked only: the dense-output
    runs go one trajectory at a time.  ``progress`` (optional) is called with the
    number of trajectories done after each chunk."""
    seed = check_seed(seed)
    _check(params, spectrum, n, max_periods, restitution, threads)
    cases = [None, *(float(e) for e in restitution)]
    names = case_names(restitution)
    t_p = 2.0 * math.pi / spectrum.nu_p
    tau_max = max_periods * t_p
    h_c = float(potential(params.q_capsize, params.c3, params.c5))
    shape = (len(cases), n)
    t_energy, t_cap = np.full(shape, np.nan), np.full(shape, np.nan)
    theory = np.empty(len(cases))
    stats = np.empty((len(cases), 8))
    for c, e in enumerate(cases):
        pc = case_params(params, spectrum.nu_p, e)
        step = max(1, min(MAX_CHUNK, n))
        for s in range(0, n, step):
            rows = np.arange(s, min(n, s + step))
            t_energy[c, rows], t_cap[c, rows] = passage_times(
                pc, spectrum, seed, rows, max_periods, numerics, n_components, smooth=e is None)
            if progress is not None:
                progress(len(rows))
        ed = energy_diffusion(spectrum, pc.zeta, pc.c3, pc.c5, 0.0,
                              qi=None if e is None else pc.qi, e=1.0 if e is None else e,
                              h_c=h_c)
        theory[c] = capsize_mean_first_passage(ed, 0.0)
        stats[c, :4] = censored_mean(t_energy[c], tau_max)
        stats[c, 4:] = censored_mean(t_cap[c], tau_max)
    case_dim, pair = ("case",), ("case", "trajectory")
    tau_note = "nondimensional time tau = omega_n t"
    ds = xr.Dataset(
        {
            "energy_passage_time": (pair, t_energy, var_attrs(
                "1", f"first time H = q'^2/2 + V(q) reaches H_c ({tau_note}; NaN: censored)")),
            "capsize_time": (pair, t_cap, var_attrs(
                "1", f"first time q passes q_c ({tau_note}; NaN: censored)")),
            "mean_energy_passage": (case_dim, stats[:, 0], var_attrs(
                "1", "Monte Carlo mean first-passage time to H_c (tau)")),
            "mean_energy_passage_lower": (case_dim, stats[:, 1], var_attrs(
                "1", "95 % interval of the mean passage time to H_c, lower end (tau)")),
            "mean_energy_passage_upper": (case_dim, stats[:, 2], var_attrs(
                "1", "95 % interval of the mean passage time to H_c, upper end (tau)")),
            "mean_capsize_time": (case_dim, stats[:, 4], var_attrs(
                "1", "Monte Carlo mean time until q passes q_c (tau)")),
            "mean_capsize_time_lower": (case_dim, stats[:, 5], var_attrs(
                "1", "95 % interval of the mean capsize time, lower end (tau)")),
            "mean_capsize_time_upper": (case_dim, stats[:, 6], var_attrs(
                "1", "95 % interval of the mean capsize time, upper end (tau)")),
            "theory_mean_passage": (case_dim, theory, var_attrs(
                "1", "stochastic-averaging mean first-passage time to H_c from H = 0 (tau)")),
            "relative_difference": (case_dim, stats[:, 0] / theory - 1.0, var_attrs(
                "1", "Monte Carlo mean passage time to H_c / averaged - 1")),
            "censored_fraction": (case_dim, stats[:, 3], var_attrs(
                "1", "fraction of trajectories not reaching H_c within max_periods")),
            "censored_fraction_capsize": (case_dim, stats[:, 7], var_attrs(
                "1", "fraction of trajectories not capsizing within max_periods")),
            "n_trajectories": (case_dim, np.full(len(cases), n, np.int64), var_attrs(
                "1", "number of trajectories")),
        },
        coords={
            "case": ("case", np.array(names), var_attrs(
                "1", "system: smooth (no barrier) or barrier with restitution e")),
            "trajectory": ("trajectory", np.arange(n), var_attrs(
                "1", "trajectory index (its seed child)")),
            "restitution": (case_dim, np.array([math.nan if e is None else e for e in cases]),
                            var_attrs("1", "coefficient of restitution e (NaN: no barrier)")),
            "barrier": (case_dim, np.array([math.nan if e is None else params.qi for e in cases]),
                        var_attrs("1", "barrier angle q_i (NaN: no barrier)")),
        },
        attrs={
            "title": "Monte Carlo mean first-passage time against stochastic averaging",
            "seed": seed, "n": n, "max_periods": max_periods, "spectrum": spectrum.name,
            "nu_p": spectrum.nu_p, "gamma_spectrum": spectrum.gamma,
            "sigma_f": spectrum.sigma_f, "band_lo": spectrum.band[0],
            "band_hi": spectrum.band[1], "zeta": params.zeta, "gamma": 0.0,
            "c3": params.c3, "c5": params.c5, "qi": params.qi, "q_c": params.q_capsize,
            "h_c": h_c, "forcing_period": t_p, "n_components": n_components,
            "steps_per_period": numerics.steps_per_period, "start": "rest (q, q') = (0, 0)",
            "smooth_barrier": params.q_capsize * -(1.0 - SMOOTH_GAP),
            "comment": (
                "Energy passage: first grid step with H >= H_c, linear interpolation. "
                "Capsize: q passes q_c (smooth case: either side, the port side by a barrier "
                "at -q_c (1 - 1e-9) never touched below H_c). Mean: empirical survival "
                "to tau_max plus an exponential tail for censored runs; 95 % normal interval. "
                "Differences from averaging (docs/first_passage.md Sec. 4): from rest the "
                "Monte Carlo lags by a few % (averaging takes the sea as white on the time "
                "scale of H; the lag is of the order of the sea's correlation time and "
                "shrinks with weaker forcing); near the separatrix the orbit period "
                "diverges, so the smooth passage is faster there (H fluctuates within an "
                "orbit) and with e < 1 slower (one impact loses (1 - e^2)(H - V(q_i)), "
                "about the distance left to H_c, where averaging spreads it over the "
                "orbit)."),
        },
    )
    return ds
