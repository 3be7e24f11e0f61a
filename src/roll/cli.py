"""Command line: explore one case without the workflow.

    roll simulate --model M --nu NU --a A --e E --qi QI --q0 Q0 --dq0 DQ0 --periods N
                  [--transient N] [--steps-per-period N] --out FILE.nc
    roll basin    --model M --nu NU --a A --e E --qi QI --n N --periods N
                  [--steps-per-period N] [--threads N] --out FILE.nc

Every value is checked before anything is computed; a bad one exits with status 2
and a message naming the option and its allowed range.  Output is written
atomically (never a truncated file under the final name).
"""
from __future__ import annotations

import argparse
import os
import sys
import time

from roll.params import MODELS, Numerics, ParameterError, RollParams

# parameter key -> command-line option, for error messages
OPTION = {
    "model": "--model", "nu": "--nu", "a": "--a", "e": "--e", "qi": "--qi",
    "zeta": "--zeta", "gamma": "--gamma", "c3": "--c3", "c5": "--c5",
    "q_capsize": "--q-capsize", "eqdamp_reading": "--eqdamp-reading",
    "model1_jump": "--model1-jump", "v_stick": "--v-stick", "q0": "--q0", "dq0": "--dq0",
    "periods": "--periods", "transient": "--transient", "n": "--n", "threads": "--threads",
    "steps_per_period": "--steps-per-period", "max_events_per_step": "--max-events-per-step",
}


def _physics_args(p: argparse.ArgumentParser) -> None:
    d = RollParams()
    p.add_argument("--model", required=True, choices=MODELS, help="model to integrate")
    p.add_argument("--nu", type=float, required=True, help="excitation frequency ratio nu, (0, 10]")
    p.add_argument("--a", type=float, required=True, help="excitation amplitude a, [0, 10]")
    p.add_argument("--e", type=float, default=d.e, help="coefficient of restitution e, (0, 1] (default 1)")
    p.add_argument("--qi", type=float, default=d.qi, help="barrier angle q_i, (-1, 0) (default -0.4)")
    p.add_argument("--zeta", type=float, default=d.zeta, help="linear damping zeta-bar, [0, 10] (default 0.01)")
    p.add_argument("--gamma", type=float, default=d.gamma, help="quadratic damping, [0, 10] (default 0.005)")
    p.add_argument("--c3", type=float, default=d.c3, help="cubic restoring coefficient (default -1.1)")
    p.add_argument("--c5", type=float, default=d.c5, help="quintic restoring coefficient (default 0.1)")
    p.add_argument("--q-capsize", type=float, default=d.q_capsize, help="capsize angle, (0, 10] (default 1)")
    p.add_argument("--eqdamp-reading", default=d.eqdamp_reading, choices=("pi", "2pi"),
                   help="equivalent damping (1-e^2) nu / pi (default) or eq. 4.31's / (2 pi)")
    p.add_argument("--model1-jump", default=d.model1_jump, choices=("delta_limit", "restitution"),
                   help="model1 velocity jump exp(-(1-e)) (default) or e")
    p.add_argument("--v-stick", type=float, default=d.v_stick, help="sticking speed, [0, 1e-2] (default 1e-7)")
    p.add_argument("--periods", type=int, required=True, help="forcing periods to integrate, >= 1")
    p.add_argument("--steps-per-period", type=int, default=Numerics().steps_per_period,
                   help="RK4 steps per forcing period, [8, 65536] (default 128)")
    p.add_argument("--max-events-per-step", type=int, default=Numerics().max_events_per_step,
                   help="cap on events in one step, [4, 100000] (default 256)")
    p.add_argument("--out", required=True, help="output NetCDF file")


def build_parser() -> argparse.ArgumentParser:
    """The ``roll`` argument parser: subcommands ``simulate`` and ``basin``."""
    parser = argparse.ArgumentParser(prog="roll", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    sim = sub.add_parser("simulate", help="integrate one trajectory and write a NetCDF time series")
    _physics_args(sim)
    sim.add_argument("--q0", type=float, required=True, help="initial roll angle q0, [qi, q_capsize)")
    sim.add_argument("--dq0", type=float, required=True, help="initial roll rate q0', [-10, 10]")
    sim.add_argument("--transient", type=int, default=0,
                     help="periods dropped from the stored series, [0, periods) (default 0)")
    bas = sub.add_parser("basin", help="safe basin over the grazing orbit and its stability fraction")
    _physics_args(bas)
    bas.add_argument("--n", type=int, required=True, help="grid points per axis, [3, 4001]")
    bas.add_argument("--threads", type=int, default=1, help="numba threads, >= 1 (default 1)")
    return parser


def _params(args) -> tuple[RollParams, Numerics]:
    params = RollParams(
        model=args.model, nu=args.nu, a=args.a, e=args.e, qi=args.qi, zeta=args.zeta,
        gamma=args.gamma, c3=args.c3, c5=args.c5, q_capsize=args.q_capsize,
        eqdamp_reading=args.eqdamp_reading, model1_jump=args.model1_jump, v_stick=args.v_stick,
    )
    return params, Numerics(args.steps_per_period, args.max_events_per_step)


def _check_out(path: str) -> None:
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise ParameterError(f"out: directory {d} does not exist", "out")
    if not os.access(d, os.W_OK):
        raise ParameterError(f"out: directory {d} is not writable", "out")


def main(argv=None) -> int:
    """Run the ``roll`` command line on ``argv``; returns the exit status (2 for a bad
    value, naming the option)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        from roll.io import write_netcdf  # noqa: deferred: keeps --help fast

        params, numerics = _params(args)
        _check_out(args.out)
        inputs = {k: v for k, v in vars(args).items() if k != "out"}
        t0 = time.perf_counter()
        if args.command == "simulate":
            from roll.integrate.trajectory import check_initial_condition, simulate, trajectory_dataset
            from roll.params import check_periods

            check_periods("periods", args.periods, 1)
            check_periods("transient", args.transient, 0, args.periods - 1)
            check_initial_condition(params, args.q0, args.dq0)
            traj = simulate(params, args.q0, args.dq0, args.periods, numerics)
            ds = trajectory_dataset(traj, args.transient)
            summary = (f"{'capsized at tau = %.6g' % traj.tau_end if traj.capsized else 'safe'}, "
                       f"{traj.n_impacts} impacts")
        else:
            from roll.integrate.batch import set_threads
            from roll.mapping.basins import compute_basin
            from roll.params import check_periods

            check_periods("n", args.n, 3, 4001)
            check_periods("periods", args.periods, 1)
            set_threads(args.threads)
            ds = compute_basin(params, args.n, args.periods, numerics, args.threads)
            summary = (f"S_f = {ds.attrs['stability_fraction']:.6f} "
                       f"+- {ds.attrs['stability_fraction_stderr']:.6f} "
                       f"({ds.attrs['n_safe']}/{ds.attrs['n_inside']} safe)")
        write_netcdf(ds, args.out, inputs=inputs)
    except ParameterError as exc:
        opt = OPTION.get(exc.key, exc.key)
        parser.exit(2, f"roll {args.command}: error: {opt}: {exc}\n")
    print(f"roll {args.command}: {summary}; wrote {args.out} in {time.perf_counter() - t0:.2f} s")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
