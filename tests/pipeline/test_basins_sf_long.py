"""The run-length check of the S_f figures (issue 15): every S_f sweep after
``basins.sf.periods`` has a long-run twin after ``basins.sf.periods_long``, planned
by the same rules, drawn dashed beside it, and the caption gets the numbers the
data show (fall with N, dip and rebound, re-emergence above full erosion)."""
from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest

from roll.params import ParameterError, RollParams
from roll.pipeline import basins as BF
from roll.pipeline.common import validate_config

from test_stages import CONFIG as STAGES_CONFIG  # tests/pipeline is on the path

#: test_stages' config with one S_f figure (elastic, nu = 0.88) on a-grid 0.11-0.13,
#: where S_f falls with the run length, after 10 and 40 periods
CONFIG = copy.deepcopy(STAGES_CONFIG)
CONFIG["basins"]["sf"].update(a_min=0.11, a_max=0.13, a_step=0.01, n=15, periods=10,
                              periods_long=40)
CONFIG["figures"] = {"fig3_23": {
    "kind": "stability_fraction", "thesis": "3.23", "model": "elastic", "e": 1.0,
    "panels": [{"curves": [{"nu": 0.88, "label": "nu = 0.88"}]}]}}


def test_long_twins_are_planned_by_the_same_rules():
    p = BF.plan(CONFIG)
    assert list(p.sf_sweeps) == ["elastic_nu0.88_e1"]  # the N = periods names are unchanged
    assert p.sf_long == {"elastic_nu0.88_e1_N40": {"model": "elastic", "nu": 0.88, "e": 1.0}}
    assert list(p.sf_all()) == ["elastic_nu0.88_e1", "elastic_nu0.88_e1_N40"]
    short = BF.sf_run(CONFIG, p, "elastic_nu0.88_e1", p.sf_a.tolist())
    long = BF.sf_run(CONFIG, p, "elastic_nu0.88_e1_N40", p.sf_a.tolist())
    assert (short["periods"], long["periods"]) == (10, 40)
    assert {k: v for k, v in long.items() if k != "periods"} == \
        {k: v for k, v in short.items() if k != "periods"}
    assert BF.figure_inputs(CONFIG["figures"]["fig3_23"], 40) == [
        "results/sf/elastic_nu0.88_e1.nc", "results/sf/elastic_nu0.88_e1_N40.nc"]
    assert BF.figure_inputs(CONFIG["figures"]["fig3_23"]) == ["results/sf/elastic_nu0.88_e1.nc"]
    assert "results/sf/elastic_nu0.88_e1_N40.nc" in BF.datasets(CONFIG)
    ex = BF.dataset_expectation(CONFIG, p, "results/sf/elastic_nu0.88_e1_N40.nc")
    assert ex["rule"] == "basin_sweep_sf" and ex["inputs"]["periods"] == 40
    # the thresholds table stays the N = periods sweeps'
    assert "results/tables/basin_thresholds.csv" in BF.targets(CONFIG)


def test_no_twins_when_periods_long_is_null():
    cfg = copy.deepcopy(CONFIG)
    cfg["basins"]["sf"]["periods_long"] = None
    p = BF.plan(cfg)
    assert p.sf_long == {} and list(p.sf_all()) == ["elastic_nu0.88_e1"]


def test_schema_default_and_order():
    import yaml

    path = Path(__file__).parents[2] / "workflow" / "schemas" / "config.schema.yaml"
    schema = yaml.safe_load(path.read_text())["properties"]["basins"]["properties"]["sf"]
    cfg: dict = {}
    validate_config(cfg, schema)
    assert (cfg["periods"], cfg["periods_long"]) == (100, None)  # a study asks for twins
    with pytest.raises(ParameterError, match="periods = 100 is above periods_long = 50"):
        validate_config({"periods": 100, "periods_long": 50}, schema)
    with pytest.raises(ParameterError, match="periods_long"):
        validate_config({"periods_long": 0}, schema)
    validate_config({"periods_long": 400}, schema)


def _run(a, sf, n_inside, periods):
    from roll.analysis.intervals import wilson_interval

    k = np.round(np.asarray(sf) * n_inside).astype(int)
    lo, hi = wilson_interval(k, n_inside)
    return dict(a=np.asarray(a, float), sf=k / n_inside, lo=lo, hi=hi, periods=periods)


def test_features_and_note_read_the_data():
    a = np.round(np.arange(0.10, 0.205, 0.01), 12)
    # erosion, a dip at 0.12 and rebound at 0.13, full erosion at 0.16, back from 0.19
    short = _run(a, [0.9, 0.7, 0.4, 0.6, 0.5, 0.2, 0.0, 0.0, 0.0, 0.05, 0.2], 2000, 100)
    long = _run(a, [0.9, 0.6, 0.1, 0.6, 0.5, 0.1, 0.0, 0.0, 0.0, 0.0, 0.2], 2000, 400)
    feat = BF.sf_features(short)
    assert feat["dip"] == pytest.approx(0.12) and feat["rebound"] == pytest.approx(0.13)
    assert feat["full"] == pytest.approx(0.16) and feat["back"] == pytest.approx(0.19)
    assert BF.sf_features(long)["back"] == pytest.approx(0.2)
    note = BF.sf_note([{"curves": [dict(short, label="elastic, e = 1", long=long)]}])
    assert "after N = 400 periods S_f lies below the N = 100 Wilson interval at 4 of 11 " \
        "amplitudes, most at a = 0.12: 0.400 (N = 100) / 0.100 (N = 400)" in note
    assert "rebound at a = 0.13 to 0.600 (N = 100) / 0.600 (N = 400)" in note
    assert "S_f = 0 first at a = 0.16 (N = 100) / 0.16 (N = 400)" in note
    assert "from a = 0.19 (N = 100) / 0.2 (N = 400), at most 0.200 (N = 100) / 0.200 " \
        "(N = 400) at a = 0.2" in note
    assert BF.sf_features(short)["peak"] == pytest.approx(0.2)
    # a monotone curve has no dip; a rise inside the Wilson intervals is no rebound
    flat = _run(a, [1.0, 0.8, 0.6, 0.61, 0.4, 0.3, 0.2, 0.1, 0.05, 0.02, 0.01], 200, 100)
    assert np.isnan(BF.sf_features(flat)["dip"]) and np.isnan(BF.sf_features(flat)["full"])
    assert BF.sf_note([{"curves": [dict(flat, label="x")]}]) == ""
    same = BF.sf_note([{"curves": [dict(flat, label="x", long=dict(flat, periods=400))]}])
    assert same == ("From the data drawn: x: S_f after N = 400 periods lies within the "
                    "N = 100 Wilson interval at every a.")


def test_both_run_lengths_are_computed_and_drawn(tmp_path, monkeypatch):
    """Real sweeps (elastic, nu = 0.88, a = 0.11-0.13 where S_f falls with N) after 10 and
    40 periods: the long twin's S_f is never above the short one's (a capsized point
    stays capsized), and the figure draws two lines of one colour per curve, the
    legend naming both run lengths."""
    from roll.mapping.basins import basin_sweep
    from roll.plots import style
    from roll.plots.basins import FIGURES

    p = BF.plan(CONFIG)
    data = {}
    for name in p.sf_all():
        run = BF.sf_run(CONFIG, p, name, p.sf_a.tolist())
        data[name] = basin_sweep(RollParams(**run["params"]), run["a"], run["n"],
                                 run["periods"], window=2, max_attractors=1)
    short, long = data["elastic_nu0.88_e1"], data["elastic_nu0.88_e1_N40"]
    assert (short.attrs["periods"], long.attrs["periods"]) == (10, 40)
    assert np.all(long.n_safe.values <= short.n_safe.values)
    assert np.any(long.n_safe.values < short.n_safe.values)  # 40 periods erode more here
    entry = CONFIG["figures"]["fig3_23"]
    args = BF.figure_arguments(entry, data, CONFIG["physics"], "Fig. 3.23.")
    (curve,) = args["panels"][0]["curves"]
    assert curve["periods"] == 10 and curve["long"]["periods"] == 40
    np.testing.assert_array_equal(curve["long"]["sf"], long.stability_fraction.values)
    assert np.all(curve["lo"] <= curve["sf"]) and np.all(curve["sf"] <= curve["hi"])
    assert args["caption"].startswith("Fig. 3.23. From the data drawn: nu = 0.88: after N = 40 "
                                      "periods S_f lies below the N = 10 Wilson interval")

    seen = {}
    real = style.check_drawn

    def record(fig, dpi):
        ax = fig.axes[0]
        seen["lines"] = [(ln.get_color(), ln.get_linestyle()) for ln in ax.get_lines()]
        seen["legend"] = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
        return real(fig, dpi=dpi)

    monkeypatch.setattr(style, "check_drawn", record)
    monkeypatch.setenv("ROLL_FIGURE_CHECK", "1")
    out = FIGURES["stability_fraction"](out=tmp_path / "fig3_23.png", **args)
    assert out.is_file()
    (c1, ls1), (c2, ls2) = seen["lines"]
    assert c1 == c2 and (ls1, ls2) == ("-", "--")
    assert seen["legend"] == [r"$\nu = 0.88$", "$N = 10$ periods", "$N = 40$ periods",
                              "95 % Wilson interval"]


def test_long_twins_on_their_own_a_grid():
    """basins.sf.a_step_long puts the long twins on a coarser a-grid (the default
    run's budget); the N = periods sweeps keep the full grid."""
    import copy

    cfg = copy.deepcopy(CONFIG)
    cfg["basins"]["sf"]["a_step_long"] = 0.02
    p = BF.plan(cfg)
    np.testing.assert_allclose(p.sf_values("elastic_nu0.88_e1"), [0.11, 0.12, 0.13], atol=1e-12)
    np.testing.assert_allclose(p.sf_values("elastic_nu0.88_e1_N40"), [0.11, 0.13], atol=1e-12)


def test_twin_made_by_its_sweeps_job_in_matching_chunks():
    """One job makes a sweep and its twin (outputs sf and long; the twin continues the
    sweep); in chunks, the twin's chunk i holds its amplitudes in the range of the
    sweep's chunk i, so that every twin trajectory continues one of the same job."""
    cfg = copy.deepcopy(CONFIG)
    cfg["basins"]["sf"].update(a_min=0.0, a_max=0.3, a_step=0.004, a_step_long=0.008,
                               chunks=8)
    p = BF.plan(cfg)
    assert BF.sf_outputs(p) == {"sf": "results/sf/{sweep}.nc",
                                "long": "results/sf/{sweep}_N40.nc"}
    assert BF.sf_outputs(p, "results/sf/chunks", "_c{i}")["long"] == \
        "results/sf/chunks/{sweep}_N40_c{i}.nc"
    short = [p.sf_chunk("elastic_nu0.88_e1", i, 8) for i in range(8)]
    long = [p.sf_chunk("elastic_nu0.88_e1_N40", i, 8) for i in range(8)]
    assert sum(short, []) == p.sf_a.tolist() and sum(long, []) == p.sf_long_a.tolist()
    for s, t in zip(short, long):
        assert t and set(t) <= set(s)
    run = BF.sf_long_run(cfg, p, "elastic_nu0.88_e1", 3)
    assert run == BF.sf_run(cfg, p, "elastic_nu0.88_e1_N40", long[3])
    ex = BF.dataset_expectation(cfg, p, "results/sf/chunks/elastic_nu0.88_e1_N40_c3.nc")
    assert ex["inputs"]["a"] == long[3] and ex["rule"] == "basin_sweep_sf_chunk"
    assert BF.sf_long_run(cfg, p, "elastic_nu0.88_e1") == BF.sf_run(
        cfg, p, "elastic_nu0.88_e1_N40", p.sf_long_a.tolist())
    # no twins: one output, no long run
    cfg["basins"]["sf"]["periods_long"] = None
    q = BF.plan(cfg)
    assert BF.sf_outputs(q) == {"sf": "results/sf/{sweep}.nc"}
    assert BF.sf_long_run(cfg, q, "elastic_nu0.88_e1") is None


def test_chunks_that_leave_a_twin_chunk_empty_are_refused():
    cfg = copy.deepcopy(CONFIG)  # 3 amplitudes, twins on 2 of them (a_step_long)
    cfg["basins"]["sf"].update(a_step_long=0.02, chunks=3)
    with pytest.raises(ParameterError, match="chunks = 3 leaves chunk 1 of the long-run "
                                             "twins empty .* allowed at most 2"):
        BF.plan(cfg)
    cfg["basins"]["sf"]["chunks"] = 2
    assert BF.plan(cfg).sf_chunk("elastic_nu0.88_e1_N40", 1, 2) == [0.13]
