"""Many initial conditions under a per-trajectory forcing F(tau) (issue 20).

:func:`forced_batch` is to an irregular sea what :func:`roll.integrate.batch.run_batch`
is to the harmonic forcing: trajectory i is integrated under its own moment F_i(tau),
given as a :class:`ForcedExcitation`, by the lane kernel (default) or the scalar
kernel, which give bit-identical results at any lane width, thread count or
chunking (each trajectory reads only its own forcing).  F REPLACES a sin(nu tau) in
eq. 3.3: ``params.a`` is not used (the kernels run with p[P_A] = 1 and the forcing
value F in place of sin(nu tau)); ``params.nu`` sets the grid, h = (2 pi / nu) / N
(for a sea nu = nu_p, the excitation contract of :mod:`roll.excitation`), and the
equivalent damping of ``eqdamp`` (zeta_eq nu).  On the grid the kernels read the
table; inside a step at an event they sum the components exactly
(:mod:`roll.integrate.forcing`), so impact and capsize times are located to
~1e-12 as in the harmonic case.  Ice impulses (optional, on top of the table) are
forced events: the step ends exactly at each arrival, q' -> q' + J, and goes on; an
impulse away from the barrier releases a state stuck on it.  Harmonic forcing
keeps going through ``run_batch`` unchanged.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from roll.integrate.batch import DEFAULT_LANE_WIDTH, KERNELS, set_threads
from roll.excitation.realisation import interpolation_bound
from roll.integrate.kernel import initial_state, initial_states, integrate_kernel
from roll.integrate.lanes import lanes_kernel
from roll.models import kernel_params, to_physical
from roll.params import P_A, Numerics, ParameterError, RollParams, check_periods

#: Largest in-step interpolation bound admitted, relative to max(1, sum amp_k).
INTERPOLATION_TOL = 1e-10

__all__ = ["ForcedExcitation", "ForcedResult", "ForcedRecord", "forced_grid", "forced_batch",
           "forced_record", "pad_arrivals", "compile_forced_kernels"]


@dataclass(frozen=True)
class ForcedExcitation:
    """The forcing of n trajectories: ``table`` (n, R), F_i on the half-step grid
    tau_j = j h / 2 (:func:`forced_grid`), j = 0 .. R - 1, R >= 2 n_steps + 1, one whole
    period of trajectory i's record (the kernels interpolate it inside a step, with
    the nodes taken modulo R), and the components ``nu``, ``amp``, ``phase`` (n, K)
    with F_i(tau) = sum_k amp cos(nu tau + phase), against which the table and the
    interpolation bound are checked; optional ice impulses ``ice_times``
    and ``ice_J`` (n, M), arrival times in tau (sorted per row, >= 0) and jumps of q',
    NaN-padded at the end of each row.  Checked by :func:`forced_batch`."""

    table: np.ndarray
    nu: np.ndarray
    amp: np.ndarray
    phase: np.ndarray
    ice_times: np.ndarray | None = None
    ice_J: np.ndarray | None = None

    @classmethod
    def from_sea(cls, spectrum, seed: int, trajectories, params: RollParams, periods: int,
                 numerics: Numerics = Numerics(), n_components: int = 256, ice=None,
                 workers: int = 1):
        """A random-phase sea (:mod:`roll.excitation.realisation`) on the grid of
        :func:`forced_batch` (``params.nu`` must equal ``spectrum.nu_p``), with the
        Poisson impulses of ``ice`` (a :class:`roll.excitation.ice.IceLoads`, from the
        same seed's ice streams) if given; ``n_components`` is the least number of
        components (the record is at least the exposure, :func:`roll.excitation.
        realisation.record_length`); ``workers`` threads for the FFTs."""
        from roll.excitation import ice as ice_mod, realisation  # noqa: PLC0415

        if abs(params.nu - spectrum.nu_p) > 1e-12 * spectrum.nu_p:
            raise ParameterError(f"params.nu = {params.nu} must equal the spectrum's nu_p = "
                                 f"{spectrum.nu_p} (the grid is h = 2 pi / nu_p / N)", "nu")
        n_eff = numerics.effective_steps(params)
        comp, table = realisation.realise(spectrum, seed, trajectories, periods, n_eff,
                                          n_components, workers)
        if ice is None:
            return cls(table, comp.nu, comp.amp, comp.phase)
        h, n_steps = forced_grid(params, periods, numerics)
        rows = ice_mod.arrivals(ice, seed, trajectories, n_steps * h)
        times, jumps = pad_arrivals(rows)
        return cls(table, comp.nu, comp.amp, comp.phase, times, jumps)


def pad_arrivals(rows):
    """(times, J), each (n, M) NaN-padded, of a list of per-trajectory (times, J)
    pairs (:func:`roll.excitation.ice.arrivals`)."""
    m = max([len(t) for t, _ in rows] + [0])
    times = np.full((len(rows), m), np.nan)
    jumps = np.full((len(rows), m), np.nan)
    for i, (t, j) in enumerate(rows):
        times[i, :len(t)] = t
        jumps[i, :len(t)] = j
    return times, jumps


@dataclass
class ForcedResult:
    """Outcome of :func:`forced_batch`, one row per trajectory."""
    status: np.ndarray  # int8, roll.integrate.kernel.STATUS_MEANINGS
    tau_end: np.ndarray  # capsize (or overflow) time, else the end of the run
    n_impacts: np.ndarray
    final: np.ndarray  # (n, 2) physical state at the end (NaN unless completed)
    periods_completed: np.ndarray  # whole forcing periods before capsize (survival curves)
    steps_per_period_effective: int = 0
    #: wall seconds inside the compiled kernel, without the input checks (diagnostics,
    #: benchmarks; not compared)
    kernel_seconds: float = field(default=0.0, compare=False)

    @property
    def capsized(self) -> np.ndarray:
        """Capsize flags."""
        return self.status == 1


@dataclass
class ForcedRecord:
    """One trajectory of :func:`forced_record`: outcome, the impacts (time, physical
    q' before and after) and the dense output (tau, q, q', x0, x1, mode) at every
    ``stride``-th grid point (NaN after a capsize)."""
    status: int
    tau_end: float
    n_impacts: int
    impact_time: np.ndarray
    impact_pre: np.ndarray
    impact_post: np.ndarray
    tau: np.ndarray
    dense: np.ndarray  # (rows, 5): q, q', x0, x1, mode


def forced_grid(params: RollParams, periods: int, numerics: Numerics = Numerics()):
    """(h, n_steps) of a forced run: h = (2 pi / params.nu) / N_eff, n_steps =
    periods N_eff (N_eff from the step guard); the table has R >= 2 n_steps + 1 columns."""
    periods = check_periods("periods", periods, 1)
    n_eff = numerics.effective_steps(params)
    return 2.0 * math.pi / params.nu / n_eff, periods * n_eff


def _float_array(key, value, shape):
    arr = np.ascontiguousarray(value, dtype=float)
    if arr.shape != shape:
        raise ParameterError(f"{key} must have shape {shape}, got {arr.shape}", key)
    # a finite sum is the cheap proof (a third of a pass over the table); else look
    if not math.isfinite(float(np.sum(arr))) and not np.all(np.isfinite(arr)):
        raise ParameterError(f"{key} must be finite (no NaN or inf)", key)
    return arr


def _check_forcing(forcing, n, n_steps, h):
    if not isinstance(forcing, ForcedExcitation):
        raise ParameterError(f"forcing must be a ForcedExcitation, got "
                             f"{type(forcing).__name__}", "forcing")
    table = np.asarray(forcing.table)
    if table.ndim != 2 or table.shape[0] != n or table.shape[1] < 2 * n_steps + 1:
        raise ParameterError(f"forcing.table must have shape (n, R) = ({n}, R >= "
                             f"{2 * n_steps + 1}), got {table.shape}", "forcing.table")
    table = _float_array("forcing.table", table, table.shape)
    nu = np.ascontiguousarray(forcing.nu, dtype=float)
    if nu.ndim != 2 or nu.shape[0] != n or nu.shape[1] < 1:
        raise ParameterError(f"forcing.nu must have shape (n, K) = ({n}, K >= 1), got "
                             f"{nu.shape}", "forcing.nu")
    nu = _float_array("forcing.nu", nu, nu.shape)
    amp = _float_array("forcing.amp", forcing.amp, nu.shape)
    phase = _float_array("forcing.phase", forcing.phase, nu.shape)
    # the table and the components must describe the same F on the same grid
    scale = 1e-9 * np.maximum(1.0, np.sum(np.abs(amp), axis=1))
    # ... and the row one whole period of it (F(R h / 2) = F(0): the kernels wrap)
    R = table.shape[1]
    for j, tau in ((0, 0.0), (2 * n_steps, n_steps * h), (R, 0.5 * R * h)):
        f = np.sum(amp * np.cos(nu * tau + phase), axis=1)
        bad = np.abs(f - table[:, j % R]) > scale
        if np.any(bad):
            i = int(np.argmax(bad))
            raise ParameterError(f"forcing.table[{i}, {j % R}] = {table[i, j % R]!r} differs "
                                 f"from the components' sum {f[i]!r} at tau = {tau}: the table "
                                 f"must be one period of F on tau_j = j h / 2, h = {h!r}",
                                 "forcing.table")
    bound = interpolation_bound(nu, amp, h) / np.maximum(1.0, np.sum(np.abs(amp), axis=1))
    if np.any(bound > INTERPOLATION_TOL):
        raise ParameterError(f"the step h = {h:.4g} is too long for the sea's band: the "
                             f"in-step interpolation bound {np.max(bound):.1e} exceeds "
                             f"{INTERPOLATION_TOL:g} (relative to max(1, sum amp)); raise "
                             "steps_per_period", "steps_per_period")
    ice_t, ice_j, ice_n = _check_ice(forcing, n)
    return table, ice_t, ice_j, ice_n


def _check_ice(forcing, n):
    if forcing.ice_times is None and forcing.ice_J is None:
        return np.zeros((n, 0)), np.zeros((n, 0)), np.zeros(n, np.int64)
    if forcing.ice_times is None or forcing.ice_J is None:
        raise ParameterError("forcing.ice_times and forcing.ice_J come together (both or "
                             "neither)", "forcing.ice_times")
    t = np.ascontiguousarray(forcing.ice_times, dtype=float)
    if t.ndim != 2 or t.shape[0] != n:
        raise ParameterError(f"forcing.ice_times must have shape (n, M) = ({n}, M), got "
                             f"{t.shape}", "forcing.ice_times")
    j = np.ascontiguousarray(forcing.ice_J, dtype=float)
    if j.shape != t.shape:
        raise ParameterError(f"forcing.ice_J must have the shape of ice_times {t.shape}, got "
                             f"{j.shape}", "forcing.ice_J")
    fin = np.isfinite(t)
    cnt = fin.sum(axis=1)
    if np.any(fin != (np.arange(t.shape[1]) < cnt[:, None])) or np.any(np.isinf(t)):
        raise ParameterError("forcing.ice_times: each row must be finite times followed by "
                             "NaN padding only", "forcing.ice_times")
    with np.errstate(invalid="ignore"):
        unsorted = np.any(np.diff(t, axis=1) < 0.0)  # NaN padding compares false
    if np.any(t[fin] < 0.0) or unsorted:
        raise ParameterError("forcing.ice_times must be >= 0 and sorted (non-decreasing) in "
                             "each row", "forcing.ice_times")
    if not np.all(np.isfinite(j[fin])):
        raise ParameterError("forcing.ice_J must be finite wherever ice_times is",
                             "forcing.ice_J")
    return np.where(fin, t, np.inf), np.where(fin, j, 0.0), cnt.astype(np.int64)


@njit(parallel=True, cache=True)
def _forced_scalar(model, p, q0s, dq0s, n_steps, N, table, ice_t, ice_j, ice_n, max_events,
                   status, tau_end, n_imp, final):
    """The scalar kernel, one trajectory per ``prange`` iteration, each with its own
    table row and impulses."""
    for i in prange(q0s.shape[0]):
        mode, x0, x1 = initial_state(model, q0s[i], dq0s[i], p)
        none2 = np.empty((0, 2))
        none1 = np.empty(0)
        out = integrate_kernel(model, p, mode, x0, x1, n_steps, N, table[i], none2, none1,
                               none1, none1, np.empty((0, 5)), max_events,
                               (table[i], ice_t[i, :ice_n[i]], ice_j[i, :ice_n[i]]))
        status[i] = out[0]
        tau_end[i] = out[1]
        n_imp[i] = out[5]
        if out[0] == 0:
            q, dq = to_physical(model, out[2], out[3], out[4], p)
            final[i, 0] = q
            final[i, 1] = dq


def forced_batch(params: RollParams, q0, dq0, forcing: ForcedExcitation, periods: int,
                 numerics: Numerics = Numerics(), threads: int = 1,
                 kernel: str = "lanes", lane_width: int = DEFAULT_LANE_WIDTH) -> ForcedResult:
    """Integrate every (q0[i], dq0[i]) for ``periods`` periods T = 2 pi / params.nu
    under its own forcing (row i of ``forcing``; see the module docstring).

    Everything is checked before any work (one :class:`ParameterError` naming the
    key): ``kernel`` in ("lanes", "scalar"), ``periods`` in [1, 1e6], q0 in
    [q_i, q_capsize), ``forcing.table`` of shape (n, R >= 2 n_steps + 1) with n_steps from
    :func:`forced_grid`, ``forcing.nu/amp/phase`` of one shape (n, K), all finite,
    the table equal to the components' sum at its first and last point, and the
    in-step interpolation bound below INTERPOLATION_TOL."""
    if kernel not in KERNELS:
        raise ParameterError(f"kernel = {kernel!r} is not one of {KERNELS}", "kernel")
    check_periods("lane_width", lane_width, 1, 4096)
    h, n_steps = forced_grid(params, periods, numerics)
    q0 = np.ascontiguousarray(q0, dtype=float).ravel()
    dq0 = np.ascontiguousarray(dq0, dtype=float).ravel()
    if q0.shape != dq0.shape:
        raise ParameterError("q0 and dq0 must have the same length", "q0")
    if q0.size and (np.any(q0 < params.qi) or np.any(q0 >= params.q_capsize)):
        raise ParameterError(f"q0 out of range: allowed [qi, q_capsize) = "
                             f"[{params.qi}, {params.q_capsize})", "q0")
    n = q0.size
    fz = _check_forcing(forcing, n, n_steps, h)
    N = n_steps // periods
    set_threads(threads)
    status = np.zeros(n, np.int8)
    tau_end = np.zeros(n)
    n_imp = np.zeros(n, np.int64)
    final = np.full((n, 2), np.nan)
    p = list(kernel_params(params))
    p[P_A] = 1.0  # F replaces a sin(nu tau): the moment is 1 * F
    p = tuple(p)
    t_kernel = time.perf_counter()
    if kernel == "scalar":
        _forced_scalar(params.model_id, p, q0, dq0, n_steps, N, *fz,
                       numerics.max_events_per_step, status, tau_end, n_imp, final)
    elif n:
        order = np.arange(n)
        n_blocks = max(1, min(4 * threads, -(-n // lane_width)))
        lanes_kernel(params.model_id, p, initial_states(params.model_id, q0, dq0, p), order,
                     n_steps, N, np.zeros(2 * N), numerics.max_events_per_step, 0, lane_width,
                     n_blocks, status, tau_end, n_imp, np.zeros(n, np.int64), final,
                     np.zeros((n, 3)), np.zeros((n, 0, 2)), np.zeros(n, np.int64), fz)
    t_kernel = time.perf_counter() - t_kernel
    done = np.floor(tau_end / (N * h)).astype(np.int64)
    done = np.where(status == 0, periods, np.minimum(done, periods))
    return ForcedResult(status, tau_end, n_imp, final, done, N, t_kernel)


def forced_record(params: RollParams, q0: float, dq0: float, forcing: ForcedExcitation,
                  row: int, periods: int, numerics: Numerics = Numerics(), stride: int = 1,
                  max_impacts: int = 100000) -> ForcedRecord:
    """One trajectory, (q0, dq0) under row ``row`` of ``forcing`` (checked as in
    :func:`forced_batch`, one row), by the scalar kernel with dense output every
    ``stride`` grid steps (``stride`` must divide periods N_eff) and up to
    ``max_impacts`` (0 .. 1e7) impacts recorded: a long record for spectra and
    variances, and the impact times of the event-location checks."""
    h, n_steps = forced_grid(params, periods, numerics)
    stride = check_periods("stride", stride, 1, n_steps)
    if n_steps % stride:
        raise ParameterError(f"stride = {stride} must divide the {n_steps} grid steps", "stride")
    cap = check_periods("max_impacts", max_impacts, 0, 10_000_000)
    n_rows = np.asarray(forcing.table).shape[0] if hasattr(forcing, "table") else 0
    row = check_periods("row", row, 0, max(0, n_rows - 1))
    if not (params.qi <= q0 < params.q_capsize):
        raise ParameterError(f"q0 = {q0} out of range: allowed [qi, q_capsize) = "
                             f"[{params.qi}, {params.q_capsize})", "q0")
    one = ForcedExcitation(*(None if a is None else np.asarray(a)[row:row + 1] for a in
                             (forcing.table, forcing.nu, forcing.amp, forcing.phase,
                              forcing.ice_times, forcing.ice_J)))
    table, ice_t, ice_j, ice_n = _check_forcing(one, 1, n_steps, h)
    N = n_steps // periods
    p = list(kernel_params(params))
    p[P_A] = 1.0
    p = tuple(p)
    mode, x0, x1 = initial_state(params.model_id, float(q0), float(dq0), p)
    imp_t, imp_pre, imp_post = np.empty(cap), np.empty(cap), np.empty(cap)
    dense = np.empty((n_steps // stride + 1, 5))
    out = integrate_kernel(params.model_id, p, mode, x0, x1, n_steps, N, table[0],
                           np.empty((0, 2)), imp_t, imp_pre, imp_post, dense,
                           numerics.max_events_per_step,
                           (table[0], ice_t[0, :ice_n[0]], ice_j[0, :ice_n[0]]))
    k = min(int(out[5]), cap)
    return ForcedRecord(int(out[0]), float(out[1]), int(out[5]), imp_t[:k], imp_pre[:k],
                        imp_post[:k], np.arange(dense.shape[0]) * (stride * h), dense)


def compile_forced_kernels() -> dict:
    """Run the forced lane and scalar kernels on a tiny batch (a sea with one ice
    impulse), so that they are compiled into (or found in) numba's on-disk cache
    (about a minute on the 2-core test machine), and say what happened; the
    workflow runs it once (rule numba_forced_kernels) before the random-seas jobs,
    which would otherwise compile it side by side.  Returns the record of
    :func:`roll.integrate.batch.compile_lanes_kernel`'s shape."""
    import time  # noqa: PLC0415

    import numba  # noqa: PLC0415

    from roll.excitation.ice import IceLoads  # noqa: PLC0415
    from roll.excitation.spectrum import ForcingSpectrum  # noqa: PLC0415
    from roll.integrate.batch import cache_stats  # noqa: PLC0415

    t0 = time.perf_counter()
    p = RollParams(model="elastic", nu=0.88, a=0.0)
    num = Numerics(steps_per_period=64)
    sea = ForcingSpectrum("jonswap", nu_p=0.88, sigma_f=0.02, gamma=3.3)
    ice = IceLoads(rate=1.0, mean=0.01, nu=0.88)
    fe = ForcedExcitation.from_sea(sea, 1, 2, p, 2, num, 16, ice)
    for kernel in KERNELS:
        forced_batch(p, [p.qi + 0.05, 0.0], [0.0, 0.1], fe, 2, num, 1, kernel=kernel)
    forced_record(p, 0.0, 0.0, fe, 0, 2, num)
    return {"cache_dir": numba.config.CACHE_DIR,
            "seconds": round(time.perf_counter() - t0, 3), "dispatchers": cache_stats()}
