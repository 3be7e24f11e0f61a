"""Attractor labels from stroboscopic samples and basin sweeps."""
import numpy as np
import xarray as xr

from roll.analysis.periods import window_period
from roll.mapping.attractors import label_attractors
from roll.mapping.basins import basin_sweep
from roll.params import RollParams


def _cycle(points, K, noise=0.0, seed=0):
    rng = np.random.default_rng(seed)
    pts = np.array(points, float)
    x = np.array([pts[j % len(pts)] for j in range(K)])
    return x + noise * rng.standard_normal(x.shape)


def test_window_period_smallest_k():
    assert window_period(_cycle([[0.1, 0.2]], 64)) == 1
    assert window_period(_cycle([[0.1, 0.2], [-0.1, 0.3], [0.05, -0.2]], 64, noise=1e-6)) == 3
    # a period-6 cycle is not reported as period 3 or 2
    six = [[0.1 * np.cos(j), 0.1 * np.sin(j)] for j in range(6)]
    assert window_period(_cycle(six, 64)) == 6
    # noise above the tolerance (1e-3 of the extent, at least 1e-4): no period
    assert window_period(_cycle([[0.1, 0.2], [-0.1, 0.3]], 64, noise=1e-2)) == 0
    assert window_period(np.full((64, 2), np.nan)) == 0


def test_label_attractors_groups_same_cycle_whatever_the_phase():
    a = _cycle([[0.1, 0.2], [-0.1, 0.3]], 64)
    b = _cycle([[-0.1, 0.3], [0.1, 0.2]], 64)  # same 2-cycle, other phase
    c = _cycle([[0.3, 0.0]], 64)
    d = _cycle([[0.1, 0.2], [-0.1, 0.3]], 64, noise=0.05, seed=3)  # not periodic
    strobe = np.stack([a, b, c, d, a])
    safe = np.array([True, True, True, True, False])
    imp = np.array([63, 63, 0, 10, 0])
    labels, period, ipp, table = label_attractors(strobe, imp, safe)
    assert labels[0] == labels[1] >= 1
    assert labels[2] >= 1 and labels[2] != labels[0]
    assert labels[3] == 0 and labels[4] == -1
    assert list(period[:4]) == [2, 2, 1, 0]
    m = labels[0] - 1
    assert table.period[m] == 2 and table.impacts_per_period[m] == 1.0 and table.count[m] == 2
    assert table.q[m] == -0.1  # representative: smallest q of the cycle


def test_sweep_chunking_is_exact():
    """A sweep split into chunks of a and concatenated equals the whole sweep."""
    P = RollParams(model="model1", nu=0.88, e=0.8)
    a = [0.08, 0.12, 0.16]
    whole = basin_sweep(P, a, 15, 40)
    parts = [basin_sweep(P, a[:1], 15, 40), basin_sweep(P, a[1:], 15, 40)]
    joined = xr.concat(parts, dim="a", data_vars="minimal", coords="minimal", compat="equals")
    for v in whole.data_vars:
        np.testing.assert_array_equal(whole[v].values, joined[v].values, err_msg=v)
    assert whole.stability_fraction.values[0] > whole.stability_fraction.values[-1]


def test_settled_small_forcing_is_one_period1_attractor():
    """a = 0.04, nu = 0.88: the whole basin is safe and, after 400 periods, every
    point has settled on one non-impacting period-1 orbit."""
    ds = basin_sweep(RollParams(model="elastic", nu=0.88), [0.04], 21, 400).isel(a=0)
    assert float(ds.stability_fraction) == 1.0
    assert int(ds.n_attractors) == 1
    assert int(ds.attractor_period[0]) == 1
    assert float(ds.attractor_impacts_per_period[0]) == 0.0
    assert float(ds.attractor_fraction[0]) == 1.0
