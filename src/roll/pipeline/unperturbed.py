"""From the unperturbed figures declared in the workflow config (kinds ``potential``,
Fig. 3.2, and ``orbits``, Fig. 3.3; thesis Sec. 3.3) to the arrays they draw.

The restoring moment, potential and grazing energy come from :mod:`roll.physics`;
this module traces constant-energy orbits ``z'^2 / 2 + Pi(z) = H`` as drawable
curves.  Pure numpy; no Snakemake, no integrator, no plotting (see
:mod:`roll.pipeline`).
"""
from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence

import numpy as np

__all__ = ["KINDS", "targets", "level_set_curves", "orbit_curves"]

#: Figure kinds computed directly from :mod:`roll.physics` (thesis Sec. 3.3).
KINDS = ("potential", "orbits")


def targets(config: Mapping) -> list[str]:
    """The unperturbed figures of the config."""
    return [f"results/figures/{fig}.png" for fig, entry in config["figures"].items()
            if entry["kind"] in KINDS]


def _bisect(f: Callable, lo: float, hi: float, iterations: int = 80) -> float:
    """Root of ``f`` in ``[lo, hi]`` given ``f(lo) > 0 >= f(hi)`` (or reversed)."""
    flo = f(lo)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def level_set_curves(H: float, potential: Callable, z_min: float, z_max: float,
                     n: int = 801, scan: int = 4001) -> tuple[np.ndarray, np.ndarray]:
    """The level set ``z'^2 / 2 + potential(z) = H`` as drawable curves.

    Every interval of ``[z_min, z_max]`` where ``potential(z) < H`` gives one
    curve: its turning points are located by bisection (so the curve reaches
    ``z' = 0`` exactly, with no gap), ``n`` cosine-spaced points resolve them, and
    the upper (``z' > 0``) and lower branches are joined into a closed loop.  An
    interval that runs into ``z_min`` or ``z_max`` (an unbounded orbit) is left
    open there.  Curves are separated by NaN.

    Parameters
    ----------
    H
        Energy level.
    potential
        Vectorised ``Pi(z)``, e.g. ``lambda z: roll.physics.zhuravlev_potential(z, qi)``.
    z_min, z_max
        The range searched and drawn.
    n
        Points per branch.
    scan
        Points of the grid on which sign changes of ``H - Pi`` are bracketed.

    Returns
    -------
    z, dz
        Equal-length arrays (NaN-separated curves); empty if ``Pi >= H`` everywhere.
    """
    if not z_min < z_max:
        raise ValueError("need z_min < z_max")
    if n < 3 or scan < 3:
        raise ValueError("need n >= 3 and scan >= 3")

    def f(z):
        return H - float(np.asarray(potential(np.asarray(z, dtype=float))))

    grid = np.linspace(z_min, z_max, scan)
    inside = (H - np.asarray(potential(grid), dtype=float)) > 0.0
    zs, dzs = [], []
    i = 0
    while i < scan:
        if not inside[i]:
            i += 1
            continue
        j = i
        while j + 1 < scan and inside[j + 1]:
            j += 1
        left_open, right_open = i == 0, j == scan - 1
        lo = grid[0] if left_open else _bisect(f, grid[i], grid[i - 1])
        hi = grid[-1] if right_open else _bisect(f, grid[j], grid[j + 1])
        theta = np.linspace(0.0, math.pi, n)
        z = 0.5 * (lo + hi) - 0.5 * (hi - lo) * np.cos(theta)  # lo -> hi, dense at the ends
        dz = np.sqrt(np.clip(2.0 * (H - np.asarray(potential(z), dtype=float)), 0.0, None))
        if not left_open:
            dz[0] = 0.0
        if not right_open:
            dz[-1] = 0.0
        if left_open or right_open:  # open orbit: two branches
            zs += [z, [np.nan], z[::-1]]
            dzs += [dz, [np.nan], -dz[::-1]]
        else:  # closed loop: upper left -> right, lower right -> left
            zs.append(np.concatenate([z, z[-2::-1]]))
            dzs.append(np.concatenate([dz, -dz[-2::-1]]))
        zs.append([np.nan])
        dzs.append([np.nan])
        i = j + 1
    if not zs:
        return np.empty(0), np.empty(0)
    return np.concatenate(zs[:-1]).astype(float), np.concatenate(dzs[:-1]).astype(float)


def orbit_curves(orbits: Sequence[Mapping], potential: Callable, grazing_energy: float,
                 z_range: Sequence[float], n: int = 801) -> list[dict]:
    """Arguments of :func:`roll.plots.unperturbed.fig3_03` for the config's orbits.

    Each orbit entry has ``H`` (a number, or ``"grazing"`` for the grazing
    energy ``grazing_energy``) and a ``label``; the grazing orbit is dashed.
    Returns dicts with ``H``, ``z``, ``dz``, ``label``, ``linestyle``.
    """
    out = []
    for orbit in orbits:
        grazing = orbit["H"] == "grazing"
        H = float(grazing_energy) if grazing else float(orbit["H"])
        z, dz = level_set_curves(H, potential, z_range[0], z_range[1], n=n)
        out.append({"H": H, "z": z, "dz": dz, "label": orbit.get("label") or None,
                    "linestyle": "--" if grazing else "-"})
    return out
