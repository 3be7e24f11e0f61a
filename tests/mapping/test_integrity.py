"""Dynamical integrity measures (roll.mapping.integrity) on cases with known answers."""
import math

import numpy as np
import pytest
from scipy import ndimage

from roll.integrate.batch import run_batch
from roll.mapping.integrity import (compact_safe_set, dover_cliff, global_integrity,
                                    integral_integrity, integrity_factor, integrity_profile,
                                    local_integrity, minimal_fatal_shock)
from roll.mapping.sampling import basin_grid
from roll.params import ParameterError, RollParams

# a fine synthetic grid with unequal spacings (dz = 0.004, dv = 0.005)
Z0 = np.linspace(0.0, 0.8, 201)
DZ0 = np.linspace(-0.5, 0.5, 201)
ZZ, VV = np.meshgrid(Z0, DZ0, indexing="ij")
DIAG = math.hypot(Z0[1] - Z0[0], DZ0[1] - DZ0[0])  # one cell diagonal, 0.0064
R_DOM, C_DOM = 0.38, (0.4, 0.0)
INSIDE = (ZZ - C_DOM[0]) ** 2 + (VV - C_DOM[1]) ** 2 <= R_DOM**2
R, C = 0.2, (0.45, 0.05)
DISK = (ZZ - C[0]) ** 2 + (VV - C[1]) ** 2 <= R**2


def _with_fingers_and_blob():
    """The disk with two fingers (half-widths 0.02 and 0.025 < r = 0.03) and a
    detached blob of radius 0.05 > r."""
    s = DISK.copy()
    s |= (np.abs(VV - C[1]) < 0.02) & (ZZ > C[0]) & (ZZ < 0.76)
    s |= (np.abs(ZZ - C[0]) < 0.025) & (VV < C[1]) & (VV > -0.3)
    blob = (ZZ - 0.2) ** 2 + (VV + 0.25) ** 2 <= 0.05**2
    return (s | blob) & INSIDE


def test_unforced_system_gives_one_exactly():
    params = RollParams()  # the thesis's physics; unforced every inside point is safe
    z0, dz0, inside = basin_grid(params, 101)
    assert global_integrity(inside, inside) == 1.0
    for r in (0.0, 0.02, 0.1):
        assert integral_integrity(inside, inside, z0, dz0, r) == 1.0
    assert integrity_factor(inside, inside, z0, dz0) == 1.0


def test_local_integrity_of_a_disk():
    # at the centre: R within one cell diagonal
    assert abs(local_integrity(DISK, Z0, DZ0, C)[0] - R) <= DIAG
    # at distance d from the centre, in several directions: R - d within one diagonal
    pts, want = [], []
    for d in (0.05, 0.1, 0.15, 0.19):
        for th in (0.0, 0.7, 2.0, 4.0):
            pts.append((C[0] + d * math.cos(th), C[1] + d * math.sin(th)))
            want.append(R - d)
    lim = local_integrity(DISK, Z0, DZ0, pts)
    assert lim.shape == (16,)
    np.testing.assert_allclose(lim, want, atol=DIAG)
    # a non-safe cell, and a point off the grid: 0
    np.testing.assert_array_equal(local_integrity(DISK, Z0, DZ0, [(0.1, 0.4), (2.0, 0.0)]), 0.0)


def test_minimal_fatal_shock_counts_capsize_only():
    safe = DISK & INSIDE
    # from the centre the nearest capsized cell is beyond the disk's edge
    mfs = minimal_fatal_shock(safe, INSIDE, Z0, DZ0, [C, (0.4, -0.37), (2.0, 0.0)])
    assert abs(mfs[0] - R) <= DIAG
    # (0.4, -0.37) is inside, capsized: 0; off the grid: the distance to the nearest
    # capsized node, to half a cell diagonal
    assert mfs[1] == 0.0
    zz, vv = np.meshgrid(Z0, DZ0, indexing="ij")
    cap = INSIDE & ~safe
    nearest = np.min(np.hypot(zz[cap] - 2.0, vv[cap] - 0.0))
    assert nearest - DIAG <= mfs[2] <= nearest
    # nothing capsized: infinite; LIM still sees the domain's edge
    assert minimal_fatal_shock(INSIDE, INSIDE, Z0, DZ0, [C_DOM])[0] == math.inf
    assert abs(local_integrity(INSIDE, Z0, DZ0, C_DOM)[0] - R_DOM) <= DIAG


def test_integrity_factor_of_a_disk():
    # each radius within a cell diagonal: |IF - R/R_dom| <= DIAG / R_dom (0.017)
    assert abs(integrity_factor(DISK, INSIDE, Z0, DZ0) - R / R_DOM) <= DIAG / R_DOM


def test_opening_removes_thin_fingers():
    safe = _with_fingers_and_blob()
    r = 0.03
    gim = global_integrity(safe, INSIDE)
    assert gim > 1.05 * (R**2 + 0.05**2) / R_DOM**2  # the fingers count in the GIM ...
    opened = compact_safe_set(safe, Z0, DZ0, r)
    assert not opened[np.abs(ZZ - 0.7) < 0.004].any()  # ... and not after the opening
    # IIM = (disk + blob) / domain area within 3 %
    want = (R**2 + 0.05**2) / R_DOM**2
    assert integral_integrity(safe, INSIDE, Z0, DZ0, r) == pytest.approx(want, rel=0.03)
    # with a seed in the disk only, the blob (no seed) is not counted
    iim = integral_integrity(safe, INSIDE, Z0, DZ0, r, seeds=[C])
    assert iim == pytest.approx(R**2 / R_DOM**2, rel=0.03)
    # a seed in the blob adds it back; a seed off the grid selects nothing
    both = integral_integrity(safe, INSIDE, Z0, DZ0, r, seeds=[C, (0.2, -0.25)])
    assert both == pytest.approx(want, rel=0.03)
    assert not compact_safe_set(safe, Z0, DZ0, r, seeds=[(5.0, 5.0)]).any()
    # radius 0 is the identity
    np.testing.assert_array_equal(compact_safe_set(safe, Z0, DZ0, 0.0), safe)


@pytest.mark.parametrize("radius", [0.004, 0.013, 0.03, 0.05])
def test_opening_is_binary_opening_with_the_elliptic_disk(radius):
    """The distance-transform opening is scipy's binary_opening with the footprint
    i^2 dz^2 + j^2 dv^2 <= r^2 (cells beyond the grid not safe), node for node."""
    dz, dv = Z0[1] - Z0[0], DZ0[1] - DZ0[0]
    ri, rj = int(radius / dz + 1e-9), int(radius / dv + 1e-9)
    i = np.arange(-ri, ri + 1)[:, None] * dz
    j = np.arange(-rj, rj + 1)[None, :] * dv
    foot = i * i + j * j <= radius * radius * (1.0 + 1e-9)
    rng = np.random.default_rng(7)
    rough = _with_fingers_and_blob() & ~(rng.random(INSIDE.shape) < 0.02)  # with pin holes
    want = ndimage.binary_opening(rough, structure=foot)
    np.testing.assert_array_equal(compact_safe_set(rough, Z0, DZ0, radius), want)


def test_linear_oscillator_with_the_integrator():
    """q'' + zeta q' + q = a sin(nu t) with a barrier at q_i = -0.4: one attractor,
    the steady response q = A sin(nu t - phi); the domain H <= H_g is the disk of
    radius |q_i| about (z, z') = (-q_i, 0), so the LIM of the strobe point is the
    distance to that circle."""
    p = RollParams(c3=0.0, c5=0.0, gamma=0.0, zeta=0.1, qi=-0.4, nu=0.6, a=0.05)
    amp = p.a / math.hypot(1.0 - p.nu**2, p.zeta * p.nu)  # 0.0778
    phi = math.atan2(p.zeta * p.nu, 1.0 - p.nu**2)
    q_s, dq_s = -amp * math.sin(phi), amp * p.nu * math.cos(phi)
    assert amp < 0.2  # the steady response stays far from the barrier (no impacts)
    z0, dz0, inside = basin_grid(p, 41)
    iz, iv = np.nonzero(inside)
    res = run_batch(p, z0[iz] + p.qi, dz0[iv], 60, threads=1)
    assert not res.capsized.any()  # every inside point is safe
    assert res.n_impacts.max() == 0  # and none reaches the barrier
    # after 60 periods the transient (decay exp(-zeta t / 2) = 2e-14) is gone:
    # every run sits at the analytic strobe point to the RK4 error (< 1e-5)
    np.testing.assert_allclose(res.final, np.tile([q_s, dq_s], (iz.size, 1)), atol=1e-5)
    safe = np.zeros_like(inside)
    safe[iz, iv] = ~res.capsized
    point = (q_s - p.qi, dq_s)  # z = q - q_i
    want = abs(p.qi) - math.hypot(q_s, dq_s)  # 0.322
    cell = z0[1] - z0[0]  # 0.02 (= dz0[1] - dz0[0] here)
    assert abs(local_integrity(safe, z0, dz0, point)[0] - want) <= cell
    assert minimal_fatal_shock(safe, inside, z0, dz0, point)[0] == math.inf
    assert global_integrity(safe, inside) == 1.0
    assert integral_integrity(safe, inside, z0, dz0, 0.05, seeds=[point]) == 1.0


def test_integrity_profile_matches_single_calls():
    radii_disk = (0.3, 0.2, 0.1, 0.02)
    stack = np.array([((ZZ - 0.4) ** 2 + VV**2 <= rd**2) & INSIDE for rd in radii_disk])
    prof = integrity_profile(stack, INSIDE, Z0, DZ0, radii=(0.01, 0.05))
    assert prof["iim"].shape == (4, 2) and prof["gim"].shape == (4,)
    for k, s in enumerate(stack):
        assert prof["gim"][k] == global_integrity(s, INSIDE)
        assert prof["iim"][k, 1] == integral_integrity(s, INSIDE, Z0, DZ0, 0.05)
        assert prof["integrity_factor"][k] == integrity_factor(s, INSIDE, Z0, DZ0)
    # the disk of radius 0.02 < 0.05 is opened away entirely
    assert prof["iim"][3, 1] == 0.0 and prof["iim"][3, 0] > 0.0
    np.testing.assert_allclose(prof["gim"], np.square(radii_disk) / R_DOM**2, rtol=0.05)


def test_dover_cliff_of_a_tanh_profile():
    a = np.arange(0.0, 0.2, 0.002)
    iim = 0.5 * (1.0 - np.tanh((a - 0.1) / 0.005))
    a_c, width, fall = dover_cliff(a, iim)
    assert abs(a_c - 0.1) <= 0.001 + 1e-12  # half an a-step
    assert abs(width - 2 * math.atanh(0.8) * 0.005) <= 0.002  # 10-90 % width 0.011, one step
    assert fall == pytest.approx(1.0, abs=1e-6)
    # no drop: a rising or flat profile, or a fall below drop * max
    assert all(math.isnan(x) for x in dover_cliff(a, a))
    assert all(math.isnan(x) for x in dover_cliff(a, np.ones_like(a)))
    small = 1.0 - 0.3 * (a > 0.101)
    assert all(math.isnan(x) for x in dover_cliff(a, small, drop=0.5))
    assert dover_cliff(a, small, drop=0.2)[0] == pytest.approx(0.101)


def test_arguments_are_checked():
    with pytest.raises(ParameterError) as e:
        compact_safe_set(DISK, Z0, DZ0, -0.1)
    assert e.value.key == "radius"
    with pytest.raises(ParameterError) as e:
        global_integrity(DISK.astype(int), INSIDE)
    assert e.value.key == "safe"
    with pytest.raises(ParameterError) as e:
        local_integrity(DISK, Z0[:-1], DZ0, C)
    assert e.value.key == "z0"
    with pytest.raises(ParameterError) as e:
        global_integrity(DISK | ~INSIDE, INSIDE)  # safe outside the domain
    assert e.value.key == "safe"
    with pytest.raises(ParameterError) as e:
        integral_integrity(DISK & INSIDE, INSIDE, Z0, DZ0, 0.5)  # no compact calm set
    assert e.value.key == "radius"
    with pytest.raises(ParameterError) as e:
        local_integrity(DISK, Z0, DZ0, [(0.1, 0.2, 0.3)])
    assert e.value.key == "points"
    with pytest.raises(ParameterError) as e:
        dover_cliff([0.2, 0.1], [1.0, 0.0])
    assert e.value.key == "a"
