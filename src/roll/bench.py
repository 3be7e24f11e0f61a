"""Benchmark of the batch kernels on the workload W of the performance issue.

    python -m roll.bench [--n 50] [--periods 100] [--models elastic,model1,...]

W: the initial conditions of an n x n grid (end points included) that lie inside
the grazing orbit, nu = 0.88, a = 0.10, ``periods`` forcing periods, RK4 at 128
steps per period with impact location, early stop at capsize.  For each model it
prints RK4 steps/s and trajectories/s of the lane kernel with 1 and 2 threads
and of the plain scalar kernel with 1 thread, and, in the same run, scipy's
DOP853 (rtol 1e-9, restarted at each impact) on a 20-trajectory subset, with the
ratios; every time is the best of ``--repeat`` runs, as the machine may be
shared.  It checks that the lane kernel (1 and 2 threads) and the scalar kernel
give identical capsize flags (and identical everything else) on W.  Numbers are
printed, not asserted.

    python -m roll.bench [--repeat 3] [--lane-width 64] [--scipy 20] [--limit PATH]

With the hand-written C lockstep loop of the performance issue
(``../shared/bench/limit.py`` beside the repository, or ``--limit PATH``; it needs
gcc) the elastic case is also run by that C loop on the same initial conditions, in
the same process and sitting, and the ratio C time / lanes time is printed (1.0:
as fast as the C loop); for every model the ratio of its lane rate to elastic's and
the 2-thread speed-up are printed beside it.  The C loop is not part of roll: it is
loaded from where it lies, never copied.

    python -m roll.bench [--sea-sigma 0.02,0.0707] [--sea-components 256] [--sea-chunk 256]

Irregular sea (issue 20): for each model the lane kernel (one thread) under a JONSWAP
sea (nu_p = nu = 0.88, gamma = 3.3) on the same initial conditions, beside the harmonic
lane kernel run in the same chunks of trajectories (the sea's tables are built per
chunk, outside the timer, to bound memory); the ratio of their RK4 steps/s is printed
twice: whole calls (``forced_batch`` with its checks of the forcing, O(n K) cosines and a
pass over the table, against ``run_batch``) and the compiled kernels alone (the results'
``kernel_seconds``; the issue's target >= 0.5 is the kernel's), with the tables' time.
Two seas by default: sigma_F = 0.02, which capsizes about as often as the harmonic W
(a few per cent), and a / sqrt 2 = 0.0707 (the variance of a sin(nu tau)), which
capsizes nearly every trajectory within a few periods: there a lane idles from its
capsize to the end of the period (lanes refill at period boundaries), which the steps/s
of the survivors does not count.
Beside them, the forced lane kernel with a sin(nu tau) given as every trajectory's table:
the same dynamics as the harmonic run, so its ratio is the forced variant's own cost.
``--sea-chunk 0`` skips these.

    python -m roll.bench --mc 100000 [--mc-threads 2]

Monte Carlo throughput (issue 20's "1e5 realisations x 200 periods of Model 2 in at most
5 minutes on 2 cores"): ``roll.mapping.capsize_probability`` for Model 2, e = 0.8, a JONSWAP
sea nu_p = 0.9, gamma 3.3, sigma_F = 0.04, from rest, 200 periods, the given number of
trajectories on ``--mc-threads`` threads, everything timed (tables, kernel, summary);
prints the wall time, the time scaled to 1e5 and P(capsize).  Off by default (0).
"""
from __future__ import annotations

import argparse
import importlib.util
import os
import shutil
import time
from pathlib import Path

import numpy as np

from roll.excitation.spectrum import ForcingSpectrum
from roll.integrate.batch import DEFAULT_LANE_WIDTH, run_batch
from roll.integrate.forced import ForcedExcitation, forced_batch
from roll.mapping.sampling import basin_grid
from roll.params import MODELS, Numerics, RollParams
from roll.models import restitution


def rk4_steps(res, params, N, periods):
    """RK4 grid steps a run took: periods N for a survivor, up to its capsize else."""
    h = params.period / N
    return float(np.sum(np.where(res.capsized, np.ceil(res.tau_end / h), periods * N)))


def scipy_dop853(params: RollParams, q0, dq0, periods: int) -> tuple[float, np.ndarray]:
    """Reference: scipy DOP853 on the physical equation with the impact map applied
    at each located crossing (terminal events), restarted after each impact."""
    from scipy.integrate import solve_ivp

    P = params
    r = -restitution(P)
    zeta = P.zeta_effective

    def f(t, y):
        q, dq = y
        return [dq, -zeta * dq - P.gamma * dq * abs(dq) - (q + P.c3 * q**3 + P.c5 * q**5)
                + P.a * np.sin(P.nu * t)]

    def hit(t, y):
        return y[0] - P.qi

    hit.terminal, hit.direction = True, -1

    def cap(t, y):
        return y[0] - P.q_capsize

    cap.terminal, cap.direction = True, 1
    T_end = periods * P.period
    caps = np.zeros(len(q0), bool)
    t0 = time.perf_counter()
    for i in range(len(q0)):
        t, y = 0.0, [q0[i], dq0[i]]
        for _ in range(100000):
            sol = solve_ivp(f, (t, T_end), y, method="DOP853", rtol=1e-9, atol=1e-12,
                            events=(hit, cap))
            if sol.status == 1 and sol.t_events[1].size:
                caps[i] = True
                break
            if sol.status == 1 and sol.t_events[0].size:
                t = float(sol.t_events[0][0])
                y = [P.qi, r * float(sol.y_events[0][0][1])]
                if t >= T_end:
                    break
                continue
            break
    return time.perf_counter() - t0, caps


#: Where the performance issue's C reference usually lies: beside the repository.
DEFAULT_LIMIT = Path(__file__).resolve().parents[3] / "shared" / "bench" / "limit.py"


def load_limit(path):
    """The C-reference module ``limit.py`` at ``path`` (its ``build``, ``run_c``), or
    (None, reason) when it or gcc is missing."""
    path = Path(path)
    if not path.is_file():
        return None, f"{path} not found (pass --limit PATH)"
    if shutil.which("gcc") is None:
        return None, "gcc not found"
    spec = importlib.util.spec_from_file_location("roll_bench_limit", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod, ""


def c_reference(limit, z0, w0, periods: int, repeat: int) -> float:
    """Best time of the C lockstep loop of ``limit`` on (z0, z0') over ``periods``
    periods at 128 steps per period (one thread)."""
    lib = limit.build()
    z0 = np.ascontiguousarray(z0, dtype=float)
    w0 = np.ascontiguousarray(w0, dtype=float)
    return min(limit.run_c(lib, z0, w0, nper=periods, nsub=128)[0]
               for _ in range(max(1, repeat)))


def _forced_and_harmonic(P, q0, dq0, fe, periods, num, lane_width, repeat):
    """((best seconds, result, best kernel seconds) of forced_batch under ``fe``, the same
    of the harmonic lane kernel), one thread each, alternated ``repeat`` times.  The
    kernel seconds are the results' ``kernel_seconds``: the compiled kernel alone,
    without forced_batch's checks of the forcing (O(n K) cosines and a pass over the
    table) or run_batch's set-up."""
    best = [(np.inf, None, np.inf), (np.inf, None, np.inf)]
    for _ in range(max(1, repeat)):
        for k, run in enumerate((
                lambda: forced_batch(P, q0, dq0, fe, periods, num, 1, lane_width=lane_width),
                lambda: run_batch(P, q0, dq0, periods, num, 1, kernel="lanes",
                                  lane_width=lane_width))):
            t0 = time.perf_counter()
            res = run()
            dt = time.perf_counter() - t0
            best[k] = (min(best[k][0], dt), res, min(best[k][2], res.kernel_seconds))
    return best[0], best[1]


def sea_against_harmonic(P: RollParams, q0, dq0, periods: int, num: Numerics, lane_width: int,
                         sigma: float, n_components: int, chunk: int, repeat: int) -> dict:
    """Lane kernel, one thread, under a JONSWAP sea and under a sin(nu tau) on the same
    initial conditions, in the same chunks (best of ``repeat`` per chunk): steps/s of
    each, their ratio, capsized fractions and the seconds spent building tables."""
    sea = ForcingSpectrum("jonswap", nu_p=P.nu, sigma_f=sigma, gamma=3.3)
    N = num.effective_steps(P)
    warm = ForcedExcitation.from_sea(sea, 2026, 8, P, 2, num, n_components)  # load the cache
    forced_batch(P, q0[:8], dq0[:8], warm, 2, num, 1, lane_width=lane_width)
    t_sea = t_harm = t_tab = k_sea = k_harm = 0.0
    steps_sea = steps_harm = 0.0
    cap_sea = cap_harm = 0
    for s in range(0, len(q0), chunk):
        idx = np.arange(s, min(s + chunk, len(q0)))
        t0 = time.perf_counter()
        fe = ForcedExcitation.from_sea(sea, 2026, idx, P, periods, num, n_components)
        t_tab += time.perf_counter() - t0
        (best_s, rs, kern_s), (best_h, rh, kern_h) = _forced_and_harmonic(
            P, q0[idx], dq0[idx], fe, periods, num, lane_width, repeat)
        t_sea += best_s
        t_harm += best_h
        k_sea += kern_s
        k_harm += kern_h
        steps_sea += rk4_steps(rs, P, N, periods)
        steps_harm += rk4_steps(rh, P, N, periods)
        cap_sea += int(rs.capsized.sum())
        cap_harm += int(rh.capsized.sum())
    return {"sea": steps_sea / t_sea, "harmonic": steps_harm / t_harm,
            "ratio": (steps_sea / t_sea) / (steps_harm / t_harm),
            "kernel_ratio": (steps_sea / k_sea) / (steps_harm / k_harm),
            "capsized_sea": cap_sea / len(q0), "capsized_harmonic": cap_harm / len(q0),
            "table_seconds": t_tab}


def table_against_harmonic(P: RollParams, q0, dq0, periods: int, num: Numerics,
                           lane_width: int, chunk: int, repeat: int) -> dict:
    """The forced lane kernel (one thread) with a sin(nu tau) given as each trajectory's
    table, against the harmonic lane kernel, in the same chunks: the same dynamics (same
    impacts and capsizes), so the ratio is the forced variant's own cost (reading one
    table row per lane at every step: 16 bytes per RK4 step from memory)."""
    from roll.integrate.forced import forced_grid  # noqa: PLC0415
    from roll.integrate.rk4 import sine_table  # noqa: PLC0415

    _, n_steps = forced_grid(P, periods, num)
    N = n_steps // periods
    row = P.a * sine_table(N)[np.arange(2 * n_steps + 2 * N) % (2 * N)]
    t_f = t_h = k_f = k_h = 0.0
    same = True
    warm = ForcedExcitation(np.tile(row, (8, 1)), np.full((8, 1), P.nu), np.full((8, 1), P.a),
                            np.full((8, 1), -0.5 * np.pi))
    forced_batch(P, q0[:8], dq0[:8], warm, periods, num, 1, lane_width=lane_width)  # the cache
    for s in range(0, len(q0), chunk):
        idx = np.arange(s, min(s + chunk, len(q0)))
        k = len(idx)
        fe = ForcedExcitation(np.tile(row, (k, 1)), np.full((k, 1), P.nu), np.full((k, 1), P.a),
                              np.full((k, 1), -0.5 * np.pi))
        (best_f, rf, kern_f), (best_h, rh, kern_h) = _forced_and_harmonic(
            P, q0[idx], dq0[idx], fe, periods, num, lane_width, repeat)
        t_f += best_f
        t_h += best_h
        k_f += kern_f
        k_h += kern_h
        same = same and np.array_equal(rf.status, rh.status)
    return {"ratio": t_h / t_f, "kernel_ratio": k_h / k_f, "same_status": same}


def monte_carlo_throughput(n: int, threads: int, periods: int = 200) -> float:
    """Time ``capsize_probability`` (Model 2, e = 0.8, JONSWAP nu_p = 0.9, gamma 3.3,
    sigma_F = 0.04, from rest) for n trajectories x ``periods`` on ``threads`` threads,
    after a small warm-up run; prints and returns the wall seconds."""
    from roll.mapping.capsize_probability import capsize_probability  # noqa: PLC0415

    P = RollParams(model="model2", nu=0.9, e=0.8)
    sea = ForcingSpectrum("jonswap", nu_p=0.9, sigma_f=0.04, gamma=3.3)
    capsize_probability(P, sea, 1, 64, 4, threads=threads)
    t0 = time.perf_counter()
    ds = capsize_probability(P, sea, 2026, n, periods, threads=threads)
    dt = time.perf_counter() - t0
    print(f"\nMonte Carlo: model2, e = 0.8, JONSWAP nu_p = 0.9, gamma 3.3, sigma_F = 0.04, "
          f"{n} trajectories x {periods} periods on {threads} threads: {dt:.1f} s "
          f"({dt * 1e5 / n:.0f} s per 1e5; target <= 300 s on 2 cores); P(capsize) = "
          f"{float(ds.capsize_probability):.4f} [{float(ds.capsize_probability_lower):.4f}, "
          f"{float(ds.capsize_probability_upper):.4f}]")
    return dt


def main(argv=None) -> int:
    """Run the benchmark (command line in ``argv``); prints, returns 0."""
    ap = argparse.ArgumentParser(prog="python -m roll.bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=50, help="grid points per axis (default 50)")
    ap.add_argument("--periods", type=int, default=100, help="forcing periods (default 100)")
    ap.add_argument("--models", default=",".join(MODELS), help="comma-separated models")
    ap.add_argument("--scipy", type=int, default=20, help="trajectories for scipy DOP853 (0: skip)")
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs per kernel, the best time is kept (default 3)")
    ap.add_argument("--lane-width", type=int, default=DEFAULT_LANE_WIDTH,
                    help=f"lanes per block of the lane kernel (default {DEFAULT_LANE_WIDTH})")
    ap.add_argument("--limit", default=os.environ.get("ROLL_BENCH_LIMIT", str(DEFAULT_LIMIT)),
                    help="the C reference limit.py of the performance issue (default: "
                         "../shared/bench/limit.py beside the repository)")
    ap.add_argument("--sea-sigma", default="0.02,0.0707",
                    help="comma-separated sigma_F of the irregular-sea comparison "
                         "(default 0.02,0.0707)")
    ap.add_argument("--sea-components", type=int, default=256,
                    help="components K of the sea (default 256)")
    ap.add_argument("--sea-chunk", type=int, default=256,
                    help="trajectories per chunk of the sea comparison (0: skip it)")
    ap.add_argument("--mc", type=int, default=0,
                    help="trajectories of the Monte Carlo throughput run (0: skip it)")
    ap.add_argument("--mc-threads", type=int, default=2,
                    help="threads of the Monte Carlo throughput run (default 2)")
    args = ap.parse_args(argv)
    sigmas = [float(v) for v in str(args.sea_sigma).split(",") if v.strip()]
    limit, why = load_limit(args.limit)
    elastic_rate = None
    N = 128
    num = Numerics(N)
    for model in args.models.split(","):
        P = RollParams(model=model, nu=0.88, a=0.10, e=1.0 if model == "elastic" else 0.8)
        z0, dz0, inside = basin_grid(P, args.n)
        iz, iv = np.nonzero(inside)
        q0, dq0 = z0[iz] + P.qi, dz0[iv]
        lw = args.lane_width
        # compile / load the cache
        run_batch(P, q0[:8], dq0[:8], 2, num, 1, kernel="lanes", lane_width=lw)
        run_batch(P, q0[:8], dq0[:8], 2, num, 1, kernel="scalar")
        rows = {}
        results = {}
        for label, kernel, threads in (("scalar, 1 thread", "scalar", 1),
                                       ("lanes, 1 thread", "lanes", 1),
                                       ("lanes, 2 threads", "lanes", 2)):
            dt = np.inf
            for _ in range(max(1, args.repeat)):
                t0 = time.perf_counter()
                res = run_batch(P, q0, dq0, args.periods, num, threads, kernel=kernel,
                                lane_width=lw)
                dt = min(dt, time.perf_counter() - t0)
            rows[label] = (rk4_steps(res, P, N, args.periods) / dt, len(q0) / dt)
            results[label] = res
        ref = results["scalar, 1 thread"]
        same = all(np.array_equal(getattr(ref, k), getattr(results[lab], k), equal_nan=True)
                   for lab in ("lanes, 1 thread", "lanes, 2 threads")
                   for k in ("status", "tau_end", "n_impacts", "n_sticks", "final"))
        print(f"\nmodel {model}: W = {len(q0)} trajectories x {args.periods} periods, "
              f"N = {N}, capsized {ref.capsized.mean():.3f}")
        base = rows["scalar, 1 thread"]
        for label, (sps, tps) in rows.items():
            print(f"  {label:18s} {sps:12.3e} RK4 steps/s {tps:10.1f} traj/s "
                  f"({sps / base[0]:5.2f}x scalar)")
        print(f"  lanes == scalar on W (capsize flags, times, impacts, final states): {same}")
        one, two = rows["lanes, 1 thread"][0], rows["lanes, 2 threads"][0]
        print(f"  2 threads / 1 thread: {two / one:.2f}x (target >= 1.8x)")
        if model == "elastic":
            elastic_rate = one
            if limit is None:
                print(f"  C lockstep reference: not run ({why})")
            else:
                t_c = c_reference(limit, q0 - P.qi, dq0, args.periods, args.repeat)
                t_l = len(q0) / rows["lanes, 1 thread"][1]
                print(f"  C lockstep reference (limit.py, 1 thread): {t_c:.3f} s against lanes "
                      f"{t_l:.3f} s: ratio C/lanes = {t_c / t_l:.2f} (target >= 0.8)")
        elif elastic_rate is not None:
            print(f"  lanes rate / elastic's: {one / elastic_rate:.2f} (target >= 0.8)")
        if args.sea_chunk > 0:
            tv = table_against_harmonic(P, q0, dq0, args.periods, num, lw, args.sea_chunk,
                                        args.repeat)
            print(f"  forced lane kernel on a sin(nu tau) given as a table (same dynamics: same "
                  f"capsizes {tv['same_status']}), 1 thread: {tv['ratio']:.2f} x the harmonic "
                  f"lane kernel's rate, whole calls (kernels alone {tv['kernel_ratio']:.2f} x)")
        for sigma in (sigmas if args.sea_chunk > 0 else []):
            sv = sea_against_harmonic(P, q0, dq0, args.periods, num, lw, sigma,
                                      args.sea_components, args.sea_chunk, args.repeat)
            print(f"  irregular sea (JONSWAP nu_p = {P.nu}, gamma 3.3, sigma_F = {sigma:.4f}, "
                  f"K = {args.sea_components}), lanes 1 thread: {sv['sea']:12.3e} RK4 steps/s "
                  f"against harmonic {sv['harmonic']:12.3e} in the same chunks: ratio "
                  f"{sv['ratio']:.2f}, whole calls (forced_batch's checks of the forcing "
                  f"included); kernels alone {sv['kernel_ratio']:.2f} (target >= 0.5); "
                  f"capsized {sv['capsized_sea']:.3f} (harmonic {sv['capsized_harmonic']:.3f}); "
                  f"tables built in "
                  f"{sv['table_seconds']:.1f} s (not timed)")
        if args.scipy:
            k = min(args.scipy, len(q0))
            idx = np.linspace(0, len(q0) - 1, k).astype(int)
            dt = np.inf
            for _ in range(max(1, args.repeat)):
                dt_r, caps = scipy_dop853(P, q0[idx], dq0[idx], args.periods)
                dt = min(dt, dt_r)
            tps = k / dt
            print(f"  scipy DOP853 ({k} traj) {tps:10.2f} traj/s; lanes/1 thread is "
                  f"{rows['lanes, 1 thread'][1] / tps:8.0f}x, lanes/2 threads "
                  f"{rows['lanes, 2 threads'][1] / tps:8.0f}x per trajectory; "
                  f"capsize flags agree on {np.mean(caps == ref.capsized[idx]):.2f} of the subset")
    if args.mc > 0:
        monte_carlo_throughput(args.mc, args.mc_threads)
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
