"""Reproducible search for an initial condition that shows a named regime.

The thesis gives no initial conditions for its Chapter 3 response records
(Figs. 3.5-3.8, 3.11-3.14, 3.17-3.20); it names the regime each panel shows
("(d) a = 0.094 (Period four)").  :func:`search_initial_condition` picks one by a
documented rule that anyone can rerun:

1. candidates: the seeded, space-filling sample of the grazing-orbit domain
   H <= H_g of :func:`roll.mapping.sampling.grazing_sample` (the same sample
   the bifurcation diagrams use), in sample order;
2. every candidate is classified by :func:`roll.analysis.classify.classify_batch`
   (adaptive settling, period test, Lyapunov exponent, 0-1 test);
3. the chosen candidate is the **first** one, in sample order, whose regime
   matches the target (:func:`roll.analysis.regimes.regime_matches`: the regime name,
   and the period k and impacts per k periods where the target states them);
4. if none matches, the search says so (``found = 0``) and the first bounded
   candidate (not rollover, not unresolved) is shown instead - never a forced one;
   if every candidate capsizes, the first candidate.

The dataset keeps every candidate's classification, so the choice can be checked
and the regimes that do occur at that (model, nu, a, e) are on record.
:func:`panel_dataset` then records the chosen initial condition's settled window
(:func:`roll.mapping.records.settled_record`: the record starts at the classifier's
settling time, from the state its final run began at, on the absolute time axis).
"""
from __future__ import annotations

import json
from collections.abc import Mapping

import numpy as np
import xarray as xr

from roll.analysis.classify import ClassifySettings, classify_batch
from roll.analysis.regimes import REGIMES, check_target, describe_regime, regime_matches, target_text
from roll.io import flag_attrs, var_attrs, write_csv
from roll.mapping.records import settled_record
from roll.mapping.sampling import grazing_sample
from roll.params import Numerics, ParameterError, RollParams, check_periods

__all__ = ["search_initial_condition", "search_arguments", "panel_dataset", "panel_arguments",
           "search_table", "write_search_table", "TABLE_COLUMNS"]


def search_arguments(case: Mapping) -> dict:
    """Keyword arguments of :func:`search_initial_condition` for a searched case of
    :func:`roll.pipeline.responses.figure_cases` (``params``, ``target``, ``n_ic``, ``seed``,
    ``numerics``, ``settings``); every value is range-checked, errors name the key."""
    params = RollParams(**{k: case[k] for k in RollParams.field_names()})
    target = check_target(case["search"])
    n_ic = check_periods("panel_search.n_ic", case["search_n_ic"], 1, 100000)
    seed = case["search_seed"]
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**32:
        raise ParameterError(f"panel_search.seed = {seed!r} is out of range: allowed "
                             "integers [0, 2**32)", "seed")
    try:
        settings = ClassifySettings.from_mapping(case.get("classifier") or {})
    except ParameterError as err:
        raise ParameterError(f"panel_search.classifier: {err}") from None
    numerics = Numerics(case["steps_per_period"], case["max_events_per_step"])
    return {"params": params, "target": target, "n_ic": n_ic, "seed": seed,
            "numerics": numerics, "settings": settings}


def search_initial_condition(params: RollParams, target: Mapping, n_ic: int = 48, seed: int = 0,
                             numerics: Numerics = Numerics(),
                             settings: ClassifySettings = ClassifySettings(),
                             threads: int = 1) -> xr.Dataset:
    """Classify the grazing-orbit sample at ``params`` and pick the initial
    condition shown for ``target`` (module docstring).

    Returns a dataset with dimension ``candidate`` (every candidate's z0, z0',
    regime, period, impacts per cycle, exponent, 0-1 statistic, settling periods
    and whether it matches) and attributes ``found`` (1/0), ``chosen`` (index),
    ``z0``, ``dz0``, ``settle_periods`` of the chosen one, ``chosen_regime`` and
    ``target_*``.
    """
    t = check_target(target)
    n_ic = check_periods("n_ic", n_ic, 1, 100000)
    z0, dz0 = grazing_sample(params, n_ic, seed)
    r = classify_batch(params, z0 + params.qi, dz0, numerics, settings, threads, n_samples=1)
    match = np.array([regime_matches(t, int(r.regime[i]), int(r.period[i]),
                                     int(r.impacts_per_cycle[i])) for i in range(n_ic)])
    bounded = np.array([REGIMES[g] not in ("rollover", "unresolved") for g in r.regime])
    if match.any():
        chosen, rule = int(np.argmax(match)), "first candidate with the target regime"
    elif bounded.any():
        chosen, rule = int(np.argmax(bounded)), "target not found: first bounded candidate"
    else:
        chosen, rule = 0, "target not found and every candidate capsizes: first candidate"
    n_reg = len(REGIMES)
    data = {
        "regime": ("candidate", r.regime.astype(np.int8), var_attrs(
            "1", "response regime", **flag_attrs(range(n_reg), REGIMES))),
        "period": ("candidate", r.period.astype(np.int16), var_attrs(
            "1", "period k in forcing periods (0: not periodic)")),
        "impacts_per_cycle": ("candidate", r.impacts_per_cycle.astype(np.int32), var_attrs(
            "1", "impacts per k forcing periods (-1: not periodic)")),
        "lyapunov": ("candidate", r.lyapunov, var_attrs(
            "1", "largest Lyapunov exponent per forcing period")),
        "zero_one": ("candidate", r.zero_one, var_attrs("1", "0-1 test for chaos K")),
        "settle_periods": ("candidate", r.settle_periods.astype(np.int32), var_attrs(
            "1", "forcing periods from the initial condition to the final run")),
        "matches": ("candidate", match.astype(np.int8), var_attrs(
            "1", "regime matches the target", **flag_attrs([0, 1], ["no", "yes"]))),
    }
    coords = {
        "candidate": ("candidate", np.arange(n_ic, dtype=np.int32),
                      var_attrs("1", "candidate index (grazing-orbit sample order)")),
        "z0": ("candidate", z0, var_attrs("1", "initial Zhuravlev coordinate z0 = q0 - q_i")),
        "dz0": ("candidate", dz0, var_attrs("1", "initial roll rate z0' = q0'")),
    }
    attrs = dict(params.as_dict())
    attrs.update(
        target_regime=t["regime"], target_period=t["period"],
        target_impacts_per_cycle=t["impacts_per_cycle"], target_text=target_text(t),
        found=int(match.any()), n_found=int(match.sum()), chosen=chosen, selection_rule=rule,
        z0=float(z0[chosen]), dz0=float(dz0[chosen]),
        settle_periods=int(r.settle_periods[chosen]),
        chosen_regime=describe_regime(r.regime[chosen], r.period[chosen],
                                      r.impacts_per_cycle[chosen]),
        n_ic=int(n_ic), seed=int(seed), classifier=json.dumps(settings.as_dict()),
        steps_per_period=numerics.steps_per_period,
        max_events_per_step=numerics.max_events_per_step,
        title=f"initial-condition search for {target_text(t)}, model {params.model}",
    )
    return xr.Dataset(data, coords=coords, attrs=attrs)


def panel_dataset(params: RollParams, search: xr.Dataset, periods: int,
                  numerics: Numerics = Numerics()) -> xr.Dataset:
    """The record drawn for a searched panel: :func:`roll.mapping.records.settled_record`
    of the chosen initial condition with the search's classifier settings (the
    classification of one trajectory does not depend on the batch it ran in, so it
    is the search's own: checked), with the search outcome in its attributes.
    Raises ``ValueError`` if the regime or settling time differs from the search's."""
    periods = check_periods("periods", periods, 1)
    z0, dz0 = float(search.attrs["z0"]), float(search.attrs["dz0"])
    settings = ClassifySettings.from_mapping(json.loads(search.attrs["classifier"]))
    ds = settled_record(params, params.qi + z0, dz0, periods, numerics, settings)
    i = int(search.attrs["chosen"])
    seen = (int(search["regime"].values[i]), int(search["settle_periods"].values[i]))
    if (int(ds.attrs["regime_code"]), int(ds.attrs["settle_periods"])) != seen:
        raise ValueError(f"the record's classification {ds.attrs['regime']!r} after "
                         f"{ds.attrs['settle_periods']} periods is not the search's "
                         f"(regime {seen[0]} after {seen[1]} periods)")
    ds.attrs.update(
        search_found=int(search.attrs["found"]), search_chosen=i,
        search_n_ic=int(search.attrs["n_ic"]), search_seed=int(search.attrs["seed"]),
        search_target=str(search.attrs["target_text"]),
        search_regime=str(search.attrs["chosen_regime"]),
        search_rule=str(search.attrs["selection_rule"]),
        title=f"settled roll record, model {params.model}, initial condition from a regime search",
    )
    return ds


def panel_arguments(case: Mapping) -> dict:
    """Keyword arguments of :func:`panel_dataset` (all but ``search``) for a
    searched case: ``params``, ``periods``, ``numerics``, range-checked."""
    params = RollParams(**{k: case[k] for k in RollParams.field_names()})
    return {"params": params, "periods": check_periods("periods", case["periods"], 1),
            "numerics": Numerics(case["steps_per_period"], case["max_events_per_step"])}


#: Columns of results/tables/panel_search.csv.
TABLE_COLUMNS = ("model", "e", "nu", "a", "target", "found", "candidates", "n_found",
                 "chosen", "z0", "dz0", "settle_periods", "regime_shown", "regimes_in_sample",
                 "seed")


def search_table(datasets) -> list[dict]:
    """One row per search dataset: the target, whether it was found, the initial
    condition chosen and the count of every regime among the candidates."""
    rows = []
    for ds in datasets:
        a = ds.attrs
        counts: dict[str, int] = {}
        for r, k, i in zip(ds["regime"].values, ds["period"].values,
                           ds["impacts_per_cycle"].values):
            d = describe_regime(r, k, i)
            counts[d] = counts.get(d, 0) + 1
        rows.append({
            "model": a["model"], "e": a["e"], "nu": a["nu"], "a": a["a"],
            "target": a["target_text"], "found": "yes" if int(a["found"]) else "no",
            "candidates": int(a["n_ic"]), "n_found": int(a["n_found"]),
            "chosen": int(a["chosen"]), "z0": f"{float(a['z0']):.6g}",
            "dz0": f"{float(a['dz0']):.6g}", "settle_periods": int(a["settle_periods"]),
            "regime_shown": a["chosen_regime"],
            "regimes_in_sample": "; ".join(f"{k}: {v}" for k, v in
                                           sorted(counts.items(), key=lambda kv: -kv[1])),
            "seed": int(a["seed"]),
        })
    rows.sort(key=lambda r: (r["model"], float(r["e"]), float(r["nu"]), float(r["a"])))
    return rows


def write_search_table(rows: list[dict], path):
    """Write :func:`search_table` rows as CSV (columns :data:`TABLE_COLUMNS`) atomically."""
    return write_csv(path, rows, TABLE_COLUMNS)
