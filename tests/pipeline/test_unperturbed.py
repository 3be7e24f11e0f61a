"""Tests for roll.pipeline.unperturbed: the constant-energy orbits of Fig. 3.3."""
from __future__ import annotations

import math

import numpy as np
import pytest

from roll import physics
from roll.pipeline import unperturbed as F


def test_targets_are_the_unperturbed_figures():
    cfg = {"figures": {"fig3_02": {"kind": "potential"}, "fig3_03": {"kind": "orbits"},
                       "fig3_05": {"kind": "time_history"}}}
    assert F.targets(cfg) == ["results/figures/fig3_02.png", "results/figures/fig3_03.png"]


def _potential(z):
    return physics.zhuravlev_potential(z, -0.4, -1.1, 0.1)


def _check_on_level(z, dz, H):
    ok = np.isfinite(z)
    np.testing.assert_allclose(0.5 * dz[ok] ** 2 + _potential(z[ok]), H, atol=1e-12)


def test_level_set_below_grazing_is_two_closed_loops():
    z, dz = F.level_set_curves(0.03, _potential, -1.4, 1.4, n=201)
    parts = np.split(np.arange(z.size), np.flatnonzero(np.isnan(z)))
    loops = [np.array([i for i in p if not np.isnan(z[i])]) for p in parts]
    assert len(loops) == 2
    for idx in loops:
        assert z[idx[0]] == z[idx[-1]] and dz[idx[0]] == dz[idx[-1]] == 0.0  # closed, no gap
        assert np.all(np.abs(z[idx]) > 0)  # no impact
    _check_on_level(z, dz, 0.03)
    assert np.nanmin(z) == pytest.approx(-np.nanmax(z))  # mirror images


def test_level_set_above_grazing_crosses_the_barrier():
    H = 0.11
    z, dz = F.level_set_curves(H, _potential, -1.4, 1.4, n=401)
    assert not np.isnan(z).any()  # one closed loop
    _check_on_level(z, dz, H)
    Hg = physics.grazing_energy()
    at0 = np.interp(0.0, z[: z.size // 2 + 1], dz[: z.size // 2 + 1])
    assert at0 == pytest.approx(math.sqrt(2 * (H - Hg)), rel=1e-4)


def test_level_set_edge_cases():
    z, dz = F.level_set_curves(0.3, _potential, -1.4, 1.4)  # above the capsize level: open
    assert np.isnan(z).sum() == 1 and z[0] == -1.4
    z, dz = F.level_set_curves(-0.1, _potential, -1.4, 1.4)  # below the minimum: nothing
    assert z.size == 0 and dz.size == 0
    with pytest.raises(ValueError):
        F.level_set_curves(0.1, _potential, 1.0, -1.0)


def test_orbit_curves_grazing_is_dashed():
    Hg = physics.grazing_energy()
    orbits = F.orbit_curves([{"H": 0.11, "label": "impact orbit"}, {"H": "grazing", "label": ""}],
                            _potential, Hg, [-1.4, 1.4], n=101)
    assert [o["linestyle"] for o in orbits] == ["-", "--"]
    assert orbits[1]["H"] == Hg and orbits[1]["label"] is None
    _check_on_level(orbits[1]["z"], orbits[1]["dz"], Hg)
