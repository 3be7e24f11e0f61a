"""Chapter 5: identification of the ship model and predictions of the experiment.

The measured records of the thesis's experiment are not available.  This module
holds

1. **Identification formulas** (Secs. 5.2, 5.3, 5.5.1): eq. 5.1 (metacentric
   height), the timed periods and eq. 5.3 (mass moment of inertia with 20 % added
   inertia), the pendulum test eqs. 5.4-5.7 (vertical centre of gravity), eq. 5.8
   (longitudinal centre), eq. 5.9 (tank sloshing frequency, as printed and with the
   standing-wave wavenumbers m pi / L, docs/errata.md entry 25), the free-decay
   identification eqs. 5.19-5.21 and the restoring coefficients from the roots of
   eq. 5.22.  :func:`identification_table` sets every computed value beside the
   thesis's printed one.
2. **Predictions** with the dimensional model :mod:`roll.experiment.model`:
   :func:`calibrate_wave_amplitude` finds the principal wave amplitude for which
   the free response at N_m = 2.4 rad/s spans the reported range;
   :func:`predict_responses` runs every barrier angle at one motor speed and one
   restitution law; :func:`predictions_table` lists the maximum positive roll and
   the % reduction beside the thesis's reported values; :func:`free_decay` is
   Fig. 5.28's free vibration from 10 deg; :func:`scalogram` Fig. 5.20's Morlet map.

Units: SI (m, N, s) and angles in degrees at the interface, radians inside.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
import xarray as xr

from roll.experiment.model import (
    STATUS_MEANINGS,
    ExperimentParams,
    WaveExcitation,
    check_range,
    restoring_moment,
    simulate,
)
from roll.params import ParameterError

__all__ = [
    "G",
    "THESIS_INPUTS",
    "THESIS_VALUES",
    "THESIS_PREDICTIONS",
    "metacentric_height",
    "mean_period",
    "natural_frequency",
    "inertia_jg",
    "pendulum_dg",
    "longitudinal_centre",
    "sloshing_frequency",
    "damping_ratio_log",
    "damping_ratio_exact",
    "damped_frequency",
    "undamped_frequency",
    "restoring_from_roots",
    "restoring_roots",
    "restitution_speed",
    "decay_peaks",
    "free_decay_identification",
    "identification_table",
    "model_params",
    "wave_excitation",
    "steady_extremes",
    "calibrate_wave_amplitude",
    "predict_responses",
    "predictions_table",
    "excitation_sensitivity",
    "sensitivity_table",
    "free_decay",
    "scalogram",
    "longest_stick",
    "morlet_periods",
]

#: Gravitational acceleration used throughout (m/s^2).
G = 9.81

#: The thesis's measured inputs of the identification (Secs. 5.2-5.5).
THESIS_INPUTS = {
    "w": 0.67,  # N, shifted weight (eq. 5.1)
    "d": 0.038,  # m, its lever
    "phi_heel_deg": 21.0,  # resulting heel
    "W": 8.6,  # N, model weight
    "roll_timings": (3.98, 3.84, 3.89),  # s, three cycles each (Sec. 5.2.2)
    "roll_cycles": 3,
    "added_inertia": 0.2,  # J_A = 0.2 J_G
    "KD": 0.079,  # m, suspension point above the keel (Sec. 5.2.3)
    "pendulum_timings": (3.24, 3.18, 3.19),  # s, "four" complete oscillations (entry 23)
    "pendulum_cycles": 4,
    "p_scale": 4.6,  # N, scale reading (eq. 5.8)
    "l_support": 0.201,  # m
    "tank_length": 3.05,  # m, outside length
    "tank_wall": 0.03175,  # m
    "water_depth": 0.89,  # m
    "phi_capsize_deg": 82.0,  # root of Gamma (Sec. 5.5.1.2)
    "phi_root2_deg": 180.0,
    "omega_n_decay": 4.2,  # rad/s identified from the free decay (Sec. 5.5.1.1)
    "zeta_decay": 0.14,
    "phi0_decay_deg": 10.0,
    "e_mean": 0.73,  # Sec. 5.5.1.3
    "c1": -0.209,  # Fig. 5.29
    "c2": -0.0296,
}

#: Values the thesis prints (the yardstick of :func:`identification_table`).
THESIS_VALUES = {
    "GM": 0.0077,
    "T_roll": 1.3,
    "omega_n_roll": 4.83,
    "J_G": 0.00237,
    "T_pendulum": 0.8,
    "omega_nD": 7.85,
    "DG": 0.019,
    "KG": 0.060,
    "x_G": 0.1075,
    "omega_slosh": 4.4,
    "zeta": 0.14,
    "omega_n": 4.2,
    "C3": -10.421,
    "C5": 0.87,
}

#: The response the thesis reports at N_m = 2.4 rad/s (Sec. 5.4): the free record
#: spans -54 to 58 deg; with the barrier at -40 deg the maximum positive roll is
#: 46 deg, at -10 deg "close 22 deg".  Other barrier angles and N_m = 2.8 rad/s are
#: shown only graphically (Fig. 5.26) and have no printed value.
THESIS_PREDICTIONS = {
    2.4: {"free_span_deg": (-54.0, 58.0), "max_pos_deg": {-40.0: 46.0, -10.0: 22.0}},
}


def _pos(name, value):
    return check_range(name, value, 0.0, None, lo_open=True)


# --------------------------------------------------------------------------- #
# 1. Identification formulas
# --------------------------------------------------------------------------- #
def metacentric_height(w: float, d: float, phi_deg: float, W: float) -> float:
    """Eq. 5.1: GM = w d / (W tan phi) (m), from the inclining test."""
    _pos("w", w), _pos("d", d), _pos("W", W)
    check_range("phi_deg", phi_deg, 0.0, 90.0, lo_open=True, hi_open=True)
    return w * d / (W * math.tan(math.radians(phi_deg)))


def mean_period(timings: Sequence[float], cycles: int) -> float:
    """Mean of stop-watch timings of ``cycles`` complete oscillations, per cycle (s)."""
    timings = [float(_pos("timings", t)) for t in timings]
    if not timings:
        raise ParameterError("timings must not be empty", key="timings")
    if isinstance(cycles, bool) or not isinstance(cycles, (int, np.integer)) or cycles < 1:
        raise ParameterError(f"cycles = {cycles!r} is out of range: allowed integers [1, inf)",
                             key="cycles")
    return float(np.mean(timings)) / cycles


def natural_frequency(period: float) -> float:
    """omega = 2 pi / T (rad/s)."""
    return 2.0 * math.pi / _pos("period", period)


def inertia_jg(W: float, gm: float, omega_n: float, added: float = 0.2) -> float:
    """Eq. 5.3: J_G = W GM / ((1 + added) omega_n^2) (kg m^2), J_A = added J_G."""
    _pos("W", W), _pos("gm", gm), _pos("omega_n", omega_n)
    check_range("added", added, 0.0, 10.0)
    return W * gm / ((1.0 + added) * omega_n**2)


def pendulum_dg(omega_nd: float, jg: float, W: float, g: float = G) -> tuple[float, float]:
    """Eq. 5.7: the roots of DG^2 - (g / omega_nD^2) DG + g J_G / W = 0 (m).

    Returns (smaller, larger); the thesis takes the smaller.  Raises
    :class:`ParameterError` (key ``omega_nd``) when there is no real root."""
    _pos("omega_nd", omega_nd), _pos("jg", jg), _pos("W", W), _pos("g", g)
    b = g / omega_nd**2
    c = g * jg / W
    disc = b * b - 4.0 * c
    if disc < 0.0:
        raise ParameterError(
            f"omega_nd = {omega_nd!r} is out of range: eq. 5.7 has no real root for "
            f"omega_nD > (g^2 W / (4 g J_G))^(1/4) = {(g * W / (4.0 * jg)) ** 0.25:.4g} rad/s",
            key="omega_nd")
    r = math.sqrt(disc)
    return 0.5 * (b - r), 0.5 * (b + r)


def longitudinal_centre(p: float, l: float, W: float) -> float:
    """Eq. 5.8: x = p l / W (m), the centre of gravity from the aft support."""
    _pos("p", p), _pos("l", l), _pos("W", W)
    return p * l / W


def sloshing_frequency(length: float, depth: float, m: int = 1, g: float = G,
                       form: str = "thesis") -> float:
    """Natural frequency of the m-th sloshing mode of a rectangular tank (rad/s).

    ``form="thesis"``: eq. 5.9 as printed, k = 2 m pi / L; ``form="standing"``: the
    standing-wave wavenumbers k = m pi / L of a tank of length L (entry 25);
    omega^2 = g k tanh(k H)."""
    _pos("length", length), _pos("depth", depth), _pos("g", g)
    if isinstance(m, bool) or not isinstance(m, (int, np.integer)) or m < 1:
        raise ParameterError(f"m = {m!r} is out of range: allowed integers [1, inf)", key="m")
    if form not in ("thesis", "standing"):
        raise ParameterError(f"form = {form!r} is not one of thesis, standing", key="form")
    k = (2.0 if form == "thesis" else 1.0) * m * math.pi / length
    return math.sqrt(g * k * math.tanh(k * depth))


def damping_ratio_log(phi_i: float, phi_next: float) -> float:
    """Eq. 5.19: zeta = ln(phi_i / phi_{i+1}) / (2 pi) (small-damping form)."""
    _pos("phi_i", phi_i), _pos("phi_next", phi_next)
    return math.log(phi_i / phi_next) / (2.0 * math.pi)


def damping_ratio_exact(phi_i: float, phi_next: float) -> float:
    """The exact damping ratio of the logarithmic decrement delta = ln(phi_i/phi_{i+1}):
    zeta = delta / sqrt(4 pi^2 + delta^2) (entry 24)."""
    _pos("phi_i", phi_i), _pos("phi_next", phi_next)
    delta = math.log(phi_i / phi_next)
    return delta / math.sqrt(4.0 * math.pi**2 + delta**2)


def damped_frequency(period: float) -> float:
    """Eq. 5.20: omega_nd = 2 pi / T_nd."""
    return natural_frequency(period)


def undamped_frequency(omega_nd: float, zeta: float) -> float:
    """Eq. 5.21: omega_n = omega_nd / sqrt(1 - zeta^2)."""
    _pos("omega_nd", omega_nd)
    check_range("zeta", zeta, 0.0, 1.0, hi_open=True)
    return omega_nd / math.sqrt(1.0 - zeta**2)


def restoring_from_roots(omega_n: float, phi_c_deg: float, phi_2_deg: float = 180.0
                         ) -> tuple[float, float]:
    """Eq. 5.22: C3, C5 (s^-2) such that Gamma = omega_n^2 phi + C3 phi^3 + C5 phi^5
    vanishes at phi_c and phi_2: with x = phi^2, omega_n^2 + C3 x + C5 x^2 has
    roots x1 = phi_c^2, x2 = phi_2^2, so C5 = omega_n^2/(x1 x2), C3 = -C5 (x1 + x2)."""
    _pos("omega_n", omega_n)
    check_range("phi_c_deg", phi_c_deg, 0.0, 360.0, lo_open=True)
    check_range("phi_2_deg", phi_2_deg, 0.0, 360.0, lo_open=True)
    if phi_c_deg == phi_2_deg:
        raise ParameterError("phi_2_deg must differ from phi_c_deg", key="phi_2_deg")
    x1, x2 = math.radians(phi_c_deg) ** 2, math.radians(phi_2_deg) ** 2
    c5 = omega_n**2 / (x1 * x2)
    return -c5 * (x1 + x2), c5


def restoring_roots(omega_n: float, c3: float, c5: float) -> tuple[float, float]:
    """Positive roots (deg) of Gamma(phi) = 0 other than 0, for given C3, C5."""
    disc = c3 * c3 - 4.0 * c5 * omega_n**2
    if c5 == 0.0 or disc < 0.0:
        raise ParameterError("c3, c5 give no real non-zero root of Gamma", key="c3")
    xs = sorted(((-c3 - math.sqrt(disc)) / (2 * c5), (-c3 + math.sqrt(disc)) / (2 * c5)))
    return tuple(math.degrees(math.sqrt(x)) for x in xs if x > 0)


def restitution_speed(e: float, c1: float = -0.209, c2: float = -0.0296) -> float:
    """The impact speed |phi'_-| (rad/s) at which eq. 5.23 gives restitution ``e``."""
    check_range("e", e, 0.0, 1.0, lo_open=True)
    target = -math.log(e)
    if c2 == 0.0:
        return target / -c1
    # c2 v^2 + c1 v - ln e = 0, positive root
    return (-c1 - math.sqrt(c1 * c1 + 4.0 * c2 * math.log(e))) / (2.0 * c2)


def decay_peaks(t: np.ndarray, phi: np.ndarray, dphi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Positive maxima of a record, each refined on the cubic Hermite of (phi, phi')
    over the step where phi' changes sign from + to -.  Returns (times, values)."""
    t, phi, dphi = (np.asarray(a, float) for a in (t, phi, dphi))
    times, values = [], []
    for i in np.nonzero((dphi[:-1] > 0.0) & (dphi[1:] <= 0.0))[0]:
        h = t[i + 1] - t[i]
        g0, g1, m0, m1 = phi[i], phi[i + 1], dphi[i] * h, dphi[i + 1] * h
        A = 2 * g0 + m0 - 2 * g1 + m1
        B = -3 * g0 - 2 * m0 + 3 * g1 - m1
        roots = np.roots([3 * A, 2 * B, m0]) if abs(A) > 1e-300 else np.array([-m0 / (2 * B)])
        roots = [r.real for r in np.atleast_1d(roots) if abs(r.imag) < 1e-12 and -1e-9 <= r.real <= 1 + 1e-9]
        s = min(roots, key=lambda r: abs(r - 0.5)) if roots else (0.0 if g0 >= g1 else 1.0)
        val = ((A * s + B) * s + m0) * s + g0
        if val > 0.0:
            times.append(t[i] + s * h)
            values.append(val)
    return np.array(times), np.array(values)


def free_decay_identification(t, phi, dphi, cycle: int = 0) -> dict:
    """Eqs. 5.19-5.21 applied to a free-decay record from its successive positive
    peaks ``cycle`` and ``cycle + 1``: zeta (eq. 5.19 and the exact form), T_nd,
    omega_nd, omega_n.  Needs two positive peaks (raises ParameterError otherwise)."""
    tp, vp = decay_peaks(t, phi, dphi)
    if tp.size < cycle + 2:
        raise ParameterError(f"cycle = {cycle} is out of range: the record has {tp.size} "
                             "positive peaks, eqs. 5.19-5.20 need two successive ones",
                             key="cycle")
    z519 = damping_ratio_log(vp[cycle], vp[cycle + 1])
    zex = damping_ratio_exact(vp[cycle], vp[cycle + 1])
    T = tp[cycle + 1] - tp[cycle]
    wd = damped_frequency(T)
    return {"zeta_5_19": z519, "zeta_exact": zex, "T_nd": T, "omega_nd": wd,
            "omega_n_5_21": undamped_frequency(wd, z519), "peaks": vp, "peak_times": tp}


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
        decay = free_decay_identification(rec["time"].values, np.radians(rec["phi"].values),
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


# --------------------------------------------------------------------------- #
# 2. Predictions
# --------------------------------------------------------------------------- #
MODEL_KEYS = ("omega_n", "zeta", "a", "n_eff", "c3", "c5", "e", "c1", "c2", "phi_capsize_deg",
              "v_stick", "formulation")


def model_params(model: Mapping, barrier_deg: float | None = None, law: str = "constant"
                 ) -> ExperimentParams:
    """:class:`ExperimentParams` from a config ``model`` block (unknown keys rejected)."""
    extra = sorted(set(model) - set(MODEL_KEYS))
    if extra:
        raise ParameterError(f"model.{extra[0]} is not a model key (allowed: "
                             f"{', '.join(MODEL_KEYS)})", key=extra[0])
    return ExperimentParams(barrier_deg=None if barrier_deg is None else float(barrier_deg),
                            law=law, **{k: model[k] for k in MODEL_KEYS if k in model})


def wave_excitation(excitation: Mapping, motor_speed: float, eta: float) -> WaveExcitation:
    """:class:`WaveExcitation` from a config ``excitation`` block."""
    comps = tuple((c["factor"], c["ratio"], c["phase"]) for c in
                  excitation.get("components", [{"factor": 1.0, "ratio": 1.0, "phase": 0.0}]))
    return WaveExcitation(motor_speed=motor_speed, eta=eta, alpha0=excitation.get("alpha0", 1.0),
                          g=excitation.get("g", G), components=comps,
                          ramp_periods=excitation.get("ramp_periods", 10.0))


def _check_window(periods, transient):
    if isinstance(periods, bool) or not isinstance(periods, (int, np.integer)) or periods < 2:
        raise ParameterError(f"periods = {periods!r} is out of range: allowed integers [2, inf)",
                             key="periods")
    if isinstance(transient, bool) or not isinstance(transient, (int, np.integer)) \
            or not 0 <= transient < periods:
        raise ParameterError(f"transient = {transient!r} is out of range: allowed integers "
                             f"[0, periods = {periods})", key="transient")


def _refine(t, phi, dphi, i, sign):
    """Extremum of the cubic Hermite over the step [i, i+1] where sign * phi' turns."""
    h = t[i + 1] - t[i]
    g0, g1, m0, m1 = phi[i], phi[i + 1], dphi[i] * h, dphi[i + 1] * h
    A = 2 * g0 + m0 - 2 * g1 + m1
    B = -3 * g0 - 2 * m0 + 3 * g1 - m1
    cands = [0.0, 1.0]
    qa, qb = 3 * A, 2 * B
    if abs(qa) > 1e-300:
        disc = qb * qb - 4 * qa * m0
        if disc >= 0:
            cands += [(-qb + s * math.sqrt(disc)) / (2 * qa) for s in (-1, 1)]
    elif qb != 0:
        cands.append(-m0 / qb)
    vals = [((A * s + B) * s + m0) * s + g0 for s in cands if 0.0 <= s <= 1.0]
    return max(vals) if sign > 0 else min(vals)


def steady_extremes(t, phi, dphi, t_min: float) -> tuple[float, float]:
    """(max, min) of phi over t >= t_min, refined between grid points on the cubic
    Hermite of (phi, phi'); NaN if the record is not finite there (capsize)."""
    t, phi, dphi = (np.asarray(a, float) for a in (t, phi, dphi))
    keep = t >= t_min - 1e-12
    t, phi, dphi = t[keep], phi[keep], dphi[keep]
    if t.size < 2 or not np.all(np.isfinite(phi)):
        return math.nan, math.nan
    hi, lo = float(phi.max()), float(phi.min())
    for i in np.nonzero((dphi[:-1] > 0) & (dphi[1:] <= 0))[0]:
        hi = max(hi, _refine(t, phi, dphi, i, +1))
    for i in np.nonzero((dphi[:-1] < 0) & (dphi[1:] >= 0))[0]:
        lo = min(lo, _refine(t, phi, dphi, i, -1))
    return hi, lo


def _run_extremes(params, wave, periods, transient, steps_per_period, phi0_deg=0.0):
    run = simulate(params, wave, periods, steps_per_period, phi0_deg=phi0_deg)
    if run.status != 0:
        return run, math.nan, math.nan
    hi, lo = steady_extremes(run.t, run.phi, run.dphi, transient * wave.period)
    return run, math.degrees(hi), math.degrees(lo)


def calibrate_wave_amplitude(model: Mapping, excitation: Mapping, motor_speed: float = 2.4,
                             span_deg: Sequence[float] = (-54.0, 58.0), eta_max: float = 2.0,
                             n_scan: int = 24, periods: int = 80, transient: int = 40,
                             steps_per_period: int = 128, phi0_deg: float = 0.0,
                             xtol: float = 1e-7) -> xr.Dataset:
    """Principal wave amplitude eta (m) for which the free (no barrier) steady
    response at ``motor_speed`` has the peak-to-peak range of ``span_deg``.

    The model's restoring moment is odd and the default excitation one harmonic,
    so the steady response is symmetric and only the span max - min (112 deg for
    the thesis's -54 to 58 deg) can be matched; both predicted extremes are stored
    next to the targets (errata 28).  The span is scanned on ``n_scan`` amplitudes
    in (0, eta_max] up to the first capsize, and the first bracketing interval is
    refined by Brent's method.  Returns a dataset with the scan and, as scalars,
    ``eta``, the predicted ``phi_max``/``phi_min``, the moment amplitude and the
    wave slope; raises :class:`ParameterError` (key ``span_deg``) when no amplitude
    below capsize reaches the span."""
    lo_t, hi_t = (float(v) for v in span_deg)
    if not lo_t < hi_t:
        raise ParameterError(f"span_deg = {list(span_deg)!r} must be [min, max] with min < max",
                             key="span_deg")
    target = hi_t - lo_t
    check_range("eta_max", eta_max, 0.0, 100.0, lo_open=True)
    if isinstance(n_scan, bool) or not isinstance(n_scan, (int, np.integer)) or n_scan < 2:
        raise ParameterError(f"n_scan = {n_scan!r} is out of range: allowed integers [2, inf)",
                             key="n_scan")
    _check_window(periods, transient)
    params = model_params(model)

    def span(eta):
        _, hi, lo = _run_extremes(params, wave_excitation(excitation, motor_speed, eta), periods,
                                  transient, steps_per_period, phi0_deg)
        return hi - lo if math.isfinite(hi) else math.inf, hi, lo

    etas = np.linspace(eta_max / n_scan, eta_max, n_scan)
    spans, his, los = np.full(n_scan, np.nan), np.full(n_scan, np.nan), np.full(n_scan, np.nan)
    eta = None
    prev = (0.0, 0.0)
    for i, e in enumerate(etas):
        spans[i], his[i], los[i] = span(e)
        if spans[i] >= target:
            if math.isfinite(spans[i]):
                bracket_hi = e
            else:  # capsized: bisect the capsize onset first, keep the bounded side
                a, b = prev[0], e
                for _ in range(40):
                    m = 0.5 * (a + b)
                    if math.isfinite(span(m)[0]):
                        a = m
                    else:
                        b = m
                if span(a)[0] < target:
                    break
                bracket_hi = a
            import scipy.optimize  # noqa: PLC0415  (0.3 s; the figure jobs never need it)

            eta = scipy.optimize.brentq(lambda v: span(v)[0] - target, prev[0], bracket_hi,
                                        xtol=xtol)
            break
        prev = (e, spans[i])
    if eta is None:
        raise ParameterError(
            f"span_deg = {list(span_deg)!r} is out of range: no wave amplitude up to eta_max = "
            f"{eta_max} m gives a bounded free response spanning {target:g} deg at "
            f"N_m = {motor_speed} rad/s", key="span_deg")
    run, hi, lo = _run_extremes(params, wave_excitation(excitation, motor_speed, eta), periods,
                                transient, steps_per_period, phi0_deg)
    wave = wave_excitation(excitation, motor_speed, eta)
    tab = wave.table(params.omega_n)
    ds = xr.Dataset(
        {
            "scan_span": ("scan", spans, {"units": "degree", "long_name":
                                          "steady peak-to-peak roll (inf: capsized)"}),
            "scan_max": ("scan", his, {"units": "degree", "long_name": "steady maximum roll"}),
            "scan_min": ("scan", los, {"units": "degree", "long_name": "steady minimum roll"}),
            "eta": ((), eta, {"units": "m", "long_name": "calibrated principal wave amplitude "
                              "(times alpha0)"}),
            "phi_max": ((), hi, {"units": "degree", "long_name": "predicted steady maximum roll"}),
            "phi_min": ((), lo, {"units": "degree", "long_name": "predicted steady minimum roll"}),
            "target_max": ((), hi_t, {"units": "degree", "long_name": "reported maximum roll"}),
            "target_min": ((), lo_t, {"units": "degree", "long_name": "reported minimum roll"}),
            "moment_amplitude": ((), tab[0, 0], {"units": "s-2", "long_name":
                                                 "principal wave moment amplitude per unit inertia"}),
            "wave_slope": ((), 2 * math.pi * eta / wave.wavelengths()[0],
                           {"units": "1", "long_name": "principal wave slope k eta"}),
        },
        coords={"scan_eta": ("scan", etas, {"units": "m", "long_name": "scanned wave amplitude"})},
        attrs={"motor_speed": motor_speed, "wave_frequency": wave.omega, "periods": periods,
               "transient": transient, "steps_per_period": steps_per_period,
               "alpha0": wave.alpha0, "wavelength": float(wave.wavelengths()[0])},
    )
    return ds


def predict_responses(model: Mapping, excitation: Mapping, motor_speed: float, eta: float,
                      barriers_deg: Sequence[float], law: str = "constant", periods: int = 120,
                      transient: int = 60, steps_per_period: int = 128, phi0_deg: float = 0.0,
                      max_events: int = 256) -> xr.Dataset:
    """Free response and one run per barrier angle at one motor speed and one
    restitution law (``constant``: e; ``velocity``: eq. 5.23), all from rest at
    ``phi0_deg``.  Dimension ``case`` (0 = no barrier, then ``barriers_deg``).

    Per case: the record phi, phi', stuck (deg, deg/s), the steady maximum and
    minimum (t >= transient periods), the % reduction of the maximum positive roll
    with respect to the free response, impact and sticking counts, and the logs of
    impacts and sticking episodes (padded with NaN)."""
    _check_window(periods, transient)
    wave = wave_excitation(excitation, motor_speed, eta)
    cases = [None] + [float(b) for b in barriers_deg]
    runs = [simulate(model_params(model, b, law), wave, periods, steps_per_period,
                     phi0_deg=phi0_deg, max_events=max_events) for b in cases]
    t = runs[0].t
    t_min = transient * wave.period
    n = len(cases)
    hi, lo = np.full(n, np.nan), np.full(n, np.nan)
    n_imp, n_stk, st_time = np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n)
    for i, r in enumerate(runs):
        if r.status == 0:
            a, b = steady_extremes(r.t, r.phi, r.dphi, t_min)
            hi[i], lo[i] = math.degrees(a), math.degrees(b)
        n_imp[i] = int(np.sum(r.impacts[:, 0] >= t_min))
        stk = r.sticks
        if stk.size:
            t1 = np.where(np.isfinite(stk[:, 1]), stk[:, 1], r.t_end)
            n_stk[i] = int(np.sum(t1 > t_min))
            st_time[i] = float(np.sum(np.clip(t1 - np.maximum(stk[:, 0], t_min), 0.0, None)))
    reduction = 100.0 * (hi[0] - hi) / hi[0]
    n_i = max(1, max(r.impacts.shape[0] for r in runs))
    n_s = max(1, max(r.sticks.shape[0] for r in runs))

    def pad(key, width, col, conv=lambda v: v):
        out = np.full((n, width), np.nan)
        for i, r in enumerate(runs):
            a = getattr(r, key)
            out[i, :a.shape[0]] = conv(a[:, col])
        return out

    def var(dims, data, units, long_name, **kw):
        return (dims, data, {"units": units, "long_name": long_name, **kw})

    ds = xr.Dataset(
        {
            "phi": var(("case", "time"), np.degrees(np.stack([r.phi for r in runs])), "degree",
                       "roll angle"),
            "dphi": var(("case", "time"), np.degrees(np.stack([r.dphi for r in runs])),
                        "degree s-1", "roll rate"),
            "stuck": var(("case", "time"), np.nan_to_num(np.stack([r.stuck for r in runs])).astype(np.int8), "1",
                         "at rest (dry friction or barrier)"),
            "phi_max": var("case", hi, "degree", "steady maximum positive roll"),
            "phi_min": var("case", lo, "degree", "steady minimum roll"),
            "reduction": var("case", reduction, "percent",
                             "reduction of the maximum positive roll from the free response"),
            "n_impacts": var("case", n_imp, "1", "impacts in the steady window"),
            "impacts_per_period": var("case", n_imp / (periods - transient), "1",
                                      "impacts per principal wave period (steady window)"),
            "n_sticks": var("case", n_stk, "1", "sticking episodes in the steady window"),
            "stuck_time": var("case", st_time, "s", "time at rest in the steady window"),
            "t_end": var("case", np.array([r.t_end for r in runs]), "s",
                         "end of the run (capsize time if capsized)"),
            "status": var("case", np.array([r.status for r in runs], np.int8), "1", "run status",
                          flag_values=np.arange(3, dtype=np.int8),
                          flag_meanings=" ".join(STATUS_MEANINGS)),
            "impact_time": var(("case", "impact"), pad("impacts", n_i, 0), "s", "impact time"),
            "impact_speed": var(("case", "impact"), pad("impacts", n_i, 1, np.abs), "rad s-1",
                                "impact speed |phi'_-|"),
            "restitution": var(("case", "impact"), pad("impacts", n_i, 3), "1",
                               "coefficient of restitution applied"),
            "stick_start": var(("case", "stick"), pad("sticks", n_s, 0), "s",
                               "start of a sticking episode"),
            "stick_end": var(("case", "stick"), pad("sticks", n_s, 1), "s",
                             "end of a sticking episode (NaN: stuck at the end)"),
            "stick_angle": var(("case", "stick"), pad("sticks", n_s, 2, np.degrees), "degree",
                               "roll angle while stuck"),
            "stick_on_barrier": var(("case", "stick"), pad("sticks", n_s, 3), "1",
                                    "1 on the barrier, 0 held by dry friction"),
        },
        coords={
            "time": ("time", t, {"units": "s", "long_name": "time"}),
            "barrier": ("case", np.array([np.nan if b is None else b for b in cases]),
                        {"units": "degree", "long_name": "barrier angle phi_i (NaN: no barrier)"}),
        },
        attrs={"motor_speed": motor_speed, "wave_frequency": wave.omega, "eta": eta,
               "law": law, "periods": periods, "transient": transient,
               "steps_per_period": steps_per_period, "t_steady": t_min,
               "moment_amplitude": float(wave.table(model_params(model).omega_n)[0, 0])},
    )
    return ds


def excitation_sensitivity(model: Mapping, excitation: Mapping, motor_speed: float, eta: float,
                           barriers_deg: Sequence[float], scales: Sequence[float],
                           laws: Sequence[str] = ("constant", "velocity"), periods: int = 120,
                           transient: int = 60, steps_per_period: int = 128,
                           phi0_deg: float = 0.0) -> xr.Dataset:
    """Steady maximum positive roll and % reduction at wave amplitudes ``scales``
    x ``eta``, for the free response and every barrier angle and restitution law:
    how far below the calibrated excitation the barrier runs stay bounded."""
    _check_window(periods, transient)
    scales = [check_range("scales", s, 0.0, 10.0, lo_open=True) for s in scales]
    if not scales:
        raise ParameterError("scales must list at least one factor", key="scales")
    cases = [None] + [float(b) for b in barriers_deg]
    shape = (len(laws), len(cases), len(scales))
    hi, status = np.full(shape, np.nan), np.zeros(shape, np.int8)
    for k, s in enumerate(scales):
        wave = wave_excitation(excitation, motor_speed, s * eta)
        for j, b in enumerate(cases):
            for i, law in enumerate(laws):
                if b is None and i > 0:  # the free response does not depend on the law
                    hi[i, j, k], status[i, j, k] = hi[0, j, k], status[0, j, k]
                    continue
                run, h, _ = _run_extremes(model_params(model, b, law), wave, periods, transient,
                                          steps_per_period, phi0_deg)
                hi[i, j, k], status[i, j, k] = h, run.status
    reduction = 100.0 * (hi[:, :1, :] - hi) / hi[:, :1, :]
    attrs = {"units": "1", "long_name": "run status",
             "flag_values": np.arange(3, dtype=np.int8), "flag_meanings": " ".join(STATUS_MEANINGS)}
    return xr.Dataset(
        {"phi_max": (("law", "case", "scale"), hi,
                     {"units": "degree", "long_name": "steady maximum positive roll"}),
         "reduction": (("law", "case", "scale"), reduction,
                       {"units": "percent", "long_name": "reduction of the maximum positive roll"}),
         "status": (("law", "case", "scale"), status, attrs)},
        coords={"law": ("law", list(laws), {"units": "1", "long_name": "restitution law"}),
                "barrier": ("case", np.array([np.nan if b is None else b for b in cases]),
                            {"units": "degree", "long_name": "barrier angle (NaN: no barrier)"}),
                "scale": ("scale", np.array(scales), {"units": "1", "long_name":
                                                      "wave amplitude / calibrated amplitude"})},
        attrs={"motor_speed": motor_speed, "eta": eta, "periods": periods,
               "transient": transient, "steps_per_period": steps_per_period})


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


def predictions_table(datasets: Sequence[xr.Dataset],
                      thesis: Mapping | None = THESIS_PREDICTIONS) -> pd.DataFrame:
    """One row per (motor speed, barrier, restitution law) of the prediction
    datasets, with the thesis's reported maximum positive roll and the % reduction
    it implies (relative to the reported free maximum 58 deg) where it prints one."""
    rows = []
    for ds in datasets:
        for i in range(ds.sizes["case"]):
            b = float(ds["barrier"].values[i])
            tv, tr = _thesis_row(ds.attrs["motor_speed"], b, thesis)
            rows.append({
                "motor_speed_rad_s": ds.attrs["motor_speed"],
                "wave_frequency_rad_s": ds.attrs["wave_frequency"],
                "barrier_deg": b,
                "restitution": ds.attrs["law"],
                "max_pos_deg": float(ds["phi_max"].values[i]),
                "min_deg": float(ds["phi_min"].values[i]),
                "reduction_pct": float(ds["reduction"].values[i]),
                "thesis_max_pos_deg": tv,
                "thesis_reduction_pct": tr,
                "impacts_per_period": float(ds["impacts_per_period"].values[i]),
                "stuck_time_s": float(ds["stuck_time"].values[i]),
                "status": STATUS_MEANINGS[int(ds["status"].values[i])],
            })
    df = pd.DataFrame(rows)
    return df.sort_values(["motor_speed_rad_s", "restitution", "barrier_deg"],
                          na_position="first", kind="stable").reset_index(drop=True)


def free_decay(params: ExperimentParams, phi0_deg: float = 10.0, duration: float = 8.0,
               dt: float = 0.005) -> xr.Dataset:
    """Free vibration from rest at ``phi0_deg`` (Fig. 5.28): no excitation, no barrier."""
    check_range("duration", duration, 0.0, 1e5, lo_open=True)
    check_range("dt", dt, 2e-4, 1.0)
    steps = 256
    wave = WaveExcitation(motor_speed=math.pi / (steps * dt), eta=0.0)  # grid step = dt
    periods = max(1, int(math.ceil(duration / wave.period)))
    run = simulate(params.replace(barrier_deg=None), wave, periods, steps, phi0_deg=phi0_deg)
    ds = xr.Dataset(
        {"phi": ("time", np.degrees(run.phi), {"units": "degree", "long_name": "roll angle"}),
         "dphi": ("time", np.degrees(run.dphi), {"units": "degree s-1", "long_name": "roll rate"}),
         "stuck": ("time", run.stuck.astype(np.int8), {"units": "1", "long_name": "at rest"})},
        coords={"time": ("time", run.t, {"units": "s", "long_name": "time"})},
        attrs={"phi0_deg": phi0_deg, "n_sticks": run.n_sticks, "n_events": run.n_events},
    )
    return ds.sel(time=slice(0.0, duration + 1e-9))


def free_decay_records(model: Mapping, phi0_deg: float = 10.0, duration: float = 8.0,
                       dt: float = 0.005) -> xr.Dataset:
    """Fig. 5.28: the free decay of the linear eq. 5.18 (identified zeta, omega_n) and
    of the full eq. 5.12 (with dry friction, quadratic damping and quintic restoring)
    from the same initial angle, with the eqs. 5.19-5.21 identification of each."""
    full = model_params(model)
    lin = full.replace(a=0.0, n_eff=0.0, c3=0.0, c5=0.0)
    out = {}
    attrs = {"phi0_deg": phi0_deg, "zeta": full.zeta, "omega_n": full.omega_n}
    for name, p in (("linear", lin), ("full", full)):
        ds = free_decay(p, phi0_deg, duration, dt)
        out[f"phi_{name}"] = ds["phi"].assign_attrs(long_name=f"roll angle, {name} model")
        out[f"dphi_{name}"] = ds["dphi"].assign_attrs(long_name=f"roll rate, {name} model")
        try:
            ident = free_decay_identification(ds["time"].values, np.radians(ds["phi"].values),
                                              np.radians(ds["dphi"].values))
            attrs.update({f"{name}_zeta_5_19": ident["zeta_5_19"],
                          f"{name}_zeta_exact": ident["zeta_exact"],
                          f"{name}_omega_n_5_21": ident["omega_n_5_21"],
                          f"{name}_T_nd": ident["T_nd"]})
        except ParameterError as err:
            attrs[f"{name}_identification"] = str(err)
        stuck = ds["stuck"].values
        attrs[f"{name}_rest_time"] = float(ds["time"].values[np.argmax(stuck)]) \
            if stuck.any() and stuck[-1] else math.nan
        attrs[f"{name}_rest_angle"] = float(ds["phi"].values[-1])
    return xr.Dataset(out, attrs=attrs)


def scalogram(t, phi, dt: float = 0.02, scales: Sequence[int] = (1, 128)
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Morlet scalogram of a record resampled at ``dt`` (s) on integer scales
    ``scales[0] .. scales[1]`` (MATLAB ``cwt(x, 1:128, 'morl')``: scale in samples).

    The record is resampled by cubic interpolation and its mean removed.  Returns
    (time, scales, pseudo-period in s of each scale, |coefficients|)."""
    from roll.analysis.spectra import morlet_scalogram  # noqa: PLC0415 - keeps pywt optional here

    check_range("dt", dt, 0.0, 10.0, lo_open=True)
    s0, s1 = int(scales[0]), int(scales[1])
    if not 1 <= s0 < s1 <= 4096:
        raise ParameterError(f"scales = {list(scales)!r} is out of range: need 1 <= first < "
                             "last <= 4096", key="scales")
    t = np.asarray(t, float)
    phi = np.asarray(phi, float)
    tr = np.arange(t[0], t[-1] + 1e-12, dt)
    x = np.interp(tr, t, phi)
    x = x - x.mean()
    sc = np.arange(s0, s1 + 1)
    omega, mag = morlet_scalogram(x, dt, scales=sc)
    return tr, sc, 2.0 * np.pi / omega, mag


def morlet_periods(scales, dt: float) -> np.ndarray:
    """Quasi-period (s) of Morlet scales in samples at sampling interval ``dt``:
    scale dt / F_c with the Morlet centre frequency F_c (MATLAB ``scal2frq``)."""
    import pywt  # noqa: PLC0415

    check_range("dt", dt, 0.0, 10.0, lo_open=True)
    sc = np.asarray(scales, dtype=float)
    return dt / pywt.scale2frequency("morl", sc)


def longest_stick(ds: xr.Dataset, case: int, steady: bool = True
                  ) -> tuple[float, float, float, int]:
    """(start, end, angle, on_barrier) of the longest sticking episode of a case of
    a prediction dataset, in the steady window (or the whole record); NaNs if none."""
    t0 = ds["stick_start"].values[case]
    t1 = ds["stick_end"].values[case]
    t1 = np.where(np.isnan(t1) & np.isfinite(t0), float(ds["t_end"].values[case]), t1)
    ok = np.isfinite(t0) & (t0 >= (ds.attrs["t_steady"] if steady else -1.0))
    if not ok.any():
        return math.nan, math.nan, math.nan, 0
    dur = np.where(ok, t1 - t0, -1.0)
    j = int(np.argmax(dur))
    return (float(t0[j]), float(t1[j]), float(ds["stick_angle"].values[case, j]),
            int(ds["stick_on_barrier"].values[case, j]))


def restoring_curve(model: Mapping, phi_deg: np.ndarray) -> np.ndarray:
    """Gamma(phi) (s^-2) of the config's model block on angles in degrees."""
    p = model_params(model)
    return restoring_moment(np.radians(phi_deg), p.omega_n, p.c3, p.c5)


# --------------------------------------------------------------------------- #
# 3. The workflow's view of the config block ``experiment``
# --------------------------------------------------------------------------- #
FIGURE_KINDS = ("time_history", "fft", "phase", "morlet", "sticking", "reduction", "friction",
                "free_decay", "restitution")
LAW_NAMES = ("constant", "velocity")


def figure_responses(entry: Mapping) -> list[tuple[float, str]]:
    """The (motor speed, restitution law) prediction runs a figure entry draws."""
    kind = entry["kind"]
    if kind in ("time_history", "fft", "phase", "morlet", "sticking"):
        return [(float(entry["motor_speed"]), entry.get("law", "constant"))]
    if kind == "reduction":
        return [(float(m), law) for m in entry["motor_speeds"] for law in entry.get("laws", LAW_NAMES)]
    if kind == "restitution":
        return [(float(m), "velocity") for m in entry["motor_speeds"]]
    return []


def check_config(cfg: Mapping) -> None:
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
        if entry["kind"] in ("time_history", "fft", "phase", "morlet", "sticking") \
                and entry.get("motor_speed") is None:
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


def workflow_targets(cfg: Mapping | None) -> list[str]:
    """Figures, captions and tables of the chapter-5 study (none without a config block)."""
    if not cfg:
        return []
    figs = list(cfg["figures"])
    return ([f"results/figures/{f}.png" for f in figs]
            + [f"workflow/report/{f}.rst" for f in figs]
            + ["results/tables/experiment_identification.csv",
               "results/tables/experiment_predictions.csv",
               "results/tables/experiment_sensitivity.csv"])


def all_response_files(cfg: Mapping | None) -> list[str]:
    """Every prediction run: each motor speed with each restitution law."""
    return [response_file(m, law) for m in (cfg or {}).get("motor_speeds", [])
            for law in LAW_NAMES]


def figure_input_files(cfg: Mapping, fig: str) -> dict[str, list[str]]:
    """Named workflow inputs of a figure: its prediction runs, sensitivity, free decay."""
    entry = cfg["figures"][fig]
    kind = entry["kind"]
    return {
        "responses": [response_file(m, law) for m, law in figure_responses(entry)],
        "sensitivity": ["results/experiment/sensitivity.nc"] if kind == "reduction" else [],
        "free_decay": ["results/experiment/free_decay.nc"] if kind == "free_decay" else [],
    }


def caption_text(rst_path, cfg: Mapping) -> str:
    """A figure's caption file (thesis number and caption, replication note) and one
    RST sentence with the settings of its runs, taken from the config."""
    from pathlib import Path  # noqa: PLC0415

    text = Path(rst_path).read_text(encoding="utf-8").strip()
    sim, cal, m = cfg["simulation"], cfg["calibration"], cfg["model"]
    note = (f"*Run:* eq. 5.12 / 5.17 ({m['formulation']} form) with ζ = {m['zeta']:g}, "
            f"ω\\ :sub:`n` = {m['omega_n']:g} rad/s, a = {m['a']:g}, N\\ :sub:`eff` = "
            f"{m['n_eff']:g} s\\ :sup:`-2`, C\\ :sub:`3` = {m['c3']:g}, C\\ :sub:`5` = "
            f"{m['c5']:g} s\\ :sup:`-2`, e = {m['e']:g} (or eq. 5.23 with c\\ :sub:`1` = "
            f"{m['c1']:g}, c\\ :sub:`2` = {m['c2']:g}); wave amplitude calibrated at "
            f"N\\ :sub:`m` = {cal['motor_speed']:g} rad/s to the span {cal['span_deg'][0]:g} "
            f"to {cal['span_deg'][1]:g} deg; {sim['periods']} principal wave periods from rest "
            f"(waves built up over {cfg['excitation']['ramp_periods']:g}), the first "
            f"{sim['transient']} discarded, {sim['steps_per_period']} RK4 steps per period.")
    return f"{text}\n\n{note}"
