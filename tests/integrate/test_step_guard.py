"""The step guard (issue 16): the RK4 step is bounded by the natural time scale as
well as by the forcing period, by refining the forcing grid by an integer factor m;
and the trajectory dataset flags a cut impact record.

References are scipy's DOP853 (rtol 1e-10, atol 1e-12) with terminal events on the
barrier and at capsize, restarted after each impact, as ``roll.bench.scipy_dop853``.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from roll.integrate.batch import run_batch
from roll.integrate.kernel import initial_state, integrate_kernel
from roll.integrate.rk4 import sine_table
from roll.integrate.trajectory import simulate, trajectory_dataset
from roll.params import (
    GUARD_STEPS_PER_NATURAL_PERIOD,
    Numerics,
    ParameterError,
    RollParams,
    spectral_radius,
)
from roll.models import kernel_params, restitution


def dop853(P: RollParams, q0: float, dq0: float, periods: int):
    """(verdict, tau_end, max |q|, impacts, final state) by DOP853 with events."""
    r = -restitution(P)
    z = P.zeta_effective

    def f(t, y):
        q, dq = y
        return [dq, -z * dq - P.gamma * dq * abs(dq) - (q + P.c3 * q**3 + P.c5 * q**5)
                + P.a * math.sin(P.nu * t)]

    def hit(t, y):
        return y[0] - P.qi

    def cap(t, y):
        return y[0] - P.q_capsize

    hit.terminal, hit.direction = True, -1
    cap.terminal, cap.direction = True, 1
    t_end = periods * P.period
    t, y, qmax, n_imp = 0.0, [q0, dq0], abs(q0), 0
    while True:
        sol = solve_ivp(f, (t, t_end), y, method="DOP853", rtol=1e-10, atol=1e-12,
                        events=(hit, cap), dense_output=True)
        tt = np.linspace(sol.t[0], sol.t[-1], 20001)
        qmax = max(qmax, float(np.abs(sol.sol(tt)[0]).max()))
        if sol.status == 1 and sol.t_events[1].size:
            return "capsized", float(sol.t_events[1][0]), qmax, n_imp, None
        if sol.status == 1 and sol.t_events[0].size:
            t = float(sol.t_events[0][0])
            y = [P.qi, r * float(sol.y_events[0][0][1])]
            n_imp += 1
            continue
        return "safe", t_end, qmax, n_imp, sol.y[:, -1]


def raw_run(P: RollParams, q0, dq0, periods, N, dense_rows=None):
    """The kernel on the grid of N steps per period, no guard (the code before it)."""
    p = kernel_params(P)
    mode, x0, x1 = initial_state(P.model_id, q0, dq0, p)
    strobe = np.full((periods + 1, 2), np.nan)
    imp = np.empty(10_000)
    dense = np.empty((periods * N + 1 if dense_rows is None else dense_rows, 5))
    out = integrate_kernel(P.model_id, p, mode, x0, x1, periods * N, N, sine_table(N),
                           strobe, imp, imp.copy(), imp.copy(), dense, 256)
    return out, strobe, dense


def test_guard_bound_and_factor():
    # h rho <= 2 pi / 16; under-damped rho = 1 (upright stiffness), over-damped the
    # damping root (zeta + sqrt(zeta^2 - 4)) / 2
    assert GUARD_STEPS_PER_NATURAL_PERIOD == 16
    assert spectral_radius(RollParams()) == 1.0
    assert spectral_radius(RollParams(zeta=10.0)) == pytest.approx((10 + math.sqrt(96)) / 2,
                                                                  rel=1e-15)
    # stiffening: dR/dq = 1 + 3 q^2 at q = q_capsize = 1 gives k = 4, rho = 2
    assert spectral_radius(RollParams(c3=1.0, c5=0.0)) == pytest.approx(2.0, rel=1e-15)
    # the issue's case: h = 4.9 at N = 128; 16 / 0.01 = 1600 steps needed -> m = 13
    P = RollParams(nu=0.01, a=0.1)
    assert Numerics(128).refinement(P) == 13
    assert Numerics(128).effective_steps(P) == 1664
    assert P.period / 1664 * spectral_radius(P) <= 2 * math.pi / 16
    assert Numerics(8192).refinement(P) == 1
    # boundary: nu = 0.125, N = 128 gives h rho = 2 pi / 16 exactly: not refined
    assert Numerics(128).refinement(RollParams(nu=0.125)) == 1
    # every configured grid is left alone (smoke's coarsest: N = 32 at nu = 0.88;
    # the map's lowest nu = 0.6 at N = 64; default N = 128 down to nu = 0.5)
    for nu, N in ((0.88, 32), (0.6, 64), (0.5, 128), (1.4, 64), (0.6, 256)):
        assert Numerics(N).refinement(RollParams(nu=nu)) == 1
    # over-damped eqdamp-like field, zeta = 10: the damping root bites at nu = 0.88
    assert Numerics(128).refinement(RollParams(nu=0.88, zeta=10.0)) == 2


def test_guard_refuses_unreachable_step_in_one_line():
    with pytest.raises(ParameterError) as err:
        Numerics(128).refinement(RollParams(nu=1e-6))
    msg = str(err.value)
    assert err.value.key == "nu" and "\n" not in msg
    assert "allowed nu >=" in msg
    with pytest.raises(ParameterError):
        simulate(RollParams(nu=1e-6, a=0.1), 0.0, 0.0, 1)
    with pytest.raises(ParameterError):
        run_batch(RollParams(nu=1e-6, a=0.1), [0.0], [0.0], 1)


def test_low_frequency_issue_case_against_dop853():
    # roll simulate --model elastic --nu 0.01 --a 0.1 --q0 0 --dq0 0 --periods 5:
    # before the guard "capsized at tau = 14.27"; DOP853 says safe, |q| <= 0.1016
    P = RollParams(model="elastic", nu=0.01, a=0.1)
    tr = simulate(P, 0.0, 0.0, 5)
    ref = dop853(P, 0.0, 0.0, 5)
    assert ref[0] == "safe" and not tr.capsized and tr.n_impacts == ref[3] == 0
    assert tr.steps_per_period_effective == 1664
    assert np.allclose(tr.strobe[-1], ref[4], rtol=0, atol=1e-9)
    # max |q| of the dense output (the 128-per-period grid) within 2e-4 of DOP853's
    assert abs(np.max(np.abs(tr.dense[:, 0])) - ref[2]) < 2e-4
    # the unguarded kernel at 128 steps per period reproduces the wrong verdict
    out, _, _ = raw_run(P, 0.0, 0.0, 5, 128)
    assert out[0] == 1
    # the batch kernels (lanes and scalar) take the same refined grid
    for kernel in ("lanes", "scalar"):
        res = run_batch(P, [0.0], [0.0], 5, kernel=kernel)
        assert res.steps_per_period_effective == 1664 and not res.capsized[0]
        assert np.array_equal(res.final[0], tr.strobe[-1])


@pytest.mark.parametrize("a, verdict", [(0.3, "safe"), (0.5, "capsized")])
def test_nu_0_1_against_dop853(a, verdict):
    P = RollParams(model="elastic", nu=0.1, a=a)
    tr = simulate(P, 0.0, 0.0, 10)
    ref = dop853(P, 0.0, 0.0, 10)
    assert tr.steps_per_period_effective == 256  # m = 2: h = 0.245 = T_n / 25.6
    assert ref[0] == verdict and tr.capsized == (verdict == "capsized")
    if verdict == "safe":
        # final state within 1e-4 of DOP853 (measured 2.3e-5 at h = T_n / 25.6)
        assert np.allclose(tr.strobe[-1], ref[4], rtol=0, atol=1e-4)
        assert abs(np.max(np.abs(tr.dense[:, 0])) - ref[2]) < 1e-3
    else:
        assert abs(tr.tau_end - ref[1]) < 1e-3  # measured 8e-5


def test_nu_10_matched_step_against_dop853_and_unchanged():
    # h = 2 pi / (10 x 128) = 0.0049, far inside the bound: m = 1, the grid as
    # asked, and bit for bit the result of the kernel without the guard
    for P, q0 in ((RollParams(model="elastic", nu=10.0, a=3.0), 0.0),
                  (RollParams(model="model2", nu=10.0, a=3.0, e=0.8, qi=-0.2), 0.0)):
        tr = simulate(P, q0, 0.0, 40)
        assert tr.steps_per_period_effective == 128
        out, strobe, dense = raw_run(P, q0, 0.0, 40, 128)
        assert np.array_equal(tr.strobe, strobe, equal_nan=True)
        assert np.array_equal(tr.dense, dense, equal_nan=True)
        assert tr.tau_end == out[1] and tr.n_impacts == out[5]
        ref = dop853(P, q0, 0.0, 40)
        assert tr.capsized == (ref[0] == "capsized") and tr.n_impacts == ref[3]
        if tr.capsized:
            assert abs(tr.tau_end - ref[1]) < 1e-6
        else:
            assert np.allclose(tr.strobe[-1], ref[4], rtol=0, atol=1e-6)
            assert abs(np.max(np.abs(tr.dense[:, 0])) - ref[2]) < 1e-5


def test_refinement_keeps_strobes_aligned():
    # a refined run (N = 128, m = 13) is the unrefined run on 1664 steps per
    # period: identical Poincare samples, its dense output every 13th point
    P = RollParams(model="elastic", nu=0.01, a=0.1)
    tr = simulate(P, 0.05, 0.0, 3)
    assert tr.steps_per_period_effective == 1664
    _, strobe, dense = raw_run(P, 0.05, 0.0, 3, 1664)
    assert np.array_equal(tr.strobe, strobe)
    assert np.array_equal(tr.dense, dense[::13])
    ds = trajectory_dataset(tr)
    assert ds.attrs["steps_per_period"] == 128
    assert ds.attrs["steps_per_period_effective"] == 1664
    assert ds.sizes["tau"] == 3 * 128 + 1
    # strobe times are multiples of the forcing period, on the output grid too
    T = 2 * math.pi / 0.01
    tau = ds.tau.values
    assert np.allclose(tau[::128], np.arange(4) * T, rtol=1e-14, atol=0)
    assert np.array_equal(ds.q.values[::128], ds.q_strobe.values)
    # dense rows after a refined capsize are NaN from the first grid point past it
    P = RollParams(nu=0.1, a=0.5)
    tr = simulate(P, 0.0, 0.0, 3)
    assert tr.capsized and tr.steps_per_period_effective == 256
    k = int(tr.tau_end // tr.h)
    assert np.isfinite(tr.dense[k, 0]) and np.all(np.isnan(tr.dense[k + 1:, 0]))


def test_truncated_impact_record_is_flagged():
    P = RollParams(model="model2", nu=0.88, a=0.12, e=0.8)
    full = simulate(P, 0.2, 0.0, 10)
    assert full.n_impacts > 5
    ds = trajectory_dataset(full)
    assert ds.attrs["impacts_truncated"] == 0
    assert ds.attrs["n_impacts_total"] == full.n_impacts == ds.sizes["impact"]
    cut = simulate(P, 0.2, 0.0, 10, max_impacts=5)
    assert cut.impacts_truncated and cut.n_impacts == full.n_impacts
    ds = trajectory_dataset(cut)
    assert ds.attrs["impacts_truncated"] == 1
    assert ds.attrs["n_impacts_total"] == full.n_impacts and ds.sizes["impact"] == 5
    assert int(ds.n_impacts) == full.n_impacts
    assert np.array_equal(ds.impact_time.values, full.impact_time[:5])
