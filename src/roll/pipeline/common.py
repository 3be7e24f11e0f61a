"""What every stage of the config-to-library layer shares: the config files and
their schema check, names built from numbers, the global ``physics`` / ``numerics``
blocks, report categories and plain captions.

Pure functions; no Snakemake, no integrator, no plotting (see :mod:`roll.pipeline`).
Every check raises :class:`~roll.params.ParameterError` with one line,
``<where>: <what> (allowed ...)``, that the workflow prints as "Invalid config: ...".
"""
from __future__ import annotations

import copy
import math
import re
from collections.abc import Mapping

import numpy as np

from roll.params import PHYSICS_KEYS, Numerics, ParameterError, RollParams

__all__ = ["NUMERICS_KEYS", "check_config_files", "validate_config", "format_number", "roll_params", "numerics", "check_globals",
           "coefficients_text", "physics_note", "thesis_chapter", "plain_caption"]

#: Keys of the config's ``numerics`` block (the :class:`~roll.params.Numerics` fields).
NUMERICS_KEYS = ("steps_per_period", "max_events_per_step")
#: The thesis replication's study name (config key ``study``; the default), see
#: :mod:`roll.pipeline.config`.
THESIS_STUDY = "grace2012"


# --------------------------------------------------------------------------- #
# The config files and their schema
# --------------------------------------------------------------------------- #
def _key_path(parts) -> str:
    """``["figures", "fig3_05", "panels", 0, "a"] -> "figures.fig3_05.panels[0].a"``."""
    text = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in parts)
    return text.lstrip(".") or "(top level)"


def _one_line(text: str, limit: int = 300) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _unique_keys(node, parts: list, path: str, seen_nodes: set) -> None:
    """Raise ParameterError at the first key given twice in one mapping of ``node``."""
    import yaml

    if id(node) in seen_nodes:  # an alias of a node already checked
        return
    seen_nodes.add(id(node))
    if isinstance(node, yaml.MappingNode):
        first = {}
        for key, value in node.value:
            name = key.value if isinstance(key, yaml.ScalarNode) else None
            if name is not None and name != "<<":
                line = key.start_mark.line + 1
                if (key.tag, name) in first:
                    raise ParameterError(
                        f"{_key_path(parts + [name])}: key given twice in one mapping, {path} "
                        f"lines {first[key.tag, name]} and {line}; YAML would silently keep "
                        f"the last (allowed: each key once)", name)
                first[key.tag, name] = line
            _unique_keys(value, parts + [name], path, seen_nodes)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _unique_keys(item, parts + [i], path, seen_nodes)


def check_config_files(paths) -> None:
    """Read each config file of ``paths`` strictly, before its values are used.

    YAML (and Snakemake's loader) keeps the last of two equal keys in one mapping
    without a word; here a key given twice, a YAML syntax error (with its line and
    column) or an unreadable file raises :class:`~roll.params.ParameterError`
    naming the file.  JSON files are read as JSON, as Snakemake does.
    """
    import json

    import yaml

    for path in dict.fromkeys(str(p) for p in paths):
        try:
            with open(path, encoding="utf-8") as fh:
                text = fh.read()
        except (OSError, UnicodeDecodeError) as err:
            raise ParameterError(f"{path}: cannot be read: {_one_line(err)} "
                                 "(allowed: a readable UTF-8 YAML or JSON file)", path) from None

        def no_duplicates(pairs, path=path):
            keys = [k for k, _ in pairs]
            twice = next((k for i, k in enumerate(keys) if k in keys[:i]), None)
            if twice is not None:
                raise ParameterError(f"{twice}: key given twice in one object of {path}; JSON "
                                     "readers keep the last (allowed: each key once)", twice)
            return dict(pairs)

        try:
            json.loads(text, object_pairs_hook=no_duplicates)
            continue
        except ParameterError:
            raise
        except ValueError:
            pass  # not JSON: YAML, as Snakemake tries next
        try:
            node = yaml.compose(text, Loader=yaml.SafeLoader)
        except yaml.MarkedYAMLError as err:
            mark = err.problem_mark or err.context_mark
            where = f", line {mark.line + 1}, column {mark.column + 1}" if mark else ""
            what = _one_line(" ".join(x for x in (err.context, err.problem) if x) or err)
            raise ParameterError(f"{path}{where}: YAML syntax error: {what} (allowed: YAML "
                                 "mappings 'key: value', indented with spaces, no tabs)",
                                 path) from None
        except yaml.YAMLError as err:
            raise ParameterError(f"{path}: not YAML: {_one_line(err)} (allowed: YAML text)",
                                 path) from None
        if node is not None:
            _unique_keys(node, [], path, set())


_TYPE_WORDS = {"integer": "an integer", "number": "a number", "string": "a string",
               "boolean": "true or false", "array": "a list", "object": "a mapping",
               "null": "null"}


def _bounds(schema: Mapping) -> str:
    lo = (("[", schema["minimum"]) if "minimum" in schema else
          ("(", schema["exclusiveMinimum"]) if "exclusiveMinimum" in schema else None)
    hi = (("]", schema["maximum"]) if "maximum" in schema else
          (")", schema["exclusiveMaximum"]) if "exclusiveMaximum" in schema else None)
    if lo and hi:
        return f" in {lo[0]}{lo[1]}, {hi[1]}{hi[0]}"
    if lo:
        return f" {'>=' if lo[0] == '[' else '>'} {lo[1]}"
    if hi:
        return f" {'<=' if hi[0] == ']' else '<'} {hi[1]}"
    return ""


def _allowed(error) -> str:
    """What the schema allows where ``error`` (a jsonschema ValidationError) arose."""
    s = error.schema if isinstance(error.schema, Mapping) else {}
    v = error.validator
    if v in ("additionalProperties", "unevaluatedProperties") and s.get("properties"):
        return "keys " + ", ".join(s["properties"])
    if v == "required":
        return "required keys " + ", ".join(s["required"])
    if v == "pattern":
        return f"text matching {s['pattern']}"
    if v in ("minItems", "maxItems"):
        n = (s.get("minItems"), s.get("maxItems"))
        return (f"{n[0]} items" if n[0] == n[1] else
                f"{n[0] or 0} to {n[1]} items" if n[1] is not None else f"at least {n[0]} items")
    if v in ("minProperties", "maxProperties"):
        n = s.get("minProperties", 0)
        return f"at least {n} entr{'y' if n == 1 else 'ies'}"
    if v == "orderedKeys":
        return "{} <= {}".format(*error.validator_value)
    if v == "ordered":
        return "values in increasing order"
    if "enum" in s:
        return "one of " + ", ".join("null" if x is None else str(x) for x in s["enum"])
    if "const" in s:
        return f"only {s['const']}"
    types = s.get("type")
    if types:
        types = [types] if isinstance(types, str) else list(types)
        words = [_TYPE_WORDS.get(t, t) + (_bounds(s) if t in ("integer", "number") else "")
                 for t in types]
        text = " or ".join(words)
        x = error.instance
        if v == "type" and "integer" in types and isinstance(x, float) and x.is_integer():
            text += f"; write {int(x)}, not {x}"
        m = re.fullmatch(r"([-+]?\d+)(\.\d*)?([eE][-+]?\d+)", x) if isinstance(x, str) else None
        if v == "type" and m:
            text += f"; YAML reads {x} as text: write {m[1]}{m[2] or '.0'}{m[3]}"
        return text
    return "see the key's description in the config schema"


def _strict_validator():
    """Draft 2020-12 validator class: integers exclude integer-valued floats (21.0),
    ``properties`` fill in defaults, and the keywords ``orderedKeys`` (pairs of keys
    of a mapping: lo <= hi) and ``ordered`` (a list in increasing order)."""
    from jsonschema import Draft202012Validator, ValidationError, validators

    base = Draft202012Validator
    checker = base.TYPE_CHECKER.redefine(
        "integer", lambda _, x: isinstance(x, int) and not isinstance(x, bool))
    properties = base.VALIDATORS["properties"]

    def fill_defaults(validator, props, instance, schema):
        if validator.is_type(instance, "object"):
            for key, sub in props.items():
                if isinstance(sub, Mapping) and "default" in sub:
                    instance.setdefault(key, copy.deepcopy(sub["default"]))
        yield from properties(validator, props, instance, schema)

    def ordered_keys(validator, pairs, instance, schema):
        if not validator.is_type(instance, "object"):
            return
        defaults = {k: sub.get("default") for k, sub in schema.get("properties", {}).items()}
        for lo, hi in pairs:
            a, b = (instance.get(k, defaults.get(k)) for k in (lo, hi))
            if validator.is_type(a, "number") and validator.is_type(b, "number") and a > b:
                yield ValidationError(f"{lo} = {a} is above {hi} = {b}", path=[lo],
                                      validator_value=(lo, hi))

    def ordered(validator, flag, instance, schema):
        if flag and validator.is_type(instance, "array"):
            for i in range(1, len(instance)):
                a, b = instance[i - 1], instance[i]
                if validator.is_type(a, "number") and validator.is_type(b, "number") and a > b:
                    yield ValidationError(f"item {i - 1} = {a} is above item {i} = {b}")
                    return

    return validators.extend(
        base, {"properties": fill_defaults, "orderedKeys": ordered_keys, "ordered": ordered},
        type_checker=checker)


def validate_config(config: dict, schema) -> None:
    """Check ``config`` against the JSON ``schema`` (a mapping, or the path of a
    YAML/JSON file) and fill in the schema's defaults in place.

    Stricter than a plain draft 2020-12 validator: an integer key refuses an
    integer-valued float (``n: 21.0``), and pairs declared by ``orderedKeys`` /
    ``ordered`` (``a_min <= a_max``, ``[e_min, e_max]``) are checked.  The first
    error raises :class:`~roll.params.ParameterError`, one line:
    ``<key path>: <what> (allowed <what the schema allows there>)``.
    """
    if not isinstance(schema, Mapping):
        import yaml

        with open(schema, encoding="utf-8") as fh:
            schema = yaml.safe_load(fh)
    validator = _strict_validator()(schema)
    error = next(iter(validator.iter_errors(config)), None)
    if error is not None:
        key = _key_path(error.absolute_path)
        raise ParameterError(f"{key}: {_one_line(error.message)} (allowed: {_allowed(error)})",
                             key)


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


def hashed_inputs(run: Mapping, physics: Mapping, numerics_cfg: Mapping) -> dict:
    """The run arguments a producer hashes into ``input_hash`` (and a consumer's
    expectation compares): the ``physics`` and ``numerics`` blocks with the run's own
    keys over them, so a run's own ``qi`` (an eqdamp run at q_i = -0.2) is hashed,
    not the physics block's."""
    return {**physics, **numerics_cfg, **run}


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


def study_of(config: Mapping) -> str:
    """The study a (merged) config belongs to: its ``study`` key, else the thesis's."""
    return str(config.get("study") or THESIS_STUDY)


def is_thesis(config: Mapping) -> bool:
    """Whether ``config`` is the thesis replication (whose claims are evaluated)."""
    return study_of(config) == THESIS_STUDY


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
