"""``roll classify``: the regime of one initial condition, in words."""
from __future__ import annotations

from dataclasses import fields

from roll.cli import common as c

HELP = "name the response regime of one initial condition"
KERNELS = ("lanes_kernel", "_final_batch", "_zero_one")
#: stroboscopic samples roll.analysis.classify.classify keeps (its final run must be longer)
N_SAMPLES = 64


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("classify", help=HELP, description=HELP + " (roll.analysis.classify).")
    c.add_physics(p)
    p.add_argument("--q0", type=float, default=0.0, help="initial roll angle q0, [qi, q_capsize) (default 0)")
    p.add_argument("--dq0", type=float, default=0.0, help="initial roll rate q0', [-10, 10] (default 0)")
    p.add_argument("--steps-per-period", type=int, default=128,
                   help="RK4 steps per forcing period, [8, 65536] (default 128)")
    p.add_argument("--max-events-per-step", type=int, default=256,
                   help="cap on events in one step, [4, 100000] (default 256)")
    add_classifier(p)
    c.add_run(p, None, threads=False)


def add_classifier(p) -> None:
    """The repeatable --classifier KEY=VALUE option."""
    p.add_argument("--classifier", action="append", default=[], metavar="KEY=VALUE",
                   help="a classifier setting of roll.analysis.classify.ClassifySettings, e.g. "
                        "lyap_periods=400 (repeatable; defaults: the library's)")


def settings_of(pairs):
    """:class:`ClassifySettings` from ``KEY=VALUE`` strings (checked)."""
    from roll.analysis.classify import ClassifySettings  # noqa: PLC0415
    from roll.params import ParameterError  # noqa: PLC0415

    kinds = {f.name: type(f.default) for f in fields(ClassifySettings)}
    kw = {}
    for pair in pairs:
        key, sep, text = pair.partition("=")
        key = key.strip()
        if not sep or key not in kinds:
            raise c.CliError("--classifier", f"{pair!r} is not KEY=VALUE with KEY one of "
                             f"{', '.join(kinds)}")
        try:
            kw[key] = kinds[key](text)
        except ValueError:
            raise c.CliError("--classifier", f"{key} = {text!r} is not "
                             f"{'an integer' if kinds[key] is int else 'a number'}") from None
    try:
        return ClassifySettings(**kw)
    except ParameterError as exc:
        raise c.CliError("--classifier", str(exc)) from None


def run(args, ui: c.Reporter):
    """Check, classify, return (None, the regime in words)."""
    from roll.integrate.trajectory import check_initial_condition  # noqa: PLC0415
    from roll.params import Numerics  # noqa: PLC0415

    params = c.params_of(args)
    numerics = Numerics(args.steps_per_period, args.max_events_per_step)
    settings = settings_of(args.classifier)
    if settings.lyap_periods < N_SAMPLES - 1:
        raise c.CliError("--classifier", f"lyap_periods = {settings.lyap_periods} is out of "
                         f"range: allowed [{N_SAMPLES - 1}, ...) for classify")
    check_initial_condition(params, args.q0, args.dq0)

    from roll.analysis.classify import classify  # noqa: PLC0415
    from roll.analysis.regimes import describe_regime  # noqa: PLC0415

    ui.compiling(KERNELS)
    r = classify(params, args.q0, args.dq0, numerics, settings)
    words = describe_regime(r["regime"], r["period"], r["impacts_per_cycle"])
    extra = (f"capsized at tau = {r['capsize_time']:.6g}" if r["regime_name"] == "rollover" else
             f"Lyapunov exponent {r['lyapunov']:.4g} per T, 0-1 test K = {r['zero_one']:.3f}")
    return None, f"{words} ({extra}; after {r['periods_total']} periods)"
