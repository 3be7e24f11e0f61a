"""From the workflow config's ``bifurcation`` block to library calls.

The block (validated by workflow/schemas/config.schema.yaml, so every optional
key holds its default) is::

    bifurcation:
      n_ic, seed, n_samples, threads      # shared by every diagram
      classifier: {...}                   # roll.analysis.classify.ClassifySettings overrides
      diagrams:
        fig3_10: {thesis, model, e, sweep: a | nu, nu | a, start, stop, step}
      table: {n_ic, seed}                 # results/tables/regimes.csv

Pure functions, no Snakemake and no integrator imports (see :mod:`roll.pipeline`); each raises
:class:`~roll.params.ParameterError` whose message starts with the config path.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

from roll.params import ParameterError, RollParams
from roll.pipeline.common import hashed_inputs, is_thesis, numerics, roll_params

__all__ = ["diagram_params", "sweep_values", "check", "check_block", "targets",
           "sweep_params", "sweep_arguments", "claims_arguments", "run_note",
           "dataset_expectation", "expectations"]

#: Variables a diagram (roll.plots.bifurcation) and the regime table read.
SWEEP_NEEDED = ["regime", "q", "q_max", "q_min", "capsize_time", "rollover_fraction", "lyapunov"]
CLAIMS_FILE = "results/bifurcation/regime_claims.nc"
CLAIMS_NEEDED = ["regime", "period", "lyapunov", "settle_periods"]


def diagram_params(entry: Mapping, physics: Mapping) -> tuple[RollParams, str]:
    """The :class:`RollParams` of a diagram (the swept parameter at its start) and
    the name of the swept parameter."""
    sweep = entry["sweep"]
    fixed = "nu" if sweep == "a" else "a"
    if entry.get(fixed) is None:
        raise ParameterError(f"{fixed} is required when sweeping {sweep}", fixed)
    return roll_params(physics, model=entry["model"], e=entry["e"],
                       **{fixed: entry[fixed], sweep: entry["start"]}), sweep


def sweep_values(entry: Mapping) -> list[float]:
    """``start, start + step, ...`` to ``stop`` inclusive, as plain floats rounded to
    12 decimals (same rule as :func:`roll.mapping.bifurcation.sweep_values`)."""
    start, stop, step = float(entry["start"]), float(entry["stop"]), float(entry["step"])
    if not step > 0:
        raise ParameterError(f"step = {step} is out of range: allowed (0, 10]", "step")
    if stop < start:
        raise ParameterError(f"stop = {stop} must be >= start = {start}", "stop")
    m = int(math.floor((stop - start) / step + 1e-9))
    if m > 100000:
        raise ParameterError(f"step = {step} gives {m + 1} values: allowed at most 100001", "step")
    return [round(start + step * i, 12) for i in range(m + 1)]


def _settings(block: Mapping):
    from roll.analysis.classify import ClassifySettings  # noqa: PLC0415 - no numba at import time

    return ClassifySettings.from_mapping(block.get("classifier") or {})


def check_block(block: Mapping, physics: Mapping) -> None:
    """Cross-field checks of the whole ``bifurcation`` block: every diagram builds
    valid parameters at every sweep value, and the classifier settings are valid."""
    try:
        _settings(block)
    except ParameterError as err:
        raise ParameterError(f"bifurcation.classifier.{err}", err.key) from None
    for fig, entry in block["diagrams"].items():
        where = f"bifurcation.diagrams.{fig}"
        try:
            params, sweep = diagram_params(entry, physics)
            for v in sweep_values(entry):
                params.replace(**{sweep: v})
        except ParameterError as err:
            raise ParameterError(f"{where}.{err}", err.key) from None


def check(config: Mapping) -> None:
    """:func:`check_block` of the config's ``bifurcation`` block, if it has one."""
    if config.get("bifurcation"):
        check_block(config["bifurcation"], config["physics"])


def targets(config: Mapping) -> list[str]:
    """The diagram figures and, for the thesis study, the regime table (the thesis's
    regimes in words; nothing without a ``bifurcation`` block)."""
    block = config.get("bifurcation")
    if not block:
        return []
    figures = [f"results/figures/{f}.png" for f in block["diagrams"]]
    return figures + (["results/tables/regimes.csv"] if is_thesis(config) else [])


def sweep_params(fig: str, block: Mapping) -> dict:
    """The ``sweep`` params of the sweep job of diagram ``fig``, as plain values (the
    params trigger compares them between runs); :func:`sweep_arguments` reads them."""
    return {"entry": dict(block["diagrams"][fig]), "n_ic": block["n_ic"], "seed": block["seed"],
            "n_samples": block["n_samples"], "classifier": dict(block["classifier"] or {})}


def sweep_arguments(entry: Mapping, block: Mapping, physics: Mapping,
                    numerics_cfg: Mapping) -> dict:
    """Keyword arguments of :func:`roll.mapping.bifurcation.bifurcation_sweep` (all but
    ``threads``)."""
    params, sweep = diagram_params(entry, physics)
    return {
        "params": params, "parameter": sweep, "values": sweep_values(entry),
        "n_ic": int(block["n_ic"]), "seed": int(block["seed"]),
        "numerics": numerics(numerics_cfg), "settings": _settings(block),
        "n_samples": int(block["n_samples"]),
    }


def claims_arguments(block: Mapping, physics: Mapping, numerics_cfg: Mapping) -> dict:
    """Keyword arguments of :func:`roll.replication.regime_claims.check_claims` (all but ``threads``)."""
    table = block["table"]
    return {
        "physics": roll_params(physics), "n_ic": int(table["n_ic"]), "seed": int(table["seed"]),
        "numerics": numerics(numerics_cfg), "settings": _settings(block),
    }


def _fmt(x) -> str:
    """``x`` as ``%g`` (the diagram captions' number format)."""
    return f"{float(x):g}"


def run_note(entry: Mapping, block: Mapping, physics: Mapping, numerics: Mapping,
             capsize_periods: int | None = None) -> str:
    """One RST sentence with the parameters a diagram was made with (from the config);
    ``capsize_periods``: the capsize horizon of panel (c) (the basin figures')."""
    s = _settings(block)
    sweep = entry["sweep"]
    fixed = "nu" if sweep == "a" else "a"
    sym = {"a": "a", "nu": "ν"}
    return (
        f"*Parameters:* model {entry['model']}, e = {_fmt(entry['e'])}, "
        f"{sym[fixed]} = {_fmt(entry[fixed])}, {sym[sweep]} = {_fmt(entry['start'])} to "
        f"{_fmt(entry['stop'])} in steps of {_fmt(entry['step'])}; ζ̄ = {_fmt(physics['zeta'])}, "
        f"γ = {_fmt(physics['gamma'])}, q\\ :sub:`i` = {_fmt(physics['qi'])}, "
        f"C\\ :sub:`3` = {_fmt(physics['c3'])}, C\\ :sub:`5` = {_fmt(physics['c5'])}; "
        f"{int(block['n_ic'])} initial conditions per value (seeded Halton sample of the grazing "
        f"orbit, seed {int(block['seed'])}), {int(numerics['steps_per_period'])} RK4 steps per "
        f"period; adaptive settling up to {s.settle_max} periods, then {s.lyap_periods} periods "
        f"for the Lyapunov exponent (chaotic above {_fmt(s.chaos_threshold)} per period), the 0-1 "
        f"test and the last {int(block['n_samples'])} stroboscopic samples (and as many periods "
        f"of extremes) shown"
        + (f"; capsize horizon of panel (c): {int(capsize_periods)} forcing periods, as in the "
           "basin figures." if capsize_periods is not None else ".")
    )


def dataset_expectation(config: Mapping, path: str) -> dict:
    """What a consumer expects of the bifurcation-stage dataset ``path``
    (``results/bifurcation/<fig>.nc`` or the regime claims): the
    :func:`roll.checks.expectation` of the run arguments its producing rule hashes
    (``bifurcation_sweep``: the sweep params, physics and numerics; ``regime_claims``:
    the table and classifier blocks, physics and numerics), with the diagram's model,
    e, fixed parameter and swept parameter as attributes."""
    from roll.checks import expectation, expected_attrs  # noqa: PLC0415 - xarray only here

    block, physics, num = config["bifurcation"], config["physics"], config["numerics"]
    if str(path) == CLAIMS_FILE:
        inputs = hashed_inputs({"table": dict(block["table"]),
                                "classifier": dict(block["classifier"] or {})}, physics, num)
        return expectation("regime_claims", inputs, variables=CLAIMS_NEEDED)
    fig = Path(path).stem
    if fig not in block["diagrams"]:
        raise ParameterError(f"{path}: no diagram {fig!r} in bifurcation.diagrams", "diagrams")
    sweep = sweep_params(fig, block)
    inputs = hashed_inputs(sweep, physics, num)
    entry = sweep["entry"]
    fixed = "nu" if entry["sweep"] == "a" else "a"
    attrs = {**expected_attrs(inputs), "model": entry["model"], "e": entry["e"],
             fixed: entry[fixed], "sweep_parameter": entry["sweep"],
             "n_ic": block["n_ic"], "seed": block["seed"], "n_samples": block["n_samples"]}
    return expectation("bifurcation_sweep", inputs, attrs=attrs, variables=SWEEP_NEEDED)


def expectations(config: Mapping, paths) -> dict:
    """``{path: dataset_expectation}`` of those of ``paths`` that this stage makes
    (``results/bifurcation/*.nc``; others are left out): the ``expect`` param of a
    rule reading them."""
    return {str(p): dataset_expectation(config, str(p)) for p in paths
            if str(p).startswith("results/bifurcation/") and str(p).endswith(".nc")}
