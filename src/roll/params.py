"""The parameter set of the nondimensional roll equation (thesis eq. 3.3) and its
validation.

    q'' + zeta q' + gamma q'|q'| + q + C3 q^3 + C5 q^5 = a sin(nu tau),   q >= q_i

``zeta`` is the thesis's zeta-bar (= 2 x damping ratio).  The barrier stands at
``q = qi < 0`` (the thesis writes q = -q_i in places, see docs/errata.md).  Every
range check raises :class:`ParameterError`, naming the key and its allowed range,
before anything is computed.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace

import numpy as np

MODELS = ("elastic", "model1", "model2", "rk", "eqdamp")
MODEL_ID = {name: i for i, name in enumerate(MODELS)}
EQDAMP_READINGS = ("pi", "2pi")  # (1-e^2) nu / pi (default) or eq. 4.31's / (2 pi)
MODEL1_JUMPS = ("delta_limit", "restitution")  # exp(-(1-e)) (default) or e

# layout of the float64 parameter vector handed to the kernels
P_ZETA, P_GAMMA, P_C3, P_C5, P_QI, P_A, P_NU, P_R, P_K, P_QCAP, P_VSTICK = range(11)
#: Model 2's factor sgn(s) (1 + K sgn(s v)) / (1 - K^2) of eq. 4.9 for modes 0-3,
#: computed once (roll.models.kernel_params) with the operations the field used to
#: do per call, so the field is bit for bit the same without a division per call.
P_M2F = 11
N_P = 15


class ParameterError(ValueError):
    """A parameter is outside its allowed range (message names key and range).

    ``key`` holds the parameter's name so front ends (CLI, workflow) can map it to
    their own option or config key.
    """

    def __init__(self, message: str, key: str | None = None):
        super().__init__(message)
        self.key = key if key is not None else message.split(" ", 1)[0]


def check_range(name, value, lo=None, hi=None, lo_open=False, hi_open=False, integer=False):
    """Raise :class:`ParameterError` unless ``value`` is a finite number (an integer
    if ``integer``) inside ``[lo, hi]`` (``lo_open`` / ``hi_open`` exclude the end);
    the message names ``name`` and the allowed range.  The one range validator of
    the package: parameters, numerics, classifier settings, studies, CLI.  Returns
    the value as a float (an int if ``integer``)."""
    if integer:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise ParameterError(f"{name} must be an integer, got {value!r}", name)
    elif isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(f"{name} must be a number, got {value!r}", name)
    v = float(value)
    if not math.isfinite(v):
        raise ParameterError(f"{name} must be finite, got {value!r}", name)
    lb = "(" if lo_open else "["
    rb = ")" if hi_open else "]"
    rng = f"{lb}{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}{rb}"
    bad = (lo is not None and (v <= lo if lo_open else v < lo)) or (
        hi is not None and (v >= hi if hi_open else v > hi)
    )
    if bad:
        raise ParameterError(f"{name} = {value!r} is out of range: allowed {rng}", name)
    return int(value) if integer else v


@dataclass(frozen=True)
class RollParams:
    """Physical and model parameters of one roll simulation."""

    model: str = "elastic"
    nu: float = 0.88  # excitation frequency ratio Omega / omega_n
    a: float = 0.0  # nondimensional excitation amplitude
    e: float = 1.0  # coefficient of restitution
    qi: float = -0.4  # barrier (impact) angle, q_i < 0
    zeta: float = 0.01  # linear damping zeta-bar = 2 zeta
    gamma: float = 0.005  # quadratic damping
    c3: float = -1.1
    c5: float = 0.1
    q_capsize: float = 1.0  # capsize angle (rollover when q passes it)
    eqdamp_reading: str = "pi"
    model1_jump: str = "delta_limit"
    v_stick: float = 1e-7  # impact speed below which a pressed state sticks

    def __post_init__(self):
        self.validate()

    # ------------------------------------------------------------------ checks
    def validate(self) -> None:
        """Raise :class:`ParameterError` naming the first key out of range."""
        if self.model not in MODELS:
            raise ParameterError(f"model = {self.model!r} is not one of {', '.join(MODELS)}")
        if self.eqdamp_reading not in EQDAMP_READINGS:
            raise ParameterError(
                f"eqdamp_reading = {self.eqdamp_reading!r} is not one of {EQDAMP_READINGS}"
            )
        if self.model1_jump not in MODEL1_JUMPS:
            raise ParameterError(f"model1_jump = {self.model1_jump!r} is not one of {MODEL1_JUMPS}")
        check_range("nu", self.nu, 0.0, 10.0, lo_open=True)
        check_range("a", self.a, 0.0, 10.0)
        check_range("e", self.e, 0.0, 1.0, lo_open=True)
        check_range("qi", self.qi, -1.0, 0.0, lo_open=True, hi_open=True)
        check_range("zeta", self.zeta, 0.0, 10.0)
        check_range("gamma", self.gamma, 0.0, 10.0)
        check_range("c3", self.c3, -100.0, 100.0)
        check_range("c5", self.c5, -100.0, 100.0)
        check_range("q_capsize", self.q_capsize, 0.0, 10.0, lo_open=True)
        check_range("v_stick", self.v_stick, 0.0, 1e-2)
        if self.qi <= -self.q_capsize:
            raise ParameterError(
                f"qi = {self.qi} must lie above -q_capsize = {-self.q_capsize}"
            )

    # --------------------------------------------------------------- derived
    @property
    def zeta_eq(self) -> float:
        """Equivalent viscous damping added to zeta-bar by the eqdamp model.

        Thesis eq. 4.30 with zeta_eq = (1-e^2)/(2 pi) (eq. 4.29), in the thesis's
        zeta-bar = 2 zeta convention: 2 zeta_eq nu = (1-e^2) nu / pi.  Eq. 4.31
        prints (1-e^2) nu / (2 pi); ``eqdamp_reading='2pi'`` selects that.
        """
        div = math.pi if self.eqdamp_reading == "pi" else 2.0 * math.pi
        return (1.0 - self.e**2) * self.nu / div

    @property
    def zeta_effective(self) -> float:
        """Linear damping handed to the kernel: zeta-bar, plus zeta_eq for ``eqdamp``."""
        return self.zeta + (self.zeta_eq if self.model == "eqdamp" else 0.0)

    @property
    def period(self) -> float:
        """Forcing period T = 2 pi / nu."""
        return 2.0 * math.pi / self.nu

    @property
    def model_id(self) -> int:
        """Integer id of the model (:data:`MODEL_ID`), the kernels' dispatch key."""
        return MODEL_ID[self.model]

    def replace(self, **kw) -> "RollParams":
        """A copy with the fields in ``kw`` changed (validated)."""
        return replace(self, **kw)

    def as_dict(self) -> dict:
        """The fields as a dict."""
        return asdict(self)

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Names of the fields, in order."""
        return tuple(f.name for f in fields(cls))


#: Keys of a config's ``physics`` block: every RollParams field but the ones a figure,
#: sweep or study sets per case (model, nu, a, e).  The one definition.
PHYSICS_KEYS = tuple(k for k in RollParams.field_names() if k not in ("model", "nu", "a", "e"))


#: The step guard's accuracy target: at least this many RK4 steps per natural time
#: scale 2 pi / rho (rho: :func:`spectral_radius`), i.e. h rho <= 2 pi / 16 = 0.39,
#: seven times inside RK4's stability limit h rho <= 2.785 on the negative real axis
#: (2.828 on the imaginary one).  Every configured run lies inside it (the coarsest,
#: smoke's N = 32 at nu = 0.88, has h = T_n / 28), so the guard changes none of them.
GUARD_STEPS_PER_NATURAL_PERIOD = 16
#: The most RK4 steps per forcing period the guard may ask for (nu below about 4e-6).
MAX_EFFECTIVE_STEPS = 1 << 22


def spectral_radius(params: RollParams) -> float:
    """The largest |lambda| of the roll field linearised at rest: the roots of
    lambda^2 + zeta_eff lambda + k = 0, with zeta_eff = :attr:`RollParams.zeta_effective`
    and k the largest restoring stiffness dR/dq = 1 + 3 C3 q^2 + 5 C5 q^4 on
    [qi, q_capsize] (at least the upright value 1).  Under-damped (zeta_eff < 2 sqrt k)
    it is sqrt k (the natural frequency); over-damped the damping root
    (zeta_eff + sqrt(zeta_eff^2 - 4 k)) / 2 ~ zeta_eff dominates.  The quadratic
    damping gamma q'|q'| is zero at rest and not counted."""
    s_max = max(params.qi ** 2, params.q_capsize ** 2)
    cands = [0.0, s_max]
    if params.c5 != 0.0:
        s_v = -3.0 * params.c3 / (10.0 * params.c5)
        if 0.0 < s_v < s_max:
            cands.append(s_v)
    k = max(1.0, max(1.0 + 3.0 * params.c3 * s + 5.0 * params.c5 * s * s for s in cands))
    zeta = params.zeta_effective
    disc = zeta * zeta - 4.0 * k
    return math.sqrt(k) if disc <= 0.0 else 0.5 * (zeta + math.sqrt(disc))


@dataclass(frozen=True)
class Numerics:
    """Integration settings shared by every model.

    ``steps_per_period`` N sets the grid h = T / N of the output (Poincare samples,
    dense series).  The integrator's own step is bounded by the natural time scale
    too (the step guard, :meth:`refinement`): where T / N exceeds
    2 pi / (``GUARD_STEPS_PER_NATURAL_PERIOD`` rho) the forcing grid is refined by an
    integer factor m, so every m N-th step is still a Poincare sample and every m-th
    a dense-output point; datasets record m N as ``steps_per_period_effective``.
    """

    steps_per_period: int = 128
    max_events_per_step: int = 256

    def __post_init__(self):
        check_range("steps_per_period", self.steps_per_period, 8, 65536, integer=True)
        check_range("max_events_per_step", self.max_events_per_step, 4, 100000, integer=True)

    def refinement(self, params: RollParams) -> int:
        """The guard's factor m >= 1: the least integer with
        h = T / (m N) <= 2 pi / (GUARD_STEPS_PER_NATURAL_PERIOD rho); 1 wherever the
        requested grid already meets the bound (results then unchanged, bit for bit).
        Raises :class:`ParameterError` (key ``nu``) when m N would exceed
        :data:`MAX_EFFECTIVE_STEPS`."""
        n_min = GUARD_STEPS_PER_NATURAL_PERIOD * spectral_radius(params) / params.nu
        m = max(1, math.ceil(n_min / self.steps_per_period * (1.0 - 1e-12)))
        if m * self.steps_per_period > MAX_EFFECTIVE_STEPS:
            nu_min = GUARD_STEPS_PER_NATURAL_PERIOD * spectral_radius(params) / MAX_EFFECTIVE_STEPS
            raise ParameterError(
                f"nu = {params.nu!r} is out of range for the step guard: one forcing period "
                f"needs {m * self.steps_per_period} RK4 steps (at most {MAX_EFFECTIVE_STEPS}); "
                f"allowed nu >= {nu_min:.3g}", "nu")
        return m

    def effective_steps(self, params: RollParams) -> int:
        """RK4 steps per forcing period the kernels take: m N (:meth:`refinement`)."""
        return self.refinement(params) * self.steps_per_period


def check_periods(name: str, value, lo: int = 0, hi: int = 1_000_000) -> int:
    """:func:`check_range` for an integer count in [lo, hi]; returns it as an int."""
    return check_range(name, value, lo, hi, integer=True)
