"""``roll sf``: the stability fraction S_f against the forcing amplitude a."""
from __future__ import annotations

from roll.cli import basin, common as c

HELP = "stability fraction S_f over a sweep of the amplitude a"


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("sf", help=HELP, description=HELP + " (the workflow's S_f sweep).")
    c.add_physics(p, a_required=False)
    p.add_argument("--a-min", type=float, default=0.0, help="first amplitude, [0, 10] (default 0)")
    p.add_argument("--a-max", type=float, default=0.3, help="last amplitude, [a-min, 10] (default 0.3)")
    p.add_argument("--a-step", type=float, default=0.004, help="amplitude step, > 0 (default 0.004)")
    p.add_argument("--n", type=int, default=51, help=f"grid points per axis, [3, {c.N_MAX}] (default 51)")
    c.add_numerics(p, periods=100)
    c.add_run(p, "sf.nc")


def run(args, ui: c.Reporter):
    """Check, integrate, return (dataset, summary line)."""
    a_values = c.sweep("a", args.a_min, args.a_max, args.a_step, 0.0, 10.0)
    params, numerics, threads = basin.checked(args)
    c.check_memory(basin.memory(params, args.n, len(a_values), 2), "--n, --a-step")

    from roll.mapping.basins import basin_sweep  # noqa: PLC0415
    from roll.mapping.sampling import basin_grid  # noqa: PLC0415
    from roll.pipeline.basins import SF_DROP  # noqa: PLC0415

    total = int(basin_grid(params, args.n)[2].sum()) * len(a_values)
    ui.compiling(basin.KERNELS)
    with ui.bar(total, "traj", "S_f sweep") as bar:
        ds = basin_sweep(params, a_values, args.n, args.periods, numerics, threads, window=2,
                         max_attractors=1, progress=bar.update).drop_vars(SF_DROP)
    sf = ds.stability_fraction.values
    return ds, (f"{len(a_values)} amplitudes, S_f from {sf[0]:.4f} (a = {a_values[0]:g}) "
                f"to {sf[-1]:.4f} (a = {a_values[-1]:g})")
