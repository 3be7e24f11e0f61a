"""Benchmark of the attractor continuation (issue 18's target: one (model, nu) over
75 amplitudes on a 101 x 101 grid with N = 1000 periods in at most 10 minutes on 2
cores), printed beside a baseline run in the same process: the plain S_f sweep of the
same grid, amplitudes and run length (:func:`roll.mapping.basins.basin_sweep`, what
the thesis's S_f needs), so the printed ratio is the price of labelling, seeding,
matching and measuring.

    python -m roll.bench_integrity                      # the issue's size (minutes)
    python -m roll.bench_integrity --amplitudes 15      # a quicker look

Prints the wall time of each, the ratio, the time per amplitude, and whether the
issue's 10-minute target is met at the size run (or, for a smaller run, the time
the issue's size would take at the measured rate per amplitude and grid point).
"""
from __future__ import annotations

import argparse
import time

import numpy as np

__all__ = ["main"]


def main(argv=None) -> int:
    """Run the benchmark (module docstring); returns the exit status."""
    ap = argparse.ArgumentParser(prog="python -m roll.bench_integrity",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default="elastic", help="model (default elastic)")
    ap.add_argument("--e", type=float, default=1.0, help="restitution (default 1)")
    ap.add_argument("--nu", type=float, default=0.88, help="frequency ratio (default 0.88)")
    ap.add_argument("--amplitudes", type=int, default=75, help="amplitudes over [0, 0.3] (default 75)")
    ap.add_argument("--n", type=int, default=101, help="grid points per axis (default 101)")
    ap.add_argument("--periods", type=int, default=1000, help="run length N (default 1000)")
    ap.add_argument("--settle", type=int, default=100, help="further periods (default 100)")
    ap.add_argument("--threads", type=int, default=2, help="numba threads (default 2)")
    ap.add_argument("--no-doubling", action="store_true", help="skip the label-doubling check")
    args = ap.parse_args(argv)

    from roll.integrate.batch import set_threads  # noqa: PLC0415
    from roll.mapping.basins import basin_sweep  # noqa: PLC0415
    from roll.mapping.attractor_basins import default_window  # noqa: PLC0415
    from roll.mapping.profiles import integrity_sweep  # noqa: PLC0415
    from roll.params import RollParams  # noqa: PLC0415

    threads = set_threads(args.threads)
    a = np.round(np.linspace(0.0, 0.3, args.amplitudes), 12)
    p = RollParams(model=args.model, e=args.e, nu=args.nu, a=0.0)
    integrity_sweep(p, "a", a[:2], 9, 4, 4, window=4, check_doubling=False)  # compile
    t0 = time.perf_counter()
    base = basin_sweep(p, a, args.n, args.periods + args.settle, threads=threads, window=2,
                       max_attractors=1)
    t_base = time.perf_counter() - t0
    t0 = time.perf_counter()
    ds = integrity_sweep(p, "a", a, args.n, args.periods, args.settle, threads=threads,
                         window=default_window(args.periods, args.settle),
                         check_doubling=not args.no_doubling)
    t_cont = time.perf_counter() - t0
    print(f"{args.model}, nu = {args.nu:g}: {args.amplitudes} amplitudes, {args.n} x {args.n} grid, "
          f"N = {args.periods} + {args.settle} periods, {threads} threads"
          + ("" if args.no_doubling else ", labels checked by doubling the run"))
    print(f"  baseline S_f sweep (same grid and run): {t_base:8.1f} s")
    print(f"  continuation with integrity measures:   {t_cont:8.1f} s  "
          f"({t_cont / t_base:.2f}x the baseline, {t_cont / args.amplitudes:.2f} s per amplitude)")
    print(f"  attractors along the continuation: {ds.sizes['attractor_id']}; S_f at N from "
          f"{float(base.stability_fraction[0]):.3f} to {float(base.stability_fraction[-1]):.3f}")
    full = args.amplitudes == 75 and args.n == 101 and args.periods == 1000
    scale = (75 / args.amplitudes) * (101 / args.n) ** 2 * (1100 / (args.periods + args.settle))
    if full:
        print(f"  issue 18 target (<= 600 s on 2 cores): {'met' if t_cont <= 600 else 'NOT met'}")
    else:
        print(f"  at the issue's size (75 x 101^2 x 1100 periods) this rate gives about "
              f"{t_cont * scale:.0f} s (target <= 600 s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
