"""The regime vocabulary (thesis legends) and regime targets, without numerics.

Kept apart from :mod:`roll.analysis.classify` so that code which only names regimes (the
config checks of :mod:`roll.pipeline.responses`, tables) does not import the integrator -
the workflow reruns a rule whenever a module it imports changes.
"""
from __future__ import annotations

from collections.abc import Mapping

from roll.params import ParameterError

__all__ = ["REGIMES", "REGIME_IDS", "PERIODIC_REGIMES", "CLAIM_REGIMES", "regime_matches",
           "check_target", "target_text", "describe_regime", "impacts_text"]

#: Regime codes (``flag_values``) and names (``flag_meanings``), in the thesis's
#: legend vocabulary: period-one (no impact), period-one with impact, period-two,
#: multi-periodic (k >= 3), modulated, chaotic, rollover.
REGIMES = ("rollover", "period_one", "period_one_impact", "period_two", "multi_periodic",
           "modulated", "chaotic", "unresolved")
REGIME_IDS = {name: i for i, name in enumerate(REGIMES)}
#: The period-k regimes.
PERIODIC_REGIMES = ("period_one", "period_one_impact", "period_two", "multi_periodic")
#: Regimes a claim or a search target may name: the classifier's, plus
#: "periodic" (any period-k).
CLAIM_REGIMES = REGIMES + ("periodic",)

_WORDS = {
    "rollover": "rollover", "period_one": "period-1 without impact",
    "period_one_impact": "period-1 with impact", "period_two": "period-2",
    "multi_periodic": "multi-periodic", "modulated": "modulated", "chaotic": "chaotic",
    "unresolved": "unresolved", "periodic": "periodic",
}


def regime_matches(claim: Mapping, regime: int, period: int, ipc: int) -> bool:
    """Does a classification (regime code, period k, impacts per k periods) match
    ``claim`` (keys ``regime``, ``period`` (0: any), ``impacts_per_cycle`` (-1: any))?
    ``multi_periodic`` with a stated period 1 or 2 never matches; ``periodic``
    matches any period-k regime."""
    if regime < 0:
        return False
    name = REGIMES[regime]
    want = claim["regime"]
    if want == "periodic":
        ok = name in PERIODIC_REGIMES
    elif want == "multi_periodic" and claim["period"] in (1, 2):
        ok = False
    else:
        ok = name == want
    if ok and claim["period"] > 0:
        ok = period == claim["period"]
    if ok and claim["impacts_per_cycle"] >= 0:
        ok = ipc == claim["impacts_per_cycle"]
    return ok


def _int(x) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def check_target(target: Mapping) -> dict:
    """A search target ``{regime, period, impacts_per_cycle}`` with defaults, checked.

    ``regime`` is a name of :data:`CLAIM_REGIMES`; ``period`` (0: any, else 1-256)
    and ``impacts_per_cycle`` (-1: any) narrow a periodic target.  Raises
    :class:`~roll.params.ParameterError` naming the key and the allowed values.
    """
    unknown = sorted(set(target) - {"regime", "period", "impacts_per_cycle"})
    if unknown:
        raise ParameterError(f"search.{unknown[0]} is not a search key "
                             "(allowed: regime, period, impacts_per_cycle)", unknown[0])
    regime = target.get("regime")
    if regime not in CLAIM_REGIMES:
        raise ParameterError(f"search.regime = {regime!r} is not one of "
                             f"{', '.join(CLAIM_REGIMES)}", "regime")
    period = target.get("period", 0)
    ipc = target.get("impacts_per_cycle", -1)
    if not _int(period) or not 0 <= period <= 256:
        raise ParameterError(f"search.period = {period!r} is out of range: allowed "
                             "integers [0, 256] (0: any)", "period")
    if not _int(ipc) or not -1 <= ipc <= 10000:
        raise ParameterError(f"search.impacts_per_cycle = {ipc!r} is out of range: allowed "
                             "integers [-1, 10000] (-1: any)", "impacts_per_cycle")
    if (period or ipc >= 0) and regime not in PERIODIC_REGIMES + ("periodic",):
        raise ParameterError(f"search.period / impacts_per_cycle need a periodic regime, not "
                             f"{regime!r}", "period")
    return {"regime": str(regime), "period": int(period), "impacts_per_cycle": int(ipc)}


def impacts_text(impacts: int, period) -> str:
    """``2 impacts per 4 T``, ``1 impact per T``, ``no impact``: the impacts of a
    periodic regime over its period (``period`` an int or the letter "k")."""
    i = int(impacts)
    if i == 0:
        return "no impact"
    per = "T" if period == 1 else f"{period} T"
    return f"{i} impact{'s' if i != 1 else ''} per {per}"


def target_text(target: Mapping) -> str:
    """Words for a target, e.g. ``multi-periodic, k = 4, 2 impacts per 4 T``."""
    t = check_target(target)
    text = _WORDS[t["regime"]]
    if t["period"]:
        text += f", k = {t['period']}"
    if t["impacts_per_cycle"] >= 0:
        text += f", {impacts_text(t['impacts_per_cycle'], t['period'] or 'k')}"
    return text


def describe_regime(regime: int, period: int, impacts_per_cycle: int) -> str:
    """Words for a classification, e.g. ``period-4, 2 impacts per 4 T``,
    ``period-1, no impact``, ``period-1, 1 impact per T``."""
    name = REGIMES[int(regime)]
    if name in PERIODIC_REGIMES:
        return f"period-{int(period)}, {impacts_text(impacts_per_cycle, int(period))}"
    return _WORDS[name]
