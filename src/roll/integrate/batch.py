"""Many initial conditions at once.

Two kernels give bit-identical results:

* ``lanes`` (default): lockstep lanes (:mod:`roll.integrate.lanes`), blocks of trajectories
  spread over threads with ``prange``;
* ``scalar``: one trajectory per ``prange`` iteration through the plain scalar
  kernel - the reference the fast kernel is checked against.

Every trajectory is independent, so results do not depend on the thread count,
the lane width or the blocking.  The caller chooses the thread count
(``threads``); it is applied with ``numba.set_num_threads``.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numba
import numpy as np
from numba import njit, prange

from roll.integrate.kernel import STATUS_OK, initial_states, integrate_kernel
from roll.integrate.lanes import lanes_kernel
from roll.integrate.rk4 import sine_table
from roll.params import P_NU, Numerics, ParameterError, RollParams, check_periods
from roll.models import kernel_params, mode_meanings


@njit(parallel=True, cache=True)
def _batch_kernel(model, p, x_init, n_steps, N, table, max_events, keep,
                  status, tau_end, n_imp, n_stick, final, final_native, strobe_keep,
                  imp_window):
    n = x_init.shape[0]
    n_periods = n_steps // N
    T = 2.0 * np.pi / p[P_NU]
    t_window = (n_periods + 1 - keep) * T * (1.0 - 1e-15) if keep > 1 else np.inf
    cap = 64 * n_periods + 64
    for i in prange(n):
        mode = int(x_init[i, 0])
        x0 = x_init[i, 1]
        x1 = x_init[i, 2]
        strobe = np.full((n_periods + 1, 2), np.nan)
        imp_t = np.empty(cap)
        imp_v = np.empty(cap)
        dense = np.empty((0, 5))
        out = integrate_kernel(model, p, mode, x0, x1, n_steps, N, table,
                               strobe, imp_t, imp_v, imp_v, dense, max_events)
        cnt = 0
        for j in range(min(out[5], cap)):
            if imp_t[j] >= t_window:
                cnt += 1
        imp_window[i] = cnt
        status[i] = out[0]
        tau_end[i] = out[1]
        n_imp[i] = out[5]
        n_stick[i] = out[6]
        final[i, 0] = strobe[n_periods, 0]
        final[i, 1] = strobe[n_periods, 1]
        if out[0] == STATUS_OK:
            final_native[i, 0] = out[2]
            final_native[i, 1] = out[3]
            final_native[i, 2] = out[4]
        for k in range(keep):
            strobe_keep[i, k, 0] = strobe[n_periods + 1 - keep + k, 0]
            strobe_keep[i, k, 1] = strobe[n_periods + 1 - keep + k, 1]


@dataclass
class BatchResult:
    """Outcome of :func:`run_batch`, one row per initial condition."""
    status: np.ndarray  # int8, see roll.integrate.kernel.STATUS_MEANINGS
    tau_end: np.ndarray  # capsize time where status == capsized, else end of run
    n_impacts: np.ndarray
    n_sticks: np.ndarray
    final: np.ndarray  # (n, 2) physical state at the end (NaN if capsized)
    strobe: np.ndarray  # (n, keep, 2) last `keep` stroboscopic samples
    impacts_window: np.ndarray  # impacts between the first and last kept sample
    #: (n, 3) native end state (mode, x0, x1) where the run completed (else NaN):
    #: ``run_batch(..., native=final_native)`` continues it exactly
    final_native: np.ndarray
    steps_per_period_effective: int = 0  # RK4 steps per period taken (the step guard's m N)
    #: wall seconds inside the compiled kernel (diagnostics, benchmarks; not compared)
    kernel_seconds: float = field(default=0.0, compare=False)

    @property
    def capsized(self) -> np.ndarray:
        """Capsize flags."""
        return self.status == 1


def set_threads(threads: int) -> int:
    """Set numba's thread count (capped at ``NUMBA_NUM_THREADS``); returns it."""
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ParameterError(f"threads = {threads!r} is out of range: allowed [1, {numba.config.NUMBA_NUM_THREADS}]", "threads")
    threads = min(int(threads), numba.config.NUMBA_NUM_THREADS)
    numba.set_num_threads(threads)
    return threads


KERNELS = ("lanes", "scalar")
DEFAULT_LANE_WIDTH = 64


def run_batch(params: RollParams, q0, dq0, periods: int, numerics: Numerics = Numerics(),
              threads: int = 1, keep_periods: int = 0, kernel: str = "lanes",
              lane_width: int = DEFAULT_LANE_WIDTH, progress=None, native=None) -> BatchResult:
    """Integrate every (q0[i], dq0[i]) for ``periods`` forcing periods.

    ``native``, in place of ``q0``/``dq0`` (then both None): native states (n, 3) =
    (mode, x0, x1) to start from, e.g. an earlier run's :attr:`BatchResult.final_native`.
    Each run starts at forcing phase zero, so a run of P1 periods continued for P2
    more from its ``final_native`` is the run of P1 + P2 periods, step for step and
    bit for bit (the state carries the mode, and the forcing phase is all the time
    the step arithmetic uses), except that its ``tau_end`` counts from the
    continuation's start and a stick that spanned the start would be counted again
    in ``n_sticks`` (none can while the restoring moment R(q_i) < 0, q_i inside the
    vanishing-stability angle: at phase zero the forcing is zero and R pushes the
    ship off the barrier, which ends a stick).

    ``progress``, if given, is called with the number of trajectories finished
    after each chunk (the lane kernel then runs in about 100 chunks; every
    trajectory is independent, so the results are the same).

    The kernels take m N steps per period, m from the step guard
    (:meth:`roll.params.Numerics.refinement`; m = 1, the grid as asked, wherever
    T / N meets the natural-time-scale bound)."""
    if kernel not in KERNELS:
        raise ParameterError(f"kernel = {kernel!r} is not one of {KERNELS}", "kernel")
    check_periods("lane_width", lane_width, 1, 4096)
    periods = check_periods("periods", periods, 1)
    keep = check_periods("keep_periods", keep_periods, 0, periods + 1)
    p = kernel_params(params)
    if native is None:
        q0 = np.ascontiguousarray(q0, dtype=float).ravel()
        dq0 = np.ascontiguousarray(dq0, dtype=float).ravel()
        if q0.shape != dq0.shape:
            raise ParameterError("q0 and dq0 must have the same length", "q0")
        if q0.size and (np.any(q0 < params.qi) or np.any(q0 >= params.q_capsize)):
            raise ParameterError(f"q0 out of range: allowed [qi, q_capsize) = [{params.qi}, {params.q_capsize})", "q0")
        x_init = initial_states(params.model_id, q0, dq0, p)
    else:
        if q0 is not None or dq0 is not None:
            raise ParameterError("give q0 and dq0 or native, not both", "native")
        x_init = check_native(params, native)
    N = numerics.effective_steps(params)
    set_threads(threads)
    n = x_init.shape[0]
    status = np.zeros(n, np.int8)
    tau_end = np.zeros(n)
    n_imp = np.zeros(n, np.int64)
    n_stick = np.zeros(n, np.int64)
    final = np.full((n, 2), np.nan)
    final_native = np.full((n, 3), np.nan)
    strobe = np.full((n, keep, 2), np.nan)
    imp_window = np.zeros(n, np.int64)
    table = sine_table(N)
    t_kernel = time.perf_counter()
    if kernel == "scalar":
        _batch_kernel(params.model_id, p, x_init, periods * N, N, table,
                      numerics.max_events_per_step, keep, status, tau_end, n_imp, n_stick,
                      final, final_native, strobe, imp_window)
    elif n:
        step = n if progress is None else max(4 * threads * lane_width, -(-n // 100))
        for start in range(0, n, step):
            order = np.arange(start, min(start + step, n))
            n_blocks = max(1, min(4 * threads, -(-order.size // lane_width)))
            lanes_kernel(params.model_id, p, x_init, order, periods * N, N, table,
                         numerics.max_events_per_step, keep, lane_width, n_blocks,
                         status, tau_end, n_imp, n_stick, final, final_native, strobe,
                         imp_window, None)
            if progress is not None:
                progress(order.size)
    return BatchResult(status, tau_end, n_imp, n_stick, final, strobe, imp_window,
                       final_native, N, time.perf_counter() - t_kernel)


def check_native(params: RollParams, native) -> np.ndarray:
    """``native`` as a C-contiguous (n, 3) float array of native states (mode, x0,
    x1) of ``params``'s model, or one line naming what is wrong: a mode the model
    does not have or a non-finite coordinate."""
    x = np.ascontiguousarray(native, dtype=float)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ParameterError(f"native must have shape (n, 3) (mode, x0, x1), got {x.shape}",
                             "native")
    if not np.all(np.isfinite(x)):
        raise ParameterError("native holds a non-finite state (a trajectory that did not "
                             "complete has none to continue)", "native")
    modes = np.arange(len(mode_meanings(params.model)))
    if not np.all(np.isin(x[:, 0], modes)):
        raise ParameterError(f"native: mode out of range: allowed the integers [0, "
                             f"{modes[-1]}] of model {params.model}", "native")
    return x


# --------------------------------------------------------------------------- #
# Compile once before a workflow fans out (rule numba_kernels)
# --------------------------------------------------------------------------- #
def cache_stats() -> dict:
    """Per numba dispatcher of the imported ``roll`` modules that this process used:
    signatures loaded from the on-disk cache (``hits``) and compiled (``misses``)."""
    import sys  # noqa: PLC0415

    out = {}
    for name, mod in sorted(sys.modules.items()):
        if mod is None or not (name == "roll" or name.startswith("roll.")):
            continue
        for attr, obj in vars(mod).items():
            if isinstance(obj, numba.core.dispatcher.Dispatcher) and obj.__module__ == name:
                hits = sum(obj.stats.cache_hits.values())
                misses = sum(obj.stats.cache_misses.values())
                if hits or misses:
                    out[f"{name}.{attr}"] = {"hits": hits, "misses": misses}
    return out


def compile_lanes_kernel() -> dict:
    """Run the lane kernel on a tiny batch, so that it and every function it calls
    are compiled into (or found in) numba's on-disk cache, and say what happened.

    The workflow runs this once, first (rule numba_kernels): two sweep jobs that
    start together on an empty cache would otherwise both compile the kernel
    (about 20 s each on the 2-core test machine).  Nothing computed here is kept.
    Returns a JSON-ready record: cache directory, seconds, and per dispatcher the
    signatures loaded (hits) and compiled (misses)."""
    import time  # noqa: PLC0415

    t0 = time.perf_counter()
    p = RollParams(model="elastic", nu=0.88, a=0.1)
    run_batch(p, [p.qi + 0.05, 0.0], [0.0, 0.1], 2, Numerics(steps_per_period=16),
              keep_periods=1)
    return {"cache_dir": numba.config.CACHE_DIR,
            "seconds": round(time.perf_counter() - t0, 3), "dispatchers": cache_stats()}
