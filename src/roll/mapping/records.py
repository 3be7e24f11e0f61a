"""The settled record of a response panel: the window the regime classifier classified.

A response row (thesis Figs. 3.5-3.8, 4.2-4.9, 4.17-4.20) names a regime; the
record drawn must be that regime, not the transient before it.  Periodic orbits
here contract slowly and chaotic transients last thousands of periods (elastic
impact at nu = 0.88, a = 0.084 from (z0, z0') = (0.01, 0.03), thesis Fig. 4.5(a),
is chaotic for some 2000 periods before it settles on a period-4 orbit), so a
fixed transient does not do.  :func:`settled_record`

1. classifies the initial condition with :func:`roll.analysis.classify.classify_batch`
   (adaptive settling, period test, Lyapunov exponent);
2. starts the record at the classifier's settling time ``settle_periods``, from the
   very state its last final run began at (``Classification.start_state``, the
   physical (q, q') at tau = settle T): a re-integration from the initial condition
   would part from the classifier's run after a chaotic transient, where round-off
   grows by e^0.4 a period, and could show another attractor;
3. records ``periods`` forcing periods from there with dense output, on the absolute
   time axis (tau from settle T, period index from settle: the forcing is
   T-periodic, so the record is the run's continuation).

A run classified ``rollover`` is recorded from the initial condition up to its
capsize (the last ``periods`` periods before it, the rest integrated without
dense output); a run that never settled (``unresolved``) is recorded after its
classifier's last look and says so.  The classification is stored in the
dataset's attributes (``regime``, ``record_start_period``, ...), which
:func:`roll.pipeline.responses.regime_note` turns into the line a row title shows.
"""
from __future__ import annotations

import json
import math
from collections.abc import Mapping

import numpy as np
import xarray as xr

from roll.analysis.classify import TRANSIENT_KINDS, ClassifySettings, classify_batch
from roll.analysis.regimes import REGIMES, describe_regime
from roll.integrate.trajectory import check_initial_condition, simulate, trajectory_dataset
from roll.params import Numerics, ParameterError, RollParams, check_periods

__all__ = ["settled_record", "record_arguments", "REGIME_ATTRS"]

#: Attributes :func:`settled_record` adds to the trajectory dataset.
REGIME_ATTRS = ("regime", "regime_code", "regime_period", "regime_impacts_per_cycle",
                "regime_lyapunov", "regime_settled", "transient_kind", "settle_periods",
                "periods_classified", "capsize_period", "record_start_period", "classifier")


def _shifted(ds: xr.Dataset, start: int, T: float) -> xr.Dataset:
    """``ds`` on the absolute time axis of a record that began at period ``start``."""
    if start == 0:
        return ds
    t0 = start * T
    out = ds.assign_coords(period=ds["period"] + start)
    if "tau" in ds.coords:
        out = out.assign_coords(tau=ds["tau"] + t0)
    out["impact_time"] = ds["impact_time"] + t0
    out["capsize_time"] = ds["capsize_time"] + t0
    for name in ("period", "tau", "impact_time", "capsize_time"):
        if name in out.variables:
            out[name].attrs = dict(ds[name].attrs)
    return out


def settled_record(params: RollParams, q0: float, dq0: float, periods: int,
                   numerics: Numerics = Numerics(),
                   settings: ClassifySettings = ClassifySettings()) -> xr.Dataset:
    """Classify (q0, q0') and record ``periods`` forcing periods of what was classified
    (module docstring); returns the :func:`roll.integrate.trajectory.trajectory_dataset`
    of the record with the classification in its attributes (:data:`REGIME_ATTRS`;
    ``transient`` = ``record_start_period``, the periods discarded)."""
    periods = check_periods("periods", periods, 1)
    c = classify_batch(params, [q0], [dq0], numerics, settings, threads=1, n_samples=1).row(0)
    T = params.period
    name = REGIMES[c["regime"]]
    capsize_period = -1
    start_state = np.asarray(c["start_state"], dtype=float)
    if name == "rollover":
        capsize_period = int(math.floor(c["capsize_time"] / T))
        start, native0 = max(capsize_period + 1 - periods, 0), None
        if start > 0:
            pre = simulate(params, q0, dq0, start, numerics, dense=False)
            if pre.capsized:  # this run capsized earlier than the classifier's: show it whole
                start = 0
            else:
                native0 = pre.final_native
        traj = simulate(params, q0, dq0, periods, numerics, native0=native0)
    elif np.all(np.isfinite(start_state)):
        start = int(c["settle_periods"])
        traj = simulate(params, float(start_state[0]), float(start_state[1]), periods, numerics)
    else:  # no final run (the integration overflowed): the run from the initial condition
        start = 0
        traj = simulate(params, q0, dq0, periods, numerics)
    ds = _shifted(trajectory_dataset(traj), start, T)
    ds.attrs.update(
        q0=float(q0), dq0=float(dq0), z0=float(q0) - params.qi, dz0=float(dq0),
        record_q0=float(traj.q0), record_dq0=float(traj.dq0),
        regime=describe_regime(c["regime"], c["period"], c["impacts_per_cycle"]),
        regime_code=int(c["regime"]), regime_period=int(c["period"]),
        regime_impacts_per_cycle=int(c["impacts_per_cycle"]),
        regime_lyapunov=float(c["lyapunov"]),
        regime_settled=int(name != "unresolved"),
        transient_kind=TRANSIENT_KINDS[int(c["transient_kind"])],
        settle_periods=int(c["settle_periods"]), periods_classified=int(c["periods_total"]),
        capsize_period=capsize_period, record_start_period=int(start), transient=int(start),
        classifier=json.dumps(settings.as_dict()),
        title=f"settled roll record, model {params.model}",
    )
    return ds


def record_arguments(case: Mapping) -> dict:
    """Keyword arguments of :func:`settled_record` for a settled case of
    :func:`roll.pipeline.responses.figure_cases` (``params``, ``q0``, ``dq0``,
    ``periods``, ``numerics``, ``settings``); every value is range-checked, errors
    name the key."""
    params = RollParams(**{k: case[k] for k in RollParams.field_names()})
    q0, dq0 = params.qi + float(case["z0"]), float(case["dz0"])
    check_initial_condition(params, q0, dq0)
    try:
        settings = ClassifySettings.from_mapping(case.get("classifier") or {})
    except ParameterError as err:
        raise ParameterError(f"responses.classifier: {err}") from None
    return {"params": params, "q0": q0, "dq0": dq0,
            "periods": check_periods("periods", case["periods"], 1),
            "numerics": Numerics(case["steps_per_period"], case["max_events_per_step"]),
            "settings": settings}
