"""Regime classifier: labels pinned on cases whose answer is known independently.

Independent references used here: Floquet theory (the sum of the exponents of a
period-1 orbit is the integral of the divergence of the field), the Jacobian of
a period-2 orbit constructed by Newton's method and a 20 000-period Benettin run.
The 0-1 test and the continuous state have their own files
(tests/analysis/test_zero_one.py, test_lyapunov.py).
"""
import math

import numpy as np
import pytest

from roll.analysis.classify import (
    CHAOTIC,
    CHAOTIC_TRANSIENT,
    DECAY,
    MULTI_PERIODIC,
    PERIOD1,
    PERIOD2,
    REGIMES,
    ROLLOVER,
    ClassifySettings,
    classify,
    classify_batch,
)
from roll.analysis.lyapunov import lyapunov
from roll.analysis.periods import window_period
from roll.params import ParameterError, RollParams
from roll.integrate.trajectory import simulate


def _ic(p, z0, dz0):
    return p.qi + z0, dz0


def test_weak_forcing_is_period_one_with_floquet_exponent():
    """a = 0.01, nu = 0.88: no impact, period-1; the exponent equals half the
    integral of div f = -zeta - 2 gamma |q'| over a period (complex Floquet pair)."""
    p = RollParams(model="elastic", nu=0.88, a=0.01)
    c = classify(p, 0.0, 0.0)
    assert c["regime"] == PERIOD1 and REGIMES[c["regime"]] == "period_one"
    assert c["period"] == 1 and c["impacts_per_cycle"] == 0 and c["converged"]
    tr = simulate(p, *c["samples"][-1], 1)
    dq = tr.dense[:, 1]
    integral = np.sum(0.5 * (np.abs(dq[1:]) + np.abs(dq[:-1]))) * tr.h
    theory = 0.5 * (-p.zeta * p.period - 2.0 * p.gamma * integral)
    assert theory == pytest.approx(-0.0375, abs=0.002)
    assert c["lyapunov"] == pytest.approx(theory, rel=0.02)
    assert abs(c["zero_one"]) < 0.1


def test_slow_convergence_is_not_mislabelled():
    """a = 0.02, nu = 0.88 from (q0, q0') = (0.2, 0): after 300 periods the
    trajectory is still ~1e-5 from its period-1 orbit.  A fixed 300-period
    transient with a tight tolerance labels it period-8 (the decaying transient
    turns by about 2 pi / 7.3 per period) or not periodic; the classifier settles
    on and finds period-1."""
    p = RollParams(model="elastic", nu=0.88, a=0.02)
    tr = simulate(p, 0.2, 0.0, 301, dense=False)
    window = tr.strobe[236:301]
    assert window_period(window, 32, rel_tol=0.0, abs_tol=1e-5) in (7, 8)
    assert window_period(window, 32, rel_tol=0.0, abs_tol=1e-6) == 0
    c = classify(p, 0.2, 0.0)
    assert c["regime"] == PERIOD1 and c["period"] == 1 and c["converged"]
    assert c["settle_periods"] > 300
    assert c["transient_kind"] == DECAY
    assert c["lyapunov"] == pytest.approx(-0.0375, abs=0.003)


def test_positive_exponent_of_a_long_converged_run_is_chaotic():
    """Elastic, nu = 0.88, a = 0.06 from the thesis's (z0, z0') = (0.11, -0.19)
    (Fig. 4.3a): a 20 000-period Benettin run has a converged positive exponent
    (halves within 10 %); the classifier calls it chaotic with that exponent."""
    p = RollParams(model="elastic", nu=0.88, a=0.06)
    q0, dq0 = _ic(p, 0.11, -0.19)
    ref = lyapunov(p, q0, dq0, 20000)
    assert ref["status"] == 0
    assert ref["lyapunov"] > 0.15
    assert abs(ref["first_half"] - ref["second_half"]) < 0.1 * ref["lyapunov"]
    c = classify(p, q0, dq0)
    assert c["regime"] == CHAOTIC and c["period"] == 0
    assert c["lyapunov"] == pytest.approx(ref["lyapunov"], rel=0.2)
    assert c["zero_one"] > 0.8
    assert c["transient_kind"] == DECAY
    assert c["periods_total"] >= ClassifySettings().settle_max  # non-periodic to the bound


def _newton_period_two(p, guess):
    def p2(x):
        tr = simulate(p, x[0], x[1], 2, dense=False)
        return tr.strobe[-1], tr.n_impacts

    x = np.array(guess, float)
    for _ in range(8):
        f, _ = p2(x)
        J = np.empty((2, 2))
        for k in range(2):
            e = np.zeros(2)
            e[k] = 1e-7
            J[:, k] = (p2(x + e)[0] - f) / 1e-7
        x = x - np.linalg.solve(J - np.eye(2), f - x)
    f, n_imp = p2(x)
    return x, np.max(np.abs(f - x)), n_imp, J


def test_constructed_period_two_impacting_orbit():
    """Elastic, nu = 0.8, a = 0.14: a period-2 orbit with one impact per two
    periods, constructed by Newton's method on the second-iterate map."""
    p = RollParams(model="elastic", nu=0.8, a=0.14)
    x, res, n_imp, J = _newton_period_two(p, (0.22, 0.23))
    assert res < 1e-12
    assert n_imp == 1
    one = simulate(p, x[0], x[1], 1, dense=False).strobe[-1]
    assert np.max(np.abs(one - x)) > 0.1  # not a fixed point of the one-period map
    mu = np.linalg.eigvals(J)
    assert np.max(np.abs(mu)) < 1.0  # stable
    c = classify(p, x[0], x[1])
    assert c["regime"] == PERIOD2 and c["period"] == 2
    assert c["impacts_per_cycle"] == 1
    assert c["impacts_per_period"] == pytest.approx(0.5)
    assert c["converged"] and c["transient_kind"] == DECAY
    assert c["settle_periods"] == ClassifySettings().settle_min + ClassifySettings().chunk
    # Benettin through impacts against the Jacobian of the constructed orbit
    floquet = math.log(np.max(np.abs(mu))) / 2.0
    assert c["lyapunov"] == pytest.approx(floquet, rel=0.05)


def test_chaotic_transient_is_told_from_its_attractor():
    """Elastic, nu = 0.88, a = 0.084 from (z0, z0') = (0.1153, 0.1521): chaotic for
    about a thousand periods, then period-4 with one impact per four periods."""
    p = RollParams(model="elastic", nu=0.88, a=0.084)
    c = classify(p, *_ic(p, 0.1153, 0.1521))
    assert c["regime"] == MULTI_PERIODIC and c["period"] == 4
    assert c["impacts_per_cycle"] == 1
    assert c["transient_kind"] == CHAOTIC_TRANSIENT
    assert c["transient_lyapunov"] > 0.1
    assert c["lyapunov"] < -0.02  # the stored exponent is the attractor's
    assert c["settle_periods"] > 1000


def test_model1_period_three_and_rollover():
    """Thesis Fig. 4.8(b): model1, e = 0.8, nu = 0.88, a = 0.104,
    (z0, z0') = (0.15, 0.09) is period-three (one impact per three periods);
    a = 0.14 from (0.65, -0.33) capsizes."""
    p = RollParams(model="model1", nu=0.88, a=0.104, e=0.8)
    c = classify(p, *_ic(p, 0.15, 0.09))
    assert c["regime"] == MULTI_PERIODIC and c["period"] == 3 and c["impacts_per_cycle"] == 1
    assert -0.2 < c["lyapunov"] < -0.05
    q = RollParams(model="elastic", nu=0.88, a=0.14)
    r = classify(q, *_ic(q, 0.65, -0.33))
    assert r["regime"] == ROLLOVER and np.isfinite(r["capsize_time"]) and r["status"] == 1


def test_batch_is_thread_independent_and_matches_single():
    p = RollParams(model="model2", nu=0.94, a=0.06, e=0.8)
    q0 = p.qi + np.array([0.2, 0.45, 0.6])
    dq0 = np.array([0.0, 0.1, -0.2])
    a = classify_batch(p, q0, dq0, threads=1, n_samples=16)
    b = classify_batch(p, q0, dq0, threads=2, n_samples=16)
    for name in ("regime", "period", "impacts_per_cycle", "lyapunov", "zero_one", "samples",
                 "settle_periods"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    one = classify(p, q0[1], dq0[1])
    assert one["regime"] == a.regime[1] and one["lyapunov"] == a.lyapunov[1]


def test_bad_settings_and_inputs_raise_naming_key_and_range():
    with pytest.raises(ParameterError, match=r"k_max = 0 is out of range: allowed \[1, 256\]"):
        ClassifySettings(k_max=0)
    with pytest.raises(ParameterError, match="chunk = 50 is out of range"):
        ClassifySettings(chunk=50)
    with pytest.raises(ParameterError, match="lyap_periods"):
        ClassifySettings(lyap_periods=100)
    with pytest.raises(ParameterError, match="bogus"):
        ClassifySettings.from_mapping({"bogus": 1})
    p = RollParams(nu=0.88, a=0.02)
    with pytest.raises(ParameterError, match="q0 out of range"):
        classify(p, -0.5, 0.0)
    with pytest.raises(ParameterError, match="n_samples"):
        classify_batch(p, [0.0], [0.0], n_samples=0)
