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

Lyapunov exponent (Benettin two-trajectory method)
--------------------------------------------------
Reference and perturbed trajectories are advanced together, renormalised to a
separation ``lyap_d0`` every ``lyap_renorm`` periods, and the logarithmic growths
are summed; the exponent is given per forcing period.  The separation is
measured in a state that stays continuous through impacts:

* ``model2``: its native Ivanov state (s, v);
* ``elastic``, ``eqdamp``: the Zhuravlev state (z, z') (continuous, r = 1);
* ``model1`` and ``rk``: the unfolded Zhuravlev state (z, z') with the Ivanov-like
  rescaling v = z' / (1 - K sgn(z z')), K = (1 - r)/(1 + r), r the model's
  velocity factor (:attr:`roll.params.RollParams.restitution`).  Plain mirroring
  leaves a (1 - r) z' jump at each impact; with this v, z'_+ = r z'_- maps to a
  continuous v, and v is also continuous at turning points (v = 0 there).  For
  ``rk`` the unfolding sign is the parity of the number of impacts.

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
from numba import njit, prange

from roll.integrate.batch import run_batch, set_threads
from roll.integrate.kernel import (
    STATUS_CAPSIZED,
    STATUS_OK,
    STATUS_OVERFLOW,
    initial_state,
    integrate_kernel,
    sine_table,
)
from roll.models import MODEL2, RK, to_physical
from roll.params import P_NU, P_QI, Numerics, ParameterError, RollParams, check_range, check_periods
from roll.analysis.regimes import PERIODIC_REGIMES, REGIME_IDS, REGIMES

__all__ = [
    "REGIMES",
    "REGIME_IDS",
    "PERIODIC_REGIMES",
    "ROLLOVER",
    "PERIOD1",
    "PERIOD1_IMPACT",
    "PERIOD2",
    "MULTI_PERIODIC",
    "MODULATED",
    "CHAOTIC",
    "UNRESOLVED",
    "TRANSIENT_KINDS",
    "ClassifySettings",
    "Classification",
    "classify",
    "classify_batch",
    "recurrence_residuals",
    "detect_period",
    "regime_of",
    "lyapunov",
    "zero_one_test",
    "continuous_state",
]

(ROLLOVER, PERIOD1, PERIOD1_IMPACT, PERIOD2, MULTI_PERIODIC, MODULATED, CHAOTIC,
 UNRESOLVED) = range(len(REGIMES))
#: What a trajectory went through before its final regime.
TRANSIENT_KINDS = ("decay", "modulated_transient", "chaotic_transient")
DECAY, MODULATED_TRANSIENT, CHAOTIC_TRANSIENT = range(len(TRANSIENT_KINDS))

# result columns of the final-run kernel
_R_STATUS, _R_TEND, _R_DONE, _R_LOG, _R_LOG1, _R_LOG2, _R_NLOST, _R_NIMP = range(8)
_N_R = 8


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
        check_range("k_max", self.k_max, 1, 256, integer=True)
        check_range("window", self.window, 4, 100000, integer=True)
        check_range("settle_min", self.settle_min, 1, 10_000_000, integer=True)
        check_range("chunk", self.chunk, 2, 1_000_000, integer=True)
        check_range("settle_max", self.settle_max, 1, 10_000_000, integer=True)
        check_range("conv_tol", self.conv_tol, 0.0, 1e-3, lo_open=True)
        check_range("loose_tol", self.loose_tol, 0.0, 0.5, lo_open=True)
        check_range("min_contraction", self.min_contraction, 0.0, 10.0, lo_open=True)
        check_range("transient_tol", self.transient_tol, 0.0, 1.0, lo_open=True)
        check_range("size_floor", self.size_floor, 0.0, 1.0, lo_open=True)
        check_range("plateau_chunks", self.plateau_chunks, 1, 1000, integer=True)
        check_range("max_rounds", self.max_rounds, 1, 100, integer=True)
        check_range("lyap_periods", self.lyap_periods, 2, 10_000_000, integer=True)
        check_range("lyap_renorm", self.lyap_renorm, 1, 1000, integer=True)
        check_range("lyap_d0", self.lyap_d0, 0.0, 1e-3, lo_open=True)
        check_range("chaos_threshold", self.chaos_threshold, 0.0, 10.0, lo_open=True)
        check_range("zero_one_c", self.zero_one_c, 1, 10000, integer=True)
        check_range("seed", self.seed, 0, 2**63 - 1, integer=True)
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


# --------------------------------------------------------------------------- #
# Recurrence tests
# --------------------------------------------------------------------------- #
def recurrence_residuals(samples: np.ndarray, k_max: int, window: int,
                         size_floor: float = 1e-3):
    """Residuals d_k (k = 1 .. k_max) and scale of the last ``window`` samples.

    ``samples`` is (n, K, 2) (or (K, 2)) with K >= window + k_max; returns
    ``(d, scale)`` with d of shape (n, k_max) (NaN where samples are not finite)
    and scale = max(|q|, |q'|, ptp q, ptp q', ``size_floor``) over the window.
    """
    x = np.asarray(samples, dtype=float)
    single = x.ndim == 2
    if single:
        x = x[None]
    n, K, _ = x.shape
    if K < window + k_max:
        raise ParameterError(f"samples: {K} samples, need window + k_max = {window + k_max}",
                             "samples")
    tail = x[:, K - window:]
    d = np.empty((n, k_max))
    for k in range(1, k_max + 1):
        d[:, k - 1] = np.max(np.abs(tail - x[:, K - window - k:K - k]), axis=(1, 2))
    scale = np.maximum(np.max(np.abs(tail), axis=(1, 2)),
                       np.max(np.ptp(tail, axis=1), axis=1))
    scale = np.maximum(scale, size_floor)
    bad = ~np.all(np.isfinite(x[:, K - window - k_max:]), axis=(1, 2))
    d[bad] = np.nan
    scale[bad] = np.nan
    return (d[0], scale[0]) if single else (d, scale)


def detect_period(d_now, d_prev, scale, span: int, s: ClassifySettings, lyap=None):
    """Smallest k passing the period test of the module docstring, per trajectory.

    ``d_now``, ``d_prev``: (n, k_max) residuals now and ``span`` periods earlier
    (``d_prev`` may be None: only the converged test is then applied).  ``lyap``
    (optional, per trajectory): the largest exponent; a clearly negative one
    (< -min_contraction) vouches for contraction where the residual sits at a
    noise floor above ``conv_tol`` (e.g. orbits with a near-grazing impact).
    Returns ``(k, converged, contracting)``: k = 0 where no k passes;
    ``contracting`` is the smallest k whose residual is shrinking at the
    ``min_contraction`` rate (0 if none) - "still converging".
    """
    d_now = np.atleast_2d(d_now)
    n, kmax = d_now.shape
    scale = np.atleast_1d(scale)
    if d_prev is not None:
        d_prev = np.atleast_2d(d_prev)
    k_out = np.zeros(n, np.int64)
    conv = np.zeros(n, bool)
    contracting = np.zeros(n, np.int64)
    shrink = math.exp(-s.min_contraction * span)
    for i in range(n):
        if not np.isfinite(scale[i]):
            continue
        tight = s.conv_tol * scale[i]
        loose = s.loose_tol * scale[i]
        small = s.transient_tol * scale[i]
        attracting = lyap is not None and np.atleast_1d(lyap)[i] < -s.min_contraction
        first = 0  # smallest k whose residual is shrinking
        for k in range(1, kmax + 1):
            dk = d_now[i, k - 1]
            shrinking = (d_prev is not None and tight < dk <= small
                         and dk <= shrink * d_prev[i, k - 1])
            if shrinking and first == 0:
                first = k
            if first and first < k:
                break  # a transient of a shorter period is still decaying
            if dk <= tight:
                k_out[i] = k
                conv[i] = True
                break
            if d_prev is not None and dk <= loose and (shrinking or attracting):
                k_out[i] = k
                break
        contracting[i] = first
    return k_out, conv, contracting


def regime_of(k: int, impacts_per_cycle: int) -> int:
    """Regime code of a period-k orbit with ``impacts_per_cycle`` impacts per k periods."""
    if k == 1:
        return PERIOD1_IMPACT if impacts_per_cycle > 0 else PERIOD1
    if k == 2:
        return PERIOD2
    return MULTI_PERIODIC


# --------------------------------------------------------------------------- #
# Continuous state and the Benettin run
# --------------------------------------------------------------------------- #
@njit(cache=True)
def _sgn(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@njit(cache=True)
def _to_cont(model, mode, x0, x1, parity, K, p):
    """Continuous (s, v) of a native state (module docstring)."""
    if model == MODEL2:
        return x0, x1
    if model == RK:
        z = parity * (x0 - p[P_QI])
        zd = parity * x1
        side = parity
    else:
        z = x0
        zd = x1
        side = 1.0 - 2.0 * (mode & 1)
    sz = _sgn(z) if z != 0.0 else side
    szv = sz * _sgn(zd)
    return z, zd / (1.0 - K * szv)


@njit(cache=True)
def _from_cont(model, s, v, K, p):
    """Native (mode, x0, x1) and unfolding parity of a continuous (s, v)."""
    ss = 1.0 if s > 0.0 else (-1.0 if s < 0.0 else (1.0 if v >= 0.0 else -1.0))
    if model == MODEL2:
        mode = (0 if ss > 0.0 else 1) | (0 if v >= 0.0 else 2)
        return mode, s, v, 1.0
    zd = v * (1.0 - K * ss * _sgn(v))
    if model == RK:
        return 0, ss * s + p[P_QI], ss * zd, ss
    return (0 if ss > 0.0 else 1), s, zd, 1.0


@njit(cache=True)
def _final_run(model, p, K, q0, dq0, periods, renorm, d0, N, table, max_events,
               strobe, imp_count, res):
    """One reference trajectory from physical (q0, q0') for ``periods`` periods,
    with a Benettin companion; fills strobe (periods + 1, 2), per-period impact
    counts and the result vector ``res`` (see _R_*)."""
    T = 2.0 * math.pi / p[P_NU]
    mode, x0, x1 = initial_state(model, q0, dq0, p)
    parity = 1.0
    s, v = _to_cont(model, mode, x0, x1, parity, K, p)
    u0 = d0 / math.sqrt(2.0)
    ym, y0, y1, ypar = _from_cont(model, s + u0, v + u0, K, p)
    cap = 4096 * renorm + 64
    seg = np.empty((renorm + 1, 2))
    nostrobe = np.empty((0, 2))
    imp_t = np.empty(cap)
    nodense = np.empty((0, 5))
    strobe[0, 0], strobe[0, 1] = to_physical(model, mode, x0, x1, p)
    for j in range(periods):
        imp_count[j] = 0
    log_sum = 0.0
    log_1 = 0.0
    log_2 = 0.0
    half = periods // 2
    n_lost = 0
    n_imp = 0
    status = STATUS_OK
    tau_end = periods * T
    done = 0
    while done < periods:
        m = min(renorm, periods - done)
        out = integrate_kernel(model, p, mode, x0, x1, m * N, N, table,
                               seg, imp_t, imp_t, imp_t, nodense, max_events)
        for j in range(1, m + 1):
            strobe[done + j, 0] = seg[j, 0]
            strobe[done + j, 1] = seg[j, 1]
        ni = out[5]
        n_imp += ni
        for j in range(min(ni, cap)):
            kk = done + int(imp_t[j] / T)
            if kk >= done + m:
                kk = done + m - 1
            imp_count[kk] += 1
        if ni > cap:  # chatter beyond the buffer: book the rest on the last period
            imp_count[done + m - 1] += ni - cap
        if out[0] != STATUS_OK:
            status = out[0]
            tau_end = done * T + out[1]
            for j in range(int(out[1] / T) + 1, m + 1):
                strobe[done + j, 0] = np.nan
                strobe[done + j, 1] = np.nan
            for j in range(done + m + 1, periods + 1):
                strobe[j, 0] = np.nan
                strobe[j, 1] = np.nan
            break
        mode, x0, x1 = out[2], out[3], out[4]
        if model == RK and ni % 2 == 1:
            parity = -parity
        outy = integrate_kernel(model, p, ym, y0, y1, m * N, N, table,
                                nostrobe, imp_t, imp_t, imp_t, nodense, max_events)
        s, v = _to_cont(model, mode, x0, x1, parity, K, p)
        if outy[0] != STATUS_OK:
            n_lost += 1  # companion capsized or overflowed: re-seed, interval not counted
            ds = u0
            dv = u0
            dist = d0
        else:
            if model == RK and outy[5] % 2 == 1:
                ypar = -ypar
            ys, yv = _to_cont(model, outy[2], outy[3], outy[4], ypar, K, p)
            ds = ys - s
            dv = yv - v
            dist = math.sqrt(ds * ds + dv * dv)
            if dist < d0 * 1e-12:  # collapsed (sticking): bounded superstable step
                g = math.log(1e-12)
                ds = u0
                dv = u0
                dist = d0
            else:
                g = math.log(dist / d0)
            log_sum += g
            if done + m <= half:
                log_1 += g
            else:
                log_2 += g
        ym, y0, y1, ypar = _from_cont(model, s + d0 * ds / dist, v + d0 * dv / dist, K, p)
        done += m
    res[_R_STATUS] = status
    res[_R_TEND] = tau_end
    res[_R_DONE] = done
    res[_R_LOG] = log_sum
    res[_R_LOG1] = log_1
    res[_R_LOG2] = log_2
    res[_R_NLOST] = n_lost
    res[_R_NIMP] = n_imp


@njit(parallel=True, cache=True)
def _final_batch(model, p, K, q0s, dq0s, periods, renorm, d0, N, table, max_events,
                 strobe, imp_count, res):
    for i in prange(q0s.shape[0]):
        _final_run(model, p, K, q0s[i], dq0s[i], periods, renorm, d0, N, table, max_events,
                   strobe[i], imp_count[i], res[i])


def _model_K(params: RollParams) -> float:
    r = params.restitution
    return (1.0 - r) / (1.0 + r)


def continuous_state(params: RollParams, mode: int, x0: float, x1: float,
                     parity: float = 1.0) -> tuple[float, float]:
    """The continuous (s, v) the Lyapunov method uses for a native state."""
    return _to_cont(params.model_id, int(mode), float(x0), float(x1), float(parity),
                    _model_K(params), params.kernel_params())


def _run_final(params, q0, dq0, periods, numerics, renorm, d0, threads):
    n = q0.size
    strobe = np.full((n, periods + 1, 2), np.nan)
    imp_count = np.zeros((n, periods), np.int64)
    res = np.zeros((n, _N_R))
    if n:
        set_threads(threads)
        N = numerics.steps_per_period
        _final_batch(params.model_id, params.kernel_params(), _model_K(params),
                     np.ascontiguousarray(q0, float), np.ascontiguousarray(dq0, float),
                     periods, renorm, d0, N, sine_table(N),
                     numerics.max_events_per_step, strobe, imp_count, res)
    return strobe, imp_count, res


def lyapunov(params: RollParams, q0: float, dq0: float, periods: int,
             numerics: Numerics = Numerics(), renorm: int = 1, d0: float = 1e-8) -> dict:
    """Largest Lyapunov exponent per forcing period over ``periods`` periods from
    (q0, q0') (Benettin two-trajectory method, no transient discarded).

    Returns ``{"lyapunov", "first_half", "second_half", "status", "strobe"}``;
    the halves are the exponents of the two halves of the run.
    """
    periods = check_periods("periods", periods, 2)
    check_range("renorm", renorm, 1, 1000, integer=True)
    check_range("d0", d0, 0.0, 1e-3, lo_open=True)
    q0a, dq0a = _check_ic(params, [q0], [dq0])
    strobe, _, res = _run_final(params, q0a, dq0a, periods, numerics, renorm, d0, 1)
    r = res[0]
    done = max(int(r[_R_DONE]), 1)
    half = periods // 2
    return {
        "lyapunov": r[_R_LOG] / done,
        "first_half": r[_R_LOG1] / max(min(done, half), 1),
        "second_half": r[_R_LOG2] / max(done - half, 1),
        "status": int(r[_R_STATUS]),
        "strobe": strobe[0],
    }


# --------------------------------------------------------------------------- #
# 0-1 test for chaos
# --------------------------------------------------------------------------- #
@njit(cache=True)
def _zero_one(phi, cs, n_cut):
    N = phi.shape[0]
    mean = 0.0
    for j in range(N):
        mean += phi[j]
    mean /= N
    nc = cs.shape[0]
    kc = np.empty(nc)
    pc = np.empty(N + 1)
    qc = np.empty(N + 1)
    D = np.empty(n_cut)
    xi_mean = 0.5 * (n_cut + 1)
    xi_var = 0.0
    for n in range(1, n_cut + 1):
        xi_var += (n - xi_mean) ** 2
    for ic in range(nc):
        c = cs[ic]
        pc[0] = 0.0
        qc[0] = 0.0
        for j in range(N):
            pc[j + 1] = pc[j] + phi[j] * math.cos((j + 1) * c)
            qc[j + 1] = qc[j] + phi[j] * math.sin((j + 1) * c)
        m_max = 0.0
        d_max = 0.0
        for n in range(1, n_cut + 1):
            acc = 0.0
            cnt = N - n_cut
            for j in range(cnt):
                dp = pc[j + n] - pc[j]
                dq = qc[j + n] - qc[j]
                acc += dp * dp + dq * dq
            M = acc / cnt
            vosc = mean * mean * (1.0 - math.cos(n * c)) / (1.0 - math.cos(c))
            D[n - 1] = M - vosc
            m_max = max(m_max, abs(M))
            d_max = max(d_max, abs(D[n - 1]))
        if d_max <= 1e-9 * (m_max + 1e-300):
            kc[ic] = 0.0  # bounded exactly by the oscillatory term: periodic data
            continue
        d_mean = 0.0
        for n in range(n_cut):
            d_mean += D[n]
        d_mean /= n_cut
        cov = 0.0
        d_var = 0.0
        for n in range(n_cut):
            cov += (n + 1 - xi_mean) * (D[n] - d_mean)
            d_var += (D[n] - d_mean) ** 2
        kc[ic] = cov / math.sqrt(xi_var * d_var) if d_var > 0.0 else 0.0
    return np.median(kc)


def zero_one_test(phi, n_c: int = 64, seed: int = 12345) -> float:
    """Gottwald-Melbourne 0-1 test (correlation method, 2009) of a scalar series.

    ``phi``: one sample per forcing period (at least 20 finite values).
    Frequencies c are drawn uniformly from (pi/5, 4 pi/5) with ``seed``;
    n_cut = N/10; returns the median of K_c (about 0: regular, about 1: chaotic).
    """
    phi = np.asarray(phi, dtype=float)
    phi = phi[np.isfinite(phi)]
    if phi.size < 20:
        raise ParameterError(f"phi has {phi.size} finite samples, need at least 20", "phi")
    rng = np.random.default_rng(seed)
    cs = rng.uniform(math.pi / 5.0, 4.0 * math.pi / 5.0, int(n_c))
    n_cut = max(phi.size // 10, 2)
    return float(_zero_one(phi, cs, n_cut))


# --------------------------------------------------------------------------- #
# The classifier
# --------------------------------------------------------------------------- #
def _check_ic(params, q0, dq0):
    q0 = np.ascontiguousarray(q0, dtype=float).ravel()
    dq0 = np.ascontiguousarray(dq0, dtype=float).ravel()
    if q0.shape != dq0.shape:
        raise ParameterError("q0 and dq0 must have the same length", "q0")
    if not (np.all(np.isfinite(q0)) and np.all(np.isfinite(dq0))):
        raise ParameterError("q0 and dq0 must be finite", "q0")
    if q0.size and (np.any(q0 < params.qi) or np.any(q0 >= params.q_capsize)):
        raise ParameterError(
            f"q0 out of range: allowed [qi, q_capsize) = [{params.qi}, {params.q_capsize})", "q0")
    if q0.size and np.any(np.abs(dq0) > 10.0):
        raise ParameterError("dq0 out of range: allowed [-10, 10]", "dq0")
    return q0, dq0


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
        k, conv, contracting = detect_period(d, d_last[ok], scale, C, s)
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
    q0, dq0 = _check_ic(params, q0, dq0)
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
    out = (regime, period, ipc, ipp, lyap, spread, k01, residual, contraction,
           settle_periods, converged, transient, transient_lyap, status, capsize_time,
           samples, periods_total)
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
        # 3. final run with the Benettin companion
        strobe, imp_count, rr = _run_final(params, state[idx, 0], state[idx, 1], L, numerics,
                                           s.lyap_renorm, s.lyap_d0, threads)
        done = rr[:, _R_DONE].astype(np.int64)
        half = L // 2
        lyap[idx] = rr[:, _R_LOG] / np.maximum(done, 1)
        first_half = rr[:, _R_LOG1] / np.maximum(np.minimum(done, half), 1)
        second = rr[:, _R_LOG2] / np.maximum(done - half, 1)
        spread[idx] = np.where(done > half, np.abs(first_half - second), np.nan)
        periods_done[idx] += done
        fst = rr[:, _R_STATUS].astype(np.int8)
        fail = fst != STATUS_OK
        status[idx] = fst
        capsize_time[idx[fail]] = settle_periods[idx[fail]] * T + rr[fail, _R_TEND]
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
        k, conv, contracting = detect_period(d_now, d_prev, scale, s.chunk, s, lyap[ii])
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
