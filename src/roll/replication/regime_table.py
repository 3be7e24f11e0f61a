"""The regimes the thesis names in words (sections 3.4.1, 4.2.2, 4.3.2), checked.

:data:`THESIS_CLAIMS` lists every (model, e, nu, a) for which the thesis states a
response regime - with the initial condition where it gives one - quoted from
the text.  :func:`check_claims` classifies, for each claim, the stated initial
condition (if any) and a seeded sample of the grazing-orbit domain
(:func:`roll.mapping.bifurcation.grazing_sample`) with
:func:`roll.analysis.classify.classify_batch`, and returns a dataset; :func:`claims_table`
turns it into the rows of ``results/tables/regimes.csv``: the regimes found and
whether the thesis's regime occurs (at the stated initial condition, in the
sample, or both).

A claim's ``regime`` is a name of :data:`roll.analysis.classify.REGIMES`, or ``periodic``
(any period-k response, for "periodic motion").  ``period`` and
``impacts_per_cycle`` (impacts per ``period`` forcing periods) are given where
the thesis states them, e.g. "period-four ... one impact per two excitation
periods" is period 4 with 2 impacts per cycle.  ``impacts_per_period`` records a
stated impact rate of a non-periodic response ("one impact per 10 excitation
periods").
"""
from __future__ import annotations

import csv
import io as _io
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import xarray as xr

from roll.analysis.classify import (
    PERIODIC_REGIMES,
    REGIMES,
    TRANSIENT_KINDS,
    ClassifySettings,
    classify_batch,
)
from roll.io import flag_attrs
from roll.mapping.bifurcation import grazing_sample
from roll.params import Numerics, ParameterError, RollParams
from roll.analysis.regimes import CLAIM_REGIMES, regime_matches

__all__ = ["Claim", "THESIS_CLAIMS", "CLAIM_REGIMES", "check_claims", "claims_table",
           "table_csv", "write_table", "TABLE_COLUMNS", "regime_matches"]



@dataclass(frozen=True)
class Claim:
    section: str  # thesis section, e.g. "3.4.1.1"
    figure: str  # thesis figure showing it, e.g. "3.5(d)"
    model: str
    e: float
    nu: float
    a: float
    regime: str  # a CLAIM_REGIMES name
    period: int = 0  # stated period k (0: not stated)
    impacts_per_cycle: int = -1  # stated impacts per k periods (-1: not stated)
    impacts_per_period: float = float("nan")  # stated impact rate of a non-periodic response
    z0: float = float("nan")  # stated initial condition (NaN: none given)
    dz0: float = float("nan")
    text: str = ""  # the thesis's words


def _c(section, figure, model, e, nu, a, regime, text, **kw):
    return Claim(section, figure, model, e, nu, a, regime, text=text, **kw)


_E, _M1, _M2 = "elastic", "model1", "model2"
#: Every regime the thesis states in words in sections 3.4.1, 4.2.2 and 4.3.2.
THESIS_CLAIMS: tuple[Claim, ...] = (
    # 3.4.1.1, elastic, nu = 0.88 (Figs. 3.5-3.8, 3.10)
    _c("3.4.1.1", "3.5(a)", _E, 1.0, 0.88, 0.02, "period_one",
       "the response is periodic and the ship roll amplitude does not reach the barrier"),
    _c("3.4.1.1", "3.5(b)", _E, 1.0, 0.88, 0.046, "modulated", impacts_per_period=0.1,
       text="assumes amplitude modulated pattern ... one impact per 10 excitation periods"),
    _c("3.4.1.1", "3.5(c)", _E, 1.0, 0.88, 0.084, "chaotic",
       "the response is bounded chaotic with multi-impacts"),
    _c("3.4.1.1", "3.5(d)", _E, 1.0, 0.88, 0.094, "multi_periodic", period=4,
       impacts_per_cycle=2,
       text="periodic motion with period-four ... one impact per two excitation periods"),
    _c("3.4.1.1", "3.5(e)", _E, 1.0, 0.88, 0.106, "multi_periodic", period=3,
       impacts_per_cycle=1, text="period-three ... one impact every three excitation periods"),
    _c("3.4.1.1", "3.5(f)", _E, 1.0, 0.88, 0.11, "multi_periodic", period=7,
       text="followed by period-7"),
    _c("3.4.1.1", "3.10", _E, 1.0, 0.88, 0.084, "rollover",
       "rollover motion exists for excitation amplitude a >= 0.084"),
    _c("3.4.1.1", "3.5", _E, 1.0, 0.88, 0.12, "rollover",
       "for any excitation amplitude a >= 0.12, the ship experiences rollover motion"),
    # 3.4.1.2, elastic, nu = 0.94 (Figs. 3.11-3.14, 3.16)
    _c("3.4.1.2", "3.11(a)", _E, 1.0, 0.94, 0.008, "period_one",
       "the response is periodic and the ship does not experience impact"),
    _c("3.4.1.2", "3.11(b)", _E, 1.0, 0.94, 0.04, "period_two",
       "the response experiences period doubling"),
    _c("3.4.1.2", "3.11(c)", _E, 1.0, 0.94, 0.06, "period_one_impact", period=1,
       impacts_per_cycle=1,
       text="periodic and the ship experiences impact ... one impact every excitation period"),
    _c("3.4.1.2", "3.11(d)", _E, 1.0, 0.94, 0.07, "modulated",
       "the response possesses modulated motion"),
    _c("3.4.1.2", "3.11(e)", _E, 1.0, 0.94, 0.096, "multi_periodic",
       "multi-periodic response"),
    _c("3.4.1.2", "3.11(f)", _E, 1.0, 0.94, 0.12, "multi_periodic", period=3,
       text="followed by period-three"),
    _c("3.4.1.2", "3.16", _E, 1.0, 0.94, 0.064, "rollover",
       "rollover motion exists for excitation amplitude a >= 0.064"),
    # 3.4.1.3, elastic, nu = 1.2 (Figs. 3.17-3.20, 3.22)
    _c("3.4.1.3", "3.17(a)", _E, 1.0, 1.2, 0.036, "period_one",
       "periodic and does not experience impact with the barrier"),
    _c("3.4.1.3", "3.17(b)", _E, 1.0, 1.2, 0.088, "period_one_impact", period=1,
       impacts_per_cycle=1,
       text="some initial conditions yield periodic response which experiences impact every "
            "excitation period"),
    _c("3.4.1.3", "3.22", _E, 1.0, 1.2, 0.044, "rollover",
       "it coexists with rollover motion for a >= 0.044"),
    _c("3.4.1.3", "3.22", _E, 1.0, 1.2, 0.064, "period_one_impact",
       "periodic impact motion over the excitation amplitude range 0.064 <= a <= 0.156"),
    _c("3.4.1.3", "3.22", _E, 1.0, 1.2, 0.156, "period_one_impact",
       "periodic impact motion over the excitation amplitude range 0.064 <= a <= 0.156"),
    # 4.2.2, elastic vs model1 (e = 0.8), nu = 0.88 (Figs. 4.2-4.9, 4.12, 4.14, 4.16)
    *(_c("4.2.2", "4.2", m, e, 0.88, 0.06, "multi_periodic", period=6, impacts_per_cycle=2,
         z0=0.01, dz0=0.01,
         text="both ... yield the multiperiodic motion (period six) characterized by one "
              "impact every three excitation periods")
      for m, e in ((_E, 1.0), (_M1, 0.8))),
    _c("4.2.2", "4.3(a)", _E, 1.0, 0.88, 0.06, "modulated", impacts_per_period=0.25,
       z0=0.11, dz0=-0.19,
       text="elastic impact yields modulated response characterized by one impact every four "
            "excitation periods"),
    _c("4.2.2", "4.3(b)", _M1, 0.8, 0.88, 0.06, "multi_periodic", impacts_per_period=1 / 7,
       z0=0.11, dz0=-0.19,
       text="inelastic impact yields multi-periodic response characterized by one impact every "
            "seven excitation periods"),
    _c("4.2.2", "4.4(a)", _E, 1.0, 0.88, 0.084, "chaotic", z0=0.15, dz0=0.31,
       text="elastic impact yields chaotic motion"),
    _c("4.2.2", "4.4(b)", _M1, 0.8, 0.88, 0.084, "periodic", z0=0.15, dz0=0.31,
       text="inelastic impact yields periodic motion"),
    *(_c("4.2.2", "4.5", m, e, 0.88, 0.084, "multi_periodic", period=4, z0=0.01, dz0=0.03,
         text="both cases lead to period-four response") for m, e in ((_E, 1.0), (_M1, 0.8))),
    *(_c("4.2.2", "4.6", m, e, 0.88, 0.104, "multi_periodic", period=3, z0=0.01, dz0=0.01,
         text="both cases yield period three response") for m, e in ((_E, 1.0), (_M1, 0.8))),
    *(_c("4.2.2", "4.7", m, e, 0.88, 0.104, "chaotic", z0=0.15, dz0=-0.11,
         text="both cases yield chaotic response") for m, e in ((_E, 1.0), (_M1, 0.8))),
    _c("4.2.2", "4.8(a)", _E, 1.0, 0.88, 0.104, "chaotic", z0=0.15, dz0=0.09,
       text="elastic impact yields chaotic motion"),
    _c("4.2.2", "4.8(b)", _M1, 0.8, 0.88, 0.104, "multi_periodic", period=3, z0=0.15, dz0=0.09,
       text="inelastic impact yields period-three motion"),
    *(_c("4.2.2", "4.9(a)", _E, 1.0, 0.88, 0.104, "rollover", z0=0.65, dz0=dz,
         text="e = 1 yields ship capsizing (text: z0' = -0.33, caption: -0.23)")
      for dz in (-0.33, -0.23)),
    *(_c("4.2.2", "4.9(b)", _M1, 0.8, 0.88, 0.104, "multi_periodic", z0=0.65, dz0=dz,
         text="e = 0.8 yields multi-periodic motion (text: z0' = -0.33, caption: -0.23)")
      for dz in (-0.33, -0.23)),
    _c("4.2.2", "4.12", _M1, 0.8, 0.88, 0.092, "rollover",
       "rollover motion exists for excitation amplitude a >= 0.092"),
    _c("4.2.2", "4.14", _M1, 0.8, 0.94, 0.068, "rollover",
       "rollover motion exists for excitation amplitude a >= 0.068"),
    _c("4.2.2", "4.16", _M1, 0.8, 1.2, 0.048, "rollover",
       "for inelastic impact, e = 0.8, rollover motion exists for a >= 0.048"),
    # 4.3.2, model1 vs model2 (e = 0.8), nu = 0.88 (Figs. 4.17-4.20, 4.23, 4.26, 4.29)
    _c("4.3.2", "4.17(a)", _M1, 0.8, 0.88, 0.084, "multi_periodic", z0=0.01, dz0=0.01,
       text="Model 1 yields multi-periodic response"),
    _c("4.3.2", "4.17(b)", _M2, 0.8, 0.88, 0.084, "modulated", z0=0.01, dz0=0.01,
       text="Model 2 gives modulated response"),
    _c("4.3.2", "4.18(a)", _M1, 0.8, 0.88, 0.12, "chaotic", z0=0.01, dz0=0.01,
       text="Figure 4.18 (a) reveals chaotic response"),
    _c("4.3.2", "4.18(b)", _M2, 0.8, 0.88, 0.12, "multi_periodic", period=3, z0=0.01, dz0=0.01,
       text="Figure 4.18 (b) exhibits period-three response"),
    _c("4.3.2", "4.19(a)", _M1, 0.8, 0.88, 0.12, "chaotic", z0=0.01, dz0=0.03,
       text="Figure 4.19 (a) shows chaotic response as predicted by Model 1"),
    _c("4.3.2", "4.19(b)", _M2, 0.8, 0.88, 0.12, "modulated", z0=0.01, dz0=0.03,
       text="Model 2 predicts modulated response"),
    _c("4.3.2", "4.20(a)", _M1, 0.8, 0.88, 0.12, "rollover", z0=0.19, dz0=0.13,
       text="Model 1 yields rollover or ship capsizing, while Model 2 yields safe ship motion"),
    _c("4.3.2", "4.20(b)", _M2, 0.8, 0.88, 0.12, "modulated", z0=0.19, dz0=0.13,
       text="Model 2 yields modulated response and multi-periodic response"),
    _c("4.3.2", "4.23", _M2, 0.8, 0.88, 0.116, "rollover",
       "rollover motion exists for excitation amplitude a >= 0.116"),
    _c("4.3.2", "4.26", _M2, 0.8, 0.94, 0.092, "rollover",
       "rollover motion exists for excitation amplitude a >= 0.092"),
    _c("4.3.2", "4.29", _M2, 0.8, 1.2, 0.084, "rollover",
       "rollover motion exists for excitation amplitude a >= 0.084"),
)


def _check_claim(c: Claim) -> None:
    if c.regime not in CLAIM_REGIMES:
        raise ParameterError(f"regime = {c.regime!r} is not one of {', '.join(CLAIM_REGIMES)}",
                             "regime")


def check_claims(physics: RollParams, claims=THESIS_CLAIMS, n_ic: int = 32, seed: int = 0,
                 numerics: Numerics = Numerics(), settings: ClassifySettings = ClassifySettings(),
                 threads: int = 1) -> xr.Dataset:
    """Classify, for every claim, its stated initial condition (``ic`` = 0; NaN
    results where none is stated) and ``n_ic`` grazing-orbit samples (``ic`` >= 1).

    ``physics`` supplies every parameter but model, e, nu and a (taken from the
    claim).  Returns a dataset with dims (claim, ic).
    """
    claims = tuple(claims)
    if not claims:
        raise ParameterError("claims: need at least one claim", "claims")
    z0s, dz0s = grazing_sample(physics, n_ic, seed)
    m = n_ic + 1
    names = ("regime", "period", "impacts_per_cycle", "impacts_per_period", "lyapunov",
             "zero_one", "transient_kind", "transient_lyapunov", "settle_periods",
             "periods_total")
    for c in claims:
        _check_claim(c)
    # one classification per (model, e, nu, a): the sample and every stated IC there
    groups: dict[tuple, list[int]] = {}
    for i, c in enumerate(claims):
        groups.setdefault((c.model, c.e, c.nu, c.a), []).append(i)
    rows: dict[int, dict] = {}
    for (model, e, nu, a), members in groups.items():
        p = physics.replace(model=model, e=e, nu=nu, a=a)
        stated = sorted({(claims[i].z0, claims[i].dz0) for i in members
                         if np.isfinite(claims[i].z0)})
        z = np.concatenate([[s_[0] for s_ in stated], z0s])
        d = np.concatenate([[s_[1] for s_ in stated], dz0s])
        r = classify_batch(p, z + p.qi, d, numerics, settings, threads, n_samples=1)
        ns = len(stated)
        for i in members:
            c = claims[i]
            row = {}
            for k in names:
                col = getattr(r, k)
                full = np.full(m, -1 if col.dtype.kind in "iub" else np.nan, dtype=col.dtype)
                full[1:] = col[ns:]
                if np.isfinite(c.z0):
                    full[0] = col[stated.index((c.z0, c.dz0))]
                row[k] = full
            rows[i] = row
    out = {k: [rows[i][k] for i in range(len(claims))] for k in names}
    claim_dim = ("claim",)
    meta = {f.name: [getattr(c, f.name) for c in claims] for f in fields(Claim)}
    ds = xr.Dataset(
        {
            "regime": (("claim", "ic"), np.stack(out["regime"]).astype(np.int8), {
                "units": "1", "long_name": "response regime found (-1: no stated initial condition)",
                **flag_attrs(range(-1, len(REGIMES)), ("none",) + REGIMES)}),
            "period": (("claim", "ic"), np.stack(out["period"]).astype(np.int16),
                       {"units": "1", "long_name": "period k found (0: not periodic)"}),
            "impacts_per_cycle": (("claim", "ic"), np.stack(out["impacts_per_cycle"]).astype(
                np.int32), {"units": "1", "long_name": "impacts per k periods found"}),
            "impacts_per_period": (("claim", "ic"), np.stack(out["impacts_per_period"]),
                                   {"units": "1", "long_name": "impacts per forcing period"}),
            "lyapunov": (("claim", "ic"), np.stack(out["lyapunov"]), {
                "units": "1", "long_name": "largest Lyapunov exponent per forcing period"}),
            "zero_one": (("claim", "ic"), np.stack(out["zero_one"]),
                         {"units": "1", "long_name": "0-1 test for chaos K"}),
            "transient_kind": (("claim", "ic"), np.stack(out["transient_kind"]).astype(np.int8),
                               {"units": "1", "long_name": "transient before the regime "
                                "(0 decay, 1 modulated, 2 chaotic; -1 none stated)"}),
            "transient_lyapunov": (("claim", "ic"), np.stack(out["transient_lyapunov"]), {
                "units": "1", "long_name": "exponent per forcing period of a non-converging "
                "transient (NaN: none)"}),
            "settle_periods": (("claim", "ic"), np.stack(out["settle_periods"]).astype(np.int32),
                               {"units": "1", "long_name": "forcing periods before the final run"}),
            "periods_total": (("claim", "ic"), np.stack(out["periods_total"]).astype(np.int32),
                              {"units": "1", "long_name": "forcing periods integrated in all"}),
            **{f"claim_{k}": (claim_dim, np.array(v), {"units": "1", "long_name": f"thesis claim: {k}"})
               for k, v in meta.items()},
        },
        coords={
            "claim": ("claim", np.arange(len(claims), dtype=np.int32),
                      {"units": "1", "long_name": "claim index (roll.replication.regime_table.THESIS_CLAIMS)"}),
            "ic": ("ic", np.arange(m, dtype=np.int32), {
                "units": "1", "long_name": "0: the thesis's initial condition; >= 1: grazing sample"}),
            "z0": ("ic", np.concatenate([[np.nan], z0s]), {
                "units": "1", "long_name": "sample initial z0 (ic 0: see claim_z0)"}),
            "dz0": ("ic", np.concatenate([[np.nan], dz0s]), {
                "units": "1", "long_name": "sample initial z0' (ic 0: see claim_dz0)"}),
        },
        attrs={**{k: v for k, v in physics.as_dict().items()
                  if k not in ("model", "e", "nu", "a")},
               "n_ic": int(n_ic), "seed": int(seed), "classifier": settings.as_dict(),
               "steps_per_period": numerics.steps_per_period,
               "max_events_per_step": numerics.max_events_per_step,
               "title": "thesis regime claims (sections 3.4.1, 4.2.2, 4.3.2) checked"},
    )
    return ds


def _describe(regime: int, period: int, ipc: int, lyap: float) -> str:
    name = REGIMES[regime]
    if name in PERIODIC_REGIMES:
        return f"{name}(k={period},{ipc} imp)"
    if name in ("chaotic", "modulated"):
        return f"{name}(lambda={lyap:.3f})"
    return name


def _transient(regime: int, kind: int, exponent: float, periods: int, total: int) -> str:
    """What preceded the regime at the stated initial condition, in words."""
    if kind < 0 or regime < 0:
        return ""
    if REGIMES[regime] in ("chaotic", "modulated"):
        return f"not periodic through all {total} periods integrated"
    what = TRANSIENT_KINDS[kind]
    if kind and np.isfinite(exponent):
        what += f"(lambda={exponent:.3f})"
    if REGIMES[regime] == "rollover":
        return f"{what}, capsized in period {periods}"
    return f"{what}, final run after {periods} periods"


TABLE_COLUMNS = ("section", "thesis_figure", "model", "e", "nu", "a", "z0", "dz0",
                 "thesis_regime", "thesis_period", "thesis_impacts_per_cycle", "found_at_ic",
                 "transient_at_ic", "regimes_in_sample", "occurs_at_ic", "occurs_in_sample", "occurs",
                 "thesis_text")


def claims_table(ds: xr.Dataset) -> list[dict]:
    """Rows of the regime table (:data:`TABLE_COLUMNS`) from :func:`check_claims`'s dataset."""
    rows = []
    reg = ds["regime"].values
    per = ds["period"].values
    ipc = ds["impacts_per_cycle"].values
    lyap = ds["lyapunov"].values
    tk = ds["transient_kind"].values
    tl = ds["transient_lyapunov"].values
    sp = ds["settle_periods"].values
    pt = ds["periods_total"].values
    for i in range(ds.sizes["claim"]):
        c = {f.name: ds[f"claim_{f.name}"].values[i].item() for f in fields(Claim)}
        stated = np.isfinite(c["z0"])
        at_ic = ""
        occ_ic = ""
        transient = ""
        if stated:
            at_ic = _describe(reg[i, 0], per[i, 0], ipc[i, 0], lyap[i, 0])
            transient = _transient(int(reg[i, 0]), int(tk[i, 0]), float(tl[i, 0]), int(sp[i, 0]),
                                   int(pt[i, 0]))
            occ_ic = "yes" if regime_matches(c, reg[i, 0], per[i, 0], ipc[i, 0]) else "no"
        counts: dict[str, int] = {}
        hit = False
        for j in range(1, reg.shape[1]):
            d = _describe(reg[i, j], per[i, j], ipc[i, j], lyap[i, j])
            d = d.split("(lambda")[0]  # counts by regime, exponents vary per trajectory
            counts[d] = counts.get(d, 0) + 1
            hit |= regime_matches(c, reg[i, j], per[i, j], ipc[i, j])
        sample = "; ".join(f"{k}: {v}" for k, v in sorted(counts.items(), key=lambda kv: -kv[1]))
        rows.append({
            "section": c["section"], "thesis_figure": c["figure"], "model": c["model"],
            "e": c["e"], "nu": c["nu"], "a": c["a"],
            "z0": c["z0"] if stated else "", "dz0": c["dz0"] if stated else "",
            "thesis_regime": c["regime"], "thesis_period": c["period"] or "",
            "thesis_impacts_per_cycle": c["impacts_per_cycle"] if c["impacts_per_cycle"] >= 0
            else "",
            "found_at_ic": at_ic, "transient_at_ic": transient, "regimes_in_sample": sample, "occurs_at_ic": occ_ic,
            "occurs_in_sample": "yes" if hit else "no",
            "occurs": "yes" if (hit or occ_ic == "yes") else "no",
            "thesis_text": c["text"],
        })
    return rows


def table_csv(rows: list[dict]) -> str:
    """CSV text of :func:`claims_table` rows (header :data:`TABLE_COLUMNS`)."""
    buf = _io.StringIO()
    w = csv.DictWriter(buf, fieldnames=TABLE_COLUMNS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow(r)
    return buf.getvalue()


def write_table(rows: list[dict], path) -> Path:
    """Write :func:`table_csv` of ``rows`` atomically (temporary file, then rename)."""
    from roll.io import atomic_text

    return atomic_text(path, table_csv(rows))
