"""The one-sided spectrum S_F(nu) of the nondimensional roll moment F(tau) of eq. 3.3.

A JONSWAP-shaped spectrum in the frequency ratio nu (rad per unit tau, tau = omega_n t)
with peak nu_p and peak enhancement gamma (gamma = 1: Pierson-Moskowitz), the peak
width sigma = 0.07 below and 0.09 above the peak (DNV-RP-C205, Sec. 3.5.5), truncated
to the band [nu_lo, nu_hi] that holds ``band_fraction`` (99.9 %) of the untruncated
shape's variance (equal tails) and normalised so that its integral over that band is
sigma_F^2 exactly.  ``"wave_slope"`` is the nondimensional wave-slope spectrum of a
dimensional JONSWAP sea (nu^4 times the JONSWAP shape, cut off at ``nu_cut``, since
its nu^-1 tail holds an unbounded variance); :func:`from_sea_state` builds it from
Hs [m], Tp [s] and the chapter-5 model's omega_n (docs/random_seas.md).

Convention: one-sided in angular frequency, variance = int_0^inf S_F(nu) dnu.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate

from roll.params import ParameterError, check_range

__all__ = [
    "SPECTRA",
    "linear_response_variance",
    "G",
    "ForcingSpectrum",
    "jonswap_shape",
    "elevation_spectrum",
    "slope_spectrum",
    "from_sea_state",
]

SPECTRA = ("jonswap", "pierson_moskowitz", "wave_slope")
G = 9.81
NU_P_RANGE = (0.1, 5.0)
GAMMA_RANGE = (1.0, 10.0)
SIGMA_RANGE = (0.0, 10.0)
_SIG_LO, _SIG_HI = 0.07, 0.09


def jonswap_shape(x, gamma=1.0):
    """Unnormalised JONSWAP shape in x = omega / omega_p (or nu / nu_p):
    x^-5 exp(-5/4 x^-4) gamma^exp(-(x - 1)^2 / (2 sigma^2)), sigma = 0.07 (x <= 1)
    or 0.09 (x > 1); zero at x <= 0."""
    x = np.asarray(x, dtype=float)
    out = np.zeros_like(x)
    pos = x > 0
    xp = x[pos]
    sig = np.where(xp <= 1.0, _SIG_LO, _SIG_HI)
    r = np.exp(-((xp - 1.0) ** 2) / (2.0 * sig**2))
    out[pos] = xp**-5 * np.exp(-1.25 * xp**-4) * gamma**r
    return out


def _shape(name, x, gamma):
    s = jonswap_shape(x, gamma)
    return s * x**4 if name == "wave_slope" else s


def _cumulative(name, gamma, x_hi):
    """Fraction-free integral of the shape over (0, x] by adaptive quadrature."""
    def f(x):
        return float(_shape(name, np.array([x]), gamma)[0])
    pts = [p for p in (0.8, 1.0, 1.2) if p < x_hi]
    val, _ = integrate.quad(f, 0.0, x_hi, points=pts or None, limit=400, epsabs=0.0,
                            epsrel=1e-12)
    return val


@dataclass(frozen=True)
class ForcingSpectrum:
    """The target one-sided spectrum S_F(nu) of F(tau) (see the module docstring).

    ``name`` one of :data:`SPECTRA`; ``nu_p`` the peak of the JONSWAP shape in
    [0.1, 5]; ``sigma_f`` the standard deviation of F in [0, 10]; ``gamma`` in
    [1, 10] (must be 1 for ``"pierson_moskowitz"``); ``nu_cut`` (``"wave_slope"``
    only, > nu_p) the upper band edge; ``band_fraction`` in [0.9, 0.99999]."""

    name: str = "jonswap"
    nu_p: float = 0.9
    sigma_f: float = 0.05
    gamma: float = 3.3
    nu_cut: float | None = None
    band_fraction: float = 0.999

    def __post_init__(self):
        if self.name not in SPECTRA:
            raise ParameterError(
                f"spectrum = {self.name!r} is not one of {', '.join(SPECTRA)}", "spectrum")
        check_range("nu_p", self.nu_p, *NU_P_RANGE)
        check_range("sigma_f", self.sigma_f, *SIGMA_RANGE)
        check_range("gamma", self.gamma, *GAMMA_RANGE)
        check_range("band_fraction", self.band_fraction, 0.9, 0.99999)
        if self.name == "pierson_moskowitz" and self.gamma != 1.0:
            raise ParameterError(
                f"gamma = {self.gamma!r} is out of range: allowed [1, 1] for "
                "spectrum pierson_moskowitz", "gamma")
        if self.name == "wave_slope":
            if self.nu_cut is None:
                raise ParameterError("nu_cut must be given for spectrum wave_slope "
                                     f"(allowed ({self.nu_p}, {50 * self.nu_p}])", "nu_cut")
            check_range("nu_cut", self.nu_cut, self.nu_p, 50.0 * self.nu_p, lo_open=True)
        elif self.nu_cut is not None:
            raise ParameterError(f"nu_cut = {self.nu_cut!r}: only spectrum wave_slope "
                                 "takes a cut-off (allowed: None)", "nu_cut")
        object.__setattr__(self, "_band", self._compute_band())
        lo, hi = self._band
        total = _cumulative(self.name, self.gamma, hi / self.nu_p) - _cumulative(
            self.name, self.gamma, lo / self.nu_p)
        object.__setattr__(self, "_norm", total * self.nu_p)

    def _compute_band(self):
        """Equal-tail quantiles of the shape's cumulative, tabulated on a fine grid in
        x = nu / nu_p (the band edges are a definition; the normalisation is exact)."""
        tail = 0.5 * (1.0 - self.band_fraction)
        x_top = self.nu_cut / self.nu_p if self.name == "wave_slope" else 200.0
        x = np.geomspace(0.05, x_top, 200001)
        cum = integrate.cumulative_trapezoid(_shape(self.name, x, self.gamma), x, initial=0.0)
        if self.name != "wave_slope":
            cum[-1] += 0.2 * x_top**-4  # the x^-5 tail beyond x_top
        cum /= cum[-1]
        x_lo = float(np.interp(tail, cum, x))
        if self.name == "wave_slope":
            return (x_lo * self.nu_p, float(self.nu_cut))
        return (x_lo * self.nu_p, float(np.interp(1.0 - tail, cum, x)) * self.nu_p)

    @property
    def band(self) -> tuple[float, float]:
        """(nu_lo, nu_hi): the band holding ``band_fraction`` of the shape's variance."""
        return self._band

    def density(self, nu):
        """S_F(nu), zero outside :attr:`band`; its integral over the band is sigma_f^2."""
        nu = np.asarray(nu, dtype=float)
        lo, hi = self._band
        s = _shape(self.name, nu / self.nu_p, self.gamma)
        inside = (nu >= lo) & (nu <= hi)
        return np.where(inside, self.sigma_f**2 * s / self._norm, 0.0)

    def variance(self) -> float:
        """int S_F dnu over the band by adaptive quadrature (= sigma_f^2 to ~1e-10)."""
        lo, hi = self._band
        pts = [p for p in (0.8 * self.nu_p, self.nu_p, 1.2 * self.nu_p) if lo < p < hi]
        val, _ = integrate.quad(lambda v: float(self.density(v)), lo, hi, points=pts,
                                limit=400, epsabs=0.0, epsrel=1e-12)
        return val

    def quantile_band(self, fraction: float) -> tuple[float, float]:
        """The band (equal tails) holding ``fraction`` of sigma_f^2, fraction in (0, 1)."""
        check_range("fraction", fraction, 0.0, 1.0, lo_open=True, hi_open=True)
        lo, hi = self._band
        grid = np.linspace(lo, hi, 40001)
        cum = integrate.cumulative_trapezoid(self.density(grid), grid, initial=0.0)
        cum /= cum[-1]
        tail = 0.5 * (1.0 - fraction)
        return float(np.interp(tail, cum, grid)), float(np.interp(1.0 - tail, cum, grid))


def _check_sea(hs, tp, gamma):
    check_range("hs", hs, 0.0, 30.0, lo_open=True)
    check_range("tp", tp, 0.0, 60.0, lo_open=True)
    check_range("gamma", gamma, *GAMMA_RANGE)


def elevation_spectrum(omega, hs, tp, gamma=3.3):
    """DNV-RP-C205 JONSWAP wave-elevation spectrum S_eta(omega) [m^2 s / rad]:
    (1 - 0.287 ln gamma) 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega/omega_p)^-4)
    gamma^exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)), omega_p = 2 pi / Tp."""
    _check_sea(hs, tp, gamma)
    wp = 2.0 * math.pi / tp
    a_g = 1.0 - 0.287 * math.log(gamma)
    x = np.asarray(omega, dtype=float) / wp
    return a_g * 5.0 / 16.0 * hs**2 / wp * jonswap_shape(x, gamma)


def slope_spectrum(omega, hs, tp, gamma=3.3, g=G):
    """Deep-water wave-slope spectrum S_theta(omega) = omega^4 / g^2 S_eta(omega) [rad^2 s]."""
    check_range("g", g, 0.0, 100.0, lo_open=True)
    omega = np.asarray(omega, dtype=float)
    return omega**4 / g**2 * elevation_spectrum(omega, hs, tp, gamma)


def from_sea_state(hs, tp, gamma, omega_n, alpha0=1.0, phi_c=math.radians(82.0),
                   cut=3.0, g=G) -> ForcingSpectrum:
    """The nondimensional forcing spectrum of the chapter-5 model in a JONSWAP sea.

    xi(t) = alpha0 omega_n^2 theta(t) (roll moment per inertia = stiffness x effective
    wave slope), F(tau) = xi / (omega_n^2 phi_c) = (alpha0 / phi_c) theta(tau / omega_n),
    so S_F(nu) = omega_n (alpha0 / phi_c)^2 S_theta(omega_n nu), nu_p = omega_p / omega_n,
    cut off at ``cut`` x nu_p; sigma_f is the square root of its integral over the band."""
    _check_sea(hs, tp, gamma)
    check_range("omega_n", omega_n, 0.0, 100.0, lo_open=True)
    check_range("alpha0", alpha0, 0.0, 10.0, lo_open=True)
    check_range("phi_c", phi_c, 0.0, math.pi, lo_open=True)
    check_range("cut", cut, 1.0, 50.0, lo_open=True)
    nu_p = 2.0 * math.pi / tp / omega_n
    probe = ForcingSpectrum("wave_slope", nu_p=nu_p, sigma_f=1.0, gamma=gamma,
                            nu_cut=cut * nu_p)
    lo, hi = probe.band
    scale = omega_n * (alpha0 / phi_c) ** 2
    var, _ = integrate.quad(lambda v: scale * float(slope_spectrum(omega_n * v, hs, tp, gamma, g)),
                            lo, hi, points=[nu_p], limit=400, epsabs=0.0, epsrel=1e-12)
    sigma_f = math.sqrt(var)
    check_range("sigma_f", sigma_f, *SIGMA_RANGE)
    return ForcingSpectrum("wave_slope", nu_p=nu_p, sigma_f=sigma_f, gamma=gamma,
                           nu_cut=cut * nu_p)


def linear_response_variance(spectrum: ForcingSpectrum, zeta: float) -> float:
    """Stationary variance of q for the linear oscillator q'' + zeta q' + q = F(tau)
    under ``spectrum``: int S_F(nu) / ((1 - nu^2)^2 + (zeta nu)^2) dnu over its band
    (adaptive quadrature to 1e-10 relative, the resonance nu = 1 a break point): the
    known answer the realisations and the kernels are checked against."""
    check_range("zeta", zeta, 0.0, 10.0, lo_open=True)
    lo, hi = spectrum.band
    points = [1.0] if lo < 1.0 < hi else None
    val, _ = integrate.quad(
        lambda v: float(spectrum.density(v)) / ((1 - v * v) ** 2 + (zeta * v) ** 2),
        lo, hi, points=points, limit=500, epsabs=0.0, epsrel=1e-10)
    return float(val)
