"""Tests of the chapter-5 identification (roll.experiment.theory, .records, .tables):
the formulas against the thesis's printed numbers.

Tolerances say how many digits the thesis prints: 7.7 mm -> +-0.05 mm, 0.00237 ->
+-0.000005, 4.83 -> +-0.005, 19 mm -> +-0.5 mm, and so on.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from roll.experiment import theory as X
from roll.experiment.model import ExperimentParams, restitution_law, restoring_moment
from roll.experiment.records import free_decay_identification
from roll.experiment.study import free_decay, model_params
from roll.experiment.tables import identification_table
from roll.params import ParameterError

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
    rec = free_decay(ExperimentParams(omega_n=wn, zeta=zeta, a=0.0, n_eff=0.0, c3=0.0, c5=0.0),
                     10.0, duration=6.0, dt=0.002)
    ident = free_decay_identification(rec["t"].values, np.radians(rec["phi"].values),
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
    table = identification_table()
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
    (lambda: model_params({"zeta": 0.1, "damping": 1.0}), "damping"),
])
def test_bad_input_raises_parameter_error_naming_the_key(call, key):
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.key == key and key in str(info.value)
