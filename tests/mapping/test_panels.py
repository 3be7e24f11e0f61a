"""Response panels of issue 4: the reproducible initial-condition search, searched
and overlay cases, combined / overlay figures and their drawing arguments."""
from __future__ import annotations

import numpy as np
import pytest

from roll.pipeline import responses as F
from roll.analysis.classify import ClassifySettings
from roll.mapping.search import (
    panel_arguments,
    panel_dataset,
    search_arguments,
    search_initial_condition,
    search_table,
)
from roll.params import Numerics, ParameterError, RollParams
from roll.plots import response
from roll.analysis.regimes import check_target, describe_regime, regime_matches, target_text
from roll.integrate.trajectory import simulate, trajectory_dataset

PHYSICS = {"zeta": 0.01, "gamma": 0.005, "c3": -1.1, "c5": 0.1, "qi": -0.4,
           "q_capsize": 1.0, "eqdamp_reading": "pi", "model1_jump": "delta_limit",
           "v_stick": 1e-7}
NUMERICS = {"steps_per_period": 128, "max_events_per_step": 256}
SEARCH = {"n_ic": 48, "seed": 0, "threads": 1,
          "classifier": {"settle_max": 2000, "lyap_periods": 400, "zero_one_c": 32}}
SETTINGS = ClassifySettings(settle_max=2000, lyap_periods=400, zero_one_c=32)
P4 = {"regime": "multi_periodic", "period": 4, "impacts_per_cycle": 2}


def entry(kind="time_history", panels=None, **kw):
    e = {"kind": kind, "thesis": "3.5", "model": "elastic", "nu": 0.88, "e": 1.0,
         "periods": 40, "transient": 0, "window": None, "ncols": 2,
         "panels": panels or [{"a": 0.094, "search": P4}]}
    e.update(kw)
    return e


# --------------------------------------------------------------------------- #
# Targets
# --------------------------------------------------------------------------- #
def test_targets_are_checked_and_named():
    assert check_target({"regime": "chaotic"}) == {"regime": "chaotic", "period": 0,
                                                   "impacts_per_cycle": -1}
    assert target_text(P4) == "multi-periodic, k = 4, 2 impacts per 4 T"
    assert describe_regime(4, 4, 2) == "period-4, 2 impacts per 4 T"
    assert describe_regime(1, 1, 0) == "period-1, no impact"
    assert describe_regime(1, 1, 1) == "period-1, 1 impact per T"
    with pytest.raises(ParameterError, match=r"search.regime = 'period4' is not one of"):
        check_target({"regime": "period4"})
    with pytest.raises(ParameterError, match=r"search.period = 300 is out of range: allowed"):
        check_target({"regime": "multi_periodic", "period": 300})
    with pytest.raises(ParameterError, match="need a periodic regime"):
        check_target({"regime": "chaotic", "period": 3})
    with pytest.raises(ParameterError, match="search.colour is not a search key"):
        check_target({"regime": "chaotic", "colour": 1})
    # matching: k and impacts per cycle narrow the regime
    assert regime_matches(P4, 4, 4, 2) and not regime_matches(P4, 4, 4, 1)
    assert not regime_matches(P4, 4, 8, 4)
    assert regime_matches({"regime": "periodic", "period": 0, "impacts_per_cycle": -1}, 2, 1, 1)


# --------------------------------------------------------------------------- #
# The search (real classifications; numbers measured on this code)
# --------------------------------------------------------------------------- #
@pytest.fixture(scope="module")
def search_094():
    p = RollParams(model="elastic", nu=0.88, a=0.094)
    return search_initial_condition(p, P4, n_ic=48, seed=0, settings=SETTINGS)


def test_search_picks_the_first_candidate_with_the_target(search_094):
    ds = search_094
    match = ds["matches"].values.astype(bool)
    # measured: 7 of the 48 sample points settle on the period-4 orbit with 2 impacts
    # per 4 periods (thesis Fig. 3.5(d)); 38 are chaotic, 3 capsize
    assert ds.attrs["found"] == 1 and match.sum() == ds.attrs["n_found"] == 7
    assert ds.attrs["chosen"] == int(np.argmax(match)) == 7
    assert not match[:7].any()
    i = ds.attrs["chosen"]
    assert (ds["regime"].values[i], ds["period"].values[i],
            ds["impacts_per_cycle"].values[i]) == (4, 4, 2)
    assert ds.attrs["chosen_regime"] == "period-4, 2 impacts per 4 T"
    assert ds.attrs["z0"] == pytest.approx(float(ds["z0"].values[i]), abs=0)
    assert ds["regime"].attrs["flag_meanings"].split()[4] == "multi_periodic"


def test_search_is_reproducible_and_seeded(search_094):
    p = RollParams(model="elastic", nu=0.88, a=0.094)
    again = search_initial_condition(p, P4, n_ic=8, seed=0, settings=SETTINGS)
    # the first 8 candidates are the same points (the sample is a prefix-stable sequence)
    np.testing.assert_array_equal(again["z0"].values, search_094["z0"].values[:8])
    np.testing.assert_array_equal(again["regime"].values, search_094["regime"].values[:8])
    other = search_initial_condition(p, P4, n_ic=8, seed=1, settings=SETTINGS)
    assert not np.array_equal(other["z0"].values, again["z0"].values)


def test_search_says_when_the_target_is_not_found(search_094):
    # no sample point has a period-1 orbit without impact at a = 0.094 (measured:
    # chaotic, period-4 or rollover): the search must say so and show the first
    # bounded candidate (as for thesis Fig. 3.5(b), "modulated", found nowhere)
    p = RollParams(model="elastic", nu=0.88, a=0.094)
    ds = search_initial_condition(p, {"regime": "period_one"}, n_ic=8, seed=0,
                                  settings=SETTINGS)
    assert ds.attrs["found"] == 0 and ds.attrs["n_found"] == 0
    bounded = ds["regime"].values > 0
    assert ds.attrs["chosen"] == int(np.argmax(bounded))
    assert "not found" in ds.attrs["selection_rule"]


def test_panel_record_continues_the_run_exactly(search_094):
    p = RollParams(model="elastic", nu=0.88, a=0.094)
    S = int(search_094.attrs["settle_periods"])
    ds = panel_dataset(p, search_094, 40)
    assert ds.attrs["record_start_period"] == S and ds.attrs["search_found"] == 1
    # the record is the window the classifier classified: it starts at the settling
    # time, on the run's own time axis, and carries the search's classification
    assert int(ds["period"].values[0]) == S and ds.attrs["transient"] == S
    assert float(ds["tau"].values[0]) == pytest.approx(S * p.period, rel=1e-12)
    assert ds.attrs["regime"] == search_094.attrs["chosen_regime"]
    full = simulate(p, p.qi + search_094.attrs["z0"], search_094.attrs["dz0"], S + 40,
                    dense=False)
    # bit for bit (elastic impact: the classifier's restarts from the physical state
    # are exact): the record is the same run as one uninterrupted integration
    np.testing.assert_array_equal(ds["q_strobe"].values, full.strobe[S:, 0])
    np.testing.assert_array_equal(ds["dq_strobe"].values, full.strobe[S:, 1])
    # and it shows the target: period 4 in the stroboscopic samples
    q = ds["q_strobe"].values
    assert np.max(np.abs(q[4:] - q[:-4])) < 1e-6 < np.max(np.abs(q[2:] - q[:-2]))
    rows = search_table([search_094])
    assert rows[0]["found"] == "yes" and rows[0]["regime_shown"] == ds.attrs["search_regime"]
    assert rows[0]["regimes_in_sample"].startswith("chaotic: 38; period-4, 2 impacts per 4 T: 7")


# --------------------------------------------------------------------------- #
# Cases and checks
# --------------------------------------------------------------------------- #
def test_searched_cases_are_named_and_checked():
    (case,) = F.figure_cases(entry(), PHYSICS, NUMERICS, SEARCH)
    assert F.is_search_case(case) and "z0" not in case
    assert F.case_name(case) == \
        "elastic_nu0.88_a0.094_e1_Smulti_periodic-k4-i2-n48-s0_R40_N128_M256"
    assert F.search_name(case) == "elastic_nu0.88_a0.094_e1_Smulti_periodic-k4-i2-n48-s0_N128_M256"
    assert "periods" not in F.search_params(case)
    args = search_arguments(case)
    assert args["n_ic"] == 48 and args["settings"] == SETTINGS and args["target"] == P4
    assert panel_arguments(case)["periods"] == 40
    with pytest.raises(ParameterError, match=r"panel_search.classifier: .*not a classifier"):
        search_arguments({**case, "classifier": {"settle": 1}})
    F.check_figure("fig3_05", entry(), PHYSICS, NUMERICS, SEARCH)
    with pytest.raises(ParameterError, match=r"figures.fig3_05.panels\[0\]: give either search"):
        F.check_figure("fig3_05", entry(panels=[{"a": 0.1, "search": P4, "z0": 0.1, "dz0": 0}]),
                       PHYSICS, NUMERICS, SEARCH)
    with pytest.raises(ParameterError, match=r"panels\[0\]: needs z0 and dz0"):
        F.check_figure("fig3_05", entry(panels=[{"a": 0.1, "z0": None, "dz0": None}]),
                       PHYSICS, NUMERICS, SEARCH)
    with pytest.raises(ParameterError, match=r"panels\[0\].search needs the panel_search"):
        F.check_figure("fig3_05", entry(), PHYSICS, NUMERICS, None)
    with pytest.raises(ParameterError, match=r"panels\[0\].search.regime = 'x'"):
        F.check_figure("fig3_05", entry(panels=[{"a": 0.1, "search": {"regime": "x"}}]),
                       PHYSICS, NUMERICS, SEARCH)


SERIES = [{"model": "model2", "label": "Model 2"}, {"model": "model1", "label": "Model 1"},
          {"model": "rk", "label": "R.K."}]


def test_overlay_cases_one_per_series():
    e = entry("overlay", panels=[{"a": 0.12, "z0": 0.2, "dz0": 0.0}], series=SERIES, e=0.8,
              transient=0, periods=10)
    cases = F.figure_cases(e, PHYSICS, NUMERICS, SEARCH)
    assert [c["model"] for c in cases] == ["model2", "model1", "rk"]
    assert all(c["e"] == 0.8 and c["a"] == 0.12 for c in cases)
    with pytest.raises(ParameterError, match="needs at least one series"):
        F.check_figure("fig4_32", {**e, "series": []}, PHYSICS, NUMERICS, SEARCH)


def _run(model, e, periods=10, a=0.12, z0=0.2, dz0=0.0, N=128):
    p = RollParams(model=model, nu=0.88, a=a, e=e)
    return trajectory_dataset(simulate(p, p.qi + z0, dz0, periods, Numerics(N)))


def test_overlay_deviations_cross_check_the_models(tmp_path):
    """Figs. 4.32-4.34: at e = 1 the three models are the same physics (they agree
    to round-off after impacts); at e = 0.8 Model 2 and R.K. agree to the RK4
    error while Model 1 (approximate impact damping) departs from them."""
    e1 = [_run(m, 1.0) for m in ("model2", "model1", "rk")]
    assert F.max_deviation(e1[0], e1[1], "q") < 1e-10
    assert F.max_deviation(e1[0], e1[2], "q") < 1e-10
    e8 = [_run(m, 0.8) for m in ("model2", "model1", "rk")]
    dev_rk = F.max_deviation(e8[0], e8[2], "q")
    dev_m1 = F.max_deviation(e8[0], e8[1], "q")
    assert dev_rk < 1e-4 and dev_m1 > 1e-2 and dev_m1 > 100 * dev_rk
    e = entry("overlay", panels=[{"a": 0.12, "z0": 0.2, "dz0": 0.0}], series=SERIES, e=0.8,
              transient=0, periods=10, thesis="4.34")
    kw = F.plot_arguments(e, e8, "caption")
    assert kw["series_labels"] == ["Model 2", "Model 1", "R.K."]
    assert kw["texts"][0][0] == f"max |Δq|: Model 1 {dev_m1:.1e}, R.K. {dev_rk:.1e}"
    out = response.FIGURES["overlay"](out=tmp_path / "fig4_34.png", **kw)
    assert out.stat().st_size > 10_000


def test_combined_figure_and_search_notes(tmp_path, search_094):
    p = RollParams(model="elastic", nu=0.88, a=0.094)
    e = entry()
    ds = F.drawn_record(panel_dataset(p, search_094, 40), e)
    S = int(search_094.attrs["settle_periods"])
    assert int(ds["period"].values[0]) == S  # drawn whole: the record is the settled window
    titles = F.panel_titles(e, [ds])
    assert titles[0].endswith(f"\nperiod-4, 2 impacts per 4 T; {S:,} periods discarded")
    assert "(z_0, z_0') = (0.76" in titles[0]
    note = F.data_note(e, [ds])
    assert note.startswith("Regimes as classified") and "candidate 8 of 48" in note
    assert f"(a) period-4, 2 impacts per 4 T, classified after {S:,} periods" in note
    lost = ds.assign_attrs(search_found=0)
    assert "not found (48 ICs); shown:\nperiod-4" in F.panel_titles(e, [lost])[0]
    assert "was NOT found among 48" in F.data_note(e, [lost])
    comb = entry("combined", panels=[{"a": 0.094, "search": P4, "label": "Elastic"}])
    kw = F.plot_arguments(comb, [ds], "Thesis Figure 4.2.")
    assert kw["labels"][0].startswith("Elastic\n")
    assert kw["caption"].startswith("Thesis Figure 4.2. Regimes as classified")
    assert "Initial-condition search (seeded grazing-orbit sample" in kw["caption"]
    out = response.FIGURES["combined"](out=tmp_path / "fig4_02.png", **kw)
    assert out.stat().st_size > 20_000


def test_a_run_that_capsized_in_the_transient_is_shown_whole():
    ds = _run("elastic", 1.0, periods=40, a=0.104, z0=0.65, dz0=-0.23)
    assert int(ds["capsized"].values) == 1
    kept = F.steady_state(ds, 20)
    assert kept.attrs["capsized_before_transient"] == 1 and kept.sizes["tau"] == ds.sizes["tau"]


def test_config_cases_have_the_thesis_parameters():
    """The chapter-4 figures' runs carry the thesis's (model, e) per row - a guard
    against YAML merge keys silently dropping an override."""
    from pathlib import Path

    import yaml

    cfg = yaml.safe_load((Path(__file__).resolve().parents[2] / "config/config.yaml").read_text())
    figs = cfg["figures"]

    def rows(fig):
        return [(c["model"], c["e"]) for c in F.figure_cases(figs[fig], PHYSICS, NUMERICS, SEARCH)]

    for n in range(2, 9):
        assert rows(f"fig4_{n:02d}") == [("elastic", 1.0), ("model1", 0.8)]
    for n in range(17, 21):
        assert rows(f"fig4_{n}") == [("model1", 0.8), ("model2", 0.8)]
    for n, e in ((32, 1.0), (33, 0.9), (34, 0.8)):
        assert rows(f"fig4_{n}") == [("model2", e), ("model1", e), ("rk", e)]
    for fig, nu in (("fig3_05", 0.88), ("fig3_11", 0.94), ("fig3_17", 1.2)):
        for k in range(4):
            f = figs[f"fig3_{int(fig[-2:]) + k:02d}"]
            assert f["nu"] == nu and f["panels"] == figs[fig]["panels"]
