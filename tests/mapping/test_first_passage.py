"""Monte Carlo first passage against stochastic averaging (roll.mapping.first_passage,
issue 20's last theory check): the smooth system's mean passage time to H_c within 10 %
of the averaged one, the impacting cases within their stated tolerance, the capsize
time never before the energy passage, chunk independence, the censored-mean estimator
and bad input.  The case is docs/first_passage.md's (PM nu_p = 0.6, sigma_F = 0.02,
zeta = 0.002, q_i = -0.6)."""
import math

import numpy as np
import pytest

from roll.excitation.spectrum import ForcingSpectrum
from roll.mapping.first_passage import (case_params, censored_mean, first_passage_comparison,
                                        passage_times)
from roll.params import Numerics, ParameterError, RollParams

SEA = ForcingSpectrum("pierson_moskowitz", nu_p=0.6, sigma_f=0.02, gamma=1.0)
PARAMS = RollParams(zeta=0.002, qi=-0.6)
NUM = Numerics(64)
T_P = 2 * math.pi / 0.6


@pytest.fixture(scope="module")
def runs():
    """The three cases, n = 1500 from rest, 600 peak periods: the first 1500 trajectories
    of docs/first_passage.md's n = 4000 run (seed 1)."""
    return first_passage_comparison(PARAMS, SEA, 1, 1500, 600, (1.0, 0.95), NUM)


def test_smooth_energy_passage_agrees_with_averaging_within_10_percent(runs):
    """Tolerance 10 % (the issue's); the 95 % interval of the mean is about +-5 % at
    n = 1500, so a difference beyond 10 % would be resolved.  Measured +4.3 % [+0.6, +8.0] (n = 4000: +3.7 % [+1.5, +6.0])."""
    ds = runs.sel(case="smooth")
    theory = float(ds.theory_mean_passage)
    assert theory / T_P == pytest.approx(48.59, rel=2e-3)  # the averaged reference itself
    mc = float(ds.mean_energy_passage)
    lo, hi = float(ds.mean_energy_passage_lower), float(ds.mean_energy_passage_upper)
    assert lo < mc < hi and (hi - lo) / mc < 0.11  # the interval resolves 10 %
    assert abs(float(ds.relative_difference)) < 0.10
    assert float(ds.relative_difference) == pytest.approx(mc / theory - 1.0, rel=1e-12)
    assert float(ds.censored_fraction) < 1e-3  # censoring does not bias the mean
    assert int(ds.n_trajectories) == 1500


def test_capsize_never_precedes_the_energy_passage(runs):
    for c in range(3):
        te = runs.energy_passage_time.values[c]
        tc = runs.capsize_time.values[c]
        both = np.isfinite(te) & np.isfinite(tc)
        assert both.sum() >= 1497
        assert np.all(tc[both] >= te[both])
    # fall-backs near the separatrix: q passes q_c later on average
    ratio = runs.mean_capsize_time.values / runs.mean_energy_passage.values
    assert np.all(ratio > 1.0) and np.all(ratio < 1.25), ratio


def test_impacting_cases_against_averaging(runs):
    """The barrier q_i = -0.6, e = 1 and 0.95.  Averaged: 66.86 and 77.90 peak periods;
    Monte Carlo within 12 % (measured +4.5 % and +5.1 % here, +2.8 % and +8.2 % at n = 4000):
    the offset is the smooth system's, gathered below 0.7 H_c; from 0.7 H_c to H_c the
    impact loss in the averaged drift carries the MC time to 1 - 3 %
    (docs/first_passage.md Sec. 4)."""
    assert list(runs.case.values) == ["smooth", "e=1", "e=0.95"]
    th = runs.theory_mean_passage.values / T_P
    np.testing.assert_allclose(th[1:], [66.86, 77.90], rtol=3e-3)
    rel = runs.relative_difference.values
    assert np.all(np.abs(rel[1:]) < 0.12), rel
    assert np.all(runs.censored_fraction.values < 1e-3)
    mc = runs.mean_energy_passage.values
    assert mc[0] < mc[1] < mc[2]  # the barrier slows the passage here, the loss more
    assert th[0] < th[1] < th[2]


def test_results_do_not_depend_on_chunking():
    pc = case_params(PARAMS, 0.6, 0.95)
    all10 = passage_times(pc, SEA, 5, 10, 60, NUM)
    part = passage_times(pc, SEA, 5, [3, 4, 5, 6, 7], 60, NUM)
    for a, b in zip(all10, part):
        np.testing.assert_array_equal(a[3:8], b)
    assert np.isfinite(all10[0]).sum() >= 1  # some reach H_c within 60 periods


def test_censored_mean_recovers_an_exponential_mean():
    rng = np.random.default_rng(0)
    t = 100.0 * rng.exponential(size=20000)
    mean, lo, hi, frac = censored_mean(t, 1e9)
    assert frac == 0.0 and mean == pytest.approx(t.mean(), rel=1e-12)
    assert lo < 100.0 < hi and (hi - lo) / 2 == pytest.approx(1.96 * t.std() / math.sqrt(t.size),
                                                               rel=1e-3)
    cut = np.where(t > 300.0, np.nan, t)  # 5 % censored at 3 means
    mean, lo, hi, frac = censored_mean(cut, 300.0)
    assert frac == pytest.approx(math.exp(-3.0), abs=0.005)
    assert lo < 100.0 < hi and mean == pytest.approx(t.mean(), rel=0.02)


@pytest.mark.parametrize("kwargs, key", [
    ({"n": 1}, "n"),
    ({"max_periods": 0}, "max_periods"),
    ({"restitution": (1.2,)}, "restitution"),
    ({"restitution": (1.0, 1.0)}, "restitution"),
    ({"restitution": 0.9}, "restitution"),
    ({"seed": -1}, "seed"),
    ({"seed": 1.5}, "seed"),
    ({"threads": 0}, "threads"),
    ({"spectrum": "pm"}, "spectrum"),
    ({"spectrum": ForcingSpectrum("pierson_moskowitz", nu_p=0.6, sigma_f=0.0, gamma=1.0)},
     "sigma_f"),
    ({"params": RollParams(q_capsize=1.2, qi=-0.6)}, "q_capsize"),
])
def test_bad_input_names_the_key_before_any_work(kwargs, key):
    args = {"params": PARAMS, "spectrum": SEA, "seed": 1, "n": 10, "max_periods": 10}
    args.update(kwargs)
    with pytest.raises(ParameterError) as info:
        first_passage_comparison(**args)
    assert info.value.key == key
    assert "\n" not in str(info.value)
