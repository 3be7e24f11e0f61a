"""The roll command: explore one case without the workflow.

    roll simulate     one trajectory -> NetCDF time series
    roll basin        safe basin of one case and its S_f
    roll sf           S_f against the amplitude a
    roll chart        integrity chart S_f(nu, a)
    roll integrity    attractors continued over a or nu, integrity measures (GIM, IIM, LIM)
    roll bifurcation  regimes along a sweep of a or nu
    roll classify     the regime of one initial condition, in words
    roll capsize      Monte Carlo capsize probability in a random sea / under ice impulses
    roll plot FILE    the standard figure of a dataset roll wrote
    roll check-config workflow config files, with the line of a YAML error

``roll <command> --help`` lists every option with its range and default.  Every
value is checked before any work; a bad one exits with status 2 and one line
``roll <command>: error: --option: ...`` naming the option and what is allowed,
and no file is written.  Outputs are written atomically.  Long runs show a
progress bar on stderr and say when numba compiles the kernels; ``--quiet``
silences both.  One module per subcommand (``roll.cli.<command>``), shared
options and checks in :mod:`roll.cli.common`.
"""
from __future__ import annotations

import argparse
import os
import re
import sys
import time

from roll.cli import (basin, bifurcation, capsize, chart, check_config, classify, common,
                      integrity, plot, sf, simulate)

#: subcommand -> its module (each has ``add_parser(sub)`` and ``run(args, ui)``)
COMMANDS = {"simulate": simulate, "basin": basin, "sf": sf, "chart": chart,
            "bifurcation": bifurcation, "classify": classify, "integrity": integrity,
            "capsize": capsize, "plot": plot,
            "check-config": check_config}


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line: ``<prog>: error: --option: ...``."""

    def error(self, message):
        """Print ``message`` as one line naming the option, exit with status 2."""
        message = re.sub(r"^argument ([^:]+): ", lambda m: m.group(1).split("/")[0] + ": ",
                         message)
        message = re.sub(r"^the following arguments are required: ([^,\s]+).*",
                         r"\1: is required", message)
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """The ``roll`` argument parser with every subcommand."""
    from roll import __version__  # noqa: PLC0415

    parser = Parser(prog="roll", description=__doc__.split("\n\n")[0],
                    epilog="roll <command> --help shows the options of a command.")
    parser.add_argument("--version", action="version", version=f"roll {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                parser_class=Parser)
    for name, module in COMMANDS.items():
        module.add_parser(sub)
        sub.choices[name].set_defaults(func=module)
    parser.set_defaults(subparsers=sub.choices)
    return parser


def _fail(command: str, code: int, text: str) -> None:
    print(f"roll {command}: {text}", file=sys.stderr, flush=True)
    raise SystemExit(code)


def main(argv=None) -> int:
    """Run the ``roll`` command line on ``argv``; returns 0, or exits with status 2
    (a bad value, naming the option), 1 (a failure in the run) or 130 (interrupted)."""
    from roll.params import ParameterError  # noqa: PLC0415

    args, extra = build_parser().parse_known_args(argv)
    cmd = args.command
    if extra:
        args.subparsers[cmd].error(f"{extra[0]}: unrecognized option (roll {cmd} --help lists them)")
    ui = common.Reporter(args.quiet)
    t0 = time.perf_counter()
    try:
        ds, summary = args.func.run(args, ui)
        if ds is not None:
            from roll.io import write_netcdf  # noqa: PLC0415

            write_netcdf(ds, args.out, inputs=common.inputs_of(args))
            summary += f"; wrote {args.out}"
    except common.CliError as exc:
        _fail(cmd, 2, f"error: {exc.option}: {exc}")
    except ParameterError as exc:
        _fail(cmd, 2, f"error: {common.option_of(exc.key)}: {exc}")
    except KeyboardInterrupt:
        _fail(cmd, 130, "interrupted (no output written)")
    except MemoryError:
        _fail(cmd, 1, "error: out of memory: make the run smaller (--n, --periods, sweep steps)")
    except Exception as exc:  # noqa: BLE001 - one line, never a traceback
        if os.environ.get("ROLL_DEBUG"):
            raise
        first = str(exc).splitlines()[0] if str(exc) else ""
        _fail(cmd, 1, f"error: {type(exc).__name__}: {first} (ROLL_DEBUG=1 shows the traceback)")
    print(f"roll {cmd}: {summary} in {time.perf_counter() - t0:.2f} s")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
