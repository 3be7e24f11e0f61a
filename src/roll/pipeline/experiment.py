"""The config-to-library layer of the experiment stage (thesis chapter 5).

From the workflow config's ``experiment`` block (after schema validation) to the
library: :func:`check` (cross-field checks a schema cannot express, errors naming the
config key), :func:`targets` (the stage's final files), the prediction runs
(:func:`response_file`, :func:`all_response_files`), the runs and datasets a figure
draws (:func:`figure_responses`, :func:`figure_inputs`) and the run note of the
captions (:func:`run_note`).

No plotting imports.  :func:`check_block` builds the model's parameters and waves
(:mod:`roll.experiment.study`) to validate them, so the kernel module is imported
too; no script imports this module, so no rule's code inputs grow by it.
"""
from __future__ import annotations

from collections.abc import Mapping

from roll.experiment.model import LAWS
from roll.experiment.study import model_params, wave_excitation
from roll.params import ParameterError

__all__ = [
    "dataset_expectation",
    "expectations",
    "LAW_NAMES",
    "figure_responses",
    "check",
    "check_block",
    "response_file",
    "targets",
    "all_response_files",
    "figure_inputs",
    "run_note",
]

#: The restitution laws every motor speed is predicted with: all of them.
LAW_NAMES = LAWS
#: Figure kinds drawn from one prediction run (one motor speed and law).
_SINGLE_RUN_KINDS = ("time_history", "fft", "phase", "morlet", "sticking")


def figure_responses(entry: Mapping) -> list[tuple[float, str]]:
    """The (motor speed, restitution law) prediction runs a figure entry draws."""
    kind = entry["kind"]
    if kind in _SINGLE_RUN_KINDS:
        return [(float(entry["motor_speed"]), entry.get("law", "constant"))]
    if kind == "reduction":
        return [(float(m), law) for m in entry["motor_speeds"]
                for law in entry.get("laws", LAW_NAMES)]
    if kind == "restitution":
        return [(float(m), "velocity") for m in entry["motor_speeds"]]
    return []


def check(config: Mapping) -> None:
    """:func:`check_block` of the config's ``experiment`` block, if it has one."""
    if config.get("experiment"):
        check_block(config["experiment"])


def check_block(cfg: Mapping) -> None:
    """Cross-field checks of the (schema-validated) ``experiment`` block that a JSON
    schema cannot express; raises :class:`ParameterError` whose message starts with
    the config path of the offending key."""
    def fail(where, err):
        raise ParameterError(f"experiment.{where}: {err}", key=f"experiment.{where}") from None

    for block in ("calibration", "simulation", "sensitivity"):
        b = cfg[block]
        if "periods" in b and not 0 <= b["transient"] < b["periods"]:
            fail(f"{block}.transient", f"transient = {b['transient']} is out of range: allowed "
                 f"[0, periods = {b['periods']})")
    try:
        model_params(cfg["model"])
    except ParameterError as err:
        fail("model", err)
    for i, b in enumerate(cfg["barriers_deg"]):
        try:
            model_params(cfg["model"], b)
        except ParameterError as err:
            fail(f"barriers_deg[{i}]", err)
    try:
        wave_excitation(cfg["excitation"], cfg["calibration"]["motor_speed"], 0.0)
    except ParameterError as err:
        fail("excitation", err)
    lo, hi = cfg["calibration"]["span_deg"]
    if not lo < hi:
        fail("calibration.span_deg", f"span_deg = {[lo, hi]} must be [min, max] with min < max")
    speeds = [float(m) for m in cfg["motor_speeds"]]
    barriers = [float(b) for b in cfg["barriers_deg"]]
    for fig, entry in cfg["figures"].items():
        where = f"figures.{fig}"
        if entry["kind"] in _SINGLE_RUN_KINDS and entry.get("motor_speed") is None:
            fail(f"{where}.motor_speed", f"kind {entry['kind']} needs a motor_speed")
        for m, _ in figure_responses(entry):
            if m not in speeds:
                fail(f"{where}.motor_speed", f"motor speed {m:g} rad/s is not among "
                     f"experiment.motor_speeds = {speeds}")
        for b in list(entry.get("barriers") or []) + (
                [entry["barrier_deg"]] if entry["kind"] == "sticking" else []):
            if float(b) not in barriers:
                fail(f"{where}.barriers", f"barrier {b:g} deg is not among "
                     f"experiment.barriers_deg = {barriers}")


def response_file(motor_speed: float, law: str) -> str:
    """Workflow path of the prediction run of one motor speed and restitution law."""
    return f"results/experiment/response_N{float(motor_speed):g}_{law}.nc"


def targets(config: Mapping) -> list[str]:
    """Figures and tables of the chapter-5 study (none without an ``experiment`` block)."""
    cfg = config.get("experiment")
    if not cfg:
        return []
    return ([f"results/figures/{f}.png" for f in cfg["figures"]]
            + ["results/tables/experiment_identification.csv",
               "results/tables/experiment_predictions.csv",
               "results/tables/experiment_sensitivity.csv"])


def all_response_files(cfg: Mapping | None) -> list[str]:
    """Every prediction run: each motor speed with each restitution law."""
    return [response_file(m, law) for m in (cfg or {}).get("motor_speeds", [])
            for law in LAW_NAMES]


def figure_inputs(cfg: Mapping, fig: str) -> dict[str, list[str]]:
    """Named workflow inputs of a figure: its prediction runs, sensitivity, free decay."""
    entry = cfg["figures"][fig]
    kind = entry["kind"]
    return {
        "responses": [response_file(m, law) for m, law in figure_responses(entry)],
        "sensitivity": ["results/experiment/sensitivity.nc"] if kind == "reduction" else [],
        "free_decay": ["results/experiment/free_decay.nc"] if kind == "free_decay" else [],
    }


def run_note(cfg: Mapping) -> str:
    """The caption sentence (RST) with the settings of the prediction runs, from the
    ``experiment`` block of the config (the same for every figure of the stage)."""
    sim, cal, m = cfg["simulation"], cfg["calibration"], cfg["model"]
    return (f"*Run:* eq. 5.12 / 5.17 ({m['formulation']} form) with ζ = {m['zeta']:g}, "
            f"ω\\ :sub:`n` = {m['omega_n']:g} rad/s, a = {m['a']:g}, N\\ :sub:`eff` = "
            f"{m['n_eff']:g} s\\ :sup:`-2`, C\\ :sub:`3` = {m['c3']:g}, C\\ :sub:`5` = "
            f"{m['c5']:g} s\\ :sup:`-2`, e = {m['e']:g} (or eq. 5.23 with c\\ :sub:`1` = "
            f"{m['c1']:g}, c\\ :sub:`2` = {m['c2']:g}); wave amplitude calibrated at "
            f"N\\ :sub:`m` = {cal['motor_speed']:g} rad/s to the span {cal['span_deg'][0]:g} "
            f"to {cal['span_deg'][1]:g} deg; {sim['periods']} principal wave periods from rest "
            f"(waves built up over {cfg['excitation']['ramp_periods']:g}), the first "
            f"{sim['transient']} discarded, {sim['steps_per_period']} RK4 steps per period.")


def dataset_expectation(config: Mapping, path: str) -> dict:
    """What a consumer expects of the chapter-5 dataset ``path`` (calibration, a
    prediction run ``response_N<motor>_<law>.nc``, sensitivity, free decay): the
    :func:`roll.checks.expectation` of the run arguments its producing rule writes.
    The prediction and sensitivity runs also hash the calibrated wave amplitude
    ``eta``, which only the calibration dataset knows: their other run arguments are
    compared one by one (``unknown=["eta"]``)."""
    from pathlib import Path  # noqa: PLC0415

    from roll.checks import expectation  # noqa: PLC0415 - xarray only here

    cfg = config["experiment"]
    base = {k: cfg[k] for k in ("model", "excitation", "simulation")}
    stem = Path(path).stem
    if stem == "calibration":
        return expectation("experiment_calibration", {**base, "calibration": cfg["calibration"]},
                           attrs={}, variables=["eta"])
    if stem == "free_decay":
        return expectation("experiment_free_decay",
                           {"model": cfg["model"], "free_decay": cfg["free_decay"]}, attrs={},
                           variables=["t", "phi_linear", "phi_full"])
    barriers = cfg.get("barriers_deg", [])
    if stem == "sensitivity":
        return expectation("experiment_sensitivity",
                           {**base, "sensitivity": cfg["sensitivity"], "barriers": barriers,
                            "eta": None}, attrs={}, unknown=["eta"], variables=["reduction"])
    runs = {Path(response_file(m, law)).stem: (f"{float(m):g}", law)
            for m in cfg.get("motor_speeds", []) for law in LAW_NAMES}
    if stem not in runs:
        raise ParameterError(f"{path}: not a dataset of the experiment stage (motor speeds "
                             f"{cfg.get('motor_speeds')}, laws {list(LAW_NAMES)})", "motor_speeds")
    motor, law = runs[stem]
    return expectation("experiment_response", {**base, "barriers": barriers, "eta": None,
                                               "motor": motor, "law": law},
                       attrs={"motor_speed": float(motor), "law": law,
                              "periods": cfg["simulation"]["periods"],
                              "steps_per_period": cfg["simulation"]["steps_per_period"]},
                       unknown=["eta"], variables=["t", "phi", "phi_max", "reduction"])


def expectations(config: Mapping, paths) -> dict:
    """``{path: dataset_expectation}`` of those of ``paths`` that this stage makes
    (``results/experiment/*.nc``; others are left out): the ``expect`` param of a
    rule reading them."""
    return {str(p): dataset_expectation(config, str(p)) for p in paths
            if str(p).startswith("results/experiment/") and str(p).endswith(".nc")}
