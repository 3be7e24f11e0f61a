"""Predictions of the chapter-5 experiment with the dimensional model (thesis Secs. 5.4-5.5).

The measured records of the thesis's experiment are not available, so the chapter's
figures are predictions of :mod:`roll.experiment.model` from the config's ``model``
and ``excitation`` blocks (:func:`model_params`, :func:`wave_excitation`):
:func:`calibrate_wave_amplitude` finds the principal wave amplitude for which the
free response at N_m = 2.4 rad/s spans the reported range (errata 28);
:func:`predict_responses` runs every barrier angle at one motor speed and one
restitution law (constant e or eq. 5.23); :func:`excitation_sensitivity` repeats it at
reduced wave amplitudes; :func:`free_decay` is Fig. 5.28's free vibration from 10 deg
and :func:`free_decay_records` sets the linear eq. 5.18 beside the full eq. 5.12.

A *reading* is one set of model coefficients predicted (the identified model,
:data:`roll.experiment.model.DEFAULT_READING`, or another reading of the thesis's
numbers such as Sec. 5.2.2's omega_n = 4.83 rad/s, errata 24 and 32); each has its
own calibration, and :func:`predict_responses` stores its name in the dataset's
``reading`` attribute.

Units: SI (m, N, s) and angles in degrees at the interface, radians inside.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import xarray as xr

from roll.experiment.model import DEFAULT_READING, ExperimentParams, WaveExcitation
from roll.experiment.records import free_decay_identification, steady_extremes
from roll.experiment.simulate import simulate
from roll.experiment.theory import G
from roll.integrate.kernel import STATUS_MEANINGS
from roll.params import ParameterError, check_range

__all__ = [
    "MODEL_KEYS",
    "model_params",
    "wave_excitation",
    "calibrate_wave_amplitude",
    "predict_responses",
    "excitation_sensitivity",
    "free_decay",
    "free_decay_records",
]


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
    check_range("periods", periods, 2, None, hi_open=True, integer=True)
    check_range("transient", transient, 0, periods, hi_open=True, integer=True)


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
    check_range("n_scan", n_scan, 2, None, hi_open=True, integer=True)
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
        attrs={"title": "chapter-5 calibration of the wave amplitude to the reported roll span",
               "motor_speed": motor_speed, "wave_frequency": wave.omega, "periods": periods,
               "transient": transient, "steps_per_period": steps_per_period,
               "alpha0": wave.alpha0, "wavelength": float(wave.wavelengths()[0])},
    )
    return ds


def predict_responses(model: Mapping, excitation: Mapping, motor_speed: float, eta: float,
                      barriers_deg: Sequence[float], law: str = "constant", periods: int = 120,
                      transient: int = 60, steps_per_period: int = 128, phi0_deg: float = 0.0,
                      max_events: int = 256, reading: str = DEFAULT_READING) -> xr.Dataset:
    """Free response and one run per barrier angle at one motor speed and one
    restitution law (``constant``: e; ``velocity``: eq. 5.23), all from rest at
    ``phi0_deg``.  Dimension ``case`` (0 = no barrier, then ``barriers_deg``).
    ``reading`` names the model's coefficients (attribute ``reading``, beside
    ``omega_n``).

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
            "phi": var(("case", "t"), np.degrees(np.stack([r.phi for r in runs])), "degree",
                       "roll angle"),
            "dphi": var(("case", "t"), np.degrees(np.stack([r.dphi for r in runs])),
                        "degree s-1", "roll rate"),
            "stuck": var(("case", "t"), np.nan_to_num(np.stack([r.stuck for r in runs])).astype(np.int8), "1",
                         "at rest (dry friction or barrier)", flag_values=np.array([0, 1], np.int8),
                         flag_meanings="moving stuck"),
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
            "t": ("t", t, {"units": "s", "long_name": "time t since the start of the run"}),
            "barrier": ("case", np.array([np.nan if b is None else b for b in cases]),
                        {"units": "degree", "long_name": "barrier angle phi_i (NaN: no barrier)"}),
        },
        attrs={"title": f"chapter-5 predicted responses, {law} law, with and without the barrier",
               "motor_speed": motor_speed, "wave_frequency": wave.omega, "eta": eta,
               "law": law, "reading": reading, "omega_n": model_params(model).omega_n,
               "periods": periods, "transient": transient,
               "steps_per_period": steps_per_period, "t_steady": t_min,
               "steps_per_period_effective": max(r.steps_per_period_effective for r in runs),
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
        attrs={"title": "chapter-5 sensitivity of the roll reduction to the wave amplitude",
               "motor_speed": motor_speed, "eta": eta, "periods": periods,
               "transient": transient, "steps_per_period": steps_per_period})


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
        {"phi": ("t", np.degrees(run.phi), {"units": "degree", "long_name": "roll angle"}),
         "dphi": ("t", np.degrees(run.dphi), {"units": "degree s-1", "long_name": "roll rate"}),
         "stuck": ("t", run.stuck.astype(np.int8), {"units": "1", "long_name": "at rest",
                                                    "flag_values": np.array([0, 1], np.int8),
                                                    "flag_meanings": "moving stuck"})},
        coords={"t": ("t", run.t, {"units": "s", "long_name": "time t since the start of the run"})},
        attrs={"phi0_deg": phi0_deg, "n_sticks": run.n_sticks, "n_events": run.n_events},
    )
    return ds.sel(t=slice(0.0, duration + 1e-9))


def free_decay_records(model: Mapping, phi0_deg: float = 10.0, duration: float = 8.0,
                       dt: float = 0.005) -> xr.Dataset:
    """Fig. 5.28: the free decay of the linear eq. 5.18 (identified zeta, omega_n) and
    of the full eq. 5.12 (with dry friction, quadratic damping and quintic restoring)
    from the same initial angle, with the eqs. 5.19-5.21 identification of each."""
    full = model_params(model)
    lin = full.replace(a=0.0, n_eff=0.0, c3=0.0, c5=0.0)
    out = {}
    attrs = {"title": "chapter-5 free decay, linear and full model (Fig. 5.28)",
             "phi0_deg": phi0_deg, "zeta": full.zeta, "omega_n": full.omega_n}
    for name, p in (("linear", lin), ("full", full)):
        ds = free_decay(p, phi0_deg, duration, dt)
        out[f"phi_{name}"] = ds["phi"].assign_attrs(long_name=f"roll angle, {name} model")
        out[f"dphi_{name}"] = ds["dphi"].assign_attrs(long_name=f"roll rate, {name} model")
        try:
            ident = free_decay_identification(ds["t"].values, np.radians(ds["phi"].values),
                                              np.radians(ds["dphi"].values))
            attrs.update({f"{name}_zeta_5_19": ident["zeta_5_19"],
                          f"{name}_zeta_exact": ident["zeta_exact"],
                          f"{name}_omega_n_5_21": ident["omega_n_5_21"],
                          f"{name}_T_nd": ident["T_nd"]})
        except ParameterError as err:
            attrs[f"{name}_identification"] = str(err)
        stuck = ds["stuck"].values
        attrs[f"{name}_rest_time"] = float(ds["t"].values[np.argmax(stuck)]) \
            if stuck.any() and stuck[-1] else math.nan
        attrs[f"{name}_rest_angle"] = float(ds["phi"].values[-1])
    return xr.Dataset(out, attrs=attrs)
