"""Realisations of the irregular-sea moment F(tau): random-phase superposition.

    F_i(tau) = sum_k amp_k cos(nu_k tau + phase_k),   k = 0 .. K-1,

for trajectory i: the band [nu_lo, nu_hi] of the spectrum split into K equal bins of
width dnu, nu_k = nu_lo + (k + u_k) dnu with u_k uniform in [0, 1) (the jitter: the
record has no common period, so it does not repeat), amp_k = sqrt(2 S_F(nu_k) dnu),
phase_k uniform in [0, 2 pi).  The draws (K jitters, then K phases) come from
trajectory i's sea stream (:mod:`roll.excitation.seeding`), so a trajectory's forcing
is the same whatever batch, chunk, lane or thread computes it.

The kernels take F on the half-step grid tau_j = j h / 2, j = 0 .. 2 n_steps, with
h = T_ref / N, T_ref = 2 pi / nu_p (:func:`forcing_table`, computed blockwise as a
complex matrix product, exact to rounding); inside a step at an event F is the exact
sum (:func:`forcing_at`) or the 4-point Lagrange interpolant of the table
(:func:`interpolate_table`) with the bound :func:`interpolation_bound`.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from roll.excitation.seeding import check_seed, check_trajectories, trajectory_rng
from roll.excitation.spectrum import ForcingSpectrum
from roll.params import ParameterError, check_range

__all__ = [
    "Components",
    "components",
    "forcing_at",
    "step_size",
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


def components(spectrum: ForcingSpectrum, seed: int, trajectories=1,
               n_components: int = 256) -> Components:
    """The components of the given trajectories (a count n: 0 .. n-1, or indices),
    arrays of shape (n, K); ``n_components`` K in [8, 65536], ``seed`` an integer."""
    _check_spectrum(spectrum)
    seed = check_seed(seed)
    idx = check_trajectories(trajectories)
    k = check_range("n_components", n_components, *K_RANGE, integer=True)
    lo, hi = spectrum.band
    dnu = (hi - lo) / k
    base = lo + dnu * np.arange(k)
    nu = np.empty((idx.size, k))
    phase = np.empty((idx.size, k))
    for row, i in enumerate(idx):
        rng = trajectory_rng(seed, int(i), "sea")
        nu[row] = base + dnu * rng.random(k)
        phase[row] = 2.0 * math.pi * rng.random(k)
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


def step_size(nu_p: float, steps_per_period: int) -> float:
    """h = T_ref / N with T_ref = 2 pi / nu_p; N in [8, 4096]."""
    check_range("nu_p", nu_p, 0.0, 100.0, lo_open=True)
    n = check_range("steps_per_period", steps_per_period, 8, 4096, integer=True)
    return 2.0 * math.pi / nu_p / n


def _table_rows(comp: Components, n_values: int, delta: float, block: int) -> np.ndarray:
    """Table rows of (n, K) components: F at tau_j = j delta, j < n_values, as
    Re(E @ C) per trajectory with E[r, k] = exp(i nu_k r delta) and
    C[k, b] = amp_k exp(i (phase_k + nu_k b block delta))."""
    nb = -(-n_values // block)
    r = np.arange(block) * delta
    tb = (np.arange(nb) * block) * delta
    out = np.empty((comp.nu.shape[0], nb * block))
    for row in range(comp.nu.shape[0]):
        nu, amp, ph = comp.nu[row], comp.amp[row], comp.phase[row]
        e = np.exp(1j * np.multiply.outer(r, nu))
        c = amp[:, None] * np.exp(1j * (np.multiply.outer(nu, tb) + ph[:, None]))
        out[row] = (e @ c).real.T.reshape(-1)
    return out[:, :n_values]


def _table_args(spectrum, n_periods, steps_per_period, block):
    _check_spectrum(spectrum)
    check_range("n_periods", n_periods, 0.0, 1e6, lo_open=True)
    h = step_size(spectrum.nu_p, steps_per_period)
    n_steps = int(round(n_periods * steps_per_period))
    if n_steps < 1:
        raise ParameterError(f"n_periods = {n_periods!r} gives no step: allowed "
                             f"[{1.0 / steps_per_period}, 1e6]", "n_periods")
    check_range("block", block, 16, 8192, integer=True)
    return h, n_steps


def forcing_table(spectrum: ForcingSpectrum, seed: int, trajectories, n_periods: float,
                  steps_per_period: int = 128, n_components: int = 256,
                  block: int = 256) -> np.ndarray:
    """F on the half-step grid tau_j = j h / 2, j = 0 .. 2 n_steps (n_steps =
    n_periods N, h = :func:`step_size`) for the given trajectories: shape
    (n, 2 n_steps + 1).  ``block`` (16 .. 8192) sets the matrix-product block; use
    :func:`iter_forcing_tables` to bound the memory of many trajectories."""
    h, n_steps = _table_args(spectrum, n_periods, steps_per_period, block)
    comp = components(spectrum, seed, trajectories, n_components)
    return _table_rows(comp, 2 * n_steps + 1, 0.5 * h, block)


def iter_forcing_tables(spectrum: ForcingSpectrum, seed: int, trajectories, n_periods: float,
                        steps_per_period: int = 128, n_components: int = 256,
                        chunk: int = 64, block: int = 256):
    """Yield (indices, table) for the trajectories in chunks of ``chunk`` (1 .. 1e5):
    the memory held is chunk x (2 n_steps + 1) floats; rows equal :func:`forcing_table`'s."""
    idx = check_trajectories(trajectories)
    chunk = check_range("chunk", chunk, 1, 100000, integer=True)
    h, n_steps = _table_args(spectrum, n_periods, steps_per_period, block)
    for s in range(0, idx.size, chunk):
        part = idx[s:s + chunk]
        comp = components(spectrum, seed, part, n_components)
        yield part, _table_rows(comp, 2 * n_steps + 1, 0.5 * h, block)


def interpolate_table(table_row, h: float, tau) -> np.ndarray:
    """4-point Lagrange interpolation of one trajectory's table (spacing h / 2) at
    ``tau``: nodes j0 - 1 .. j0 + 2 around tau (j0 = floor(2 tau / h), clamped at the
    ends).  Error <= :func:`interpolation_bound` inside the table."""
    row = np.asarray(table_row, dtype=float)
    if row.ndim != 1 or row.size < 4:
        raise ParameterError("table_row must be one table row of >= 4 values", "table_row")
    check_range("h", h, 0.0, None, lo_open=True)
    delta = 0.5 * h
    tau = np.asarray(tau, dtype=float)
    if np.any(tau < 0) or np.any(tau > (row.size - 1) * delta * (1 + 1e-12)):
        raise ParameterError(f"tau out of range: allowed [0, {(row.size - 1) * delta}]", "tau")
    s = tau / delta
    j0 = np.clip(np.floor(s).astype(np.int64), 1, row.size - 3)
    u = s - j0
    w = (-u * (u - 1) * (u - 2) / 6.0, (u + 1) * (u - 1) * (u - 2) / 2.0,
         -(u + 1) * u * (u - 2) / 2.0, (u + 1) * u * (u - 1) / 6.0)
    return sum(wi * row[j0 + d] for wi, d in zip(w, (-1, 0, 1, 2)))


def derivative_bound(comp: Components, order: int = 4) -> float:
    """sum_k amp_k nu_k^order >= max |F^(order)(tau)| of one trajectory (order 0 .. 8)."""
    order = check_range("order", order, 0, 8, integer=True)
    return float(np.sum(np.asarray(comp.amp) * np.asarray(comp.nu) ** order))


def interpolation_bound(comp: Components, h: float) -> float:
    """Bound on the 4-point Lagrange error between the two middle nodes (spacing
    delta = h / 2): max|(u+1) u (u-1) (u-2)| / 4! delta^4 max|F''''| = (3/128) delta^4
    max|F''''|, with max|F''''| <= :func:`derivative_bound`."""
    check_range("h", h, 0.0, None, lo_open=True)
    return 3.0 / 128.0 * (0.5 * h) ** 4 * derivative_bound(comp, 4)
