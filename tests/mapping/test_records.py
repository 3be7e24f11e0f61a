"""Settled records of response rows (issue 15): each row shows the window the regime
classifier classified, and its title names the regime and the periods discarded.
Numbers measured on this code at the default config's settings (responses.classifier)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from roll.analysis.classify import ClassifySettings, classify_batch
from roll.analysis.regimes import REGIMES
from roll.mapping.records import REGIME_ATTRS, record_arguments, settled_record
from roll.params import Numerics, ParameterError, RollParams
from roll.pipeline import responses as F
from roll.plots import response

SETTINGS = ClassifySettings(settle_max=2000, lyap_periods=400, zero_one_c=32)
N = Numerics(128, 256)


def _params(model="elastic", e=1.0, a=0.084):
    return RollParams(model=model, e=e, nu=0.88, a=a)


def _kth_residual(ds, k):
    q = ds["q_strobe"].values
    dq = ds["dq_strobe"].values
    return max(np.max(np.abs(q[k:] - q[:-k])), np.max(np.abs(dq[k:] - dq[:-k])))


@pytest.fixture(scope="module")
def fig4_05a():
    """Thesis Fig. 4.5(a): elastic impact, a = 0.084, (z0, z0') = (0.01, 0.03)."""
    p = _params()
    return settled_record(p, p.qi + 0.01, 0.03, 400, N, SETTINGS)


def test_fig4_05a_shows_the_period_4_orbit_after_its_chaotic_transient(fig4_05a):
    ds = fig4_05a
    assert set(REGIME_ATTRS) <= set(ds.attrs)
    # the classifier: chaotic for 2000 periods (settle_max), then period-4 with one impact
    assert REGIMES[ds.attrs["regime_code"]] == "multi_periodic"
    assert (ds.attrs["regime_period"], ds.attrs["regime_impacts_per_cycle"]) == (4, 1)
    assert ds.attrs["transient_kind"] == "chaotic_transient"
    assert ds.attrs["settle_periods"] == ds.attrs["record_start_period"] == 2000
    # the record starts after the settling time, on the run's own time axis ...
    T = _params().period
    assert int(ds["period"].values[0]) == 2000 and int(ds["period"].values[-1]) == 2400
    assert float(ds["tau"].values[0]) == pytest.approx(2000 * T, rel=1e-12)
    assert ds.sizes["period"] == 401  # >= 300 settled strobes for the Poincare map
    # ... and is the period-4 orbit: the 4th recurrence closes, the 2nd and 1st do not
    assert _kth_residual(ds, 4) < 1e-8
    assert _kth_residual(ds, 2) > 1e-2 and _kth_residual(ds, 1) > 1e-2
    # one impact per four periods in the record
    assert ds.sizes["impact"] == pytest.approx(100, abs=1)
    assert F.regime_note(ds.attrs) == \
        "period-4, 1 impact per 4 T; chaotic transient, 2,000 periods discarded"


def test_the_record_is_the_regime_tables_classification(fig4_05a):
    """A row classified alone gets what the regime table's batch (its stated initial
    condition beside others) gets: one classification per fact."""
    p = _params()
    q0 = p.qi + np.array([0.3, 0.01, 0.5])
    r = classify_batch(p, q0, np.array([0.1, 0.03, -0.2]), N, SETTINGS)
    assert int(r.regime[1]) == fig4_05a.attrs["regime_code"]
    assert int(r.settle_periods[1]) == fig4_05a.attrs["settle_periods"]
    assert int(r.periods_total[1]) == fig4_05a.attrs["periods_classified"]
    np.testing.assert_array_equal(r.start_state[1], [fig4_05a.attrs["record_q0"],
                                                     fig4_05a.attrs["record_dq0"]])


def test_fig4_06a_settles_on_period_3_after_900_periods():
    p = _params(a=0.104)
    ds = settled_record(p, p.qi + 0.01, 0.01, 400, N, SETTINGS)
    assert ds.attrs["regime"] == "period-3, 1 impact per 3 T"
    assert ds.attrs["record_start_period"] == 900 and ds.attrs["transient_kind"] == "decay"
    assert _kth_residual(ds, 3) < 1e-9 and _kth_residual(ds, 1) > 1e-2
    assert F.regime_note(ds.attrs) == "period-3, 1 impact per 3 T; 900 periods discarded"


def test_chaotic_and_rollover_rows_say_what_they_are():
    p = _params("model1", 0.8, 0.084)  # Fig. 4.5(b): chaotic here (the thesis: period-4)
    ds = settled_record(p, p.qi + 0.01, 0.03, 300, N, SETTINGS)
    assert REGIMES[ds.attrs["regime_code"]] == "chaotic" and ds.attrs["regime_lyapunov"] > 0.1
    start = ds.attrs["record_start_period"]
    assert int(ds["period"].values[0]) == start == 500
    assert F.regime_note(ds.attrs).startswith("chaotic, $\\lambda = 0.4")
    assert F.regime_note(ds.attrs).endswith("; 500 periods discarded")
    # Fig. 4.9(a): capsizes at 2 T < t < 3 T, the third period; the record runs from
    # the initial condition
    p = _params(a=0.104)
    ds = settled_record(p, p.qi + 0.65, -0.33, 60, N, SETTINGS)
    assert ds.attrs["regime_code"] == 0 and ds.attrs["capsize_period"] == 2
    assert ds.attrs["record_start_period"] == 0 and int(ds["capsized"].values) == 1
    assert math.floor(float(ds["capsize_time"].values) / p.period) == 2
    assert F.regime_note(ds.attrs) == "rollover in period 3"


def test_a_run_that_never_settles_says_so():
    """settle_max and one round too short for the period-4 orbit of Fig. 4.5(a): the
    classifier leaves it unresolved or non-periodic, never period-4, and an
    unresolved row reads "not settled in N periods"."""
    p = _params()
    short = ClassifySettings(settle_min=100, chunk=100, settle_max=100, lyap_periods=200,
                             max_rounds=1, window=32, k_max=8)
    ds = settled_record(p, p.qi + 0.01, 0.03, 50, N, short)
    assert REGIMES[ds.attrs["regime_code"]] in ("unresolved", "chaotic", "modulated")
    fake = dict(ds.attrs, regime_code=REGIMES.index("unresolved"), periods_classified=300)
    assert F.regime_note(fake) == "not settled in 300 periods"
    assert "not settled in the 300 periods classified" in F.data_note(
        {"kind": "poincare", "panels": [{"a": 0.084}]}, [ds.assign_attrs(fake)])


def test_record_arguments_check_the_case():
    case = {**_params().as_dict(), "z0": 0.01, "dz0": 0.03, "periods": 40,
            "steps_per_period": 64, "max_events_per_step": 256,
            "classifier": {"settle_max": 600, "lyap_periods": 200}}
    args = record_arguments(case)
    assert args["q0"] == pytest.approx(-0.39) and args["settings"].settle_max == 600
    with pytest.raises(ParameterError, match=r"responses.classifier: .*not a classifier"):
        record_arguments({**case, "classifier": {"settle": 1}})
    with pytest.raises(ParameterError, match="q0"):
        record_arguments({**case, "z0": 1.5})


def test_combined_row_draws_the_settled_window(tmp_path, fig4_05a, monkeypatch):
    """The figure of a settled row: the time history is the entry's window counted
    from the record's start, the title names the regime, the figure check passes."""
    monkeypatch.setenv("ROLL_FIGURE_CHECK", "1")
    entry = {"kind": "combined", "thesis": "4.5", "model": "elastic", "nu": 0.88, "e": 1.0,
             "periods": 400, "transient": 0, "window": [370, 400], "ncols": 2,
             "panels": [{"a": 0.084, "z0": 0.01, "dz0": 0.03,
                         "label": "Elastic impact, e = 1"}]}
    ds = F.drawn_record(fig4_05a, entry)
    assert int(ds["period"].values[0]) == 2000  # nothing more dropped
    kw = F.plot_arguments(entry, [ds], "Thesis Figure 4.5.")
    T = _params().period
    (w,) = kw["t_window"]
    assert w == pytest.approx((2370 * T, 2400 * T))
    assert kw["labels"][0].endswith("period-4, 1 impact per 4 T; chaotic transient, "
                                    "2,000 periods discarded")
    assert "classified after 2,000 periods (chaotic transient), periods 2,000-2,400 drawn" \
        in kw["caption"]
    fig = response.FIGURES["combined"](out=tmp_path / "fig4_05.png", **kw)
    assert fig.stat().st_size > 20_000
