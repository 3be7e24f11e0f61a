"""``roll capsize``: Monte Carlo capsize probability of one model in a random beam sea
and/or under Poisson ice impulses (issue 20), with its Wilson interval, the survival
curve and the capsize rate."""
from __future__ import annotations

from roll.cli import common as c
from roll.params import ParameterError

HELP = "Monte Carlo capsize probability in a random sea and/or under ice impulses"
SEAS = ("jonswap", "pierson_moskowitz", "none")
#: keys of roll.excitation's range errors -> the options of this command
SEA_OPTIONS = {"nu_p": "--nu-p", "sigma_f": "--sigma", "gamma": "--peak-gamma",
               "rate": "--ice-rate", "mean": "--ice-mean", "nu": "--nu-p"}


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("capsize", help=HELP, description=HELP + " (roll.mapping.capsize_probability).")
    c.add_physics(p, a_required=False, nu=False)
    p.add_argument("--sea", choices=SEAS, default="jonswap",
                   help="spectrum of the roll moment F(tau) (default jonswap; none: ice only)")
    p.add_argument("--nu-p", type=float, default=0.9,
                   help="peak frequency ratio nu_p of the spectrum, [0.1, 5] (default 0.9)")
    p.add_argument("--sigma", type=float, default=0.05,
                   help="standard deviation sigma_F of F, [0, 10] (default 0.05)")
    p.add_argument("--peak-gamma", type=float, default=3.3,
                   help="JONSWAP peak enhancement, [1, 10] (default 3.3; 1 for pierson_moskowitz)")
    p.add_argument("--components", type=int, default=256,
                   help="random-phase components per realisation, [8, 65536] (default 256)")
    p.add_argument("--ice-rate", type=float, default=0.0,
                   help="ice impulses per peak period, [0, 1000] (default 0: none)")
    p.add_argument("--ice-mean", type=float, default=0.05,
                   help="mean |J| of an impulse (a jump of q'), (0, 10] (default 0.05)")
    p.add_argument("--ice-distribution", choices=("exponential", "lognormal", "constant"),
                   default="exponential", help="distribution of |J| (default exponential)")
    p.add_argument("--ice-sign", choices=("positive", "negative", "both"), default="both",
                   help="sign of J (default both)")
    p.add_argument("--start", choices=("rest", "basin"), default="rest",
                   help="initial states: upright at rest, or uniform in the calm-water safe basin "
                        "(default rest)")
    p.add_argument("--n", type=int, default=10000,
                   help="realisations (trajectories), [1, 10000000] (default 10000)")
    p.add_argument("--seed", type=int, default=0, help="seed of every realisation, [0, 2^63) (default 0)")
    p.add_argument("--chunk", type=int, default=1024,
                   help="trajectories per kernel call, [1, 1000000] (default 1024)")
    c.add_numerics(p, periods=200)
    c.add_run(p, "capsize.nc")


def run(args, ui: c.Reporter):
    """Check, integrate, return (dataset, summary line)."""
    from roll.excitation.ice import IceLoads  # noqa: PLC0415
    from roll.excitation.seeding import check_seed  # noqa: PLC0415
    from roll.excitation.spectrum import ForcingSpectrum  # noqa: PLC0415
    from roll.mapping.capsize_probability import capsize_probability  # noqa: PLC0415

    # the spectrum and the ice loads check their own ranges; their keys name options
    # of this command ("gamma" is the peak enhancement here, not --gamma's damping)
    try:
        check_seed(args.seed)
        sea = None
        if args.sea != "none":
            gamma = 1.0 if args.sea == "pierson_moskowitz" else args.peak_gamma
            sea = ForcingSpectrum(args.sea, nu_p=args.nu_p, sigma_f=args.sigma, gamma=gamma)
        ice = None
        if args.ice_rate != 0.0:  # a negative or NaN rate is refused by IceLoads
            ice = IceLoads(rate=args.ice_rate, mean=args.ice_mean,
                           distribution=args.ice_distribution, sign=args.ice_sign,
                           per="period", nu=args.nu_p)
    except ParameterError as err:
        raise c.CliError(SEA_OPTIONS.get(err.key, c.option_of(err.key)), str(err)) from None
    params = c.params_of(args, nu=args.nu_p)
    numerics = c.numerics_of(args)
    threads = c.check_threads(args.threads)
    c.check_out(args.out, ".nc")
    c.count("--n", args.n, 1, 10_000_000)
    c.count("--chunk", args.chunk, 1, 1_000_000)
    c.count("--components", args.components, 8, 65536)
    if sea is None and ice is None:
        raise c.CliError("--sea", "none needs --ice-rate > 0 (nothing would excite the ship)")
    ui.compiling(("lanes_kernel",))  # forced_batch runs the lane kernel
    with ui.bar(args.n, "traj", "capsize") as bar:
        ds = capsize_probability(params, sea, args.seed, args.n, args.periods, numerics, ice,
                                 args.start, args.components, min(args.chunk, args.n), threads,
                                 progress=bar.update)
    p, lo, hi = (float(ds[v]) for v in ("capsize_probability", "capsize_probability_lower",
                                        "capsize_probability_upper"))
    return ds, (f"P(capsize within {args.periods} T_p) = {p:.4g} (95 % Wilson [{lo:.4g}, {hi:.4g}]) "
                f"from {args.n} realisations; rate {float(ds.capsize_rate):.3g} per T_p; smallest "
                f"resolved probability {ds.attrs['smallest_resolved_probability']:.2g}")
