"""Tests for roll.analysis.spectra: FFT amplitude normalisation and Morlet scalogram shapes."""
from __future__ import annotations

import numpy as np
import pytest

from roll.analysis.spectra import amplitude_spectrum, morlet_scalogram

OMEGA0 = 0.88
AMP = 0.3


def _sine(periods=50, per_period=64, offset=0.0):
    period = 2 * np.pi / OMEGA0
    dt = period / per_period
    t = np.arange(periods * per_period) * dt
    return t, AMP * np.sin(OMEGA0 * t) + offset, dt


@pytest.mark.parametrize("window", ["hann", None, "hamming"])
def test_sinusoid_peak_frequency_and_amplitude(window):
    t, x, dt = _sine(offset=0.05)
    omega, amp = amplitude_spectrum(x, dt, window=window)
    assert omega.shape == amp.shape == (t.size // 2 + 1,)
    k = int(np.argmax(amp))
    bin_width = 2 * np.pi / (t.size * dt)
    assert omega[1] == pytest.approx(bin_width, rel=1e-12)
    assert abs(omega[k] - OMEGA0) <= bin_width
    assert amp[k] == pytest.approx(AMP, rel=0.02)
    assert amp[0] < 1e-12  # mean removed by detrend


def test_non_integer_periods_still_within_tolerance_of_peak():
    dt = 0.05
    t = np.arange(4000) * dt  # not an integer number of periods
    omega, amp = amplitude_spectrum(AMP * np.sin(OMEGA0 * t), dt)
    k = int(np.argmax(amp))
    assert abs(omega[k] - OMEGA0) <= omega[1]
    assert 0.8 * AMP < amp[k] <= 1.001 * AMP  # Hann scalloping loss is < 16 %


def test_detrend_options():
    t, x, dt = _sine()
    _, a_const = amplitude_spectrum(x + 1.0, dt, detrend=True)
    _, a_none = amplitude_spectrum(x + 1.0, dt, detrend=False)
    _, a_lin = amplitude_spectrum(x + 1.0 + 0.01 * t, dt, detrend="linear")
    assert a_none[0] == pytest.approx(1.0, rel=1e-9)
    assert a_const[0] < 1e-12
    assert np.max(a_lin) == pytest.approx(AMP, rel=0.02)


@pytest.mark.parametrize("n", [7, 8, 1000, 4097])
def test_hann_and_mean_removal_agree_with_scipy_signal(n):
    """The numpy Hann window and mean removal (no scipy.signal import) give the
    spectrum scipy.signal.get_window("hann") / detrend("constant") give."""
    import scipy.signal

    x = np.sin(0.37 * np.arange(n)) + 0.2
    _, amp = amplitude_spectrum(x, 0.1)
    w = scipy.signal.get_window("hann", n, fftbins=True)
    ref = np.abs(np.fft.rfft(scipy.signal.detrend(x, type="constant") * w)) / w.sum()
    ref[1:] *= 2.0
    if n % 2 == 0:
        ref[-1] /= 2.0
    np.testing.assert_allclose(amp, ref, rtol=1e-12, atol=1e-15)


def test_rejects_bad_input():
    with pytest.raises(ValueError):
        amplitude_spectrum(np.array([0.0, np.nan, 1.0]), 0.1)
    with pytest.raises(ValueError):
        amplitude_spectrum(np.zeros((3, 3)), 0.1)
    with pytest.raises(ValueError):
        amplitude_spectrum(np.zeros(8), 0.0)


def test_morlet_scalogram_shapes_and_peak():
    t, x, dt = _sine(periods=20, per_period=32)
    omega, mag = morlet_scalogram(x, dt)
    assert mag.shape == (128, t.size)
    assert omega.shape == (128,)
    assert np.all(mag >= 0)
    assert np.all(np.diff(omega) < 0)  # larger scale -> lower frequency
    # the scale with the largest mean response is near the signal frequency
    k = int(np.argmax(mag[:, t.size // 4: 3 * t.size // 4].mean(axis=1)))
    assert omega[k] == pytest.approx(OMEGA0, rel=0.1)
    om2, mag2 = morlet_scalogram(x, dt, scales=np.arange(1, 17), method="fft")
    assert mag2.shape == (16, t.size) and om2.shape == (16,)
