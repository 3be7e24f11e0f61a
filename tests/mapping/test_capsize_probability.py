"""Monte Carlo capsize probability (roll.mapping.capsize_probability, roll capsize):
chunk-independent results, intervals with known values, survival bookkeeping,
initial states from the safe basin, bad input before any work."""
import math

import numpy as np
import pytest

from roll.cli import main
from roll.excitation.ice import IceLoads
from roll.excitation.spectrum import ForcingSpectrum
from roll.io import read_netcdf
from roll.mapping.capsize_probability import (capsize_probability, capsize_rate_interval,
                                              initial_states, smallest_resolved)
from roll.params import Numerics, ParameterError, RollParams
from roll.physics import grazing_energy, potential

P2 = RollParams(model="model2", e=0.8, nu=0.9, a=0.0)
SEA = ForcingSpectrum("jonswap", nu_p=0.9, sigma_f=0.06, gamma=3.3)
NUM = Numerics(64)


def test_known_interval_values():
    # Wilson at k = 0: z^2 / (n + z^2), z = 1.95996...; about 3.84 / n
    z2 = 1.959963984540054**2
    assert smallest_resolved(1000) == pytest.approx(z2 / (1000 + z2), rel=1e-9)
    # Garwood at k = 0: chi2_{0.975}(2) / 2 = -ln(0.025) = 3.6889 per unit exposure
    lo, hi = capsize_rate_interval(0, 100.0)
    assert lo == 0.0 and hi == pytest.approx(-math.log(0.025) / 100.0, rel=1e-9)
    lo, hi = capsize_rate_interval(10, 100.0)
    assert lo < 0.1 < hi and lo == pytest.approx(0.04795, rel=1e-3) and hi == pytest.approx(0.18390, rel=1e-3)


def test_chunks_do_not_change_the_result_and_bookkeeping_adds_up():
    a = capsize_probability(P2, SEA, 7, 48, 40, NUM, chunk=48)
    b = capsize_probability(P2, SEA, 7, 48, 40, NUM, chunk=13)
    for v in ("capsized", "capsize_time", "impacts", "survival"):
        np.testing.assert_array_equal(a[v].values, b[v].values)
    k = int(a.capsized.sum())
    assert 0 < k < 48, k  # the case has capsizes and survivors
    p = float(a.capsize_probability)
    assert p == k / 48 and float(a.capsize_probability_lower) < p < float(a.capsize_probability_upper)
    s = a.survival.values
    assert np.all(np.diff(s) <= 0) and s[-1] == pytest.approx(1 - p, abs=1e-15)
    T = 2 * math.pi / 0.9
    t = a.capsize_time.values[a.capsized.values == 1]
    assert np.all((t > 0) & (t <= 40 * T))
    # survival at the end of period k counts the capsizes before k T
    for kk in (5, 20, 40):
        assert s[kk - 1] == pytest.approx(1 - np.sum(t <= kk * T) / 48, abs=1e-15)
    exposure = (np.sum(t) + (48 - k) * 40 * T) / T
    assert float(a.capsize_rate) == pytest.approx(k / exposure, rel=1e-12)
    # a trajectory's result depends only on its index: 10..19 alone are rows 10..19
    sub = capsize_probability(P2, SEA, 7, 20, 40, NUM, chunk=20)
    np.testing.assert_array_equal(sub.capsize_time.values[10:20], a.capsize_time.values[10:20])


def test_basin_starts_lie_in_the_calm_water_safe_set():
    q0, dq0 = initial_states(P2, 3, np.arange(500), "basin")
    h = 0.5 * dq0**2 + potential(q0, P2.c3, P2.c5)
    assert np.all(h <= grazing_energy(P2.qi, P2.c3, P2.c5)) and np.all(q0 >= P2.qi)
    # uniform in the set: both halves of the z0 range are populated
    assert 0.3 < np.mean(q0 < 0.0) < 0.7
    q1, _ = initial_states(P2, 3, np.arange(250, 260), "basin")
    np.testing.assert_array_equal(q1, q0[250:260])
    assert np.all(initial_states(P2, 3, [0, 1], "rest")[0] == 0.0)


def test_ice_alone_and_more_ice_capsizes_more():
    calm = RollParams(model="elastic", e=1.0, nu=0.9, a=0.0)
    weak = capsize_probability(calm, None, 1, 40, 30, NUM,
                               IceLoads(rate=0.5, mean=0.02, nu=0.9))
    strong = capsize_probability(calm, None, 1, 40, 30, NUM,
                                 IceLoads(rate=2.0, mean=0.3, nu=0.9))
    assert float(weak.capsize_probability) == 0.0
    assert float(strong.capsize_probability) > 0.5
    assert weak.attrs["sea"] == "none" and weak.attrs["ice_rate"] == 0.5


@pytest.mark.parametrize("kw,key", [
    ({"spectrum": None}, "sea"),
    ({"n": 0}, "n"),
    ({"periods": 0}, "periods"),
    ({"start": "moon"}, "start"),
    ({"seed": -1}, "seed"),
    ({"ice": IceLoads(rate=1.0, nu=0.5)}, "ice.nu"),
    ({"chunk": 1_000_000, "n": 2_000_000, "periods": 1000}, "chunk"),
])
def test_bad_input_names_the_key(kw, key):
    args = {"params": P2, "spectrum": SEA, "seed": 0, "n": 10, "periods": 10}
    args.update(kw)
    with pytest.raises(ParameterError) as err:
        capsize_probability(numerics=NUM, **args)
    assert err.value.key == key, str(err.value)


def test_cli_capsize(tmp_path, capsys):
    out = tmp_path / "cap.nc"
    assert main(["capsize", "--sea", "jonswap", "--nu-p", "0.9", "--sigma", "0.06",
                 "--model", "model2", "--e", "0.8", "--n", "24", "--periods", "20",
                 "--steps-per-period", "64", "--threads", "1", "--out", str(out), "--quiet"]) == 0
    ds = read_netcdf(out)
    assert ds.attrs["model"] == "model2" and ds.attrs["n_trajectories"] == 24
    assert ds.attrs["nu"] == 0.9 and ds.sizes["period"] == 20
    assert "P(capsize within 20 T_p)" in capsys.readouterr().out
    for argv, option in ((["--sigma", "-1"], "--sigma"), (["--peak-gamma", "0.5"], "--peak-gamma"),
                         (["--nu-p", "9"], "--nu-p"), (["--sea", "none"], "--sea"),
                         (["--n", "0"], "--n")):
        bad = tmp_path / "bad.nc"
        with pytest.raises(SystemExit) as exit_:
            main(["capsize", *argv, "--out", str(bad), "--quiet"])
        assert exit_.value.code == 2 and not bad.exists()
        assert f"error: {option}:" in capsys.readouterr().err
