"""Stochastic averaging: orbit statistics, energy diffusion, mean first-passage times."""
import math

import numpy as np
import pytest
from scipy import integrate, optimize
from scipy.special import expi

from roll.excitation import averaging as A
from roll.excitation.spectrum import ForcingSpectrum
from roll.params import ParameterError
from roll.physics import potential

PM = ForcingSpectrum("pierson_moskowitz", nu_p=0.9, sigma_f=0.05, gamma=1.0)


@pytest.mark.parametrize("h0", [0.0, 0.4, 0.9])
def test_first_passage_with_constant_coefficients(h0):
    # m T' + s2 T''/2 = -1, T'(0) = 0, T(Hc) = 0:
    # T(H0) = (Hc - H0)/m - s2/(2 m^2) (exp(-2 m H0/s2) - exp(-2 m Hc/s2))
    m, s2, hc = 0.3, 0.05, 1.0
    t = A.mean_first_passage(lambda h: m + 0 * h, lambda h: s2 + 0 * h, hc, h0)
    exact = (hc - h0) / m - s2 / (2 * m * m) * (math.exp(-2 * m * h0 / s2)
                                                 - math.exp(-2 * m * hc / s2))
    assert t == pytest.approx(exact, rel=1e-6)
    t_neg = A.mean_first_passage(lambda h: -m + 0 * h, lambda h: 0.2 + 0 * h, hc, h0)
    mm, ss = -m, 0.2
    exact = (hc - h0) / mm - ss / (2 * mm * mm) * (math.exp(-2 * mm * h0 / ss)
                                                   - math.exp(-2 * mm * hc / ss))
    assert t_neg == pytest.approx(exact, rel=1e-6)


def test_orbit_period_parseval_and_impacting_period():
    h, c3, c5 = 0.05, -1.1, 0.1
    st = A.orbit_stats(h, c3, c5, n_max=200)
    a = optimize.brentq(lambda x: potential(x, c3, c5) - h, 0.0, 1.0, xtol=1e-15)
    def dt(q):  # dt/dq on the orbit of the current h
        return 1 / math.sqrt(max(2 * (h - potential(q, c3, c5)), 1e-300))
    quarter, _ = integrate.quad(dt, 0, a, limit=200, epsabs=0, epsrel=1e-12)
    assert st.period == pytest.approx(4 * quarter, rel=1e-9)
    assert 0.5 * st.harmonics.sum() == pytest.approx(st.msq, rel=1e-9)
    assert not st.impacting
    qi, h = -0.4, 0.15  # above H_g = V(qi) = 0.0730
    a = optimize.brentq(lambda x: potential(x, c3, c5) - h, 0.0, 1.0, xtol=1e-15)
    si = A.orbit_stats(h, c3, c5, qi=qi, n_max=400, n_theta=2**14)
    half, _ = integrate.quad(dt, qi, a, limit=200, epsabs=0, epsrel=1e-12)
    assert si.impacting and si.period == pytest.approx(2 * half, rel=1e-7)
    # q' jumps at the impact: Parseval converges as 1/n_max
    assert 0.5 * si.harmonics.sum() == pytest.approx(si.msq, rel=2e-3)


def test_linear_oscillator_chain_against_the_closed_form():
    # C3 = C5 = 0: c_1^2 = 2H, D = pi S(1) H = 2 a H, m = -zeta H + a, a = pi S(1)/2;
    # T(H0) = (Ein(zeta Hc / a) - Ein(zeta H0 / a)) / zeta, Ein(x) = Ei(x) - ln x - gamma_E
    zeta, hc = 0.02, 0.1
    ed = A.energy_diffusion(PM, zeta, c3=0.0, c5=0.0, h_c=hc, n_h=201)
    a = math.pi * float(PM.density(1.0)) / 2
    np.testing.assert_allclose(ed.diffusion, 2 * a * ed.h, rtol=1e-9)
    np.testing.assert_allclose(ed.period, 2 * math.pi, rtol=1e-9)
    np.testing.assert_allclose(ed.drift, -zeta * ed.h + a, rtol=1e-6)

    def ein(x):
        return expi(x) - math.log(x) - np.euler_gamma if x > 0 else 0.0
    for h0 in (0.0, 0.03):
        t = A.capsize_mean_first_passage(ed, h0)
        assert t == pytest.approx((ein(zeta * hc / a) - ein(zeta * h0 / a)) / zeta, rel=1e-6)


def test_impact_loss_lengthens_the_passage():
    kw = dict(c3=-1.1, c5=0.1, n_h=101, n_theta=4096)
    free = A.capsize_mean_first_passage(A.energy_diffusion(PM, 0.02, **kw))
    elastic = A.capsize_mean_first_passage(A.energy_diffusion(PM, 0.02, qi=-0.4, e=1.0, **kw))
    lossy = A.capsize_mean_first_passage(A.energy_diffusion(PM, 0.02, qi=-0.4, e=0.9, **kw))
    lossier = A.capsize_mean_first_passage(A.energy_diffusion(PM, 0.02, qi=-0.4, e=0.5, **kw))
    # measured: free 2197, e = 1: 86 (the impacting orbit is shorter and rich in
    # harmonics, so it takes more energy from the sea), e = 0.9: 113, e = 0.5: 341
    assert 0 < elastic < free
    assert elastic < 0.9 * lossy < 0.9 * lossier / 1.5


def test_bad_input():
    with pytest.raises(ParameterError) as err:
        A.energy_diffusion(PM, -0.1)
    assert err.value.key == "zeta"
    with pytest.raises(ParameterError) as err:
        A.energy_diffusion(PM, 0.1, c3=0.0, c5=0.0)
    assert err.value.key == "h_c"
    with pytest.raises(ParameterError) as err:
        A.mean_first_passage(lambda h: 0 * h, lambda h: 0 * h, 1.0)
    assert err.value.key == "diffusion"
    with pytest.raises(ParameterError) as err:
        A.orbit_stats(0.3)
    assert err.value.key == "h"
