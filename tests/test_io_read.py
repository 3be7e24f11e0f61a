"""Input datasets checked against what the rule reading them expects (issue 16):
:func:`roll.checks.read_input` turns every bad input into one line naming the file,
what is wrong and the fix, and a consumer leaves no output behind.

The expectations are those the workflow passes to its consumers, built by the
pipeline layer from config/smoke.yaml; the good datasets are the goldens (made with
that config), the bad ones are made from them.
"""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from roll.checks import DatasetError, expectation, expected_attrs, read_input
from roll.io import gather_netcdf, input_hash, read_netcdf
from roll.pipeline import basins as BF
from roll.pipeline import responses as R

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden"

SF_M1 = "results/sf/model1_nu0.88_e0.8.nc"
SF_EL = "results/sf/elastic_nu0.88_e1.nc"
BASIN_EL = "results/basins/elastic_nu0.88_e1.nc"
BASIN_M2 = "results/basins/model2_nu0.88_e0.8.nc"
MAP_EL = "results/maps/elastic_e1.nc"
SIM = "results/sims/model2_nu0.88_a0.12_e0.8_z0.2_dz0_P10_N64_M256.nc"
SIM_E09 = "results/sims/model2_nu0.88_a0.12_e0.9_z0.2_dz0_P10_N64_M256.nc"
SEARCH = "results/search/elastic_nu0.88_a0.094_e1_Smulti_periodic-k4-i2-n4-s0_N64_M256.nc"


def config(*files: str) -> dict:
    """config.yaml with ``files`` merged over it and the schema's defaults, as the
    workflow sees it."""
    from snakemake.utils import update_config, validate

    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    for f in files:
        update_config(cfg, yaml.safe_load((ROOT / f).read_text()))
    validate(cfg, str(ROOT / "workflow" / "schemas" / "config.schema.yaml"))
    return cfg


@pytest.fixture(scope="module")
def smoke():
    return config("config/smoke.yaml")


@pytest.fixture(scope="module")
def expect(smoke):
    """{results path: expectation} of the smoke config's consumers."""
    bp, rp = BF.plan(smoke), R.plan(smoke)
    out = BF.expectations(smoke, bp, [SF_M1, SF_EL, BASIN_EL, BASIN_M2, MAP_EL])
    out.update(R.expectations(rp, [SIM, SIM_E09, SEARCH]))
    return out


# --------------------------------------------------------------------------- #
# The goldens pass the expectations their rules would pass (real input hashes)
# --------------------------------------------------------------------------- #
@pytest.mark.parametrize("path, golden", [
    (SF_M1, "sf_model1_nu0.88_e0.8.nc"), (BASIN_EL, "basins_elastic_nu0.88_e1.nc"),
    (BASIN_M2, "basins_model2_nu0.88_e0.8.nc"), (MAP_EL, "map_elastic_e1.nc"),
    (SIM, "sim_model2_fig4_34.nc"), (SEARCH, "search_elastic_nu0.88_a0.094.nc")])
def test_goldens_match_their_rules_expectation(expect, path, golden):
    ds = read_input(GOLDEN / golden, expect[path])
    assert ds.attrs["input_hash"] == expect[path]["input_hash"]
    assert len(expect[path]["input_hash"]) == 64


def test_expected_attrs_of_a_sweep_run(smoke):
    run = BF.sf_run(smoke, BF.plan(smoke), "model1_nu0.88_e0.8", [0.0, 0.03])
    assert expected_attrs(run) == {"model": "model1", "nu": 0.88, "e": 0.8, "qi": -0.4,
                                   "grid_n": 11, "periods": 20,
                                   "steps_per_period": 64}


def test_gathered_expectation_is_the_hash_gather_netcdf_writes(tmp_path, smoke):
    """Two chunks gathered by roll.io.gather_netcdf carry exactly the input hash that
    the expectation of a chunked S_f sweep (rule gather_sf) computes."""
    ds = read_netcdf(GOLDEN / "sf_model1_nu0.88_e0.8.nc")
    runs = [{"part": 0}, {"part": 1}]
    from roll.io import write_netcdf
    paths = []
    for i, sl in enumerate((slice(0, 5), slice(5, None))):
        paths.append(write_netcdf(ds.isel(a=sl), tmp_path / f"c{i}.nc", inputs=runs[i]))
    out = gather_netcdf([read_input(p) for p in paths], tmp_path / "all.nc", "a", drop=["n_safe"])
    ex = expectation("gather_sf", chunks=runs, gather={"dim": "a", "drop": ["n_safe"]},
                     attrs={"model": "model1"})
    gathered = read_input(out, ex)
    np.testing.assert_array_equal(gathered.stability_fraction.values,
                                  ds.stability_fraction.values)
    assert "n_safe" not in gathered


# --------------------------------------------------------------------------- #
# Bad datasets: one line naming the file, no traceback, the fix
# --------------------------------------------------------------------------- #
def _copy(name):
    return lambda dst: shutil.copyfile(GOLDEN / name, dst)


def _bytes(data: bytes):
    return lambda dst: Path(dst).write_bytes(data)


def _truncated(name, keep):
    def make(dst):
        data = (GOLDEN / name).read_bytes()
        Path(dst).write_bytes(data[:keep if keep > 0 else len(data) + keep])
    return make


def _edited(name, edit):
    """The golden ``name`` with ``edit(ds)`` applied, written plainly (its roll
    attributes kept, as a user's copy or an old file would have them)."""
    def make(dst):
        ds = read_netcdf(GOLDEN / name)
        ds = edit(ds) or ds
        ds.to_netcdf(dst, engine="netcdf4")
    return make


def _set(**attrs):
    def edit(ds):
        ds.attrs.update(attrs)
    return edit


def _unset(name):
    def edit(ds):
        del ds.attrs[name]
    return edit


def _foreign(dst):
    xr.Dataset({"x": ("t", np.arange(3.0))}).to_netcdf(dst, engine="netcdf4")


def _default_config_file(dst):
    """An S_f sweep made with config/config.yaml (attributes and provenance of its
    run), copied into a smoke tree."""
    full = config()
    ex = BF.dataset_expectation(full, BF.plan(full), SF_M1)
    ds = read_netcdf(GOLDEN / "sf_model1_nu0.88_e0.8.nc")
    ds.attrs.update(ex["attrs"], input_hash=ex["input_hash"],
                    inputs_json=json.dumps(ex["inputs"]))
    ds.to_netcdf(dst, engine="netcdf4")


def _other_numerics(dst):
    """The right attributes, but made with another max_events_per_step (input hash)."""
    ds = read_netcdf(GOLDEN / "sf_model1_nu0.88_e0.8.nc")
    inputs = json.loads(ds.attrs["inputs_json"])
    inputs["numerics"]["max_events_per_step"] = 128
    ds.attrs.update(inputs_json=json.dumps(inputs), input_hash=input_hash(inputs))
    ds.to_netcdf(dst, engine="netcdf4")


SF_G, BAS_G, SIM_G = "sf_model1_nu0.88_e0.8.nc", "basins_elastic_nu0.88_e1.nc", "sim_model2_fig4_34.nc"

# (case id, results path it is put at, how it is made, words the message must hold)
BAD = [
    ("missing", SF_M1, None, "no such file"),
    ("zero_bytes", SF_M1, _bytes(b""), "empty file"),
    ("text_file", SF_M1, _bytes(b"hello, this is not a dataset\n"), "not a NetCDF file"),
    ("csv_file", SF_M1, lambda d: shutil.copyfile(GOLDEN / "experiment_identification.csv", d),
     "not a NetCDF file"),
    ("magic_only", SF_M1, _bytes(b"\x89HDF\r\n\x1a\n"), "unreadable NetCDF file"),
    ("truncated_1k", SF_M1, _truncated(SF_G, 1024), "unreadable NetCDF file"),
    ("truncated_half", SF_M1, _truncated(SF_G, (GOLDEN / SF_G).stat().st_size // 2),
     "unreadable NetCDF file"),
    ("truncated_tail", BASIN_EL, _truncated(BAS_G, -64), "unreadable NetCDF file"),
    ("foreign_netcdf", SF_M1, _foreign, "without roll provenance"),
    ("wrong_model", BASIN_EL, _copy("basins_model2_nu0.88_e0.8.nc"), "model is 'model2'"),
    ("model2_over_model1", SF_M1, _edited(SF_G, _set(model="model2")), "model is 'model2'"),
    ("wrong_nu", SF_M1, _edited(SF_G, _set(nu=0.94)), "nu is 0.94"),
    ("wrong_e", SF_M1, _edited(SF_G, _set(e=0.9)), "e is 0.9"),
    ("wrong_qi", SF_M1, _edited(SF_G, _set(qi=-0.3)), "qi is -0.3"),
    ("wrong_grid", SF_M1, _edited(SF_G, _set(grid_n=41)), "grid_n is 41"),
    ("wrong_periods", SF_M1, _edited(SF_G, _set(periods=100)), "periods is 100"),
    ("basin_file_for_sf", SF_EL, _copy(BAS_G), "grid_n is 21"),
    ("map_for_sf", SF_EL, _copy("map_elastic_e1.nc"), "grid_n is 7"),
    ("sim_for_basins", BASIN_M2, _copy(SIM_G), "periods is 10"),
    ("search_for_sim", SIM, _copy("search_elastic_nu0.88_a0.094.nc"), "model is 'elastic'"),
    ("sim_wrong_e", SIM_E09, _copy(SIM_G), "e is 0.8"),
    ("bifurcation_for_basins", BASIN_EL, _copy("bifurcation_small.nc"),
     "steps_per_period is 128"),
    ("default_config_in_smoke", SF_M1, _default_config_file, "grid_n is"),
    ("other_numerics_hash", SF_M1, _other_numerics, "numerics.max_events_per_step = 128"),
    ("missing_variable", SF_M1, _edited(SF_G, lambda ds: ds.drop_vars("n_safe")),
     "no variable n_safe"),
    ("no_input_hash", SF_M1, _edited(SF_G, _unset("input_hash")), "without roll provenance"),
    ("directory", SF_M1, lambda d: Path(d).mkdir(), "no such file"),
]


@pytest.mark.parametrize("case, path, make, words", BAD, ids=[b[0] for b in BAD])
def test_bad_dataset_is_one_line(tmp_path, expect, case, path, make, words):
    target = tmp_path / path
    target.parent.mkdir(parents=True, exist_ok=True)
    if make is not None:
        make(target)
    with pytest.raises(DatasetError) as info:
        read_input(target, expect[path])
    msg = str(info.value)
    assert "\n" not in msg and "Traceback" not in msg, msg
    assert msg.startswith(f"{target}: "), msg
    assert words in msg, msg
    rule = expect[path]["rule"]
    assert msg.endswith(f"rule {rule} makes it)"), msg
    assert len(msg) < 400, msg


def test_bad_dataset_cases_are_many():
    assert len(BAD) >= 20


# --------------------------------------------------------------------------- #
# Consumers: the error propagates, nothing is left under a final name
# --------------------------------------------------------------------------- #
def test_thresholds_table_refuses_a_wrong_dataset(tmp_path, smoke):
    """basin_thresholds.csv from a Model 2 file under the Model 1 name: refused, no
    table (the issue's "lists Model 2 twice")."""
    bp = BF.plan(smoke)
    sf = tmp_path / SF_M1
    sf.parent.mkdir(parents=True)
    _edited(SF_G, _set(model="model2"))(sf)
    out = tmp_path / "results/tables/basin_thresholds.csv"
    expect = {str(sf): BF.dataset_expectation(smoke, bp, SF_M1)}
    with pytest.raises(DatasetError, match="model is 'model2', the rule expects 'model1'"):
        BF.write_thresholds([str(sf)], [], out, expect)
    assert not out.exists()
    assert not out.parent.exists() or not list(out.parent.iterdir())  # no temporary left


def test_thresholds_table_from_the_right_dataset(tmp_path, smoke):
    bp = BF.plan(smoke)
    sf = tmp_path / SF_M1
    sf.parent.mkdir(parents=True)
    shutil.copyfile(GOLDEN / SF_G, sf)
    out = tmp_path / "basin_thresholds.csv"
    BF.write_thresholds([str(sf)], [], out, {str(sf): BF.dataset_expectation(smoke, bp, SF_M1)})
    rows = out.read_text().splitlines()
    assert rows[0].startswith("source,model,e,nu") and rows[1].startswith("sf_sweep,model1,0.8,0.88")


def test_script_log_starts_with_the_sentence(tmp_path):
    """How a workflow script fails: one_line_errors() makes the log's first line the
    sentence (no traceback) and the exit status 1."""
    bad = tmp_path / "x.nc"
    bad.write_text("a,b\n1,2\n")
    code = ("import sys; from roll.checks import one_line_errors, read_input; "
            f"one_line_errors(); print('start'); read_input({str(bad)!r}, "
            "{'rule': 'basin_sweep_sf'})")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin"})
    assert res.returncode == 1
    assert res.stdout == "start\n"
    assert res.stderr.splitlines() == [
        f"{bad}: not a NetCDF file (it starts with b'a,b\\n1,2\\n': a text or CSV file?); "
        "delete it and rerun (rule basin_sweep_sf makes it)"], res.stderr
