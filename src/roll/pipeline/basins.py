"""From the basin-type figures declared in the workflow config to the sweeps they
need and the arguments of their plots (pure logic; no Snakemake, no kernels).

Figure kinds handled here:

``grid``
    Fig. 3.4: the grid of initial conditions over the grazing orbit (key ``n``).
``basins``
    Safe-basin panels.  Figure-level ``model``, ``nu``, ``a``, ``e`` with per-panel
    overrides; every panel is one amplitude of one basin *sweep* (model, nu, e),
    and all panels of all figures that share (model, nu, e) share one sweep
    dataset with dimension ``a`` (thesis Figs. 3.9, 4.10, 4.11, ... and 3.24).
``stability_fraction``
    S_f against a.  ``panels`` (each with optional ``nu``, ``title``) of
    ``curves`` (each ``model``, ``e``, optional ``nu``, ``label``); every curve is
    one S_f sweep over the ``basins.sf`` a-grid.
``stability_boundary``
    Fig. 4.31: erosion-onset and full-erosion amplitudes against nu for the
    ``models`` listed, with one integrity chart S_f(nu, a) per model.
``convergence``
    S_f against periods, grid size and steps per period for ``cases``.
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from roll.pipeline.figures import format_number
from roll.params import Numerics, ParameterError, RollParams

BASIN_KINDS = ("grid", "basins", "stability_fraction", "stability_boundary", "convergence")
_PHYSICS_KEYS = tuple(k for k in RollParams.field_names() if k not in ("model", "nu", "a", "e"))


def sweep_name(model: str, nu: float, e: float) -> str:
    return f"{model}_nu{format_number(nu)}_e{format_number(e)}"


def map_name(model: str, e: float) -> str:
    return f"{model}_e{format_number(e)}"


def _pick(key, *levels):
    for level in levels:
        if level.get(key) is not None:
            return level[key]
    raise ParameterError(f"{key} is not set at panel or figure level", key)


def basin_panels(entry: Mapping) -> list[dict]:
    """(model, nu, a, e) of every panel of a ``basins`` figure, in order."""
    return [{k: _pick(k, panel, entry) for k in ("model", "nu", "a", "e")}
            for panel in entry["panels"]]


def sf_panels(entry: Mapping) -> list[list[dict]]:
    """Per panel of a ``stability_fraction`` figure, its curves (model, nu, e, label)."""
    out = []
    for panel in entry["panels"]:
        curves = []
        for c in panel.get("curves") or entry["curves"]:
            spec = {k: _pick(k, c, panel, entry) for k in ("model", "nu", "e")}
            spec["label"] = c.get("label") or f"{spec['model']}, e = {format_number(spec['e'])}"
            curves.append(spec)
        out.append(curves)
    return out


def basin_sweeps(figures: Mapping) -> dict[str, dict]:
    """Every basin sweep the ``basins`` figures need: name -> (model, nu, e, sorted a)."""
    sweeps: dict[str, dict] = {}
    for entry in figures.values():
        if entry["kind"] != "basins":
            continue
        for p in basin_panels(entry):
            name = sweep_name(p["model"], p["nu"], p["e"])
            s = sweeps.setdefault(name, {"model": p["model"], "nu": p["nu"], "e": p["e"], "a": []})
            if p["a"] not in s["a"]:
                s["a"].append(p["a"])
    for s in sweeps.values():
        s["a"] = sorted(s["a"])
    return sweeps


def sf_sweeps(figures: Mapping) -> dict[str, dict]:
    """Every S_f sweep the ``stability_fraction`` figures need: name -> (model, nu, e)."""
    out = {}
    for entry in figures.values():
        if entry["kind"] == "stability_fraction":
            for curves in sf_panels(entry):
                for c in curves:
                    out[sweep_name(c["model"], c["nu"], c["e"])] = {k: c[k] for k in ("model", "nu", "e")}
    return out


def maps(figures: Mapping) -> dict[str, dict]:
    """Every integrity chart the ``stability_boundary`` figures need: name -> (model, e)."""
    out = {}
    for entry in figures.values():
        if entry["kind"] == "stability_boundary":
            for m in entry["models"]:
                out[map_name(m["model"], m["e"])] = {"model": m["model"], "e": m["e"]}
    return out


def grid(lo: float, hi: float, step: float) -> np.ndarray:
    """lo, lo + step, ... <= hi (+ step / 1000), rounded to 12 decimals so that the
    same grid always gives the same floats."""
    if not step > 0 or hi < lo:
        raise ParameterError(f"grid [{lo}, {hi}] with step {step} is empty or invalid", "step")
    n = int(np.floor((hi - lo) / step + 1e-3)) + 1
    return np.round(lo + step * np.arange(n), 12)


def chunk(values, index: int, count: int) -> np.ndarray:
    """Contiguous chunk ``index`` (0-based) of ``count`` near-equal chunks."""
    values = np.asarray(values)
    if not 0 <= index < count:
        raise ParameterError(f"chunk index {index} outside [0, {count})", "chunks")
    lo = (values.size * index) // count
    hi = (values.size * (index + 1)) // count
    return values[lo:hi]


def params(spec: Mapping, physics: Mapping, **override) -> RollParams:
    """RollParams of a sweep spec (model, e, nu, a) with the config's physics."""
    kw = {k: physics[k] for k in _PHYSICS_KEYS}
    kw.update({k: spec[k] for k in ("model", "e", "nu", "a")
               if k in spec and not isinstance(spec[k], (list, tuple, np.ndarray))})
    kw.update(override)
    return RollParams(**kw)


def numerics(numerics_cfg: Mapping, **override) -> Numerics:
    kw = {"steps_per_period": numerics_cfg["steps_per_period"],
          "max_events_per_step": numerics_cfg["max_events_per_step"]}
    kw.update(override)
    return Numerics(**kw)


def basin_figure_panels(entry: Mapping, sweeps_by_name: Mapping) -> list[dict]:
    """Arguments of :func:`roll.plots.basins.basin_panels` for a ``basins`` figure."""
    out = []
    for p in basin_panels(entry):
        ds = sweeps_by_name[sweep_name(p["model"], p["nu"], p["e"])].sel(a=p["a"])
        varying = [k for k in ("model", "nu", "a", "e")
                   if len({str(q[k]) for q in basin_panels(entry)}) > 1]
        title = ", ".join(f"{k} = {format_number(p[k])}" if k != "model" else p[k]
                          for k in varying) or f"a = {format_number(p['a'])}"
        out.append(dict(basin=ds.basin.values, z0=ds.z0.values, dz0=ds.dz0.values, title=title,
                        qi=ds.attrs["qi"], c3=ds.attrs["c3"], c5=ds.attrs["c5"],
                        sf=float(ds.stability_fraction)))
    return out


def sf_figure_panels(entry: Mapping, sweeps_by_name: Mapping) -> list[dict]:
    """Arguments of :func:`roll.plots.basins.sf_panels`."""
    panels = []
    for panel, curves in zip(entry["panels"], sf_panels(entry)):
        cs = []
        for c in curves:
            ds = sweeps_by_name[sweep_name(c["model"], c["nu"], c["e"])]
            cs.append(dict(a=ds.a.values, sf=ds.stability_fraction.values,
                           se=ds.stability_fraction_stderr.values, label=c["label"]))
        nus = {format_number(c["nu"]) for c in curves}
        title = panel.get("title") or (f"nu = {nus.pop()}" if len(nus) == 1 else "")
        panels.append(dict(title=title, curves=cs))
    return panels


def boundary_models(entry: Mapping, maps_by_name: Mapping) -> list[dict]:
    """Arguments of :func:`roll.plots.basins.boundary_figure`."""
    out = []
    for m in entry["models"]:
        ds = maps_by_name[map_name(m["model"], m["e"])]
        out.append(dict(label=m.get("label") or f"{m['model']}, e = {format_number(m['e'])}",
                        nu=ds.nu.values, onset=ds.erosion_onset.values,
                        full=ds.full_erosion.values, a=ds.a.values,
                        sf=ds.stability_fraction.values))
    return out


def thresholds_rows(sf_by_name: Mapping, maps_by_name: Mapping) -> list[dict]:
    """Rows of results/tables/basin_thresholds.csv: per model, e and nu the
    erosion-onset and full-erosion amplitudes and the a-grid resolution."""
    from roll.mapping.basins import erosion_recovery, erosion_thresholds

    rows = []
    for name in sorted(sf_by_name):
        ds = sf_by_name[name]
        onset, full = erosion_thresholds(ds.a.values, ds.stability_fraction.values)
        back = erosion_recovery(ds.a.values, ds.stability_fraction.values)
        rows.append(dict(source="sf_sweep", model=ds.attrs["model"], e=ds.attrs["e"],
                         nu=ds.attrs["nu"], erosion_onset=onset, full_erosion=full,
                         erosion_recovery=back,
                         a_step=round(float(np.min(np.diff(ds.a.values))), 12), grid_n=ds.attrs["grid_n"],
                         periods=ds.attrs["periods"]))
    for name in sorted(maps_by_name):
        ds = maps_by_name[name]
        for i, nu in enumerate(ds.nu.values):
            rows.append(dict(source="integrity_chart", model=ds.attrs["model"], e=ds.attrs["e"],
                             nu=float(nu), erosion_onset=float(ds.erosion_onset[i]),
                             full_erosion=float(ds.full_erosion[i]),
                             erosion_recovery=float(ds.erosion_recovery[i]), a_step=ds.attrs["a_step"],
                             grid_n=ds.attrs["grid_n"], periods=ds.attrs["periods"]))
    return rows


def _by_name(paths) -> dict:
    from pathlib import Path

    from roll.io import read_netcdf

    return {Path(p).stem: read_netcdf(p) for p in paths}


def draw_figure(entry: Mapping, paths, physics: Mapping, out, caption: str):
    """Draw one basin-type figure from its datasets (``paths``) to ``out``."""
    from roll.plots import basins as PB

    kind, thesis = entry["kind"], entry["thesis"]
    data = _by_name(paths)
    if kind == "grid":
        from roll.mapping.basins import basin_grid

        P = params({"model": "elastic", "e": 1.0, "nu": 1.0, "a": 0.0}, physics)
        z0, dz0, inside = basin_grid(P, entry["n"])
        return PB.grid_figure(z0, dz0, inside, P.qi, P.c3, P.c5, out, thesis, caption)
    if kind == "basins":
        return PB.basin_panels(basin_figure_panels(entry, data), out, thesis, caption,
                               ncols=entry.get("ncols", 2))
    if kind == "stability_fraction":
        return PB.sf_panels(sf_figure_panels(entry, data), out, thesis, caption,
                            ncols=entry.get("ncols", 1))
    if kind == "stability_boundary":
        return PB.boundary_figure(boundary_models(entry, data), out, thesis, caption)
    if kind == "convergence":
        studies = []
        for what, label in (("periods", "forcing periods $N$"), ("grid_n", "grid points per axis $n$"),
                            ("steps_per_period", "RK4 steps per period")):
            curves = [dict(label=f"{ds.attrs['model']}, nu = {format_number(ds.attrs['nu'])}, "
                                 f"a = {format_number(ds.attrs['a'])}",
                           sf=ds[f"sf_vs_{what}"].values, se=ds[f"sf_stderr_vs_{what}"].values)
                      for ds in data.values()]
            x = next(iter(data.values()))[what].values.tolist()
            studies.append(dict(title=f"S_f against {what.replace('_', ' ')}", xlabel=label,
                                x=x, curves=curves))
        return PB.convergence_figure(studies, out, caption)
    raise ParameterError(f"kind = {kind!r} is not a basin figure kind {BASIN_KINDS}", "kind")


def write_thresholds(sf_paths, map_paths, out) -> None:
    """results/tables/basin_thresholds.csv from the S_f sweeps and integrity charts
    (written atomically; empty cells where the a-grid does not reach a threshold)."""
    import csv
    import io

    from roll.io import atomic_text

    rows = thresholds_rows(_by_name(sf_paths), _by_name(map_paths))
    fields = ["source", "model", "e", "nu", "erosion_onset", "full_erosion", "erosion_recovery",
              "a_step",
              "grid_n", "periods"]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (format_number(v) if isinstance(v, float) and np.isfinite(v)
                        else ("" if isinstance(v, float) else v)) for k, v in r.items()})
    atomic_text(out, buf.getvalue())
