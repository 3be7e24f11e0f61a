"""Tests of the chapter-5 model's event-driven kernel (roll.experiment.model, .kernel,
.simulate): invalid parameters name their key, dry friction without chatter, impacts
and sticking on the barrier, the Ivanov form against the direct impact map, fourth-order
convergence and bounded work."""
from __future__ import annotations

import math

import numpy as np
import pytest

from roll.experiment.model import ExperimentParams, WaveExcitation, restitution_law, restoring_moment
from roll.experiment.simulate import simulate
from roll.params import ParameterError


@pytest.mark.parametrize("call,key", [
    (lambda: ExperimentParams(barrier_deg=5.0), "barrier_deg"),
    (lambda: ExperimentParams(e=1.5), "e"),
    (lambda: ExperimentParams(law="random"), "law"),
    (lambda: ExperimentParams(c1=0.3), "c1"),
    (lambda: WaveExcitation(motor_speed=-1.0), "motor_speed"),
    (lambda: WaveExcitation(components=((1.0, -1.0, 0.0),)), "components[0].ratio"),
    (lambda: simulate(ExperimentParams(barrier_deg=-10.0), WaveExcitation(), 2,
                      phi0_deg=-20.0), "phi0_deg"),
    (lambda: simulate(ExperimentParams(), WaveExcitation(), 0), "periods"),
])
def test_bad_input_raises_parameter_error_naming_the_key(call, key):
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.key == key and key in str(info.value)


# --------------------------------------------------------------------------- #
# The kernel: dry friction without chatter
# --------------------------------------------------------------------------- #
def _coulomb_decay(phi0, n, wn):
    """Exact turning points of phi'' + N sgn(phi') + wn^2 phi = 0 from rest at phi0."""
    d = 2 * n / wn**2
    x, out = phi0, []
    while abs(x) > n / wn**2:
        x = -(x - math.copysign(d, x))
        out.append(x)
    return out


def test_coulomb_oscillator_sticks_exactly_at_the_analytic_angle_without_chatter():
    wn, n = 4.2, 0.84
    p = ExperimentParams(omega_n=wn, zeta=0.0, a=0.0, n_eff=n, c3=0.0, c5=0.0)
    run = simulate(p, WaveExcitation(eta=0.0), periods=12, steps_per_period=256, phi0_deg=30.0)
    turns = _coulomb_decay(math.radians(30.0), n, wn)
    # one phi' = 0 event per half cycle and nothing else: no chatter
    assert run.n_events == len(turns)
    assert run.n_sticks == 1
    assert math.isnan(run.sticks[0, 1])  # stays at rest to the end
    assert run.sticks[0, 2] == pytest.approx(turns[-1], abs=1e-9)  # RK4 error at h = 5 ms
    assert abs(run.sticks[0, 2]) <= n / wn**2
    # the stop time is len(turns) half periods pi / wn
    assert run.sticks[0, 0] == pytest.approx(len(turns) * math.pi / wn, abs=1e-7)
    tail = run.t > run.sticks[0, 0] + 1e-9
    assert np.all(run.dphi[tail] == 0.0) and np.all(run.phi[tail] == run.sticks[0, 2])


def _wave_with_moment(moment, p, **kw):
    """A wave whose principal moment amplitude is ``moment`` (s^-2) for params ``p``."""
    unit = WaveExcitation(eta=1.0, **kw).table(p.omega_n)[0, 0]
    return WaveExcitation(eta=moment / unit, **kw)


def test_forcing_below_the_friction_moment_never_moves_the_body():
    p = ExperimentParams()  # N_eff = 0.84 s^-2
    wave = _wave_with_moment(0.8, p)
    run = simulate(p, wave, periods=10)
    assert run.n_events == 0 and run.n_sticks == 1
    assert np.all(run.phi == 0.0) and np.all(run.dphi == 0.0)
    assert run.stuck_time == pytest.approx(10 * wave.period, rel=1e-12)


def test_forced_stick_slip_episodes_are_located_and_finite():
    """Forcing just above N_eff: the body sticks at every turning point and is
    released exactly where |M(t)| = N_eff; one event per half period, no chatter."""
    p = ExperimentParams(zeta=0.14, a=0.05, n_eff=0.84)
    wave = _wave_with_moment(1.0, p)
    run = simulate(p, wave, periods=20)
    steady = run.sticks[run.sticks[:, 0] > 5 * wave.period]
    assert steady.shape[0] == 30  # sticks every half period of the steady window
    assert run.n_events == 40  # one phi' = 0 event per half period
    dur = steady[:, 1] - steady[:, 0]
    assert np.all(dur > 1e-3)  # genuine rests, no micro-sticks
    # release where the applied moment reaches N_eff
    comps = wave.table(p.omega_n)
    for t1, phis in steady[:, [1, 2]]:
        m = -restoring_moment(phis, p.omega_n, p.c3, p.c5) + comps[0, 0] * math.cos(comps[0, 1] * t1)
        assert abs(m) == pytest.approx(p.n_eff, abs=1e-11)


# --------------------------------------------------------------------------- #
# The kernel: impacts
# --------------------------------------------------------------------------- #
CAL = WaveExcitation(motor_speed=2.2, eta=0.45, ramp_periods=5)


@pytest.mark.parametrize("law", ["constant", "velocity"])
def test_ivanov_form_agrees_with_the_direct_impact_map(law):
    a = simulate(ExperimentParams(barrier_deg=-10.0, law=law, formulation="model2"), CAL, 30)
    b = simulate(ExperimentParams(barrier_deg=-10.0, law=law, formulation="rk"), CAL, 30)
    assert a.status == b.status == 0 and a.n_impacts == b.n_impacts > 20
    assert np.max(np.abs(a.phi - b.phi)) < 1e-9
    assert np.max(np.abs(a.impacts[:, 0] - b.impacts[:, 0])) < 1e-10


@pytest.mark.parametrize("law", ["constant", "velocity"])
def test_impacts_are_located_on_the_barrier_and_apply_the_restitution_law(law):
    p = ExperimentParams(barrier_deg=-10.0, law=law, formulation="rk")
    run = simulate(p, CAL, 30, max_log=5000)
    imp = run.impacts
    assert imp.shape[0] > 20
    speed = np.abs(imp[:, 1])
    e = 0.73 if law == "constant" else restitution_law(speed)
    assert np.allclose(imp[:, 3], e, rtol=0, atol=1e-15)
    assert np.allclose(imp[:, 2], e * speed, rtol=1e-14, atol=0)
    assert np.nanmin(run.phi) >= math.radians(-10.0) - 1e-12
    # the Ivanov form keeps phi = |S| + phi_i, so the roll angle never passes the barrier
    run_iv = simulate(p.replace(formulation="model2"), CAL, 30)
    assert np.nanmin(run_iv.phi) >= math.radians(-10.0) - 1e-12


def test_rk4_with_events_converges_at_fourth_order():
    p = ExperimentParams(barrier_deg=-10.0, formulation="model2")
    ref = simulate(p, CAL, 12, steps_per_period=1024)
    runs = [simulate(p, CAL, 12, steps_per_period=n) for n in (64, 128, 256)]
    assert all(r.n_impacts == ref.n_impacts > 5 for r in runs)
    errs = [abs(r.phi[-1] - ref.phi[-1]) for r in runs]
    order = [math.log2(errs[i] / errs[i + 1]) for i in range(2)]
    assert all(3.5 < o < 4.6 for o in order), (errs, order)


def test_accumulating_impacts_end_in_sticking_to_the_barrier():
    """Released towards the barrier while the wave moment presses it there: the
    impacts (e = 0.73) accumulate in finite time and the body sticks to the barrier
    until the moment turns, instead of chattering for ever."""
    p = ExperimentParams(barrier_deg=-10.0)
    # slow wave (T = 63 s) starting at its trough: M = -Gamma(phi) - 5 s^-2 near the barrier
    wave = _wave_with_moment(5.0, p, motor_speed=0.05, components=((1.0, 1.0, math.pi),))
    run = simulate(p, wave, 1, steps_per_period=4096, phi0_deg=-5.0)
    assert run.status == 0
    on_barrier = run.sticks[run.sticks[:, 3] == 1.0]
    assert on_barrier.shape[0] >= 1
    t0, t1 = on_barrier[0, :2]
    assert t0 < 2.0 and t1 - t0 > 10.0  # sticks within 2 s, held for more than 10 s
    first = run.impacts[run.impacts[:, 0] <= t0 + 1e-12]
    assert 5 < first.shape[0] < 100 and run.n_events < 250  # finite accumulation
    assert abs(first[-1, 2]) < p.v_stick  # the last rebound was slower than v_stick
    held = (run.t > t0 + 1e-9) & (run.t < t1 - 1e-9)
    assert np.all(run.phi[held] == math.radians(-10.0)) and np.all(run.dphi[held] == 0.0)
    # release where the applied moment reaches N_eff
    comps = wave.table(p.omega_n)
    m = -restoring_moment(math.radians(-10.0), p.omega_n, p.c3, p.c5) \
        + comps[0, 0] * math.cos(comps[0, 1] * t1 + comps[0, 2])
    assert m == pytest.approx(p.n_eff, abs=1e-11)


def test_velocity_dependent_restitution_near_the_barrier_stays_bounded():
    """With e -> 1 at low speed the impacts do not accumulate in finite time; the
    run still ends, with bounded work (events <= steps x max_events)."""
    p = ExperimentParams(barrier_deg=-10.0, law="velocity")
    wave = _wave_with_moment(5.0, p, motor_speed=0.05, components=((1.0, 1.0, math.pi),))
    run = simulate(p, wave, 1, steps_per_period=512, phi0_deg=-5.0, max_events=64)
    assert run.status in (0, 2)
    assert run.n_events <= 512 * 64


def test_every_input_ends_with_bounded_work():
    huge = WaveExcitation(motor_speed=2.4, eta=5.0)
    run = simulate(ExperimentParams(barrier_deg=-10.0), huge, 50)
    assert run.status == 1  # capsized, located
    assert run.phi[np.isfinite(run.phi)].max() <= math.radians(82.0) + 1e-12
    assert np.isnan(run.phi[-1])
