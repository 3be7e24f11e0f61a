"""Regime classification of trajectories: rollover, period-k (with impacts per k
periods), modulated (quasi-periodic) or chaotic (thesis sections 3.4, 4.2.2, 4.3.2).

Why the classifier settles adaptively
-------------------------------------
Periodic orbits of this lightly damped system contract by only about 0.03-0.11
per forcing period (largest Lyapunov exponent -0.03 .. -0.11), so after a fixed
transient of 300 periods a trajectory can still be 1e-5 away from its orbit.  The
decaying transient of a period-1 orbit rotates by 2 pi (omega/nu - 1) per period
in the stroboscopic plane, about 1/7 of a turn at nu = 0.88, so a recurrence test
with a fixed window and a tight tolerance passes k = 7 or 8 before it passes
k = 1.  Hence, for every trajectory,

1. **bulk transient**: ``settle_min`` periods from the initial condition
   (:func:`roll.integrate.batch.run_batch`, the fast lane kernel);
2. **adaptive settling**: further chunks of ``chunk`` periods until the
   stroboscopic points stop converging, at most ``settle_max`` periods in all.
   After each chunk the recurrence residuals

       d_k = max_j |x_j - x_{j-k}|_inf,   k = 1 .. k_max,  j over the last ``window`` samples,

   x_j = (q, q')(jT), are computed; settling ends when some d_k is at the
   round-off floor (``conv_tol`` x scale), when min_k d_k has shrunk by less
   than exp(-``min_contraction`` x ``chunk``) over each of ``plateau_chunks``
   successive chunks (a non-periodic set, or a transient that no longer
   converges: a "plateau"), or at the bound.  ``scale`` is the size of the
   sampled set, max(|q|, |q'|, ptp q, ptp q') over the window but at least
   ``size_floor`` (the unforced equilibrium has size 0), so tolerances follow
   the attractor size;
3. **final run** of ``lyap_periods`` periods from the settled state, carrying a
   second trajectory for the largest Lyapunov exponent and recording every
   stroboscopic sample and every impact;
4. **period test**, k = 1 .. k_max in increasing order, on the end of the final
   run: k passes if d_k <= ``conv_tol`` x scale (converged), or if
   d_k <= ``loose_tol`` x scale *and* d_k shrank over the last ``chunk`` periods at
   least at the rate ``min_contraction`` per period (the measured contraction
   says the residual is a decaying transient; a Lyapunov exponent below
   -``min_contraction`` vouches for it too, where the residual sits at a noise
   floor, e.g. orbits with near-grazing impacts) while no smaller k is contracting
   (a decaying transient of a period-j orbit shrinks every d_k, so a contracting
   d_j with j < k means "period j, not yet settled", never "period k").  Only
   residuals below ``transient_tol`` x scale count as contracting: larger ones
   are the size of a non-periodic set, whose residuals fluctuate.  A
   trajectory that is still contracting without passing goes back to step 2
   (at most ``max_rounds`` rounds); one that never passes is ``unresolved``;
5. otherwise the largest Lyapunov exponent decides: ``chaotic`` if it exceeds
   ``chaos_threshold`` per forcing period, else ``modulated``.  The 0-1 test for
   chaos (Gottwald & Melbourne 2009, correlation method) on the final run's
   stroboscopic q samples is stored beside it as a second opinion.

*Chaotic transients.*  A trajectory whose final run shows no period is not
labelled at once: if ``settle_max`` is not used up, it is integrated on (without
the plateau stop) to the bound and given a second final run.  A trajectory that
stopped converging (a plateau, or a final run without period) but is periodic,
or capsizes, later was on a transient: its label is the asymptotic regime (the
periodic label, or ``rollover``), ``transient_kind`` says whether the transient's
measured exponent (``transient_lyapunov``: the first non-periodic final run, or
the first half of the final run in which it ended) exceeded ``chaos_threshold``,
and the final run is repeated on the attractor so that ``lyapunov`` is the
attractor's.  A label ``chaotic`` therefore means a chaotic set that persisted
for ``settle_max`` periods and a whole final run after them: a chaotic attractor
as far as that bound can tell.  Longer chaotic transients exist here (about 4300
periods for elastic impact at nu = 0.88, a = 0.084 from (z0, z0') = (0.15, 0.31),
thesis Fig. 4.4(a)); a larger ``settle_max`` resolves them.

The algorithms live one per module: period detection in
:mod:`roll.analysis.periods` (:func:`~roll.analysis.periods.recurrence_residuals`,
:func:`~roll.analysis.periods.period_test`), the Benettin exponent and the final
run in :mod:`roll.analysis.lyapunov`, the 0-1 test in :mod:`roll.analysis.zero_one`;
this module holds the settings, the settling and the decision.

The settling chunks restart :func:`roll.integrate.batch.run_batch` from the physical state
(q, q') at the chunk end; this continues the same physical trajectory (the
native representation may come out mirrored, z -> -z, which the dynamics does
not see) up to round-off in the coordinate change.  The final run (step 3) is one
uninterrupted native integration per trajectory.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields

import numpy as np

from roll.analysis.lyapunov import (
    R_DONE,
    R_LOG,
    R_LOG1,
    R_LOG2,
    R_STATUS,
    R_TEND,
    check_initial_conditions,
    final_run,
)
from roll.analysis.periods import period_test, recurrence_residuals
from roll.analysis.regimes import REGIMES
from roll.analysis.zero_one import zero_one_test
from roll.integrate.batch import run_batch
from roll.integrate.kernel import STATUS_CAPSIZED, STATUS_OK, STATUS_OVERFLOW
from roll.params import Numerics, ParameterError, RollParams, check_range

__all__ = [
    "ROLLOVER",
    "PERIOD1",
    "PERIOD1_IMPACT",
    "PERIOD2",
    "MULTI_PERIODIC",
    "MODULATED",
    "CHAOTIC",
    "UNRESOLVED",
    "TRANSIENT_KINDS",
    "DECAY",
    "MODULATED_TRANSIENT",
    "CHAOTIC_TRANSIENT",
    "ClassifySettings",
    "Classification",
    "classify",
    "classify_batch",
    "regime_of",
]

(ROLLOVER, PERIOD1, PERIOD1_IMPACT, PERIOD2, MULTI_PERIODIC, MODULATED, CHAOTIC,
 UNRESOLVED) = range(len(REGIMES))
#: What a trajectory went through before its final regime.
TRANSIENT_KINDS = ("decay", "modulated_transient", "chaotic_transient")
DECAY, MODULATED_TRANSIENT, CHAOTIC_TRANSIENT = range(len(TRANSIENT_KINDS))


#: Allowed range of every setting: (name, lo, hi, integer (else lo open)).
_RANGES = (
    ("k_max", 1, 256, True),
    ("window", 4, 100000, True),
    ("settle_min", 1, 10_000_000, True),
    ("chunk", 2, 1_000_000, True),
    ("settle_max", 1, 10_000_000, True),
    ("conv_tol", 0.0, 1e-3, False),
    ("loose_tol", 0.0, 0.5, False),
    ("min_contraction", 0.0, 10.0, False),
    ("transient_tol", 0.0, 1.0, False),
    ("size_floor", 0.0, 1.0, False),
    ("plateau_chunks", 1, 1000, True),
    ("max_rounds", 1, 100, True),
    ("lyap_periods", 2, 10_000_000, True),
    ("lyap_renorm", 1, 1000, True),
    ("lyap_d0", 0.0, 1e-3, False),
    ("chaos_threshold", 0.0, 10.0, False),
    ("zero_one_c", 1, 10000, True),
    ("seed", 0, 2**63 - 1, True),
)


@dataclass(frozen=True)
class ClassifySettings:
    """Knobs of :func:`classify_batch` (defaults: see the module docstring)."""

    k_max: int = 32  # largest period tested
    window: int = 64  # samples over which a recurrence must hold
    settle_min: int = 200  # bulk transient from the initial condition, periods
    chunk: int = 100  # periods per settling chunk (and contraction baseline)
    settle_max: int = 3000  # bound on the periods spent settling
    conv_tol: float = 1e-9  # converged: d_k <= conv_tol * scale
    loose_tol: float = 1e-3  # contracting residual accepted below loose_tol * scale
    min_contraction: float = 0.002  # per period; slower decay is not "contracting"
    transient_tol: float = 0.05  # larger residuals (x scale) are the set's size, not a transient
    size_floor: float = 1e-3  # smallest attractor size used as scale (the equilibrium at a = 0)
    plateau_chunks: int = 2  # successive non-converging chunks that end settling
    max_rounds: int = 3  # settle/final-run rounds for slowly converging trajectories
    lyap_periods: int = 1000  # final run (exponent, 0-1 test, samples), periods
    lyap_renorm: int = 1  # periods between Benettin renormalisations
    lyap_d0: float = 1e-8  # Benettin separation
    chaos_threshold: float = 0.01  # exponent per period above which a set is chaotic
    zero_one_c: int = 64  # random frequencies c of the 0-1 test
    seed: int = 12345  # seed of the 0-1 test's frequencies

    def __post_init__(self):
        for name, lo, hi, integer in _RANGES:
            check_range(name, getattr(self, name), lo, hi, integer=integer, lo_open=not integer)
        if self.loose_tol < self.conv_tol:
            raise ParameterError(
                f"loose_tol = {self.loose_tol} must be >= conv_tol = {self.conv_tol}", "loose_tol")
        if self.transient_tol < self.loose_tol:
            raise ParameterError(f"transient_tol = {self.transient_tol} must be >= loose_tol = "
                                 f"{self.loose_tol}", "transient_tol")
        need = self.window + self.k_max
        if self.chunk < need:
            raise ParameterError(
                f"chunk = {self.chunk} is out of range: allowed [window + k_max = {need}, ...)",
                "chunk")
        if self.settle_min < need:
            raise ParameterError(
                f"settle_min = {self.settle_min} is out of range: allowed "
                f"[window + k_max = {need}, ...)", "settle_min")
        if self.lyap_periods < self.chunk + need:
            raise ParameterError(
                f"lyap_periods = {self.lyap_periods} is out of range: allowed "
                f"[chunk + window + k_max = {self.chunk + need}, ...)", "lyap_periods")

    def as_dict(self) -> dict:
        """The settings as a plain dict (stored in dataset attributes)."""
        return asdict(self)

    @classmethod
    def from_mapping(cls, mapping) -> "ClassifySettings":
        """Settings from a mapping (e.g. a config block); unknown keys are an error."""
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(mapping) - names)
        if unknown:
            raise ParameterError(f"{unknown[0]} is not a classifier setting "
                                 f"(allowed: {', '.join(sorted(names))})", unknown[0])
        return cls(**dict(mapping))


@dataclass
class Classification:
    """Per-trajectory results of :func:`classify_batch` (arrays of length n)."""

    regime: np.ndarray  # int8, REGIMES
    period: np.ndarray  # int: k of a period-k orbit, 0 otherwise
    impacts_per_cycle: np.ndarray  # int: impacts per k periods (-1 if not periodic)
    impacts_per_period: np.ndarray  # float: impacts / periods over the final run's end
    lyapunov: np.ndarray  # largest exponent per forcing period (NaN if capsized early)
    lyapunov_spread: np.ndarray  # |first-half - second-half| exponent
    zero_one: np.ndarray  # Gottwald-Melbourne K (NaN if capsized)
    residual: np.ndarray  # d_k / scale of the period found (or min_k d_k / scale)
    contraction: np.ndarray  # measured log-rate of the residual per period
    settle_periods: np.ndarray  # periods from the initial condition to the final run
    converged: np.ndarray  # bool: passed the round-off test (not only "contracting")
    transient_kind: np.ndarray  # int8, TRANSIENT_KINDS
    transient_lyapunov: np.ndarray  # exponent of a non-converging transient (NaN if none)
    status: np.ndarray  # int8: roll.integrate.kernel status of the last run
    capsize_time: np.ndarray  # tau of capsize (NaN if safe)
    samples: np.ndarray  # (n, n_samples, 2) last stroboscopic (q, q') samples
    periods_total: np.ndarray  # every period integrated, settle + final runs
    start_state: np.ndarray  # (n, 2) physical (q, q') where the last final run began (NaN: none)

    def __len__(self) -> int:
        return int(self.regime.shape[0])

    def row(self, i: int) -> dict:
        """Results of trajectory ``i`` as a dict of Python scalars (and samples)."""
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)[i]
            out[f.name] = v if isinstance(v, np.ndarray) else v.item()
        out["regime_name"] = REGIMES[out["regime"]]
        return out


def regime_of(k: int, impacts_per_cycle: int) -> int:
    """Regime code of a period-k orbit with ``impacts_per_cycle`` impacts per k periods."""
    if k == 1:
        return PERIOD1_IMPACT if impacts_per_cycle > 0 else PERIOD1
    if k == 2:
        return PERIOD2
    return MULTI_PERIODIC


# --------------------------------------------------------------------------- #
# The classifier
# --------------------------------------------------------------------------- #
def _settle(params, state, periods_done, budget, plateau_stop, numerics, s, threads):
    """Adaptive settling (step 2) of the trajectories at physical ``state`` (n, 2),
    each for at most ``budget[i]`` periods; a plateau ends it only where
    ``plateau_stop[i]``.  Returns (state, status, tau_end, periods_done, plateaued,
    settled): ``settled`` says whether the period test (without exponent) on the
    last two chunks passes or finds a contracting residual."""
    n = state.shape[0]
    settled = np.zeros(n, bool)
    d_last = np.full((n, s.k_max), np.nan)
    status = np.zeros(n, np.int8)
    tau_end = np.full(n, np.nan)
    plateaued = np.zeros(n, bool)
    last = np.full(n, np.inf)
    since = np.zeros(n, np.int64)
    shrink = math.exp(-s.min_contraction * s.chunk)
    used = np.zeros(n, np.int64)
    active = budget > 0
    C = s.chunk
    T = params.period
    while np.any(active):
        idx = np.flatnonzero(active)
        res = run_batch(params, state[idx, 0], state[idx, 1], C, numerics, threads,
                        keep_periods=C + 1)
        bad = res.status != STATUS_OK
        status[idx[bad]] = res.status[bad]
        tau_end[idx[bad]] = periods_done[idx[bad]] * T + res.tau_end[bad]
        active[idx[bad]] = False
        ok = idx[~bad]
        if ok.size == 0:
            break
        samples = res.strobe[~bad]
        state[ok] = samples[:, -1]
        periods_done[ok] += C
        used[ok] += C
        d, scale = recurrence_residuals(samples, s.k_max, s.window, s.size_floor)
        k, conv, contracting = period_test(d, d_last[ok], scale, C, s)
        settled[ok] = (k > 0) | (contracting > 0)
        d_last[ok] = d
        r = np.nanmin(d, axis=1) / scale
        converging = r <= shrink * last[ok]
        last[ok] = r
        since[ok] = np.where(converging, 0, since[ok] + 1)
        plateaued[ok] = since[ok] >= s.plateau_chunks
        stop = conv | (plateaued[ok] & plateau_stop[ok]) | (used[ok] >= budget[ok])
        active[ok[stop]] = False
    return state, status, tau_end, periods_done, plateaued, settled


def _transient_kind(exponent, s):
    return CHAOTIC_TRANSIENT if exponent > s.chaos_threshold else MODULATED_TRANSIENT


def classify_batch(params: RollParams, q0, dq0, numerics: Numerics = Numerics(),
                   settings: ClassifySettings = ClassifySettings(), threads: int = 1,
                   n_samples: int = 64) -> Classification:
    """Classify the regime of every trajectory (q0[i], q0'[i]) (module docstring).

    Rounds of (settle, final run, period test), at most ``max_rounds``:

    * periodic at the end of the final run: done - unless settling had stopped on
      a plateau, i.e. the final run began on a (chaotic or modulated) transient;
      then the transient is recorded and the final run is repeated on the
      attractor (next round), so the stored exponent is the attractor's;
    * still contracting: settle further;
    * not periodic: if settling budget is left, settle on without the plateau
      stop until the bound (a chaotic transient may end there) and run the final
      run again; else chaotic / modulated by the exponent.

    ``n_samples`` stroboscopic samples (q, q') from the end of the final run are
    returned for bifurcation diagrams.  Results do not depend on ``threads``.
    """
    s = settings
    if not isinstance(s, ClassifySettings):
        raise ParameterError("settings must be a ClassifySettings", "settings")
    check_range("n_samples", n_samples, 1, s.lyap_periods + 1, integer=True)
    q0, dq0 = check_initial_conditions(params, q0, dq0)
    n = q0.size
    L = s.lyap_periods
    T = params.period
    regime = np.full(n, UNRESOLVED, np.int8)
    period = np.zeros(n, np.int64)
    ipc = np.full(n, -1, np.int64)
    ipp = np.full(n, np.nan)
    lyap = np.full(n, np.nan)
    spread = np.full(n, np.nan)
    k01 = np.full(n, np.nan)
    residual = np.full(n, np.nan)
    contraction = np.full(n, np.nan)
    settle_periods = np.zeros(n, np.int64)
    converged = np.zeros(n, bool)
    transient = np.zeros(n, np.int8)
    transient_lyap = np.full(n, np.nan)
    status = np.zeros(n, np.int8)
    capsize_time = np.full(n, np.nan)
    samples = np.full((n, n_samples, 2), np.nan)
    periods_total = np.zeros(n, np.int64)
    start_state = np.full((n, 2), np.nan)
    out = (regime, period, ipc, ipp, lyap, spread, k01, residual, contraction,
           settle_periods, converged, transient, transient_lyap, status, capsize_time,
           samples, periods_total, start_state)
    if n == 0:
        return Classification(*out)

    # 1. bulk transient
    res = run_batch(params, q0, dq0, s.settle_min, numerics, threads, keep_periods=1)
    state = res.final.copy()
    status[:] = res.status
    periods_done = np.full(n, s.settle_min, np.int64)
    bad = res.status != STATUS_OK
    capsize_time[bad] = res.tau_end[bad]
    settle_periods[bad] = np.floor(res.tau_end[bad] / T).astype(np.int64)
    pending = ~bad
    plateau_stop = np.ones(n, bool)
    was_nonperiodic = np.zeros(n, bool)  # a final run found no period: candidate transient
    for rnd in range(s.max_rounds):
        last_round = rnd + 1 == s.max_rounds
        idx = np.flatnonzero(pending)
        if idx.size == 0:
            break
        pending[idx] = False
        # 2. adaptive settling, up to settle_max periods from the initial condition
        st, stt, tend, pdone, plat, settled = _settle(
            params, state[idx].copy(), periods_done[idx].copy(),
            np.maximum(s.settle_max - periods_done[idx], 0), plateau_stop[idx], numerics, s,
            threads)
        state[idx] = st
        periods_done[idx] = pdone
        failed = stt != STATUS_OK
        status[idx[failed]] = stt[failed]
        capsize_time[idx[failed]] = tend[failed]
        settle_periods[idx[failed]] = np.floor(tend[failed] / T).astype(np.int64)
        for i in idx[failed & (stt == STATUS_CAPSIZED)]:
            if was_nonperiodic[i]:
                transient[i] = _transient_kind(transient_lyap[i], s)
        plat = plat[~failed]
        settled = settled[~failed]
        idx = idx[~failed]
        # a set still not periodic when the bound is reached keeps its earlier
        # final run (same set): only a trajectory that now settles is run again
        keep = was_nonperiodic[idx] & ~plateau_stop[idx] & ~settled
        idx = idx[~keep]
        plat = plat[~keep]
        if idx.size == 0:
            continue
        settle_periods[idx] = periods_done[idx]
        start_state[idx] = state[idx]
        # 3. final run with the Benettin companion
        strobe, imp_count, rr = final_run(params, state[idx, 0], state[idx, 1], L, numerics,
                                           s.lyap_renorm, s.lyap_d0, threads)
        done = rr[:, R_DONE].astype(np.int64)
        half = L // 2
        lyap[idx] = rr[:, R_LOG] / np.maximum(done, 1)
        first_half = rr[:, R_LOG1] / np.maximum(np.minimum(done, half), 1)
        second = rr[:, R_LOG2] / np.maximum(done - half, 1)
        spread[idx] = np.where(done > half, np.abs(first_half - second), np.nan)
        periods_done[idx] += done
        fst = rr[:, R_STATUS].astype(np.int8)
        fail = fst != STATUS_OK
        status[idx] = fst
        capsize_time[idx[fail]] = settle_periods[idx[fail]] * T + rr[fail, R_TEND]
        for j in np.flatnonzero(fail & (fst == STATUS_CAPSIZED)):
            i = idx[j]
            if plat[j] or was_nonperiodic[i]:  # capsized out of a non-converging set
                exponent = transient_lyap[i] if was_nonperiodic[i] else first_half[j]
                transient[i] = _transient_kind(exponent, s)
        ok = np.flatnonzero(~fail)
        if ok.size == 0:
            continue
        # 4. period test at the end of the final run
        sub = strobe[ok]
        ii = idx[ok]
        state[ii] = sub[:, -1]
        need = s.window + s.k_max
        d_now, scale = recurrence_residuals(sub[:, L + 1 - need:], s.k_max, s.window,
                                            s.size_floor)
        d_prev, _ = recurrence_residuals(sub[:, L + 1 - s.chunk - need:L + 1 - s.chunk],
                                         s.k_max, s.window, s.size_floor)
        k, conv, contracting = period_test(d_now, d_prev, scale, s.chunk, s, lyap[ii])
        samples[ii] = sub[:, L + 1 - n_samples:]
        budget_left = periods_done[ii] < s.settle_max
        for j, i in enumerate(ii):
            k01[i] = zero_one_test(sub[j, :, 0], s.zero_one_c, s.seed)
            kk = int(k[j])
            kref = kk or int(contracting[j]) or int(np.nanargmin(d_now[j])) + 1
            residual[i] = d_now[j, kref - 1] / scale[j]
            with np.errstate(divide="ignore", invalid="ignore"):
                contraction[i] = np.log(d_now[j, kref - 1] / d_prev[j, kref - 1]) / s.chunk
            ipp[i] = imp_count[ok[j], L - s.window:].sum() / s.window
            if kk:
                m = max(s.window // kk, 1)
                ipc[i] = int(round(int(imp_count[ok[j], L - m * kk:].sum()) / m))
                period[i] = kk
                converged[i] = bool(conv[j])
                regime[i] = regime_of(kk, ipc[i])
                if plat[ok[j]] or was_nonperiodic[i]:
                    # settling had stopped converging, or an earlier final run found
                    # no period: the final run began on a transient.  Repeat it on
                    # the attractor unless its first half already contracted.
                    if not was_nonperiodic[i]:
                        transient_lyap[i] = first_half[ok[j]]
                    transient[i] = _transient_kind(transient_lyap[i], s)
                    was_nonperiodic[i] = True
                    plateau_stop[i] = True
                    mixed = (not first_half[ok[j]] < -s.min_contraction
                             or not spread[i] <= s.chaos_threshold)
                    pending[i] = mixed and not last_round
                continue
            period[i] = 0
            ipc[i] = -1
            converged[i] = False
            if contracting[j]:
                regime[i] = UNRESOLVED  # still converging: settle further if allowed
                pending[i] = bool(budget_left[j]) and not last_round
                continue
            regime[i] = CHAOTIC if lyap[i] > s.chaos_threshold else MODULATED
            if budget_left[j] and not last_round:
                # not periodic yet: settle on to the bound, then look again
                was_nonperiodic[i] = True
                transient_lyap[i] = lyap[i]
                plateau_stop[i] = False
                pending[i] = True
    periods_total[:] = periods_done
    regime[status == STATUS_CAPSIZED] = ROLLOVER
    regime[status == STATUS_OVERFLOW] = UNRESOLVED
    # a non-periodic regime found on the last look is not a transient
    steady = (regime == CHAOTIC) | (regime == MODULATED)
    transient[steady] = DECAY
    transient_lyap[steady] = np.nan
    return Classification(*out)


def classify(params: RollParams, q0: float, dq0: float, numerics: Numerics = Numerics(),
             settings: ClassifySettings = ClassifySettings()) -> dict:
    """Classify one trajectory; returns :meth:`Classification.row` of it."""
    return classify_batch(params, [q0], [dq0], numerics, settings, threads=1).row(0)
