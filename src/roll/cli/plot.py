"""``roll plot FILE.nc``: the standard figure of any dataset ``roll`` writes.

The kind is read off the dataset: a trajectory (``q_strobe``) gets the time
history / spectrum / phase portrait / Poincare row, a bifurcation sweep
(``sweep_parameter``) its diagram, an integrity chart (S_f over ``nu`` and ``a``)
the boundaries and the map, a basin dataset (``basin``) one panel per amplitude
(at most :data:`roll.plots.dataset.MAX_PANELS`), an S_f sweep its curve
(drawn by :func:`roll.plots.dataset.plot_dataset`).
"""
from __future__ import annotations

from pathlib import Path

from roll.cli import common as c
from roll.plots.dataset import KINDS, dataset_kind, plot_dataset

HELP = "draw the standard figure of a dataset roll wrote (PNG)"


def add_parser(sub) -> None:
    """Register the subcommand."""
    p = sub.add_parser("plot", help=HELP, description=HELP + f"; kinds: {', '.join(KINDS)}.")
    p.add_argument("file", metavar="FILE.nc", help="a dataset written by roll or the workflow")
    p.add_argument("--out", default=None, help="output PNG (default FILE.png beside the input)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")


def run(args, ui: c.Reporter):
    """Check, read, draw; return (None, summary line)."""
    src = Path(args.file)
    if not src.is_file():
        raise c.CliError("FILE.nc", f"{args.file} does not exist or is not a file")
    out = c.check_out(args.out if args.out is not None else str(src.with_suffix(".png")), ".png")
    from roll.io import read_netcdf  # noqa: PLC0415

    try:
        ds = read_netcdf(src)
    except Exception as exc:  # noqa: BLE001 - any reader failure is a bad input file
        raise c.CliError("FILE.nc", f"{args.file} is not a readable NetCDF file "
                         f"({type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''})") from None
    kind = dataset_kind(ds)
    if kind is None:
        raise c.CliError("FILE.nc", f"{args.file} is none of the kinds roll plot draws "
                         f"({', '.join(KINDS)})")
    caption = f"{ds.attrs.get('title', kind)} ({src.name})"
    try:
        plot_dataset(ds, out, caption, kind)
    except (KeyError, AttributeError, ValueError, IndexError) as exc:
        raise c.CliError("FILE.nc", f"{args.file} looks like a {kind} dataset but lacks what "
                         f"its figure needs ({type(exc).__name__}: {exc})") from None
    return None, f"{kind} figure of {src.name} -> {out}"
