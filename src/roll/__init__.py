"""roll: event-exact simulation of ship roll against a one-sided barrier.

A replication library for I. M. F. Grace (2012), *Analytical and experimental
investigations of ships impact interaction with one-sided barrier* (PhD thesis,
Wayne State University).  The package knows nothing of Snakemake.

Importing :mod:`roll` points numba's on-disk cache (numba's own setting, not the
environment: ``os.environ`` is left as it is) at a directory keyed by a hash of the
package source (see :mod:`roll.numba_cache`), so that editing any module - not only
the one holding a jitted function - can never reuse stale machine code.
"""
from roll.numba_cache import configure_numba_cache as _configure_numba_cache

__version__ = "0.1.0"

NUMBA_CACHE_DIR = _configure_numba_cache()
