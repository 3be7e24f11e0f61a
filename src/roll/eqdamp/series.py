"""What the equivalent damping study integrates (thesis section 4.5), without integrating.

A *series* is one model under one equivalent-damping reading (``eqdamp_reading``
"pi": (1-e^2) nu / pi, the default; "2pi": eq. 4.31's (1-e^2) nu / (2 pi),
docs/errata.md entry 13): rk (eq. 4.10 in (q, q')), model2 (the Ivanov transform,
the reference E_I of eqs. 4.33-4.34) and eqdamp (eq. 4.31) under both readings.
:func:`run_params` is the :class:`~roll.params.RollParams` of one run,
:func:`check_run` the checks every study applies to its record settings, and
:func:`surface_grid` the (nu, e) grid of an error surface (Figs. 4.47-4.54).

Nothing here imports the integrator, so the config layer (:mod:`roll.pipeline.eqdamp`)
can check a config with it.
"""
from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from roll.eqdamp.errors import sample_indices
from roll.params import (
    PHYSICS_KEYS,
    Numerics,
    ParameterError,
    RollParams,
    check_periods,
    check_range,
)

__all__ = [
    "SERIES",
    "REFERENCE",
    "SURFACE_SERIES",
    "STUDY_PHYSICS_KEYS",
    "READING_TEXT",
    "run_params",
    "check_run",
    "surface_grid",
]

#: Series of a comparison run: name -> (model, eqdamp_reading).
SERIES: dict[str, tuple[str, str]] = {
    "rk": ("rk", "pi"),
    "model2": ("model2", "pi"),
    "eqdamp_pi": ("eqdamp", "pi"),
    "eqdamp_2pi": ("eqdamp", "2pi"),
}
#: The reference solution E_I of eqs. 4.33-4.34.
REFERENCE = "model2"
#: The series of an error surface and of the sensitivity runs (rk only as the floor).
SURFACE_SERIES = ("model2", "eqdamp_pi", "eqdamp_2pi")
#: Long names of the two readings of the equivalent damping.
READING_TEXT = {"pi": "(1-e^2) nu / pi", "2pi": "(1-e^2) nu / (2 pi), eq. 4.31"}
#: The ``physics`` keys a run takes from the config: all of PHYSICS_KEYS but qi and
#: eqdamp_reading, which this study sets per run, and model1_jump (no Model 1 run).
STUDY_PHYSICS_KEYS = tuple(k for k in PHYSICS_KEYS
                           if k not in ("qi", "eqdamp_reading", "model1_jump"))


def run_params(physics: Mapping | None, model: str, qi: float, nu: float, a: float, e: float,
               reading: str = "pi") -> RollParams:
    """:class:`RollParams` of one run: the shared ``physics`` coefficients (zeta,
    gamma, c3, c5, q_capsize, v_stick; defaults where absent) with this study's
    q_i, nu, a, e and equivalent-damping reading."""
    physics = {} if physics is None else physics
    kw = {k: physics[k] for k in STUDY_PHYSICS_KEYS if k in physics}
    return RollParams(model=model, nu=nu, a=a, e=e, qi=qi, eqdamp_reading=reading, **kw)


def check_run(z0, dz0, periods, transient, n_per_period, numerics: Numerics) -> tuple[int, int]:
    """Check the initial condition (z0 >= 0, |z0'| <= 10), the record (``periods`` >= 2,
    0 <= ``transient`` < ``periods``) and that ``n_per_period`` divides the steps per
    period; returns (periods, transient) as ints."""
    check_range("z0", z0, 0.0, None, hi_open=True)
    check_range("dz0", dz0, -10.0, 10.0)
    periods = check_periods("periods", periods, 2)
    transient = check_periods("transient", transient, 0, periods - 1)
    sample_indices(numerics.steps_per_period, n_per_period, periods)
    return periods, transient


def surface_grid(nu_min: float, nu_max: float, nu_step: float, e_min: float, e_max: float,
                 n_e: int) -> tuple[np.ndarray, np.ndarray]:
    """The (nu, e) grid of an error surface: nu from nu_min to nu_max in steps of
    nu_step (end included when it lies on the grid), n_e values of e, evenly
    spaced over [e_min, e_max]."""
    nu_min = check_range("nu_min", nu_min, 0.0, 10.0, lo_open=True)
    nu_max = check_range("nu_max", nu_max, nu_min, 10.0)
    nu_step = check_range("nu_step", nu_step, 0.0, 10.0, lo_open=True)
    e_min = check_range("e_min", e_min, 0.0, 1.0, lo_open=True)
    e_max = check_range("e_max", e_max, e_min, 1.0)
    n_e = check_periods("n_e", n_e, 1, 10000)
    if n_e > 1 and e_max == e_min:
        raise ParameterError(f"e_max = {e_max} must exceed e_min = {e_min} when n_e > 1", "e_max")
    k = int(math.floor((nu_max - nu_min) / nu_step + 1e-9))
    nu = np.round(nu_min + nu_step * np.arange(k + 1), 12)
    e = np.round(np.linspace(e_min, e_max, n_e), 12) if n_e > 1 else np.array([e_min])
    return nu, e
