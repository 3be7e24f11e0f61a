"""The claims registry: every checkable number or statement of chapters 3-5
beside the value the pipeline reproduces.

``docs/claims.yaml`` lists the claims.  Each has an ``id``, the thesis ``section``
and ``figure``, the thesis's ``words``, the ``thesis_value``, a ``compute``
mapping naming one of the functions of :data:`COMPUTE` and its arguments (which
dataset, which variable), a ``tolerance`` with its ``tolerance_reason``, and
optional ``evidence`` (why a difference arises: convergence data, the surviving
attractor, an errata entry).  :func:`evaluate` computes every reproduced value
and a status: ``reproduced`` (within tolerance, or the statement holds),
``differs`` or ``not computable`` (the dataset the claim needs is not produced by
this configuration).  Nothing here is tuned: a claim either holds or the
difference is reported.
"""
from __future__ import annotations

import csv
import math
import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import yaml

STATUSES = ("reproduced", "differs", "not computable")


def load_registry(path) -> list[dict]:
    """The claims of the registry YAML at ``path``, checked: unique ids, the
    required keys present, a known compute function."""
    with open(path, encoding="utf-8") as fh:
        doc = yaml.safe_load(fh)
    claims = doc["claims"]
    ids = [c["id"] for c in claims]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise ValueError(f"duplicate claim ids: {sorted(dup)}")
    for c in claims:
        missing = [k for k in ("id", "section", "words", "thesis_value", "compute") if k not in c]
        if missing:
            raise ValueError(f"claim {c.get('id')}: missing {missing}")
        if c["compute"]["function"] not in COMPUTE:
            raise ValueError(f"claim {c['id']}: unknown function {c['compute']['function']!r}")
    return claims


def inputs_of(claims) -> list[str]:
    """Every file the claims read (datasets and tables), sorted."""
    out = set()
    for c in claims:
        for key in ("dataset", "table"):
            if key in c["compute"]:
                out.add(c["compute"][key])
    return sorted(out)


# --------------------------------------------------------------------------- #
# compute functions: (args, files, results so far) -> value (float, bool or str)
# --------------------------------------------------------------------------- #
#: A registry dataset whose name encodes its case: results/<basins|sf>/<model>_nu<nu>_e<e>.nc.
_CASE_NAME = re.compile(r"(?:^|/)results/(?P<kind>basins|sf)/(?P<model>[a-z0-9]+)_nu"
                        r"(?P<nu>\d+(?:\.\d+)?)_e(?P<e>\d+(?:\.\d+)?)\.nc$")
#: The variables a claim reads from each kind of dataset, and the rule that makes it.
_CASE_KINDS = {"basins": ("basin_sweep", ["basin", "stability_fraction"]),
               "sf": ("basin_sweep_sf", ["stability_fraction"])}


def case_expectation(path: str) -> dict | None:
    """What a claim expects of the registry dataset ``path`` when its name encodes
    the case (``results/sf/model1_nu0.88_e0.8.nc``: an S_f sweep of Model 1 at
    nu = 0.88, e = 0.8): a :func:`roll.checks.expectation`-like dict of the model, nu
    and e attributes and the variables of that kind; None for another name."""
    m = _CASE_NAME.search(str(path))
    if m is None:
        return None
    rule, variables = _CASE_KINDS[m["kind"]]
    return {"rule": rule, "attrs": {"model": m["model"], "nu": float(m["nu"]), "e": float(m["e"])},
            "variables": list(variables)}


class InputFiles(dict):
    """The registry path -> file map of :func:`evaluate`, carrying what each file is
    expected to be (``expect``: registry path -> :func:`roll.checks.expectation`)."""

    def __init__(self, files: Mapping, expect: Mapping | None = None):
        super().__init__(files)
        self.expect = dict(expect or {})


def _ds(args, files):
    from roll.checks import read_input  # one line for a corrupt, foreign or wrong dataset

    path = args["dataset"]
    if path not in files or not Path(files[path]).is_file():
        raise FileNotFoundError(path)
    expect = getattr(files, "expect", {})
    return read_input(files[path], expect.get(path) or expect.get(str(files[path]))
                      or case_expectation(path))


def _grazing_energy(args, files, done):
    from roll.physics import grazing_energy

    return grazing_energy(args.get("qi", -0.4), args.get("c3", -1.1), args.get("c5", 0.1))


def _vanishing_angle(args, files, done):
    from roll.physics import vanishing_stability_angle

    return vanishing_stability_angle(args.get("c3", -1.1), args.get("c5", 0.1))


def _threshold(which):
    def f(args, files, done):
        from roll.mapping.charts import erosion_thresholds

        from roll.mapping.charts import erosion_recovery

        ds = _ds(args, files)
        a, sf = ds.a.values, ds.stability_fraction.values
        onset, full = erosion_thresholds(a, sf)
        if which == "onset":
            return onset
        back = erosion_recovery(a, sf)
        if np.isfinite(back):
            return full, (f"S_f is 0 first at a = {full:g} but rises again to "
                          f"{float(sf[a == back][0]):.3f} at a = {back:g} (max "
                          f"{float(sf[a > full].max()):.3f} above); the thesis's 'entire "
                          f"region capsizes above' does not hold on this grid")
        if not np.isfinite(full):
            return full, f"S_f stays above 0 up to a = {a[-1]:g} (min {float(sf.min()):.3f})"
        return full

    return f


def _sf_at(args, files, done):
    ds = _ds(args, files)
    return float(ds.stability_fraction.sel(a=args["a"], method="nearest"))


def _ordered(args, files, done):
    """The claims' reproduced values are ordered by ``relation`` (<= or <)."""
    vals = [done[i]["reproduced"] for i in args["claims"]]
    if any(not isinstance(v, (int, float)) or not math.isfinite(v) for v in vals):
        raise FileNotFoundError("an ordered claim is not computable")
    op = {"<=": lambda x, y: x <= y, "<": lambda x, y: x < y, ">=": lambda x, y: x >= y,
          ">": lambda x, y: x > y}[args.get("relation", "<=")]
    return all(op(x, y) for x, y in zip(vals, vals[1:]))


def _table_value(args, files, done):
    path = args["table"]
    if path not in files or not Path(files[path]).is_file():
        raise FileNotFoundError(path)
    with open(files[path], newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    match = [r for r in rows if all(str(r.get(k)) == str(v) for k, v in args.get("row", {}).items())]
    if len(match) != 1:
        raise LookupError(f"{path}: {len(match)} rows match {args.get('row')}")
    v = match[0][args["column"]]
    if v == "" and args.get("fallback_column"):
        return match[0][args["fallback_column"]]
    try:
        return float(v)
    except ValueError:
        return v


COMPUTE = {
    "grazing_energy": _grazing_energy,
    "vanishing_stability_angle": _vanishing_angle,
    "erosion_onset": _threshold("onset"),
    "full_erosion": _threshold("full"),
    "stability_fraction_at": _sf_at,
    "ordered": _ordered,
    "table_value": _table_value,
}


def _status(value, claim) -> str:
    target = claim["thesis_value"]
    if isinstance(target, bool) or isinstance(value, (bool, np.bool_)):
        return "reproduced" if bool(value) == bool(target) else "differs"
    if isinstance(target, str):
        return "reproduced" if str(value).strip().lower() == target.strip().lower() else "differs"
    if isinstance(value, str) or value is None or not math.isfinite(float(value)):
        return "differs"
    return "reproduced" if abs(float(value) - float(target)) <= float(claim.get("tolerance", 0.0)) \
        else "differs"


def evaluate(claims, files: Mapping[str, str], expect: Mapping | None = None) -> list[dict]:
    """Reproduced value and status of every claim (in registry order).

    ``files`` maps each registry path to the file to read; ``expect`` maps a
    registry path to what the dataset must be (:func:`roll.checks.expectation`, the
    workflow's); without one, a dataset whose name encodes its case is checked
    against that (:func:`case_expectation`).  A wrong dataset raises
    :class:`roll.checks.DatasetError` (one line) rather than giving a value."""
    files = InputFiles(files, expect)
    done: dict[str, dict] = {}
    for c in claims:
        args = c["compute"]
        row = {k: c.get(k) for k in ("id", "section", "figure", "words", "thesis_value",
                                     "tolerance", "tolerance_reason", "evidence", "errata")}
        row["how"] = ", ".join(f"{k}={v}" for k, v in args.items())
        try:
            value = COMPUTE[args["function"]](args, files, done)
            if isinstance(value, tuple):  # (value, what the data say beyond it)
                value, note = value
                row["evidence"] = f"{note}. {row.get('evidence') or ''}".strip()
            if isinstance(value, (np.floating, np.integer)):
                value = value.item()
            row["reproduced"] = value
            row["status"] = _status(value, c)
            if row["status"] == "differs" and isinstance(value, float) and math.isnan(value):
                row["reproduced"] = "not reached on the grid"
        except (FileNotFoundError, LookupError) as exc:
            row["reproduced"] = None
            row["status"] = "not computable"
            row["evidence"] = f"{row.get('evidence') or ''} (input missing: {exc})".strip()
        done[c["id"]] = row
    return list(done.values())


def _fmt(v) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def write_reports(rows, csv_path, md_path) -> None:
    """claims.csv (every field) and a readable claims.md (written atomically)."""
    from roll.io import atomic_text, write_csv

    fields = ["id", "section", "figure", "thesis_value", "reproduced", "status", "tolerance",
              "tolerance_reason", "how", "words", "evidence", "errata"]
    write_csv(csv_path, [{k: r.get(k) for k in fields} for r in rows], fields, _fmt)
    counts = {s: sum(r["status"] == s for r in rows) for s in STATUSES}
    md = ["# Replication claims", "",
          f"{len(rows)} claims: " + ", ".join(f"{n} {s}" for s, n in counts.items()) + ".", "",
          "Each row: what the thesis states, its value, what the pipeline reproduces, and the "
          "status within the stated tolerance. For every claim that differs the evidence "
          "column says what explains it.", "",
          "| id | thesis | thesis value | reproduced | tolerance | status | evidence |",
          "|---|---|---|---|---|---|---|"]
    for r in rows:
        where = f"Sec. {r['section']}" + (f", Fig. {r['figure']}" if r.get("figure") else "")
        ev = (r.get("evidence") or "") + (f" (errata {r['errata']})" if r.get("errata") else "")
        md.append(f"| {r['id']} | {where}: {r['words']} | {_fmt(r['thesis_value'])} | "
                  f"{_fmt(r['reproduced'])} | {_fmt(r.get('tolerance'))} | **{r['status']}** | "
                  f"{ev.strip()} |")
    atomic_text(md_path, "\n".join(md) + "\n")
