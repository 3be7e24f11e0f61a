"""Stochastic averaging of the energy: the reference for the Monte Carlo capsize checks.

For the smooth system q'' + zeta q' + gamma q'|q'| + q + C3 q^3 + C5 q^5 = F(tau)
(no barrier) under a broad-band F of one-sided spectrum S_F and weak damping, the
energy H = q'^2/2 + V(q) is approximately a one-dimensional diffusion
dH = m(H) d tau + sqrt(D(H)) dB (Roberts 1982; Roberts & Spanos 1986, Sec. 5), with,
over the free orbit of energy H (period P(H), omega = 2 pi / P, q'(t) = sum_n
Re(c_n e^{i n omega t})):

    D(H) = (pi / 2) sum_{n >= 1} |c_n|^2 S_F(n omega),
    m(H) = -l(H) + (1 / (2 P)) d(P D) / dH,   l(H) = zeta <q'^2> + gamma <|q'|^3>,

(white noise S_F = S: D = pi S <q'^2>, m = -l + pi S / 2, the Ito drift).  With a
barrier q_i < 0 and H > V(q_i) the orbit is the impacting one (q from q_i to A and
back, period P_i(H)) and l gains (1 - e^2)(H - V(q_i)) / P_i: one impact per orbit,
each losing the fraction 1 - e^2 of the kinetic energy H - V(q_i) at the barrier.
That supposes the loss per orbit small against H (e close to 1) so that H is still
slow, and the impact rate that of the unperturbed impacting orbit.

The mean first-passage time T(H0) to H_c solves m T' + D T'' / 2 = -1, T'(0) = 0,
T(H_c) = 0:  T(H0) = int_{H0}^{H_c} dy / psi(y) int_0^y 2 psi(z) / D(z) dz, psi =
exp(int 2 m / D).  Here psi = P D exp(-int_0^H 2 l / D), so no derivative is taken
numerically and 2 psi / D = 2 P exp(...) is regular at H = 0.  Orbits are
parametrised by q = A sin(theta) (V(A) = H), in which t(theta) and q' are smooth.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate, interpolate, optimize

from roll.excitation.spectrum import ForcingSpectrum
from roll.params import ParameterError, check_range
from roll.physics import potential, vanishing_stability_angle

__all__ = ["OrbitStats", "orbit_stats", "EnergyDiffusion", "energy_diffusion",
           "mean_first_passage", "capsize_mean_first_passage"]


@dataclass(frozen=True)
class OrbitStats:
    """One orbit of energy H: ``period``, ``msq`` = <q'^2>, ``mcube`` = <|q'|^3>,
    ``harmonics`` |c_n|^2 for n = 1 .. len, ``impacting`` (whether it meets q_i)."""

    period: float
    msq: float
    mcube: float
    harmonics: np.ndarray
    impacting: bool


def _amplitude(h, c3, c5, q_top):
    return optimize.brentq(lambda a: float(potential(a, c3, c5)) - h, 0.0, q_top, xtol=1e-15,
                           rtol=1e-15)


def orbit_stats(h: float, c3: float = -1.1, c5: float = 0.1, qi: float | None = None,
                n_max: int = 64, n_theta: int = 8192, q_top: float | None = None) -> OrbitStats:
    """The statistics of the free (or, with ``qi`` and H > V(qi), the elastically
    impacting) orbit of energy ``h`` in (0, V(q_top)); ``n_max`` harmonics in [1, 4096],
    ``n_theta`` in [256, 2^20] grid points in theta.  ``q_top`` defaults to the
    vanishing-stability angle."""
    q_top = vanishing_stability_angle(c3, c5) if q_top is None else q_top
    check_range("q_top", q_top, 0.0, 1e3, lo_open=True)
    check_range("h", h, 0.0, float(potential(q_top, c3, c5)), lo_open=True, hi_open=True)
    n_max = check_range("n_max", n_max, 1, 4096, integer=True)
    n_theta = check_range("n_theta", n_theta, 256, 2**20, integer=True)
    a = _amplitude(h, c3, c5, q_top)
    impacting = qi is not None and -a < qi
    if qi is not None:
        check_range("qi", qi, -q_top, 0.0, hi_open=True)
    th_a, th_b = ((math.asin(qi / a), math.pi - math.asin(qi / a)) if impacting
                  else (0.0, 2 * math.pi))
    th = np.linspace(th_a, th_b, n_theta + 1)
    s2 = np.sin(th) ** 2
    g = a * a / 2 + c3 * a**4 * (1 + s2) / 4 + c5 * a**6 * (1 + s2 + s2 * s2) / 6
    dtdth = a / np.sqrt(2.0 * g)
    t = integrate.cumulative_simpson(dtdth, x=th, initial=0.0)
    period = float(t[-1])
    dq = a * np.cos(th)  # dq/dtheta = q' dt/dtheta
    qdot = np.cos(th) * np.sqrt(2.0 * g)
    msq = integrate.simpson(qdot * dq, x=th) / period
    mcube = integrate.simpson(qdot * qdot * np.abs(dq), x=th) / period
    omega = 2.0 * math.pi / period
    n = np.arange(1, n_max + 1)
    c = 2.0 / period * integrate.simpson(np.exp(-1j * omega * np.outer(n, t)) * dq, x=th, axis=1)
    return OrbitStats(period, float(msq), float(mcube), np.abs(c) ** 2, bool(impacting))


@dataclass(frozen=True)
class EnergyDiffusion:
    """The averaged energy process on the grid ``h`` (0 < h[0] < ... < h[-1] < H_c):
    ``period`` P, ``msq`` <q'^2>, ``diffusion`` D, ``loss`` l, ``drift`` m (the last
    from a finite difference of P D, for display), ``h_c`` and ``segments``, the
    (first, last) node of each stretch between jumps of D (see :func:`energy_diffusion`)."""

    h: np.ndarray
    period: np.ndarray
    msq: np.ndarray
    diffusion: np.ndarray
    loss: np.ndarray
    drift: np.ndarray
    h_c: float
    segments: tuple = ()


def energy_diffusion(spectrum: ForcingSpectrum, zeta: float, c3: float = -1.1, c5: float = 0.1,
                     gamma: float = 0.0, qi: float | None = None, e: float = 1.0,
                     h_c: float | None = None, n_h: int = 201, top: float = 1e-4,
                     n_theta: int = 4096) -> EnergyDiffusion:
    """D(H), l(H), m(H) on n_h (odd, 51 .. 20001) points from H_c 1e-6 to H_c (1 - top),
    spaced uniformly in ln(H_c - H),
    H_c = V(q_c) (q_c the vanishing-stability angle) unless ``h_c`` is given (it must be
    for C3 = C5 = 0); zeta, gamma in [0, 10], e in (0, 1], qi in (-q_c, 0)."""
    if not isinstance(spectrum, ForcingSpectrum):
        raise ParameterError("spectrum must be a ForcingSpectrum", "spectrum")
    check_range("zeta", zeta, 0.0, 10.0)
    check_range("gamma", gamma, 0.0, 10.0)
    check_range("e", e, 0.0, 1.0, lo_open=True)
    n_h = check_range("n_h", n_h, 51, 20001, integer=True)
    if n_h % 2 == 0:
        raise ParameterError(f"n_h = {n_h} must be odd (Simpson's rule)", "n_h")
    check_range("top", top, 1e-8, 0.1)
    n_theta = check_range("n_theta", n_theta, 256, 2**20, integer=True)
    q_c = vanishing_stability_angle(c3, c5)
    if h_c is None:
        if not math.isfinite(q_c):
            raise ParameterError("h_c must be given when the restoring moment has no root "
                                 "(allowed (0, inf))", "h_c")
        h_c = float(potential(q_c, c3, c5))
        q_top = q_c
    else:
        check_range("h_c", h_c, 0.0, None, lo_open=True)
        q_top = q_c if math.isfinite(q_c) else 1e3
        q_top = _amplitude(h_c, c3, c5, q_top) * (1 + 1e-12) if h_c < potential(q_top, c3, c5) \
            else q_top

    def stats(h, n_max=1):
        return orbit_stats(h, c3, c5, qi, n_max=n_max, n_theta=n_theta, q_top=q_top)

    lo, hi = spectrum.band
    v_qi = float(potential(qi, c3, c5)) if qi is not None else math.inf
    h_lo, h_top = 1e-6 * h_c, (1.0 - top) * h_c
    breaks = _breaks(stats, h_lo, h_top, top, (lo, hi), v_qi, n_h)
    hs, seg = _segment_grid(h_c, [h_lo, *breaks, h_top], n_h)
    per, msq, dif, loss, drift = (np.empty(hs.size) for _ in range(5))
    for k, h in enumerate(hs):
        st0 = stats(h)
        n_max = max(1, min(4096, int(hi * st0.period / (2 * math.pi)) + 1))
        st = stats(h, n_max)
        w = 2.0 * math.pi / st.period
        per[k], msq[k] = st.period, st.msq
        dif[k] = 0.5 * math.pi * float(np.sum(st.harmonics * spectrum.density(w * np.arange(
            1, n_max + 1))))
        loss[k] = zeta * st.msq + gamma * st.mcube
        if st.impacting:
            loss[k] += (1.0 - e * e) * (h - v_qi) / st.period
    for i0, i1 in seg:
        sl = slice(i0, i1 + 1)
        drift[sl] = -loss[sl] + np.gradient(per[sl] * dif[sl], hs[sl]) / (2.0 * per[sl])
    return EnergyDiffusion(hs, per, msq, dif, loss, drift, float(h_c), tuple(seg))


def _breaks(stats, h_lo, h_top, top, edges, v_qi, n_probe):
    """Energies in (h_lo, h_top) where D(H) jumps or kinks: n omega(H) crosses a band
    edge (n = 1 .. 8; S_F is cut there) and H = V(q_i) (the orbit starts to impact)."""
    h_c = h_top / (1.0 - top)
    probe = h_c - np.exp(np.linspace(math.log(h_c - h_lo), math.log(h_c - h_top), n_probe))
    omega = np.array([2.0 * math.pi / stats(h).period for h in probe])
    out = [v_qi] if h_lo < v_qi < h_top else []
    for n in range(1, 9):
        for edge in edges:
            g = n * omega - edge
            for j in np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)[0]:
                out.append(optimize.brentq(
                    lambda h: n * 2.0 * math.pi / stats(h).period - edge, probe[j],
                    probe[j + 1], xtol=1e-14 * probe[j + 1], rtol=1e-13))
    return sorted(out)


def _segment_grid(h_c, bounds, n_h):
    """Nodes uniform in ln(H_c - H) within each segment between ``bounds`` (ends
    nudged 1e-11 inwards so no node sits on a jump), about n_h in all, each segment odd
    and >= 5; returns the nodes and the (first, last) node index of each segment."""
    u = -np.log(h_c - np.asarray(bounds, dtype=float))
    share = np.diff(u) / (u[-1] - u[0])
    nodes, seg, i = [], [], 0
    for k in range(len(bounds) - 1):
        m = max(5, int(share[k] * n_h) | 1)
        a, b = bounds[k], bounds[k + 1]
        if k > 0:
            a += 1e-11 * (b - a)
        if k < len(bounds) - 2:
            b -= 1e-11 * (b - a)
        x = h_c - np.exp(np.linspace(math.log(h_c - a), math.log(h_c - b), m))
        nodes.append(x)
        seg.append((i, i + m - 1))
        i += m
    return np.concatenate(nodes), seg


def _cumulative(f, x, seg):
    """int_{x[0]}^{x} f: Simpson within each segment, the trapezoid across the gaps."""
    out = np.zeros_like(x)
    for k, (i0, i1) in enumerate(seg):
        if k > 0:
            p = i0 - 1
            out[i0] = out[p] + 0.5 * (f[p] + f[i0]) * (x[i0] - x[p])
        out[i0:i1 + 1] = out[i0] + integrate.cumulative_simpson(f[i0:i1 + 1], x=x[i0:i1 + 1],
                                                                initial=0.0)
    return out


def _outer_from_top(y, f):
    """int_y^top f on the grid (Simpson cumulative from the top end)."""
    cum = integrate.cumulative_simpson(f, x=y, initial=0.0)
    return cum[-1] - cum


def capsize_mean_first_passage(ed: EnergyDiffusion, h0: float = 0.0) -> float:
    """Mean first-passage time from H0 in [0, H_c) to H_c of the averaged process
    ``ed`` (reflecting at 0), with psi = P D exp(-int 2 l / D); the last sliver
    [H_c (1 - top), H_c] is added with the outer integrand of the grid's last point."""
    if not isinstance(ed, EnergyDiffusion):
        raise ParameterError("ed must be an EnergyDiffusion", "ed")
    check_range("h0", h0, 0.0, float(ed.h[-1]))
    if np.any(ed.diffusion <= 0):
        raise ParameterError("the spectrum vanishes at an orbit frequency (D(H) = 0 on the "
                             "grid): allowed only spectra covering the orbit frequencies",
                             "spectrum")
    h = ed.h
    seg = ed.segments or ((0, h.size - 1),)
    ratio = 2.0 * ed.loss / ed.diffusion
    # int_0^h: ratio -> 2 zeta / (pi S(1)) as h -> 0 (both ~ h): the first cell by its value
    phi = _cumulative(ratio, h, seg) + ratio[0] * h[0]
    phi -= phi[-1]  # psi's constant cancels; keep exponents <= 0 at the top
    inner_f = 2.0 * ed.period * np.exp(-phi)
    inner = _cumulative(inner_f, h, seg) + inner_f[0] * h[0]
    outer_f = inner * np.exp(phi) / (ed.period * ed.diffusion)
    outer = _cumulative(outer_f, h, seg)
    t_grid = outer[-1] - outer + outer_f[-1] * (ed.h_c - h[-1])
    if h0 <= h[0]:
        return float(t_grid[0] + outer_f[0] * (h[0] - h0))
    for i0, i1 in seg:  # a cubic spline within the segment holding h0 (T is smooth there)
        if h0 <= h[i1] or i1 == h.size - 1:
            sl = slice(i0, i1 + 1)
            return float(interpolate.CubicSpline(h[sl], t_grid[sl])(min(max(h0, h[i0]), h[i1])))
    return float(np.interp(h0, h, t_grid))


def mean_first_passage(drift, diffusion, h_c: float, h0: float = 0.0, n: int = 20001) -> float:
    """Mean first-passage time from H0 to H_c for drift m(H) and diffusion D(H) > 0
    (vectorised callables) with a reflecting end at H = 0, by Simpson quadrature of
    the double integral on n (odd, 101 .. 10^7) points."""
    check_range("h_c", h_c, 0.0, None, lo_open=True)
    check_range("h0", h0, 0.0, h_c)
    n = check_range("n", n, 101, 10**7, integer=True)
    if n % 2 == 0:
        raise ParameterError(f"n = {n} must be odd (Simpson's rule)", "n")
    h = np.linspace(0.0, h_c, n)
    m = np.broadcast_to(np.asarray(drift(h), dtype=float), h.shape)
    d = np.broadcast_to(np.asarray(diffusion(h), dtype=float), h.shape)
    if np.any(d <= 0) or not np.all(np.isfinite(m)):
        raise ParameterError("diffusion must be > 0 and drift finite on [0, h_c]", "diffusion")
    log_psi = integrate.cumulative_simpson(2.0 * m / d, x=h, initial=0.0)
    log_psi -= log_psi.max()
    inner = integrate.cumulative_simpson(2.0 * np.exp(log_psi) / d, x=h, initial=0.0)
    t_grid = _outer_from_top(h, inner * np.exp(-log_psi))
    return float(np.interp(h0, h, t_grid))
