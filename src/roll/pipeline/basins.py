"""From the basin-type figures declared in the workflow config to the sweeps they
need, the run arguments of those sweeps and the arguments of their plots (thesis
chapters 3 and 4; pure logic: no Snakemake, no kernels, no plotting, see
:mod:`roll.pipeline`).  The table of erosion thresholds is written through
:func:`roll.io.write_csv`.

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
    one S_f sweep over the ``basins.sf`` a-grid after ``basins.sf.periods`` forcing
    periods, drawn beside the same sweep after ``basins.sf.periods_long`` periods
    (the run-length check; dataset ``<sweep>_N<periods_long>``, none if null).
``stability_boundary``
    Fig. 4.31: erosion-onset and full-erosion amplitudes against nu for the
    ``models`` listed, with one integrity chart S_f(nu, a) per model.
``convergence``
    S_f against periods, grid size and steps per period for ``cases``.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from roll.params import ParameterError, RollParams
from roll.pipeline.common import format_number, numerics, roll_params
from roll.pipeline.sf_notes import sf_curve_note, sf_features, sf_note  # noqa: F401 - re-exported

#: Figure kinds of this stage (each drawn by ``roll.plots.basins.FIGURES[kind]``).
KINDS = ("grid", "basins", "stability_fraction", "stability_boundary", "convergence")

#: Per-cell and attractor variables of a basin sweep that an S_f curve does not keep.
SF_DROP = ["basin", "capsize_time", "n_impacts", "status", "attractor", "period",
           "attractor_period", "attractor_impacts_per_period", "attractor_q", "attractor_dq",
           "attractor_fraction", "inside"]

#: Columns of results/tables/basin_thresholds.csv.
THRESHOLD_COLUMNS = ["source", "model", "e", "nu", "erosion_onset", "full_erosion",
                     "erosion_recovery", "a_step", "grid_n", "periods"]


def sweep_name(model: str, nu: float, e: float) -> str:
    """File stem of the basin or S_f sweep of (model, nu, e)."""
    return f"{model}_nu{format_number(nu)}_e{format_number(e)}"


def sf_long_name(sweep: str, periods: int) -> str:
    """File stem of the long-run twin of S_f sweep ``sweep`` (``periods`` forcing
    periods): ``elastic_nu0.88_e1`` -> ``elastic_nu0.88_e1_N400``."""
    return f"{sweep}_N{int(periods)}"


def map_name(model: str, e: float) -> str:
    """File stem of the integrity chart of (model, e)."""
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


def sf_long_sweeps(figures: Mapping, periods: int | None) -> dict[str, dict]:
    """The long-run twin of every S_f sweep (:func:`sf_long_name`): name -> (model,
    nu, e); none when ``periods`` (``basins.sf.periods_long``) is None."""
    if periods is None:
        return {}
    return {sf_long_name(n, periods): spec for n, spec in sf_sweeps(figures).items()}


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
    kw = {k: spec[k] for k in ("model", "e", "nu", "a")
          if k in spec and not isinstance(spec[k], (list, tuple, np.ndarray))}
    return roll_params(physics, **{**kw, **override})


@dataclass
class Plan:
    """The sweeps, S_f sweeps (``sf_sweeps`` after ``basins.sf.periods``, their
    twins ``sf_long`` after ``basins.sf.periods_long``, both on the a-grid ``sf_a``),
    integrity charts and convergence cases of a config."""

    basin_sweeps: dict
    sf_sweeps: dict
    maps: dict
    sf_a: np.ndarray
    map_nu: np.ndarray
    map_a: np.ndarray
    convergence: dict
    sf_long: dict
    sf_long_a: np.ndarray | None = None

    def sf_all(self) -> dict:
        """Every S_f sweep, the N = ``periods`` ones and their long twins."""
        return {**self.sf_sweeps, **self.sf_long}

    def sf_values(self, sweep: str) -> np.ndarray:
        """The a-grid of S_f sweep ``sweep``: ``sf_long_a`` for a long-run twin
        (``basins.sf.a_step_long``, e.g. every third point of ``sf_a`` at three times the step),
        else ``sf_a``."""
        if sweep in self.sf_long and self.sf_long_a is not None:
            return self.sf_long_a
        return self.sf_a

    def sf_chunk(self, sweep: str, i: int, count: int) -> list:
        """The amplitudes of chunk ``i`` of ``count`` of S_f sweep ``sweep``: a twin's
        chunk holds its amplitudes in the range of its sweep's chunk ``i``, which one
        job runs together (``basin_sweep_sf_chunk``: the twin continues the sweep)."""
        short = chunk(self.sf_a, i, count)
        if sweep not in self.sf_long:
            return short.tolist()
        edges = [chunk(self.sf_a, k, count)[0] for k in range(1, count)]
        pos = np.searchsorted(edges, self.sf_values(sweep), side="right")
        return self.sf_values(sweep)[pos == i].tolist()

    def twin(self, sweep: str) -> str | None:
        """The long-run twin of S_f sweep ``sweep`` (None if it has none)."""
        return next((t for t in self.sf_long if t.rsplit("_N", 1)[0] == sweep), None)


def plan(config: Mapping) -> Plan:
    """Every job of the basin stage that the config's basin-type figures need (a
    ``basins.sf.chunks`` that leaves a twin's chunk empty is refused)."""
    figures, b = config["figures"], config["basins"]
    sf, m = b["sf"], b["map"]
    out = Plan(basin_sweeps=basin_sweeps(figures), sf_sweeps=sf_sweeps(figures),
                maps=maps(figures), sf_a=grid(sf["a_min"], sf["a_max"], sf["a_step"]),
                map_nu=grid(m["nu_min"], m["nu_max"], m["nu_step"]),
                map_a=grid(m["a_min"], m["a_max"], m["a_step"]),
                convergence={f"case{i}": c for i, c in enumerate(b["convergence"]["cases"])},
                sf_long=sf_long_sweeps(figures, sf.get("periods_long")),
                sf_long_a=grid(sf["a_min"], sf["a_max"], sf.get("a_step_long") or sf["a_step"]))
    for i in range(sf["chunks"] if out.sf_long else 0):
        if not out.sf_chunk(next(iter(out.sf_long)), i, sf["chunks"]):
            raise ParameterError(f"basins.sf.chunks = {sf['chunks']} leaves chunk {i} of the "
                                 "long-run twins empty (a_step_long): allowed at most "
                                 f"{out.sf_long_a.size} and a chunk of each a-range", "chunks")
    return out


def targets(config: Mapping) -> list[str]:
    """The basin-type figures of the config, the thresholds table (if any S_f sweep
    or integrity chart is made) and the convergence figure (not a thesis figure)."""
    p = plan(config)
    out = [f"results/figures/{fig}.png" for fig, entry in config["figures"].items()
           if entry["kind"] in KINDS]
    if p.sf_sweeps or p.maps:
        out.append("results/tables/basin_thresholds.csv")
    if p.convergence:
        out.append("results/figures/extra_basin_convergence.png")
    return out


def datasets(config: Mapping) -> list[str]:
    """Every dataset of the stage (for stages that read them, e.g. the claims report)."""
    p = plan(config)
    return ([f"results/basins/{n}.nc" for n in p.basin_sweeps]
            + [f"results/sf/{n}.nc" for n in p.sf_all()]
            + [f"results/maps/{n}.nc" for n in p.maps])


def run_arguments(spec: Mapping, config: Mapping, **kw) -> dict:
    """The ``run`` params of a sweep job: RollParams and Numerics as plain dicts (the
    params trigger compares them between runs) and the sweep settings ``kw``."""
    return dict(params=params(spec, config["physics"]).as_dict(),
                numerics=numerics(config["numerics"]).__dict__, **kw)


def basin_run(config: Mapping, p: Plan, sweep: str) -> dict:
    """Run arguments of the basin sweep ``sweep`` (the amplitudes its figures show)."""
    b, spec = config["basins"], p.basin_sweeps[sweep]
    return run_arguments(spec, config, a=list(spec["a"]), n=b["n"], periods=b["periods"],
                         window=b["window"], max_attractors=b["max_attractors"])


def sf_run(config: Mapping, p: Plan, sweep: str, a) -> dict:
    """Run arguments of S_f sweep ``sweep`` (one of ``p.sf_sweeps``, after
    ``basins.sf.periods``, or of ``p.sf_long``, after ``periods_long``) at the
    amplitudes ``a``."""
    sf = config["basins"]["sf"]
    long = sweep in p.sf_long
    return run_arguments((p.sf_long if long else p.sf_sweeps)[sweep], config, a=a, n=sf["n"],
                         periods=sf["periods_long"] if long else sf["periods"],
                         window=2, max_attractors=1)


def sf_outputs(p: Plan, folder: str = "results/sf", chunk_suffix: str = "") -> dict:
    """Outputs of an S_f sweep job (wildcard ``{sweep}``, a sweep of ``p.sf_sweeps``):
    ``sf``, and ``long``, its long-run twin, which the same job continues
    (:func:`roll.mapping.basins.basin_sweep_pair`), where the config asks for twins."""
    out = {"sf": f"{folder}/{{sweep}}{chunk_suffix}.nc"}
    if p.sf_long:
        periods = next(iter(p.sf_long)).rsplit("_N", 1)[1]
        out["long"] = f"{folder}/{{sweep}}_N{periods}{chunk_suffix}.nc"
    return out


def sf_long_run(config: Mapping, p: Plan, sweep: str, i: int | None = None) -> dict | None:
    """Run arguments of the long-run twin of S_f sweep ``sweep`` (its chunk ``i`` of
    ``basins.sf.chunks``; None: the whole twin), or None where it has no twin."""
    twin = p.twin(sweep)
    if twin is None:
        return None
    a = p.sf_values(twin).tolist() if i is None else p.sf_chunk(
        twin, i, config["basins"]["sf"]["chunks"])
    return sf_run(config, p, twin, a)


def map_run(config: Mapping, p: Plan, name: str, nu) -> dict:
    """Run arguments of integrity chart ``name`` at the frequencies ``nu``."""
    m = config["basins"]["map"]
    return run_arguments(p.maps[name], config, nu=nu, a=p.map_a.tolist(), n=m["n"],
                         periods=m["periods"])


def convergence_run(config: Mapping, p: Plan, case: str) -> dict:
    """Run arguments of the convergence study of ``case``."""
    c = config["basins"]["convergence"]
    return run_arguments(p.convergence[case], config, n=c["base_n"], periods=c["base_periods"],
                         n_values=c["n"], periods_values=c["periods"],
                         steps_values=c["steps_per_period"])


def figure_inputs(entry: Mapping, periods_long: int | None = None) -> list[str]:
    """The datasets a basin-type figure draws (none for ``grid``); a
    ``stability_fraction`` figure also the long-run twins after ``periods_long``
    forcing periods (``basins.sf.periods_long``; none if None)."""
    kind = entry["kind"]
    if kind == "basins":
        names = {sweep_name(p["model"], p["nu"], p["e"]) for p in basin_panels(entry)}
        return [f"results/basins/{n}.nc" for n in sorted(names)]
    if kind == "stability_fraction":
        names = {sweep_name(c["model"], c["nu"], c["e"]) for cs in sf_panels(entry) for c in cs}
        if periods_long is not None:
            names |= {sf_long_name(n, periods_long) for n in names}
        return [f"results/sf/{n}.nc" for n in sorted(names)]
    if kind == "stability_boundary":
        return [f"results/maps/{map_name(m['model'], m['e'])}.nc" for m in entry["models"]]
    return []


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


def sf_curve(ds) -> dict:
    """One S_f run of :func:`roll.plots.basins.sf_panels`: a, S_f, the 95 % Wilson
    interval [lo, hi] of n_safe of the n_inside grid points, and the run length."""
    from roll.analysis.intervals import wilson_interval  # noqa: PLC0415

    lo, hi = wilson_interval(ds.n_safe.values, int(ds.attrs["n_inside"]))
    return dict(a=ds.a.values, sf=ds.stability_fraction.values, lo=lo, hi=hi,
                periods=int(ds.attrs["periods"]))


def long_twin(name: str, sweeps_by_name: Mapping):
    """The long-run twin of sweep ``name`` among ``sweeps_by_name`` (stems as
    :func:`sf_long_name` writes them), or None."""
    twins = [k for k in sweeps_by_name
             if k.startswith(f"{name}_N") and k[len(name) + 2:].isdigit()]
    if len(twins) > 1:
        raise ParameterError(f"S_f sweep {name} has several long-run twins {sorted(twins)}",
                             "periods_long")
    return sweeps_by_name[twins[0]] if twins else None


def sf_figure_panels(entry: Mapping, sweeps_by_name: Mapping) -> list[dict]:
    """Arguments of :func:`roll.plots.basins.sf_panels`: per curve the N-period run
    (:func:`sf_curve`) and, where ``sweeps_by_name`` holds it (:func:`long_twin`),
    its long-run twin under ``long``."""
    panels = []
    for panel, curves in zip(entry["panels"], sf_panels(entry)):
        cs = []
        for c in curves:
            name = sweep_name(c["model"], c["nu"], c["e"])
            curve = dict(sf_curve(sweeps_by_name[name]), label=c["label"])
            twin = long_twin(name, sweeps_by_name)
            if twin is not None:
                curve["long"] = sf_curve(twin)
            cs.append(curve)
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
    from roll.mapping.charts import erosion_recovery, erosion_thresholds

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


def by_name(paths, expect: Mapping | None = None) -> dict:
    """The datasets at ``paths`` by file stem (the sweep and chart names), each read
    and checked by :func:`roll.checks.read_input` against ``expect[path]``."""
    from roll.checks import read_input  # noqa: PLC0415 - xarray only when reading

    expect = expect or {}
    return {Path(p).stem: read_input(p, expect.get(str(p))) for p in paths}


#: Variables each consumer of a basin-stage dataset needs, by results/ folder.
NEEDED = {"basins": ["basin", "z0", "dz0", "stability_fraction"],
          "sf": ["stability_fraction", "n_safe"],
          "maps": ["stability_fraction", "erosion_onset", "full_erosion", "erosion_recovery"],
          "convergence": ["sf_vs_periods", "sf_vs_grid_n", "sf_vs_steps_per_period"]}


def dataset_expectation(config: Mapping, p: Plan, path: str) -> dict:
    """What a consumer expects of the basin-stage dataset ``path``
    (``results/{basins,sf,maps,convergence}/<name>.nc`` or a chunk of an S_f sweep or
    integrity chart): :func:`roll.checks.expectation` from the run arguments its
    producing rule gets (the gathered chunks' when the stage is chunked)."""
    from roll.checks import expectation  # noqa: PLC0415 - roll.io (xarray) only here

    parts = Path(path).parts
    folder, name = parts[1], Path(path).stem
    b = config["basins"]
    if folder == "basins":
        return expectation("basin_sweep", basin_run(config, p, name), variables=NEEDED[folder])
    if folder == "convergence":
        return expectation("convergence", convergence_run(config, p, name),
                           variables=NEEDED[folder])
    sf = folder == "sf"
    count = b["sf" if sf else "map"]["chunks"]
    run = (lambda n, v: sf_run(config, p, n, v)) if sf else (lambda n, v: map_run(config, p, n, v))
    values = p.sf_values(name) if sf else p.map_nu
    part = (lambda n, i: p.sf_chunk(n, i, count)) if sf else (
        lambda n, i: chunk(values, i, count).tolist())
    if "chunks" in parts:  # results/sf/chunks/<sweep>_c<i>.nc
        stem, i = name.rsplit("_c", 1)
        return expectation("basin_sweep_sf_chunk" if sf else "map_sweep_chunk",
                           run(stem, part(stem, int(i))), variables=NEEDED[folder])
    if count == 1:
        return expectation("basin_sweep_sf" if sf else "map_sweep", run(name, values.tolist()),
                           variables=NEEDED[folder])
    return expectation("gather_sf" if sf else "gather_map",
                       chunks=[run(name, part(name, i)) for i in range(count)],
                       gather={"dim": "a" if sf else "nu", "drop": SF_DROP if sf else []},
                       variables=NEEDED[folder])


def expectations(config: Mapping, p: Plan, paths) -> dict:
    """``{path: dataset_expectation}`` of the basin-stage datasets ``paths`` (the
    ``expect`` param of a rule reading them)."""
    return {str(path): dataset_expectation(config, p, str(path)) for path in paths}


def convergence_studies(data: Mapping) -> list[dict]:
    """Arguments of :func:`roll.plots.basins.convergence_figure`: S_f against periods,
    grid size and steps per period, one curve per convergence case."""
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
    return studies


def figure_arguments(entry: Mapping, data: Mapping, physics: Mapping, caption: str) -> dict:
    """Keyword arguments (all but ``out``) of ``roll.plots.basins.FIGURES[entry["kind"]]``
    from the figure's datasets ``data`` (:func:`by_name` of :func:`figure_inputs`) and
    its plain-text ``caption`` (a ``stability_fraction`` figure's gets :func:`sf_note`)."""
    args = _kind_arguments(entry, data, physics)
    note = args.pop("note", "")
    return dict(args, caption=f"{caption} {note}".strip())


def _kind_arguments(entry: Mapping, data: Mapping, physics: Mapping) -> dict:
    kind, thesis = entry["kind"], entry["thesis"]
    if kind == "grid":
        from roll.mapping.sampling import basin_grid  # noqa: PLC0415

        P = params({"model": "elastic", "e": 1.0, "nu": 1.0, "a": 0.0}, physics)
        z0, dz0, inside = basin_grid(P, entry["n"])
        return dict(z0=z0, dz0=dz0, inside=inside, qi=P.qi, c3=P.c3, c5=P.c5,
                    thesis_figure=thesis)
    if kind == "basins":
        return dict(panels=basin_figure_panels(entry, data), thesis_figure=thesis,
                    ncols=entry.get("ncols", 2))
    if kind == "stability_fraction":
        panels = sf_figure_panels(entry, data)
        return dict(panels=panels, thesis_figure=thesis, ncols=entry.get("ncols", 1),
                    note=sf_note(panels))
    if kind == "stability_boundary":
        return dict(models=boundary_models(entry, data), thesis_figure=thesis)
    if kind == "convergence":
        return dict(studies=convergence_studies(data), thesis_figure=thesis)
    raise ParameterError(f"kind = {kind!r} is not a basin figure kind {KINDS}", "kind")


def _threshold_cell(v):
    """A cell of the thresholds table: shortest text of a finite float, empty if not."""
    if isinstance(v, float):
        return format_number(v) if np.isfinite(v) else ""
    return v


def write_thresholds(sf_paths, map_paths, out, expect: Mapping | None = None) -> None:
    """results/tables/basin_thresholds.csv from the S_f sweeps and integrity charts
    (each checked against ``expect[path]``, see :func:`by_name`; written atomically;
    empty cells where the a-grid does not reach a threshold)."""
    from roll.io import write_csv  # noqa: PLC0415

    write_csv(out, thresholds_rows(by_name(sf_paths, expect), by_name(map_paths, expect)),
              THRESHOLD_COLUMNS, _threshold_cell)
