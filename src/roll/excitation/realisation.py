"""Realisations of the irregular-sea moment F(tau): random-phase superposition on the
frequency grid of one record.

    F_i(tau) = sum_k amp_k cos(nu_k tau + phase_k),   nu_k = k dnu,  dnu = 2 pi / T_rec,

for trajectory i, over the bins k whose frequency lies in the spectrum's band
[nu_lo, nu_hi], amp_k = sqrt(2 S_F(nu_k) dnu), phase_k uniform in [0, 2 pi) from
trajectory i's sea stream (:mod:`roll.excitation.seeding`), so a trajectory's forcing is
the same whatever batch, chunk, lane or thread computes it.  F is periodic with the
record length T_rec = M h / 2, and T_rec is at least the exposure (M >= 2 n_steps + 1
half-steps), so the record never repeats inside a run; T_rec is also long enough for at
least ``n_components`` bins in the band (:func:`record_length`).

The kernels take F on the half-step grid tau_j = j h / 2, j = 0 .. M - 1, h = T_ref / N,
T_ref = 2 pi / nu_p: one whole period of the record per trajectory
(:func:`forcing_table`), one inverse real FFT of length M (exact to rounding: it is the
same sum).  Inside a step at an event the kernels interpolate the table with the
11-point Lagrange stencil of :func:`interpolate_table` (nodes 2n - 4 .. 2n + 6 around
step n, taken modulo M: the record is periodic) within :func:`interpolation_bound`;
:func:`forcing_at` is the exact sum, the reference.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy import fft as sfft

from roll.excitation.seeding import check_seed, check_trajectories, trajectory_rng
from roll.excitation.spectrum import ForcingSpectrum
from roll.params import ParameterError, check_range

__all__ = [
    "Components",
    "components",
    "forcing_at",
    "step_size",
    "record_length",
    "realise",
    "forcing_table",
    "iter_forcing_tables",
    "interpolate_table",
    "derivative_bound",
    "interpolation_bound",
]

K_RANGE = (8, 65536)


class Components(NamedTuple):
    """The K components of one or more realisations: frequencies ``nu``, amplitudes
    ``amp`` and phases ``phase`` (shape (K,) for one trajectory, (n, K) for n)."""

    nu: np.ndarray
    amp: np.ndarray
    phase: np.ndarray


def _check_spectrum(spectrum):
    if not isinstance(spectrum, ForcingSpectrum):
        raise ParameterError(f"spectrum must be a ForcingSpectrum, got {type(spectrum).__name__}",
                             "spectrum")


def step_size(nu_p: float, steps_per_period: int) -> float:
    """h = T_ref / N with T_ref = 2 pi / nu_p; N in [8, 4096]."""
    check_range("nu_p", nu_p, 0.0, 100.0, lo_open=True)
    n = check_range("steps_per_period", steps_per_period, 8, 4096, integer=True)
    return 2.0 * math.pi / nu_p / n


def record_length(spectrum: ForcingSpectrum, n_periods: float = 0.0,
                  steps_per_period: int = 128, n_components: int = 256) -> int:
    """M, the record's length in half-steps h / 2: the least fast FFT length (scipy's
    next_fast_len) with M >= 2 n_steps + 1 (n_steps = n_periods N) and at least
    ``n_components`` (8 .. 65536) bins k dnu in the band, dnu = 2 pi / (M h / 2)."""
    _check_spectrum(spectrum)
    k = check_range("n_components", n_components, *K_RANGE, integer=True)
    check_range("n_periods", n_periods, 0.0, 1e6)
    delta = 0.5 * step_size(spectrum.nu_p, steps_per_period)
    lo, hi = spectrum.band
    n_steps = int(round(n_periods * steps_per_period))
    m = max(2 * n_steps + 1, int(math.ceil(2.0 * math.pi * (k + 1) / ((hi - lo) * delta))))
    return int(sfft.next_fast_len(m, real=True))


def _bins(spectrum, m, delta):
    lo, hi = spectrum.band
    dnu = 2.0 * math.pi / (m * delta)
    return np.arange(int(math.ceil(lo / dnu)), int(math.floor(hi / dnu)) + 1), dnu


def components(spectrum: ForcingSpectrum, seed: int, trajectories=1,
               n_components: int = 256, n_periods: float = 0.0,
               steps_per_period: int = 128) -> Components:
    """The components of the given trajectories (a count n: 0 .. n-1, or indices) on
    the record of :func:`record_length` (``n_periods`` 0: the shortest record with
    ``n_components`` bins), arrays of shape (n, K); ``seed`` an integer."""
    _check_spectrum(spectrum)
    seed = check_seed(seed)
    idx = check_trajectories(trajectories)
    m = record_length(spectrum, n_periods, steps_per_period, n_components)
    k, dnu = _bins(spectrum, m, 0.5 * step_size(spectrum.nu_p, steps_per_period))
    nu = np.broadcast_to(k * dnu, (idx.size, k.size)).copy()
    phase = np.empty((idx.size, k.size))
    for row, i in enumerate(idx):
        phase[row] = 2.0 * math.pi * trajectory_rng(seed, int(i), "sea").random(k.size)
    amp = np.sqrt(2.0 * spectrum.density(nu) * dnu)
    return Components(nu, amp, phase)


def forcing_at(comp: Components, tau) -> np.ndarray:
    """The exact sum F(tau) of one trajectory's components (1-d ``comp``) at the
    times ``tau`` (any shape); K cosines per time."""
    nu, amp, phase = (np.asarray(a, dtype=float) for a in comp)
    if nu.ndim != 1:
        raise ParameterError("comp must hold one trajectory's components (1-d arrays), "
                             f"got shape {nu.shape}", "comp")
    tau = np.asarray(tau, dtype=float)
    flat = tau.reshape(-1)
    out = np.empty(flat.size)
    for s in range(0, flat.size, 4096):
        t = flat[s:s + 4096]
        out[s:s + 4096] = np.cos(np.multiply.outer(t, nu) + phase) @ amp
    return out.reshape(tau.shape)


def _table_args(spectrum, n_periods, steps_per_period, n_components):
    _check_spectrum(spectrum)
    check_range("n_periods", n_periods, 0.0, 1e6, lo_open=True)
    n_steps = int(round(n_periods * steps_per_period))
    if n_steps < 1:
        raise ParameterError(f"n_periods = {n_periods!r} gives no step: allowed "
                             f"[{1.0 / steps_per_period}, 1e6]", "n_periods")
    return record_length(spectrum, n_periods, steps_per_period, n_components)


def _table_rows(spectrum, seed, idx, m, n_periods, steps_per_period, n_components, workers):
    """(components, table) of the trajectories ``idx`` on the record of length m."""
    comp = components(spectrum, seed, idx, n_components, n_periods, steps_per_period)
    delta = 0.5 * step_size(spectrum.nu_p, steps_per_period)
    k, _ = _bins(spectrum, m, delta)
    out = np.empty((idx.size, m))
    for s in range(0, idx.size, 64):  # bounded complex work array
        x = np.zeros((min(64, idx.size - s), m // 2 + 1), complex)
        x[:, k] = (0.5 * m) * comp.amp[s:s + 64] * np.exp(1j * comp.phase[s:s + 64])
        out[s:s + 64] = sfft.irfft(x, n=m, axis=1, workers=workers)
    return comp, out


def realise(spectrum: ForcingSpectrum, seed: int, trajectories, n_periods: float,
            steps_per_period: int = 128, n_components: int = 256,
            workers: int = 1) -> tuple[Components, np.ndarray]:
    """The components (:func:`components` of the run's record) and the table
    (:func:`forcing_table`) of the given trajectories from one set of draws."""
    m = _table_args(spectrum, n_periods, steps_per_period, n_components)
    return _table_rows(spectrum, check_seed(seed), check_trajectories(trajectories), m,
                       n_periods, steps_per_period, n_components, workers)


def forcing_table(spectrum: ForcingSpectrum, seed: int, trajectories, n_periods: float,
                  steps_per_period: int = 128, n_components: int = 256,
                  workers: int = 1) -> np.ndarray:
    """F on the half-step grid tau_j = j h / 2, j = 0 .. M - 1 (h = :func:`step_size`,
    M = :func:`record_length` >= 2 n_steps + 1, n_steps = n_periods N), one whole period
    of the record per trajectory: shape (n, M), by inverse real FFTs on ``workers``
    threads.  Use :func:`iter_forcing_tables` to bound the memory of many trajectories."""
    return realise(spectrum, seed, trajectories, n_periods, steps_per_period, n_components,
                   workers)[1]


def iter_forcing_tables(spectrum: ForcingSpectrum, seed: int, trajectories, n_periods: float,
                        steps_per_period: int = 128, n_components: int = 256,
                        chunk: int = 64, workers: int = 1):
    """Yield (indices, table) for the trajectories in chunks of ``chunk`` (1 .. 1e5):
    the memory held is chunk x M floats; rows equal :func:`forcing_table`'s."""
    idx = check_trajectories(trajectories)
    chunk = check_range("chunk", chunk, 1, 100000, integer=True)
    m = _table_args(spectrum, n_periods, steps_per_period, n_components)
    seed = check_seed(seed)
    for s in range(0, idx.size, chunk):
        part = idx[s:s + chunk]
        yield part, _table_rows(spectrum, seed, part, m, n_periods, steps_per_period,
                                n_components, workers)[1]


#: The in-step stencil: nodes 2n + STENCIL (half-steps) around step n = [2n, 2n + 2].
STENCIL = np.arange(-4, 7)
#: max over u in [0, 2] of |prod_i (u - STENCIL_i)|: the node polynomial inside the step.
_U = np.linspace(0.0, 2.0, 20001)
NODE_POLY_MAX = float(np.max(np.abs(np.prod(_U[:, None] - STENCIL[None, :], axis=1))))
#: barycentric weights 1 / prod_{m != i} (i - m) of the stencil
BARYCENTRIC = np.array([1.0 / np.prod([float(i - m) for m in STENCIL if m != i])
                        for i in STENCIL])


def interpolate_table(table_row, h: float, tau) -> np.ndarray:
    """The kernels' in-step value: 11-point Lagrange interpolation (barycentric form)
    of one periodic table row (spacing h / 2, length M) at ``tau`` in [0, (M - 1) h / 2],
    the nodes 2n - 4 .. 2n + 6 of the step n holding tau taken modulo M.  Error <=
    :func:`interpolation_bound`."""
    row = np.asarray(table_row, dtype=float)
    if row.ndim != 1 or row.size < STENCIL.size:
        raise ParameterError(f"table_row must be one table row of >= {STENCIL.size} values",
                             "table_row")
    check_range("h", h, 0.0, None, lo_open=True)
    delta = 0.5 * h
    tau = np.asarray(tau, dtype=float)
    if np.any(tau < 0) or np.any(tau > (row.size - 1) * delta * (1 + 1e-12)):
        raise ParameterError(f"tau out of range: allowed [0, {(row.size - 1) * delta}]", "tau")
    s = tau / delta
    j = 2 * np.floor(s / 2.0).astype(np.int64)
    u = s - j
    f = row[(j[..., None] + STENCIL) % row.size]
    d = u[..., None] - STENCIL
    on = d == 0.0
    t = BARYCENTRIC / np.where(on, 1.0, d)
    val = np.sum(t * f, axis=-1) / np.sum(t, axis=-1)
    return np.where(on.any(axis=-1), np.sum(np.where(on, f, 0.0), axis=-1), val)


def derivative_bound(comp: Components, order: int = 4):
    """sum_k amp_k nu_k^order >= max |F^(order)(tau)| (order 0 .. 16): a float for one
    trajectory's components, an array (one per row) for (n, K) components."""
    order = check_range("order", order, 0, 16, integer=True)
    val = np.sum(np.asarray(comp.amp) * np.asarray(comp.nu) ** order, axis=-1)
    return float(val) if np.ndim(val) == 0 else val


def interpolation_bound(nu, amp, h: float):
    """Bound on the in-step interpolation error of :func:`interpolate_table` for
    components ``nu``, ``amp`` ((K,) or (n, K)): NODE_POLY_MAX (h / 2)^11 / 11!
    max|F^(11)|, max|F^(11)| <= sum_k amp_k nu_k^11 (a float, or one per row)."""
    check_range("h", h, 0.0, None, lo_open=True)
    d = STENCIL.size
    return NODE_POLY_MAX * (0.5 * h) ** d / math.factorial(d) * derivative_bound(
        Components(np.abs(np.asarray(nu, dtype=float)), np.abs(np.asarray(amp, dtype=float)),
                   None), d)
