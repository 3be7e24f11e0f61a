"""Integrity profiles: the attractors continued over a parameter, each value's
attractor-resolved basin, and the dynamical integrity measures of its safe set,
as one CF dataset (issue 18).

Per parameter value (``a`` or ``nu``) the dataset holds

* the basin labels by global attractor id (-1 capsized, -2 outside the grazing
  orbit) from :func:`roll.mapping.continuation.continue_attractors`;
* per global id: kind, period, impacts per period, Lyapunov exponent, basin
  share, LIM (:func:`attractor_lim`: the distance from its stroboscopic points to
  the nearest capsized cell, capped at and divided by the calm-water LIM) and its
  points;
* the Dover cliff of IIM per radius (:func:`roll.mapping.integrity.dover_cliff`);
* GIM (= S_f at the end of the run), S_f at the thesis horizon, IIM for each
  opening radius (the compact part of the safe set, seeded by the bounded
  attractors, :func:`roll.mapping.integrity.integral_integrity`), the integrity
  factor IF, the largest attractor's LIM, the uncertainty exponent of the
  safe/capsize boundary and the basin entropy over the attractor labels
  (:mod:`roll.mapping.fractal`), and the fraction of labels that changed when
  the run was doubled (if checked).

LIM is normalised by the calm-water value (the radius of the largest disk about
the unforced upright equilibrium inside the grazing orbit); GIM and IIM are
normalised by construction.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from roll.io import flag_attrs, var_attrs
from roll.mapping.attractor_basins import KIND_CHAOTIC, KIND_PERIODIC, KINDS, max_points
from roll.mapping.continuation import continue_attractors
from roll.mapping.fractal import basin_entropy, uncertainty_exponent
from roll.mapping.integrity import (dover_cliff, global_integrity, integral_integrity,
                                    integrity_factor, local_integrity, minimal_fatal_shock)
from roll.params import Numerics, ParameterError, RollParams, check_range
from roll.physics import grazing_energy

__all__ = ["integrity_sweep", "calm_lim", "attractor_lim", "attractor_measures"]

BOUNDED = (KIND_PERIODIC, KIND_CHAOTIC)


def attractor_lim(safe, inside, z0, dz0, points, lim0: float) -> float:
    """LIM of an attractor, normalised: the distance from its nearest stroboscopic
    point (z, z') to the nearest capsized cell (the minimal fatal shock,
    :func:`roll.mapping.integrity.minimal_fatal_shock`; a forced attractor's points
    may lie beyond the grazing orbit, where the grid has no cells, so only capsize is
    fatal), capped at the calm-water LIM ``lim0`` and divided by it: 1 when no
    capsized cell lies closer than the calm-water safe radius."""
    d = minimal_fatal_shock(safe, inside, z0, dz0, points)
    return float(min(np.min(d), lim0)) / lim0


def calm_lim(params: RollParams, z0, dz0, inside) -> float:
    """LIM of the unforced upright equilibrium (q, q') = (0, 0) in the calm-water
    safe set (the grazing orbit's inside): the normalisation of LIM."""
    return float(local_integrity(inside, z0, dz0, np.array([[-params.qi, 0.0]]))[0])


def attractor_measures(params: RollParams, basin, radii, lim0: float | None = None) -> dict:
    """The integrity measures of one attractor-resolved basin
    (:class:`roll.mapping.attractor_basins.AttractorBasin`), as the profiles and the
    convergence studies both report them:

    * ``gim``: the safe share of the inside grid points (GIM);
    * ``iim``: IIM per opening radius in ``radii``, the compact part of the safe set
      seeded by the stroboscopic points of every bounded attractor;
    * ``lim``: per attractor its normalised LIM (:func:`attractor_lim`; NaN for
      capsize and unresolved labels);
    * ``lim_main``: the LIM of the bounded attractor with the largest basin (NaN
      when no bounded attractor is reached from the grid).

    ``lim0`` is the calm-water LIM (:func:`calm_lim`, computed when not given)."""
    safe = basin.safe
    z0, dz0, inside = basin.z0, basin.dz0, basin.inside
    if lim0 is None:
        lim0 = calm_lim(params, z0, dz0, inside)
    lim = np.full(len(basin.attractors), np.nan)
    seeds = []
    for m, att in enumerate(basin.attractors):
        if att.kind in BOUNDED:
            zp = np.column_stack([att.points[:, 0] - params.qi, att.points[:, 1]])
            lim[m] = attractor_lim(safe, inside, z0, dz0, zp, lim0)
            seeds.append(zp)
    seeds_arr = np.concatenate(seeds) if seeds else None
    iim = np.array([integral_integrity(safe, inside, z0, dz0, float(r), seeds=seeds_arr)
                    for r in np.asarray(radii, float).ravel()])
    reached = [m for m, att in enumerate(basin.attractors) if att.kind in BOUNDED and att.count > 0]
    return {"gim": global_integrity(safe, inside), "iim": iim, "lim": lim,
            "lim_main": float(lim[reached[0]]) if reached else float("nan")}


def integrity_sweep(params: RollParams, parameter: str, values, n: int, periods: int,
                    settle: int, radii=(0.02, 0.05), numerics: Numerics = Numerics(),
                    threads: int = 1, window: int = 64, match_distance: float = 0.1,
                    check_doubling: bool = True, entropy_box: int = 5, progress=None) -> xr.Dataset:
    """The integrity profile of ``params`` over ``parameter`` at ``values``
    (module docstring).  ``radii`` are the IIM opening radii (state units)."""
    radii = np.asarray(radii, float).ravel()
    if radii.size == 0:
        raise ParameterError("radii: at least one IIM opening radius is needed", "radii")
    for r in radii:
        check_range("radii", float(r), 0.0, 1.0, lo_open=True)
    steps, events, n_ids = continue_attractors(
        params, parameter, values, n, periods, settle, numerics, threads, window,
        match_distance, True, check_doubling, progress)
    first = steps[0].basin
    z0, dz0, inside = first.z0, first.dz0, first.inside
    G, P, A = max(n_ids, 1), max_points(), len(steps)
    labels = np.stack([s.basin.labels for s in steps])
    glabels = np.full_like(labels, -2)
    kind = np.full((A, G), -1, np.int8)
    period = np.zeros((A, G), np.int16)
    ipp = np.full((A, G), np.nan)
    lyap = np.full((A, G), np.nan)
    frac = np.zeros((A, G))
    lim = np.full((A, G), np.nan)
    pts = np.full((A, G, P, 2), np.nan)
    gim = np.zeros(A)
    sf_h = np.zeros(A)
    iim = np.zeros((A, radii.size))
    if_ = np.zeros(A)
    lim_main = np.full(A, np.nan)
    alpha = np.full((A, 3), np.nan)
    sb = np.full((A, 4), np.nan)
    change = np.full(A, np.nan)
    lim0 = calm_lim(params, z0, dz0, inside)
    n_inside = int(inside.sum())
    for k, s in enumerate(steps):
        b = s.basin
        lab = b.labels
        lut = np.concatenate([s.ids, [0]])  # global id of local label m (index m - 1)
        g = np.where(lab >= 1, lut[np.clip(lab - 1, 0, len(s.ids))], lab)
        glabels[k] = g
        safe = lab >= 0
        meas = attractor_measures(params, b, radii, lim0)
        for m, att in enumerate(b.attractors):
            gi = int(s.ids[m]) - 1
            kind[k, gi] = att.kind
            period[k, gi] = att.period
            ipp[k, gi] = att.impacts_per_period
            lyap[k, gi] = att.lyapunov
            frac[k, gi] = att.count / max(n_inside, 1)
            pts[k, gi, :min(len(att.points), P)] = att.points[:P]
            lim[k, gi] = meas["lim"][m]
        gim[k] = meas["gim"]
        sf_h[k] = b.sf_horizon
        iim[k] = meas["iim"]
        if_[k] = integrity_factor(safe, inside, z0, dz0)
        lim_main[k] = meas["lim_main"]
        ue = uncertainty_exponent(safe, inside)
        alpha[k] = [ue["alpha"], *ue["ci"]]
        be = basin_entropy(np.where(inside, lab, -2), inside, box=entropy_box)
        sb[k] = [be["S_b"], be["S_bb"], *be["S_bb_ci"]]
        change[k] = b.label_change
    vals = np.array([s.value for s in steps])
    cliff = np.array([dover_cliff(vals, iim[:, j]) if A >= 2 else (np.nan,) * 3
                      for j in range(radii.size)], float).reshape(radii.size, 3)
    ids = np.arange(1, G + 1, dtype=np.int16)
    pdim, gdim, grid = (parameter,), (parameter, "attractor_id"), (parameter, "z0", "dz0")
    ds = xr.Dataset(
        {
            "attractor": (grid, glabels.astype(np.int16), var_attrs(
                "1", "attractor reached (global id along the continuation)",
                comment="-2 outside the grazing orbit, -1 capsized, >= 1 attractor_id")),
            "attractor_kind": (gdim, kind, var_attrs(
                "1", "kind of attractor", **flag_attrs([-1, *range(len(KINDS))],
                                                       ["absent", *KINDS], dtype=np.int8))),
            "attractor_period": (gdim, period, var_attrs("1", "period in forcing periods (0: not periodic)")),
            "attractor_impacts_per_period": (gdim, ipp, var_attrs("1", "impacts per forcing period")),
            "attractor_lyapunov": (gdim, lyap, var_attrs(
                "1", "largest Lyapunov exponent per forcing period (NaN: periodic, not computed)")),
            "attractor_fraction": (gdim, frac, var_attrs("1", "basin share of the inside grid points")),
            "attractor_lim": (gdim, lim, var_attrs(
                "1", "local integrity measure LIM / LIM of the calm-water equilibrium",
                comment="distance from the attractor's stroboscopic points to the nearest capsized "
                        "cell, capped at the calm-water LIM (1: no capsized cell closer)")),
            "attractor_q": (gdim + ("point",), pts[..., 0], var_attrs("1", "stroboscopic roll angle q(kT) of the attractor")),
            "attractor_dq": (gdim + ("point",), pts[..., 1], var_attrs("1", "stroboscopic roll rate q'(kT)")),
            "gim": (pdim, gim, var_attrs("1", "global integrity measure GIM (= S_f at the end of the run)")),
            "sf_horizon": (pdim, sf_h, var_attrs("1", "stability fraction S_f at the thesis horizon")),
            "iim": ((parameter, "radius"), iim, var_attrs(
                "1", "integral integrity measure IIM (compact safe set, opening radius r)")),
            "dover_cliff": ("radius", cliff[:, 0], var_attrs(
                "1", f"Dover cliff: {parameter} of the steepest fall of IIM (NaN: no fall of half its maximum)")),
            "dover_cliff_width": ("radius", cliff[:, 1], var_attrs(
                "1", f"width in {parameter} of the Dover cliff (10 % to 90 % of the fall)")),
            "dover_cliff_fall": ("radius", cliff[:, 2], var_attrs("1", "fall of IIM across the Dover cliff")),
            "integrity_factor": (pdim, if_, var_attrs("1", "integrity factor IF (largest safe disk, normalised)")),
            "lim": (pdim, lim_main, var_attrs("1", "LIM of the bounded attractor with the largest basin, normalised")),
            "uncertainty_exponent": (pdim, alpha[:, 0], var_attrs(
                "1", "uncertainty exponent alpha of the safe/capsize boundary (1: smooth, < 1: fractal)")),
            "uncertainty_exponent_lower": (pdim, alpha[:, 1], var_attrs("1", "95 % interval of alpha, lower end")),
            "uncertainty_exponent_upper": (pdim, alpha[:, 2], var_attrs("1", "95 % interval of alpha, upper end")),
            "basin_entropy": (pdim, sb[:, 0], var_attrs("1", "basin entropy S_b over the attractor labels")),
            "boundary_basin_entropy": (pdim, sb[:, 1], var_attrs(
                "1", "boundary basin entropy S_bb (> ln 2: fractal boundary)")),
            "boundary_basin_entropy_lower": (pdim, sb[:, 2], var_attrs("1", "95 % bootstrap interval of S_bb, lower end")),
            "boundary_basin_entropy_upper": (pdim, sb[:, 3], var_attrs("1", "95 % bootstrap interval of S_bb, upper end")),
            "label_change": (pdim, change, var_attrs(
                "1", "fraction of inside points whose attractor changed when the run was doubled")),
        },
        coords={
            parameter: (parameter, vals, var_attrs("1", "excitation amplitude a" if parameter == "a"
                                                   else "excitation frequency ratio nu")),
            "z0": ("z0", z0, var_attrs("1", "initial Zhuravlev coordinate z0 = q0 - q_i")),
            "dz0": ("dz0", dz0, var_attrs("1", "initial roll rate z0' = q0'")),
            "attractor_id": ("attractor_id", ids, var_attrs("1", "global attractor id along the continuation")),
            "radius": ("radius", radii, var_attrs("1", "IIM opening disk radius in the (z0, z0') plane")),
            "inside": (("z0", "dz0"), inside.astype(np.int8), var_attrs(
                "1", "inside the grazing orbit H <= H_g", flag_values=np.array([0, 1], np.int8),
                flag_meanings="outside inside")),
        },
        attrs={
            **{k: v for k, v in params.as_dict().items() if k != parameter},
            "continued_parameter": parameter,
            "periods": periods, "settle": settle, "attractor_window": window,
            "match_distance": match_distance, "grid_n": int(len(z0)), "n_inside": n_inside,
            "steps_per_period": numerics.steps_per_period,
            "grazing_energy": grazing_energy(params.qi, params.c3, params.c5),
            "calm_water_lim": lim0, "entropy_box": entropy_box,
            "events": "; ".join(f"{e.kind} of {e.attractor}" + (f" into {e.into}" if e.into > 0 else "")
                                + f" at {parameter} = {e.value:g} ({e.text})" for e in events),
            "title": f"integrity profile, model {params.model}, over {parameter}",
        },
    )
    return ds
