"""``roll integrity``: the attractors of one case continued over a (or nu), each
value's attractor-resolved basin and its integrity measures (GIM, IIM, LIM, IF,
uncertainty exponent, basin entropy)."""
from __future__ import annotations

from roll.cli import basin, common as c

HELP = "attractors continued over a or nu, with the dynamical integrity measures"


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("integrity", help=HELP, description=HELP + " (the workflow's integrity stage).")
    c.add_physics(p, a_required=False)
    p.add_argument("--a", type=float, default=None,
                   help="fixed excitation amplitude a of a continuation over nu, [0, 10]")
    p.add_argument("--over", choices=("a", "nu"), default="a",
                   help="continued parameter (default a; the other is fixed by --nu or --a)")
    p.add_argument("--min", type=float, default=0.0, dest="vmin", help="first value, [0, 10] (default 0)")
    p.add_argument("--max", type=float, default=0.3, dest="vmax", help="last value, [min, 10] (default 0.3)")
    p.add_argument("--step", type=float, default=0.01, help="step, > 0 (default 0.01)")
    p.add_argument("--n", type=int, default=51, help=f"grid points per axis, [5, {c.N_MAX}] (default 51)")
    add_attractor_options(p)
    p.add_argument("--radii", type=float, nargs="+", default=[0.02, 0.05],
                   help="IIM opening radii, (0, 1] (default 0.02 0.05)")
    c.add_numerics(p, periods=100)
    c.add_run(p, "integrity.nc")


def add_attractor_options(p) -> None:
    """--settle and --no-doubling (shared with ``roll basin --attractors``)."""
    p.add_argument("--settle", type=int, default=100,
                   help="further periods before the attractors are read, [0, 1000000] (default 100)")
    p.add_argument("--no-doubling", action="store_true",
                   help="skip the check that doubling the run leaves the labels unchanged")


def check_attractor_options(args) -> None:
    """Range checks of --settle (and --radii where present)."""
    c.count("--settle", args.settle, 0, 1_000_000)
    for r in getattr(args, "radii", []):
        if not 0.0 < r <= 1.0:
            raise c.CliError("--radii", f"{r} is out of range: allowed (0, 1]")


def run(args, ui: c.Reporter):
    """Check, integrate, return (dataset, summary line)."""
    values = c.sweep("", args.vmin, args.vmax, args.step, 0.0, 10.0, lo_open=args.over == "nu")
    if args.over == "nu":
        if getattr(args, "a", None) is None:
            raise c.CliError("--a", "is required with --over nu (the fixed amplitude)")
        args.nu = float(values[0])
    else:
        args.a = float(values[0])
    params, numerics, threads = basin.checked(args)
    c.count("--n", args.n, 5, c.N_MAX)
    check_attractor_options(args)
    c.check_memory(basin.memory(params, args.n, len(values), 64) * (1 + len(values) / 50),
                   "--n, --step")

    from roll.mapping.attractor_basins import default_window  # noqa: PLC0415
    from roll.mapping.profiles import integrity_sweep  # noqa: PLC0415
    from roll.mapping.sampling import basin_grid  # noqa: PLC0415

    total = int(basin_grid(params, args.n)[2].sum()) * len(values)
    ui.compiling(basin.KERNELS)
    with ui.bar(total, "traj", "integrity") as bar:
        ds = integrity_sweep(params, args.over, values, args.n, args.periods, args.settle,
                             args.radii, numerics, threads,
                             window=default_window(args.periods, args.settle),
                             check_doubling=not args.no_doubling,
                             progress=bar.update)
    g = ds.gim.values
    return ds, (f"{len(values)} values of {args.over}: GIM from {g[0]:.3f} to {g[-1]:.3f}, "
                f"{ds.sizes['attractor_id']} attractors along the continuation, Dover cliff of IIM "
                f"(r = {ds.radius.values[0]:g}) at {args.over} = {float(ds.dover_cliff.values[0]):.4g}")
