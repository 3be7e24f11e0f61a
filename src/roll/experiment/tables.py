"""The three tables of chapter 5 (results/tables/experiment_*.csv).

:func:`identification_table` sets every identified quantity (eqs. 5.1-5.9, 5.19-5.23,
:mod:`roll.experiment.theory`) beside the thesis's printed value;
:func:`predictions_table` lists the maximum positive roll and the % reduction of each
prediction run beside the thesis's reported values (Sec. 5.4), each reading of the
model in its own columns (errata 24, 32); :func:`sensitivity_table`
flattens :func:`roll.experiment.study.excitation_sensitivity`.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
import xarray as xr

from roll.experiment.model import ExperimentParams
from roll.experiment.records import free_decay_identification
from roll.experiment.model import DEFAULT_READING
from roll.experiment.study import free_decay
from roll.experiment.theory import (
    THESIS_INPUTS,
    THESIS_PREDICTIONS,
    THESIS_VALUES,
    inertia_jg,
    longitudinal_centre,
    mean_period,
    metacentric_height,
    natural_frequency,
    pendulum_dg,
    restitution_speed,
    restoring_from_roots,
    restoring_roots,
    sloshing_frequency,
    undamped_frequency,
)
from roll.integrate.kernel import STATUS_MEANINGS

__all__ = ["READING_COLUMNS", "identification_table", "predictions_table", "sensitivity_table"]


def identification_table(inputs: Mapping | None = None, thesis: Mapping | None = None,
                         decay: Mapping | None = None) -> pd.DataFrame:
    """Every identified quantity of chapter 5: thesis value beside the computed one.

    ``decay`` is the free-decay identification of the *predicted* record (the
    thesis's Fig. 5.28 record is not available); if None it is computed here
    from a linear free decay (eq. 5.18) with the thesis's zeta and omega_n.
    Columns: quantity, symbol, equation, inputs, thesis, computed, alternative,
    units, note.  Values are in the units of column ``units``.
    """
    x = dict(THESIS_INPUTS, **(inputs or {}))
    th = dict(THESIS_VALUES, **(thesis or {}))
    rows = []

    def row(quantity, symbol, eq, inp, thesis_v, computed, alt, units, note=""):
        rows.append({"quantity": quantity, "symbol": symbol, "equation": eq, "inputs": inp,
                     "thesis": thesis_v, "computed": computed, "alternative": alt,
                     "units": units, "note": note})

    gm = metacentric_height(x["w"], x["d"], x["phi_heel_deg"], x["W"])
    row("metacentric height", "GM", "5.1", f"w={x['w']} N, d={x['d']*1e3:g} mm, "
        f"phi={x['phi_heel_deg']:g} deg, W={x['W']} N", th["GM"] * 1e3, gm * 1e3, np.nan, "mm")
    T = mean_period(x["roll_timings"], x["roll_cycles"])
    row("roll period", "T", "5.2", f"{x['roll_timings']} s / {x['roll_cycles']} cycles",
        th["T_roll"], T, np.nan, "s")
    wn = natural_frequency(T)
    row("natural frequency (roll period)", "omega_n", "5.2", "2 pi / T", th["omega_n_roll"], wn,
        natural_frequency(th["T_roll"]), "rad/s", "alternative: from the rounded T = 1.3 s")
    jg = inertia_jg(x["W"], th["GM"], th["omega_n_roll"], x["added_inertia"])
    row("mass moment of inertia", "J_G", "5.3", "W, GM = 7.7 mm, omega_n = 4.83 rad/s, J_A = 0.2 J_G",
        th["J_G"], jg, inertia_jg(x["W"], gm, wn, x["added_inertia"]), "kg m^2",
        "alternative: unrounded GM and omega_n")
    TD = mean_period(x["pendulum_timings"], x["pendulum_cycles"])
    row("pendulum period", "T_D", "5.4-5.6", f"{x['pendulum_timings']} s / "
        f"{x['pendulum_cycles']} cycles", th["T_pendulum"], TD,
        mean_period(x["pendulum_timings"], 5), "s",
        "text says five and four oscillations; four gives 0.8 s (alternative: five), errata 23")
    wD = natural_frequency(th["T_pendulum"])
    row("pendulum frequency", "omega_nD", "5.6", "2 pi / T_D, T_D = 0.8 s", th["omega_nD"], wD,
        natural_frequency(TD), "rad/s", "alternative: from the unrounded T_D")
    dg, dg2 = pendulum_dg(wD, th["J_G"], x["W"])
    row("distance D to G", "DG", "5.7", "omega_nD = 7.854 rad/s, J_G = 0.00237 kg m^2",
        th["DG"] * 1e3, dg * 1e3, dg2 * 1e3, "mm", "smaller root (alternative: larger root)")
    row("height of G above keel", "KG", "KD - DG", f"KD = {x['KD']*1e3:g} mm", th["KG"] * 1e3,
        (x["KD"] - dg) * 1e3, np.nan, "mm")
    xg = longitudinal_centre(x["p_scale"], x["l_support"], x["W"])
    row("longitudinal centre of gravity", "x", "5.8", f"p={x['p_scale']} N, "
        f"l={x['l_support']*1e3:g} mm", th["x_G"] * 1e3, xg * 1e3, np.nan, "mm")
    L_in = x["tank_length"] - 2.0 * x["tank_wall"]
    w1 = sloshing_frequency(x["tank_length"], x["water_depth"], 1, form="thesis")
    row("first sloshing frequency", "omega_1", "5.9", f"L = {x['tank_length']} m, "
        f"H = {x['water_depth']} m, k = 2 m pi / L", th["omega_slosh"], w1,
        sloshing_frequency(L_in, x["water_depth"], 1, form="thesis"), "rad/s",
        "alternative: inside length 2.9865 m")
    row("first sloshing frequency, standing wave", "omega_1", "5.9 (k = m pi / L)",
        f"L = {x['tank_length']} m, H = {x['water_depth']} m", np.nan,
        sloshing_frequency(x["tank_length"], x["water_depth"], 1, form="standing"),
        sloshing_frequency(L_in, x["water_depth"], 1, form="standing"), "rad/s",
        "k = m pi / L; 4.4 rad/s is the m = 2 standing mode, errata 25")
    if decay is None:
        rec = free_decay(ExperimentParams(omega_n=x["omega_n_decay"], zeta=x["zeta_decay"], a=0.0,
                                          n_eff=0.0, c3=0.0, c5=0.0), x["phi0_decay_deg"])
        decay = free_decay_identification(rec["t"].values, np.radians(rec["phi"].values),
                                          np.radians(rec["dphi"].values))
    row("linear damping ratio", "zeta", "5.19", "two successive peaks of the predicted linear "
        "free decay (eq. 5.18) from 10 deg", th["zeta"], decay["zeta_5_19"], decay["zeta_exact"],
        "1", "eq. 5.19 is the small-damping form; alternative: delta/sqrt(4 pi^2 + delta^2)")
    row("undamped natural frequency", "omega_n", "5.20-5.21", "T_nd of the same record",
        th["omega_n"], decay["omega_n_5_21"],
        undamped_frequency(decay["omega_nd"], decay["zeta_exact"]), "rad/s",
        "alternative: with the exact zeta")
    c3, c5 = restoring_from_roots(x["omega_n_decay"], x["phi_capsize_deg"], x["phi_root2_deg"])
    wn_fit = math.sqrt(th["C3"] / -((1 / math.radians(x["phi_capsize_deg"]) ** 2)
                                   + 1 / math.radians(x["phi_root2_deg"]) ** 2))
    row("cubic restoring coefficient", "C3", "5.22", "roots 82 deg and 180 deg, omega_n = 4.2 rad/s",
        th["C3"], c3, np.nan, "s^-2",
        f"the printed C3 needs omega_n = {wn_fit:.4f} rad/s; with 4.83 rad/s: "
        f"{restoring_from_roots(4.83, 82, 180)[0]:.3f}")
    r1, r2 = restoring_roots(x["omega_n_decay"], th["C3"], th["C5"])
    row("quintic restoring coefficient", "C5", "5.22", "roots 82 deg and 180 deg, omega_n = 4.2 rad/s",
        th["C5"], c5, np.nan, "s^-2",
        f"the printed C3, C5 put the roots at {r1:.2f} and {r2:.2f} deg")
    row("impact speed at which eq. 5.23 gives e = 0.73", "|phi'_-|", "5.23",
        f"c1 = {x['c1']}, c2 = {x['c2']}, phi' in rad/s", np.nan,
        restitution_speed(x["e_mean"], x["c1"], x["c2"]), np.nan, "rad/s",
        "errata 30")
    return pd.DataFrame(rows)


def sensitivity_table(ds: xr.Dataset) -> pd.DataFrame:
    """:func:`excitation_sensitivity` as one row per (law, barrier, scale)."""
    rows = []
    for i, law in enumerate(ds["law"].values):
        for j, b in enumerate(ds["barrier"].values):
            for k, s in enumerate(ds["scale"].values):
                rows.append({"motor_speed_rad_s": ds.attrs["motor_speed"], "restitution": str(law),
                             "barrier_deg": float(b), "scale": float(s),
                             "eta_m": float(s) * ds.attrs["eta"],
                             "max_pos_deg": float(ds["phi_max"].values[i, j, k]),
                             "reduction_pct": float(ds["reduction"].values[i, j, k]),
                             "status": STATUS_MEANINGS[int(ds["status"].values[i, j, k])]})
    return pd.DataFrame(rows)


def _thesis_row(motor_speed, barrier, thesis):
    ref = thesis.get(float(motor_speed)) if thesis else None
    if ref is None:
        return math.nan, math.nan
    free = ref["free_span_deg"][1]
    if barrier is None or not math.isfinite(barrier):
        return free, math.nan
    v = ref["max_pos_deg"].get(float(barrier), math.nan)
    return v, 100.0 * (free - v) / free if math.isfinite(v) else math.nan


#: Columns of a prediction row that each further reading repeats, suffixed ``_<reading>``.
READING_COLUMNS = ("max_pos_deg", "min_deg", "reduction_pct", "impacts_per_period", "status")


def predictions_table(datasets: Sequence[xr.Dataset],
                      thesis: Mapping | None = THESIS_PREDICTIONS) -> pd.DataFrame:
    """One row per (motor speed, barrier, restitution law) of the prediction
    datasets, with the thesis's reported maximum positive roll and the % reduction
    it implies (relative to the reported free maximum 58 deg) where it prints one.

    The rows are those of the first dataset's reading (attribute ``reading``,
    :data:`roll.experiment.study.DEFAULT_READING` if absent); the datasets of every
    other reading add the columns :data:`READING_COLUMNS` suffixed ``_<reading>`` on
    the same rows (empty where that reading has no such run), so that a row sets
    the readings side by side."""
    rows = {}
    base = None
    extra = []
    for ds in datasets:
        reading = ds.attrs.get("reading", DEFAULT_READING)
        base = reading if base is None else base
        if reading != base and reading not in extra:
            extra.append(reading)
        for i in range(ds.sizes["case"]):
            b = float(ds["barrier"].values[i])
            key = (float(ds.attrs["motor_speed"]), "nan" if math.isnan(b) else b,
                   ds.attrs["law"])
            values = {
                "max_pos_deg": float(ds["phi_max"].values[i]),
                "min_deg": float(ds["phi_min"].values[i]),
                "reduction_pct": float(ds["reduction"].values[i]),
                "impacts_per_period": float(ds["impacts_per_period"].values[i]),
                "stuck_time_s": float(ds["stuck_time"].values[i]),
                "status": STATUS_MEANINGS[int(ds["status"].values[i])],
            }
            if reading == base:
                tv, tr = _thesis_row(ds.attrs["motor_speed"], b, thesis)
                rows.setdefault(key, {}).update({
                    "motor_speed_rad_s": ds.attrs["motor_speed"],
                    "wave_frequency_rad_s": ds.attrs["wave_frequency"],
                    "barrier_deg": b,
                    "restitution": ds.attrs["law"],
                    "max_pos_deg": values["max_pos_deg"],
                    "min_deg": values["min_deg"],
                    "reduction_pct": values["reduction_pct"],
                    "thesis_max_pos_deg": tv,
                    "thesis_reduction_pct": tr,
                    "impacts_per_period": values["impacts_per_period"],
                    "stuck_time_s": values["stuck_time_s"],
                    "status": values["status"],
                })
            else:
                rows.setdefault(key, {}).update(
                    {f"{c}_{reading}": values[c] for c in READING_COLUMNS})
    missing = [k for k, r in rows.items() if "motor_speed_rad_s" not in r]
    if missing:
        raise ValueError(f"the runs {missing} (motor speed, barrier, law) of the readings "
                         f"{extra} have no run of the reading {base!r} to stand beside")
    df = pd.DataFrame(list(rows.values()))
    order = [c for c in df.columns if not any(c.endswith(f"_{r}") for r in extra)]
    order += [f"{c}_{r}" for r in extra for c in READING_COLUMNS if f"{c}_{r}" in df.columns]
    df = df[order]
    return df.sort_values(["motor_speed_rad_s", "restitution", "barrier_deg"],
                          na_position="first", kind="stable").reset_index(drop=True)
