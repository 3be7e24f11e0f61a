"""The regime claims of the thesis (docs/regime_claims.yaml), their check and the regime table."""
import math
from dataclasses import fields

import numpy as np
import pytest

from roll.analysis.classify import ClassifySettings
from roll.analysis.regimes import CLAIM_REGIMES, REGIMES, regime_matches as _matches
from roll.io import csv_text
from roll.params import ParameterError, RollParams
from roll.replication.regime_claims import (
    REGIME_CLAIMS_FILE,
    THESIS_CLAIMS,
    Claim,
    check_claims,
    load_regime_claims,
)
from roll.replication.regime_table import TABLE_COLUMNS, claims_table

QUICK = ClassifySettings(settle_max=1500, lyap_periods=300, zero_one_c=16)


def test_thesis_claims_are_well_formed():
    assert len(THESIS_CLAIMS) >= 45
    sections = {c.section for c in THESIS_CLAIMS}
    assert {"3.4.1.1", "3.4.1.2", "3.4.1.3", "4.2.2", "4.3.2"} <= sections
    for c in THESIS_CLAIMS:
        assert c.regime in CLAIM_REGIMES and c.text
        RollParams(model=c.model, e=c.e, nu=c.nu, a=c.a)
        if np.isfinite(c.z0):
            assert 0 <= c.z0 < 1.4 and abs(c.dz0) < 1
    d = REGIMES.index
    c4 = Claim("x", "x", "elastic", 1.0, 0.88, 0.094, "multi_periodic", period=4,
               impacts_per_cycle=2)
    assert _matches(vars(c4) | {}, d("multi_periodic"), 4, 2)
    assert not _matches(vars(c4), d("multi_periodic"), 4, 1)
    assert not _matches(vars(c4), d("multi_periodic"), 8, 4)
    per = vars(Claim("x", "x", "model1", 0.8, 0.88, 0.084, "periodic"))
    assert _matches(per, d("period_one_impact"), 1, 1) and not _matches(per, d("chaotic"), 0, -1)


def test_claims_table_on_a_subset():
    claims = [c for c in THESIS_CLAIMS if c.figure in ("3.5(e)", "4.8(b)", "4.9(a)")]
    assert len(claims) == 4
    ds = check_claims(RollParams(), claims, n_ic=2, settings=QUICK)
    assert ds["regime"].dims == ("claim", "ic") and ds.sizes["ic"] == 3
    rows = claims_table(ds)
    assert [r["thesis_figure"] for r in rows] == ["3.5(e)", "4.8(b)", "4.9(a)", "4.9(a)"]
    by = {(r["thesis_figure"], r["dz0"]): r for r in rows}
    # thesis Fig. 4.8(b): model1 period-three from (0.15, 0.09)
    assert by[("4.8(b)", 0.09)]["occurs_at_ic"] == "yes"
    assert by[("4.8(b)", 0.09)]["found_at_ic"].startswith("multi_periodic(k=3,1 imp)")
    # thesis Fig. 4.9(a): elastic capsizes from (0.65, -0.33) and (0.65, -0.23)
    assert by[("4.9(a)", -0.33)]["found_at_ic"] == "rollover"
    assert by[("4.9(a)", -0.33)]["transient_at_ic"].startswith("decay, capsized in period")
    assert by[("4.8(b)", 0.09)]["transient_at_ic"].endswith("periods")
    assert by[("4.9(a)", -0.23)]["occurs"] == "yes"
    assert by[("3.5(e)", "")]["occurs_at_ic"] == ""  # no stated initial condition
    text = csv_text(rows, TABLE_COLUMNS)
    assert text.splitlines()[0] == ",".join(TABLE_COLUMNS) and len(text.splitlines()) == 5


def test_regime_claims_file_loads_exact_values(tmp_path):
    """The YAML numbers load as the floats the checks use (e.g. 1/7), every
    stated field keeps its type, and a bad entry is an error naming the key."""
    assert REGIME_CLAIMS_FILE.name == "regime_claims.yaml" and REGIME_CLAIMS_FILE.is_file()
    by_fig = {(c.figure, c.model): c for c in THESIS_CLAIMS}
    assert by_fig[("4.3(b)", "model1")].impacts_per_period == 1 / 7
    for c in THESIS_CLAIMS:
        for f in fields(Claim):
            value = getattr(c, f.name)
            assert type(value) is type(f.default) if f.name in ("period", "impacts_per_cycle") \
                else isinstance(value, (str, float)), (c.figure, f.name, value)
    assert math.isnan(by_fig[("3.5(a)", "elastic")].z0)
    bad = tmp_path / "bad.yaml"
    bad.write_text("claims:\n  - {section: '1', figure: '1', model: elastic, e: 1.0, nu: 0.88, "
                   "a: 0.1, regime: spinning, text: x}\n")
    with pytest.raises(ParameterError, match="spinning"):
        load_regime_claims(bad)
    bad.write_text("claims:\n  - {section: '1', model: elastic, e: 1.0, nu: 0.88, a: 0.1, "
                   "regime: chaotic, text: x, colour: red}\n")
    with pytest.raises(ParameterError, match="colour"):
        load_regime_claims(bad)
