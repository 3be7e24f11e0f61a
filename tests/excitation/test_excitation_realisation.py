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


def test_components_lie_on_the_record_grid():
    """nu_k = k dnu, dnu = 2 pi / T_rec, every bin of the band, at least n_components of
    them; the record is at least the exposure; amp_k = sqrt(2 S dnu); the variance
    sum amp^2 / 2 is the Riemann sum of S_F (the same for every trajectory)."""
    n_per, n_steps = 20.0, 64
    comp = R.components(SEA, 3, 5, 128, n_per, n_steps)
    m = R.record_length(SEA, n_per, n_steps, 128)
    delta = R.step_size(0.9, n_steps) / 2
    assert m >= 2 * 20 * 64 + 1 and m * delta >= n_per * 2 * np.pi / 0.9
    dnu = 2 * np.pi / (m * delta)
    k = comp.nu / dnu
    np.testing.assert_allclose(k, np.round(k), rtol=0, atol=1e-9)
    lo, hi = SEA.band
    assert comp.nu.shape[1] >= 128 and np.all(np.diff(np.round(k), axis=1) == 1)
    assert comp.nu[0, 0] - dnu < lo <= comp.nu[0, 0] and comp.nu[0, -1] <= hi < comp.nu[0, -1] + dnu
    assert np.array_equal(comp.nu, np.broadcast_to(comp.nu[0], comp.nu.shape))
    np.testing.assert_allclose(comp.amp, np.sqrt(2 * SEA.density(comp.nu) * dnu), rtol=1e-15)
    assert np.all((comp.phase >= 0) & (comp.phase < 2 * np.pi))
    assert len({tuple(row) for row in comp.phase}) == 5
    var = 0.5 * np.sum(comp.amp**2, axis=1) / 0.05**2 - 1.0
    assert np.max(np.abs(var)) < 2e-3  # measured -2.3e-4 (K = 257)


def test_table_equals_the_exact_sum_at_the_grid_points():
    """One inverse FFT per trajectory: F itself at the grid points (measured 2e-14, the
    rounding of the cosine sums at tau ~ 1400), one whole period of the record."""
    tab = R.forcing_table(SEA, 9, [0, 1], 200.0, steps_per_period=128, n_components=256)
    m = R.record_length(SEA, 200.0, 128, 256)
    assert tab.shape == (2, m) and m >= 2 * 200 * 128 + 1
    h = R.step_size(0.9, 128)
    comp = R.components(SEA, 9, [0, 1], 256, 200.0, 128)
    j = np.arange(0, m, 7)
    for i in range(2):
        exact = R.forcing_at(_one(comp, i), j * (h / 2))
        assert np.max(np.abs(tab[i, j] - exact)) < 1e-12
        # periodic: F((M + j) h / 2) is the row's F(j h / 2)
        assert np.max(np.abs(R.forcing_at(_one(comp, i), (m + j[:50]) * (h / 2))
                             - tab[i, j[:50]])) < 1e-12


def test_interpolation_inside_a_step_is_within_the_bound():
    """The kernels' 11-point interpolant: within its bound, the bound not vacuous
    (measured ratio 0.24 at N = 32), eleventh order (halving h divides the error by
    ~2^11: measured 1830), at N = 128 at rounding level (2.5e-15), and the numba
    kernel's value equal to this numpy reference to rounding (measured 2.8e-15)."""
    from roll.integrate.forcing import table_value

    errs = {}
    for n in (32, 64, 128):
        tab = R.forcing_table(SEA, 5, [3], 20.0, steps_per_period=n, n_components=256)[0]
        h = R.step_size(0.9, n)
        c = _one(R.components(SEA, 5, [3], 256, 20.0, n), 0)
        tau = np.random.default_rng(0).uniform(0.0, 20 * 2 * np.pi / 0.9, 20000)
        got = R.interpolate_table(tab, h, tau)
        errs[n] = np.max(np.abs(got - R.forcing_at(c, tau)))
        if n == 32:
            bound = R.interpolation_bound(c.nu, c.amp, h)
            assert 0.05 * bound < errs[n] <= bound
        step = np.floor(tau[:2000] / h).astype(int)
        kern = np.array([table_value(tab, s, t - s * h, h) for s, t in zip(step, tau)])
        assert np.max(np.abs(kern - got[:2000])) < 1e-14
        for s in (0, 1, 7, tab.size // 2 - 1):  # the step's grid values, bit for bit
            assert [table_value(tab, s, o, h) for o in (0.0, 0.5 * h, h)] == list(
                tab[[2 * s, 2 * s + 1, (2 * s + 2) % tab.size]])
    assert 1000.0 < errs[32] / errs[64] < 4000.0
    assert errs[128] < 1e-14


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
