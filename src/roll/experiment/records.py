"""Reading a chapter-5 record: peaks, steady extremes, sticking, scalograms.

Records are the roll angle phi(t) and rate phi'(t) on the integrator's grid (from
:func:`roll.experiment.simulate.simulate` or a prediction dataset).  Between grid
points the motion is read from the cubic Hermite interpolant of (phi, phi'), as the
kernel locates its events: :func:`decay_peaks` (the positive maxima of a free decay)
and :func:`free_decay_identification` (eqs. 5.19-5.21 from two successive peaks),
:func:`steady_extremes` (maximum and minimum after the transient),
:func:`longest_stick` (the longest episode at rest of a prediction case),
:func:`scalogram` and :func:`morlet_periods` (Fig. 5.20's Morlet map, as MATLAB's
``cwt(x, 1:128, 'morl')`` and ``scal2frq``).  No simulation here.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import xarray as xr

from roll.experiment.theory import (
    damped_frequency,
    damping_ratio_exact,
    damping_ratio_log,
    undamped_frequency,
)
from roll.params import ParameterError, check_range

__all__ = [
    "decay_peaks",
    "free_decay_identification",
    "steady_extremes",
    "longest_stick",
    "scalogram",
    "morlet_periods",
]


def _hermite(t, phi, dphi, i):
    """Step h, ends g0, g1, start slope m0 (times h) and the cubic coefficients A, B of
    the Hermite interpolant g(s) = ((A s + B) s + m0) s + g0 of phi over [t_i, t_i+1]."""
    h = t[i + 1] - t[i]
    g0, g1, m0, m1 = phi[i], phi[i + 1], dphi[i] * h, dphi[i + 1] * h
    A = 2 * g0 + m0 - 2 * g1 + m1
    B = -3 * g0 - 2 * m0 + 3 * g1 - m1
    return h, g0, g1, m0, A, B


def decay_peaks(t: np.ndarray, phi: np.ndarray, dphi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Positive maxima of a record, each refined on the cubic Hermite of (phi, phi')
    over the step where phi' changes sign from + to -.  Returns (times, values)."""
    t, phi, dphi = (np.asarray(a, float) for a in (t, phi, dphi))
    times, values = [], []
    for i in np.nonzero((dphi[:-1] > 0.0) & (dphi[1:] <= 0.0))[0]:
        h, g0, g1, m0, A, B = _hermite(t, phi, dphi, i)
        roots = np.roots([3 * A, 2 * B, m0]) if abs(A) > 1e-300 else np.array([-m0 / (2 * B)])
        roots = [r.real for r in np.atleast_1d(roots) if abs(r.imag) < 1e-12 and -1e-9 <= r.real <= 1 + 1e-9]
        s = min(roots, key=lambda r: abs(r - 0.5)) if roots else (0.0 if g0 >= g1 else 1.0)
        val = ((A * s + B) * s + m0) * s + g0
        if val > 0.0:
            times.append(t[i] + s * h)
            values.append(val)
    return np.array(times), np.array(values)


def free_decay_identification(t, phi, dphi, cycle: int = 0) -> dict:
    """Eqs. 5.19-5.21 applied to a free-decay record from its successive positive
    peaks ``cycle`` and ``cycle + 1``: zeta (eq. 5.19 and the exact form), T_nd,
    omega_nd, omega_n.  Needs two positive peaks (raises ParameterError otherwise)."""
    tp, vp = decay_peaks(t, phi, dphi)
    if tp.size < cycle + 2:
        raise ParameterError(f"cycle = {cycle} is out of range: the record has {tp.size} "
                             "positive peaks, eqs. 5.19-5.20 need two successive ones",
                             key="cycle")
    z519 = damping_ratio_log(vp[cycle], vp[cycle + 1])
    zex = damping_ratio_exact(vp[cycle], vp[cycle + 1])
    T = tp[cycle + 1] - tp[cycle]
    wd = damped_frequency(T)
    return {"zeta_5_19": z519, "zeta_exact": zex, "T_nd": T, "omega_nd": wd,
            "omega_n_5_21": undamped_frequency(wd, z519), "peaks": vp, "peak_times": tp}


def _refine(t, phi, dphi, i, sign):
    """Extremum of the cubic Hermite over the step [i, i+1] where sign * phi' turns."""
    _, g0, _, m0, A, B = _hermite(t, phi, dphi, i)
    cands = [0.0, 1.0]
    qa, qb = 3 * A, 2 * B
    if abs(qa) > 1e-300:
        disc = qb * qb - 4 * qa * m0
        if disc >= 0:
            cands += [(-qb + s * math.sqrt(disc)) / (2 * qa) for s in (-1, 1)]
    elif qb != 0:
        cands.append(-m0 / qb)
    vals = [((A * s + B) * s + m0) * s + g0 for s in cands if 0.0 <= s <= 1.0]
    return max(vals) if sign > 0 else min(vals)


def steady_extremes(t, phi, dphi, t_min: float) -> tuple[float, float]:
    """(max, min) of phi over t >= t_min, refined between grid points on the cubic
    Hermite of (phi, phi'); NaN if the record is not finite there (capsize)."""
    t, phi, dphi = (np.asarray(a, float) for a in (t, phi, dphi))
    keep = t >= t_min - 1e-12
    t, phi, dphi = t[keep], phi[keep], dphi[keep]
    if t.size < 2 or not np.all(np.isfinite(phi)):
        return math.nan, math.nan
    hi, lo = float(phi.max()), float(phi.min())
    for i in np.nonzero((dphi[:-1] > 0) & (dphi[1:] <= 0))[0]:
        hi = max(hi, _refine(t, phi, dphi, i, +1))
    for i in np.nonzero((dphi[:-1] < 0) & (dphi[1:] >= 0))[0]:
        lo = min(lo, _refine(t, phi, dphi, i, -1))
    return hi, lo


def scalogram(t, phi, dt: float = 0.02, scales: Sequence[int] = (1, 128)
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Morlet scalogram of a record resampled at ``dt`` (s) on integer scales
    ``scales[0] .. scales[1]`` (MATLAB ``cwt(x, 1:128, 'morl')``: scale in samples).

    The record is resampled by linear interpolation and its mean removed.  Returns
    (time, scales, pseudo-period in s of each scale, |coefficients|)."""
    from roll.analysis.spectra import morlet_scalogram  # noqa: PLC0415 - keeps pywt optional here

    check_range("dt", dt, 0.0, 10.0, lo_open=True)
    s0, s1 = int(scales[0]), int(scales[1])
    if not 1 <= s0 < s1 <= 4096:
        raise ParameterError(f"scales = {list(scales)!r} is out of range: need 1 <= first < "
                             "last <= 4096", key="scales")
    t = np.asarray(t, float)
    phi = np.asarray(phi, float)
    tr = np.arange(t[0], t[-1] + 1e-12, dt)
    x = np.interp(tr, t, phi)
    x = x - x.mean()
    sc = np.arange(s0, s1 + 1)
    omega, mag = morlet_scalogram(x, dt, scales=sc)
    return tr, sc, 2.0 * np.pi / omega, mag


def morlet_periods(scales, dt: float) -> np.ndarray:
    """Quasi-period (s) of Morlet scales in samples at sampling interval ``dt``:
    scale dt / F_c with the Morlet centre frequency F_c (MATLAB ``scal2frq``)."""
    import pywt  # noqa: PLC0415

    check_range("dt", dt, 0.0, 10.0, lo_open=True)
    sc = np.asarray(scales, dtype=float)
    return dt / pywt.scale2frequency("morl", sc)


def longest_stick(ds: xr.Dataset, case: int, steady: bool = True
                  ) -> tuple[float, float, float, int]:
    """(start, end, angle, on_barrier) of the longest sticking episode of a case of
    a prediction dataset, in the steady window (or the whole record); NaNs if none."""
    t0 = ds["stick_start"].values[case]
    t1 = ds["stick_end"].values[case]
    t1 = np.where(np.isnan(t1) & np.isfinite(t0), float(ds["t_end"].values[case]), t1)
    ok = np.isfinite(t0) & (t0 >= (ds.attrs["t_steady"] if steady else -1.0))
    if not ok.any():
        return math.nan, math.nan, math.nan, 0
    dur = np.where(ok, t1 - t0, -1.0)
    j = int(np.argmax(dur))
    return (float(t0[j]), float(t1[j]), float(ds["stick_angle"].values[case, j]),
            int(ds["stick_on_barrier"].values[case, j]))
