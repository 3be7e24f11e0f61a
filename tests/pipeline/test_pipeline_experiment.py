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
        P.response_file(m, law) for m in (2.4, 2.8) for law in ("constant", "velocity")]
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
