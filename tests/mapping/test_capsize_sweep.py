"""Capsize sweeps (roll.mapping.capsize_sweep): a sweep gathered from chunks equals the
one-chunk sweep bit for bit (in memory and through NetCDF), a sweep point equals
capsize_probability's estimate, prefix estimates, the forcing sample, bad input."""
import numpy as np
import pytest
import xarray as xr

from roll.excitation.ice import IceLoads
from roll.excitation.spectrum import ForcingSpectrum
from roll.io import read_netcdf, write_netcdf
from roll.mapping.capsize_probability import capsize_probability
from roll.mapping.capsize_sweep import (SweepPoint, capsize_sweep, chunk_rows, forcing_sample,
                                        gather_sweep, prefix_estimates, sweep_trajectories)
from roll.params import Numerics, ParameterError, RollParams

P = RollParams()
NUM = Numerics(64)
SEA = [ForcingSpectrum("jonswap", nu_p=0.94, sigma_f=s, gamma=3.3) for s in (0.05, 0.08)]
POINTS = [SweepPoint("model2", 0.8, SEA[0]), SweepPoint("model2", 0.8, SEA[1]),
          SweepPoint("elastic", 1.0, None, IceLoads(rate=1.0, mean=0.2, nu=0.94), nu_ref=0.94)]
VALUES = [0.05, 0.08, 0.1]
ARGS = dict(params=P, points=POINTS, values=VALUES, swept="sigma_f", seed=11, n=45, periods=12,
            numerics=NUM)


@pytest.fixture(scope="module")
def whole():
    return capsize_sweep(**ARGS)


def test_chunk_rows_cover_every_trajectory_once():
    rows = [chunk_rows(10, 3, i) for i in range(3)]
    assert rows == [(0, 3), (3, 6), (6, 10)]
    assert chunk_rows(7, 1, 0) == (0, 7)
    with pytest.raises(ParameterError):
        chunk_rows(5, 6, 0)


def test_gathered_chunks_equal_the_one_chunk_sweep_bit_for_bit(whole, tmp_path):
    parts = [sweep_trajectories(**ARGS, rows=chunk_rows(45, 2, i), chunk=7) for i in (1, 0)]
    xr.testing.assert_identical(gather_sweep(parts), whole)
    # through NetCDF, as the workflow's chunk and gather rules do
    files = []
    for i, part in enumerate(parts):
        files.append(write_netcdf(part, tmp_path / f"c{i}.nc", inputs={"chunk": i}))
    gathered = gather_sweep([read_netcdf(f) for f in files])
    for v in whole.variables:
        np.testing.assert_array_equal(gathered[v].values, whole[v].values, err_msg=v)
    assert 0 < int(whole.capsized_count.sum()) < 3 * 45  # capsizes and survivors


def test_a_point_is_capsize_probability(whole):
    one = capsize_probability(P.replace(model="model2", e=0.8), SEA[1], 11, 45, 12, NUM)
    j = 1
    np.testing.assert_array_equal(whole.capsize_time.values[j], one.capsize_time.values)
    for v in ("capsize_probability", "capsize_probability_lower", "capsize_probability_upper",
              "capsize_rate", "capsize_rate_lower", "capsize_rate_upper"):
        assert float(whole[v].values[j]) == float(one[v]), v
    np.testing.assert_array_equal(whole.survival.values[j], one.survival.values)
    assert whole.attrs["smallest_resolved_probability"] == one.attrs["smallest_resolved_probability"]
    # every point carries its specification
    assert list(whole.model.values) == ["model2", "model2", "elastic"]
    assert whole.spectrum.values[2] == "none" and np.isnan(whole.sigma_f.values[2])
    assert whole.ice_rate.values.tolist() == [0.0, 0.0, 1.0] and whole.seed.values.tolist() == [11] * 3


def test_prefix_estimates(whole):
    pre = prefix_estimates(whole, 0.08, [10, 45, 20])
    assert pre.n.values.tolist() == [10, 20, 45]
    assert float(pre.capsize_probability.sel(n=45)) == float(whole.capsize_probability.sel(point=0.08))
    k10 = int(np.isfinite(whole.capsize_time.sel(point=0.08).values[:10]).sum())
    assert float(pre.capsize_probability.sel(n=10)) == k10 / 10
    assert np.all(np.diff(pre.smallest_resolved_probability.values) < 0)


def test_forcing_sample_against_its_target():
    sea = ForcingSpectrum("jonswap", nu_p=0.94, sigma_f=0.05, gamma=3.3)
    ds = forcing_sample(sea, 1, 32, 200, Numerics(128))
    assert (ds.attrs["band_lower"], ds.attrs["band_upper"]) == sea.quantile_band(0.95)
    # 32 records x 200 periods, 32-period Hann segments: measured 10.5 % over 50 bins
    assert ds.attrs["band_bins"] >= 40 and ds.attrs["band_max_deviation"] < 0.2
    assert ds.attrs["sample_variance"] == pytest.approx(0.05**2, rel=0.05)  # measured 0.1 %
    assert ds.forcing.size == 200 * 256 + 1


@pytest.mark.parametrize("kw, key", [
    ({"values": [0.1]}, "values"),
    ({"points": []}, "points"),
    ({"rows": (40, 50)}, "rows"),
    ({"seed": 1.5}, "seed"),
    ({"n": 0}, "n"),
])
def test_bad_input_names_the_key(kw, key):
    with pytest.raises(ParameterError) as err:
        sweep_trajectories(**{**ARGS, **kw})
    assert err.value.key == key, str(err.value)


def test_sweep_datasets_pass_cf_1_10(whole, tmp_path):
    """The CF-1.10 check of tests/test_cf.py on a sweep over numbers and one over models
    (whose point coordinate is then the index: CF coordinates are numeric)."""
    from compliance_checker.runner import CheckSuite
    from test_cf import check_file

    suite = CheckSuite()
    suite.load_all_available_checkers()
    models = capsize_sweep(P, [SweepPoint(m, 0.8, SEA[1]) for m in ("model2", "rk")],
                           ["model2", "rk"], "model", 3, 8, 4, NUM)
    assert models.point.values.tolist() == [0, 1] and list(models.model.values) == ["model2", "rk"]
    for name, ds in (("sweep", whole), ("models", models)):
        check_file(suite, write_netcdf(ds, tmp_path / f"{name}.nc", inputs={"case": name}))
