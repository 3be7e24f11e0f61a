"""Tests of the config layer of the eqdamp stage (roll.pipeline.eqdamp): cross-field
checks naming the config key, plot windows, and the stage's targets and run notes."""
from __future__ import annotations

import pytest

from roll.params import ParameterError
from roll.pipeline import eqdamp as P


def _config():
    return {
        "z0": 0.01, "dz0": 0.01, "n_per_period": 8, "periods": 40, "transient": 20,
        "window_periods": 10,
        "runs": {"r1": {"qi": -0.2, "nu": 1.2, "a": 0.08, "e": 0.5}},
        "surfaces": {"qi": [-0.2], "a": [0.08], "nu_min": 1.0, "nu_max": 1.2, "nu_step": 0.2,
                     "e_ranges": {"wide": [0.9, 1.0]}, "n_e": 2, "periods": 20, "transient": 10},
        "sensitivity": {"quoted": {"c": {"run": "r1", "window": "steady", "thesis_percent": 50.0}},
                        "record_periods": [10, 20], "n_per_period": [1, 8], "z0": [0.01],
                        "dz0": [0.01]},
        "figures": {"fig4_40": {"kind": "overlay", "thesis": "4.40", "run": "r1",
                                "history_window": "start", "phase_window": "end"},
                    "fig4_52": {"kind": "contour", "thesis": "4.52", "qi": -0.2, "error": "rms",
                                "window": "whole", "readings": ["pi", "2pi"]}},
    }


def test_check_block_names_keys():
    physics, numerics = {"q_capsize": 1.0}, {"steps_per_period": 64}
    P.check_block(_config(), physics, numerics)
    bad = _config()
    bad["n_per_period"] = 48
    with pytest.raises(ParameterError) as info:
        P.check_block(bad, physics, numerics)
    assert info.value.key == "eqdamp.n_per_period"
    bad = _config()
    bad["figures"]["fig4_40"]["run"] = "nope"
    with pytest.raises(ParameterError) as info:
        P.check_block(bad, physics, numerics)
    assert info.value.key == "eqdamp.figures.fig4_40.run"
    bad = _config()
    bad["runs"]["r1"]["e"] = 1.5
    with pytest.raises(ParameterError) as info:
        P.check_block(bad, physics, numerics)
    assert info.value.key == "eqdamp.runs.r1.e"
    bad = _config()
    bad["window_periods"] = 30
    with pytest.raises(ParameterError) as info:
        P.check_block(bad, physics, numerics)
    assert info.value.key == "eqdamp.window_periods"


def test_window_periods():
    assert P.window_periods("start", 600, 40) == (0.0, 40.0)
    assert P.window_periods("end", 600, 40) == (560.0, 600.0)
    assert P.window_periods("whole", 600, 40) == (0.0, 600.0)
    with pytest.raises(ParameterError):
        P.window_periods("middle", 600, 40)


def test_targets_and_run_arguments():
    cfg = _config()
    assert P.targets({}) == []
    got = P.targets({"eqdamp": cfg})
    assert got[:2] == ["results/figures/fig4_40.png", "results/figures/fig4_52.png"]
    assert "results/eqdamp/runs/r1.nc" in got and "results/eqdamp/surface_wide.nc" in got
    assert P.run_args(cfg, "r1") == dict(qi=-0.2, nu=1.2, a=0.08, e=0.5, z0=0.01, dz0=0.01,
                                         periods=40, transient=20, n_per_period=8)
    s = P.surface_args(cfg, "wide")
    assert s["nu"] == [1.0, 1.2] and s["e"] == [0.9, 1.0] and s["periods"] == 20
    sens = P.sensitivity_args(cfg)
    assert sens["cases"] == {"c": dict(qi=-0.2, nu=1.2, a=0.08, e=0.5, window="steady",
                                       thesis_percent=50.0)}
    assert sens["n_values"] == [1, 8] and sens["record_periods"] == [10, 20]
    assert P.figure_inputs(cfg, "fig4_40") == ["results/eqdamp/runs/r1.nc"]
    assert P.figure_inputs(cfg, "fig4_52") == ["results/eqdamp/surface_wide.nc"]


def test_run_notes():
    cfg = _config()
    note = P.run_note(cfg, "fig4_40", {"steps_per_period": 64})
    assert note == ("*Run:* 40 forcing periods, steady state after 20; n = 8 error samples "
                    "per period, 64 RK4 steps per period.")
    note = P.run_note(cfg, "fig4_52", {"steps_per_period": 64})
    assert note.startswith("*Run:* 20 forcing periods per grid point") and "rms (whole)" in note


def test_run_qi_is_hashed_not_the_physics_qi():
    """The input hash of an eqdamp run follows the run's own q_i (physics.qi = -0.4 used
    to overwrite it, so a changed run q_i passed the consumer's check)."""
    physics = {"zeta": 0.01, "gamma": 0.005, "c3": -1.1, "c5": 0.1, "qi": -0.4,
               "q_capsize": 1.0, "eqdamp_reading": "pi", "model1_jump": "delta_limit",
               "v_stick": 1.0e-7}
    numerics = {"steps_per_period": 64, "max_events_per_step": 256}
    config = {"eqdamp": _config(), "physics": physics, "numerics": numerics}
    first = P.dataset_expectation(config, "results/eqdamp/runs/r1.nc")
    assert first["inputs"]["qi"] == -0.2
    config["eqdamp"]["runs"]["r1"]["qi"] = -0.3
    second = P.dataset_expectation(config, "results/eqdamp/runs/r1.nc")
    assert second["inputs"]["qi"] == -0.3
    assert first["input_hash"] != second["input_hash"]


def test_impact_arc_figure_of_fig_4_35():
    """Kind impact_arc (Fig. 4.35): its own dataset, arguments with defaults, run note,
    the expectation hashing its arguments only, and eps required by the check."""
    physics = {"zeta": 0.01, "gamma": 0.005, "c3": -1.1, "c5": 0.1, "qi": -0.2,
               "q_capsize": 1.0}
    numerics = {"steps_per_period": 64, "max_events_per_step": 256}
    cfg = _config()
    cfg["figures"]["fig4_35"] = {"kind": "impact_arc", "thesis": "4.35", "eps": -0.4}
    P.check_block(cfg, physics, numerics)
    assert P.impact_arc_figures(cfg) == ["fig4_35"] and P.impact_arc_figures(None) == []
    assert P.figure_inputs(cfg, "fig4_35") == ["results/eqdamp/impact_arc_fig4_35.nc"]
    assert P.impact_arc_args(cfg, "fig4_35") == {"eps": -0.4, "e": 1.0, "arcs": 3}
    note = P.run_note(cfg, "fig4_35", numerics)
    assert note.startswith("*Computed:* eq. 4.19") and "-0.4" in note and "3 arcs" in note
    exp = P.dataset_expectation({"eqdamp": cfg, "physics": physics, "numerics": numerics},
                                "results/eqdamp/impact_arc_fig4_35.nc")
    assert exp["rule"] == "eqdamp_impact_arc" and exp["inputs"] == {"eps": -0.4, "e": 1.0, "arcs": 3}
    with pytest.raises(ParameterError, match="no figure 'fig9' of kind impact_arc"):
        P.dataset_expectation({"eqdamp": cfg, "physics": physics, "numerics": numerics},
                              "results/eqdamp/impact_arc_fig9.nc")
    del cfg["figures"]["fig4_35"]["eps"]
    with pytest.raises(ParameterError, match=r"eqdamp\.figures\.fig4_35\.eps: eps is required"):
        P.check_block(cfg, physics, numerics)
