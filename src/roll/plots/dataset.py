"""The standard figure of any dataset ``roll`` writes, read off the dataset itself.

A trajectory (``q_strobe``) gets the time history / spectrum / phase portrait /
Poincare row, a bifurcation sweep (``sweep_parameter``) its diagram, an integrity
chart (S_f over ``nu`` and ``a``) the boundaries and the map, a basin dataset
(``basin``) one panel per amplitude (at most :data:`MAX_PANELS`), an S_f sweep its
curve.  Used by ``roll plot`` and the top-level :func:`roll.plot_dataset`.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

KINDS = ("trajectory", "bifurcation", "chart", "basin", "sf")
MAX_PANELS = 12


def dataset_kind(ds) -> str | None:
    """The figure kind of a dataset (one of :data:`KINDS`), None if none fits."""
    if "q_strobe" in ds and "tau" in ds.variables:
        return "trajectory"
    if "sweep_parameter" in ds.attrs and "regime" in ds:
        return "bifurcation"
    if "stability_fraction" in ds and set(ds.stability_fraction.dims) == {"nu", "a"}:
        return "chart"
    if "basin" in ds and {"z0", "dz0"} <= set(ds.basin.dims):
        return "basin"
    if "stability_fraction" in ds and ds.stability_fraction.dims == ("a",):
        return "sf"
    return None


def _label(ds) -> str:
    at = ds.attrs
    from roll.plots.style import MODEL_NAMES  # noqa: PLC0415  (matplotlib only when drawing)

    text = MODEL_NAMES.get(str(at.get("model")), str(at.get("model", "?")))
    if at.get("model") != "elastic" and "e" in at:
        text += f", $e = {float(at['e']):g}$"
    return text


def plot_dataset(ds, out, caption: str | None = None, kind: str | None = None) -> Path:
    """Draw the standard figure of dataset ``ds`` (:func:`dataset_kind`, or ``kind``)
    to the PNG file ``out`` with the :mod:`roll.plots` functions; returns its path.
    Raises ValueError if the dataset is none of :data:`KINDS`."""
    kind = kind or dataset_kind(ds)
    if kind not in KINDS:
        raise ValueError(f"the dataset is none of the kinds roll draws ({', '.join(KINDS)})")
    out = Path(out)
    if caption is None:
        caption = str(ds.attrs.get("title", kind))
    at = ds.attrs
    if kind == "trajectory":
        from roll.plots.response import combined_panels  # noqa: PLC0415

        label = rf"{_label(ds)}, $\nu = {float(at['nu']):g}$, $a = {float(at['a']):g}$"
        return combined_panels([ds], [label], out, "roll plot", caption)
    if kind == "bifurcation":
        from roll.plots.bifurcation import bifurcation_figure  # noqa: PLC0415

        return bifurcation_figure(ds, out, "roll plot", caption)
    from roll.plots import basins as bp  # noqa: PLC0415

    if kind == "chart":
        model = dict(label=_label(ds), nu=ds.nu.values, onset=ds.erosion_onset.values,
                     full=ds.full_erosion.values, a=ds.a.values, sf=ds.stability_fraction.values)
        return bp.boundary_figure([model], out, "roll plot", caption)
    if kind == "sf":
        from roll.analysis.intervals import wilson_interval  # noqa: PLC0415

        lo, hi = wilson_interval(ds.n_safe.values, int(at["n_inside"]))
        curve = dict(a=ds.a.values, sf=ds.stability_fraction.values, lo=lo, hi=hi,
                     label=_label(ds))
        return bp.sf_panels([dict(title=rf"$\nu = {float(at['nu']):g}$", curves=[curve])], out,
                            "roll plot", caption)
    sweep = "a" in ds.basin.dims
    amps = ds.a.values if sweep else np.array([float(at["a"])])
    pick = np.unique(np.linspace(0, len(amps) - 1, min(len(amps), MAX_PANELS)).round().astype(int))
    panels = []
    for i in pick:
        one = ds.isel(a=int(i)) if sweep else ds
        panels.append(dict(basin=one.basin.values, z0=ds.z0.values, dz0=ds.dz0.values,
                           title=f"$a = {float(amps[i]):g}$", qi=float(at["qi"]), c3=float(at["c3"]),
                           c5=float(at["c5"]), sf=float(one.stability_fraction)))
    return bp.basin_panels(panels, out, "roll plot", caption, ncols=min(2, len(panels)))
