"""Spectral analysis of roll time histories (thesis FFT figures, wavelet maps).

Time in :mod:`roll` is the nondimensional ``tau = omega_n t``, so an angular
frequency measured in radians per unit ``tau`` *is* the frequency ratio
``omega / omega_n`` on the abscissa of the thesis FFT plots (Figs. 3.6, 3.12,
3.18).  Both functions therefore return angular frequencies (``2 pi f``).

The transforms themselves are :func:`numpy.fft.rfft` and :func:`pywt.cwt`;
this module only adds windowing, detrending and amplitude normalisation.
"""
from __future__ import annotations

import numpy as np

__all__ = ["amplitude_spectrum", "morlet_scalogram"]


def _as_series(x, dt: float) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if x.ndim != 1:
        raise ValueError(f"expected a 1-D series, got shape {x.shape}")
    if x.size < 2:
        raise ValueError("need at least two samples")
    if not np.all(np.isfinite(x)):
        raise ValueError("series contains NaN or inf; pass the finite part only")
    if not (np.isfinite(dt) and dt > 0):
        raise ValueError(f"dt must be a positive number, got {dt!r}")
    return x


def _scipy_signal():
    import scipy.signal  # here, not at module level: its import costs ~0.6 s

    return scipy.signal


def amplitude_spectrum(x, dt: float, window: str | None = "hann",
                       detrend: bool | str = True) -> tuple[np.ndarray, np.ndarray]:
    """One-sided FFT amplitude spectrum of a uniformly sampled series.

    Parameters
    ----------
    x
        Samples ``x[k] = x(k dt)``.
    dt
        Sampling interval (units of time, e.g. nondimensional ``tau``).
    window
        Any window name understood by :func:`scipy.signal.get_window`
        (periodic form), or ``None`` / ``"boxcar"`` for none.
    detrend
        ``True`` or ``"constant"`` removes the mean, ``"linear"`` a least-squares
        line, ``False`` nothing.

    Returns
    -------
    omega, amplitude
        Angular frequencies ``2 pi k / (N dt)`` (rad per unit time) and the
        amplitude at each.  The amplitude is corrected for the window's coherent
        gain and doubled for the one-sided spectrum (except at 0 and Nyquist),
        so ``A sin(w t)`` sampled over an integer number of periods gives a peak
        of height ``A`` at ``omega = w``.
    """
    x = _as_series(x, dt)
    n = x.size
    if detrend is True:
        detrend = "constant"
    if detrend == "constant":
        x = x - np.mean(x)  # what scipy.signal.detrend(type="constant") computes
    elif detrend:
        x = _scipy_signal().detrend(x, type=detrend)
    if window in (None, "boxcar", "rect", "rectangular"):
        w = np.ones(n)
    elif window == "hann":
        # The periodic Hann window of scipy.signal.get_window("hann", n) (equal to
        # within 1 ulp); numpy's spares the FFT figures scipy.signal's import.
        w = np.hanning(n + 1)[:-1]
    else:
        w = _scipy_signal().get_window(window, n, fftbins=True)
    spectrum = np.fft.rfft(x * w)
    amplitude = np.abs(spectrum) / w.sum()
    amplitude[1:] *= 2.0
    if n % 2 == 0:
        amplitude[-1] /= 2.0  # the Nyquist bin has no negative-frequency twin
    omega = 2.0 * np.pi * np.fft.rfftfreq(n, d=dt)
    return omega, amplitude


def morlet_scalogram(x, dt: float, scales=np.arange(1, 129), wavelet: str = "morl",
                     method: str = "conv") -> tuple[np.ndarray, np.ndarray]:
    """Continuous wavelet transform magnitude of a uniformly sampled series.

    Parameters
    ----------
    x, dt
        Series and sampling interval.
    scales
        Wavelet scales (in samples), passed to :func:`pywt.cwt`.
    wavelet
        Continuous wavelet name (default real Morlet ``"morl"``).
    method
        ``"conv"`` or ``"fft"``, passed to :func:`pywt.cwt` (``"fft"`` is faster
        for long records).

    Returns
    -------
    omega, magnitude
        Angular frequency of each scale (rad per unit time, shape
        ``(len(scales),)``) and ``|coefficients|`` of shape ``(len(scales), N)``.
    """
    import pywt  # imported on use, like scipy.signal above

    x = _as_series(x, dt)
    scales = np.asarray(scales, dtype=float)
    coefs, freqs = pywt.cwt(x, scales, wavelet, sampling_period=dt, method=method)
    return 2.0 * np.pi * np.asarray(freqs), np.abs(coefs)
