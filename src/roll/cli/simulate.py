"""``roll simulate``: one trajectory to a NetCDF time series."""
from __future__ import annotations

from roll.cli import common as c

HELP = "integrate one trajectory and write a NetCDF time series"
KERNELS = ("integrate_kernel",)
#: bytes per dense output row: the five dense columns, the dataset's copies and the
#: writer's (measured 95 B/row at 2.56e6 rows, with 35 % kept in hand)
ROW_BYTES = 128
FIXED_BYTES = 3 * 200_000 * 8 + c.PROCESS_BYTES


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("simulate", help=HELP, description=HELP + ".")
    c.add_physics(p)
    p.add_argument("--q0", type=float, default=0.0, help="initial roll angle q0, [qi, q_capsize) (default 0)")
    p.add_argument("--dq0", type=float, default=0.0, help="initial roll rate q0', [-10, 10] (default 0)")
    c.add_numerics(p, periods=100)
    p.add_argument("--transient", type=int, default=0,
                   help="periods dropped from the stored series, [0, periods) (default 0)")
    c.add_run(p, "simulate.nc", threads=False)


def memory(periods: int, steps_per_period: int) -> int:
    """Estimated peak bytes of a run with dense output."""
    return (periods * steps_per_period + 1) * ROW_BYTES + FIXED_BYTES


def run(args, ui: c.Reporter):
    """Check, integrate, return (dataset, summary line)."""
    from roll.integrate.trajectory import check_initial_condition  # noqa: PLC0415
    from roll.params import check_periods  # noqa: PLC0415

    params = c.params_of(args)
    numerics = c.numerics_of(args)
    check_periods("transient", args.transient, 0, args.periods - 1)
    check_initial_condition(params, args.q0, args.dq0)
    c.check_out(args.out, ".nc")
    c.check_memory(memory(args.periods, args.steps_per_period), "--periods x --steps-per-period")

    from roll.integrate.trajectory import simulate, trajectory_dataset  # noqa: PLC0415

    ui.compiling(KERNELS)
    traj = simulate(params, args.q0, args.dq0, args.periods, numerics)
    ds = trajectory_dataset(traj, args.transient)
    verdict = f"capsized at tau = {traj.tau_end:.6g}" if traj.capsized else "safe"
    summary = f"{verdict}, {traj.n_impacts} impacts"
    if ds.attrs.get("impacts_truncated"):
        summary += (f" (impact record truncated: {ds.attrs['n_impacts_total']} impacts, "
                    "the first ones stored)")
    n_eff = ds.attrs.get("steps_per_period_effective", args.steps_per_period)
    if n_eff > args.steps_per_period:
        summary += (f"; step refined to {n_eff} steps per forcing period "
                    f"(natural-period bound, {args.steps_per_period} asked)")
    return ds, summary
