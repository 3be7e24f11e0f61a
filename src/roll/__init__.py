"""roll: event-exact simulation of ship roll against a one-sided barrier.

A replication library for I. M. F. Grace (2012), *Analytical and experimental
investigations of ships impact interaction with one-sided barrier* (PhD thesis,
Wayne State University).  The package knows nothing of Snakemake.

Importing :mod:`roll` points numba's on-disk cache (numba's own setting, not the
environment: ``os.environ`` is left as it is) at a directory keyed by a hash of the
package source (see :mod:`roll.numba_cache`), so that editing any module - not only
the one holding a jitted function - can never reuse stale machine code.

The top-level API (loaded on first use, so ``import roll`` stays light):

=====================  =====================================================
``RollParams``         the parameters of eq. 3.3 (model, nu, a, e, qi, ...)
``Numerics``           steps per forcing period, events per step
``simulate``           one trajectory (:func:`roll.integrate.trajectory.simulate`)
``trajectory_dataset`` a trajectory as a CF NetCDF-ready dataset
``compute_basin``      the safe basin of one case and its S_f
``basin_sweep``        basins and the S_f(a) curve over amplitudes
``stability_map``      the integrity chart S_f(nu, a)
``bifurcation_sweep``  regimes of sampled trajectories against a or nu
``classify``           the regime of one initial condition
``plot_dataset``       the standard figure of any dataset above (PNG)
``read_netcdf``,       read / write a dataset (atomic, with provenance)
``write_netcdf``
=====================  =====================================================
"""
from roll.numba_cache import configure_numba_cache as _configure_numba_cache

__version__ = "0.1.0"

NUMBA_CACHE_DIR = _configure_numba_cache()

#: public name -> module that defines it (imported on first attribute access)
_API = {
    "RollParams": "roll.params",
    "Numerics": "roll.params",
    "ParameterError": "roll.params",
    "simulate": "roll.integrate.trajectory",
    "trajectory_dataset": "roll.integrate.trajectory",
    "compute_basin": "roll.mapping.basins",
    "basin_sweep": "roll.mapping.basins",
    "stability_map": "roll.mapping.charts",
    "bifurcation_sweep": "roll.mapping.bifurcation",
    "classify": "roll.analysis.classify",
    "plot_dataset": "roll.plots.dataset",
    "read_netcdf": "roll.io",
    "write_netcdf": "roll.io",
}
__all__ = sorted(_API) + ["__version__"]


def __getattr__(name: str):
    """Load a name of the top-level API from its module on first use (PEP 562)."""
    module = _API.get(name)
    if module is None:
        raise AttributeError(f"module 'roll' has no attribute {name!r}")
    import importlib  # noqa: PLC0415

    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    """The module's names and the lazily loaded API."""
    return sorted(set(globals()) | set(_API))
