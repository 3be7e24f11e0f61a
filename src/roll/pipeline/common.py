"""What every stage of the config-to-library layer shares: names built from numbers,
the global ``physics`` / ``numerics`` blocks, report categories and plain captions.

Pure functions; no Snakemake, no integrator, no plotting (see :mod:`roll.pipeline`).
"""
from __future__ import annotations

import math
import re
from collections.abc import Mapping

import numpy as np

from roll.params import PHYSICS_KEYS, Numerics, ParameterError, RollParams

__all__ = ["NUMERICS_KEYS", "format_number", "roll_params", "numerics", "check_globals",
           "coefficients_text", "physics_note", "thesis_chapter", "plain_caption"]

#: Keys of the config's ``numerics`` block (the :class:`~roll.params.Numerics` fields).
NUMERICS_KEYS = ("steps_per_period", "max_events_per_step")


def format_number(x) -> str:
    """Shortest text that round-trips ``x``, without exponent or trailing zeros.

    ``0.094 -> "0.094"``, ``1.0 -> "1"``, ``-0.0 -> "0"``, ``1e-7 -> "0.0000001"``.
    Distinct floats give distinct texts, so names built from them are unique.
    """
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"cannot name a case after the non-finite number {x!r}")
    if x == 0.0:
        return "0"
    return np.format_float_positional(x, trim="-")


def roll_params(physics: Mapping, **case) -> RollParams:
    """:class:`~roll.params.RollParams` of the config's ``physics`` block with the
    per-case fields ``case`` (model, nu, a, e, ...) set."""
    return RollParams(**{**{k: physics[k] for k in PHYSICS_KEYS}, **case})


def numerics(numerics_cfg: Mapping, **override) -> Numerics:
    """:class:`~roll.params.Numerics` of the config's ``numerics`` block (with ``override``)."""
    return Numerics(**{**{k: numerics_cfg[k] for k in NUMERICS_KEYS}, **override})


def check_globals(physics: Mapping, numerics_cfg: Mapping) -> None:
    """Cross-field checks of the ``physics`` and ``numerics`` blocks (e.g. the
    barrier must lie above ``-q_capsize``); raises
    :class:`~roll.params.ParameterError` naming the block and key."""
    try:
        roll_params(physics)
    except ParameterError as err:
        raise ParameterError(f"physics: {err}") from None
    try:
        numerics(numerics_cfg)
    except ParameterError as err:
        raise ParameterError(f"numerics: {err}") from None


def coefficients_text(physics: Mapping) -> str:
    """RST text of the restoring-moment coefficients: ``q_i = .., C_3 = .., C_5 = ..``."""
    f = format_number
    return (f"q\\ :sub:`i` = {f(physics['qi'])}, C\\ :sub:`3` = {f(physics['c3'])}, "
            f"C\\ :sub:`5` = {f(physics['c5'])}")


def physics_note(physics: Mapping) -> str:
    """The caption sentence of a figure that depends on the coefficients only."""
    return f"*Parameters:* {coefficients_text(physics)}."


def thesis_chapter(thesis: str) -> str:
    """Report category of a thesis figure number: ``"3.5" -> "Chapter 3"``."""
    return f"Chapter {str(thesis).split('.')[0]}"


def plain_caption(rst: str) -> str:
    """Plain one-paragraph text of an RST caption (for PNG metadata).

    Drops ``**``/``*`` emphasis, unwraps ``:role:`text``` and ````literal````,
    and joins all lines and paragraphs with single spaces.
    """
    text = rst.replace("\\ ", "")  # RST escaped space, as in q\ :sub:`i`
    text = re.sub(r":[a-z]+:`([^`]*)`", r"\1", text)
    text = re.sub(r"``([^`]*)``", r"\1", text)
    text = re.sub(r"\*\*([^*]+)\*\*", r"\1", text)
    text = re.sub(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])", r"\1", text)
    return " ".join(text.split())
