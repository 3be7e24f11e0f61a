"""Issue 16 for the bifurcation, eqdamp, experiment and claims consumers: each checks
its datasets against what its rule expects (the pipeline layer's expectation from
the config), and a wrong-but-valid dataset - another case's file copied over, one
made from other inputs - stops it with one line naming the file, the mismatch and
the rule that makes it.

Good datasets: the goldens of these stages (bifurcation fig3_22, eqdamp surface
wide, made with config/smoke.yaml) and, where no golden exists, datasets written
by roll.io.write_netcdf with the run arguments their producing scripts hash.
"""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from roll.checks import DatasetError, read_input
from roll.io import input_hash, read_netcdf, write_netcdf
from roll.pipeline import basins as BF
from roll.pipeline.common import hashed_inputs
from roll.pipeline import bifurcation as BIFP
from roll.pipeline import eqdamp as EQ
from roll.pipeline import experiment as EXP
from roll.replication import claims as CL
from test_io_read import GOLDEN, config

BIF = "results/bifurcation/fig3_22.nc"
BIF_10 = "results/bifurcation/fig3_10.nc"
REGIMES = "results/bifurcation/regime_claims.nc"
SURF_W = "results/eqdamp/surface_wide.nc"
SURF_N = "results/eqdamp/surface_narrow.nc"
EQ_SENS = "results/eqdamp/sensitivity.nc"
RUN_05, RUN_06 = "results/eqdamp/runs/qi02_e0500.nc", "results/eqdamp/runs/qi02_e0600.nc"
CAL = "results/experiment/calibration.nc"
RESP_22C = "results/experiment/response_N2.2_constant.nc"
RESP_24C = "results/experiment/response_N2.4_constant.nc"
RESP_22V = "results/experiment/response_N2.2_velocity.nc"
EXP_SENS = "results/experiment/sensitivity.nc"
FREE = "results/experiment/free_decay.nc"
ETA = 0.123  # a calibrated wave amplitude: hashed by its consumers, unknown to the rules


@pytest.fixture(scope="module")
def smoke():
    return config("config/smoke.yaml")


@pytest.fixture(scope="module")
def expect(smoke):
    """{results path: expectation} as the workflow passes them to the consumers."""
    paths = [BIF, BIF_10, REGIMES, SURF_W, SURF_N, EQ_SENS, RUN_05, RUN_06, CAL, RESP_22C,
             RESP_24C, RESP_22V, EXP_SENS, FREE]
    out = {**BIFP.expectations(smoke, paths), **EQ.expectations(smoke, paths),
           **EXP.expectations(smoke, paths)}
    assert set(out) == set(paths)
    return out


def _tiny(names=("x",), **attrs):
    """A small CF dataset with variables ``names`` over a coordinate t."""
    return xr.Dataset({n: ("t", np.arange(3.0), {"units": "1", "long_name": n}) for n in names},
                      coords={"t": ("t", np.arange(3.0), {"units": "s", "long_name": "time"})},
                      attrs=attrs)


def _eqdamp_run(smoke, run):
    """A compare-run dataset as workflow/scripts/eqdamp_compare.py writes it."""
    args = EQ.run_args(smoke["eqdamp"], run)
    def make(dst):
        ds = _tiny(qi=args["qi"], nu=args["nu"], a=args["a"], e=args["e"],
                   periods=args["periods"], steps_per_period=64)
        write_netcdf(ds, dst, inputs=hashed_inputs(args, smoke["physics"], smoke["numerics"]))
    return make


def _response(smoke, motor, law, edit=None):
    """A prediction run as workflow/scripts/experiment_response.py writes it."""
    cfg = smoke["experiment"]
    params = {"model": cfg["model"], "excitation": cfg["excitation"],
              "simulation": cfg["simulation"], "barriers": cfg["barriers_deg"]}
    def make(dst):
        inputs = {**json.loads(json.dumps(params)), "eta": ETA, "motor": motor, "law": law}
        if edit:
            edit(inputs)
        ds = _tiny(("phi", "phi_max", "reduction"), motor_speed=float(motor), law=law, eta=ETA,
                   periods=cfg["simulation"]["periods"],
                   steps_per_period=cfg["simulation"]["steps_per_period"])
        write_netcdf(ds, dst, inputs=inputs)
    return make


def _calibration(smoke):
    cfg = smoke["experiment"]
    def make(dst):
        inputs = {k: cfg[k] for k in ("model", "excitation", "calibration", "simulation")}
        write_netcdf(xr.Dataset({"eta": ((), ETA, {"units": "m", "long_name": "eta"})}), dst, inputs=inputs)
    return make


def _free_decay(smoke):
    cfg = smoke["experiment"]
    def make(dst):
        write_netcdf(_tiny(("phi_linear", "phi_full")), dst,
                     inputs={"model": cfg["model"], "free_decay": cfg["free_decay"]})
    return make


def _copy(name):
    return lambda dst: shutil.copyfile(GOLDEN / name, dst)


def _edited(name, **attrs):
    def make(dst):
        ds = read_netcdf(GOLDEN / name)
        ds.attrs.update(attrs)
        ds.to_netcdf(dst, engine="netcdf4")
    return make


def _other_inputs(name, key, sub, value):
    """The golden with one run argument changed (and its hash), attributes kept."""
    def make(dst):
        ds = read_netcdf(GOLDEN / name)
        inputs = json.loads(ds.attrs["inputs_json"])
        (inputs[key] if sub else inputs)[sub or key] = value
        ds.attrs.update(inputs_json=json.dumps(inputs), input_hash=input_hash(inputs))
        ds.to_netcdf(dst, engine="netcdf4")
    return make


def _no_inputs_json(make_good):
    def make(dst):
        make_good(dst)
        ds = read_netcdf(dst)
        del ds.attrs["inputs_json"]
        Path(dst).unlink()
        ds.to_netcdf(dst, engine="netcdf4")
    return make


BG, SG = "bifurcation_fig3_22.nc", "eqdamp_surface_wide.nc"


def _good(smoke):
    """(path, how the right dataset is made) of every consumer kind."""
    return [(BIF, _copy(BG)), (SURF_W, _copy(SG)), (RUN_05, _eqdamp_run(smoke, "qi02_e0500")),
            (CAL, _calibration(smoke)), (RESP_22C, _response(smoke, "2.2", "constant")),
            (RESP_22V, _response(smoke, "2.2", "velocity")), (FREE, _free_decay(smoke))]


def test_right_datasets_pass(tmp_path, smoke, expect):
    for path, make in _good(smoke):
        target = tmp_path / path
        target.parent.mkdir(parents=True, exist_ok=True)
        make(target)
        read_input(target, expect[path])


def _bad(smoke):
    # (case id, results path it is put at, how it is made, words the message must hold)
    return [
        ("bif_wrong_model", BIF, _edited(BG, model="model1"), "model is 'model1'"),
        ("bif_wrong_e", BIF, _edited(BG, e=0.8), "e is 0.8"),
        ("bif_other_diagram", BIF_10, _copy(BG), "nu is 1.2, the rule expects 0.88"),
        ("bif_wrong_sweep", BIF, _edited(BG, sweep_parameter="nu"), "sweep_parameter is 'nu'"),
        ("bif_other_hash", BIF, _other_inputs(BG, "entry", "step", 0.02),
         "entry.step = 0.02, the rule expects 0.04"),
        ("bif_as_regime_claims", REGIMES, _copy(BG), "made from other inputs"),
        ("eqdamp_surface_other_range", SURF_N, _copy(SG), "e = [0.9, 0.95, 1.0], the rule expects"),
        ("eqdamp_surface_as_sensitivity", EQ_SENS, _copy(SG), "periods is 20, the rule expects 60"),
        ("eqdamp_surface_other_hash", SURF_W, _other_inputs(SG, "n_per_period", None, 16),
         "n_per_period = 16, the rule expects 8"),
        ("eqdamp_run_other_e", RUN_06, _eqdamp_run(smoke, "qi02_e0500"), "e is 0.5, the rule expects 0.6"),
        ("experiment_other_motor", RESP_24C, _response(smoke, "2.2", "constant"),
         "motor_speed is 2.2, the rule expects 2.4"),
        ("experiment_other_law", RESP_22V, _response(smoke, "2.2", "constant"),
         "law is 'constant', the rule expects 'velocity'"),
        ("experiment_other_excitation", RESP_22C,
         _response(smoke, "2.2", "constant", lambda i: i["excitation"].update(alpha0=0.9)),
         "excitation.alpha0 = 0.9, the rule expects 1.0"),
        ("experiment_calibration_as_sensitivity", EXP_SENS, _calibration(smoke), "barriers missing"),
        ("experiment_free_decay_as_calibration", CAL, _free_decay(smoke), "made from other inputs"),
        ("experiment_no_inputs_json", RESP_22C, _no_inputs_json(_response(smoke, "2.2", "constant")),
         "no readable inputs_json"),
    ]


BAD_IDS = ["bif_wrong_model", "bif_wrong_e", "bif_other_diagram", "bif_wrong_sweep", "bif_other_hash",
           "bif_as_regime_claims", "eqdamp_surface_other_range", "eqdamp_surface_as_sensitivity",
           "eqdamp_surface_other_hash", "eqdamp_run_other_e", "experiment_other_motor",
           "experiment_other_law", "experiment_other_excitation",
           "experiment_calibration_as_sensitivity", "experiment_free_decay_as_calibration",
           "experiment_no_inputs_json"]


@pytest.mark.parametrize("case", BAD_IDS)
def test_bad_dataset_is_one_line(tmp_path, smoke, expect, case):
    _, path, make, words = next(b for b in _bad(smoke) if b[0] == case)
    target = tmp_path / path
    target.parent.mkdir(parents=True, exist_ok=True)
    make(target)
    with pytest.raises(DatasetError) as info:
        read_input(target, expect[path])
    msg = str(info.value)
    assert "\n" not in msg and "Traceback" not in msg, msg
    assert msg.startswith(f"{target}: "), msg
    assert words in msg, msg
    assert msg.endswith(f"rule {expect[path]['rule']} makes it)"), msg
    assert len(msg) < 400, msg


def test_bad_case_table_is_complete(smoke):
    assert [b[0] for b in _bad(smoke)] == BAD_IDS


# --------------------------------------------------------------------------- #
# Claims: a registry dataset is the case its name says, or the report stops
# --------------------------------------------------------------------------- #
SF_M1, SF_M1_094 = "results/sf/model1_nu0.88_e0.8.nc", "results/sf/model1_nu0.94_e0.8.nc"
SF_CLAIM = [{"id": "t", "section": "x", "figure": "x", "words": "w", "thesis_value": 0.5,
             "tolerance": 1.0, "compute": {"function": "stability_fraction_at", "dataset": SF_M1, "a": 0.0}}]


def _claim(path):
    return [{**SF_CLAIM[0], "compute": {**SF_CLAIM[0]["compute"], "dataset": path}}]


def test_case_expectation_from_the_file_name():
    assert CL.case_expectation(SF_M1) == {"rule": "basin_sweep_sf", "attrs": {
        "model": "model1", "nu": 0.88, "e": 0.8}, "variables": ["stability_fraction"]}
    assert CL.case_expectation("results/basins/elastic_nu1.4_e1.nc")["attrs"] == {
        "model": "elastic", "nu": 1.4, "e": 1.0}
    assert CL.case_expectation("sf.nc") is None


@pytest.mark.parametrize("path, edit, words", [
    (SF_M1, {"model": "model2"}, "model is 'model2', the rule expects 'model1'"),
    (SF_M1_094, {}, "nu is 0.88, the rule expects 0.94"),
    (SF_M1, {"e": 0.9}, "e is 0.9, the rule expects 0.8"),
])
def test_claims_refuse_another_case_by_its_name(tmp_path, path, edit, words):
    """Without the workflow's expectation, the registry name decides: a Model 2 (or
    nu = 0.88) sweep under a Model 1 (nu = 0.94) name stops the report."""
    target = tmp_path / path
    target.parent.mkdir(parents=True)
    _edited("sf_model1_nu0.88_e0.8.nc", **edit)(target)
    with pytest.raises(DatasetError, match=words) as info:
        CL.evaluate(_claim(path), {path: str(target)})
    assert str(info.value).startswith(f"{target}: ")


def test_claims_use_the_workflows_expectation(tmp_path, smoke):
    """With the expectation the claims rule passes (BF.expectations): a file made
    from other inputs (the hash) is refused although its attributes match."""
    target = tmp_path / SF_M1
    target.parent.mkdir(parents=True)
    _other_inputs("sf_model1_nu0.88_e0.8.nc", "numerics", "max_events_per_step", 128)(target)
    ex = BF.expectations(smoke, BF.plan(smoke), [SF_M1])
    CL.evaluate(_claim(SF_M1), {SF_M1: str(GOLDEN / "sf_model1_nu0.88_e0.8.nc")}, expect=ex)
    with pytest.raises(DatasetError, match="numerics.max_events_per_step = 128"):
        CL.evaluate(_claim(SF_M1), {SF_M1: str(target)}, expect=ex)


def test_claims_right_dataset_gives_a_value(tmp_path):
    rows = CL.evaluate(_claim(SF_M1), {SF_M1: str(GOLDEN / "sf_model1_nu0.88_e0.8.nc")})
    sf = read_netcdf(GOLDEN / "sf_model1_nu0.88_e0.8.nc")["stability_fraction"].sel(a=0.0).item()
    assert rows[0]["reproduced"] == pytest.approx(sf, rel=1e-12)
