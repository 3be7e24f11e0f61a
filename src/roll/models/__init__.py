"""The five models as piecewise-smooth systems, behind one dispatch layer.

A model is one module of this package holding its whole contract; the functions
below dispatch on the integer model id of :data:`roll.params.MODEL_ID` (numba
functions) or on the model name (plain Python).  ``model1`` and ``eqdamp`` reuse the
field of ``elastic`` (they differ in the jump factor and the damping); the numba
dispatch sends every id that is not ``model2`` or ``rk`` to ``elastic``.

The contract a new model must meet
----------------------------------
A *mode* is a small int whose bits hold frozen signs (:mod:`roll.models.common`);
the *native state* is two floats (x0, x1); ``p`` is the parameter tuple of
:func:`kernel_params` (indices ``P_*``); ``sv`` is
sin(nu tau).  A model module defines:

Numba functions (``@njit(cache=True)``), the integrator's view of the model:

* ``N_SURFACES``: int, the number of switching surfaces; surface 0 is the barrier
  (its crossing is an impact); the integrator adds capsize as surface N_SURFACES.
* ``rhs(mode, x0, x1, sv, p) -> (dx0, dx1)``: the smooth field of the mode.
* ``surface(mode, k, p) -> (c0, c1, c2)``: switching function k, g = c0 x0 + c1 x1
  + c2, ``g >= 0`` inside the mode (linear in the native state: that is what lets
  :mod:`roll.integrate.events` locate crossings to ``LOCATE_FTOL`` = 1e-13 and
  find grazing ones from a cubic Hermite interpolant); (0, 0, 1) marks a surface
  inactive for these parameters.
* ``event(mode, k, x0, x1, r, p) -> (mode, x0, x1)``: the jump map at a crossing
  of surface k, with the surface coordinate snapped onto the surface; ``r`` is
  the velocity factor ``p[P_R]`` (:func:`restitution`).
* ``q_coeffs(mode, p) -> (a0, a1, a2)``: q = a0 x0 + a1 x1 + a2 (capsize surface).
* ``to_physical(mode, x0, x1, p) -> (q, q')``.
* ``from_physical(q, q', f0, p) -> (mode, x0, x1)``, f0 = q'' (decides the mode
  when q' = 0).
* ``stick_state(p) -> (mode, x0, x1)``: at rest on the barrier, in the mode that
  moves away from it.
* ``screen(mode, x0, x1, y0, y1, k0, k1, e0, e1, p) -> bool`` (``inline="always"``,
  branch-free): the lane kernel's cheap test over one step from (x0, x1) with
  first stage (k0, k1) to (y0, y1) with end slope (e0, e1).  It must be true
  whenever the scalar kernel's candidate test is true for some surface (capsize
  included): g1 < 0, g0 <= 0 moving out, or d0 < 0 < d1 with an interior minimum
  (widening that to "the surface speed changes sign" is allowed); using signs of
  c . k for (c . k) H.  States of idle lanes are NaN: every test must then be
  false.  A screen written without the zero-coefficient terms is exact for
  finite states, as +-0 changes no comparison with 0.
* ``screened_surface(mode, k, p) -> (c0, c1, c2)``: the coefficients the screen is
  written for, for k = 0 .. N_SURFACES (capsize last; NaN for other k).  The lane
  kernel compares them with ``surface`` in every mode and, on any mismatch, puts
  every lane through the exact test (slower, still exact).

* ``to_continuous(mode, x0, x1, parity, K, p) -> (s, v)`` and
  ``from_continuous(s, v, K, p) -> (mode, x0, x1, parity)``: a state that stays
  continuous through impacts, for the separation of Lyapunov exponents
  (:mod:`roll.analysis.lyapunov`).

Plain Python, the parameter layer's view:

* ``restitution(params) -> float``: the velocity factor r of the barrier jump
  (``p[P_R]``, filled in by :func:`kernel_params`).
* ``jump_constant(params) -> float``: a model constant of the jump law handed to
  the kernel as ``p[P_K]`` (Ivanov's K for ``model2``; 0 otherwise).
* ``NATIVE_NAMES``: ((name, long name) of x0, (name, long name) of x1), the
  variable names of the native state in trajectory datasets.
* ``MODE_MEANINGS``: one word per mode 0, 1, ... (the ``flag_meanings`` of the
  ``mode`` variable of trajectory datasets).

A new model also needs its name in :data:`roll.params.MODELS`, a branch in each
numba dispatcher below, and, for the lane kernel's fast path, a constant-id
branch in :func:`roll.integrate.lanes._chunk_step`.
"""
from numba import njit

from roll.models import eqdamp, elastic, model1, model2, rk
from roll.params import MODEL_ID

ELASTIC = MODEL_ID["elastic"]
MODEL1 = MODEL_ID["model1"]
MODEL2 = MODEL_ID["model2"]
RK = MODEL_ID["rk"]
EQDAMP = MODEL_ID["eqdamp"]


@njit(cache=True, inline="always")
def rhs(model, mode, x0, x1, sv, p):
    """Smooth field (dx0, dx1) of the model in ``mode`` (``sv`` = sin(nu tau))."""
    if model == MODEL2:
        return model2.rhs(mode, x0, x1, sv, p)
    if model == RK:
        return rk.rhs(mode, x0, x1, sv, p)
    return elastic.rhs(mode, x0, x1, sv, p)


@njit(cache=True)
def n_surfaces(model):
    """Number of switching surfaces of the model (capsize not counted)."""
    if model == MODEL2:
        return model2.N_SURFACES
    if model == RK:
        return rk.N_SURFACES
    return elastic.N_SURFACES


@njit(cache=True)
def surface(model, mode, k, p):
    """(c0, c1, c2) of switching surface k in ``mode``."""
    if model == MODEL2:
        return model2.surface(mode, k, p)
    if model == RK:
        return rk.surface(mode, k, p)
    return elastic.surface(mode, k, p)


@njit(cache=True)
def q_coeffs(model, mode, p):
    """(a0, a1, a2) with q = a0 x0 + a1 x1 + a2 in ``mode``."""
    if model == MODEL2:
        return model2.q_coeffs(mode, p)
    if model == RK:
        return rk.q_coeffs(mode, p)
    return elastic.q_coeffs(mode, p)


@njit(cache=True)
def to_physical(model, mode, x0, x1, p):
    """Physical (q, q') of a native state."""
    if model == MODEL2:
        return model2.to_physical(mode, x0, x1, p)
    if model == RK:
        return rk.to_physical(mode, x0, x1, p)
    return elastic.to_physical(mode, x0, x1, p)


@njit(cache=True)
def event(model, mode, k, x0, x1, r, p):
    """The jump map at a crossing of surface k: new (mode, x0, x1)."""
    if model == MODEL2:
        return model2.event(mode, k, x0, x1, r, p)
    if model == RK:
        return rk.event(mode, k, x0, x1, r, p)
    return elastic.event(mode, k, x0, x1, r, p)


@njit(cache=True)
def from_physical(model, q, dq, f0, p):
    """Native (mode, x0, x1) of a physical state (f0 = q'')."""
    if model == MODEL2:
        return model2.from_physical(q, dq, f0, p)
    if model == RK:
        return rk.from_physical(q, dq, f0, p)
    return elastic.from_physical(q, dq, f0, p)


@njit(cache=True)
def stick_state(model, p):
    """Native state at rest on the barrier, moving away from it."""
    if model == MODEL2:
        return model2.stick_state(p)
    if model == RK:
        return rk.stick_state(p)
    return elastic.stick_state(p)


@njit(cache=True, inline="always")
def screen(model, mode, x0, x1, y0, y1, k0, k1, e0, e1, p):
    """The model's lane-kernel screen over one step (see the contract above)."""
    if model == MODEL2:
        return model2.screen(mode, x0, x1, y0, y1, k0, k1, e0, e1, p)
    if model == RK:
        return rk.screen(mode, x0, x1, y0, y1, k0, k1, e0, e1, p)
    return elastic.screen(mode, x0, x1, y0, y1, k0, k1, e0, e1, p)


@njit(cache=True)
def screened_surface(model, mode, k, p):
    """The surface coefficients the model's screen is written for."""
    if model == MODEL2:
        return model2.screened_surface(mode, k, p)
    if model == RK:
        return rk.screened_surface(mode, k, p)
    return elastic.screened_surface(mode, k, p)


#: model name -> its module (plain-Python parts of the contract)
MODULES = {"elastic": elastic, "model1": model1, "model2": model2, "rk": rk, "eqdamp": eqdamp}


def restitution(params) -> float:
    """Velocity factor of the barrier jump of ``params.model`` (``p[P_R]``)."""
    return MODULES[params.model].restitution(params)


def jump_constant(params) -> float:
    """The jump-law constant of ``params.model`` handed to the kernel as ``p[P_K]``."""
    return MODULES[params.model].jump_constant(params)


def kernel_params(params) -> tuple:
    """The parameters of ``params`` (a :class:`roll.params.RollParams`) as the float
    tuple the kernels take (``P_*`` indices of :mod:`roll.params`), with the model's
    jump law filled in: ``p[P_R]`` = :func:`restitution`, ``p[P_K]`` = :func:`jump_constant`.

    A tuple, not an array: numba treats it as values that cannot alias the
    kernels' output arrays, which is what lets LLVM vectorise the lane loops.
    Here, not in :mod:`roll.params`, so that the parameter layer imports no model
    (the workflow's code inputs of a rule follow every import)."""
    import numpy as np  # noqa: PLC0415

    from roll import params as P  # noqa: PLC0415

    p = np.zeros(P.N_P)
    p[P.P_ZETA] = params.zeta_effective
    p[P.P_GAMMA] = params.gamma
    p[P.P_C3] = params.c3
    p[P.P_C5] = params.c5
    p[P.P_QI] = params.qi
    p[P.P_A] = params.a
    p[P.P_NU] = params.nu
    p[P.P_R] = restitution(params)
    p[P.P_K] = jump_constant(params)
    p[P.P_QCAP] = params.q_capsize
    p[P.P_VSTICK] = params.v_stick
    K = float(p[P.P_K])
    for mode in range(4):  # the same operations, in the same order, as eq. 4.9 per call
        ss = 1.0 - 2.0 * (mode & 1)
        ssv = ss * (1.0 - 2.0 * ((mode >> 1) & 1))
        p[P.P_M2F + mode] = ss * (1.0 + K * ssv) / (1.0 - K * K)
    return tuple(float(x) for x in p)


def native_names(model: str) -> tuple:
    """((name, long name) of x0, (name, long name) of x1) of the model's native state."""
    return MODULES[model].NATIVE_NAMES


def mode_meanings(model: str) -> tuple:
    """One word per mode 0, 1, ... of the model (``flag_meanings`` of ``mode``)."""
    return MODULES[model].MODE_MEANINGS


@njit(cache=True)
def to_continuous(model, mode, x0, x1, parity, K, p):
    """State (s, v) of a native state that stays continuous through impacts, for
    the separation of Lyapunov exponents (:mod:`roll.analysis.lyapunov`).
    ``parity``: +1 or -1, the unfolding sign of models that carry one (``rk``);
    ``K = (1 - r)/(1 + r)`` of the model's velocity factor r."""
    if model == MODEL2:
        return model2.to_continuous(mode, x0, x1, parity, K, p)
    if model == RK:
        return rk.to_continuous(mode, x0, x1, parity, K, p)
    return elastic.to_continuous(mode, x0, x1, parity, K, p)


@njit(cache=True)
def from_continuous(model, s, v, K, p):
    """Inverse of :func:`to_continuous`: native (mode, x0, x1) and unfolding parity."""
    if model == MODEL2:
        return model2.from_continuous(s, v, K, p)
    if model == RK:
        return rk.from_continuous(s, v, K, p)
    return elastic.from_continuous(s, v, K, p)
