"""The five models and the event-exact integrator (foundation issue).

Tolerances are stated per test; every assertion is on computed numbers.
"""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from roll.params import Numerics, ParameterError, RollParams
from roll.physics import energy, grazing_energy, potential, restoring_moment
from roll.integrate.trajectory import simulate

BASE = dict(nu=0.88, a=0.06)


def run(model, q0=-0.39, dq0=0.01, periods=50, N=128, **kw):
    params = RollParams(model=model, **{**BASE, **kw})
    return simulate(params, q0, dq0, periods, Numerics(steps_per_period=N))


def test_grazing_energy_thesis_value():
    # thesis section 3.3: Pi(z = 0) = 0.0730283 for q_i = -0.4 (7 digits)
    assert grazing_energy(-0.4, -1.1, 0.1) == pytest.approx(0.0730283, abs=5e-8)


def test_elastic_energy_drift_fourth_order():
    """Unforced undamped elastic impacting orbit H = 0.11 (> H_g): relative energy
    drift < 1e-9 over 100 periods at N = 1024, and >= 16x smaller per halving."""
    H = 0.11
    drift = {}
    for N in (256, 512, 1024):
        P = RollParams(model="elastic", nu=1.0, a=0.0, zeta=0.0, gamma=0.0)
        tr = simulate(P, 0.0, np.sqrt(2 * H), 100, Numerics(steps_per_period=N))
        assert tr.n_impacts > 50  # impacts present: about one per oscillation
        E = energy(tr.dense[:, 0], tr.dense[:, 1])
        drift[N] = np.max(np.abs(E - H)) / H
    assert drift[1024] < 1e-9
    assert drift[256] / drift[512] >= 16.0
    assert drift[512] / drift[1024] >= 16.0


@pytest.mark.parametrize("model", ["rk", "model2"])
@pytest.mark.parametrize("e", [0.9, 0.8, 0.5])
def test_post_impact_velocity_is_minus_e_pre(model, e):
    tr = run(model, e=e, a=0.08)
    assert tr.n_impacts >= 5
    ratio = tr.impact_post / tr.impact_pre
    np.testing.assert_allclose(ratio, -e, rtol=0, atol=1e-10)
    assert np.all(tr.impact_pre < 0)


def _strobe_err(tr, ref):
    return np.max(np.abs(tr.strobe - ref.strobe))


def test_model2_and_rk_same_physical_trajectory_e08():
    """nu = 0.88, a = 0.06, e = 0.8, 50 periods.  Both are RK4 on affinely related
    coordinates and differ only where model2 splits a step at v = 0 (where its field
    is discontinuous), so their leading errors nearly cancel and the raw difference
    does not fall monotonically.  What must hold: each converges to the same
    solution at fourth order (error ratio about 16 per halving, asserted in
    [12, 22]) and they agree to < 1e-6 at N = 1024."""
    ref = run("rk", e=0.8, N=8192)
    ref2 = run("model2", e=0.8, N=8192)
    assert _strobe_err(ref2, ref) < 1e-9
    for model in ("rk", "model2"):
        errs = [_strobe_err(run(model, e=0.8, N=N), ref) for N in (128, 256, 512, 1024)]
        ratios = np.array(errs[:-1]) / np.array(errs[1:])
        assert np.all((ratios > 12) & (ratios < 22)), (model, errs, ratios)
    a = run("model2", e=0.8, N=1024)
    b = run("rk", e=0.8, N=1024)
    assert a.n_impacts == b.n_impacts > 5
    assert np.max(np.abs(a.dense[:, :2] - b.dense[:, :2])) < 1e-6


def test_model2_and_rk_agree_with_elastic_at_e1():
    """At e = 1 the three are one system; elastic and rk differ only by rounding
    (RK4 is affine-covariant), model2 with K = 0 has no v = 0 surface."""
    ref = run("elastic", e=1.0, N=8192)
    for model in ("rk", "model2"):
        errs = [_strobe_err(run(model, e=1.0, N=N), ref) for N in (128, 256, 512, 1024)]
        ratios = np.array(errs[:-1]) / np.array(errs[1:])
        assert np.all((ratios > 12) & (ratios < 22)), (model, errs, ratios)
        a = run(model, e=1.0, N=1024)
        c = run("elastic", e=1.0, N=1024)
        assert np.max(np.abs(a.dense[:, :2] - c.dense[:, :2])) < 1e-8


@pytest.mark.parametrize("model", ["model1", "eqdamp"])
def test_model1_and_eqdamp_equal_elastic_at_e1(model):
    a = run(model, e=1.0, a=0.1)
    b = run("elastic", e=1.0, a=0.1)
    np.testing.assert_array_equal(a.dense, b.dense)
    assert a.n_impacts == b.n_impacts > 0


def test_fourth_order_convergence_with_impacts():
    ref = run("rk", e=0.8, a=0.1, N=8192)
    errs = []
    for N in (128, 256, 512, 1024):
        tr = run("rk", e=0.8, a=0.1, N=N)
        assert tr.n_impacts == ref.n_impacts > 10
        errs.append(_strobe_err(tr, ref))
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    assert np.all((ratios > 12) & (ratios < 22)), (errs, ratios)


@pytest.mark.parametrize("model", ["rk", "model2"])
def test_chatter_sticks_and_terminates(model):
    """Low e, the moment at rest on the barrier pressing into it for part of each
    period (q_i = -0.05: -R(q_i) + a sin < 0 when sin < -0.167): impacts accumulate,
    the state sticks, is released when the moment reverses, and the run ends."""
    P = RollParams(model=model, nu=0.5, a=0.3, e=0.3, qi=-0.05)
    tr = simulate(P, 0.0, 0.0, 20)
    assert tr.status == 0
    assert tr.n_sticks >= 15
    assert tr.stuck_time > 20.0
    d = tr.dense
    on_barrier = (d[:, 0] == P.qi) & (d[:, 1] == 0.0)
    assert on_barrier.sum() > 100
    # while stuck the pressing moment is negative at every grid point
    tau = tr.tau[on_barrier]
    pressing = -restoring_moment(P.qi) + P.a * np.sin(P.nu * tau)
    assert np.all(pressing <= 1e-12)
    assert np.all(d[:, 0] >= P.qi)
    # bounded work: the chatter sequences are finite
    assert tr.n_impacts < 40 * tr.n_sticks


def test_chatter_rk_equals_model2():
    kw = dict(nu=0.5, a=0.3, e=0.3, qi=-0.05)
    a = simulate(RollParams(model="rk", **kw), 0.0, 0.0, 20)
    b = simulate(RollParams(model="model2", **kw), 0.0, 0.0, 20)
    assert a.n_sticks == b.n_sticks
    # each chatter sequence is cut at the sticking speed v_stick = 1e-7, so the two
    # models' release states agree to that order, not to rounding
    assert np.max(np.abs(a.dense[:, :2] - b.dense[:, :2])) < 1e-6


def test_grazing_crossing_inside_one_step_is_found():
    """A trajectory that would dip 1e-5 past the barrier and come back within one
    step (both step ends on the allowed side: the dip lasts 0.016, the step 0.11)
    must still impact.  Near grazing the impact time is sensitive to the energy
    (square-root law), so it is compared with a 64x finer run to 2e-4 and the
    impact speed (about 2.6e-3) to 10 %."""
    qi = -0.4
    depth = 1e-5
    H = float(potential(qi - depth))  # turning point q_i - depth without barrier
    found = 0
    for q0 in np.linspace(-0.2, 0.2, 41):
        dq0 = -np.sqrt(2 * (H - float(potential(q0))))
        free = simulate(RollParams(model="rk", nu=0.88, a=0.0, zeta=0, gamma=0, qi=-0.9),
                        q0, dq0, 1, Numerics(steps_per_period=64))
        qgrid = free.dense[:, 0]
        if qgrid.min() <= qi:
            continue  # a grid point falls inside the dip: not the case under test
        found += 1
        tr = simulate(RollParams(model="rk", nu=0.88, a=0.0, zeta=0, gamma=0, qi=qi),
                      q0, dq0, 1, Numerics(steps_per_period=64))
        ref = simulate(RollParams(model="rk", nu=0.88, a=0.0, zeta=0, gamma=0, qi=qi),
                       q0, dq0, 1, Numerics(steps_per_period=4096))
        assert tr.n_impacts == ref.n_impacts >= 1
        np.testing.assert_allclose(tr.impact_time, ref.impact_time, atol=2e-4)
        np.testing.assert_allclose(tr.impact_pre, ref.impact_pre, rtol=0.1)
        assert np.all(tr.dense[:, 0] >= qi)
    assert found >= 30


def _model1_smooth_rhs(e, width, P):
    """Eq. 4.4 with delta_-(z) replaced by a Gaussian of standard deviation
    ``width`` centred at z = -2 width (on the left of zero)."""

    def f(t, y, sgn):
        z, dz = y
        q = sgn * z + P.qi
        nl = P.qi + P.c3 * q**3 + P.c5 * q**5
        delta = np.exp(-0.5 * ((z + 2 * width) / width) ** 2) / (width * np.sqrt(2 * np.pi))
        return [dz, -P.zeta * dz - P.gamma * dz * abs(dz) - z - sgn * nl
                + sgn * P.a * np.sin(P.nu * t) - (1 - e) * dz * abs(dz) * delta]

    return f


def _smooth_model1(e, width, P, t_end):
    """Integrate the regularised eq. 4.4 from z0 = 0.1, z0' = -0.3 through its one
    crossing of z = 0 before t_end, switching the sgn(z) branch there."""
    f = _model1_smooth_rhs(e, width, P)
    hit = lambda t, y, s: y[0]  # noqa: E731
    hit.terminal = True
    hit.direction = -1
    opts = dict(method="DOP853", rtol=1e-12, atol=1e-14, max_step=width / 2)
    first = solve_ivp(f, (0.0, t_end), [0.1, -0.3], args=(1.0,), events=hit, **opts)
    assert first.status == 1
    t0, y0 = first.t_events[0][0], first.y_events[0][0]
    second = solve_ivp(f, (t0, t_end), [0.0, y0[1]], args=(-1.0,), **opts)
    assert np.all(second.y[0] <= 0.0)  # no second crossing
    return second.y[:, -1]


def test_model1_jump_is_zero_width_limit_of_regularised_delta():
    """z'_+ = exp(-(1-e)) z'_- is the limit of eq. 4.4 with a narrowing smooth
    delta: the difference at tau = T falls about linearly with the width, while
    the plain restitution jump z'_+ = e z'_- stays off by O(1e-2)."""
    e = 0.8
    P = RollParams(model="model1", nu=3.0, a=0.06, e=e)  # T = 2.09: one crossing
    T = P.period
    tr = simulate(P, 0.1 + P.qi, -0.3, 1, Numerics(steps_per_period=4096))
    assert tr.n_impacts == 1
    mode, z, dz = tr.final_native
    end = np.array([z, dz])
    errs = [np.max(np.abs(_smooth_model1(e, w, P, T) - end)) for w in (4e-3, 1e-3, 2.5e-4)]
    assert errs[2] < 2e-3
    assert errs[0] / errs[1] > 2.5 and errs[1] / errs[2] > 2.5, errs
    other = simulate(P.replace(model1_jump="restitution"), 0.1 + P.qi, -0.3, 1,
                     Numerics(steps_per_period=4096))
    off = np.max(np.abs(np.array(other.final_native[1:]) - end))
    assert off > 10 * errs[2]


def test_capsize_is_located_and_stops():
    P = RollParams(model="elastic", nu=0.88, a=0.3)
    tr = simulate(P, 0.0, 0.0, 30)
    assert tr.capsized
    k = int(tr.tau_end // P.period)
    assert np.all(np.isnan(tr.strobe[k + 1:]))
    assert np.all(np.isfinite(tr.strobe[: k + 1]))
    # the capsize time is the crossing of q = q_capsize: check with a fine run
    fine = simulate(P, 0.0, 0.0, 30, Numerics(steps_per_period=2048))
    assert tr.tau_end == pytest.approx(fine.tau_end, abs=1e-5)


@pytest.mark.parametrize("kw", [dict(a=5.0, e=0.01, qi=-0.01), dict(a=0.4, e=0.05, qi=-0.02, nu=0.3),
                                dict(a=0.33, e=0.999, qi=-0.999)])
@pytest.mark.parametrize("model", ["elastic", "model1", "model2", "rk", "eqdamp"])
def test_no_input_hangs(model, kw):
    tr = simulate(RollParams(model=model, **kw), kw["qi"] + 1e-3, 0.0, 20)
    assert tr.status in (0, 1, 2)
    assert tr.n_events <= 20 * 128 * Numerics().max_events_per_step


@pytest.mark.parametrize(
    "kw, key",
    [(dict(e=0.0), "e"), (dict(e=1.2), "e"), (dict(qi=0.1), "qi"), (dict(nu=0.0), "nu"),
     (dict(model="model3"), "model"), (dict(a=-1.0), "a"), (dict(q_capsize=0.0), "q_capsize")],
)
def test_bad_parameters_name_key_and_range(kw, key):
    with pytest.raises(ParameterError, match=key):
        RollParams(**kw)


def test_bad_initial_condition():
    P = RollParams()
    with pytest.raises(ParameterError, match="q0"):
        simulate(P, -0.5, 0.0, 1)
    with pytest.raises(ParameterError, match="periods"):
        simulate(P, 0.0, 0.0, 0)


@pytest.mark.parametrize("model", ["elastic", "model1", "model2", "rk", "eqdamp"])
def test_restart_from_native_state_continues_exactly(model):
    """Forcing is T-periodic, so 30 periods = 10 + 20 restarted from the native state."""
    P = RollParams(model=model, nu=0.88, a=0.1, e=0.8)
    full = simulate(P, -0.3, 0.1, 30, dense=False)
    first = simulate(P, -0.3, 0.1, 10, dense=False)
    rest = simulate(P, 0.0, 0.0, 20, dense=False, native0=first.final_native)
    np.testing.assert_array_equal(full.strobe[10:], rest.strobe)
    assert full.n_impacts == first.n_impacts + rest.n_impacts


def test_numba_cache_key_covers_kernel_modules_only():
    from roll.numba_cache import PACKAGE_DIR, kernel_sources

    names = {p.relative_to(PACKAGE_DIR).as_posix() for p in kernel_sources()}
    assert {"integrate/kernel.py", "integrate/events.py", "integrate/rk4.py",
            "integrate/lanes.py", "integrate/batch.py", "params.py", "models/elastic.py",
            "models/model2.py", "models/rk.py", "models/__init__.py",
            "experiment/kernel.py", "experiment/model.py"} <= names
    assert not names & {"io.py", "pipeline/figures.py", "experiment/simulate.py"}
