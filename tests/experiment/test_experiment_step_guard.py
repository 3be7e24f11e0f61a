"""The chapter-5 step guard (issue 16): the RK4 step of eq. 5.12 is bounded by the
natural time scale 2 pi / rho as well as by the wave period; a low-frequency wave
is refined by an integer factor (the output grid unchanged) and agrees with a much
finer run; the configured runs are untouched (m = 1)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from roll.experiment.kernel import integrate
from roll.experiment.model import ExperimentParams, WaveExcitation
from roll.experiment.simulate import refinement, run_dataset, simulate, spectral_radius
from roll.params import GUARD_STEPS_PER_NATURAL_PERIOD, ParameterError

P = ExperimentParams()  # the thesis's identified values: omega_n = 4.2 rad/s, zeta = 0.14


def test_spectral_radius_is_omega_n_for_the_identified_model():
    assert spectral_radius(P) == pytest.approx(4.2, rel=1e-15)
    # over-damped: the damping root 2 zeta omega_n (1 + sqrt(1 - 1/zeta^2)) / 2 ~ 2 zeta omega_n
    heavy = P.replace(zeta=5.0)
    d = 2 * 5.0 * 4.2
    assert spectral_radius(heavy) == pytest.approx(0.5 * (d + math.sqrt(d * d - 4 * 4.2 ** 2)),
                                                   rel=1e-12)


@pytest.mark.parametrize("motor", [2.2, 2.4, 2.8])
def test_configured_runs_are_not_refined(motor):
    """128 steps per wave period at 2.2-2.8 rad/s: h rho <= 0.047, far inside the bound
    2 pi / 16 = 0.39, so m = 1 and the run is the unguarded one bit for bit."""
    wave = WaveExcitation(motor_speed=motor, eta=0.05)
    assert refinement(P, wave, 128) == 1
    assert wave.period / 128 * spectral_radius(P) < 0.05
    run = simulate(P.replace(barrier_deg=-20.0), wave, 6, 128)
    assert run.steps_per_period_effective == 128
    # the same run straight through the kernel, no guard
    n, h = 6 * 128, wave.period / 128
    p = P.replace(barrier_deg=-20.0).kernel_params()
    from roll.experiment.kernel import P_RAMP
    p[P_RAMP] = wave.ramp_periods * wave.period
    dense = np.empty((n + 1, 3))
    log = np.full((200_000, 4), np.nan)
    integrate(p, wave.table(P.omega_n), 0.0, 0.0, n, h, dense, log, log.copy(), 256)
    assert np.array_equal(run.phi, dense[:, 0]) and np.array_equal(run.dphi, dense[:, 1])


def test_low_frequency_wave_is_refined_and_matches_a_finer_run():
    """Motor speed 0.2 rad/s: wave period 15.7 s, 16 steps per period would be
    h = 0.98 s (h rho = 4.1, beyond RK4's stability 2.79).  The guard refines by
    m = 11 (176 steps per period, h rho = 0.375 <= 2 pi / 16) and keeps the 16-point
    grid; the record agrees with a run at 704 steps per period to 2e-4 rad (a free decay from
    20 deg under the slow wave)."""
    wave = WaveExcitation(motor_speed=0.2, eta=0.3, ramp_periods=1.0)
    m = refinement(P, wave, 16)
    assert m == 11
    assert wave.period / (m * 16) * spectral_radius(P) <= 2 * math.pi / GUARD_STEPS_PER_NATURAL_PERIOD
    assert wave.period / ((m - 1) * 16) * spectral_radius(P) > 2 * math.pi / GUARD_STEPS_PER_NATURAL_PERIOD
    coarse = simulate(P, wave, 4, 16, phi0_deg=20.0)
    fine = simulate(P, wave, 4, 704, phi0_deg=20.0)
    assert coarse.steps_per_period_effective == 176 and fine.steps_per_period_effective == 704
    assert coarse.status == 0 and fine.status == 0
    assert coarse.phi.size == 4 * 16 + 1 and coarse.h == pytest.approx(wave.period / 16)
    np.testing.assert_allclose(coarse.t, fine.t[::44], rtol=1e-12)
    amp = np.max(np.abs(fine.phi))
    assert amp > 0.05  # a real response, not a trivial one
    np.testing.assert_allclose(coarse.phi, fine.phi[::44], atol=2e-4)  # measured 5.3e-5
    np.testing.assert_allclose(coarse.dphi, fine.dphi[::44], atol=2e-4)
    ds = run_dataset(coarse)
    assert ds.attrs["steps_per_period_effective"] == 176 and ds.sizes["t"] == 65


def test_unrefined_low_frequency_step_would_be_wrong():
    """What the guard prevents: the same case integrated at 16 steps per period
    straight through the kernel (h rho = 4.1) is far from the finer run."""
    wave = WaveExcitation(motor_speed=0.2, eta=0.3, ramp_periods=1.0)
    from roll.experiment.kernel import P_RAMP
    p = P.kernel_params()
    p[P_RAMP] = wave.ramp_periods * wave.period
    n = 4 * 16
    dense = np.full((n + 1, 3), np.nan)
    log = np.full((1000, 4), np.nan)
    integrate(p, wave.table(P.omega_n), math.radians(20.0), 0.0, n, wave.period / 16, dense, log,
              log.copy(), 256)
    fine = simulate(P, wave, 4, 704, phi0_deg=20.0)
    err = np.nanmax(np.abs(dense[:, 0] - fine.phi[::44])) if np.isfinite(dense[:, 0]).any() else np.inf
    assert not err < 1e-2, err


def test_guard_refuses_a_run_too_long_once_refined():
    wave = WaveExcitation(motor_speed=0.002, eta=0.3)  # wave period 1571 s, m = 1050 at N = 16
    with pytest.raises(ParameterError, match=r"^steps_per_period = 16 is out of range for the "
                                             r"step guard: .* allowed periods x steps_per_period"):
        simulate(P, wave, 5000, 16)
