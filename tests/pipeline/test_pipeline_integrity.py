"""The integrity stage's config-to-library layer (roll.pipeline.integrity): case names
and values, the cross-field checks (one line naming the key), run arguments, the
thesis thresholds read from the claims registry."""
from pathlib import Path

import pytest
import yaml

from roll.params import ParameterError
from roll.pipeline import integrity as INTP

ROOT = Path(__file__).resolve().parents[2]
PHYSICS = {"zeta": 0.01, "gamma": 0.005, "qi": -0.4, "c3": -1.1, "c5": 0.1, "q_capsize": 1.0,
           "eqdamp_reading": "pi", "model1_jump": "delta_limit", "v_stick": 1e-7}
BLOCK = {"threads": 1, "n": 21, "periods": 20, "settle": 20, "window": 16, "radii": [0.02, 0.05],
         "match_distance": 0.1, "check_doubling": True, "entropy_box": 5,
         "profiles": {"models": [{"model": "elastic", "e": 1.0}, {"model": "model2", "e": 0.8}],
                      "nu": [0.88, 1.2], "a_min": 0.0, "a_max": 0.3, "a_step": 0.1},
         "nu_sweeps": [{"model": "elastic", "e": 1.0, "a": 0.08, "nu_min": 0.6, "nu_max": 1.4,
                        "nu_step": 0.4}],
         "run_length": {"model": "elastic", "e": 1.0, "nu": 0.88, "a": [0.13], "periods": [20, 40]},
         "figures": {"p": {"kind": "profile", "nu": 0.88, "thesis": "I.1"},
                     "r": {"kind": "run_length", "thesis": "I.2"}}}


def config(**block):
    return {"physics": PHYSICS, "numerics": {"steps_per_period": 64, "max_events_per_step": 256},
            "integrity": {**BLOCK, **block}}


def test_cases_names_and_values():
    cases = INTP.cases(BLOCK)
    assert sorted(cases) == ["elastic_a0.08_e1_nu", "elastic_nu0.88_e1", "elastic_nu1.2_e1",
                             "model2_nu0.88_e0.8", "model2_nu1.2_e0.8"]
    assert cases["elastic_nu0.88_e1"]["values"] == pytest.approx([0.0, 0.1, 0.2, 0.3])
    assert cases["elastic_a0.08_e1_nu"]["values"] == pytest.approx([0.6, 1.0, 1.4])
    args = INTP.sweep_arguments(INTP.sweep_run(BLOCK, "model2_nu1.2_e0.8"), PHYSICS,
                                {"steps_per_period": 64, "max_events_per_step": 256})
    assert args["params"].model == "model2" and args["params"].nu == 1.2 and args["params"].e == 0.8
    assert args["parameter"] == "a" and args["n"] == 21 and args["radii"] == [0.02, 0.05]
    cfg = config()
    assert INTP.figure_inputs(cfg, "p") == ["results/integrity/elastic_nu0.88_e1.nc",
                                            "results/integrity/model2_nu0.88_e0.8.nc"]
    assert INTP.figure_inputs(cfg, "r") == ["results/integrity/run_length.nc"]
    assert "results/tables/integrity.csv" in INTP.targets(cfg)
    assert INTP.targets({"physics": PHYSICS}) == []


@pytest.mark.parametrize("block, key", [
    ({"window": 50}, "window"),
    ({"figures": {"p": {"kind": "profile", "nu": 0.94, "thesis": "I.1"}}}, "nu"),
    ({"figures": {"p": {"kind": "resolution", "thesis": "I.1"}}}, "kind"),
    ({"figures": {"p": {"kind": "basins", "case": "nope", "thesis": "I.1"}}}, "case"),
    ({"nu_sweeps": [{"model": "elastic", "e": 1.0, "a": 11.0, "nu_min": 0.6, "nu_max": 1.4,
                     "nu_step": 0.4}]}, "a"),
])
def test_check_names_the_key(block, key):
    with pytest.raises(ParameterError) as err:
        INTP.check(config(**block))
    assert err.value.key == key and str(err.value).startswith("integrity.")
    assert "\n" not in str(err.value)


def test_thesis_thresholds_from_the_registry():
    claims = yaml.safe_load((ROOT / "docs" / "claims.yaml").read_text())["claims"]
    t = INTP.thesis_thresholds(claims, 0.88)
    assert t["elastic"] == {"onset": 0.084, "full": 0.132}
    assert set(t) >= {"elastic", "model1", "model2"}
