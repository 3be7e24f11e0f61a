"""Integrity charts: the stability fraction S_f over a (nu, a) grid, and the
erosion thresholds read off it (thesis section 3.4.1.4, Fig. 3.23; the erosion of safe
basins and integrity curves of Thompson, Rainey & Soliman, Phil. Trans. R. Soc.
A 332 (1990) 149).

For every (nu, a) the basin grid (:func:`roll.mapping.sampling.basin_grid`) is
integrated (:func:`roll.integrate.batch.run_batch`) and S_f = safe / inside
(:func:`roll.mapping.basins.stability_fraction`); no attractors are labelled.
Per nu, the *onset* of erosion is the smallest a with S_f < 1, *full erosion* the
smallest a with S_f = 0, and *recovery* the smallest a above full erosion with
S_f > 0 again.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from roll.integrate.batch import run_batch
from roll.io import var_attrs
from roll.mapping.basins import stability_fraction
from roll.mapping.sampling import basin_grid
from roll.params import Numerics, ParameterError, RollParams, check_periods

__all__ = ["erosion_thresholds", "erosion_recovery", "stability_map"]


def erosion_thresholds(a, sf) -> tuple[float, float]:
    """(onset, full) on the a-grid: the smallest a with S_f < 1 (erosion starts)
    and the smallest a with S_f = 0 (fully eroded); NaN where the grid does not
    reach it.  ``a`` must be increasing.  S_f need not stay 0 above ``full``
    (see :func:`erosion_recovery`)."""
    a = np.asarray(a, dtype=float)
    sf = np.asarray(sf, dtype=float)
    if a.ndim != 1 or a.shape != sf.shape or np.any(np.diff(a) <= 0):
        raise ParameterError("a must be a strictly increasing 1-D grid matching S_f", "a")
    below = np.flatnonzero(sf < 1.0)
    onset = float(a[below[0]]) if below.size else float("nan")
    zero = np.flatnonzero(sf == 0.0)
    full = float(a[zero[0]]) if zero.size else float("nan")
    return onset, full


def erosion_recovery(a, sf) -> float:
    """The smallest a above the first full erosion where S_f > 0 again (NaN if S_f
    stays 0 to the end of the grid, or never reaches 0)."""
    a = np.asarray(a, dtype=float)
    sf = np.asarray(sf, dtype=float)
    zero = np.flatnonzero(sf == 0.0)
    if not zero.size:
        return float("nan")
    back = np.flatnonzero((sf > 0.0) & (np.arange(sf.size) > zero[0]))
    return float(a[back[0]]) if back.size else float("nan")


def stability_map(params: RollParams, nu_values, a_values, n: int, periods: int,
                  numerics: Numerics = Numerics(), threads: int = 1, progress=None) -> xr.Dataset:
    """S_f over a (nu, a) grid (the integrity chart), with erosion thresholds per nu.
    ``progress``, if given, is called with the number of trajectories finished (of
    ``len(nu_values) * len(a_values)`` x the points inside the grazing orbit)."""
    periods = check_periods("periods", periods, 1)
    nu_values = np.asarray(nu_values, dtype=float).ravel()
    a_values = np.asarray(a_values, dtype=float).ravel()
    if nu_values.size == 0 or a_values.size == 0:
        raise ParameterError("nu and a grids must not be empty", "nu")
    z0, dz0, inside = basin_grid(params, n)
    iz, iv = np.nonzero(inside)
    q0, dq0 = z0[iz] + params.qi, dz0[iv]
    n_inside = int(inside.sum())
    sf = np.zeros((nu_values.size, a_values.size))
    se = np.zeros_like(sf)
    for i, nu in enumerate(nu_values):
        for j, a in enumerate(a_values):
            res = run_batch(params.replace(nu=float(nu), a=float(a)), q0, dq0, periods,
                            numerics, threads, progress=progress)
            sf[i, j], se[i, j] = stability_fraction(int(np.sum(res.status == 0)), n_inside)
    onset = np.array([erosion_thresholds(a_values, row)[0] for row in sf])
    full = np.array([erosion_thresholds(a_values, row)[1] for row in sf])
    return xr.Dataset(
        {
            "stability_fraction": (("nu", "a"), sf, var_attrs("1", "stability fraction S_f")),
            "stability_fraction_stderr": (("nu", "a"), se, var_attrs("1", "sampling standard error of S_f")),
            "erosion_onset": ("nu", onset, var_attrs("1", "smallest a of the grid with S_f < 1")),
            "full_erosion": ("nu", full, var_attrs("1", "smallest a of the grid with S_f = 0")),
            "erosion_recovery": ("nu", np.array([erosion_recovery(a_values, row) for row in sf]),
                                 var_attrs("1", "smallest a above full erosion where S_f > 0 again")),
        },
        coords={"nu": ("nu", nu_values, var_attrs("1", "excitation frequency ratio nu")),
                "a": ("a", a_values, var_attrs("1", "excitation amplitude a"))},
        attrs={**{k: v for k, v in params.as_dict().items() if k not in ("a", "nu")},
               "periods": periods, "steps_per_period": numerics.steps_per_period,
               "max_events_per_step": numerics.max_events_per_step, "grid_n": int(n),
               "n_inside": n_inside, "a_step": round(float(np.min(np.diff(a_values))), 12) if a_values.size > 1 else 0.0,
               "title": f"integrity chart S_f(nu, a), model {params.model}"},
    )
