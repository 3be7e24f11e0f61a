"""The studies of thesis section 4.5: eqdamp against Model 2 (Figs. 4.36-4.54).

:func:`compare_run` integrates rk, model2 and eqdamp under both readings of the
equivalent damping (:data:`~roll.eqdamp.series.SERIES`) from one initial condition and
stores the records, energies (eq. 4.32), steady-state impact counts and errors
(eqs. 4.33-4.34) (Figs. 4.36-4.46); :func:`error_surface` maps the errors over
(q_i, nu, e) (Figs. 4.47-4.54); :func:`sensitivity` varies the initial condition, the
record length and n for the three errors the thesis quotes (section 4.5.3.1), which
:func:`roll.eqdamp.tables.quoted_errors_table` tabulates.

The initial condition is the thesis's (z0, z0'): q0 = q_i + z0, q0' = z0'.  Model 2 is
the reference E_I throughout (errata entry 15).  Nothing here knows of Snakemake.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import xarray as xr

from roll.eqdamp.errors import (
    DEFINITION_TEXT,
    ERROR_DEFINITIONS,
    WINDOW_TEXT,
    WINDOWS,
    energy,
    record_errors,
    sample_indices,
    steady_impacts,
)
from roll.eqdamp.series import (
    READING_TEXT,
    REFERENCE,
    SERIES,
    STUDY_PHYSICS_KEYS,
    SURFACE_SERIES,
    check_run,
    run_params,
)
from roll.eqdamp.theory import zeta_eq, zeta_eq_limit
from roll.integrate.trajectory import simulate
from roll.io import var_attrs
from roll.params import EQDAMP_READINGS, Numerics, ParameterError, check_periods, check_range

__all__ = ["compare_run", "error_surface", "sensitivity"]


def _simulate(params, z0, dz0, periods, numerics):
    q0 = params.qi + z0
    return simulate(params, q0, dz0, periods, numerics, dense=True)


def _energy_of(traj, c3, c5):
    return energy(traj.dense[:, 0], traj.dense[:, 1], c3, c5)


def compare_run(qi: float, nu: float, a: float, e: float, z0: float = 0.01, dz0: float = 0.01,
                periods: int = 600, transient: int = 300, n_per_period: int = 32,
                physics: Mapping | None = None, numerics: Numerics = Numerics(),
                series: Sequence[str] = tuple(SERIES)) -> xr.Dataset:
    """rk, model2 and eqdamp (both readings) from one initial condition.

    The initial condition is the thesis's (z0, z0'): q0 = q_i + z0, q0' = z0'.
    Returns a dataset with dims (series, tau): ``q``, ``dq``, ``energy`` (eq. 4.32)
    on the dense grid, and per series the steady-state impact count and rate, an
    ``impacts_in_steady_state`` flag, the steady-state range of q, the resulting
    epsilon = q_i / max q and eq. 4.28's zeta_eq at it, and the four errors of
    the series' energy against Model 2's (:func:`record_errors`).
    """
    periods, transient = check_run(z0, dz0, periods, transient, n_per_period, numerics)
    series = list(series)
    unknown = [s for s in series if s not in SERIES]
    if not series or unknown:
        raise ParameterError(f"series = {series!r}: allowed a non-empty subset of {tuple(SERIES)}",
                             "series")
    if REFERENCE not in series:
        series.insert(0, REFERENCE)
    N = numerics.steps_per_period
    trajs = {}
    for name in series:
        model, reading = SERIES[name]
        trajs[name] = _simulate(run_params(physics, model, qi, nu, a, e, reading), z0, dz0,
                                periods, numerics)
    p0 = trajs[REFERENCE].params
    c3, c5 = p0.c3, p0.c5
    E = {s: _energy_of(t, c3, c5) for s, t in trajs.items()}
    n_t = periods * N + 1
    k0 = transient * N
    per = {key: [] for key in ("imp", "rate", "qmin", "qmax", "caps", "zeff", "err")}
    for s in series:
        t = trajs[s]
        count, rate = steady_impacts(t, transient)
        q_ss = t.dense[k0:, 0]
        per["imp"].append(count)
        per["rate"].append(rate)
        per["qmin"].append(float(np.min(q_ss)) if np.all(np.isfinite(q_ss)) else math.nan)
        per["qmax"].append(float(np.max(q_ss)) if np.all(np.isfinite(q_ss)) else math.nan)
        per["caps"].append(int(t.capsized))
        per["zeff"].append(t.params.zeta_effective)
        per["err"].append(record_errors(E[REFERENCE], E[s], N, n_per_period, periods, transient))
    qmax = np.asarray(per["qmax"])
    eps = np.where(qmax > abs(qi), qi / np.where(qmax > 0, qmax, np.nan), np.nan)
    zeq = np.array([zeta_eq(e, x) if np.isfinite(x) else np.nan for x in eps])
    ds = xr.Dataset(
        {
            "q": (("series", "tau"), np.stack([trajs[s].dense[:n_t, 0] for s in series]),
                  var_attrs("1", "roll angle q = phi / phi_c")),
            "dq": (("series", "tau"), np.stack([trajs[s].dense[:n_t, 1] for s in series]),
                   var_attrs("1", "roll rate q' = dq/dtau")),
            "energy": (("series", "tau"), np.stack([E[s][:n_t] for s in series]),
                       var_attrs("1", "total energy E(q, q') of the free undamped system, eq. 4.32")),
            "impacts_steady": ("series", np.asarray(per["imp"], dtype=np.int64), var_attrs(
                "1", "number of impacts after the transient")),
            "impacts_per_period_steady": ("series", np.asarray(per["rate"]), var_attrs(
                "1", "impacts per forcing period after the transient")),
            "impacts_in_steady_state": ("series", (np.asarray(per["imp"]) > 0).astype(np.int8),
                                        var_attrs("1", "the series impacts after the transient",
                                               flag_values=np.array([0, 1], np.int8),
                                               flag_meanings="no_impact impacts")),
            "q_min_steady": ("series", np.asarray(per["qmin"]),
                             var_attrs("1", "smallest roll angle after the transient")),
            "q_max_steady": ("series", np.asarray(per["qmax"]),
                             var_attrs("1", "largest roll angle after the transient (amplitude phi_A)")),
            "epsilon_steady": ("series", eps, var_attrs(
                "1", "epsilon = q_i / max q after the transient (NaN if max q <= |q_i|)")),
            "zeta_eq_steady": ("series", zeq, var_attrs(
                "1", "eq. 4.28 at epsilon_steady (to compare with the limit (1-e^2)/(2 pi))")),
            "zeta_effective": ("series", np.asarray(per["zeff"]), var_attrs(
                "1", "linear damping coefficient of the integrated equation (zeta-bar + equivalent term)")),
            "capsized": ("series", np.asarray(per["caps"], dtype=np.int8), var_attrs(
                "1", "capsize flag", flag_values=np.array([0, 1], np.int8),
                flag_meanings="safe capsized")),
        },
        coords={
            "series": ("series", np.array(series), var_attrs("1", "model and equivalent-damping reading")),
            "tau": ("tau", np.arange(n_t) * p0.period / N,
                    var_attrs("1", "nondimensional time tau = omega_n t")),
        },
    )
    for key in per["err"][0]:
        definition, window = key.split("_")
        ds[f"error_{key}"] = ("series", np.array([err[key] for err in per["err"]]), var_attrs(
            "1", f"energy error against Model 2, {DEFINITION_TEXT[definition]}, {WINDOW_TEXT[window]}"))
    ds.attrs = {
        "title": "equivalent damping study: rk, Model 2 and eqdamp from one initial condition",
        "qi": float(qi), "nu": float(nu), "a": float(a), "e": float(e), "z0": float(z0),
        "dz0": float(dz0), "q0": float(qi + z0), "dq0": float(dz0), "periods": periods,
        "transient": transient, "n_per_period": int(n_per_period), "steps_per_period": N,
        "zeta_eq_limit": zeta_eq_limit(e),
        **{k: getattr(p0, k) for k in STUDY_PHYSICS_KEYS},
    }
    return ds


def error_surface(qi: Sequence[float], a: Sequence[float], nu: Sequence[float],
                  e: Sequence[float], z0: float = 0.01, dz0: float = 0.01, periods: int = 400,
                  transient: int = 200, n_per_period: int = 32,
                  physics: Mapping | None = None, numerics: Numerics = Numerics(),
                  numerical_floor: bool = True, progress=None) -> xr.Dataset:
    """Energy error of eqdamp against Model 2 over (q_i, nu, e) (Figs. 4.47-4.54).

    ``a[k]`` is the excitation amplitude used with ``qi[k]`` (the thesis uses 0.08,
    and 0.06 for q_i = -0.4).  Every grid point integrates Model 2 and eqdamp under
    both readings from (z0, z0') and stores, with dims (qi, nu, e),
    ``error_<printed|rms>_<whole|steady>_<pi|2pi>`` (fractions), the steady-state
    impacts per period of each model and capsize flags (errors are NaN where a
    run capsized).  With ``numerical_floor`` R.K. is integrated too and
    ``floor_<printed|rms>_<whole|steady>`` holds its error against Model 2: the two
    are the same physics, so this is the numerical floor of the comparison - large
    where the motion is chaotic and rounding-level differences grow.
    ``progress(i, n)`` is called after each grid point if given.
    """
    qi = np.asarray(qi, dtype=float).ravel()
    a = np.asarray(a, dtype=float).ravel()
    nu = np.asarray(nu, dtype=float).ravel()
    e = np.asarray(e, dtype=float).ravel()
    for name, arr in (("qi", qi), ("a", a), ("nu", nu), ("e", e)):
        if arr.size == 0:
            raise ParameterError(f"{name} must hold at least one value: allowed length [1, inf)", name)
    if a.size != qi.size:
        raise ParameterError(f"a has {a.size} values for {qi.size} values of qi: allowed equal lengths", "a")
    periods, transient = check_run(z0, dz0, periods, transient, n_per_period, numerics)
    for k in range(qi.size):  # validate every parameter before the first run
        for x in nu:
            for y in e:
                run_params(physics, "model2", float(qi[k]), float(x), float(a[k]), float(y))
    N = numerics.steps_per_period
    shape = (qi.size, nu.size, e.size)
    err = {f"{d}_{w}_{r}": np.full(shape, np.nan)
           for d in ERROR_DEFINITIONS for w in WINDOWS for r in EQDAMP_READINGS}
    series = SURFACE_SERIES + (("rk",) if numerical_floor else ())
    floor = {f"{d}_{w}": np.full(shape, np.nan) for d in ERROR_DEFINITIONS for w in WINDOWS}
    rate = {s: np.full(shape, np.nan) for s in series}
    caps = {s: np.zeros(shape, np.int8) for s in series}
    total, done = qi.size * nu.size * e.size, 0
    for i in range(qi.size):
        for j in range(nu.size):
            for k in range(e.size):
                E, idx = {}, (i, j, k)
                for s in series:
                    model, reading = SERIES[s]
                    t = _simulate(run_params(physics, model, float(qi[i]), float(nu[j]),
                                             float(a[i]), float(e[k]), reading),
                                  z0, dz0, periods, numerics)
                    E[s] = _energy_of(t, t.params.c3, t.params.c5)
                    rate[s][idx] = steady_impacts(t, transient)[1]
                    caps[s][idx] = int(t.capsized)
                for r in EQDAMP_READINGS:
                    res = record_errors(E[REFERENCE], E[f"eqdamp_{r}"], N, n_per_period,
                                        periods, transient)
                    for key, val in res.items():
                        err[f"{key}_{r}"][idx] = val
                if numerical_floor:
                    res = record_errors(E[REFERENCE], E["rk"], N, n_per_period, periods, transient)
                    for key, val in res.items():
                        floor[key][idx] = val
                done += 1
                if progress is not None:
                    progress(done, total)
    dims = ("qi", "nu", "e")
    data = {}
    for key, arr in err.items():
        d, w, r = key.split("_")
        data[f"error_{key}"] = (dims, arr, var_attrs(
            "1", f"energy error of eqdamp ({READING_TEXT[r]}) against Model 2, "
                 f"{DEFINITION_TEXT[d]}, {WINDOW_TEXT[w]}", eqdamp_reading=r, error_definition=d,
            window=w))
    if numerical_floor:
        for key, arr in floor.items():
            d, w = key.split("_")
            data[f"floor_{key}"] = (dims, arr, var_attrs(
                "1", f"energy error of R.K. against Model 2 (numerical floor), {DEFINITION_TEXT[d]}, "
                     f"{WINDOW_TEXT[w]}", error_definition=d, window=w))
    for s in series:
        data[f"impacts_per_period_{s}"] = (dims, rate[s], var_attrs(
            "1", f"impacts per forcing period after the transient, {s}"))
        data[f"capsized_{s}"] = (dims, caps[s], var_attrs(
            "1", f"capsize flag, {s}", flag_values=np.array([0, 1], np.int8),
            flag_meanings="safe capsized"))
    p0 = run_params(physics, "model2", float(qi[0]), float(nu[0]), float(a[0]), float(e[0]))
    return xr.Dataset(
        data,
        coords={
            "qi": ("qi", qi, var_attrs("1", "barrier angle q_i")),
            "nu": ("nu", nu, var_attrs("1", "excitation frequency ratio nu = Omega / omega_n")),
            "e": ("e", e, var_attrs("1", "coefficient of restitution")),
            "a": ("qi", a, var_attrs("1", "excitation amplitude used with each q_i")),
        },
        attrs={
            "title": "energy error of the equivalent damping method against Model 2 (eqs. 4.32-4.34)",
            "z0": float(z0), "dz0": float(dz0), "periods": periods, "transient": transient,
            "n_per_period": int(n_per_period), "steps_per_period": N,
            **{k: getattr(p0, k) for k in STUDY_PHYSICS_KEYS},
        },
    )


def sensitivity(cases: Mapping[str, Mapping], z0: float = 0.01, dz0: float = 0.01,
                periods: int = 600, transient: int = 300, n_per_period: int = 32,
                record_periods: Sequence[int] = (10, 20, 50, 100, 200, 600, 1000),
                n_values: Sequence[int] = (1, 4, 16, 32),
                ic_z0: Sequence[float] = (0.01,), ic_dz0: Sequence[float] = (0.01,),
                physics: Mapping | None = None,
                numerics: Numerics = Numerics()) -> xr.Dataset:
    """How the quoted errors depend on record length, n and initial condition.

    ``cases`` maps a name to ``{qi, nu, a, e, window, thesis_percent}`` (window
    "whole" or "steady": the record part the thesis's statement refers to).  For
    each case and reading:

    * ``record_*`` (dim ``record``): the nominal initial condition over records of
      ``record_periods`` periods; the steady state is the part after
      round(P x transient / periods) periods (the nominal transient fraction);
    * ``nsamp_*`` (dim ``n``): the nominal record sampled with n points per period;
    * ``ic_*`` (dims ``ic_z0``, ``ic_dz0``): the nominal record from other initial
      conditions, with the steady-state impact rates of Model 2 and eqdamp;
    * ``nominal_*``: the nominal record, initial condition and n;
    * ``floor_*``: R.K. against Model 2 over the nominal record (the same physics:
      the numerical floor of the comparison);
    * ``upright_*``: the nominal record from q0 = z0 (measured from the upright
      position) instead of q0 = q_i + z0 - a reading of the thesis's initial
      condition that would put the ship near upright rather than at the barrier.
    """
    periods, transient = check_run(z0, dz0, periods, transient, n_per_period, numerics)
    names = list(cases)
    if not names:
        raise ParameterError("cases must hold at least one case: allowed length [1, inf)", "cases")
    rec = [check_periods("record_periods", int(p), 2) for p in record_periods]
    nvals = [int(n) for n in n_values]
    for n in nvals:
        sample_indices(numerics.steps_per_period, n, periods)
    if not rec or not nvals:
        raise ParameterError("record_periods and n_values must not be empty", "record_periods")
    z0s = [check_range("ic_z0", x, 0.0, None, hi_open=True) for x in ic_z0]
    dz0s = [check_range("ic_dz0", x, -10.0, 10.0) for x in ic_dz0]
    if not z0s or not dz0s:
        raise ParameterError("ic_z0 and ic_dz0 must not be empty", "ic_z0")
    for name in names:
        c = cases[name]
        if c.get("window") not in WINDOWS:
            raise ParameterError(f"cases.{name}.window = {c.get('window')!r} is not one of {WINDOWS}",
                                 f"cases.{name}.window")
        run_params(physics, "model2", c["qi"], c["nu"], c["a"], c["e"])
    N = numerics.steps_per_period
    R = EQDAMP_READINGS
    nc, nr = len(names), len(R)
    keys = [f"{d}_{w}" for d in ERROR_DEFINITIONS for w in WINDOWS]
    out = {f"record_{k}": np.full((nc, nr, len(rec)), np.nan) for k in keys}
    out.update({f"nsamp_{k}": np.full((nc, nr, len(nvals)), np.nan) for k in keys})
    out.update({f"ic_{k}": np.full((nc, nr, len(z0s), len(dz0s)), np.nan) for k in keys})
    out.update({f"nominal_{k}": np.full((nc, nr), np.nan) for k in keys})
    out.update({f"upright_{k}": np.full((nc, nr), np.nan) for k in keys})
    up_rate = np.full((nc, 1 + nr), np.nan)
    floor = {k: np.full(nc, np.nan) for k in keys}
    ic_rate_ref = np.full((nc, len(z0s), len(dz0s)), np.nan)
    ic_rate_eq = np.full((nc, nr, len(z0s), len(dz0s)), np.nan)
    nom_rate = np.full((nc, 1 + nr), np.nan)
    p_long = max(max(rec), periods)

    def runs(c, zz, dd, P):
        trajs = {}
        for s in SURFACE_SERIES:
            model, reading = SERIES[s]
            trajs[s] = _simulate(run_params(physics, model, c["qi"], c["nu"], c["a"], c["e"],
                                            reading), zz, dd, P, numerics)
        return trajs

    for ci, name in enumerate(names):
        c = cases[name]
        trajs = runs(c, z0, dz0, p_long)
        E = {s: _energy_of(t, t.params.c3, t.params.c5) for s, t in trajs.items()}
        for ri, r in enumerate(R):
            Eq = E[f"eqdamp_{r}"]
            for pi_, P in enumerate(rec):
                tr = int(round(P * transient / periods))
                tr = min(max(tr, 0), P - 1)
                res = record_errors(E[REFERENCE], Eq, N, n_per_period, P, tr)
                for k in keys:
                    out[f"record_{k}"][ci, ri, pi_] = res[k]
            for ni, n in enumerate(nvals):
                res = record_errors(E[REFERENCE], Eq, N, n, periods, transient)
                for k in keys:
                    out[f"nsamp_{k}"][ci, ri, ni] = res[k]
            res = record_errors(E[REFERENCE], Eq, N, n_per_period, periods, transient)
            for k in keys:
                out[f"nominal_{k}"][ci, ri] = res[k]
        # steady-state impact rates of the nominal record (its first `periods` periods)
        t0 = transient * trajs[REFERENCE].params.period
        t1 = periods * trajs[REFERENCE].params.period
        for si, s in enumerate(SURFACE_SERIES):
            it = trajs[s].impact_time
            nom_rate[ci, si] = np.count_nonzero((it >= t0) & (it < t1)) / (periods - transient)
        rk = _simulate(run_params(physics, "rk", c["qi"], c["nu"], c["a"], c["e"]), z0, dz0,
                       periods, numerics)
        res = record_errors(E[REFERENCE][: periods * N + 1], _energy_of(rk, rk.params.c3, rk.params.c5),
                            N, n_per_period, periods, transient)
        for k in keys:
            floor[k][ci] = res[k]
        tr_up = runs(c, z0 - c["qi"], dz0, periods)
        Eu = {s: _energy_of(t, t.params.c3, t.params.c5) for s, t in tr_up.items()}
        for ri, r in enumerate(R):
            res = record_errors(Eu[REFERENCE], Eu[f"eqdamp_{r}"], N, n_per_period, periods, transient)
            for k in keys:
                out[f"upright_{k}"][ci, ri] = res[k]
        for si, s in enumerate(SURFACE_SERIES):
            up_rate[ci, si] = steady_impacts(tr_up[s], transient)[1]
        for zi, zz in enumerate(z0s):
            for di, dd in enumerate(dz0s):
                tr_ic = runs(c, zz, dd, periods)
                Ei = {s: _energy_of(t, t.params.c3, t.params.c5) for s, t in tr_ic.items()}
                ic_rate_ref[ci, zi, di] = steady_impacts(tr_ic[REFERENCE], transient)[1]
                for ri, r in enumerate(R):
                    res = record_errors(Ei[REFERENCE], Ei[f"eqdamp_{r}"], N, n_per_period,
                                        periods, transient)
                    for k in keys:
                        out[f"ic_{k}"][ci, ri, zi, di] = res[k]
                    ic_rate_eq[ci, ri, zi, di] = steady_impacts(tr_ic[f"eqdamp_{r}"], transient)[1]
    data = {}
    dims = {"record": ("case", "reading", "record"), "nsamp": ("case", "reading", "n"),
            "ic": ("case", "reading", "ic_z0", "ic_dz0"), "nominal": ("case", "reading"),
            "upright": ("case", "reading")}
    what = {"record": "against record length", "nsamp": "against samples per period",
            "ic": "against initial condition", "nominal": "nominal record and initial condition",
            "upright": "nominal record from q0 = z0 instead of q_i + z0"}
    for key, arr in out.items():
        part, d, w = key.split("_")
        data[f"{part}_error_{d}_{w}"] = (dims[part], arr, var_attrs(
            "1", f"energy error against Model 2 ({what[part]}), {DEFINITION_TEXT[d]}, {WINDOW_TEXT[w]}"))
    data["ic_impacts_per_period_model2"] = (("case", "ic_z0", "ic_dz0"), ic_rate_ref, var_attrs(
        "1", "Model 2 impacts per forcing period after the transient"))
    data["ic_impacts_per_period_eqdamp"] = (("case", "reading", "ic_z0", "ic_dz0"), ic_rate_eq,
                                            var_attrs("1", "eqdamp impacts per forcing period after the transient"))
    data["nominal_impacts_per_period"] = (("case", "model"), nom_rate, var_attrs(
        "1", "impacts per forcing period after the transient, nominal run"))
    for k, arr in floor.items():
        d, w = k.split("_")
        data[f"floor_error_{d}_{w}"] = ("case", arr, var_attrs(
            "1", f"energy error of R.K. against Model 2 (numerical floor), nominal run, "
                 f"{DEFINITION_TEXT[d]}, {WINDOW_TEXT[w]}"))
    data["upright_impacts_per_period"] = (("case", "model"), up_rate, var_attrs(
        "1", "impacts per forcing period after the transient, run from q0 = z0"))
    data["thesis_error"] = ("case", np.array([float(cases[n]["thesis_percent"]) / 100 for n in names]),
                            var_attrs("1", "error quoted by the thesis (section 4.5.3.1)"))
    data["steady_window"] = ("case", np.array([int(cases[n]["window"] == "steady") for n in names],
                                              np.int8),
                             var_attrs("1", "record part of the thesis statement",
                                    flag_values=np.array([0, 1], np.int8),
                                    flag_meanings="whole_record steady_state"))
    for key in ("qi", "nu", "a", "e"):
        data[f"case_{key}"] = ("case", np.array([float(cases[n][key]) for n in names]),
                               var_attrs("1", f"{key} of the case"))
    p0 = run_params(physics, "model2", cases[names[0]]["qi"], cases[names[0]]["nu"],
                    cases[names[0]]["a"], cases[names[0]]["e"])
    return xr.Dataset(
        data,
        coords={
            "case": ("case", np.array(names), var_attrs("1", "quoted error (thesis section 4.5.3.1)")),
            "reading": ("reading", np.array(R), var_attrs("1", "equivalent damping reading")),
            "record": ("record", np.array(rec), var_attrs("1", "record length in forcing periods")),
            "n": ("n", np.array(nvals), var_attrs("1", "error samples per forcing period")),
            "ic_z0": ("ic_z0", np.array(z0s), var_attrs("1", "initial z0 = q0 - q_i")),
            "ic_dz0": ("ic_dz0", np.array(dz0s), var_attrs("1", "initial z0' = q0'")),
            "model": ("model", np.array(SURFACE_SERIES), var_attrs("1", "model and reading")),
        },
        attrs={
            "title": "sensitivity of the quoted equivalent-damping errors",
            "z0": float(z0), "dz0": float(dz0), "periods": periods, "transient": transient,
            "n_per_period": int(n_per_period), "steps_per_period": N,
            **{k: getattr(p0, k) for k in STUDY_PHYSICS_KEYS},
        },
    )
