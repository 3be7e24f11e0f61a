"""Fill the numba cache with the batch kernels before a workflow fans out.

Every compiled function of ``roll`` is cached on disk (``cache=True``, located by
:mod:`roll._cache`), so a kernel is compiled once and then loaded by every later
process.  Two processes that start together with an empty cache, however, both
compile it: at ``snakemake -j2`` the first two basin or bifurcation jobs each
spent about 25 s compiling the same lane kernel and classifier.  The workflow
therefore runs :func:`compile_kernels` once, in its own job, before the jobs that
use these kernels (and meanwhile runs jobs that do not, such as single
simulations).  It integrates the smallest real problems through the public entry
points, so exactly the signatures those jobs use get compiled; nothing is
computed that a result depends on, and a cache that is cold anyway only makes the
later jobs slower, never different.
"""
from __future__ import annotations

import sys
import time

import numba

from roll.classify import ClassifySettings
from roll.params import Numerics, RollParams

#: The entry points :func:`compile_kernels` runs, in order.  The basin sweep
#: compiles the lane kernel (``roll.lanes``) and the attractor detection; the
#: classification compiles the scalar kernel (``roll.integrate``) and the
#: classifier (``roll.classify``).
ENTRY_POINTS = ("basin_sweep", "classify_batch")


def _tiny_problems():
    from roll.classify import classify_batch
    from roll.mappers.basins import basin_sweep

    p = RollParams(model="elastic", nu=0.88, a=0.1, e=0.9)
    num = Numerics(steps_per_period=16)
    settings = ClassifySettings(k_max=2, window=4, settle_min=6, chunk=6, settle_max=12,
                                max_rounds=1, lyap_periods=24, zero_one_c=2)
    return {
        "basin_sweep": lambda: basin_sweep(p, [p.a], 3, 2, num, 1, 2, 2),
        "classify_batch": lambda: classify_batch(p, [p.qi + 0.01], [0.0], num, settings, 1, 2),
    }


def roll_dispatchers() -> dict:
    """Every numba dispatcher defined in an imported ``roll`` module, by
    ``module.name``."""
    out = {}
    for name, mod in list(sys.modules.items()):
        if mod is None or not (name == "roll" or name.startswith("roll.")):
            continue
        for attr, obj in vars(mod).items():
            if isinstance(obj, numba.core.dispatcher.Dispatcher) and obj.__module__ == name:
                out[f"{name}.{attr}"] = obj
    return out


def cache_stats() -> dict:
    """Per dispatcher of :func:`roll_dispatchers`: how many signatures this process
    loaded from the cache (``hits``) and compiled itself (``misses``)."""
    out = {}
    for name, d in sorted(roll_dispatchers().items()):
        st = d.stats
        hits, misses = sum(st.cache_hits.values()), sum(st.cache_misses.values())
        if hits or misses:
            out[name] = {"hits": hits, "misses": misses}
    return out


def compile_kernels() -> dict:
    """Run the entry points of :data:`ENTRY_POINTS` on tiny problems, so that their
    kernels are compiled into (or found in) the numba cache.

    Returns a JSON-ready record: the cache directory, the seconds each entry point
    took, and per dispatcher the signatures loaded (hits) and compiled (misses).
    """
    problems = _tiny_problems()
    seconds = {}
    for name in ENTRY_POINTS:
        t0 = time.perf_counter()
        problems[name]()
        seconds[name] = round(time.perf_counter() - t0, 3)
    return {"cache_dir": numba.config.CACHE_DIR, "seconds": seconds, "dispatchers": cache_stats()}
