"""The readings of the chapter-5 model (errata 24 and 32): the identified omega_n =
4.2 rad/s capsizes with every barrier at N_m = 2.4 rad/s and e = 0.73, and Sec.
5.2.2's stopwatch omega_n = 4.83 rad/s with the printed C3, C5 keeps every barrier
case bounded and reduced, as an independent implementation (scipy DOP853, exact
stick-slip friction) found: about 53, 40, 32, 29 deg at -40, -30, -20, -10 deg.

Every run here uses the shipped config's calibration and simulation settings (the
default run's numbers), one reading's own calibration to the 112 deg free span."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from roll.experiment.study import calibrate_wave_amplitude, predict_responses
from roll.experiment.tables import predictions_table
from roll.pipeline import experiment as P

CFG = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())["experiment"]
#: The independent implementation's maxima (deg, rounded to whole degrees), -40..-10 deg.
INDEPENDENT = [53.0, 40.0, 32.0, 29.0]
#: Whole degrees of the independent values plus the difference of two integrators
#: (scipy DOP853 with exact stick-slip against this RK4 event kernel).
TOL_DEG = 1.0


def _run(reading, motor_speed=2.4, law="constant"):
    model = P.reading_model(CFG, reading)
    sim = CFG["simulation"]
    cal = calibrate_wave_amplitude(model, CFG["excitation"], steps_per_period=sim["steps_per_period"],
                                   phi0_deg=sim["phi0_deg"], **CFG["calibration"])
    return cal, predict_responses(model, CFG["excitation"], motor_speed, float(cal["eta"]),
                                  CFG["barriers_deg"], law, **sim, reading=reading)


@pytest.fixture(scope="module")
def stopwatch():
    assert P.reading_model(CFG, "stopwatch_wn")["omega_n"] == 4.83
    return _run("stopwatch_wn")


def test_stopwatch_reading_keeps_every_barrier_case_bounded_and_reduced(stopwatch):
    cal, ds = stopwatch
    assert float(cal["phi_max"] - cal["phi_min"]) == pytest.approx(112.0, abs=1e-4)
    assert float(cal["eta"]) == pytest.approx(0.3937, abs=1e-3)  # 0.699 m for 4.2 rad/s
    assert list(ds["barrier"].values[1:]) == [-40.0, -30.0, -20.0, -10.0]
    assert (ds["status"].values == 0).all()  # every case bounded
    peaks = ds["phi_max"].values[1:]
    assert peaks == pytest.approx(INDEPENDENT, abs=TOL_DEG)
    # this code's own numbers (errata 32), to 0.05 deg
    assert peaks == pytest.approx([52.56, 39.57, 31.68, 29.08], abs=0.05)
    red = ds["reduction"].values[1:]
    assert (red > 0).all() and (np.diff(red) > 0).all()  # the thesis's trend
    assert ds.attrs["reading"] == "stopwatch_wn" and ds.attrs["omega_n"] == 4.83
    # how far from the thesis's 46 deg (-40) and about 22 deg (-10): 6-8 deg above both
    assert peaks[0] - 46.0 == pytest.approx(6.6, abs=0.1)
    assert peaks[-1] - 22.0 == pytest.approx(7.1, abs=0.1)


def test_identified_reading_capsizes_with_every_barrier():
    cal, ds = _run("identified")
    assert float(cal["eta"]) == pytest.approx(0.699, abs=1e-3)
    assert int(ds["status"].values[0]) == 0
    assert float(ds["phi_max"].values[0]) == pytest.approx(56.0, abs=1e-3)
    assert (ds["status"].values[1:] == 1).all()  # capsized: passes 82 deg
    assert np.isnan(ds["phi_max"].values[1:]).all()


def test_predictions_table_sets_the_readings_side_by_side(stopwatch):
    _, sw = stopwatch
    ident = predict_responses(CFG["model"], CFG["excitation"], 2.4, 0.3, CFG["barriers_deg"],
                              "constant", periods=30, transient=20, steps_per_period=64)
    table = predictions_table([ident, sw])
    assert len(table) == 5  # the rows of the first reading only
    for c in ("max_pos_deg", "reduction_pct", "status", "impacts_per_period", "min_deg"):
        assert f"{c}_stopwatch_wn" in table.columns
    row = table[table["barrier_deg"] == -40.0].iloc[0]
    assert row["max_pos_deg_stopwatch_wn"] == pytest.approx(float(sw["phi_max"].values[1]))
    assert row["max_pos_deg"] == pytest.approx(float(ident["phi_max"].values[1]), nan_ok=True)
    assert row["thesis_max_pos_deg"] == 46.0 and row["status_stopwatch_wn"] == "completed"
    with pytest.raises(ValueError, match="no run of the reading"):
        predictions_table([ident.isel(case=[0, 1]), sw])
