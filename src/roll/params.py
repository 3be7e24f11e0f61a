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
N_P = 11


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


@dataclass(frozen=True)
class Numerics:
    """Integration settings shared by every model."""

    steps_per_period: int = 128
    max_events_per_step: int = 256

    def __post_init__(self):
        check_range("steps_per_period", self.steps_per_period, 8, 65536, integer=True)
        check_range("max_events_per_step", self.max_events_per_step, 4, 100000, integer=True)


def check_periods(name: str, value, lo: int = 0, hi: int = 1_000_000) -> int:
    """:func:`check_range` for an integer count in [lo, hi]; returns it as an int."""
    return check_range(name, value, lo, hi, integer=True)
