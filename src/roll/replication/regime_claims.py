"""The regimes the thesis names in words (sections 3.4.1, 4.2.2, 4.3.2), checked.

``docs/regime_claims.yaml`` lists every (model, e, nu, a) for which the thesis
states a response regime - with the initial condition where it gives one -
quoted from the text; :data:`THESIS_CLAIMS` holds them as :class:`Claim` records
(:func:`load_regime_claims`).  :func:`check_claims` classifies, for each claim,
the stated initial condition (if any) and a seeded sample of the grazing-orbit
domain (:func:`roll.mapping.sampling.grazing_sample`) with
:func:`roll.analysis.classify.classify_batch`, and returns a dataset;
:func:`roll.replication.regime_table.claims_table` turns it into the rows of
``results/tables/regimes.csv``.

A claim's ``regime`` is a name of :data:`roll.analysis.regimes.REGIMES`, or
``periodic`` (any period-k response, for "periodic motion").  ``period`` and
``impacts_per_cycle`` (impacts per ``period`` forcing periods) are given where
the thesis states them, e.g. "period-four ... one impact per two excitation
periods" is period 4 with 2 impacts per cycle.  ``impacts_per_period`` records a
stated impact rate of a non-periodic response ("one impact per 10 excitation
periods").
"""
from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from roll.analysis.classify import ClassifySettings, classify_batch
from roll.analysis.regimes import CLAIM_REGIMES, REGIMES
from roll.io import flag_attrs
from roll.mapping.sampling import grazing_sample
from roll.params import Numerics, ParameterError, RollParams

__all__ = ["Claim", "REGIME_CLAIMS_FILE", "load_regime_claims", "THESIS_CLAIMS", "check_claims"]

#: The data file of the regime claims.
REGIME_CLAIMS_FILE = Path(__file__).resolve().parents[3] / "docs" / "regime_claims.yaml"


@dataclass(frozen=True)
class Claim:
    """One regime the thesis states in words (an entry of ``docs/regime_claims.yaml``)."""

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


def _check_claim(c: Claim) -> None:
    if c.regime not in CLAIM_REGIMES:
        raise ParameterError(f"regime = {c.regime!r} is not one of {', '.join(CLAIM_REGIMES)}",
                             "regime")


def load_regime_claims(path=REGIME_CLAIMS_FILE) -> tuple[Claim, ...]:
    """The claims of a regime-claims YAML file (key ``claims``: a list of mappings
    with the fields of :class:`Claim`), checked: known keys, the required ones
    present, a regime of :data:`roll.analysis.regimes.CLAIM_REGIMES`."""
    with open(path, encoding="utf-8") as fh:
        entries = yaml.safe_load(fh)["claims"]
    names = [f.name for f in fields(Claim)]
    required = ("section", "figure", "model", "e", "nu", "a", "regime", "text")
    claims = []
    for i, entry in enumerate(entries):
        unknown = sorted(set(entry) - set(names))
        missing = [k for k in required if k not in entry]
        if unknown or missing:
            raise ParameterError(f"{path}: claim {i}: unknown keys {unknown}, missing {missing}",
                                 (unknown + missing)[0])
        c = Claim(**entry)
        _check_claim(c)
        claims.append(c)
    return tuple(claims)


#: Every regime the thesis states in words in sections 3.4.1, 4.2.2 and 4.3.2.
THESIS_CLAIMS: tuple[Claim, ...] = load_regime_claims()


def check_claims(physics: RollParams, claims=None, n_ic: int = 32, seed: int = 0,
                 numerics: Numerics = Numerics(), settings: ClassifySettings = ClassifySettings(),
                 threads: int = 1) -> xr.Dataset:
    """Classify, for every claim, its stated initial condition (``ic`` = 0; NaN
    results where none is stated) and ``n_ic`` grazing-orbit samples (``ic`` >= 1).

    ``physics`` supplies every parameter but model, e, nu and a (taken from the
    claim).  ``claims``: default :data:`THESIS_CLAIMS`.  Returns a dataset with
    dims (claim, ic).
    """
    claims = THESIS_CLAIMS if claims is None else tuple(claims)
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
                      {"units": "1", "long_name": "claim index (roll.replication.regime_claims.THESIS_CLAIMS)"}),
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
