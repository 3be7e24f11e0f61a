"""Figures of the unperturbed (undamped, unforced) roll dynamics, thesis Sec. 3.3.

* :func:`fig3_02` - Fig. 3.2: (a) restoring moment ``Gamma(z)`` and (b)
  potential ``Pi(z)`` in Zhuravlev's coordinate ``z``, with the grazing energy
  level ``H_max = Pi(0)``.
* :func:`fig3_03` - Fig. 3.3: phase portraits ``(z, z')`` of constant-energy
  orbits, the grazing orbit dashed.

The arrays are computed elsewhere (:mod:`roll.physics`,
:mod:`roll.pipeline.unperturbed`); these functions only draw.  :data:`FIGURES` maps
each figure kind of the config to its function.
"""
from __future__ import annotations

import numpy as np

from roll.plots import style

__all__ = ["FIGURES", "fig3_02", "fig3_03", "Z_LABEL", "DZ_LABEL"]

Z_LABEL = r"$z$ (1)"
DZ_LABEL = r"$z'$ (1)"


def _reference_lines(ax, *, x: float | None = None, y: float | None = None,
                     linestyle="--", label=None) -> None:
    """Thin grey reference line(s) at ``x`` (vertical) and/or ``y`` (horizontal)."""
    kw = {"color": style.REFERENCE_COLOUR, "linewidth": 0.7, "linestyle": linestyle,
          "zorder": 1}
    if x is not None:
        ax.axvline(x, **kw)
    if y is not None:
        ax.axhline(y, label=label, **kw)


def fig3_02(z, restoring, potential, qi: float, out, caption: str,
            grazing_level: float | None = None):
    """Thesis Fig. 3.2: restoring moment and potential against ``z``.

    Parameters
    ----------
    z, restoring, potential
        Equal-length arrays: ``z``, ``Gamma(z)`` and ``Pi(z)``.
    qi
        Nondimensional impact angle (shown in the legend of panel (a)).
    out
        Output PNG path.
    caption
        Caption stored in the PNG metadata.
    grazing_level
        Grazing energy ``H_max``; default ``Pi(0)`` interpolated from the arrays.

    Returns
    -------
    pathlib.Path
        The written file.
    """
    z = np.asarray(z, dtype=float)
    restoring = np.asarray(restoring, dtype=float)
    potential = np.asarray(potential, dtype=float)
    if not (z.shape == restoring.shape == potential.shape) or z.ndim != 1:
        raise ValueError("z, restoring and potential must be 1-D arrays of equal length")
    if grazing_level is None:
        order = np.argsort(z)
        grazing_level = float(np.interp(0.0, z[order], potential[order]))

    fig, (ax_a, ax_b) = style.panel_grid(2, ncols=2)
    ax_a.plot(z, restoring, color=style.CYCLE[0], label=rf"$q_i = {qi:g}$")
    _reference_lines(ax_a, x=0.0, y=0.0, linestyle=":")
    ax_a.set_ylabel(r"$\Gamma(z)$ (1)")

    ax_b.plot(z, potential, color=style.CYCLE[0])
    _reference_lines(ax_b, x=0.0, linestyle=":")
    _reference_lines(ax_b, y=grazing_level,
                     label=rf"$H_{{\max}} = \Pi(0) = {grazing_level:.7g}$")
    ax_b.set_ylabel(r"$\Pi(z)$ (1)")
    handles = ax_a.get_legend_handles_labels()[0] + ax_b.get_legend_handles_labels()[0]
    fig.legend(handles=handles, loc="outside lower center", ncols=2)  # off the curves

    for i, ax in enumerate((ax_a, ax_b)):
        ax.set_xlabel(Z_LABEL)
        ax.set_xlim(z.min(), z.max())
        style.panel_label(ax, i)
    return style.save(fig, out, "3.2", caption)


def fig3_03(orbits: list[dict], out, caption: str):
    """Thesis Fig. 3.3: phase portraits of unperturbed orbits in ``(z, z')``.

    Parameters
    ----------
    orbits
        One dict per orbit with keys ``H`` (energy), ``z`` and ``dz`` (arrays,
        NaN allowed to break the curve), optional ``label`` (e.g. "grazing
        impact") and ``linestyle`` (e.g. ``"--"`` for the grazing orbit).
    out, caption
        Output PNG path and caption for the metadata.

    Returns
    -------
    pathlib.Path
        The written file.
    """
    if not orbits:
        raise ValueError("need at least one orbit")
    fig, (ax,) = style.panel_grid(1, ncols=1, width=0.6 * style.FIG_WIDTH_IN,
                                  panel_aspect=0.8)
    for i, orbit in enumerate(orbits):
        H = float(orbit["H"])
        label = orbit.get("label")
        legend = rf"$H = {H:.7g}$" + (f" ({label})" if label else "")
        ax.plot(np.asarray(orbit["z"], dtype=float), np.asarray(orbit["dz"], dtype=float),
                color=style.CYCLE[i % len(style.CYCLE)],
                linestyle=orbit.get("linestyle") or style.LINESTYLES[0], label=legend)
    _reference_lines(ax, x=0.0, y=0.0, linestyle=":")
    ax.set_xlabel(Z_LABEL)
    ax.set_ylabel(DZ_LABEL)
    fig.legend(loc="outside lower center", ncols=1)
    return style.save(fig, out, "3.3", caption)


#: Figure kind of the config -> the function that draws it.
FIGURES = {"potential": fig3_02, "orbits": fig3_03}
