"""``roll bifurcation``: regimes and stroboscopic samples along a sweep of a or nu."""
from __future__ import annotations

from roll.cli import classify, common as c

HELP = "bifurcation sweep of a or nu: regime and q(kT) of grazing-orbit initial conditions"
KERNELS = classify.KERNELS
#: default sweep ranges (the thesis's Figs. 3.10 and 3.25)
RANGES = {"a": (0.0, 0.14, 0.005), "nu": (0.6, 1.4, 0.025)}


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("bifurcation", help=HELP, description=HELP + ".")
    c.add_physics(p, a_required=False)
    p.set_defaults(nu=None)
    p.add_argument("--a", type=float, default=None,
                   help="excitation amplitude a, [0, 10] (required with --over nu)")
    p.add_argument("--over", choices=("a", "nu"), default="a",
                   help="the swept parameter (default a; --nu then defaults to 0.88)")
    p.add_argument("--min", type=float, default=None, help="first value (default 0 for a, 0.6 for nu)")
    p.add_argument("--max", type=float, default=None, help="last value (default 0.14 for a, 1.4 for nu)")
    p.add_argument("--step", type=float, default=None, help="step, > 0 (default 0.005 for a, 0.025 for nu)")
    p.add_argument("--n-ic", type=int, default=8, help="initial conditions per value, [1, 100000] (default 8)")
    p.add_argument("--seed", type=int, default=0, help="seed of the initial-condition sample, >= 0 (default 0)")
    p.add_argument("--n-samples", type=int, default=32,
                   help="stroboscopic samples kept per trajectory, [1, lyap_periods + 1] (default 32)")
    p.add_argument("--steps-per-period", type=int, default=128,
                   help="RK4 steps per forcing period, [8, 65536] (default 128)")
    p.add_argument("--max-events-per-step", type=int, default=256,
                   help="cap on events in one step, [4, 100000] (default 256)")
    classify.add_classifier(p)
    c.add_run(p, "bifurcation.nc")


def run(args, ui: c.Reporter):
    """Check, sweep, return (dataset, summary line)."""
    from roll.params import Numerics, RollParams  # noqa: PLC0415

    P = args.over
    fixed = "nu" if P == "a" else "a"
    if getattr(args, P) is not None:
        raise c.CliError(f"--{P}", f"is the swept parameter (--over {P}): set --min/--max/--step")
    if P == "nu" and args.a is None:
        raise c.CliError("--a", "is required with --over nu")
    lo, hi, step = (d if v is None else v for v, d in zip((args.min, args.max, args.step), RANGES[P]))
    values = c.sweep("", lo, hi, step, 0.0, 10.0, lo_open=P == "nu")
    kw = {fixed: getattr(args, fixed) if getattr(args, fixed) is not None else RollParams().nu}
    params = c.params_of(args, **kw, **{P: float(values[0])})
    numerics = Numerics(args.steps_per_period, args.max_events_per_step)
    settings = classify.settings_of(args.classifier)
    n_ic = c.count("--n-ic", args.n_ic, 1, 100000)
    c.count("--seed", args.seed, 0, 2**63 - 1)
    c.count("--n-samples", args.n_samples, 1, settings.lyap_periods + 1)
    threads = c.check_threads(args.threads)
    c.check_out(args.out, ".nc")
    c.check_memory(n_ic * (len(values) * args.n_samples * 48 + (settings.lyap_periods + 1) * 64
                           + 8192) + c.PROCESS_BYTES, "--n-ic, --step, --n-samples")

    from roll.mapping.bifurcation import bifurcation_sweep  # noqa: PLC0415

    ui.compiling(KERNELS)
    with ui.bar(len(values), "value", f"sweep of {P}") as bar:
        ds = bifurcation_sweep(params, P, values, n_ic, args.seed, numerics, settings, threads,
                               args.n_samples, progress=bar.update)
    frac = ds.rollover_fraction.values
    return ds, (f"{len(values)} values of {P} x {n_ic} initial conditions, "
                f"rollover fraction from {frac[0]:.3f} to {frac[-1]:.3f}")
