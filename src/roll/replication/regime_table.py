"""The regime table ``results/tables/regimes.csv``: for every regime claim
(:mod:`roll.replication.regime_claims`) the regimes found and whether the
thesis's regime occurs (at the stated initial condition, in the sample, or both).
"""
from __future__ import annotations

from dataclasses import fields
from pathlib import Path

import numpy as np
import xarray as xr

from roll.analysis.classify import TRANSIENT_KINDS
from roll.analysis.regimes import PERIODIC_REGIMES, REGIMES, regime_matches
from roll.io import write_csv
from roll.replication.regime_claims import Claim

__all__ = ["TABLE_COLUMNS", "claims_table", "write_table"]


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


def write_table(rows: list[dict], path) -> Path:
    """Write :func:`claims_table` rows as CSV (header :data:`TABLE_COLUMNS`) atomically."""
    return write_csv(path, rows, TABLE_COLUMNS)
