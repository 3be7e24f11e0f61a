"""The kernels under a per-trajectory forcing F(tau): roll.integrate.forced (issue 20)."""
import math
import time

import numba
import numpy as np
import pytest

from roll.excitation.ice import IceLoads
from roll.excitation.ice import arrivals as ice_arrivals
from roll.excitation.spectrum import ForcingSpectrum, linear_response_variance
from roll.integrate.batch import run_batch
from roll.integrate.events import surface_coeffs
from roll.integrate.forced import (
    ForcedExcitation, forced_batch, forced_grid, forced_record, pad_arrivals,
)
from roll.integrate.kernel import switching_after
from roll.integrate.rk4 import sine_table
from roll.models import kernel_params, n_surfaces, rhs
from roll.params import MODELS, P_A, Numerics, ParameterError, RollParams

NUM = Numerics(64)
SEA = ForcingSpectrum("jonswap", nu_p=0.88, sigma_f=0.06, gamma=3.3)


def _params(model):
    return RollParams(model=model, nu=0.88, a=0.10, e=1.0 if model == "elastic" else 0.8)


def _starts(params, n, seed=3):
    rng = np.random.default_rng(seed)
    return params.qi + rng.uniform(0.0, 0.5, n), rng.uniform(-0.2, 0.2, n)


def _sine_forcing(params, n, periods, numerics=NUM):
    """a sin(nu tau) as a table (a times run_batch's sine table, repeated over one
    period more than the run: a row of whole periods, periodic as the kernels'
    interpolation needs) and as one component (a cos(nu tau - pi/2))."""
    _, n_steps = forced_grid(params, periods, numerics)
    N = n_steps // periods
    row = params.a * sine_table(N)[np.arange(2 * n_steps + 2 * N) % (2 * N)]
    table = np.tile(row, (n, 1))
    return ForcedExcitation(table, np.full((n, 1), params.nu), np.full((n, 1), params.a),
                            np.full((n, 1), -0.5 * math.pi))


FIELDS = ("status", "tau_end", "n_impacts", "final")


def _same(a, b):
    return all(np.array_equal(getattr(a, k), getattr(b, k), equal_nan=True) for k in FIELDS)


@pytest.mark.parametrize("model", ["elastic", "model1", "model2", "rk", "eqdamp"])
def test_sine_table_reproduces_run_batch(model):
    """F = a sin(nu tau) (a = 0.2) through forced_batch against run_batch, 10
    periods: the same status and impact counts, capsize times equal to 1e-12 relative
    (tau up to 70; the difference is the rounding of the in-step sine carried by the
    events, largest for model2 with its turning points: 2e-12 absolute), final
    states to 1e-8 (events are located with the exact cosine, a rounding apart from
    sin_at).  Runs without any event (a = 0.02, one period near upright; model2 has
    turning-point events, so not it) are bit-identical: the arithmetic is the same
    (table value a sin, p[P_A] = 1: +-1 (a sin) = (+-a) sin exactly)."""
    P = RollParams(model=model, nu=0.88, a=0.2, e=1.0 if model == "elastic" else 0.8)
    q0, dq0 = _starts(P, 60)
    ref = run_batch(P, q0, dq0, 10, NUM)
    got = forced_batch(P, q0, dq0, _sine_forcing(P, 60, 10), 10, NUM)
    assert np.array_equal(ref.status, got.status)
    assert np.array_equal(ref.n_impacts, got.n_impacts)
    assert ref.capsized.sum() >= 10 and ref.n_impacts.sum() > 100
    assert np.max(np.abs(ref.tau_end - got.tau_end) / ref.tau_end) < 1e-12
    ok = ref.status == 0
    assert np.nanmax(np.abs(ref.final[ok] - got.final[ok])) < 1e-8
    assert np.array_equal(got.periods_completed[ok], np.full(ok.sum(), 10))
    if model != "model2":
        Q = RollParams(model=model, nu=0.88, a=0.02, e=P.e)
        rng = np.random.default_rng(4)
        qa, dqa = rng.uniform(-0.1, 0.1, 40), rng.uniform(-0.05, 0.05, 40)
        quiet_ref = run_batch(Q, qa, dqa, 1, NUM)
        quiet = forced_batch(Q, qa, dqa, _sine_forcing(Q, 40, 1), 1, NUM)
        assert quiet_ref.n_impacts.sum() == 0
        assert _same(quiet_ref, quiet)
    cap = ref.capsized
    assert np.array_equal(got.periods_completed[cap],
                          np.floor(ref.tau_end[cap] / P.period).astype(int))


@pytest.mark.parametrize("model", MODELS)
def test_lanes_equal_scalar_on_an_irregular_sea(model):
    """Lane kernel (widths 16, 24, 64; 1 and all threads) and scalar kernel give the
    same bits on a JONSWAP sea (sigma_F = 0.06, K >= 64, 20 periods); the sea (seed 6)
    produces impacts and capsizes in every model (eqdamp, the most damped, 2 of 100)."""
    P = _params(model)
    n = 100
    q0, dq0 = _starts(P, n)
    fe = ForcedExcitation.from_sea(SEA, 6, n, P, 20, NUM, n_components=64)
    ref = forced_batch(P, q0, dq0, fe, 20, NUM, kernel="scalar")
    assert ref.n_impacts.sum() > 100 and ref.capsized.sum() >= 1
    for width, threads in ((16, 1), (24, 1), (64, numba.config.NUMBA_NUM_THREADS)):
        got = forced_batch(P, q0, dq0, fe, 20, NUM, threads=threads, lane_width=width)
        assert _same(ref, got), (width, threads)


def test_results_do_not_depend_on_chunking():
    """Trajectories 10..19 alone (their own seeds' rows) equal rows 10..19 of a 0..99
    run, for the lane and the scalar kernel."""
    P = _params("model2")
    q0, dq0 = _starts(P, 100)
    whole = forced_batch(P, q0, dq0, ForcedExcitation.from_sea(SEA, 9, 100, P, 20, NUM, 64),
                         20, NUM)
    part_fe = ForcedExcitation.from_sea(SEA, 9, np.arange(10, 20), P, 20, NUM, 64)
    for kernel in ("lanes", "scalar"):
        part = forced_batch(P, q0[10:20], dq0[10:20], part_fe, 20, NUM, kernel=kernel)
        for k in FIELDS:
            assert np.array_equal(getattr(whole, k)[10:20], getattr(part, k), equal_nan=True)


def test_results_carry_the_kernel_time_apart_from_the_checks():
    """kernel_seconds (the benchmarks' kernel-alone time) is the compiled kernel's part of
    the call: positive and below the whole call's time, for both batch entry points."""
    P = _params("elastic")
    q0, dq0 = _starts(P, 40)
    fe = ForcedExcitation.from_sea(SEA, 3, 40, P, 10, NUM, 64)
    for run in (lambda: forced_batch(P, q0, dq0, fe, 10, NUM),
                lambda: run_batch(P, q0, dq0, 10, NUM, kernel="lanes")):
        t0 = time.perf_counter()
        res = run()
        whole = time.perf_counter() - t0
        assert 0.0 < res.kernel_seconds <= whole


@pytest.mark.parametrize("model", ["elastic", "rk"])
def test_impacts_inside_a_step_lie_on_the_barrier(model):
    """The first impact of each trajectory under a sea: the RK4 substep from the grid
    state before it to the located time, with the kernels' in-step forcing (the
    interpolated table, within 1e-14 of the exact sum), ends on the barrier to 1e-12, and the time converges at fourth order under grid refinement
    (error against 8x finer: halving h divides it by > 8; a forcing misplaced inside
    the step would leave an O(h) error)."""
    P = _params(model)
    p = list(kernel_params(P))
    p[P_A] = 1.0
    p = tuple(p)
    half = Numerics(2 * NUM.steps_per_period)
    fine = Numerics(8 * NUM.steps_per_period)
    n, periods = 8, 6
    q0, dq0 = _starts(P, n, seed=11)
    fe = ForcedExcitation.from_sea(SEA, 21, n, P, periods, NUM, 64)
    fe2 = ForcedExcitation.from_sea(SEA, 21, n, P, periods, half, 64)
    fe8 = ForcedExcitation.from_sea(SEA, 21, n, P, periods, fine, 64)
    h, _ = forced_grid(P, periods, NUM)
    checked = 0
    for i in range(n):
        rec = forced_record(P, q0[i], dq0[i], fe, i, periods, NUM)
        rec2 = forced_record(P, q0[i], dq0[i], fe2, i, periods, half)
        rec8 = forced_record(P, q0[i], dq0[i], fe8, i, periods, fine)
        if rec.n_impacts == 0:
            continue
        t = rec.impact_time[0]
        step = int(t // h)
        theta = t - step * h
        if theta <= 0.0:
            continue
        assert theta < h
        _, _, x0, x1, mode = rec.dense[step]
        mode = int(mode)
        comp = (fe.table[i], np.empty(0), np.empty(0))  # the kernels' in-step forcing
        k0, k1 = rhs(P.model_id, mode, x0, x1, fe.table[i, 2 * step], p)
        c0, c1, c2 = surface_coeffs(P.model_id, mode, 0, n_surfaces(P.model_id), p)
        g = switching_after(theta, (P.model_id, mode, x0, x1, k0, k1, c0, c1, c2, step, 0.0,
                                    h, p, comp))
        assert abs(g) < 1e-12
        err1 = abs(rec8.impact_time[0] - t)
        err2 = abs(rec8.impact_time[0] - rec2.impact_time[0])
        assert err1 < 1e-3 and (err2 < err1 / 8 or err1 < 1e-9)
        checked += 1
    assert checked >= 4


@pytest.mark.parametrize("zeta", [0.05, 0.1])
def test_linear_oscillator_variance(zeta):
    """q'' + zeta q' + q = F (C3 = C5 = gamma = 0; the barrier at q_i = -0.999 and
    capsize at 10 are never reached: sigma_q ~ 0.04) by the roll scalar kernel: 8
    records (Pierson-Moskowitz, nu_p = 1, K = 512), 20/zeta of transient dropped,
    then 1000 tau.  The record follows the analytic steady state to 1e-3, and the
    control-variate estimate of E[q^2] (the record's mean q^2 minus the steady
    state's, plus its phase average sum amp^2 |H|^2 / 2) is within 2 % of
    int S_F / ((1 - nu^2)^2 + (zeta nu)^2) dnu."""
    sp = ForcingSpectrum("pierson_moskowitz", nu_p=1.0, sigma_f=0.01, gamma=1.0,
                         band_fraction=0.9)
    P = RollParams(model="elastic", nu=1.0, a=0.1, zeta=zeta, gamma=0.0, c3=0.0, c5=0.0,
                   qi=-0.999, q_capsize=10.0)
    num = Numerics(128)
    t0 = 20.0 / zeta
    periods = int(math.ceil((t0 + 1000.0) / P.period))
    m = 8
    fe = ForcedExcitation.from_sea(sp, 77, m, P, periods, num, n_components=512)
    est = []
    for i in range(m):
        rec = forced_record(P, 0.0, 0.0, fe, i, periods, num, stride=4, max_impacts=0)
        assert rec.status == 0 and rec.n_impacts == 0
        use = (rec.tau >= t0) & (rec.tau < t0 + 1000.0)
        t, q = rec.tau[use], rec.dense[use, 0]
        hfun = 1.0 / (1.0 - fe.nu[i] ** 2 + 1j * zeta * fe.nu[i])
        c = fe.amp[i] * hfun * np.exp(1j * fe.phase[i])
        x_ss = (c @ np.exp(1j * np.outer(fe.nu[i], t))).real
        assert np.max(np.abs(q - x_ss)) < 1e-3 * np.max(np.abs(x_ss))
        est.append(np.mean(q**2) - np.mean(x_ss**2) + 0.5 * np.sum(np.abs(c) ** 2))
    assert abs(np.mean(est) / linear_response_variance(sp, zeta) - 1.0) < 0.02


@pytest.mark.parametrize("change, key", [
    (lambda f: ForcedExcitation(f.table[:, :-1], f.nu, f.amp, f.phase), "forcing.table"),
    (lambda f: ForcedExcitation(f.table[:-1], f.nu, f.amp, f.phase), "forcing.table"),
    (lambda f: ForcedExcitation(np.where(np.arange(f.table.shape[1]) == 7, np.nan, f.table),
                                f.nu, f.amp, f.phase), "forcing.table"),
    (lambda f: ForcedExcitation(f.table, f.nu[:, None, :], f.amp, f.phase), "forcing.nu"),
    (lambda f: ForcedExcitation(f.table, f.nu, f.amp[:, :-1], f.phase), "forcing.amp"),
    (lambda f: ForcedExcitation(f.table, f.nu, f.amp, f.phase[:-1]), "forcing.phase"),
    (lambda f: ForcedExcitation(f.table * 1.5, f.nu, f.amp, f.phase), "forcing.table"),
    (lambda f: (f.table, f.nu, f.amp, f.phase), "forcing"),
])
def test_bad_forcing_names_the_key(change, key):
    """One ParameterError line naming the key, before any work."""
    P = _params("elastic")
    fe = ForcedExcitation.from_sea(SEA, 1, 4, P, 2, NUM, n_components=16)
    q0, dq0 = _starts(P, 4)
    with pytest.raises(ParameterError) as err:
        forced_batch(P, q0, dq0, change(fe), 2, NUM)
    assert err.value.key == key
    assert "\n" not in str(err.value)


def test_bad_run_arguments():
    P = _params("elastic")
    fe = ForcedExcitation.from_sea(SEA, 1, 4, P, 2, NUM, n_components=16)
    q0, dq0 = _starts(P, 4)
    for kw, key in (({"periods": 0}, "periods"), ({"kernel": "gpu"}, "kernel"),
                    ({"q0": q0 - 1.0}, "q0")):
        args = {"q0": q0, "periods": 2, **kw}
        with pytest.raises(ParameterError) as err:
            forced_batch(P, args["q0"], dq0, fe, args["periods"], NUM,
                         kernel=kw.get("kernel", "lanes"))
        assert err.value.key == key
    with pytest.raises(ParameterError) as err:
        ForcedExcitation.from_sea(SEA, 1, 4, RollParams(model="elastic", nu=0.9), 2, NUM)
    assert err.value.key == "nu"


# --------------------------------------------------------------------------- #
# Ice impulses
# --------------------------------------------------------------------------- #
ICE = IceLoads(rate=2.0, mean=0.05, distribution="exponential", sign="both", nu=0.88)


@pytest.mark.parametrize("model", MODELS)
def test_lanes_equal_scalar_with_ice_on_a_sea(model):
    """Sea plus Poisson ice (2 per period, mean |J| 0.05, both signs): lane kernel
    (widths 16, 64) and scalar kernel bit-identical, in every model."""
    P = _params(model)
    n = 64
    q0, dq0 = _starts(P, n)
    fe = ForcedExcitation.from_sea(SEA, 5, n, P, 10, NUM, n_components=32, ice=ICE)
    assert np.sum(np.isfinite(fe.ice_times)) > 800
    ref = forced_batch(P, q0, dq0, fe, 10, NUM, kernel="scalar")
    plain = forced_batch(P, q0, dq0, ForcedExcitation(fe.table, fe.nu, fe.amp, fe.phase), 10,
                         NUM, kernel="scalar")
    assert not np.array_equal(ref.final, plain.final, equal_nan=True)
    for width in (16, 64):
        assert _same(ref, forced_batch(P, q0, dq0, fe, 10, NUM, lane_width=width))


def _calm(params, n, periods, numerics, times, jumps):
    _, n_steps = forced_grid(params, periods, numerics)
    return ForcedExcitation(np.zeros((n, 2 * n_steps + 1)), np.ones((n, 1)), np.zeros((n, 1)),
                            np.zeros((n, 1)), times, jumps)


LINEAR = {"model": "elastic", "nu": 1.0, "a": 0.1, "zeta": 0.0, "gamma": 0.0, "c3": 0.0,
          "c5": 0.0, "qi": -0.999, "q_capsize": 10.0}


def test_ice_energy_gain_of_an_undamped_oscillator():
    """q'' + q = 0 kicked by Poisson impulses (rate 0.5 per tau, exponential |J| of mean
    0.02, both signs), from rest, 2000 trajectories x 20 periods: the mean energy
    (q^2 + q'^2) / 2 at the end over the time is lambda E[J^2] / 2 within its 99 %
    interval (2.576 standard errors)."""
    P = RollParams(**LINEAR)
    ice = IceLoads(rate=0.5, mean=0.02, distribution="exponential", sign="both", per="tau")
    n, periods = 2000, 20
    h, n_steps = forced_grid(P, periods, NUM)
    T = n_steps * h
    times, jumps = pad_arrivals(ice_arrivals(ice, 3, n, T))
    res = forced_batch(P, np.zeros(n), np.zeros(n), _calm(P, n, periods, NUM, times, jumps),
                       periods, NUM)
    assert np.all(res.status == 0) and res.n_impacts.sum() == 0
    gain = 0.5 * np.sum(res.final**2, axis=1) / T
    se = np.std(gain, ddof=1) / np.sqrt(n)
    assert abs(gain.mean() - ice.rate * ice.moments()[1] / 2) < 2.576 * se


@pytest.mark.parametrize("kind", ["grid", "inside"])
def test_an_impulse_lands_exactly(kind):
    """One impulse J = 0.05 on q'' + q = 0 at rest, at t_a = 10 h (a grid point) or
    10.37 h (inside a step): q = 0 exactly before t_a and q = J sin(t - t_a),
    q' = J cos(t - t_a) after it to 1e-6 J (RK4 at N = 256; an impulse a step off
    would miss by ~J h = 2e-2 J).  The record at a grid point holds the state
    reached there, before an impulse at that instant (which starts the next step)."""
    P = RollParams(**LINEAR)
    num = Numerics(256)
    h, _ = forced_grid(P, 2, num)
    t_a = 10 * h if kind == "grid" else 10.37 * h
    J = 0.05
    fe = _calm(P, 1, 2, num, np.array([[t_a]]), np.array([[J]]))
    rec = forced_record(P, 0.0, 0.0, fe, 0, 2, num)
    before = rec.tau <= t_a
    assert np.all(rec.dense[before, 0] == 0.0) and np.all(rec.dense[before, 1] == 0.0)
    after = ~before
    dt = rec.tau[after] - t_a
    assert np.max(np.abs(rec.dense[after, 0] - J * np.sin(dt))) < 1e-6 * J
    assert np.max(np.abs(rec.dense[after, 1] - J * np.cos(dt))) < 1e-6 * J


@pytest.mark.parametrize("model", ["model1", "model2", "rk"])
def test_an_impulse_away_from_the_barrier_releases_a_stuck_state(model):
    """Stuck on the barrier under a constant F = -0.5 (pressing), e = 0.5: an impulse
    J = +0.3 at 5.3 h releases it (it lifts off and comes back: impacts), J = -0.3
    (into the barrier) is absorbed (it stays at q_i, no impact)."""
    P = RollParams(model=model, nu=0.88, a=0.1, e=0.5)
    _, n_steps = forced_grid(P, 2, NUM)
    h, _ = forced_grid(P, 2, NUM)
    for J in (0.3, -0.3):
        fe = ForcedExcitation(np.full((1, 2 * n_steps + 1), -0.5), np.zeros((1, 1)),
                              np.full((1, 1), 0.5), np.full((1, 1), math.pi),
                              np.array([[5.3 * h]]), np.array([[J]]))
        rec = forced_record(P, P.qi, 0.0, fe, 0, 2, NUM)
        assert rec.status == 0
        q = rec.dense[:, 0]
        assert np.all(q[:6] == P.qi)
        if J > 0:
            assert rec.n_impacts >= 1 and q.max() > P.qi + 0.01
        else:
            assert rec.n_impacts == 0 and np.all(q == P.qi)


@pytest.mark.parametrize("change, key", [
    (lambda t, j: (t[:, ::-1], j), "forcing.ice_times"),
    (lambda t, j: (t - 100.0, j), "forcing.ice_times"),
    (lambda t, j: (t, j[:, :-1]), "forcing.ice_J"),
    (lambda t, j: (t, None), "forcing.ice_times"),
    (lambda t, j: (np.where(np.arange(t.shape[1]) == 0, np.nan, t), j), "forcing.ice_times"),
])
def test_bad_ice_names_the_key(change, key):
    P = _params("elastic")
    fe = ForcedExcitation.from_sea(SEA, 1, 4, P, 4, NUM, n_components=16, ice=ICE)
    times, jumps = change(fe.ice_times, fe.ice_J)
    q0, dq0 = _starts(P, 4)
    with pytest.raises(ParameterError) as err:
        forced_batch(P, q0, dq0, ForcedExcitation(fe.table, fe.nu, fe.amp, fe.phase, times,
                                                  jumps), 4, NUM)
    assert err.value.key == key
