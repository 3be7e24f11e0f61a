"""A run continued from its native end state is the longer run (run_batch's
``native``), and an S_f sweep's long-run twin that continues the sweep
(basin_sweep_pair) equals the twin run from the start."""
import numpy as np
import pytest

from roll.integrate.batch import run_batch
from roll.mapping.basins import basin_sweep, basin_sweep_pair
from roll.mapping.sampling import basin_grid
from roll.params import ParameterError, RollParams


@pytest.mark.parametrize("kernel", ["lanes", "scalar"])
@pytest.mark.parametrize("model,e,a", [("elastic", 1.0, 0.12), ("model2", 0.8, 0.16),
                                       ("rk", 0.8, 0.16)])
def test_continued_run_is_the_long_run(model, e, a, kernel):
    P = RollParams(model=model, nu=0.88, a=a, e=e)
    z0, dz0, inside = basin_grid(P, 21)
    iz, iv = np.nonzero(inside)
    q0, dq0 = z0[iz] + P.qi, dz0[iv]
    full = run_batch(P, q0, dq0, 60, keep_periods=5, kernel=kernel)
    first = run_batch(P, q0, dq0, 20, kernel=kernel)
    alive = np.flatnonzero(first.status == 0)
    assert 0 < alive.size < q0.size  # some capsize in the first run, some go on
    rest = run_batch(P, None, None, 40, keep_periods=5, kernel=kernel,
                     native=first.final_native[alive])
    # bit for bit: outcome, impacts, kept samples, end states
    np.testing.assert_array_equal(rest.status, full.status[alive])
    np.testing.assert_array_equal(first.n_impacts[alive] + rest.n_impacts,
                                  full.n_impacts[alive])
    np.testing.assert_array_equal(rest.strobe, full.strobe[alive])
    np.testing.assert_array_equal(rest.final_native, full.final_native[alive])
    np.testing.assert_array_equal(rest.impacts_window, full.impacts_window[alive])
    cap = rest.status == 1
    assert 0 < cap.sum() < alive.size  # and some capsize in the continuation
    np.testing.assert_allclose(20 * P.period + rest.tau_end[cap], full.tau_end[alive][cap],
                               rtol=1e-13)
    # what did not complete has no end state
    assert np.all(np.isnan(first.final_native[first.status != 0]))


def test_native_start_is_checked():
    P = RollParams(model="model2", nu=0.88, a=0.1, e=0.8)
    good = run_batch(P, [0.0], [0.1], 2).final_native
    with pytest.raises(ParameterError, match="not both"):
        run_batch(P, [0.0], [0.1], 2, native=good)
    with pytest.raises(ParameterError, match=r"shape \(n, 3\)"):
        run_batch(P, None, None, 2, native=good[:, :2])
    with pytest.raises(ParameterError, match="non-finite"):
        run_batch(P, None, None, 2, native=np.full((1, 3), np.nan))
    with pytest.raises(ParameterError, match=r"mode out of range: allowed the integers \[0, 3\]"):
        run_batch(P, None, None, 2, native=[[4.0, 0.0, 0.1]])
    with pytest.raises(ParameterError, match=r"\[0, 1\] of model elastic"):
        run_batch(RollParams(), None, None, 2, native=[[2.0, 0.0, 0.1]])


@pytest.mark.parametrize("model,e", [("elastic", 1.0), ("model1", 0.8), ("model2", 0.8)])
def test_pair_equals_two_sweeps(model, e):
    """Every variable equal bit for bit but the capsize times (to rounding), with
    twin amplitudes on and off the short sweep's grid."""
    P = RollParams(model=model, nu=0.88, e=e)
    a, a_long = [0.0, 0.08, 0.16, 0.24], [0.08, 0.16, 0.2]
    short, long = basin_sweep_pair(P, a, 17, 15, a_long, 45, window=8, max_attractors=4)
    ref_short = basin_sweep(P, a, 17, 15, window=8, max_attractors=4)
    ref_long = basin_sweep(P, a_long, 17, 45, window=8, max_attractors=4)
    for got, ref in ((short, ref_short), (long, ref_long)):
        assert list(got.data_vars) == list(ref.data_vars) and got.attrs == ref.attrs
        for v in ref.data_vars:
            if v == "capsize_time":
                np.testing.assert_allclose(got[v].values, ref[v].values, rtol=1e-13)
            else:
                np.testing.assert_array_equal(got[v].values, ref[v].values, err_msg=v)
    # a point safe after 45 periods was safe after 15 (the same trajectory)
    both = [0.08, 0.16]
    assert np.all(long.basin.sel(a=both).values[short.basin.sel(a=both).values == 2] == 2)
    assert long.n_safe.sel(a=both).sum() < short.n_safe.sel(a=both).sum()


def test_pair_refuses_a_window_reaching_into_the_short_run():
    with pytest.raises(ParameterError, match="periods_long = 20 is too short .* allowed >= 22"):
        basin_sweep_pair(RollParams(), [0.1], 9, 15, [0.1], 20, window=8)
