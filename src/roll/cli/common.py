"""What every ``roll`` subcommand shares: the physics and numerics options, the
checks made before any work (output path, threads, memory), the compile notice
and the progress bar on stderr.

Every check raises :class:`CliError` (or the library's
:class:`roll.params.ParameterError`); :func:`roll.cli.main` turns either into one
line ``roll <cmd>: error: --option: ...`` and exit status 2.
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys
from pathlib import Path

from roll.params import MODEL1_JUMPS, MODELS, EQDAMP_READINGS, Numerics, RollParams, check_range

#: parameter key (as the library names it in a ParameterError) -> command-line option
OPTION = {
    "model": "--model", "nu": "--nu", "a": "--a", "e": "--e", "qi": "--qi",
    "zeta": "--zeta", "gamma": "--gamma", "c3": "--c3", "c5": "--c5",
    "q_capsize": "--q-capsize", "eqdamp_reading": "--eqdamp-reading",
    "model1_jump": "--model1-jump", "v_stick": "--v-stick", "q0": "--q0", "dq0": "--dq0",
    "periods": "--periods", "transient": "--transient", "n": "--n", "threads": "--threads",
    "steps_per_period": "--steps-per-period", "max_events_per_step": "--max-events-per-step",
    "out": "--out", "n_ic": "--n-ic", "seed": "--seed", "n_samples": "--n-samples",
    "parameter": "--over",
}
#: largest grid per axis of a basin (as roll.mapping.basins.convergence_study allows)
N_MAX = 4001
#: Peak bytes of a tiny run, before its arrays: Python with numpy, numba, xarray and
#: netCDF4 loaded.  Measured 217-220 MiB (``roll basin --n 21``, ``roll simulate
#: --periods 2``); tests/test_memory_estimates.py checks every estimate against the
#: measured peak of runs of a few hundred MiB.
PROCESS_BYTES = 256 << 20
#: most points of one sweep axis
SWEEP_MAX = 100001


class CliError(Exception):
    """A bad command-line value: ``option`` is the option to name, the message
    says what is wrong and what is allowed."""

    def __init__(self, option: str, message: str):
        super().__init__(message)
        self.option = option


def option_of(key: str | None) -> str:
    """The command-line option of a library parameter key (the key itself if unknown)."""
    if key is None:
        return "input"
    if key in OPTION:
        return OPTION[key]
    if key.startswith("classifier."):
        return "--classifier"
    return "--" + key.replace("_", "-")


# --------------------------------------------------------------------------- options
def add_physics(p: argparse.ArgumentParser, a_required: bool = True, nu: bool = True) -> None:
    """The model, forcing and ship options (defaults: :class:`roll.params.RollParams`)."""
    d = RollParams()
    p.add_argument("--model", default=d.model, choices=MODELS,
                   help=f"model to integrate (default {d.model})")
    if nu:
        p.add_argument("--nu", type=float, default=d.nu,
                       help=f"excitation frequency ratio nu, (0, 10] (default {d.nu})")
    if a_required:
        p.add_argument("--a", type=float, required=True, help="excitation amplitude a, [0, 10]")
    p.add_argument("--e", type=float, default=d.e, help="coefficient of restitution e, (0, 1] (default 1)")
    p.add_argument("--qi", type=float, default=d.qi, help="barrier angle q_i, (-1, 0) (default -0.4)")
    p.add_argument("--zeta", type=float, default=d.zeta, help="linear damping zeta-bar, [0, 10] (default 0.01)")
    p.add_argument("--gamma", type=float, default=d.gamma, help="quadratic damping, [0, 10] (default 0.005)")
    p.add_argument("--c3", type=float, default=d.c3, help="cubic restoring coefficient, [-100, 100] (default -1.1)")
    p.add_argument("--c5", type=float, default=d.c5, help="quintic restoring coefficient, [-100, 100] (default 0.1)")
    p.add_argument("--q-capsize", type=float, default=d.q_capsize, help="capsize angle, (0, 10] (default 1)")
    p.add_argument("--eqdamp-reading", default=d.eqdamp_reading, choices=EQDAMP_READINGS,
                   help="equivalent damping (1-e^2) nu / pi (default) or eq. 4.31's / (2 pi)")
    p.add_argument("--model1-jump", default=d.model1_jump, choices=MODEL1_JUMPS,
                   help="model1 velocity jump exp(-(1-e)) (default) or e")
    p.add_argument("--v-stick", type=float, default=d.v_stick, help="sticking speed, [0, 1e-2] (default 1e-7)")


def add_numerics(p: argparse.ArgumentParser, periods: int) -> None:
    """Run length and step options."""
    p.add_argument("--periods", type=int, default=periods,
                   help=f"forcing periods to integrate, [1, 1000000] (default {periods})")
    p.add_argument("--steps-per-period", type=int, default=Numerics().steps_per_period,
                   help="RK4 steps per forcing period, [8, 65536] (default 128)")
    p.add_argument("--max-events-per-step", type=int, default=Numerics().max_events_per_step,
                   help="cap on events in one step, [4, 100000] (default 256)")


def add_run(p: argparse.ArgumentParser, out_default: str | None, threads: bool = True) -> None:
    """--out, --threads and --quiet."""
    if out_default is not None:
        p.add_argument("--out", default=out_default,
                       help=f"output file (default {out_default}); its folder must exist")
    if threads:
        p.add_argument("--threads", type=int, default=None,
                       help=f"numba threads, [1, {max_threads()}] (default: all {max_threads()} cores)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no compile notice")


def params_of(args, **override) -> RollParams:
    """The :class:`RollParams` of the parsed options (validated)."""
    a = getattr(args, "a", None)
    kw = dict(model=args.model, nu=getattr(args, "nu", RollParams().nu),
              a=0.0 if a is None else a, e=args.e,
              qi=args.qi, zeta=args.zeta, gamma=args.gamma, c3=args.c3, c5=args.c5,
              q_capsize=args.q_capsize, eqdamp_reading=args.eqdamp_reading,
              model1_jump=args.model1_jump, v_stick=args.v_stick)
    kw.update(override)
    return RollParams(**kw)


def numerics_of(args) -> Numerics:
    """The :class:`Numerics` of the parsed options (validated), after --periods."""
    check_range("periods", args.periods, 1, 1_000_000, integer=True)
    return Numerics(args.steps_per_period, args.max_events_per_step)


def count(option: str, value, lo: int, hi: int) -> int:
    """An integer option in [lo, hi]."""
    if not lo <= value <= hi:
        raise CliError(option, f"{value} is out of range: allowed [{lo}, {hi}]")
    return int(value)


def sweep(prefix: str, lo: float, hi: float, step: float, vmin: float, vmax: float,
          lo_open: bool = False):
    """lo, lo + step, ... <= hi of ``--<prefix>-min/-max/-step`` (``--min`` ... if
    ``prefix`` is empty), inside [vmin, vmax]."""
    def opt(s):
        return f"--{prefix}-{s}" if prefix else f"--{s}"

    for name, v in (("min", lo), ("max", hi)):
        if v != v or (v <= vmin if lo_open else v < vmin) or v > vmax:
            lb = "(" if lo_open else "["
            raise CliError(opt(name), f"{v} is out of range: allowed {lb}{vmin}, {vmax}]")
    if hi < lo:
        raise CliError(opt("max"), f"{hi} is below {opt('min')} = {lo}")
    if not 0 < step <= vmax - vmin:
        raise CliError(opt("step"), f"{step} is out of range: allowed (0, {vmax - vmin}]")
    m = int((hi - lo) / step + 1e-3) + 1
    if m > SWEEP_MAX:
        raise CliError(opt("step"), f"{step} gives {m} values: allowed at most {SWEEP_MAX}")
    from roll.pipeline.basins import grid  # noqa: PLC0415 - same rounding as the workflow

    return grid(lo, hi, step)


# --------------------------------------------------------------------------- checks
def check_out(path: str, suffix: str) -> Path:
    """Refuse an output path that cannot take a file: empty, a folder, a missing or
    unwritable folder, a read-only or immutable file, a wrong suffix."""
    if not path or not path.strip():
        raise CliError("--out", f"empty path: give a file name ending in {suffix}")
    if path.endswith(("/", os.sep)) or os.path.isdir(path):
        raise CliError("--out", f"{path} is a folder: give a file name ending in {suffix}")
    p = Path(path)
    if p.suffix.lower() != suffix:
        raise CliError("--out", f"{path} does not end in {suffix}")
    d = p.absolute().parent
    if not d.is_dir():
        raise CliError("--out", f"folder {d} does not exist (create it first)")
    if not os.access(d, os.W_OK | os.X_OK):
        raise CliError("--out", f"folder {d} is not writable")
    if p.exists() or p.is_symlink():
        if not p.is_file():
            raise CliError("--out", f"{path} exists and is not a regular file")
        if not p.stat().st_mode & 0o222 or not os.access(p, os.W_OK) or _immutable(p):
            raise CliError("--out", f"{path} exists and is read-only or immutable: choose another name")
    return p


def _immutable(p: Path) -> bool:
    """Whether the file carries the immutable or append-only attribute (Linux)."""
    flags = getattr(os.stat(p), "st_flags", 0)  # BSD / macOS
    if flags & 0x2 or flags & 0x4 or flags & 0x20000:
        return True
    try:
        import fcntl  # noqa: PLC0415
        import struct  # noqa: PLC0415

        with open(p, "rb") as f:
            buf = fcntl.ioctl(f.fileno(), 0x80086601, struct.pack("l", 0))  # FS_IOC_GETFLAGS
        return bool(struct.unpack("l", buf)[0] & (0x10 | 0x20))  # IMMUTABLE, APPEND
    except (OSError, ImportError, ValueError):
        return False


def cores() -> int:
    """CPU cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def max_threads() -> int:
    """Most threads a run may use: the cores available (and numba's thread pool)."""
    n = cores()
    limit = os.environ.get("NUMBA_NUM_THREADS")
    if limit and limit.isdigit() and int(limit) > 0:
        n = min(n, int(limit))
    return n


def check_threads(threads) -> int:
    """--threads in [1, cores available]; None means all of them."""
    hi = max_threads()
    if threads is None:
        return hi
    if not 1 <= threads <= hi:
        raise CliError("--threads", f"{threads} is out of range: allowed [1, {hi}] "
                       f"(the cores available to this process)")
    return int(threads)


def available_memory() -> int:
    """Bytes of memory available now (MemAvailable of /proc/meminfo, else physical)."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_AVPHYS_PAGES")
    except (ValueError, OSError, AttributeError):  # pragma: no cover
        return 1 << 62


def gib(nbytes: float) -> str:
    """Bytes as text in GiB or TiB."""
    g = nbytes / 2**30
    return f"{g / 1024:.2f} TiB" if g >= 1024 else f"{g:.3g} GiB"


def check_memory(nbytes: float, options: str) -> None:
    """Refuse a run whose estimated memory exceeds what the machine has free."""
    free = available_memory()
    if nbytes > free:
        raise CliError(options, f"the run needs about {gib(nbytes)} of memory but "
                       f"{gib(free)} is available: make them smaller")


# --------------------------------------------------------------------------- progress
class Reporter:
    """Messages and progress bars on stderr, silenced by --quiet."""

    def __init__(self, quiet: bool):
        self.quiet = quiet

    def note(self, message: str) -> None:
        """One line on stderr (unless quiet)."""
        if not self.quiet:
            print(message, file=sys.stderr, flush=True)

    def compiling(self, kernels) -> None:
        """Say so when numba's cache holds no entry for one of ``kernels``
        (names of jitted functions) and the first call will compile them."""
        if self.quiet:
            return
        cache = Path(importlib.import_module("numba").config.CACHE_DIR)
        missing = [k for k in kernels if not cache.is_dir() or not any(cache.rglob(f"*.{k}-*.nbi"))]
        if missing:
            self.note("compiling kernels (first run, ~40 s)...")

    def bar(self, total: int, unit: str, desc: str):
        """A tqdm progress bar of ``total`` ``unit`` on stderr (disabled if quiet)."""
        from tqdm import tqdm  # noqa: PLC0415 - keeps --help fast

        return tqdm(total=total, unit=unit, desc=desc, file=sys.stderr, disable=self.quiet,
                    mininterval=0.5, dynamic_ncols=True, leave=True)


def inputs_of(args) -> dict:
    """The options as the provenance record of the written dataset."""
    return {k: v for k, v in vars(args).items() if k not in ("out", "quiet", "func", "subparsers")}
