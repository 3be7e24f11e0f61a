"""``roll chart``: the integrity chart S_f(nu, a) and its erosion thresholds."""
from __future__ import annotations

from roll.cli import basin, common as c

HELP = "integrity chart: S_f over a (nu, a) grid, erosion thresholds per nu"


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("chart", help=HELP, description=HELP + ".")
    c.add_physics(p, a_required=False, nu=False)
    p.add_argument("--nu-min", type=float, default=0.6, help="first frequency ratio, (0, 10] (default 0.6)")
    p.add_argument("--nu-max", type=float, default=1.4, help="last frequency ratio, [nu-min, 10] (default 1.4)")
    p.add_argument("--nu-step", type=float, default=0.04, help="frequency step, > 0 (default 0.04)")
    p.add_argument("--a-min", type=float, default=0.0, help="first amplitude, [0, 10] (default 0)")
    p.add_argument("--a-max", type=float, default=0.3, help="last amplitude, [a-min, 10] (default 0.3)")
    p.add_argument("--a-step", type=float, default=0.008, help="amplitude step, > 0 (default 0.008)")
    p.add_argument("--n", type=int, default=21, help=f"grid points per axis, [3, {c.N_MAX}] (default 21)")
    c.add_numerics(p, periods=100)
    c.add_run(p, "chart.nc")


def run(args, ui: c.Reporter):
    """Check, integrate, return (dataset, summary line)."""
    nu_values = c.sweep("nu", args.nu_min, args.nu_max, args.nu_step, 0.0, 10.0, lo_open=True)
    a_values = c.sweep("a", args.a_min, args.a_max, args.a_step, 0.0, 10.0)
    if len(nu_values) * len(a_values) > c.SWEEP_MAX:
        raise c.CliError("--nu-step, --a-step", f"the chart has {len(nu_values) * len(a_values)} "
                         f"points: allowed at most {c.SWEEP_MAX}")
    params, numerics, threads = basin.checked(args)
    c.check_memory(basin.memory(params, args.n, 0, 0), "--n")

    from roll.mapping.charts import stability_map  # noqa: PLC0415
    from roll.mapping.sampling import basin_grid  # noqa: PLC0415

    total = int(basin_grid(params, args.n)[2].sum()) * len(nu_values) * len(a_values)
    ui.compiling(basin.KERNELS)
    with ui.bar(total, "traj", "chart") as bar:
        ds = stability_map(params, nu_values, a_values, args.n, args.periods, numerics, threads,
                           progress=bar.update)
    return ds, (f"{len(nu_values)} x {len(a_values)} (nu, a) points, "
                f"mean S_f = {float(ds.stability_fraction.mean()):.4f}")
