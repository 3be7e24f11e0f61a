"""The target spectrum S_F(nu): normalisation, peak, band, bad input, sea-state mapping."""
import math

import numpy as np
import pytest
from scipy import integrate

from roll.excitation.spectrum import (ForcingSpectrum, elevation_spectrum, from_sea_state,
                                      slope_spectrum)
from roll.params import ParameterError


@pytest.mark.parametrize("name,gamma", [("jonswap", 3.3), ("jonswap", 1.0),
                                        ("pierson_moskowitz", 1.0)])
def test_integrates_to_sigma_squared_with_peak_at_nu_p(name, gamma):
    sp = ForcingSpectrum(name, nu_p=0.94, sigma_f=0.07, gamma=gamma)
    assert sp.variance() == pytest.approx(0.07**2, rel=1e-6)
    lo, hi = sp.band
    nu = np.linspace(lo, hi, 400001)
    assert integrate.simpson(sp.density(nu), x=nu) == pytest.approx(0.07**2, rel=1e-6)
    assert nu[np.argmax(sp.density(nu))] == pytest.approx(0.94, abs=2e-5)
    assert sp.density(lo * 0.999) == 0.0 and sp.density(hi * 1.001) == 0.0


def test_pierson_moskowitz_band_is_the_analytic_quantile():
    # untruncated PM: fraction below x = nu/nu_p is exp(-5/4 x^-4); tails 0.05 % each
    sp = ForcingSpectrum("pierson_moskowitz", nu_p=0.9, gamma=1.0)
    lo, hi = sp.band
    assert lo == pytest.approx(0.9 * (1.25 / -math.log(5e-4)) ** 0.25, rel=1e-6)
    assert hi == pytest.approx(0.9 * (1.25 / -math.log(1 - 5e-4)) ** 0.25, rel=1e-6)


@pytest.mark.parametrize("kwargs,key", [
    (dict(gamma=0.9), "gamma"),
    (dict(sigma_f=-0.01), "sigma_f"),
    (dict(nu_p=0.05), "nu_p"),
    (dict(nu_p=7.0), "nu_p"),
    (dict(name="bretschneider"), "spectrum"),
    (dict(name="pierson_moskowitz", gamma=3.3), "gamma"),
    (dict(name="wave_slope"), "nu_cut"),
])
def test_bad_input_names_the_key_and_range(kwargs, key):
    with pytest.raises(ParameterError) as err:
        ForcingSpectrum(**kwargs)
    assert err.value.key == key
    assert key in str(err.value)
    if key not in ("spectrum", "nu_cut"):
        assert "allowed" in str(err.value)


def test_dnv_elevation_spectrum_holds_hs_squared_over_16():
    # DNV-RP-C205: m0 = Hs^2/16 (to ~1 % for gamma in [1, 7] with A_gamma = 1 - 0.287 ln gamma)
    w = np.linspace(0.05, 60.0, 600001)
    for gamma in (1.0, 3.3):
        m0 = integrate.simpson(elevation_spectrum(w, 2.0, 8.0, gamma), x=w)
        assert m0 == pytest.approx(2.0**2 / 16.0, rel=0.015)


def test_sea_state_mapping_to_the_nondimensional_spectrum():
    hs, tp, gamma, wn, alpha0, phi_c = 0.05, 1.4, 3.3, 4.2, 0.8, math.radians(82.0)
    sp = from_sea_state(hs, tp, gamma, wn, alpha0=alpha0, phi_c=phi_c, cut=3.0)
    assert sp.nu_p == pytest.approx(2 * math.pi / tp / wn, rel=1e-12)
    lo, hi = sp.band
    assert hi == pytest.approx(3.0 * sp.nu_p, rel=1e-12)
    nu = np.linspace(lo * 1.001, hi * 0.999, 2001)
    direct = wn * (alpha0 / phi_c) ** 2 * slope_spectrum(wn * nu, hs, tp, gamma)
    np.testing.assert_allclose(sp.density(nu), direct, rtol=1e-8)
    assert sp.variance() == pytest.approx(sp.sigma_f**2, rel=1e-6)
