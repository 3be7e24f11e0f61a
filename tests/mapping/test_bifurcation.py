"""Bifurcation sweeps, their figure and the config translation.

Golden file: tests/golden/bifurcation_small.nc, regenerated with
``ROLL_REGEN_GOLDEN=1 pytest tests/mapping/test_bifurcation.py -k golden``.
"""
import os
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from roll.analysis.classify import ClassifySettings
from roll.analysis.regimes import PERIODIC_REGIMES, REGIMES
from roll.io import read_netcdf, write_netcdf
from roll.mapping.bifurcation import bifurcation_sweep, onset, regime_counts
from roll.mapping.sampling import grazing_sample
from roll.params import ParameterError, RollParams
from roll.physics import grazing_energy, potential
from roll.plots.bifurcation import bifurcation_figure, regime_points
from roll.pipeline import bifurcation as sweeps

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "bifurcation_small.nc"
QUICK = ClassifySettings(settle_max=1500, lyap_periods=300, zero_one_c=16)


@pytest.fixture(scope="module")
def small_sweep():
    p = RollParams(model="elastic", nu=0.88)
    return bifurcation_sweep(p, "a", [0.02, 0.094, 0.12], n_ic=4, seed=0, settings=QUICK,
                             n_samples=16)


def test_grazing_sample_is_inside_reproducible_and_space_filling():
    p = RollParams()
    z, v = grazing_sample(p, 64, seed=3)
    hg = grazing_energy(p.qi, p.c3, p.c5)
    assert z.shape == v.shape == (64,)
    assert np.all(0.5 * v**2 + potential(z + p.qi, p.c3, p.c5) <= hg)
    z2, v2 = grazing_sample(p, 64, seed=3)
    np.testing.assert_array_equal(z, z2)
    np.testing.assert_array_equal(v, v2)
    assert not np.array_equal(z, grazing_sample(p, 64, seed=4)[0])
    # low discrepancy: every cell of a 4 x 4 grid lying inside the orbit holds a point
    zmax, vmax = -2 * p.qi, np.sqrt(2 * hg)
    ze, ve = np.linspace(0, zmax, 5), np.linspace(-vmax, vmax, 5)
    for i in range(4):
        for j in range(4):
            corners = [(ze[i + a], ve[j + b]) for a in (0, 1) for b in (0, 1)]
            if all(0.5 * cv**2 + potential(cz + p.qi, p.c3, p.c5) <= hg for cz, cv in corners):
                inside = (z >= ze[i]) & (z <= ze[i + 1]) & (v >= ve[j]) & (v <= ve[j + 1])
                assert inside.any(), (i, j)
    with pytest.raises(ParameterError, match="n_ic"):
        grazing_sample(p, 0)


def test_sweep_dataset_layout_and_regimes(small_sweep):
    ds = small_sweep
    assert ds["q"].dims == ("a", "ic", "sample") and ds["q"].shape == (3, 4, 16)
    assert ds["regime"].dims == ("a", "ic")
    for name in list(ds.data_vars) + list(ds.coords):
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
    assert ds["regime"].attrs["flag_meanings"].split() == list(REGIMES)
    np.testing.assert_array_equal(ds["regime"].attrs["flag_values"], np.arange(len(REGIMES)))
    counts = ds["regime_count"].values
    assert np.all(counts.sum(axis=1) == 4)
    reg = ds["regime"].values
    np.testing.assert_allclose(ds["rollover_fraction"].values, np.mean(reg == 0, axis=1))
    # a = 0.02: period-one without impact everywhere; the samples repeat one point
    assert regime_counts(ds, 0.02) == {"period_one": 4}
    q = ds["q"].values[0]
    assert np.max(np.ptp(q, axis=1)) < 1e-8
    # a = 0.094 (thesis Fig. 3.5(d)): not all capsize, and a period-4 orbit with two
    # impacts per cycle or a chaotic set is found
    safe = reg[1] != 0
    assert safe.any()
    kinds = {(REGIMES[r], int(k), int(m)) for r, k, m in zip(
        reg[1], ds["period"].values[1], ds["impacts_per_cycle"].values[1])}
    assert kinds & {("multi_periodic", 4, 2), ("chaotic", 0, -1)}
    # capsized trajectories have NaN samples and a capsize time
    cap = reg == 0
    assert np.all(np.isnan(ds["q"].values[cap])) and np.all(np.isfinite(ds["capsize_time"].values[cap]))
    assert ds["rollover_fraction"].values[2] >= 0.75
    assert onset(ds) == pytest.approx(0.094 if cap[1].any() else 0.12)
    periodic = np.isin(reg, [REGIMES.index(n) for n in PERIODIC_REGIMES])
    assert np.all(ds["lyapunov"].values[periodic] < 0)
    assert np.all(ds["period"].values[periodic] >= 1)


def test_sweep_is_split_invariant_and_roundtrips(small_sweep, tmp_path):
    p = RollParams(model="elastic", nu=0.88)
    part = bifurcation_sweep(p, "a", [0.12], n_ic=4, seed=0, settings=QUICK, n_samples=16,
                             threads=2)
    for name in ("q", "regime", "lyapunov", "zero_one", "settle_periods"):
        np.testing.assert_array_equal(part[name].values[0], small_sweep[name].values[2])
    path = write_netcdf(small_sweep, tmp_path / "s.nc", inputs={"test": 1})
    back = read_netcdf(path)
    np.testing.assert_array_equal(back["regime"].values, small_sweep["regime"].values)
    assert back.attrs["sweep_parameter"] == "a"


def test_nu_sweep_and_bad_input():
    p = RollParams(model="model2", e=0.8, a=0.08)
    ds = bifurcation_sweep(p, "nu", [0.6, 1.4], n_ic=2, settings=QUICK, n_samples=8)
    assert ds["q"].dims == ("nu", "ic", "sample")
    assert ds.attrs["a"] == 0.08 and "nu" not in ds.attrs
    # far from resonance the response is small: no capsize (thesis Fig. 3.24(a), (h))
    assert np.all(ds["rollover_fraction"].values == 0)
    with pytest.raises(ParameterError, match="parameter"):
        bifurcation_sweep(p, "zeta", [0.1])
    with pytest.raises(ParameterError, match="at least one value"):
        bifurcation_sweep(p, "a", [])
    with pytest.raises(ParameterError, match=r"a = 20.0 is out of range: allowed \[0.0, 10.0\]"):
        bifurcation_sweep(p, "a", [20.0], n_ic=1, settings=QUICK)


def test_golden_small_sweep(small_sweep):
    if os.environ.get("ROLL_REGEN_GOLDEN"):
        write_netcdf(small_sweep, GOLDEN, inputs={"golden": "bifurcation_small"})
    gold = read_netcdf(GOLDEN)
    for name in ("regime", "period", "impacts_per_cycle", "settle_periods", "regime_count"):
        np.testing.assert_array_equal(small_sweep[name].values, gold[name].values, err_msg=name)
    periodic = np.isin(gold["regime"].values, [REGIMES.index(n) for n in PERIODIC_REGIMES])
    np.testing.assert_allclose(small_sweep["q"].values[periodic], gold["q"].values[periodic],
                               atol=1e-8)
    np.testing.assert_allclose(small_sweep["lyapunov"].values[periodic],
                               gold["lyapunov"].values[periodic], atol=1e-6)


def test_bifurcation_figure(small_sweep, tmp_path):
    x, q = regime_points(small_sweep, "period_one")
    assert x.size == 1 and x[0] == pytest.approx(0.02)  # four ICs, one distinct point
    out = bifurcation_figure(small_sweep, tmp_path / "fig3_10.png", "3.10", "Bifurcation diagram.")
    img = Image.open(out)
    assert img.info["Title"] == "Fig. 3.10" and img.size[0] > 1000
    out2 = bifurcation_figure(small_sweep, tmp_path / "one.png", "3.10", "c", show_exponent=False)
    assert Image.open(out2).size[1] < img.size[1]


def test_config_translation():
    entry = {"thesis": "3.10", "model": "elastic", "e": 1.0, "sweep": "a", "nu": 0.88,
             "a": None, "start": 0.0, "stop": 0.14, "step": 0.02}
    assert sweeps.sweep_values(entry) == [0.0, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14]
    physics = {"zeta": 0.01, "gamma": 0.005, "c3": -1.1, "c5": 0.1, "qi": -0.4,
               "q_capsize": 1.0, "eqdamp_reading": "pi", "model1_jump": "delta_limit",
               "v_stick": 1e-7}
    numerics = {"steps_per_period": 64, "max_events_per_step": 256}
    block = {"n_ic": 3, "seed": 1, "n_samples": 8, "threads": 1,
             "classifier": {"settle_max": 1000, "lyap_periods": 300}, "diagrams": {"fig3_10": entry},
             "table": {"n_ic": 2, "seed": 0}}
    sweeps.check_block(block, physics)
    args = sweeps.sweep_arguments(entry, block, physics, numerics)
    assert args["parameter"] == "a" and args["params"].nu == 0.88 and args["n_ic"] == 3
    assert args["settings"].settle_max == 1000 and args["numerics"].steps_per_period == 64
    note = sweeps.run_note(entry, block, physics, numerics)
    assert "a = 0 to 0.14 in steps of 0.02" in note and "1000 periods" in note
    bad = {**block, "diagrams": {"fig3_10": {**entry, "stop": -1.0}}}
    with pytest.raises(ParameterError, match=r"bifurcation\.diagrams\.fig3_10\.stop"):
        sweeps.check_block(bad, physics)
    bad = {**block, "diagrams": {"fig3_10": {**entry, "nu": None}}}
    with pytest.raises(ParameterError, match=r"fig3_10\.nu is required"):
        sweeps.check_block(bad, physics)
    bad = {**block, "diagrams": {"fig3_10": {**entry, "stop": 20.0, "step": 5.0}}}
    with pytest.raises(ParameterError, match=r"fig3_10\.a = 15.0 is out of range"):
        sweeps.check_block(bad, physics)
    bad = {**block, "classifier": {"k_max": 0}}
    with pytest.raises(ParameterError, match=r"bifurcation\.classifier\.k_max = 0"):
        sweeps.check_block(bad, physics)


def test_schema_classifier_defaults_match_the_library():
    import yaml

    root = Path(__file__).resolve().parents[2]
    schema = yaml.safe_load((root / "workflow/schemas/config.schema.yaml").read_text())
    block = schema["properties"]["bifurcation"]["properties"]
    assert block["classifier"] == {"$ref": "#/$defs/classifier_settings"}
    assert schema["properties"]["panel_search"]["properties"]["classifier"] == block["classifier"]
    props = schema["$defs"]["classifier_settings"]["properties"]
    lib = ClassifySettings().as_dict()
    assert set(props) == set(lib)
    for key, value in lib.items():
        assert props[key]["default"] == value, key
        assert props[key]["description"], key
    config = yaml.safe_load((root / "config/config.yaml").read_text())["bifurcation"]
    for fig in config["diagrams"]:
        assert (root / "workflow/report" / f"{fig}.rst").is_file(), fig


def test_period_extremes_of_a_linear_oscillator():
    """The known answer: c3 = c5 = gamma = 0, barrier out of reach, steady state
    q = A sin(nu tau - phi), A = a / sqrt((1 - nu^2)^2 + (zeta nu)^2); after 400
    periods of settling the per-period extremes are +-A within the grid bound
    (pi / N)^2 / 2 (3e-4 relative at N = 128) plus the decayed transient."""
    from roll.integrate.trajectory import simulate
    from roll.mapping.bifurcation import period_extremes
    from roll.params import Numerics

    nu, zeta, a = 0.7, 0.05, 0.05
    p = RollParams(model="elastic", nu=nu, a=a, e=1.0, zeta=zeta, gamma=0.0, c3=0.0, c5=0.0,
                   qi=-0.9, q_capsize=5.0)
    A = a / np.sqrt((1 - nu**2) ** 2 + (zeta * nu) ** 2)
    num = Numerics(steps_per_period=128)
    settled = simulate(p, 0.0, 0.0, 400, num, dense=False).strobe[-1]
    hi, lo = period_extremes(p, [settled[0], np.nan], [settled[1], 0.0], 8, num)
    assert np.all(np.abs(hi[0] / A - 1.0) < 4e-4), hi[0] / A
    assert np.all(np.abs(-lo[0] / A - 1.0) < 4e-4), lo[0] / A
    assert np.all(np.isnan(hi[1])) and np.all(np.isnan(lo[1]))


def test_period_extremes_at_the_barrier_are_q_i():
    """A period with an impact has q_min = q_i exactly (elastic, nu = 0.88, a = 0.06,
    the period-1 impacting orbit of Fig. 3.10's bifurcation diagram)."""
    from roll.integrate.trajectory import simulate
    from roll.mapping.bifurcation import period_extremes

    p = RollParams(model="elastic", nu=0.88, a=0.06, e=1.0)
    end = simulate(p, 0.0, 0.0, 300, dense=False)
    hi, lo = period_extremes(p, [end.strobe[-1, 0]], [end.strobe[-1, 1]], 4)
    tail = simulate(p, float(end.strobe[-1, 0]), float(end.strobe[-1, 1]), 4, dense=False)
    assert tail.n_impacts == 1  # one impact in these 4 periods (the settled orbit)
    assert np.sum(lo[0] == p.qi) == 1
    assert np.all(hi[0] > 0.0) and np.all(lo[0] >= p.qi)
