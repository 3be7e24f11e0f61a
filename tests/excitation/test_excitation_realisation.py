"""Realisations: seeds, the table against the exact sum, interpolation, Welch."""
import numpy as np
import pytest
from scipy import signal

from roll.excitation import realisation as R
from roll.excitation.spectrum import ForcingSpectrum
from roll.params import ParameterError

SEA = ForcingSpectrum("jonswap", nu_p=0.9, sigma_f=0.05, gamma=3.3)


def _one(comp, i):
    return R.Components(comp.nu[i], comp.amp[i], comp.phase[i])


def test_trajectories_do_not_depend_on_the_batch():
    batch = R.forcing_table(SEA, 42, 100, 2.0, steps_per_period=32, n_components=64)
    alone = R.forcing_table(SEA, 42, np.arange(10, 20), 2.0, steps_per_period=32,
                            n_components=64)
    assert np.array_equal(alone, batch[10:20])
    chunks = np.concatenate([t for _, t in R.iter_forcing_tables(
        SEA, 42, 100, 2.0, steps_per_period=32, n_components=64, chunk=7)])
    assert np.array_equal(chunks, batch)
    other = R.forcing_table(SEA, 43, [10], 2.0, steps_per_period=32, n_components=64)
    assert not np.allclose(other[0], batch[10])


@pytest.mark.parametrize("seed", [1.5, "7", None, -1, True])
def test_non_integer_or_negative_seed_refused(seed):
    with pytest.raises(ParameterError) as err:
        R.components(SEA, seed, 3)
    assert err.value.key == "seed"


def test_components_fill_their_bins():
    comp = R.components(SEA, 3, 5, 128)
    lo, hi = SEA.band
    dnu = (hi - lo) / 128
    k = np.floor((comp.nu - lo) / dnu)
    assert np.array_equal(k, np.broadcast_to(np.arange(128), k.shape))
    np.testing.assert_allclose(comp.amp, np.sqrt(2 * SEA.density(comp.nu) * dnu), rtol=1e-15)
    assert np.all((comp.phase >= 0) & (comp.phase < 2 * np.pi))
    # the realisation's variance sum amp^2 / 2 is a stratified estimate of sigma_F^2:
    # with K = 256 its relative spread is 0.9 % (measured: 2.4 % at K = 128, 0.3 % at 512)
    comp = R.components(SEA, 3, 400, 256)
    var = 0.5 * np.sum(comp.amp**2, axis=1) / 0.05**2 - 1.0
    assert abs(var.mean()) < 2e-3 and np.max(np.abs(var)) < 0.04


def test_table_equals_the_exact_sum_at_the_grid_points():
    tab = R.forcing_table(SEA, 9, [0, 1], 200.0, steps_per_period=128, n_components=256)
    assert tab.shape == (2, 2 * 200 * 128 + 1)
    h = R.step_size(0.9, 128)
    comp = R.components(SEA, 9, [0, 1], 256)
    for i in range(2):
        exact = R.forcing_at(_one(comp, i), np.arange(tab.shape[1]) * (h / 2))
        assert np.max(np.abs(tab[i] - exact)) < 1e-12


def test_interpolation_inside_a_step_is_within_the_bound():
    n_per, n = 20.0, 128
    tab = R.forcing_table(SEA, 5, [3], n_per, steps_per_period=n, n_components=256)[0]
    h = R.step_size(0.9, n)
    c = _one(R.components(SEA, 5, [3], 256), 0)
    tau = np.random.default_rng(0).uniform(h, (tab.size - 3) * h / 2, 20000)
    err = np.max(np.abs(R.interpolate_table(tab, h, tau) - R.forcing_at(c, tau)))
    bound = R.interpolation_bound(c, h)
    assert err <= bound
    assert err > 0.05 * bound  # the bound is not vacuous (measured ratio ~ 0.2)
    # fourth order: halving h divides the error by ~16
    tab2 = R.forcing_table(SEA, 5, [3], n_per, steps_per_period=2 * n, n_components=256)[0]
    err2 = np.max(np.abs(R.interpolate_table(tab2, h / 2, tau) - R.forcing_at(c, tau)))
    assert 10.0 < err / err2 < 22.0


@pytest.mark.parametrize("name,gamma", [("pierson_moskowitz", 1.0), ("jonswap", 3.3)])
def test_welch_matches_the_target_over_the_95_percent_band(name, gamma):
    # 128 realisations x 1000 periods (6981 tau each), 512 components, F sampled at
    # h/2 = pi/(8 nu_p) (Nyquist 7.2 > nu_hi), Welch nperseg 512 (dnu = 0.028)
    sp = ForcingSpectrum(name, nu_p=0.9, sigma_f=0.05, gamma=gamma)
    dt = R.step_size(0.9, 8) / 2
    acc = 0.0
    for _, tab in R.iter_forcing_tables(sp, 2024, 128, 1000.0, steps_per_period=8,
                                        n_components=512, chunk=32):
        f, p = signal.welch(tab, fs=1.0 / dt, nperseg=512, axis=-1)
        acc = acc + p.sum(axis=0)
    nu, s = 2 * np.pi * f, acc / 128 / (2 * np.pi)  # one-sided per rad
    lo, hi = sp.quantile_band(0.95)
    band = (nu >= lo) & (nu <= hi)
    assert band.sum() > 40
    dev = s[band] / sp.density(nu[band]) - 1.0
    assert np.max(np.abs(dev)) < 0.05


def test_bad_table_arguments():
    for kw, key in ((dict(n_periods=-1.0), "n_periods"),
                    (dict(steps_per_period=4), "steps_per_period"),
                    (dict(n_components=4), "n_components")):
        args = dict(n_periods=1.0, steps_per_period=32, n_components=64) | kw
        with pytest.raises(ParameterError) as err:
            R.forcing_table(SEA, 1, 2, **args)
        assert err.value.key == key
