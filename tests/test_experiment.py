"""Tests of chapter 5: the identification formulas against the thesis's printed
numbers, and the dimensional model's event-driven kernel (impacts, stick-slip,
the Ivanov form against the direct form, convergence, bounded work).

Tolerances say how many digits the thesis prints: 7.7 mm -> +-0.05 mm, 0.00237 ->
+-0.000005, 4.83 -> +-0.005, 19 mm -> +-0.5 mm, and so on.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from roll.experiment.model import (
    ExperimentParams,
    WaveExcitation,
    restitution_law,
    restoring_moment,
    simulate,
)
from roll.params import ParameterError
from roll.experiment import study as X

T = X.THESIS_INPUTS


def half_unit(printed: float) -> float:
    """Half a unit in the last printed digit of a thesis number given as text."""
    text = repr(printed)
    decimals = len(text.split(".")[1]) if "." in text else 0
    return 0.5 * 10.0 ** (-decimals)


# --------------------------------------------------------------------------- #
# Identification formulas (thesis values as expected values)
# --------------------------------------------------------------------------- #
def test_metacentric_height_eq_5_1():
    gm = X.metacentric_height(T["w"], T["d"], T["phi_heel_deg"], T["W"])
    assert gm * 1e3 == pytest.approx(7.7, abs=half_unit(7.7))  # thesis 7.7 mm
    assert gm * 1e3 == pytest.approx(7.712275, abs=1e-6)


def test_roll_period_natural_frequency_and_inertia_eq_5_3():
    T_roll = X.mean_period(T["roll_timings"], T["roll_cycles"])
    assert T_roll == pytest.approx(1.3, abs=half_unit(1.3))  # thesis 1.3 s
    wn = X.natural_frequency(T_roll)
    assert wn == pytest.approx(4.83, abs=half_unit(4.83))  # thesis 4.83 rad/s
    jg = X.inertia_jg(T["W"], 0.0077, 4.83, T["added_inertia"])
    assert jg == pytest.approx(0.00237, abs=0.000005)  # thesis 0.00237 kg m^2
    assert jg == pytest.approx(8.6 * 0.0077 / (1.2 * 4.83**2), rel=1e-14)


def test_pendulum_test_eqs_5_4_to_5_7():
    TD = X.mean_period(T["pendulum_timings"], T["pendulum_cycles"])
    assert TD == pytest.approx(0.8, abs=half_unit(0.8))  # "four" oscillations (errata 23)
    wD = X.natural_frequency(0.8)
    assert wD == pytest.approx(7.85, abs=half_unit(7.85))
    dg, dg_large = X.pendulum_dg(wD, 0.00237, T["W"])
    assert dg * 1e3 == pytest.approx(19.0, abs=0.5)  # thesis 19 mm
    assert (T["KD"] - dg) * 1e3 == pytest.approx(60.0, abs=0.5)  # thesis KG = 60 mm
    # both roots satisfy eq. 5.7 and DG J_D relation of eq. 5.6
    for r in (dg, dg_large):
        jd = 0.00237 + T["W"] / X.G * r**2
        assert T["W"] * r / jd == pytest.approx(wD**2, rel=1e-12)
    # "five" oscillations: 0.6407 s, no real root (errata 23)
    with pytest.raises(ParameterError, match="omega_nd"):
        X.pendulum_dg(X.natural_frequency(X.mean_period(T["pendulum_timings"], 5)), 0.00237,
                      T["W"])


def test_longitudinal_centre_eq_5_8():
    x = X.longitudinal_centre(T["p_scale"], T["l_support"], T["W"])
    assert x * 1e3 == pytest.approx(107.5, abs=half_unit(107.5))  # thesis 107.5 mm


def test_sloshing_frequency_eq_5_9():
    w_printed = X.sloshing_frequency(T["tank_length"], T["water_depth"], 1, form="thesis")
    assert w_printed == pytest.approx(4.4, abs=half_unit(4.4))  # thesis 4.4 rad/s
    w_first = X.sloshing_frequency(T["tank_length"], T["water_depth"], 1, form="standing")
    w_second = X.sloshing_frequency(T["tank_length"], T["water_depth"], 2, form="standing")
    assert w_first == pytest.approx(2.705, abs=5e-4)  # errata 25
    assert w_second == pytest.approx(w_printed, rel=1e-14)  # 4.4 rad/s is the m = 2 mode


def test_free_decay_identification_eqs_5_19_to_5_21():
    zeta, wn = T["zeta_decay"], T["omega_n_decay"]
    # exact linear decay: successive peaks ratio exp(2 pi zeta / sqrt(1 - zeta^2))
    delta = 2 * math.pi * zeta / math.sqrt(1 - zeta**2)
    assert X.damping_ratio_exact(1.0, math.exp(-delta)) == pytest.approx(zeta, rel=1e-12)
    assert X.damping_ratio_log(1.0, math.exp(-delta)) == pytest.approx(zeta / math.sqrt(1 - zeta**2))
    wd = wn * math.sqrt(1 - zeta**2)
    assert X.undamped_frequency(X.damped_frequency(2 * math.pi / wd), zeta) == pytest.approx(wn)
    # the same from a record predicted by the kernel (linear eq. 5.18 from 10 deg)
    rec = X.free_decay(ExperimentParams(omega_n=wn, zeta=zeta, a=0.0, n_eff=0.0, c3=0.0, c5=0.0),
                       10.0, duration=6.0, dt=0.002)
    ident = X.free_decay_identification(rec["time"].values, np.radians(rec["phi"].values),
                                        np.radians(rec["dphi"].values))
    assert ident["zeta_exact"] == pytest.approx(0.14, abs=half_unit(0.14))  # thesis 0.14
    assert ident["zeta_exact"] == pytest.approx(zeta, abs=1e-7)
    assert ident["zeta_5_19"] == pytest.approx(zeta / math.sqrt(1 - zeta**2), abs=1e-7)
    assert ident["T_nd"] == pytest.approx(2 * math.pi / wd, abs=1e-8)
    assert ident["omega_n_5_21"] == pytest.approx(4.2, abs=half_unit(4.2))  # thesis 4.2


def test_restoring_coefficients_eq_5_22():
    c3, c5 = X.restoring_from_roots(4.2, 82.0, 180.0)
    assert c5 == pytest.approx(0.87, abs=half_unit(0.87))  # thesis 0.87
    # thesis -10.421: from omega_n = 4.2 the roots give -10.400 (errata C, note on 5.22)
    assert c3 == pytest.approx(-10.3995, abs=1e-4)
    assert c3 == pytest.approx(-10.421, rel=0.003)
    for phi in (82.0, 180.0):
        assert restoring_moment(math.radians(phi), 4.2, c3, c5) == pytest.approx(0.0, abs=1e-12)
    r1, r2 = X.restoring_roots(4.2, -10.421, 0.87)
    assert (r1, r2) == pytest.approx((81.84, 180.62), abs=0.005)


def test_restitution_law_eq_5_23():
    assert restitution_law(0.0) == 1.0
    v = X.restitution_speed(0.73)
    assert float(restitution_law(v)) == pytest.approx(0.73, rel=1e-12)
    assert v == pytest.approx(1.2754, abs=1e-4)
    assert float(restitution_law(2.0)) == pytest.approx(math.exp(-0.209 * 2 - 0.0296 * 4))


def test_identification_table_lists_thesis_and_computed_values():
    table = X.identification_table()
    assert {"quantity", "equation", "thesis", "computed", "alternative", "units"} <= set(table)
    row = table.set_index("symbol").loc["GM"]
    assert row["thesis"] == 7.7 and row["computed"] == pytest.approx(7.712, abs=5e-4)
    assert len(table) >= 15


@pytest.mark.parametrize("call,key", [
    (lambda: X.metacentric_height(0.67, 0.038, 95.0, 8.6), "phi_deg"),
    (lambda: X.metacentric_height(-1.0, 0.038, 21.0, 8.6), "w"),
    (lambda: X.mean_period([3.9], 0), "cycles"),
    (lambda: X.sloshing_frequency(3.05, 0.89, form="odd"), "form"),
    (lambda: X.restoring_from_roots(4.2, 82.0, 82.0), "phi_2_deg"),
    (lambda: ExperimentParams(barrier_deg=5.0), "barrier_deg"),
    (lambda: ExperimentParams(e=1.5), "e"),
    (lambda: ExperimentParams(law="random"), "law"),
    (lambda: ExperimentParams(c1=0.3), "c1"),
    (lambda: WaveExcitation(motor_speed=-1.0), "motor_speed"),
    (lambda: WaveExcitation(components=((1.0, -1.0, 0.0),)), "components[0].ratio"),
    (lambda: simulate(ExperimentParams(barrier_deg=-10.0), WaveExcitation(), 2,
                      phi0_deg=-20.0), "phi0_deg"),
    (lambda: simulate(ExperimentParams(), WaveExcitation(), 0), "periods"),
    (lambda: X.model_params({"zeta": 0.1, "damping": 1.0}), "damping"),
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
    a = simulate(ExperimentParams(barrier_deg=-10.0, law=law, formulation="ivanov"), CAL, 30)
    b = simulate(ExperimentParams(barrier_deg=-10.0, law=law, formulation="direct"), CAL, 30)
    assert a.status == b.status == 0 and a.n_impacts == b.n_impacts > 20
    assert np.max(np.abs(a.phi - b.phi)) < 1e-9
    assert np.max(np.abs(a.impacts[:, 0] - b.impacts[:, 0])) < 1e-10


@pytest.mark.parametrize("law", ["constant", "velocity"])
def test_impacts_are_located_on_the_barrier_and_apply_the_restitution_law(law):
    p = ExperimentParams(barrier_deg=-10.0, law=law, formulation="direct")
    run = simulate(p, CAL, 30, max_log=5000)
    imp = run.impacts
    assert imp.shape[0] > 20
    speed = np.abs(imp[:, 1])
    e = 0.73 if law == "constant" else restitution_law(speed)
    assert np.allclose(imp[:, 3], e, rtol=0, atol=1e-15)
    assert np.allclose(imp[:, 2], e * speed, rtol=1e-14, atol=0)
    assert np.nanmin(run.phi) >= math.radians(-10.0) - 1e-12
    # the Ivanov form keeps phi = |S| + phi_i, so the roll angle never passes the barrier
    run_iv = simulate(p.replace(formulation="ivanov"), CAL, 30)
    assert np.nanmin(run_iv.phi) >= math.radians(-10.0) - 1e-12


def test_rk4_with_events_converges_at_fourth_order():
    p = ExperimentParams(barrier_deg=-10.0, formulation="ivanov")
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


# --------------------------------------------------------------------------- #
# Predictions
# --------------------------------------------------------------------------- #
def test_calibration_reaches_the_reported_span_and_is_symmetric():
    ds = X.calibrate_wave_amplitude({}, {}, motor_speed=2.4, span_deg=(-54.0, 58.0), n_scan=10,
                                    eta_max=1.0, periods=30, transient=20, steps_per_period=64)
    assert float(ds["phi_max"] - ds["phi_min"]) == pytest.approx(112.0, abs=1e-4)
    assert float(ds["phi_max"]) == pytest.approx(-float(ds["phi_min"]), abs=1e-6)
    assert 0.5 < float(ds["eta"]) < 0.9
    with pytest.raises(ParameterError, match="span_deg"):
        X.calibrate_wave_amplitude({}, {}, span_deg=(-80.0, 80.0), n_scan=4, eta_max=1.0,
                                   periods=20, transient=10, steps_per_period=32)


def test_predictions_table_sets_the_thesis_values_beside_the_predictions():
    ds = X.predict_responses({}, {}, 2.4, 0.3, [-40.0, -10.0], "constant", periods=30,
                             transient=20, steps_per_period=64)
    table = X.predictions_table([ds])
    assert list(table["barrier_deg"].fillna(0.0)) == [0.0, -40.0, -10.0]
    row = table[table["barrier_deg"] == -40.0].iloc[0]
    assert row["thesis_max_pos_deg"] == 46.0
    assert row["thesis_reduction_pct"] == pytest.approx(100 * 12 / 58)
    free = table.iloc[0]
    assert free["thesis_max_pos_deg"] == 58.0 and free["reduction_pct"] == 0.0
    low = table[table["barrier_deg"] == -10.0].iloc[0]
    assert low["reduction_pct"] == pytest.approx(100 * (1 - low["max_pos_deg"] / free["max_pos_deg"]))


def test_config_block_cross_checks_name_the_key():
    import copy
    from pathlib import Path

    import yaml

    cfg = yaml.safe_load((Path(__file__).parents[1] / "config" / "config.yaml").read_text())
    block = cfg["experiment"]
    X.check_config(block)  # the shipped block is valid
    assert X.workflow_targets(block)[0] == "results/figures/fig5_13.png"
    assert X.figure_input_files(block, "fig5_26")["responses"] == [
        X.response_file(m, law) for m in (2.4, 2.8) for law in ("constant", "velocity")]
    for path, value, key in [
        (("figures", "fig5_13", "motor_speed"), 3.0, "experiment.figures.fig5_13.motor_speed"),
        (("simulation", "transient"), 500, "experiment.simulation.transient"),
        (("barriers_deg",), [-90.0], "experiment.barriers_deg[0]"),
        (("figures", "fig5_23", "barriers"), [-35.0], "experiment.figures.fig5_23.barriers"),
    ]:
        bad = copy.deepcopy(block)
        node = bad
        for p in path[:-1]:
            node = node[p]
        node[path[-1]] = value
        with pytest.raises(ParameterError) as info:
            X.check_config(bad)
        assert str(info.value).startswith(key + ":"), str(info.value)
