"""Numba cache location keyed by the library source.

numba's cache index only checks the timestamp of the file that holds the decorated
function, not the files of the jitted functions it calls.  The kernels here call
across modules (``integrate`` -> ``models.*``), so an edit of a model file would
otherwise leave a stale compiled integrator in the cache.  We therefore place the
cache in ``<base>/<source hash>``, hashing every module that compiled code can
depend on: each file that imports numba, plus the numba-free files whose index
constants are frozen into the kernels (:data:`FROZEN_CONSTANTS`).  Editing a plot or workflow-logic module keeps the
compiled kernels.  ``<base>`` is ``$NUMBA_CACHE_DIR`` if set, else
``~/.cache/roll-numba``.
"""
from __future__ import annotations

import hashlib
import os
import re
import sys
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
_IMPORTS_NUMBA = re.compile(rb"^\s*(from numba|import numba)", re.MULTILINE)
#: numba-free modules (paths relative to the package) whose constants - the layout of
#: the parameter vectors - are compiled into the kernels as literals
FROZEN_CONSTANTS = ("params.py", "experiment/model.py")


def kernel_sources() -> list[Path]:
    """The package files compiled code can depend on (sorted)."""
    out = []
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        rel = path.relative_to(PACKAGE_DIR).as_posix()
        if rel in FROZEN_CONSTANTS or _IMPORTS_NUMBA.search(path.read_bytes()):
            out.append(path)
    return out


def source_hash() -> str:
    """sha256 (first 16 hex digits) over the relative paths and bytes of
    :func:`kernel_sources`, in sorted order."""
    h = hashlib.sha256()
    for path in kernel_sources():
        h.update(str(path.relative_to(PACKAGE_DIR)).encode())
        h.update(b"\0")
        h.update(path.read_bytes())
        h.update(b"\0")
    return h.hexdigest()[:16]


def configure_numba_cache() -> str:
    """Point numba's cache at ``<base>/<source hash>`` (see the module docstring); returns the directory."""
    base = os.environ.get("ROLL_NUMBA_CACHE_BASE") or os.environ.get("NUMBA_CACHE_DIR")
    if not base:
        base = str(Path.home() / ".cache" / "roll-numba")
    os.environ["ROLL_NUMBA_CACHE_BASE"] = base
    cache_dir = str(Path(base) / source_hash())
    os.environ["NUMBA_CACHE_DIR"] = cache_dir
    # numba reads NUMBA_CACHE_DIR when it is first imported; if the caller imported it
    # already, update its live config too.  (Not importing numba here keeps it out of
    # the jobs that never compile - figures, tables - which saves ~0.3 s of start-up.)
    ncfg = sys.modules.get("numba.core.config")
    if ncfg is not None:
        ncfg.CACHE_DIR = cache_dir
    return cache_dir
