"""Batch kernel and safe-basin mapper."""
import numpy as np
import pytest

from roll.integrate.batch import run_batch
from roll.mapping.basins import BASIN_CAPSIZED, BASIN_OUTSIDE, BASIN_SAFE, compute_basin, stability_fraction
from roll.mapping.sampling import basin_grid
from roll.params import ParameterError, RollParams
from roll.physics import grazing_energy, potential
from roll.integrate.trajectory import simulate


def test_grid_covers_grazing_orbit():
    P = RollParams()
    z0, dz0, inside = basin_grid(P, 50)
    assert z0[0] == 0.0 and z0[-1] == pytest.approx(0.8)
    assert dz0[-1] == pytest.approx(np.sqrt(2 * grazing_energy()), rel=1e-15)
    assert inside.sum() == 1852  # end-point-inclusive 50 x 50 grid, H <= H_g
    # mask is exactly the energy test
    Z, D = np.meshgrid(z0, dz0, indexing="ij")
    H = 0.5 * D**2 + potential(Z + P.qi)
    np.testing.assert_array_equal(inside, H <= grazing_energy())


def test_batch_equals_scalar_kernel():
    P = RollParams(model="model2", nu=0.88, a=0.12, e=0.8)
    q0 = np.array([-0.39, -0.2, 0.0, 0.15, 0.3])
    dq0 = np.array([0.01, 0.2, -0.3, 0.1, 0.0])
    res = run_batch(P, q0, dq0, 60, keep_periods=5)
    for i in range(q0.size):
        tr = simulate(P, q0[i], dq0[i], 60, dense=False)
        assert res.status[i] == tr.status
        assert res.n_impacts[i] == tr.n_impacts
        assert res.tau_end[i] == tr.tau_end
        np.testing.assert_array_equal(res.strobe[i], tr.strobe[-5:])
        t0 = (60 - 4) * P.period
        assert res.impacts_window[i] == np.sum(tr.impact_time >= t0 * (1 - 1e-15))


@pytest.mark.parametrize("model", ["elastic", "model1", "model2"])
def test_basin_independent_of_thread_count(model):
    P = RollParams(model=model, nu=0.88, a=0.12, e=0.8)
    a = compute_basin(P, 21, 40, threads=1)
    b = compute_basin(P, 21, 40, threads=2)
    for v in a.data_vars:
        np.testing.assert_array_equal(a[v].values, b[v].values)
    assert a.attrs["stability_fraction"] == b.attrs["stability_fraction"]


def test_basin_contents_and_fraction():
    P = RollParams(model="elastic", nu=0.88, a=0.12)
    ds = compute_basin(P, 21, 60)
    basin = ds.basin.values
    inside = basin != BASIN_OUTSIDE
    assert inside.sum() == ds.attrs["n_inside"] == 305
    n_safe = int((basin == BASIN_SAFE).sum())
    assert 0 < n_safe < ds.attrs["n_inside"]  # a = 0.12 erodes part of the basin
    sf, se = stability_fraction(n_safe, ds.attrs["n_inside"])
    assert ds.attrs["stability_fraction"] == sf
    assert se == pytest.approx(np.sqrt(sf * (1 - sf) / 305))
    cap = basin == BASIN_CAPSIZED
    assert np.all(np.isfinite(ds.capsize_time.values[cap]))
    assert np.all(ds.capsize_time.values[cap] <= 60 * P.period)
    assert np.all(np.isnan(ds.capsize_time.values[~cap]))
    assert np.all(ds.n_impacts.values[~inside] == -1)


def test_small_forcing_keeps_whole_basin_safe():
    ds = compute_basin(RollParams(model="elastic", nu=0.88, a=0.02), 21, 50)
    assert ds.attrs["stability_fraction"] == 1.0


def test_basin_rejects_bad_grid():
    with pytest.raises(ParameterError, match="n"):
        compute_basin(RollParams(), 2, 10)
    with pytest.raises(ParameterError, match="threads"):
        compute_basin(RollParams(), 5, 10, threads=0)


@pytest.mark.parametrize("model, kw", [
    ("elastic", dict(nu=0.88, a=0.11)),
    ("model1", dict(nu=0.88, a=0.18, e=0.8)),
    ("model2", dict(nu=0.94, a=0.2, e=0.8)),
    ("rk", dict(nu=0.88, a=0.2, e=0.8)),
    ("eqdamp", dict(nu=1.0, a=0.15, e=0.8)),
    ("rk", dict(nu=0.5, a=0.3, e=0.3, qi=-0.05)),  # chatter and sticking
])
def test_lane_kernel_bit_identical_to_scalar(model, kw):
    """Lockstep lanes with refill must reproduce the scalar kernel exactly, for any
    lane width and thread count (capsize, impacts, sticking included)."""
    P = RollParams(model=model, **kw)
    z0, dz0, inside = basin_grid(P, 15)
    iz, iv = np.nonzero(inside)
    q0, dq0 = z0[iz] + P.qi, dz0[iv]
    ref = run_batch(P, q0, dq0, 30, keep_periods=4, kernel="scalar")
    assert ref.capsized.any() or ref.n_sticks.any()
    for L, threads in ((1, 1), (7, 2), (64, 1), (64, 2)):
        res = run_batch(P, q0, dq0, 30, keep_periods=4, kernel="lanes", lane_width=L,
                        threads=threads)
        np.testing.assert_array_equal(res.status, ref.status)
        np.testing.assert_array_equal(res.tau_end, ref.tau_end)
        np.testing.assert_array_equal(res.n_impacts, ref.n_impacts)
        np.testing.assert_array_equal(res.n_sticks, ref.n_sticks)
        np.testing.assert_array_equal(res.final, ref.final)
        np.testing.assert_array_equal(res.strobe, ref.strobe)
        np.testing.assert_array_equal(res.impacts_window, ref.impacts_window)
