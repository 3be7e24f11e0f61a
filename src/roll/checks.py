"""Input datasets checked against what the rule reading them expects.

Every consumer of a dataset (figure, table, gather and claims scripts) reads it with
:func:`read_input`, which turns each way a file can be wrong into one
:class:`DatasetError` line naming the file, what is wrong and what to do:

* missing, empty, not a NetCDF file (a text file or CSV named ``.nc``), truncated
  or otherwise unreadable;
* a NetCDF file without roll provenance (no ``input_hash``: not written by
  :func:`roll.io.write_netcdf`);
* made for another case: an attribute (``model``, ``nu``, ``e``, ``qi``, ``a``,
  ``grid_n``, ``periods``, ...) differs from the one the rule expects, or the input
  hash differs (another config, e.g. a default-config file copied into a smoke
  tree, or a dataset of another kind);
* a variable the consumer needs is missing.

The expectation is a plain dict made by :func:`expectation` in the pipeline layer
(``roll.pipeline.<stage>``) from the same run arguments the producing rule gets, and
passed to the consumer through its rule's params.  :func:`one_line_errors` makes a
script's log start with that line instead of a traceback.
"""
from __future__ import annotations

import json
import math
import os
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import xarray as xr

from roll.io import input_hash, read_netcdf

__all__ = ["DatasetError", "expectation", "expected_attrs", "check_dataset", "read_input",
           "read_inputs", "one_line_errors"]

#: The first bytes of the two NetCDF formats: HDF5 (netCDF-4) and classic (CDF1/2/5).
_MAGIC = (b"\x89HDF\r\n\x1a\n", b"CDF\x01", b"CDF\x02", b"CDF\x05")

#: Dataset attribute <- run-argument key (top level of the inputs, or their ``params``).
_ATTR_KEYS = (("model", "model"), ("nu", "nu"), ("e", "e"), ("qi", "qi"), ("a", "a"),
              ("grid_n", "n"), ("periods", "periods"), ("steps_per_period", "steps_per_period"))


class DatasetError(ValueError):
    """An input dataset that is unreadable or not the one the rule expects; the
    message is one line: the file, what is wrong, what to do."""


def expected_attrs(inputs: Mapping) -> dict:
    """The dataset attributes (``model``, ``nu``, ``e``, ``qi``, ``a``, ``grid_n``,
    ``periods``, ``steps_per_period``) that a dataset made from run arguments
    ``inputs`` carries: scalar values found at the top level of ``inputs`` or in its
    ``params`` / ``numerics`` blocks, the first level that has the key deciding (a swept
    list, e.g. the amplitudes, is left out, and hides the placeholder in ``params``)."""
    levels = [inputs] + [inputs[k] for k in ("params", "numerics")
                         if isinstance(inputs.get(k), Mapping)]
    out = {}
    for attr, key in _ATTR_KEYS:
        level = next((lv for lv in levels if key in lv), {})  # a swept list hides params' value
        value = level.get(key)
        if isinstance(value, (str, int, float)) and not isinstance(value, bool):
            out[attr] = value
    return out


def expectation(rule: str, inputs: Mapping | None = None, chunks: Sequence[Mapping] | None = None,
                gather: Mapping | None = None, variables: Sequence[str] = (),
                attrs: Mapping | None = None, unknown: Sequence[str] = ()) -> dict:
    """What a consumer expects of one input dataset, as a plain dict (a rule param).

    Parameters
    ----------
    rule
        The rule that makes the dataset (named in the fix: "rule X makes it").
    inputs
        The run arguments its producer hashes into ``input_hash``.
    chunks, gather
        For a gathered dataset: the run arguments of each chunk and the gather's
        ``{"dim": ..., "drop": [...]}`` (the hash of :func:`roll.io.gather_netcdf`).
    variables
        Data variables or coordinates the consumer needs.
    attrs
        Attributes to compare (default: :func:`expected_attrs` of ``inputs`` or of the
        first chunk).
    unknown
        Top-level keys of ``inputs`` whose values the consumer cannot know (computed
        by an upstream job, e.g. the calibrated wave amplitude ``eta``): the hash is
        then not compared; every other run argument of the file's ``inputs_json`` is,
        one by one.
    """
    if chunks is not None:
        hashed = {"chunks": [input_hash(c) for c in chunks], "dim": gather["dim"],
                  "drop": list(gather["drop"])}
        first = chunks[0] if chunks else {}
    else:
        hashed = first = inputs
    if attrs is None:
        attrs = expected_attrs(first) if first else {}
    out = {"rule": rule, "attrs": dict(attrs), "variables": list(variables)}
    if unknown and chunks is None and inputs is not None:
        known = {k: v for k, v in inputs.items() if k not in unknown}
        out["inputs"] = json.loads(json.dumps(known, default=str))
        out["unknown"] = list(unknown)
    elif hashed is not None:
        out["input_hash"] = input_hash(hashed)
        out["inputs"] = json.loads(json.dumps(hashed, default=str)) if chunks is None else None
    return out


def _fix(expect: Mapping | None) -> str:
    rule = (expect or {}).get("rule")
    return f"delete it and rerun (rule {rule} makes it)" if rule else "delete it and rerun"


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, str) or isinstance(b, str):
        return str(a) == str(b)
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-15)
    except (TypeError, ValueError):
        return a == b


def _short(value: Any) -> str:
    text = json.dumps(value, default=str) if not isinstance(value, str) else repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _flat(obj: Any, prefix: str = "") -> dict:
    if isinstance(obj, Mapping):
        out = {}
        for k, v in obj.items():
            out.update(_flat(v, f"{prefix}{k}."))
        return out
    return {prefix.rstrip("."): obj}


def _input_diff(found_json: str, expected: Mapping | None) -> str:
    """The first differing run arguments between a file's ``inputs_json`` and the
    expected inputs, as text ("n = 41, the rule expects 11")."""
    if expected is None:
        return ""
    try:
        found = _flat(json.loads(found_json))
    except (TypeError, ValueError):
        return ""
    want = _flat(expected)
    keys = sorted(set(found) | set(want))
    diffs, kind = [], False
    for k in sorted(keys, key=lambda k: (k not in found or k not in want, k)):  # values first
        if k not in found:
            diffs.append(f"{k} missing")
        elif k not in want:
            diffs.append(f"{k} = {_short(found[k])} not expected")
        elif found[k] != want[k]:
            diffs.append(f"{k} = {_short(found[k])}, the rule expects {_short(want[k])}")
            continue
        else:
            continue
        kind = True
    if not diffs:
        return ""
    more = f" (and {len(diffs) - 3} more)" if len(diffs) > 3 else ""
    return (": " + "; ".join(diffs[:3]) + more
            + (" (a dataset of another kind?)" if kind else ""))


def check_dataset(ds: xr.Dataset, path: str | os.PathLike, expect: Mapping | None = None) -> None:
    """Raise :class:`DatasetError` (one line) unless ``ds``, read from ``path``, is a
    roll dataset matching ``expect`` (an :func:`expectation`; None: provenance only)."""
    fix = _fix(expect)
    if "input_hash" not in ds.attrs:
        raise DatasetError(f"{path}: a NetCDF file without roll provenance (no input_hash "
                           f"attribute): not written by roll; {fix}")
    if not expect:
        return
    for name, want in (expect.get("attrs") or {}).items():
        if name in ds.attrs and not _same(ds.attrs[name], want):
            raise DatasetError(f"{path}: {name} is {_short(_plain(ds.attrs[name]))}, the rule "
                               f"expects {_short(want)} (a dataset of another case); {fix}")
    if expect.get("unknown"):
        _check_known_inputs(ds, path, expect, fix)
    want_hash = expect.get("input_hash")
    if want_hash and ds.attrs["input_hash"] != want_hash:
        diff = _input_diff(ds.attrs.get("inputs_json", ""), expect.get("inputs"))
        raise DatasetError(f"{path}: made from other inputs than the rule's (input_hash "
                           f"{str(ds.attrs['input_hash'])[:12]}, expected {want_hash[:12]}){diff}"
                           f"; {fix}")
    missing = [v for v in expect.get("variables") or () if v not in ds.variables]
    if missing:
        raise DatasetError(f"{path}: no variable {', '.join(missing)} (a dataset of another "
                           f"kind, or an old one); {fix}")


def _check_known_inputs(ds: xr.Dataset, path, expect: Mapping, fix: str) -> None:
    """The run arguments of ``ds`` (its ``inputs_json``), all but ``expect["unknown"]``,
    against ``expect["inputs"]``."""
    try:
        found = json.loads(ds.attrs.get("inputs_json", ""))
    except (TypeError, ValueError):
        found = None
    if not isinstance(found, dict):
        raise DatasetError(f"{path}: no readable inputs_json attribute (not written by "
                           f"roll.io.write_netcdf?); {fix}")
    found = {k: v for k, v in found.items() if k not in expect["unknown"]}
    diff = _input_diff(json.dumps(found), expect["inputs"])
    if diff:
        raise DatasetError(f"{path}: made from other inputs than the rule's{diff}; {fix}")


def _plain(value: Any) -> Any:
    return value.item() if hasattr(value, "item") else value


def read_input(path: str | os.PathLike, expect: Mapping | None = None) -> xr.Dataset:
    """Read the input dataset ``path`` fully and check it (:func:`check_dataset`).

    Raises :class:`DatasetError`, one line naming ``path``, what is wrong and the fix,
    for a missing, empty, non-NetCDF, truncated or foreign file or one made for
    another case than ``expect`` says."""
    fix = _fix(expect)
    p = Path(path)
    if not p.is_file():
        raise DatasetError(f"{path}: no such file; {fix.replace('delete it and rerun', 'rerun')}")
    size = p.stat().st_size
    if size == 0:
        raise DatasetError(f"{path}: empty file (0 bytes); {fix}")
    with open(p, "rb") as fh:
        head = fh.read(8)
    if not any(head.startswith(m) for m in _MAGIC):
        raise DatasetError(f"{path}: not a NetCDF file (it starts with {head[:8]!r}: a text "
                           f"or CSV file?); {fix}")
    try:
        ds = read_netcdf(p)
    except Exception as err:  # noqa: BLE001 - netCDF4/HDF5 raise OSError, RuntimeError, ...
        why = " ".join(str(err).split()).replace(str(p), "").rstrip(": ") or type(err).__name__
        raise DatasetError(f"{path}: unreadable NetCDF file (truncated or corrupt, {size} "
                           f"bytes: {why}); {fix}") from None
    check_dataset(ds, path, expect)
    return ds


def read_inputs(paths: Sequence, expect: Mapping | None = None) -> list[xr.Dataset]:
    """:func:`read_input` of each of ``paths``; ``expect`` maps a path to its
    :func:`expectation` (a path not in it is checked for provenance only)."""
    expect = expect or {}
    return [read_input(p, expect.get(str(p))) for p in paths]


def _hook(kind, value, tb):
    """Print a :class:`DatasetError` as its one line; anything else as Python does."""
    if isinstance(value, DatasetError):
        print(value, file=sys.stderr, flush=True)
    else:
        sys.__excepthook__(kind, value, tb)


def one_line_errors() -> None:
    """Make an uncaught :class:`DatasetError` print as its one line (no traceback)
    and exit with status 1: called by the workflow scripts after redirecting their
    output to the log, so the log's first line is the sentence."""
    sys.excepthook = _hook
