"""Golden datasets: small outputs of the smoke workflow pinned in ``tests/golden``.

``tests/golden/manifest.yaml`` lists, per golden file, the workflow output it is
a copy of and the tolerances of its floating variables.  :func:`compare` checks a
fresh output against its golden copy: floating variables with
``xarray.testing.assert_allclose`` at the stated (or default) tolerances,
integer and categorical variables exactly (or up to a stated fraction of cells,
for chaotic basin boundaries), coordinates exactly, and every attribute except
the provenance ones (:data:`roll.io.PROVENANCE_KEYS`) identical.

Regenerate every golden file with ``python tools/regen_goldens.py`` (runs the
smoke workflow in a scratch copy and copies the listed outputs); never edit one by
hand.
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr
import yaml

from roll.io import PROVENANCE_KEYS

DEFAULT_RTOL = 1e-10
DEFAULT_ATOL = 1e-12


def load_manifest(path) -> dict:
    """The golden manifest (``tests/golden/manifest.yaml``) at ``path`` as a dict."""
    with open(path, encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def _comparable_attrs(attrs: Mapping) -> dict:
    """``attrs`` without the provenance keys (which legitimately differ between runs)."""
    return {k: v for k, v in attrs.items() if k not in PROVENANCE_KEYS}


def _same_values(a, b) -> bool:
    """Exact equality of two arrays; NaN equals NaN (floating arrays only)."""
    a, b = np.asarray(a), np.asarray(b)
    nan_aware = np.issubdtype(a.dtype, np.floating) and np.issubdtype(b.dtype, np.floating)
    return np.array_equal(a, b, equal_nan=nan_aware)


def _same_attr(a, b) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray) or (
            isinstance(a, float) and isinstance(b, float)):
        return _same_values(a, b)
    return a == b


def compare(actual: xr.Dataset, expected: xr.Dataset, spec: Mapping | None = None) -> None:
    """Raise AssertionError naming the first difference beyond the tolerances.

    ``spec`` may hold ``rtol`` / ``atol`` (defaults for floating variables),
    ``variables: {name: {rtol, atol, max_mismatch_fraction}}``.
    """
    spec = dict(spec or {})
    per_var = spec.get("variables") or {}
    problems = []
    if set(actual.data_vars) != set(expected.data_vars):
        problems.append(f"variables differ: {sorted(set(actual.data_vars) ^ set(expected.data_vars))}")
    if dict(actual.sizes) != dict(expected.sizes):
        problems.append(f"dimensions differ: {dict(actual.sizes)} vs {dict(expected.sizes)}")
    if problems:
        raise AssertionError("; ".join(problems))
    for name in expected.coords:
        if name not in actual.coords or not _same_values(actual[name].values,
                                                         expected[name].values):
            problems.append(f"coordinate {name} differs")
    ga, ge = _comparable_attrs(actual.attrs), _comparable_attrs(expected.attrs)
    for key in sorted(set(ga) | set(ge)):
        if key not in ga or key not in ge or not _same_attr(ga[key], ge[key]):
            problems.append(f"attribute {key}: {ga.get(key)!r} vs {ge.get(key)!r}")
    for name in expected.data_vars:
        a, e = actual[name], expected[name]
        vs = per_var.get(name, {})
        for key in sorted(set(a.attrs) | set(e.attrs)):
            if not _same_attr(a.attrs.get(key), e.attrs.get(key)):
                problems.append(f"{name}.{key}: {a.attrs.get(key)!r} vs {e.attrs.get(key)!r}")
        if np.issubdtype(e.dtype, np.floating):
            try:
                xr.testing.assert_allclose(a, e, rtol=vs.get("rtol", spec.get("rtol", DEFAULT_RTOL)),
                                           atol=vs.get("atol", spec.get("atol", DEFAULT_ATOL)))
            except AssertionError as exc:
                problems.append(f"{name}: {str(exc).splitlines()[0]}")
        else:
            diff = np.asarray(a.values != e.values)
            allowed = vs.get("max_mismatch_fraction", 0.0)
            frac = float(diff.mean()) if diff.size else 0.0
            if frac > allowed:
                problems.append(f"{name}: {int(diff.sum())} of {diff.size} cells differ "
                                f"(fraction {frac:.3g} > allowed {allowed})")
    if problems:
        raise AssertionError("; ".join(problems))


def compare_file(actual_path, golden_path, spec: Mapping | None = None) -> None:
    """Compare a fresh output with its golden copy: NetCDF through :func:`compare`,
    CSV tables cell by cell as text (they are written with fixed formats)."""
    if str(golden_path).endswith(".csv"):
        import csv

        with open(actual_path, newline="", encoding="utf-8") as fa, \
                open(golden_path, newline="", encoding="utf-8") as fe:
            got, want = list(csv.reader(fa)), list(csv.reader(fe))
        if got != want:
            diff = [(i, g, w) for i, (g, w) in enumerate(zip(got, want)) if g != w][:3]
            raise AssertionError(f"{actual_path}: {len(got)} vs {len(want)} rows; first "
                                 f"differences (row, got, golden): {diff}")
        return
    from roll.io import read_netcdf

    compare(read_netcdf(actual_path), read_netcdf(golden_path), spec)
