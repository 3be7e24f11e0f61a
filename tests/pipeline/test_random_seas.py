"""The random-seas stage's config-to-library layer (roll.pipeline.random_seas): sweep
names and points, the stage's size, run arguments, figure inputs, the report
placement, and bad input refused at config-check time with one line naming the key
and the allowed range (schema first, then the stage's check)."""
import copy
from pathlib import Path

import pytest

from roll.params import ParameterError
from roll.pipeline import random_seas as RSP
from roll.pipeline import report as RP
from roll.pipeline.common import validate_config
from roll.pipeline.config import check_workflow_config

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
NUMERICS = {"steps_per_period": 64, "max_events_per_step": 256}


@pytest.fixture(scope="module")
def default():
    """config/config.yaml, merged and validated (schema defaults filled in)."""
    return check_workflow_config([], ROOT)


def test_default_sweeps_points_and_budget(default):
    block = default["random_seas"]
    sw = RSP.sweeps(block)
    assert sorted(sw) == ["eqdamp_eqdamp", "eqdamp_model2", "eqdamp_rk", "ice_mean", "ice_rate",
                          "models_e0.8", "models_e1", "sigma_nu0.88", "sigma_nu0.94",
                          "sigma_nu1.2"]
    assert sw["sigma_nu1.2"]["values"] == [0.03, 0.045, 0.06]
    assert all(p["spectrum"]["nu_p"] == 1.2 and p["model"] == "model2" and p["e"] == 0.8
               for p in sw["sigma_nu1.2"]["points"])
    # elastic has e = 1 by definition: only in the e = 1 sweep
    assert sw["models_e0.8"]["values"] == ["model1", "model2", "rk", "eqdamp"]
    assert sw["models_e1"]["values"] == ["elastic", "model1", "model2", "rk", "eqdamp"]
    assert all(p["spectrum"] is None and p["ice"]["mean"] == 0.1 for p in sw["ice_rate"]["points"])
    # the default stage's size: points x 1e4 x 50 + forcing + first passage (3 cases,
    # at 64 steps per period), as config.yaml's comment states it
    assert sum(len(s["points"]) for s in sw.values()) == 30
    assert RSP.budget(block) == 30 * 10_000 * 50 + 64 * 200 + 4000 * 600 * 3


def test_paper_and_smoke_sizes():
    paper = check_workflow_config([str(ROOT / "config" / "paper.yaml")], ROOT)["random_seas"]
    assert paper["n"] == 100_000 and paper["periods"] == 200
    assert "ice_rate_sea" in RSP.sweeps(paper) and "ice_mean_sea" in RSP.sweeps(paper)
    smoke = check_workflow_config([str(ROOT / "config" / "smoke.yaml")], ROOT)
    block = smoke["random_seas"]
    assert block["first_passage"]["n"] == 200 and 1000 <= block["n"] <= 5000
    assert RSP.budget(block) <= 600_000
    assert "results/figures/random_seas_first_passage.png" in RSP.targets(smoke)
    # without its block the first-passage figure is not a target
    smoke["random_seas"]["first_passage"] = None
    assert "results/figures/random_seas_first_passage.png" not in RSP.targets(smoke)
    assert "results/figures/random_seas_ice.png" in RSP.targets(smoke)


def test_run_arguments_and_chunks(default):
    block = copy.deepcopy(default["random_seas"])
    physics = default["physics"]
    args = RSP.sweep_arguments(RSP.sweep_run(block, "ice_mean"), physics, NUMERICS)
    assert args["swept"] == "ice_mean" and args["values"] == [0.05, 0.1, 0.2]
    assert [p.ice.mean for p in args["points"]] == [0.05, 0.1, 0.2]
    assert args["points"][0].spectrum is None and args["points"][0].nu == 0.94
    assert args["n"] == 10_000 and "rows" not in args
    block["chunks"] = 3
    rows = [RSP.sweep_arguments(RSP.chunk_run(block, "ice_mean", i), physics, NUMERICS)["rows"]
            for i in range(3)]
    assert rows == [(0, 3333), (3333, 6666), (6666, 10_000)]
    fp = RSP.first_passage_arguments(RSP.first_passage_run(block), physics, NUMERICS)
    assert fp["params"].gamma == 0.0 and fp["params"].zeta == 0.002 and fp["restitution"] == [1.0, 0.95]
    assert fp["params"].qi == -0.6 and fp["numerics"].steps_per_period == 64
    assert fp["n_components"] == 512 and fp["spectrum"].nu_p == 0.6


def test_figure_inputs_and_report_placement(default):
    assert RSP.figure_inputs(default, "random_seas_sigma") == [
        f"results/random_seas/sigma_nu{nu}.nc" for nu in ("0.88", "0.94", "1.2")]
    assert RSP.figure_inputs(default, "random_seas_eqdamp")[:3] == [
        "results/random_seas/models_e0.8.nc", "results/random_seas/models_e1.nc",
        "results/random_seas/eqdamp_eqdamp.nc"]
    assert RSP.figure_inputs(default, "random_seas_convergence") == [
        "results/random_seas/convergence_random_seas_convergence.nc"]
    assert RP.figure_category(default, "random_seas_ice") == "Beyond the thesis"
    assert RP.figure_subcategory(default, "random_seas_ice") == "Random seas and ice loads (issue 20)"
    assert RP.figure_labels(default, "random_seas_ice") == {"figure": "random_seas_ice (Fig. R.6)"}
    assert not any(r["thesis"].startswith("R.") for r in RP.drawn_figures(default, ROOT / "workflow" / "report"))
    note = RSP.run_note(default["random_seas"], NUMERICS)
    assert "10000 realisations per point" in note and "0.00038" in note


BAD = [  # (random_seas block over the default, key in the message, text of the range)
    ({"spectrum": {"sigma_f": -0.1}}, "random_seas.spectrum.sigma_f", "[0, 10]"),
    ({"sweeps": {"sigma": {"nu_p": [0.94], "sigma_f": [-0.01, 0.02]}}},
     "random_seas.sweeps.sigma.sigma_f[0]", "[0, 10]"),
    ({"ice": {"rate": -1.0}}, "random_seas.ice.rate", "[0, 1000]"),
    ({"sweeps": {"ice_rate": {"rate": [-0.5]}}}, "random_seas.sweeps.ice_rate.rate[0]", "[0, 1000]"),
    ({"periods": -5}, "random_seas.periods", "[1, 100000]"),
    ({"periods": 0}, "random_seas.periods", "[1, 100000]"),
    ({"spectrum": {"gamma": 0.5}}, "random_seas.spectrum.gamma", "[1, 10]"),
    ({"spectrum": {"nu_p": 7.0}}, "random_seas.spectrum.nu_p", "[0.1, 5]"),
    ({"sweeps": {"sigma": {"nu_p": [0.05], "sigma_f": [0.02]}}},
     "random_seas.sweeps.sigma.nu_p[0]", "[0.1, 5]"),
    ({"seed": 1.5}, "random_seas.seed", "an integer"),
    ({"seed": "abc"}, "random_seas.seed", "an integer"),
    ({"spectrum": {"name": "bretschneider"}}, "random_seas.spectrum.name",
     "one of jonswap, pierson_moskowitz"),
]


@pytest.mark.parametrize("over, key, allowed", BAD, ids=[b[1] for b in BAD])
def test_bad_input_one_line_naming_key_and_range(default, over, key, allowed):
    cfg = copy.deepcopy(default)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(cfg["random_seas"].get(k), dict):
            cfg["random_seas"][k] = {**cfg["random_seas"][k], **v}
        else:
            cfg["random_seas"][k] = v
    with pytest.raises(ParameterError) as err:
        validate_config(cfg, SCHEMA)
        RSP.check(cfg)
    text = str(err.value)
    assert "\n" not in text and key in text and allowed in text, text


@pytest.mark.parametrize("over, key", [
    ({"chunks": 20_000, "n": 100}, "chunks"),
    ({"spectrum": {"name": "pierson_moskowitz", "nu_p": 0.94, "gamma": 3.3, "sigma_f": 0.05}}, "gamma"),
    ({"figures": {"x": {"kind": "survival", "sweep": "nope", "thesis": "R.9"}}}, "sweeps"),
    ({"figures": {"x": {"kind": "convergence", "sweep": "sigma_nu0.94", "point": 0.5,
                        "n": [10], "thesis": "R.9"}}}, "point"),
    ({"figures": {"x": {"kind": "convergence", "sweep": "sigma_nu0.94", "point": 0.045,
                        "n": [10, 10 ** 6], "thesis": "R.9"}}}, "n"),
])
def test_stage_check_names_the_key(default, over, key):
    cfg = copy.deepcopy(default)
    cfg["random_seas"].update(over)
    with pytest.raises(ParameterError) as err:
        RSP.check(cfg)
    assert err.value.key == key and "\n" not in str(err.value), str(err.value)
    assert str(err.value).startswith("random_seas."), str(err.value)


def test_every_figure_has_its_caption(default):
    """The one caption check (roll.pipeline.config.check_captions) covers the stage."""
    from roll.pipeline.config import check_captions

    check_captions(default, ROOT)
    cfg = copy.deepcopy(default)
    cfg["random_seas"]["figures"]["nope"] = {"kind": "forcing", "thesis": "R.99"}
    with pytest.raises(ParameterError, match="workflow/report/nope.rst"):
        check_captions(cfg, ROOT)
