"""Numba cache location keyed by the library source.

numba's cache index only checks the timestamp of the file that holds the decorated
function, not the files of the jitted functions it calls.  The kernels here call
across modules (``integrate`` -> ``models.*``), so an edit of a model file would
otherwise leave a stale compiled integrator in the cache.  We therefore place the
cache in ``<base>/<source hash>``, hashing every module that compiled code can
depend on: each file that imports numba, plus the numba-free files whose index
constants are frozen into the kernels (:data:`FROZEN_CONSTANTS`).  Editing a plot or workflow-logic module keeps the
compiled kernels.  ``<base>`` is ``$ROLL_NUMBA_CACHE_BASE`` or ``$NUMBA_CACHE_DIR`` if
set, else ``~/.cache/roll-numba``.

The process environment is left alone: :func:`configure_numba_cache` sets numba's
own setting ``numba.core.config.CACHE_DIR``, which numba reads when a ``cache=True``
function is decorated, i.e. when a roll kernel module is imported.  If numba is
not imported yet, a one-shot import hook sets it right after numba loads its
config (so the figure and table jobs, which never compile, do not pay for
importing numba).  Child processes see the caller's ``NUMBA_CACHE_DIR``
unchanged and derive the same ``<base>/<source hash>`` when they import roll.
"""
from __future__ import annotations

import hashlib
import importlib.abc
import importlib.machinery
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


def cache_dir() -> str:
    """``<base>/<source hash>`` (see the module docstring), from the environment as it is."""
    base = os.environ.get("ROLL_NUMBA_CACHE_BASE") or os.environ.get("NUMBA_CACHE_DIR")
    if not base:
        base = str(Path.home() / ".cache" / "roll-numba")
    return str(Path(base) / source_hash())


class _SetCacheDirOnImport(importlib.abc.MetaPathFinder):
    """Sets ``numba.core.config.CACHE_DIR`` as soon as numba has loaded its config."""

    def __init__(self, directory: str):
        self.directory = directory

    def find_spec(self, name, path, target=None):
        if name != "numba.core.config":
            return None
        sys.meta_path.remove(self)
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is None or spec.loader is None:
            return spec
        loader, directory = spec.loader, self.directory

        class Loader(importlib.abc.Loader):
            def create_module(self, spec):
                return loader.create_module(spec)

            def exec_module(self, module):
                loader.exec_module(module)
                module.CACHE_DIR = directory

        spec.loader = Loader()
        return spec


def configure_numba_cache() -> str:
    """Point numba's cache at :func:`cache_dir` without touching ``os.environ``
    (see the module docstring); returns the directory.  Idempotent."""
    directory = cache_dir()
    ncfg = sys.modules.get("numba.core.config")
    if ncfg is not None:
        ncfg.CACHE_DIR = directory
    else:
        for finder in [f for f in sys.meta_path if isinstance(f, _SetCacheDirOnImport)]:
            sys.meta_path.remove(finder)
        sys.meta_path.insert(0, _SetCacheDirOnImport(directory))
    return directory
