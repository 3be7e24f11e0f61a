"""The linear oscillator q'' + zeta q' + q = F(tau) driven by realisations (DOP853)."""
import numpy as np
import pytest
from scipy import integrate

from roll.excitation import realisation as R
from roll.excitation.spectrum import ForcingSpectrum, linear_response_variance

SP = ForcingSpectrum("pierson_moskowitz", nu_p=1.0, sigma_f=0.05, gamma=1.0, band_fraction=0.9)
M, K, WINDOW = 8, 512, 1000.0


@pytest.mark.parametrize("zeta", [0.05, 0.1])
def test_response_variance_matches_the_quadrature(zeta):
    """M = 8 records, each from rest, 20/zeta of transient dropped, then 1000 tau
    (159 natural periods) sampled every 0.25.  The plain time average of q^2 carries
    the beat of neighbouring components (a relative standard error ~ 3 % at this
    length, checked against its own spread); the control-variate estimate subtracts
    the record's analytic steady state x_ss (whose phase average is exactly
    sum amp^2 |H|^2 / 2) and is held to 2 %."""
    target = linear_response_variance(SP, zeta)
    nu, amp, ph = R.components(SP, 77, M, K)
    hfun = 1.0 / (1.0 - nu**2 + 1j * zeta * nu)

    def rhs(t, y):
        q, v = y[:M], y[M:]
        f = np.einsum("ik,ik->i", np.cos(nu * t + ph), amp)
        return np.concatenate([v, -zeta * v - q + f])

    t0 = 20.0 / zeta
    t_eval = np.arange(t0, t0 + WINDOW, 0.25)
    sol = integrate.solve_ivp(rhs, (0.0, t0 + WINDOW), np.zeros(2 * M), method="DOP853",
                              rtol=1e-8, atol=1e-10, t_eval=t_eval)
    assert sol.success
    q = sol.y[:M]
    x_ss = np.stack([(amp[i] * hfun[i] * np.exp(1j * ph[i])) @ np.exp(1j * np.outer(nu[i], t_eval))
                     for i in range(M)]).real
    assert np.max(np.abs(q - x_ss)) < 1e-4 * np.max(np.abs(x_ss))
    plain = np.mean(q**2, axis=1)
    se = np.std(plain, ddof=1) / np.sqrt(M)
    assert abs(plain.mean() - target) < 4 * se
    cv = plain - np.mean(x_ss**2, axis=1) + 0.5 * np.sum(amp**2 * np.abs(hfun) ** 2, axis=1)
    assert abs(cv.mean() / target - 1) < 0.02
