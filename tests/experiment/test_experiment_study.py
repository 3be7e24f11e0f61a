"""Tests of the chapter-5 predictions (roll.experiment.study) and their table
(roll.experiment.tables.predictions_table)."""
from __future__ import annotations

import pytest

from roll.experiment import study as X
from roll.experiment.tables import predictions_table
from roll.params import ParameterError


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
    table = predictions_table([ds])
    assert list(table["barrier_deg"].fillna(0.0)) == [0.0, -40.0, -10.0]
    row = table[table["barrier_deg"] == -40.0].iloc[0]
    assert row["thesis_max_pos_deg"] == 46.0
    assert row["thesis_reduction_pct"] == pytest.approx(100 * 12 / 58)
    free = table.iloc[0]
    assert free["thesis_max_pos_deg"] == 58.0 and free["reduction_pct"] == 0.0
    low = table[table["barrier_deg"] == -10.0].iloc[0]
    assert low["reduction_pct"] == pytest.approx(100 * (1 - low["max_pos_deg"] / free["max_pos_deg"]))
