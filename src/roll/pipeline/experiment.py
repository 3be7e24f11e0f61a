"""The config-to-library layer of the experiment stage (thesis chapter 5).

From the workflow config's ``experiment`` block (after schema validation) to the
library: :func:`check` (cross-field checks a schema cannot express, errors naming the
config key), :func:`targets` (the stage's final files), the prediction runs
(:func:`response_file`, :func:`all_response_files`), the readings of the model run
beside the identified one (:func:`reading_names`, :func:`reading_model`,
:func:`reading_labels`; errata 24 and 32), the runs and datasets a figure draws
(:func:`figure_responses`, :func:`figure_inputs`) and the run note of the captions
(:func:`run_note`).

A reading is a named set of ``model`` keys (``experiment.readings``) with its own
calibration and prediction runs under ``results/experiment/readings/<name>/``; the
identified model (:data:`DEFAULT_READING`) keeps the paths ``results/experiment/*.nc``.

No plotting imports.  :func:`check_block` builds the model's parameters and waves
(:mod:`roll.experiment.study`) to validate them, so the kernel module is imported
too; no script imports this module, so no rule's code inputs grow by it.
"""
from __future__ import annotations

from collections.abc import Mapping

from roll.experiment.model import DEFAULT_READING, LAWS
from roll.experiment.study import model_params, wave_excitation
from roll.params import ParameterError

__all__ = [
    "dataset_expectation",
    "expectations",
    "LAW_NAMES",
    "DEFAULT_READING",
    "reading_names",
    "reading_model",
    "reading_labels",
    "calibration_file",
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


#: Model keys a reading may set, as the symbols of the legends (math text).
_READING_SYMBOLS = {"omega_n": r"$\omega_n$", "zeta": r"$\zeta$", "a": "$a$",
                    "n_eff": r"$N_{eff}$", "c3": "$C_3$", "c5": "$C_5$", "e": "$e$",
                    "c1": "$c_1$", "c2": "$c_2$", "phi_capsize_deg": r"$\phi_c$"}
_READING_UNITS = {"omega_n": " rad/s", "n_eff": r" s$^{-2}$", "c3": r" s$^{-2}$",
                  "c5": r" s$^{-2}$", "phi_capsize_deg": r"$^\circ$"}


def reading_names(cfg: Mapping | None) -> list[str]:
    """The readings of the model predicted: :data:`DEFAULT_READING` (the ``model``
    block as it is), then those of ``experiment.readings`` in config order."""
    return [DEFAULT_READING, *((cfg or {}).get("readings") or {})]


def reading_model(cfg: Mapping, reading: str) -> dict:
    """The ``model`` block of one reading: the config's ``model`` with the reading's
    keys set (the default reading: ``model`` unchanged)."""
    if reading == DEFAULT_READING:
        return dict(cfg["model"])
    readings = cfg.get("readings") or {}
    if reading not in readings:
        raise ParameterError(f"reading {reading!r} is not among experiment.readings "
                             f"({', '.join(readings) or 'none'})", key="readings")
    return {**cfg["model"], **(readings[reading].get("model") or {})}


def reading_labels(cfg: Mapping) -> dict[str, str]:
    """``{reading: legend label}``: the reading's ``label`` (the default reading:
    "identified"), then omega_n and every other key the reading sets, in math text."""
    out = {}
    for r in reading_names(cfg):
        entry = {} if r == DEFAULT_READING else cfg["readings"][r]
        model = reading_model(cfg, r)
        keys = ["omega_n", *(k for k in (entry.get("model") or {}) if k != "omega_n")]
        values = ", ".join(f"{_READING_SYMBOLS.get(k, k)} = {float(model[k]):g}"
                           f"{_READING_UNITS.get(k, '')}" for k in keys if k in model)
        out[r] = f"{entry.get('label', r)}: {values}" if values else entry.get("label", r)
    return out


def figure_responses(entry: Mapping) -> list[tuple[float, str, str]]:
    """The (motor speed, restitution law, reading) prediction runs a figure entry
    draws (only the reduction figure draws readings other than the default)."""
    kind = entry["kind"]
    if kind in _SINGLE_RUN_KINDS:
        return [(float(entry["motor_speed"]), entry.get("law", "constant"), DEFAULT_READING)]
    if kind == "reduction":
        return [(float(m), law, r) for r in entry.get("readings", [DEFAULT_READING])
                for m in entry["motor_speeds"] for law in entry.get("laws", LAW_NAMES)]
    if kind == "restitution":
        return [(float(m), "velocity", DEFAULT_READING) for m in entry["motor_speeds"]]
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
    for r in (cfg.get("readings") or {}):
        if r == DEFAULT_READING:
            fail(f"readings.{r}", f"{r!r} is the name of the model block itself (the default "
                 "reading); name the reading otherwise")
        try:
            model_params(reading_model(cfg, r))
        except ParameterError as err:
            fail(f"readings.{r}.model", err)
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
        for m, _, r in figure_responses(entry):
            if m not in speeds:
                fail(f"{where}.motor_speed", f"motor speed {m:g} rad/s is not among "
                     f"experiment.motor_speeds = {speeds}")
            if r not in reading_names(cfg):
                fail(f"{where}.readings", f"reading {r!r} is not among the readings "
                     f"{reading_names(cfg)} (experiment.readings)")
        for b in list(entry.get("barriers") or []) + (
                [entry["barrier_deg"]] if entry["kind"] == "sticking" else []):
            if float(b) not in barriers:
                fail(f"{where}.barriers", f"barrier {b:g} deg is not among "
                     f"experiment.barriers_deg = {barriers}")


def _reading_dir(reading: str) -> str:
    return ("results/experiment/" if reading == DEFAULT_READING
            else f"results/experiment/readings/{reading}/")


def response_file(motor_speed: float, law: str, reading: str = DEFAULT_READING) -> str:
    """Workflow path of the prediction run of one motor speed, restitution law and
    reading of the model."""
    return f"{_reading_dir(reading)}response_N{float(motor_speed):g}_{law}.nc"


def calibration_file(reading: str = DEFAULT_READING) -> str:
    """Workflow path of the wave-amplitude calibration of one reading of the model."""
    return f"{_reading_dir(reading)}calibration.nc"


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
    """Every prediction run: each reading, motor speed and restitution law (the
    default reading first)."""
    return [response_file(m, law, r) for r in reading_names(cfg)
            for m in (cfg or {}).get("motor_speeds", []) for law in LAW_NAMES]


def figure_inputs(cfg: Mapping, fig: str) -> dict[str, list[str]]:
    """Named workflow inputs of a figure: its prediction runs, sensitivity, free decay."""
    entry = cfg["figures"][fig]
    kind = entry["kind"]
    return {
        "responses": [response_file(m, law, r) for m, law, r in figure_responses(entry)],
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
    prediction run ``response_N<motor>_<law>.nc``, sensitivity, free decay; those of a
    reading under ``readings/<name>/``): the :func:`roll.checks.expectation` of the
    run arguments its producing rule writes.
    The prediction and sensitivity runs also hash the calibrated wave amplitude
    ``eta``, which only the calibration dataset knows: their other run arguments are
    compared one by one (``unknown=["eta"]``)."""
    from pathlib import Path  # noqa: PLC0415

    from roll.checks import expectation  # noqa: PLC0415 - xarray only here

    cfg = config["experiment"]
    base = {k: cfg[k] for k in ("model", "excitation", "simulation")}
    stem = Path(path).stem
    parts = Path(path).parts
    reading = parts[-2] if len(parts) >= 4 and parts[-3] == "readings" else DEFAULT_READING
    if reading != DEFAULT_READING:
        if reading not in reading_names(cfg):
            raise ParameterError(f"{path}: reading {reading!r} is not among experiment.readings "
                                 f"({', '.join(reading_names(cfg)[1:]) or 'none'})", "readings")
        base = dict(base, model=reading_model(cfg, reading))
    rule = "" if reading == DEFAULT_READING else "_reading"
    if stem == "calibration":
        return expectation(f"experiment_calibration{rule}",
                           {**base, "calibration": cfg["calibration"]}, attrs={},
                           variables=["eta"])
    if reading == DEFAULT_READING and stem == "free_decay":
        return expectation("experiment_free_decay",
                           {"model": cfg["model"], "free_decay": cfg["free_decay"]}, attrs={},
                           variables=["t", "phi_linear", "phi_full"])
    barriers = cfg.get("barriers_deg", [])
    if reading == DEFAULT_READING and stem == "sensitivity":
        return expectation("experiment_sensitivity",
                           {**base, "sensitivity": cfg["sensitivity"], "barriers": barriers,
                            "eta": None}, attrs={}, unknown=["eta"], variables=["reduction"])
    runs = {Path(response_file(m, law)).stem: (f"{float(m):g}", law)
            for m in cfg.get("motor_speeds", []) for law in LAW_NAMES}
    if stem not in runs:
        raise ParameterError(f"{path}: not a dataset of the experiment stage (motor speeds "
                             f"{cfg.get('motor_speeds')}, laws {list(LAW_NAMES)}, readings "
                             f"{reading_names(cfg)})", "motor_speeds")
    motor, law = runs[stem]
    extra = {} if reading == DEFAULT_READING else {"reading": reading}
    return expectation(f"experiment_response{rule}",
                       {**base, "barriers": barriers, "eta": None, **extra, "motor": motor,
                        "law": law},
                       attrs={"motor_speed": float(motor), "law": law, **extra,
                              "periods": cfg["simulation"]["periods"],
                              "steps_per_period": cfg["simulation"]["steps_per_period"]},
                       unknown=["eta"], variables=["t", "phi", "phi_max", "reduction"])


def expectations(config: Mapping, paths) -> dict:
    """``{path: dataset_expectation}`` of those of ``paths`` that this stage makes
    (``results/experiment/*.nc``; others are left out): the ``expect`` param of a
    rule reading them."""
    return {str(p): dataset_expectation(config, str(p)) for p in paths
            if str(p).startswith("results/experiment/") and str(p).endswith(".nc")}
