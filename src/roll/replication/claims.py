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
this configuration, or, with the function ``not_computable``, no data can check it:
an experimental record the thesis does not give; its ``reason`` is reported).
Nothing here is tuned: a claim either holds or the difference is reported.
"""
from __future__ import annotations

import csv
import itertools
import math
import operator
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
        for key in ("dataset", "table", "integrity"):
            if key in c["compute"]:
                out.add(c["compute"][key])
        out.update(p["dataset"] for p in c["compute"].get("points", []))
    return sorted(out)


class NotComputable(LookupError):
    """A claim that no data of ``roll`` can check (an experimental record the thesis
    does not give); its message is the reason, reported as the claim's evidence."""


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
        extra = _integrity_note(args, files, full)
        if np.isfinite(back):
            return full, (f"S_f is 0 first at a = {full:g} but rises again to "
                          f"{float(sf[a == back][0]):.3f} at a = {back:g} (max "
                          f"{float(sf[a > full].max()):.3f} above); the thesis's 'entire "
                          f"region capsizes above' does not hold on this grid" + extra)
        if not np.isfinite(full):
            return full, (f"S_f stays above 0 up to a = {a[-1]:g} (min {float(sf.min()):.3f})"
                          + extra)
        return (full, extra.lstrip("; ")) if extra else full

    return f


def _integrity_note(args, files, a_full) -> str:
    """"; <the integrity stage's evidence>" for a full-erosion claim whose ``integrity``
    dataset this configuration made (:func:`roll.mapping.integrity_summary.erosion_evidence`),
    else ""."""
    path = args.get("integrity")
    if not path or path not in files or not Path(files[path]).is_file():
        return ""
    from roll.checks import read_input
    from roll.mapping.integrity_summary import erosion_evidence

    expect = getattr(files, "expect", {})
    return "; " + erosion_evidence(read_input(files[path], expect.get(path)), a_full)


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


def _read_table(path, files) -> list[dict]:
    if path not in files or not Path(files[path]).is_file():
        raise FileNotFoundError(path)
    with open(files[path], newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def _one_row(rows, sel, path) -> dict:
    match = [r for r in rows if all(str(r.get(k)) == str(v) for k, v in sel.items())]
    if len(match) != 1:
        raise LookupError(f"{path}: {len(match)} rows match {sel}")
    return match[0]


def _table_value(args, files, done):
    path = args["table"]
    match = [_one_row(_read_table(path, files), args.get("row", {}), path)]
    v = match[0][args["column"]]
    if v == "" and args.get("fallback_column"):
        return match[0][args["fallback_column"]]
    try:
        return float(v)
    except ValueError:
        return v


#: The relations a claim may state between two numbers ("==" within ``tol``).
_RELATIONS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge}


def _holds(x, y, relation, tol=0.0) -> bool:
    return abs(x - y) <= tol if relation == "==" else _RELATIONS[relation](x, y)


def _cell(row, column):
    """A table cell as a float, or None (empty: a capsized run has no amplitude)."""
    try:
        return float(row[column])
    except (TypeError, ValueError):
        return None


def _why_empty(row) -> str:
    return row.get("status") or "no value"


def _table_relation(args, files, done):
    """``column`` of the ``row`` stands in ``relation`` to the number ``than`` or to
    the same column of the row ``row`` + ``than_row``; with ``over`` (column ->
    values) for every combination of those values.  An empty cell fails."""
    path, rel, tol = args["table"], args["relation"], float(args.get("tol", 0.0))
    rows = _read_table(path, files)
    over = args.get("over") or {}
    ok, notes = True, []
    for combo in itertools.product(*over.values()):
        sel = dict(args.get("row", {}), **dict(zip(over, combo)))
        where = ", ".join(f"{k} = {v}" for k, v in zip(over, combo))
        at = f"{where}: " if where else ""
        r = _one_row(rows, sel, path)
        x = _cell(r, args["column"])
        if "than_row" in args:
            r2 = _one_row(rows, dict(sel, **args["than_row"]), path)
            y, why = _cell(r2, args["column"]), f"{args['than_row']}: {_why_empty(r2)}"
        else:
            y, why = float(args["than"]), ""
        if x is None or y is None:
            ok = False
            notes.append(at + (_why_empty(r) if x is None else why))
            continue
        h = _holds(x, y, rel, tol)
        ok &= h
        notes.append(at + f"{x:.4g} {rel if h else 'not ' + rel} {y:.4g}")
    return ok, f"{args['column']}: " + "; ".join(notes)


def _table_sequence(args, files, done):
    """``column`` over the rows ``row`` + {``by``: v} for v in ``values`` (in that
    order): each consecutive pair in ``relation``.  An empty cell fails."""
    path, rel = args["table"], args["relation"]
    rows = _read_table(path, files)
    cells = [_one_row(rows, dict(args.get("row", {}), **{args["by"]: v}), path)
             for v in args["values"]]
    xs = [_cell(r, args["column"]) for r in cells]
    note = f"{args['column']} at {args['by']} = " + ", ".join(
        f"{v}: {x:.4g}" if x is not None else f"{v}: {_why_empty(r)}"
        for v, x, r in zip(args["values"], xs, cells))
    if any(x is None for x in xs):
        return False, note
    return all(_holds(x, y, rel) for x, y in zip(xs, xs[1:])), note


def _sf_eroded(args, files, done):
    """S_f < 1 at amplitude ``a`` (the safe basin is eroded)."""
    sf = _sf_at(args, files, done)
    return sf < 1.0, f"S_f = {sf:.4g}"


def _sf_sequence(args, files, done):
    """S_f at each of ``points`` ({dataset, a}) in order: consecutive pairs in
    ``relation`` ("<": the eroded area grows from one to the next)."""
    sfs = [_sf_at(p, files, done) for p in args["points"]]
    note = "S_f = " + ", ".join(f"{x:.4g}" for x in sfs)
    return all(_holds(x, y, args["relation"]) for x, y in zip(sfs, sfs[1:])), note


def _sf_nonincreasing(args, files, done):
    """S_f never rises with the amplitude over the whole sweep ``dataset``."""
    ds = _ds(args, files)
    a, sf = ds.a.values, ds.stability_fraction.values
    up = np.flatnonzero(np.diff(sf) > 0)
    if up.size == 0:
        return True
    i = int(up[0])
    return False, (f"S_f rises from {sf[i]:.3f} at a = {a[i]:g} to {sf[i + 1]:.3f} at "
                   f"a = {a[i + 1]:g} ({up.size} rises on the grid)")


def _integrity_decreasing(args, files, done):
    """``variable`` (gim, or iim at the first opening radius) of the integrity
    continuation ``dataset`` never rises over the computed amplitudes in
    [``a_from``, ``a_to``] (the compact safe area shrinks: "the eroded area
    increases", measured without the fractal fingers)."""
    ds = _ds(args, files)
    a = ds.a.values
    y = ds[args["variable"]].values
    y = y[:, 0] if y.ndim == 2 else y
    sel = (a >= float(args["a_from"]) - 1e-12) & (a <= float(args["a_to"]) + 1e-12)
    note = f"{args['variable'].upper()} at a = " + ", ".join(f"{x:g}: {v:.3f}"
                                                          for x, v in zip(a[sel], y[sel]))
    return bool(np.all(np.diff(y[sel]) <= 0)), note


def _erosion_width(args, files, done):
    """Full-erosion minus onset amplitude of the sweep ``dataset`` (the amplitude
    range over which S_f falls from 1 to 0: the smaller, the steeper the curve)."""
    from roll.mapping.charts import erosion_thresholds

    ds = _ds(args, files)
    onset, full = erosion_thresholds(ds.a.values, ds.stability_fraction.values)
    return full - onset, f"onset {onset:g}, full erosion {full:g}"


def _band(args, files):
    ds = _ds(args, files)
    da = ds[args["variable"]]
    for k, v in (args.get("select") or {}).items():
        da = da.sel({k: v}, method="nearest")
    x, v = da[args["coord"]].values, da.values
    return x, (v > 0) if args.get("where", "positive") == "positive" else (v < 1)


def _band_edge(args, files, done):
    """Lowest (``edge: low``) or highest ``coord`` value where ``variable`` > 0
    (``where: positive``, e.g. the rollover fraction) or < 1 (``where: eroded``,
    S_f), after ``select``; NaN when there is none."""
    x, inside = _band(args, files)
    if not inside.any():
        return math.nan, f"no {args['coord']} on the grid has {args['variable']} {args.get('where')}"
    xs = x[inside]
    gaps = int(np.count_nonzero(np.diff(np.flatnonzero(inside)) > 1))
    edge = float(xs.min() if args["edge"] == "low" else xs.max())
    return edge, (f"{args['coord']} = {xs.min():g} to {xs.max():g} on the grid"
                  + (f", in {gaps + 1} separate intervals" if gaps else ", one interval"))


def _band_widens(args, files, done):
    """The range of ``coord`` (nu) where S_f < 1 (its grid points times the grid
    step) never shrinks as ``along`` (a) grows over the chart ``dataset``, and grows
    somewhere."""
    ds = _ds(args, files)
    sf = ds.stability_fraction.transpose(args["along"], args["coord"])
    x = sf[args["coord"]].values
    step = float(np.min(np.diff(x))) if x.size > 1 else 0.0
    spans = [float(np.count_nonzero(r < 1)) * step for r in sf.values]
    along = sf[args["along"]].values
    shrink = [i for i in range(len(spans) - 1) if spans[i + 1] < spans[i]]
    note = f"range of {args['coord']} with S_f < 1 at {args['along']} = " + ", ".join(
        f"{a:g}: {s:.3g}" for a, s in zip(along, spans))
    return not shrink and spans[-1] > spans[0], note


def _unperturbed_orbit(args, files, done):
    """The kind of the unperturbed orbit of energy ``H`` (eq. 3.8 with the barrier):
    "periodic" below the grazing energy, "impact" between it and the energy V(q_c)
    at the vanishing-stability angle, "unbounded" above."""
    from roll.physics import grazing_energy, potential, vanishing_stability_angle

    qi, c3, c5 = args.get("qi", -0.4), args.get("c3", -1.1), args.get("c5", 0.1)
    h = float(args["H"])
    hg, hc = grazing_energy(qi, c3, c5), potential(vanishing_stability_angle(c3, c5), c3, c5)
    kind = "periodic" if h < hg else "impact" if h < hc else "unbounded"
    return kind, f"H_g = {hg:.7g}, V(q_c) = {float(hc):.6g}"


def _escape_energy(args, files, done):
    """V(q_c): the energy above which the unperturbed motion is unbounded (the
    potential at the vanishing-stability angle q_c, Zhuravlev |z| = q_c - q_i)."""
    from roll.physics import potential, vanishing_stability_angle

    c3, c5 = args.get("c3", -1.1), args.get("c5", 0.1)
    return float(potential(vanishing_stability_angle(c3, c5), c3, c5))


def _zhuravlev(which):
    def f(args, files, done):
        from roll.physics import zhuravlev_potential, zhuravlev_restoring

        fn = zhuravlev_restoring if which == "restoring" else zhuravlev_potential
        return float(fn(args["z"], args.get("qi", -0.4), args.get("c3", -1.1), args.get("c5", 0.1)))

    return f


def _restoring_root(args, files, done):
    """The ``index``-th positive root (deg) of eq. 5.22 for ``omega_n``, ``c3``, ``c5``."""
    from roll.experiment.theory import restoring_roots

    return float(restoring_roots(args["omega_n"], args["c3"], args["c5"])[args["index"]])


def _restitution_limits(args, files, done):
    """Eq. 5.23 with ``c1``, ``c2``: e = 1 at |phi'_-| = 0, e falls strictly and
    tends to 0 (checked on 0-100 rad/s, e(100 rad/s) below 1e-12)."""
    v = np.linspace(0.0, 100.0, 10001)
    e = np.exp(args["c1"] * v + args["c2"] * v**2)
    ok = bool(e[0] == 1.0 and np.all(np.diff(e) < 0) and e[-1] < 1e-12)
    return ok, f"e(0) = {e[0]:g}, e(1 rad/s) = {np.exp(args['c1'] + args['c2']):.4f}"


def _successive_peaks(args, files, done):
    """The record ``variable`` of ``dataset`` has at least two positive peaks (the
    release counts as one): eq. 5.19 needs two successive ones."""
    ds = _ds(args, files)
    p = ds[args["variable"]].values
    inner = np.flatnonzero((p[1:-1] > p[:-2]) & (p[1:-1] >= p[2:]) & (p[1:-1] > 0)) + 1
    n = int(inner.size + (p[0] > 0 and p[0] >= p[1]))
    return n >= 2, f"{n} positive peak(s) in {args['variable']}"


def _not_computable(args, files, done):
    """No data of roll checks the claim: raises :class:`NotComputable` (``reason``)."""
    raise NotComputable(args["reason"])


COMPUTE = {
    "grazing_energy": _grazing_energy,
    "vanishing_stability_angle": _vanishing_angle,
    "erosion_onset": _threshold("onset"),
    "full_erosion": _threshold("full"),
    "stability_fraction_at": _sf_at,
    "ordered": _ordered,
    "table_value": _table_value,
    "table_relation": _table_relation,
    "table_sequence": _table_sequence,
    "sf_eroded": _sf_eroded,
    "sf_sequence": _sf_sequence,
    "sf_nonincreasing": _sf_nonincreasing,
    "erosion_width": _erosion_width,
    "integrity_decreasing": _integrity_decreasing,
    "band_edge": _band_edge,
    "band_widens": _band_widens,
    "unperturbed_orbit": _unperturbed_orbit,
    "escape_energy": _escape_energy,
    "zhuravlev_restoring": _zhuravlev("restoring"),
    "zhuravlev_potential": _zhuravlev("potential"),
    "restoring_root": _restoring_root,
    "restitution_limits": _restitution_limits,
    "successive_peaks": _successive_peaks,
    "not_computable": _not_computable,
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
        except NotComputable as exc:
            row["reproduced"] = None
            row["status"] = "not computable"
            row["evidence"] = f"{row.get('evidence') or ''} (not computable: {exc})".strip()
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


def status_counts(rows) -> dict[str, int]:
    """How many of the evaluated claims ``rows`` have each status of :data:`STATUSES`."""
    return {s: sum(r["status"] == s for r in rows) for s in STATUSES}


def summary_rst(rows) -> str:
    """The claims summary of the report's landing page (RST): a one-row table of the
    number of claims reproduced, differing and not computable, and the total."""
    counts = status_counts(rows)
    cells = [*STATUSES, "total"], [*(str(counts[s]) for s in STATUSES), str(len(rows))]
    lines = [".. list-table:: Thesis claims (results/report/claims.csv)", "   :header-rows: 1", ""]
    for row in cells:
        lines += [f"   * - {row[0]}"] + [f"     - {c}" for c in row[1:]]
    return "\n".join(lines) + "\n"


def write_reports(rows, csv_path, md_path, html_path=None, summary_path=None) -> None:
    """claims.csv (every field), a readable claims.md and, when given, the report's
    HTML table ``html_path`` (the counts, then every claim, coloured by status) and
    the landing page's summary ``summary_path`` (:func:`summary_rst`), all written
    atomically."""
    from roll.io import atomic_text, write_csv
    from roll.replication.html import write_csv_html

    fields = ["id", "section", "figure", "thesis_value", "reproduced", "status", "tolerance",
              "tolerance_reason", "how", "words", "evidence", "errata"]
    write_csv(csv_path, [{k: r.get(k) for k in fields} for r in rows], fields, _fmt)
    counts = status_counts(rows)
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
    if html_path is not None:
        intro = (f"<p><b>{len(rows)} claims</b>: "
                 + ", ".join(f"{n} {s}" for s, n in counts.items())
                 + ". Each row: what the thesis states (section, figure, words), its value, the "
                 "value reproduced here and the status within the stated tolerance; the "
                 "evidence column says what explains a difference.</p>")
        write_csv_html(csv_path, html_path, "Replication claims", intro, status_column="status")
    if summary_path is not None:
        atomic_text(summary_path, summary_rst(rows))
