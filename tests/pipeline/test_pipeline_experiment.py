"""Tests of the config layer of the experiment stage (roll.pipeline.experiment)."""
from __future__ import annotations

import pytest

from roll.params import ParameterError
from roll.pipeline import experiment as P


def test_config_block_cross_checks_name_the_key():
    import copy
    from pathlib import Path

    import yaml

    cfg = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
    block = cfg["experiment"]
    P.check_block(block)  # the shipped block is valid
    P.check(cfg)
    P.check({})
    assert P.targets({}) == []
    assert P.targets(cfg)[0] == "results/figures/fig5_13.png"
    assert P.figure_inputs(block, "fig5_26")["responses"] == [
        P.response_file(m, law, r) for r in ("identified", "stopwatch_wn") for m in (2.4, 2.8)
        for law in ("constant", "velocity")]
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
            P.check_block(bad)
        assert str(info.value).startswith(key + ":"), str(info.value)


def test_run_note_states_the_model_and_the_runs():
    from pathlib import Path

    import yaml

    cfg = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
    block = cfg["experiment"]
    note = P.run_note(block)
    assert note.startswith("*Run:* eq. 5.12 / 5.17 (")
    assert f"{block['simulation']['periods']} principal wave periods from rest" in note
    assert P.all_response_files(block)[0] == P.response_file(block["motor_speeds"][0], "constant")


def test_readings_get_their_own_runs_files_and_checks():
    """experiment.readings (errata 24, 32): each reading's model, calibration and runs
    under results/experiment/readings/<name>/, the default reading's paths unchanged,
    and the config errors naming the key."""
    import copy
    from pathlib import Path

    import yaml

    cfg = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
    block = cfg["experiment"]
    assert P.reading_names(block) == ["identified", "stopwatch_wn"]
    assert P.reading_model(block, "identified") == block["model"]
    sw = P.reading_model(block, "stopwatch_wn")
    assert sw == {**block["model"], "omega_n": 4.83}  # the printed C3, C5 kept
    assert P.reading_labels(block)["stopwatch_wn"].endswith(r"$\omega_n$ = 4.83 rad/s")
    assert P.calibration_file() == "results/experiment/calibration.nc"
    assert P.calibration_file("stopwatch_wn") == "results/experiment/readings/stopwatch_wn/calibration.nc"
    files = P.all_response_files(block)
    assert len(files) == 2 * 3 * 2 and files[0] == "results/experiment/response_N2.2_constant.nc"
    assert "results/experiment/readings/stopwatch_wn/response_N2.4_constant.nc" in files
    fig = P.figure_inputs(block, "fig5_26")["responses"]
    assert fig[-1] == "results/experiment/readings/stopwatch_wn/response_N2.8_velocity.nc"
    assert P.figure_inputs(block, "fig5_25")["responses"] == [
        "results/experiment/response_N2.2_constant.nc"]  # the law of Fig. 5.22(e)
    exp = P.dataset_expectation(cfg, "results/experiment/readings/stopwatch_wn/response_N2.4_velocity.nc")
    assert exp["rule"] == "experiment_response_reading" and exp["inputs"]["model"] == sw
    assert exp["attrs"]["reading"] == "stopwatch_wn" and exp["inputs"]["reading"] == "stopwatch_wn"
    exp = P.dataset_expectation(cfg, "results/experiment/readings/stopwatch_wn/calibration.nc")
    assert exp["rule"] == "experiment_calibration_reading" and exp["inputs"]["model"] == sw
    with pytest.raises(ParameterError, match="readings"):
        P.dataset_expectation(cfg, "results/experiment/readings/other/calibration.nc")
    for edit, key in [
        (lambda b: b["readings"].update(identified={"model": {"omega_n": 5.0}}),
         "experiment.readings.identified"),
        (lambda b: b["readings"]["stopwatch_wn"]["model"].update(omega_n=-1.0),
         "experiment.readings.stopwatch_wn.model"),
        (lambda b: b["figures"]["fig5_26"].update(readings=["identified", "other"]),
         "experiment.figures.fig5_26.readings"),
    ]:
        bad = copy.deepcopy(block)
        edit(bad)
        with pytest.raises(ParameterError) as info:
            P.check_block(bad)
        assert str(info.value).startswith(key + ":"), str(info.value)
