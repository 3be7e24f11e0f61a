"""From the workflow config's ``random_seas`` block to library calls (issue 20:
capsize probability in random seas and under ice loads, every impact model).

The block (validated by workflow/schemas/config.schema.yaml, defaults filled) is::

    random_seas:
      threads, chunks, seed, n, periods, start, n_components, level
      spectrum: {name, nu_p, gamma, sigma_f}            # the sea of every sweep
      model: {model, e}                                 # the model of the sea sweeps
      ice: {rate, mean, distribution, sign}             # the ice loads of the ice sweeps
      sweeps:
        sigma: {nu_p: [...], sigma_f: [...]}            # -> sigma_nu<nu_p>.nc
        ice_rate: {rate: [...], on_sea: false}          # -> ice_rate.nc (ice_rate_sea.nc)
        ice_mean: {mean: [...], on_sea: false}          # -> ice_mean.nc (ice_mean_sea.nc)
        models: {models: [...], e: [...]}               # -> models_e<e>.nc (point: model)
        eqdamp: {models: [eqdamp, model2, rk], e: [...]}  # -> eqdamp_<model>.nc (point: e)
      forcing: {records, periods, segment_periods}      # -> forcing.nc
      first_passage: {spectrum, zeta, qi, restitution, n, max_periods, seed,
                      steps_per_period, n_components} | null
      figures: {<id>: {kind, thesis: "R.<k>", ...}}

Every sweep is ``results/random_seas/<sweep>.nc`` (rule ``random_seas_sweep``, or
``random_seas_sweep_chunk`` x chunks and ``random_seas_gather``:
:mod:`roll.mapping.capsize_sweep`); the forcing sample ``results/random_seas/forcing.nc``
(rule ``random_seas_forcing``), the Monte Carlo against stochastic averaging
``results/random_seas/first_passage.nc`` (rule ``first_passage``), figures by rule
``random_seas_figure`` (:mod:`roll.plots.random_seas`).  Pure functions, no numba.
"""
from __future__ import annotations

from collections.abc import Mapping

from roll.params import ParameterError
from roll.pipeline.common import format_number, hashed_inputs, numerics, roll_params

__all__ = ["KINDS", "DIR", "sweeps", "check", "targets", "sweep_run",
           "chunk_run", "convergence_figures", "convergence_run", "sweep_arguments", "forcing_run", "forcing_arguments",
           "first_passage_run", "first_passage_arguments", "figure_inputs", "run_note",
           "inputs_hash", "dataset_expectation", "expectations", "budget"]

KINDS = ("forcing", "probability", "survival", "models", "eqdamp", "ice", "convergence",
         "first_passage")
DIR = "results/random_seas"
RUN_KEYS = ("seed", "n", "periods", "start", "n_components", "level")


def _spectrum(spec: Mapping) -> dict:
    return {"name": spec["name"], "nu_p": float(spec["nu_p"]), "gamma": float(spec["gamma"]),
            "sigma_f": float(spec["sigma_f"])}


def _ice(block: Mapping, **over) -> dict:
    ice = {k: block["ice"][k] for k in ("rate", "mean", "distribution", "sign")}
    ice.update(over)
    return {**ice, "rate": float(ice["rate"]), "mean": float(ice["mean"])}


def sweeps(block: Mapping) -> dict[str, dict]:
    """Every sweep of the block: name -> {swept, values, points}, each point
    {model, e, spectrum (or None), ice (or None), nu_ref}."""
    sea, sw = _spectrum(block["spectrum"]), block.get("sweeps") or {}
    model, e, nu_ref = block["model"]["model"], float(block["model"]["e"]), sea["nu_p"]
    out: dict = {}

    def point(m, e_, spectrum, ice):
        return {"model": m, "e": float(e_), "spectrum": spectrum, "ice": ice, "nu_ref": nu_ref}

    s = sw.get("sigma")
    if s:
        for nu in s["nu_p"]:
            vals = [float(x) for x in s["sigma_f"]]
            out[f"sigma_nu{format_number(nu)}"] = {"swept": "sigma_f", "values": vals, "points": [
                point(model, e, {**sea, "nu_p": float(nu), "sigma_f": v}, None) for v in vals]}
    for key, field in (("ice_rate", "rate"), ("ice_mean", "mean")):
        s = sw.get(key)
        if not s:
            continue
        vals = [float(x) for x in s[field]]
        for tag, spectrum in (("", None), ("_sea", sea)):
            if tag and not s["on_sea"]:
                continue
            out[f"{key}{tag}"] = {"swept": key, "values": vals, "points": [
                point(model, e, spectrum, _ice(block, **{field: v})) for v in vals]}
    s = sw.get("models")
    if s:
        for e_ in s["e"]:
            names = [m for m in s["models"] if m != "elastic" or float(e_) == 1.0]
            out[f"models_e{format_number(e_)}"] = {"swept": "model", "values": names, "points": [
                point(m, e_, sea, None) for m in names]}
    s = sw.get("eqdamp")
    if s:
        vals = [float(x) for x in s["e"]]
        for m in s["models"]:
            out[f"eqdamp_{m}"] = {"swept": "e", "values": vals,
                                  "points": [point(m, v, sea, None) for v in vals]}
    return out


def budget(block: Mapping) -> int:
    """Trajectory x periods of the whole stage (upper bound: no trajectory stops
    early): every sweep point, the forcing records, the first-passage runs."""
    per = int(block["n"]) * int(block["periods"])
    total = sum(len(s["points"]) for s in sweeps(block).values()) * per
    total += int(block["forcing"]["records"]) * int(block["forcing"]["periods"])
    fp = block.get("first_passage")
    if fp:
        total += int(fp["n"]) * int(fp["max_periods"]) * (1 + len(fp["restitution"]))
    return total


def _library_objects(spec: Mapping):
    """(ForcingSpectrum or None, IceLoads or None) of one point (checks their ranges)."""
    from roll.excitation.ice import IceLoads  # noqa: PLC0415 - numpy only
    from roll.excitation.spectrum import ForcingSpectrum  # noqa: PLC0415 - scipy only

    s = spec["spectrum"]
    sea = None if s is None else ForcingSpectrum(s["name"], nu_p=s["nu_p"], sigma_f=s["sigma_f"],
                                                 gamma=s["gamma"])
    ice = None if spec["ice"] is None else IceLoads(per="period", nu=spec["nu_ref"], **spec["ice"])
    return sea, ice


def check(config: Mapping) -> None:
    """Cross-field checks before any work: every point builds its spectrum, ice loads
    and parameters (one line naming the key and the range), the chunks fit n, every
    figure names what the block computes."""
    block = config.get("random_seas")
    if not block:
        return
    physics = config["physics"]
    try:
        _library_objects({"spectrum": _spectrum(block["spectrum"]), "ice": None, "nu_ref": 1.0})
    except ParameterError as err:
        raise ParameterError(f"random_seas.spectrum.{err.key}: {err}", err.key) from None
    for name, spec in sweeps(block).items():
        for pt in spec["points"]:
            try:
                _library_objects(pt)
                roll_params(physics, model=pt["model"], e=pt["e"], nu=pt["nu_ref"])
            except ParameterError as err:
                raise ParameterError(f"random_seas.sweeps ({name}): {err}", err.key) from None
    if block["chunks"] > block["n"]:
        raise ParameterError(f"random_seas.chunks = {block['chunks']} is out of range: allowed "
                             f"[1, n = {block['n']}]", "chunks")
    all_sweeps = sweeps(block)
    for fig, entry in (block.get("figures") or {}).items():
        for sw in entry.get("sweeps") or ([entry["sweep"]] if "sweep" in entry else []):
            if sw not in all_sweeps:
                raise ParameterError(f"random_seas.figures.{fig}: sweep {sw!r} is not one of "
                                     f"{sorted(all_sweeps)}", "sweeps")
        if entry["kind"] == "convergence":
            if "sweep" not in entry or "point" not in entry or "n" not in entry:
                raise ParameterError(f"random_seas.figures.{fig}: a convergence figure needs "
                                     "sweep, point and n", "sweep")
            values = [float(v) for v in all_sweeps[entry["sweep"]]["values"]]
            if float(entry["point"]) not in values:
                raise ParameterError(f"random_seas.figures.{fig}.point = {entry['point']} is not "
                                     f"one of {values}", "point")
            n_max = max(entry["n"])
            if n_max > block["n"]:
                raise ParameterError(f"random_seas.figures.{fig}.n = {n_max} is out of range: "
                                     f"allowed [1, random_seas.n = {block['n']}]", "n")


def _default_sweeps(block: Mapping, kind: str) -> list[str]:
    names = list(sweeps(block))
    prefix = {"probability": ("sigma_",), "ice": ("ice_",), "models": ("models_",),
              "eqdamp": ("eqdamp_", "models_"), "survival": ("sigma_",)}[kind]
    return [n for n in names if n.startswith(prefix)]


def figure_inputs(config: Mapping, fig: str) -> list[str]:
    """The datasets figure ``fig`` draws."""
    block = config["random_seas"]
    entry = block["figures"][fig]
    kind = entry["kind"]
    if kind in ("forcing", "first_passage"):
        return [f"{DIR}/{kind}.nc"]
    if kind == "convergence":
        return [f"{DIR}/convergence_{fig}.nc"]
    if "sweep" in entry:
        return [f"{DIR}/{entry['sweep']}.nc"]
    names = entry.get("sweeps") or _default_sweeps(block, kind)
    return [f"{DIR}/{n}.nc" for n in names]


def _drawn(block: Mapping, entry: Mapping) -> bool:
    return entry["kind"] != "first_passage" or bool(block.get("first_passage"))


def targets(config: Mapping) -> list[str]:
    """Every figure of the block (a first-passage figure only with its block)."""
    block = config.get("random_seas")
    if not block:
        return []
    return [f"results/figures/{f}.png" for f, e in (block.get("figures") or {}).items()
            if _drawn(block, e)]


def sweep_run(block: Mapping, sweep: str) -> dict:
    """The run params of rule random_seas_sweep for ``sweep`` (plain values)."""
    all_sweeps = sweeps(block)
    if sweep not in all_sweeps:
        raise ParameterError(f"random_seas: no sweep {sweep!r}", "sweep")
    return {"sweep": sweep, **all_sweeps[sweep], **{k: block[k] for k in RUN_KEYS}}


def chunk_run(block: Mapping, sweep: str, i: int) -> dict:
    """The run params of chunk ``i`` of ``sweep`` (rule random_seas_sweep_chunk)."""
    return {**sweep_run(block, sweep), "chunk": int(i), "chunks": int(block["chunks"])}


def sweep_arguments(run: Mapping, physics: Mapping, numerics_cfg: Mapping) -> dict:
    """Keyword arguments of :func:`roll.mapping.capsize_sweep.capsize_sweep` (all but
    threads); with ``rows`` for a chunk (:func:`roll.mapping.capsize_sweep.sweep_trajectories`)."""
    from roll.mapping.capsize_sweep import SweepPoint, chunk_rows  # noqa: PLC0415

    points = []
    for pt in run["points"]:
        sea, ice = _library_objects(pt)
        points.append(SweepPoint(pt["model"], pt["e"], sea, ice, pt["nu_ref"]))
    out = {"params": roll_params(physics), "points": points, "values": list(run["values"]),
           "swept": run["swept"], "seed": int(run["seed"]), "n": int(run["n"]),
           "periods": int(run["periods"]), "numerics": numerics(numerics_cfg),
           "start": run["start"], "n_components": int(run["n_components"]),
           "level": float(run["level"])}
    if "chunk" in run:
        out["rows"] = chunk_rows(int(run["n"]), int(run["chunks"]), int(run["chunk"]))
    return out


def convergence_figures(block: Mapping) -> list[str]:
    """The ids of the block's convergence figures (each has its dataset)."""
    return [f for f, e in (block.get("figures") or {}).items() if e["kind"] == "convergence"]


def convergence_run(block: Mapping, fig: str) -> dict:
    """The run params of rule random_seas_convergence for figure ``fig``."""
    entry = block["figures"][fig]
    return {"sweep": entry["sweep"], "point": float(entry["point"]),
            "n": [int(x) for x in entry["n"]]}


def forcing_run(block: Mapping) -> dict:
    """The run params of rule random_seas_forcing."""
    return {"spectrum": _spectrum(block["spectrum"]), "seed": block["seed"],
            "n_components": block["n_components"], **dict(block["forcing"])}


def forcing_arguments(run: Mapping, numerics_cfg: Mapping) -> dict:
    """Keyword arguments of :func:`roll.mapping.capsize_sweep.forcing_sample`."""
    sea, _ = _library_objects({"spectrum": run["spectrum"], "ice": None, "nu_ref": 1.0})
    return {"spectrum": sea, "seed": int(run["seed"]), "records": int(run["records"]),
            "periods": int(run["periods"]), "numerics": numerics(numerics_cfg),
            "n_components": int(run["n_components"]), "segment_periods": int(run["segment_periods"])}


def first_passage_run(block: Mapping) -> dict:
    """The run params of rule first_passage (the block's first_passage, plain)."""
    fp = block.get("first_passage")
    if not fp:
        raise ParameterError("random_seas.first_passage: not configured", "first_passage")
    return {**dict(fp), "spectrum": _spectrum(fp["spectrum"]),
            "restitution": [float(x) for x in fp["restitution"]]}


def first_passage_arguments(run: Mapping, physics: Mapping, numerics_cfg: Mapping) -> dict:
    """Keyword arguments of roll.mapping.first_passage.first_passage_comparison (all but
    threads): physics with the run's zeta and qi, gamma = 0."""
    sea, _ = _library_objects({"spectrum": run["spectrum"], "ice": None, "nu_ref": 1.0})
    params = roll_params(physics, zeta=float(run["zeta"]), qi=float(run["qi"]), gamma=0.0,
                         nu=sea.nu_p)
    return {"params": params, "spectrum": sea, "seed": int(run["seed"]), "n": int(run["n"]),
            "max_periods": int(run["max_periods"]), "restitution": list(run["restitution"]),
            "numerics": numerics(numerics_cfg, steps_per_period=int(run["steps_per_period"])),
            "n_components": int(run["n_components"])}


def run_note(block: Mapping, numerics_cfg: Mapping, kind: str = "") -> str:
    """One RST sentence with the settings of every random-seas figure: n, exposure,
    seed, spectrum, intervals and the smallest resolved probability."""
    from roll.analysis.intervals import wilson_interval  # noqa: PLC0415 - scipy only

    sp, n = block["spectrum"], int(block["n"])
    pmin = float(wilson_interval(0, n, float(block["level"]))[1])
    f = format_number
    if kind == "forcing":
        fc = block["forcing"]
        return (f"*Settings:* {sp['name']} spectrum, ν_p = {f(sp['nu_p'])}, γ = {f(sp['gamma'])}, "
                f"σ_F = {f(sp['sigma_f'])}; {int(block['n_components'])} random-phase components; "
                f"{int(fc['records'])} records of {int(fc['periods'])} peak periods, Welch segments of "
                f"{int(fc['segment_periods'])} periods; seed {int(block['seed'])}.")
    if kind == "first_passage":
        fp = block.get("first_passage") or {}
        return (f"*Settings:* {int(fp.get('n', 0))} trajectories per case, at most "
                f"{int(fp.get('max_periods', 0))} peak periods; seed {int(fp.get('seed', 0))}.")
    return (f"*Settings:* {n} realisations per point, exposure {int(block['periods'])} peak periods "
            f"T_p = 2π/ν_p, seed {int(block['seed'])} (trajectory i: child i of the seed, the same "
            f"for every point); sea: {sp['name']}, ν_p = {f(sp['nu_p'])}, γ = {f(sp['gamma'])}, "
            f"σ_F = {f(sp['sigma_f'])} unless swept; {int(block['n_components'])} random-phase "
            f"components; starts: {block['start']}; {int(numerics_cfg['steps_per_period'])} RK4 "
            f"steps per period. Intervals: {float(block['level']):.0%} Wilson (P, survival), exact "
            f"Poisson (rate). Smallest resolved probability of every sweep: {pmin:.2g} "
            f"(the Wilson upper end at zero capsizes in {n}).")


def inputs_hash(run: Mapping, physics: Mapping, numerics_cfg: Mapping) -> dict:
    """What the stage's producing rules hash (:func:`hashed_inputs`)."""
    return hashed_inputs(run, physics, numerics_cfg)


#: Variables the figures read from a sweep.
SWEEP_NEEDED = ["capsize_probability", "capsize_probability_lower", "capsize_probability_upper",
                "capsize_rate", "survival", "capsize_time"]


def dataset_expectation(config: Mapping, path: str) -> dict:
    """What a consumer expects of ``results/random_seas/<name>.nc`` (a gathered sweep:
    its chunks' run arguments; a chunk: its own)."""
    from roll.checks import expectation  # noqa: PLC0415 - xarray only here

    block, physics, num = config["random_seas"], config["physics"], config["numerics"]
    stem = str(path).rsplit("/", 1)[-1].removesuffix(".nc")
    if stem == "forcing":
        return expectation("random_seas_forcing", inputs_hash(forcing_run(block), physics, num),
                           variables=["forcing", "welch", "target"], attrs={})
    if stem == "first_passage":
        return expectation("first_passage", inputs_hash(first_passage_run(block), physics, num),
                           attrs={})
    if stem.startswith("convergence_"):
        return expectation("random_seas_convergence",
                           inputs_hash(convergence_run(block, stem.removeprefix("convergence_")),
                                       physics, num), attrs={})
    if "/chunks/" in str(path):
        name, _, i = stem.rpartition("_c")
        return expectation("random_seas_sweep_chunk", inputs_hash(chunk_run(block, name, int(i)),
                                                            physics, num), attrs={})
    return expectation("random_seas_sweep", inputs_hash(sweep_run(block, stem), physics, num),
                       variables=SWEEP_NEEDED, attrs={})


def expectations(config: Mapping, paths) -> dict:
    """``{path: dataset_expectation}`` of the random-seas datasets among ``paths``."""
    return {str(p): dataset_expectation(config, str(p)) for p in paths
            if str(p).startswith(DIR + "/") and str(p).endswith(".nc")}
