"""Tests of the energy and its error measures (thesis eqs. 4.32-4.34, roll.eqdamp.errors):
hand values, the sqrt(n_max) growth of eq. 4.34 as printed (docs/errata.md entry 14),
the sampling of the dense grid and the two windows."""
from __future__ import annotations

import math

import numpy as np
import pytest

from roll import physics
from roll.eqdamp import errors as Q
from roll.params import ParameterError


# --------------------------------------------------------------------------- #
# Energy (eq. 4.32) and error (eqs. 4.33-4.34)
# --------------------------------------------------------------------------- #
def test_energy_hand_value():
    # 0.2^2/2 + 0.5^2/2 (1 - 1.1 * 0.25 / 2 + 0.1 * 0.0625 / 3) = 0.02 + 0.125 * 0.86458333
    assert Q.energy(0.5, 0.2) == pytest.approx(0.128072916667, rel=1e-11)
    assert Q.energy(0.0, 0.0) == 0.0
    # equals V(q) + q'^2/2 of roll.physics, and the grazing energy V(q_i) at rest on the barrier
    q = np.linspace(-0.9, 0.9, 7)
    np.testing.assert_allclose(Q.energy(q, 0.3 * q), physics.energy(q, 0.3 * q), rtol=1e-14)
    assert Q.energy(-0.4, 0.0) == pytest.approx(0.0730283, abs=1e-7)


def test_error_functions_hand_values():
    E_ref, E_test = [1.0, 2.0, 3.0, 4.0], [1.0, 2.0, 3.0, 2.0]
    assert Q.rms(E_ref) == pytest.approx(math.sqrt(7.5), rel=1e-14)  # sqrt(30 / 4)
    # printed: sqrt(0 + 0 + 0 + 4) / sqrt(7.5); relative RMS: sqrt(4 / 4) / sqrt(7.5)
    assert Q.error_printed(E_ref, E_test) == pytest.approx(0.7302967433, rel=1e-10)
    assert Q.error_relative_rms(E_ref, E_test) == pytest.approx(0.3651483717, rel=1e-10)
    assert Q.error_printed(E_ref, E_ref) == 0.0
    assert math.isnan(Q.error_relative_rms([1.0, np.nan], [1.0, 1.0]))


def test_printed_error_grows_like_sqrt_nmax():
    rng = np.random.default_rng(1)
    E_ref = 0.05 + 0.01 * rng.random(400)
    E_test = E_ref * (1 + 0.02 * rng.standard_normal(400))
    assert Q.error_printed(E_ref, E_test) == pytest.approx(
        math.sqrt(400) * Q.error_relative_rms(E_ref, E_test), rel=1e-12)


def test_error_input_checks():
    with pytest.raises(ParameterError, match="E_ref"):
        Q.error_printed([], [])
    with pytest.raises(ParameterError, match="E_test"):
        Q.error_relative_rms([1.0, 2.0], [1.0])


def test_sample_indices():
    idx = Q.sample_indices(128, 32, 3)
    assert idx.size == 96 and idx[0] == 4 and idx[-1] == 384  # tau_i = i T / 32, i = 1..96
    steady = Q.sample_indices(128, 32, 3, start_period=1)
    assert steady[0] == 132 and steady.size == 64  # i = 33 .. 96
    assert Q.sample_indices(64, 1, 5).tolist() == [64, 128, 192, 256, 320]
    with pytest.raises(ParameterError) as info:
        Q.sample_indices(128, 48, 3)
    assert info.value.key == "n_per_period" and "divisors of 128" in str(info.value)


def test_record_errors_windows():
    N, P, tr = 8, 4, 2
    tau = np.arange(P * N + 1)
    E_ref = np.ones(tau.size)
    E_test = np.where(tau > tr * N, 0.5, 1.0)  # differs only in the steady state
    out = Q.record_errors(E_ref, E_test, N, 2, P, tr)
    # whole record: 8 samples, 4 of them off by 0.5; steady state: 4 samples, all off
    assert out["rms_whole"] == pytest.approx(math.sqrt(4 * 0.25 / 8), rel=1e-14)
    assert out["rms_steady"] == pytest.approx(0.5, rel=1e-14)
    assert out["printed_whole"] == pytest.approx(1.0, rel=1e-14)  # sqrt(4 x 0.25) / 1
    assert out["printed_steady"] == pytest.approx(1.0, rel=1e-14)
