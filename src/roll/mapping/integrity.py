"""Dynamical integrity measures of a safe basin on the basin grid.

The safe basin is sampled on the n x n grid of :func:`roll.mapping.sampling.basin_grid`:
axis 0 is z0, axis 1 is z0'; ``inside`` marks the domain H <= H_g that is
integrated and ``safe`` the inside points that do not capsize.  Every distance is
Euclidean in the (z0, z0') plane, in nondimensional units, with the two grid
spacings dz = z0[1] - z0[0] and dv = z0'[1] - z0'[0] taken as they are (elliptic
structuring elements in pixels, ``sampling=(dz, dv)``).  A grid cell is the
dz x dv rectangle about its node; the outcome of the node holds for the cell.

* GIM, the global integrity measure (Soliman & Thompson, J. Sound Vib. 135 (1989)
  453): the safe area over the calm-water safe area.  Unforced, every inside point
  is safe, so the calm-water safe set is ``inside`` and GIM = S_f.
* IIM, the integral integrity measure (Soliman & Thompson 1989; Rega & Lenci,
  Nonlinear Analysis 63 (2005) 902): the area of the compact part of the safe
  basin over the same for the calm-water basin.  The compact part is the
  morphological opening of the safe set by a disk of radius r (the union of all
  disks of radius r inside it: fingers and dust narrower than 2 r go), optionally
  only its connected components that hold an attractor's stroboscopic point
  (Lenci & Rega's attractor-based IIM).  r is an argument: state it, vary it.
* LIM, the local integrity measure (Soliman & Thompson 1989; Rega & Lenci 2005):
  the radius of the largest disk about a point (an attractor's stroboscopic point)
  that holds no fatal cell.  Fatal are the cells that are not safe: capsized or
  outside the domain (and everything beyond the grid).  The "minimal fatal shock"
  of Attractors.jl (Datseris, Rossi & Wagemakers, Chaos 33 (2023) 073151) counts
  only the capsized cells as fatal.
* IF, the integrity factor (Soliman & Thompson 1989; Lenci & Rega, Int. J.
  Bifurcation Chaos 13 (2003) 2239): the radius of the largest disk anywhere in
  the safe set over the same for ``inside``.
* Integrity profiles (Lenci & Rega): GIM, IIM, IF against the forcing amplitude a,
  and the "Dover cliff", the sharp fall of IIM (Thompson, Proc. R. Soc. A 421
  (1989) 195), located by :func:`dover_cliff`.

Distances are computed with :func:`scipy.ndimage.distance_transform_edt`: a
disk radius is the distance from the point to the nearest fatal *cell* (the
rectangle, not its node), so on a grid that resolves the boundary it is accurate
to about half a cell diagonal, 0.5 sqrt(dz^2 + dv^2) (the tests hold it to one).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from roll.params import ParameterError, check_range

__all__ = ["global_integrity", "compact_safe_set", "integral_integrity", "local_integrity",
           "minimal_fatal_shock", "integrity_factor", "integrity_profile", "dover_cliff"]

_EIGHT = np.ones((3, 3), bool)  # 8-connectivity for the components of an opened set


def _mask(name, m, shape=None):
    """``m`` as a 2-d bool array (of ``shape`` if given), else ParameterError."""
    m = np.asarray(m)
    if m.ndim != 2 or m.dtype != bool:
        raise ParameterError(f"{name} must be a 2-d bool array, got {m.dtype} of shape {m.shape}",
                             name)
    if shape is not None and m.shape != tuple(shape):
        raise ParameterError(f"{name} has shape {m.shape}, expected {tuple(shape)}", name)
    return m


def _axes(z0, dz0, shape):
    """Checked grid axes and their spacings (dz, dv)."""
    out = []
    for name, x, n in (("z0", z0, shape[0]), ("dz0", dz0, shape[1])):
        x = np.asarray(x, float)
        if x.ndim != 1 or x.size != n or n < 2 or not np.all(np.isfinite(x)):
            raise ParameterError(f"{name} must be {n} finite grid values (the mask's axis)", name)
        d = np.diff(x)
        if d[0] <= 0 or not np.allclose(d, d[0], rtol=1e-6, atol=0.0):
            raise ParameterError(f"{name} must be evenly spaced and increasing", name)
        out += [x, float(d[0])]
    return out


def _safe_inside(safe, inside):
    safe = _mask("safe", safe)
    inside = _mask("inside", inside, safe.shape)
    if not inside.any():
        raise ParameterError("inside holds no grid point", "inside")
    if np.any(safe & ~inside):
        raise ParameterError("safe marks points outside the domain `inside`", "safe")
    return safe, inside


def _points(points):
    p = np.atleast_2d(np.asarray(points, float))
    if p.ndim != 2 or p.shape[1] != 2 or not np.all(np.isfinite(p)):
        raise ParameterError("points must be finite (k, 2) points (z, z')", "points")
    return p


def global_integrity(safe, inside) -> float:
    """GIM: the safe area over the calm-water safe area ``inside`` (= S_f).

    ``safe`` and ``inside`` are (n, n) bool masks of the basin grid, ``safe``
    within ``inside``."""
    safe, inside = _safe_inside(safe, inside)
    return float(np.count_nonzero(safe) / np.count_nonzero(inside))


def _opening(safe, radius, dz, dv):
    """Opening of ``safe`` by the disk of nodes within ``radius``, by distance
    transforms: the erosion keeps the nodes farther than ``radius`` from every node
    that is not safe (cells beyond the grid included), the dilation adds the nodes
    within ``radius`` of a kept one.  The same set as ``binary_opening`` with the
    elliptic footprint i^2 dz^2 + j^2 dv^2 <= radius^2 (pixels), in O(n^2) for any
    radius instead of O(n^2 radius^2)."""
    r = radius * (1.0 + 1e-9)  # a node at exactly the radius belongs to the disk
    d = ndimage.distance_transform_edt(np.pad(safe, 1), sampling=(dz, dv))[1:-1, 1:-1]
    eroded = d > r
    if not eroded.any():
        return eroded
    return ndimage.distance_transform_edt(~eroded, sampling=(dz, dv)) <= r


def _seed_cells(seeds, z0, dz, dz0, dv, shape):
    """Nearest grid cell (i, j) of each seed; seeds off the grid are dropped."""
    p = _points(seeds)
    i = np.rint((p[:, 0] - z0[0]) / dz).astype(int)
    j = np.rint((p[:, 1] - dz0[0]) / dv).astype(int)
    on = (i >= 0) & (i < shape[0]) & (j >= 0) & (j < shape[1])
    return i[on], j[on]


def compact_safe_set(safe, z0, dz0, radius, seeds=None) -> np.ndarray:
    """The compact part of a safe set: the morphological opening of ``safe`` (an
    (n, n) bool mask over z0 x dz0) by a disk of ``radius`` (state units, Euclidean
    in the (z0, z0') plane; 0 leaves the set as it is), i.e. the union of all such
    disks (of grid nodes) inside the set; cells beyond the grid count as not safe.
    Computed with two Euclidean distance transforms (``sampling=(dz, dv)``): the
    same set as ``scipy.ndimage.binary_opening`` with the elliptic footprint of the
    disk in pixels, at a cost independent of the radius.
    With ``seeds`` ((k, 2) points (z, z'), e.g. an attractor's stroboscopic points)
    only the 8-connected components of the opened set whose cell nearest a seed
    they hold are kept (a seed off the grid or off the opened set selects
    nothing).  Returns the bool mask."""
    safe = _mask("safe", safe)
    z0, dz, dz0, dv = _axes(z0, dz0, safe.shape)
    radius = check_range("radius", radius, 0.0)
    opened = _opening(safe, radius, dz, dv) if radius > 0.0 else safe.copy()
    if seeds is None:
        return opened
    lab, _ = ndimage.label(opened, structure=_EIGHT)
    i, j = _seed_cells(seeds, z0, dz, dz0, dv, safe.shape)
    keep = np.unique(lab[i, j])
    return np.isin(lab, keep[keep > 0])


def integral_integrity(safe, inside, z0, dz0, radius, seeds=None, calm_seeds=None) -> float:
    """IIM: the area of :func:`compact_safe_set` of ``safe`` (with ``seeds``) over the
    area of the compact set of ``inside`` (same ``radius``, with ``calm_seeds``; None:
    every component), so the unforced system (``safe == inside``) gives exactly 1.
    Raises ParameterError (``radius``) when the radius leaves no compact calm set."""
    safe, inside = _safe_inside(safe, inside)
    calm = np.count_nonzero(compact_safe_set(inside, z0, dz0, radius, calm_seeds))
    if calm == 0:
        raise ParameterError(f"radius = {radius!r} leaves no compact part of `inside`", "radius")
    return float(np.count_nonzero(compact_safe_set(safe, z0, dz0, radius, seeds)) / calm)


def _cell_distance(fatal, z0, dz, dz0, dv, p, pad):
    """Distance from each point of ``p`` to the nearest fatal cell (a dz x dv
    rectangle); ``pad``: the cells beyond the grid are fatal.  Candidates: the
    nearest fatal node (distance_transform_edt) of each of the four cells around
    the point.  A point off the grid gets 0 (``pad``) or NaN."""
    f = np.pad(fatal, 1, constant_values=True) if pad else fatal
    off = 1 if pad else 0
    out = np.full(len(p), np.nan)
    if not f.any():
        out[:] = np.inf
    else:
        _, idx = ndimage.distance_transform_edt(~f, sampling=(dz, dv), return_indices=True)
        u = (p[:, 0] - z0[0]) / dz + off
        w = (p[:, 1] - dz0[0]) / dv + off
        best = np.full(len(p), np.inf)
        for ci in (np.floor(u), np.ceil(u)):
            for cj in (np.floor(w), np.ceil(w)):
                ci_ = np.clip(ci, 0, f.shape[0] - 1).astype(int)
                cj_ = np.clip(cj, 0, f.shape[1] - 1).astype(int)
                fz = z0[0] + (idx[0][ci_, cj_] - off) * dz
                fv = dz0[0] + (idx[1][ci_, cj_] - off) * dv
                ddz = np.maximum(np.abs(p[:, 0] - fz) - 0.5 * dz, 0.0)
                ddv = np.maximum(np.abs(p[:, 1] - fv) - 0.5 * dv, 0.0)
                best = np.minimum(best, np.hypot(ddz, ddv))
        out[:] = best
    n0, n1 = fatal.shape
    u = np.rint((p[:, 0] - z0[0]) / dz)
    w = np.rint((p[:, 1] - dz0[0]) / dv)
    on = (u >= 0) & (u < n0) & (w >= 0) & (w < n1)
    if pad:
        out[~on] = 0.0
    elif np.any(~on):  # off the grid: the exact distance to every fatal cell rectangle
        fi, fj = np.nonzero(fatal)
        if fi.size:
            fz, fv = z0[0] + fi * dz, dz0[0] + fj * dv
            q = p[~on]
            ddz = np.maximum(np.abs(q[:, 0, None] - fz[None, :]) - 0.5 * dz, 0.0)
            ddv = np.maximum(np.abs(q[:, 1, None] - fv[None, :]) - 0.5 * dv, 0.0)
            out[~on] = np.hypot(ddz, ddv).min(axis=1)
        else:
            out[~on] = np.inf
    return out


def local_integrity(safe, z0, dz0, points) -> np.ndarray:
    """LIM of each of ``points`` ((k, 2) or (2,) points (z, z')): the radius of the
    largest disk about the point that holds no fatal cell, where every cell that is
    not safe (capsized or outside the domain) and everything beyond the grid is
    fatal.  It is the distance from the point to the nearest fatal cell (rectangle
    dz x dv), from :func:`scipy.ndimage.distance_transform_edt` of the safe mask with
    ``sampling=(dz, dv)`` at the four cells around the point: exact for the cell
    picture, within about half a cell diagonal of the continuum radius.  A point in
    a non-safe cell or off the grid gets 0.  Returns a (k,) array."""
    safe = _mask("safe", safe)
    z0, dz, dz0, dv = _axes(z0, dz0, safe.shape)
    return _cell_distance(~safe, z0, dz, dz0, dv, _points(points), pad=True)


def minimal_fatal_shock(safe, inside, z0, dz0, points) -> np.ndarray:
    """The minimal fatal shock of each of ``points`` (Attractors.jl): the distance
    from the point to the nearest capsized cell (``inside & ~safe``); cells outside
    the domain and beyond the grid are not fatal.  As :func:`local_integrity`
    otherwise: 0 in a capsized cell, inf when nothing capsizes; a point off the grid
    (a forced attractor's stroboscopic point may lie beyond the grazing orbit's
    rectangle) gets the exact distance to the nearest capsized cell rectangle.
    Returns a (k,) array."""
    safe, inside = _safe_inside(safe, inside)
    z0, dz, dz0, dv = _axes(z0, dz0, safe.shape)
    return _cell_distance(inside & ~safe, z0, dz, dz0, dv, _points(points), pad=False)


def _largest_disk(mask, z0, dz, dz0, dv):
    """Radius of the largest disk, centred at a node, in ``mask`` (cells beyond fatal)."""
    if not mask.any():
        return 0.0
    zz, vv = np.meshgrid(z0, dz0, indexing="ij")
    p = np.column_stack([zz[mask], vv[mask]])
    return float(np.max(_cell_distance(~mask, z0, dz, dz0, dv, p, pad=True)))


def integrity_factor(safe, inside, z0, dz0) -> float:
    """IF: the radius of the largest disk anywhere in the safe set over the same for
    ``inside`` (disks centred at grid nodes, radii as in :func:`local_integrity`);
    exactly 1 when ``safe == inside``."""
    safe, inside = _safe_inside(safe, inside)
    z0, dz, dz0, dv = _axes(z0, dz0, safe.shape)
    calm = _largest_disk(inside, z0, dz, dz0, dv)
    if calm == 0.0:
        raise ParameterError("inside holds no disk of positive radius", "inside")
    return _largest_disk(safe, z0, dz, dz0, dv) / calm


def integrity_profile(safe_stack, inside, z0, dz0, radii, seeds=None) -> dict:
    """Integrity profiles over a stack of safe masks ``safe_stack`` (n_a, n, n), one
    per forcing amplitude (the amplitudes themselves are the caller's).  ``radii``:
    the opening radii of the IIM; ``seeds``: None or a sequence of n_a seed arrays
    (or None entries) for the attractor-based IIM.  Returns a dict of arrays:
    ``gim`` (n_a,), ``iim`` (n_a, n_r), ``integrity_factor`` (n_a,), ``radii`` (n_r,)."""
    stack = np.asarray(safe_stack)
    if stack.ndim != 3 or stack.dtype != bool:
        raise ParameterError("safe_stack must be a (n_a, n, n) bool array", "safe_stack")
    radii = np.atleast_1d(np.asarray(radii, float))
    for r in radii:
        check_range("radii", float(r), 0.0)
    if seeds is not None and len(seeds) != len(stack):
        raise ParameterError(f"seeds must hold {len(stack)} entries (one per mask)", "seeds")
    gim = np.array([global_integrity(s, inside) for s in stack])
    iim = np.array([[integral_integrity(s, inside, z0, dz0, r, None if seeds is None else seeds[k])
                     for r in radii] for k, s in enumerate(stack)]).reshape(len(stack), radii.size)
    fac = np.array([integrity_factor(s, inside, z0, dz0) for s in stack])
    return {"gim": gim, "iim": iim, "integrity_factor": fac, "radii": radii}


def dover_cliff(a, iim, drop=0.5) -> tuple[float, float, float]:
    """The Dover cliff of an integrity profile: where IIM(a) falls fastest.

    On the piecewise-linear interpolant of (``a``, ``iim``) (``a`` increasing) the
    cliff is the segment of the most negative slope; its amplitude ``a_cliff`` is
    that segment's midpoint (to within half an a-step).  The fall is the descent of
    the run of consecutive falling segments (slope < 0) that holds it,
    ``fall = iim[start] - iim[end]``; it counts as a cliff only if
    ``fall >= drop * max(iim)``.  Its ``width`` is the 10-90 % width of that
    descent: the distance in a between where the interpolant has fallen by 10 % and
    by 90 % of ``fall``.  Returns (a_cliff, width, fall); all NaN if there is no
    falling segment or the fall is smaller than ``drop * max(iim)``."""
    a = np.asarray(a, float)
    y = np.asarray(iim, float)
    if a.ndim != 1 or a.size < 2 or not np.all(np.isfinite(a)) or np.any(np.diff(a) <= 0):
        raise ParameterError("a must hold at least 2 finite, increasing amplitudes", "a")
    if y.shape != a.shape or not np.all(np.isfinite(y)):
        raise ParameterError(f"iim must be {a.size} finite values (one per amplitude)", "iim")
    drop = check_range("drop", drop, 0.0, 1.0)
    nan = (float("nan"),) * 3
    s = np.diff(y) / np.diff(a)
    k = int(np.argmin(s))
    if s[k] >= 0.0:
        return nan
    i0, i1 = k, k + 1
    while i0 > 0 and s[i0 - 1] < 0.0:
        i0 -= 1
    while i1 < len(s) and s[i1] < 0.0:
        i1 += 1
    fall = float(y[i0] - y[i1])
    if fall < drop * float(np.max(y)) or fall <= 0.0:
        return nan
    seg_a, seg_y = a[i0:i1 + 1], y[i0:i1 + 1]  # strictly falling: invert for a(y)
    a10, a90 = np.interp([y[i0] - 0.1 * fall, y[i0] - 0.9 * fall], seg_y[::-1], seg_a[::-1])
    return float(0.5 * (a[k] + a[k + 1])), float(a90 - a10), fall
