"""``roll basin``: the safe basin of one case and its stability fraction S_f."""
from __future__ import annotations

from roll.cli import common as c, integrity

HELP = "safe basin over the grazing orbit and its stability fraction"
KERNELS = ("lanes_kernel",)


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("basin", help=HELP, description=HELP + ".")
    c.add_physics(p)
    p.add_argument("--n", type=int, default=101, help=f"grid points per axis, [3, {c.N_MAX}] (default 101)")
    p.add_argument("--attractors", action="store_true",
                   help="label every grid point by the attractor it reaches (periodic, chaotic, "
                        "capsize) and add the integrity measures (roll integrity at one a)")
    integrity.add_attractor_options(p)
    c.add_numerics(p, periods=100)
    c.add_run(p, "basin.nc")


def inside_fraction(params, n: int) -> float:
    """Share of an n x n basin grid inside the grazing orbit (from a grid of at most 201)."""
    from roll.mapping.sampling import basin_grid  # noqa: PLC0415

    return float(basin_grid(params, min(n, 201))[2].mean())


def memory(params, n: int, n_a: int, keep: int) -> float:
    """Estimated peak bytes of a basin sweep of ``n_a`` amplitudes on an n x n grid
    keeping ``keep`` stroboscopic samples per trajectory."""
    inside = n * n * min(1.0, inside_fraction(params, n) + 0.02)
    return n * n * (34 * n_a + 48) + inside * (120 + 20 * keep) + c.PROCESS_BYTES


def checked(args):
    """(params, numerics, threads) of a basin-type command, every value checked."""
    params = c.params_of(args)
    numerics = c.numerics_of(args)
    c.count("--n", args.n, 3, c.N_MAX)
    threads = c.check_threads(args.threads)
    c.check_out(args.out, ".nc")
    return params, numerics, threads


def run(args, ui: c.Reporter):
    """Check, integrate, return (dataset, summary line)."""
    params, numerics, threads = checked(args)
    keep = min(64, args.periods + 1)
    c.check_memory(memory(params, args.n, 1, keep), "--n")
    if args.attractors:
        return attractor_basin(args, params, numerics, threads, ui)

    from roll.mapping.basins import compute_basin  # noqa: PLC0415
    from roll.mapping.sampling import basin_grid  # noqa: PLC0415

    total = int(basin_grid(params, args.n)[2].sum())
    ui.compiling(KERNELS)
    with ui.bar(total, "traj", "basin") as bar:
        ds = compute_basin(params, args.n, args.periods, numerics, threads, progress=bar.update)
    a = ds.attrs
    return ds, (f"S_f = {a['stability_fraction']:.6f} +- {a['stability_fraction_stderr']:.6f} "
                f"({a['n_safe']}/{a['n_inside']} safe)")


def attractor_basin(args, params, numerics, threads, ui: c.Reporter):
    """``--attractors``: the attractor-resolved basin at the one amplitude, as the
    integrity stage computes it; the summary names each attractor and its share."""
    integrity.check_attractor_options(args)
    if args.n < 5:
        raise c.CliError("--n", f"{args.n} is out of range: allowed [5, {c.N_MAX}] with --attractors")

    from roll.mapping.attractor_basins import default_window  # noqa: PLC0415
    from roll.mapping.profiles import integrity_sweep  # noqa: PLC0415
    from roll.mapping.sampling import basin_grid  # noqa: PLC0415

    total = int(basin_grid(params, args.n)[2].sum())
    ui.compiling(KERNELS)
    with ui.bar(total, "traj", "attractors") as bar:
        ds = integrity_sweep(params, "a", [params.a], args.n, args.periods, args.settle,
                             numerics=numerics, threads=threads,
                             window=default_window(args.periods, args.settle),
                             check_doubling=not args.no_doubling, progress=bar.update)
    kinds = ds.attractor_kind.attrs["flag_meanings"].split()
    parts = []
    for g in range(ds.sizes["attractor_id"]):
        f = float(ds.attractor_fraction.values[0, g])
        if f > 0:
            k = kinds[int(ds.attractor_kind.values[0, g]) + 1]
            if k == "periodic":
                k = (f"period-{int(ds.attractor_period.values[0, g])} "
                     f"({float(ds.attractor_impacts_per_period.values[0, g]):g} impacts/period)")
            parts.append(f"#{g + 1} {k} {f:.3f}")
    return ds, (f"S_f = {float(ds.sf_horizon.values[0]):.4f} at N = {args.periods}, GIM = "
                f"{float(ds.gim.values[0]):.4f} after {args.periods + args.settle}; attractors: "
                + ("; ".join(parts) or "none"))
