"""Initial conditions inside the grazing orbit H <= H_g (thesis section 3.3).

Every mapper starts from one of two samplings of the domain the thesis's safe
basins cover, (z0, z0') = (q0 - q_i, q0') with z0 in [0, -2 q_i] and
|z0'| <= sqrt(2 H_g), H = z0'^2/2 + V(q0) <= H_g (the grazing orbit,
:func:`roll.physics.grazing_energy`):

* :func:`basin_grid` - the regular n x n grid of the basin pictures (Fig. 3.4),
  end points included; points outside the orbit are flagged, not integrated;
* :func:`grazing_sample` - a seeded, space-filling (Halton, bases 2 and 3, with a
  Cranley-Patterson rotation) sample of n points inside the orbit, for the
  bifurcation sweeps, the regime claims and the regime searches.  Halton: Numer.
  Math. 2 (1960) 84; Cranley & Patterson, SIAM J. Numer. Anal. 13 (1976) 904.
"""
from __future__ import annotations

import math

import numpy as np

from roll.params import RollParams, check_periods, check_range
from roll.physics import grazing_energy, potential

__all__ = ["basin_grid", "grazing_sample"]


def basin_grid(params: RollParams, n: int):
    """The n x n basin grid over (z0, z0') = (q0 - q_i, q0'): z0 in [0, -2 q_i],
    z0' in [-sqrt(2 H_g), sqrt(2 H_g)], end points included (thesis section 3.3).
    Returns (z0, dz0, inside) with inside[i, j] (H <= H_g) for (z0[i], dz0[j])."""
    n = check_periods("n", n, 3, 4001)
    hg = grazing_energy(params.qi, params.c3, params.c5)
    vmax = np.sqrt(2.0 * hg)
    z0 = np.linspace(0.0, -2.0 * params.qi, n)
    dz0 = np.linspace(-vmax, vmax, n)
    Z, D = np.meshgrid(z0, dz0, indexing="ij")
    H = 0.5 * D**2 + potential(Z + params.qi, params.c3, params.c5)
    return z0, dz0, H <= hg


def _halton(i: np.ndarray, base: int) -> np.ndarray:
    """Radical inverse of the integers ``i`` in ``base`` (van der Corput)."""
    f = np.ones(i.shape)
    r = np.zeros(i.shape)
    i = i.copy()
    while np.any(i > 0):
        f = f / base
        r = r + f * (i % base)
        i = i // base
    return r


def grazing_sample(params: RollParams, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """``n`` initial conditions (z0, z0') inside the grazing orbit H <= H_g.

    A Halton sequence (bases 2, 3) with a seeded random shift modulo 1
    (Cranley-Patterson rotation) fills the box z0 in [0, -2 q_i],
    z0' in [-sqrt(2 H_g), sqrt(2 H_g)]; points outside the orbit are skipped and
    the first ``n`` inside are returned.  Space-filling (low discrepancy) and
    reproducible: the same (qi, c3, c5, n, seed) always give the same points.
    """
    n = check_periods("n_ic", n, 1, 100000)
    check_range("seed", seed, 0, 2**32 - 1, integer=True)
    hg = grazing_energy(params.qi, params.c3, params.c5)
    vmax = math.sqrt(2.0 * hg)
    shift = np.random.default_rng(int(seed)).random(2)
    zs, vs = [], []
    start = 1
    while len(zs) < n:
        i = np.arange(start, start + 4 * n)
        u = (_halton(i, 2) + shift[0]) % 1.0
        w = (_halton(i, 3) + shift[1]) % 1.0
        z = u * (-2.0 * params.qi)
        v = (2.0 * w - 1.0) * vmax
        inside = 0.5 * v * v + potential(z + params.qi, params.c3, params.c5) <= hg
        zs.extend(z[inside])
        vs.extend(v[inside])
        start += 4 * n
    return np.array(zs[:n]), np.array(vs[:n])
