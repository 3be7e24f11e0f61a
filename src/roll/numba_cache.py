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

Inside that directory the kernels of a module ``roll/<dir>/<file>.py`` are cached
under ``roll/<dir>`` - relative to the package, not to where it lies on disk
(:class:`PackageCacheLocator`, put first in numba's ``CACHE_LOCATOR_CLASSES``; the
other packages keep numba's own locators).  numba's default locator keys by the
absolute path of the source directory, so a second checkout of the same source (a
clone, or the scratch copies of the workflow tests) compiled every kernel again.
The ``<source hash>`` already names the source, and numba still checks each file's
content hash (its source stamp), so the relative key cannot load code of another
source.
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
                _configure(module, directory)

        spec.loader = Loader()
        return spec


#: numba's default locators (``numba.core.caching``), tried after ours
_NUMBA_LOCATORS = ("UserProvidedCacheLocator", "InTreeCacheLocator", "UserWideCacheLocator",
                   "IPythonCacheLocator", "ZipCacheLocator")
LOCATOR = f"{__name__}.PackageCacheLocator"


def locator_classes(current: str = "") -> str:
    """numba's ``CACHE_LOCATOR_CLASSES`` with :class:`PackageCacheLocator` first:
    after it ``current`` (a user's own setting) or else numba's defaults."""
    rest = [c.strip() for c in current.split(",") if c.strip() and c.strip() != LOCATOR]
    return ",".join([LOCATOR] + (rest or list(_NUMBA_LOCATORS)))


def _package_locator():
    """The locator class (built on first use: it subclasses numba's, and this module
    must not import numba)."""
    from numba.core import config as numba_config
    from numba.core.caching import UserProvidedCacheLocator

    class PackageCacheLocator(UserProvidedCacheLocator):
        """numba's user-directory locator with the subdirectory taken relative to the
        roll package (``<CACHE_DIR>/roll/<dir>``) instead of a hash of the absolute
        source directory; files outside the package are left to the next locator."""

        def __init__(self, py_func, py_file):
            super().__init__(py_func, py_file)
            rel = Path(py_file).resolve().parent.relative_to(PACKAGE_DIR)
            self._cache_path = os.path.join(numba_config.CACHE_DIR, "roll", *rel.parts)

        @classmethod
        def from_function(cls, py_func, py_file):
            if not Path(py_file).resolve().is_relative_to(PACKAGE_DIR):
                return None
            return super().from_function(py_func, py_file)

    PackageCacheLocator.__module__ = __name__
    return PackageCacheLocator


def __getattr__(name):  # numba resolves LOCATOR by attribute lookup on this module
    if name == "PackageCacheLocator":
        cls = _package_locator()
        globals()[name] = cls
        return cls
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _configure(ncfg, directory: str) -> None:
    ncfg.CACHE_DIR = directory
    ncfg.CACHE_LOCATOR_CLASSES = locator_classes(ncfg.CACHE_LOCATOR_CLASSES)


def configure_numba_cache() -> str:
    """Point numba's cache at :func:`cache_dir` without touching ``os.environ``
    (see the module docstring); returns the directory.  Idempotent."""
    directory = cache_dir()
    ncfg = sys.modules.get("numba.core.config")
    if ncfg is not None:
        _configure(ncfg, directory)
    else:
        for finder in [f for f in sys.meta_path if isinstance(f, _SetCacheDirOnImport)]:
            sys.meta_path.remove(finder)
        sys.meta_path.insert(0, _SetCacheDirOnImport(directory))
    return directory
