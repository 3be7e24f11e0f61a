"""Ice impulses: Poisson counts, impulse moments, energy input, seeds, bad input."""
import numpy as np
import pytest
from scipy import stats

from roll.excitation.ice import IceLoads, arrivals
from roll.params import ParameterError


def test_poisson_counts_mean_and_variance_within_their_99_percent_intervals():
    ice = IceLoads(rate=0.2, per="period", nu=0.9, mean=0.05)  # 0.2 per forcing period
    horizon = 200 * 2 * np.pi / 0.9  # 200 periods: lambda T = 40
    n = 4000
    counts = np.array([t.size for t, _ in arrivals(ice, 11, n, horizon)])
    lt = 0.2 * 200
    assert ice.rate_per_tau * horizon == pytest.approx(lt, rel=1e-12)
    z = stats.norm.ppf(0.995)
    assert abs(counts.mean() - lt) < z * np.sqrt(lt / n)
    # sample variance of a Poisson count: var(s^2) ~ (lt + 2 lt^2) / n
    assert abs(counts.var(ddof=1) - lt) < z * np.sqrt((lt + 2 * lt**2) / n)


@pytest.mark.parametrize("dist,cv", [("exponential", 0.0), ("lognormal", 0.6), ("constant", 0.0)])
def test_impulse_moments(dist, cv):
    ice = IceLoads(rate=5.0, per="tau", nu=None, mean=0.04, distribution=dist,
                   cv=cv if cv else 0.5, sign="both")
    j = np.concatenate([jj for _, jj in arrivals(ice, 3, 200, 100.0)])
    m1, m2 = ice.moments()
    assert m1 == 0.0
    assert np.mean(np.abs(j)) == pytest.approx(0.04, rel=0.02)
    assert np.mean(j**2) == pytest.approx(m2, rel=0.04)
    assert abs(np.mean(np.sign(j))) < 0.02
    pos = IceLoads(rate=1.0, per="tau", nu=None, sign="positive")
    assert all(np.all(jj > 0) for _, jj in arrivals(pos, 3, 20, 50.0))


def test_energy_input_into_an_undamped_linear_oscillator():
    # q'' + q = sum J_m delta(tau - t_m): between kicks H = (q^2 + q'^2)/2 is constant,
    # a kick adds J q' + J^2/2; with signs "both" E[dH/dtau] = lambda E[J^2] / 2.
    ice = IceLoads(rate=0.5, per="tau", nu=None, mean=0.05, distribution="exponential")
    horizon, n = 200.0, 2000
    gain = []
    for times, jumps in arrivals(ice, 5, n, horizon):
        q, v, t = 0.3, 0.0, 0.0
        for tm, jm in zip(times, jumps):
            dt = tm - t
            q, v = q * np.cos(dt) + v * np.sin(dt), -q * np.sin(dt) + v * np.cos(dt)
            v += jm
            t = tm
        gain.append((q * q + v * v) / 2 - 0.045)
    rate = np.mean(gain) / horizon
    expect = ice.rate_per_tau * ice.moments()[1] / 2
    se = np.std(gain, ddof=1) / np.sqrt(n) / horizon
    assert abs(rate - expect) < 3 * se
    assert abs(rate / expect - 1) < 0.05


def test_arrivals_are_per_trajectory_and_prefix_stable():
    ice = IceLoads(rate=0.3, per="second", nu=None, omega_n=4.2, distribution="lognormal")
    batch = arrivals(ice, 8, 100, 500.0)
    alone = arrivals(ice, 8, np.arange(10, 20), 500.0)
    for (t1, j1), (t2, j2) in zip(alone, batch[10:20]):
        assert np.array_equal(t1, t2) and np.array_equal(j1, j2)
    longer = arrivals(ice, 8, [4], 2000.0)[0]
    t, j = batch[4]
    assert np.array_equal(longer[0][: t.size], t) and np.array_equal(longer[1][: t.size], j)
    assert np.all(np.diff(t) > 0) and t.max() < 500.0


@pytest.mark.parametrize("kwargs,key", [
    (dict(rate=-0.1), "rate"), (dict(mean=0.0), "mean"),
    (dict(distribution="weibull"), "distribution"),
    (dict(sign="up"), "sign"), (dict(per="minute"), "per"), (dict(per="second"), "omega_n"),
])
def test_bad_input_names_the_key(kwargs, key):
    with pytest.raises(ParameterError) as err:
        IceLoads(**kwargs)
    assert err.value.key == key and key in str(err.value)


def test_bad_horizon_and_seed():
    with pytest.raises(ParameterError, match="horizon"):
        arrivals(IceLoads(), 1, 2, -5.0)
    with pytest.raises(ParameterError, match="seed"):
        arrivals(IceLoads(), 2.5, 2, 5.0)
