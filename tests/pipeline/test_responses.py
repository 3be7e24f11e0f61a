"""Tests for roll.pipeline.responses and roll.pipeline.common: config entries -> cases,
names, checks, drawing arguments, captions."""
from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from roll.params import Numerics, ParameterError, RollParams
from roll.pipeline import common as C
from roll.pipeline import responses as F

PHYSICS = {"zeta": 0.01, "gamma": 0.005, "c3": -1.1, "c5": 0.1, "qi": -0.4,
           "q_capsize": 1.0, "eqdamp_reading": "pi", "model1_jump": "delta_limit",
           "v_stick": 1e-7}
NUMERICS = {"steps_per_period": 128, "max_events_per_step": 256}


def entry(**kw):
    e = {"kind": "time_history", "thesis": "3.5", "model": "elastic", "nu": 0.88, "e": 1.0,
         "periods": 200, "transient": 0, "window": None, "ncols": 2,
         "panels": [{"a": 0.02, "z0": 0.2, "dz0": 0.0, "model": None, "e": None},
                    {"a": 0.094, "z0": 0.2, "dz0": -0.1, "model": "model2", "e": 0.8}]}
    e.update(kw)
    return e


def test_responses_module_imports_only_params():
    """The workflow reruns a rule when a module it imports changes; roll.pipeline.responses
    is imported by the simulation and figure scripts, so it must not pull in the
    integrator or plots."""
    def roll_imports(path):
        tree = ast.parse(Path(path).read_text())
        names = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        names |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        return {n for n in names if n and n.startswith("roll")}

    assert roll_imports(F.__file__) == {"roll.params", "roll.analysis.regimes",
                                        "roll.pipeline.common", "roll.checks",
                                        "roll.pipeline.response_drawing"}
    drawing = Path(F.__file__).with_name("response_drawing.py")
    assert roll_imports(drawing) == {"roll.analysis.regimes", "roll.pipeline.common"}
    # the dataset checks read NetCDF through roll.io only
    assert roll_imports(Path(F.__file__).parents[1] / "checks.py") == {"roll.io"}
    assert roll_imports(C.__file__) == {"roll.params"}
    regimes = Path(F.__file__).parents[1] / "analysis" / "regimes.py"
    assert roll_imports(regimes) == {"roll.params"}


@pytest.mark.parametrize("x,text", [(0.094, "0.094"), (1.0, "1"), (1, "1"), (-0.0, "0"),
                                    (0.0, "0"), (-0.2, "-0.2"), (1e-7, "0.0000001"),
                                    (0.0730283, "0.0730283"), (250.0, "250")])
def test_format_number(x, text):
    assert C.format_number(x) == text


def test_format_number_rejects_nan():
    with pytest.raises(ValueError):
        C.format_number(float("nan"))


def test_case_names_and_overrides():
    cases = F.figure_cases(entry(), PHYSICS, NUMERICS)
    # settled records (R: periods recorded after the classifier's settling time)
    assert [F.case_name(c) for c in cases] == [
        "elastic_nu0.88_a0.02_e1_z0.2_dz0_R200_N128_M256",
        "model2_nu0.88_a0.094_e0.8_z0.2_dz-0.1_R200_N128_M256",
    ]
    assert cases[0]["qi"] == -0.4 and cases[0]["steps_per_period"] == 128
    assert set(cases[0]) == set(RollParams.field_names()) | {
        "z0", "dz0", "periods", "steps_per_period", "max_events_per_step", "classifier"}
    assert all(F.is_settled_case(c) for c in cases) and cases[0]["classifier"] == {}
    block = {"classifier": {"settle_max": 2000, "lyap_periods": 400}}
    (c,) = F.figure_cases(entry(panels=entry()["panels"][:1]), PHYSICS, NUMERICS, None, block)
    assert c["classifier"] == block["classifier"]
    # an overlay is recorded from the initial condition (P: periods from it)
    over = F.figure_cases(entry(kind="overlay", series=[{"model": "rk"}], transient=50),
                          PHYSICS, NUMERICS, None, block)
    assert not any(F.is_settled_case(c) for c in over)
    assert F.case_name(over[0]) == "rk_nu0.88_a0.02_e1_z0.2_dz0_P200_N128_M256"


def test_figures_of_the_same_runs_share_cases():
    names = {kind: [F.case_name(c) for c in F.figure_cases(entry(kind=kind), PHYSICS, NUMERICS)]
             for kind in F.KINDS}
    assert len({tuple(v) for v in names.values()}) == 1


def test_case_names_differ_when_anything_named_differs():
    base = F.figure_cases(entry(), PHYSICS, NUMERICS)[0]
    variants = [dict(base, a=0.0200001), dict(base, nu=0.881), dict(base, e=0.9),
                dict(base, z0=0.3), dict(base, dz0=0.01), dict(base, periods=201),
                dict(base, steps_per_period=64), dict(base, max_events_per_step=128),
                dict(base, model="rk")]
    names = {F.case_name(c) for c in [base, *variants]}
    assert len(names) == len(variants) + 1


def test_case_arguments():
    params, q0, dq0, periods, numerics = F.case_arguments(
        F.figure_cases(entry(), PHYSICS, NUMERICS)[1])
    assert params == RollParams(model="model2", nu=0.88, a=0.094, e=0.8, **PHYSICS)
    assert q0 == pytest.approx(-0.2) and dq0 == -0.1 and periods == 200
    assert numerics == Numerics(128, 256)


@pytest.mark.parametrize("z0,dz0,match", [(-0.1, 0.0, "z0"), (1.4, 0.0, "z0"),
                                          (0.2, 11.0, "dz0"), (0.2, float("nan"), "dz0")])
def test_initial_condition_range(z0, dz0, match):
    with pytest.raises(ParameterError, match=match):
        F.initial_condition(RollParams(), z0, dz0)


def test_check_figure_names_the_key():
    F.check_figure("fig3_05", entry(), PHYSICS, NUMERICS)
    with pytest.raises(ParameterError, match=r"figures\.fig3_05\.transient"):
        F.check_figure("fig3_05", entry(transient=200), PHYSICS, NUMERICS)
    # a settled figure takes no fixed transient: its records start where the classifier settled
    with pytest.raises(ParameterError, match=r"figures\.fig3_05\.transient = 100: only overlay"):
        F.check_figure("fig3_05", entry(transient=100), PHYSICS, NUMERICS)
    F.check_figure("fig4_32", entry(kind="overlay", series=[{"model": "rk"}], transient=100),
                   PHYSICS, NUMERICS)
    with pytest.raises(ParameterError, match=r"figures\.fig3_05\.window"):
        F.check_figure("fig3_05", entry(window=[150, 201]), PHYSICS, NUMERICS)
    bad = entry()
    bad["panels"] = [dict(bad["panels"][0]), dict(bad["panels"][1], z0=2.0)]
    with pytest.raises(ParameterError, match=r"figures\.fig3_05\.panels\[1\]: z0"):
        F.check_figure("fig3_05", bad, PHYSICS, NUMERICS)
    F.check_figure("fig3_02", {"kind": "potential", "thesis": "3.2"}, PHYSICS, NUMERICS)


def test_check_globals():
    C.check_globals(PHYSICS, NUMERICS)
    with pytest.raises(ParameterError, match="physics: qi"):
        C.check_globals(dict(PHYSICS, q_capsize=0.3), NUMERICS)
    with pytest.raises(ParameterError, match="numerics: steps_per_period"):
        C.check_globals(PHYSICS, dict(NUMERICS, steps_per_period=8.5))


def _dataset(periods=10, N=8, nu=0.88):
    h = 2 * math.pi / nu / N
    tau = np.arange(periods * N + 1) * h
    return xr.Dataset(
        {"q": ("tau", np.sin(tau)), "q_strobe": ("period", np.arange(periods + 1.0)),
         "impact_time": ("impact", np.array([1.0, 30.0, 60.0]))},
        coords={"tau": ("tau", tau), "period": ("period", np.arange(periods + 1))},
        attrs={"steps_per_period": N, "nu": nu, "transient": 0},
    )


def test_steady_state():
    ds = _dataset()
    out = F.steady_state(ds, 4)
    T = 2 * math.pi / 0.88
    assert out["tau"].values[0] == pytest.approx(4 * T)
    assert out.sizes["tau"] == 6 * 8 + 1
    assert list(out["period"].values) == [4, 5, 6, 7, 8, 9, 10]
    assert list(out["impact_time"].values) == [30.0, 60.0]
    assert out.attrs["transient"] == 4 and ds.attrs["transient"] == 0
    again = F.steady_state(out, 6)  # from a dataset whose transient is already dropped
    assert again["tau"].values[0] == pytest.approx(6 * T)
    with pytest.raises(ValueError):
        F.steady_state(out, 2)


def test_plot_window_and_titles():
    T = 2 * math.pi / 0.88
    assert F.plot_window(entry(window=[150, 200])) == pytest.approx((150 * T, 200 * T))
    assert F.plot_window(entry(window=None)) is None
    assert F.plot_window(entry(kind="fft", window=[150, 200])) is None
    t0, t1 = F.panel_titles(entry())
    assert "a = 0.02" in t0 and "(0.2, 0)" in t0 and "model2" not in t0
    assert "model2" in t1 and "e = 0.8" in t1 and "(0.2, -0.1)" in t1


def test_plain_caption_and_notes():
    rst = "**Thesis Figure 3.2.** (a) q\\ :sub:`i` > 0,\nsee ``docs/errata.md``.\n\n*Replication:* x."
    assert C.plain_caption(rst) == "Thesis Figure 3.2. (a) qi > 0, see docs/errata.md. Replication: x."
    note = F.run_note(entry(window=[150, 200]), PHYSICS, NUMERICS)
    assert "200 forcing periods" in note and "after the regime classifier's settling" in note
    assert "periods 150 to 200 of the record" in note
    over = F.run_note(entry(kind="overlay", series=[{"model": "rk"}], transient=20),
                      PHYSICS, NUMERICS)
    assert "from the initial condition, the first 20 not drawn" in over
    assert C.physics_note(PHYSICS) == ("*Parameters:* q\\ :sub:`i` = -0.4, C\\ :sub:`3` = -1.1, "
                                       "C\\ :sub:`5` = 0.1.")
    assert C.thesis_chapter("3.5") == "Chapter 3" and C.thesis_chapter("4.12") == "Chapter 4"


def test_plan_shares_cases_and_lists_targets():
    cfg = {"physics": PHYSICS, "numerics": NUMERICS, "panel_search": None,
           "figures": {"fig3_05": entry(), "fig3_06": entry(kind="fft"),
                       "fig3_02": {"kind": "potential", "thesis": "3.2"}}}
    F.check(cfg)
    plan = F.plan(cfg)
    assert list(plan.by_figure) == ["fig3_05", "fig3_06"]
    assert plan.by_figure["fig3_05"] == plan.by_figure["fig3_06"]
    assert len(plan.settled_cases) == 2 and not plan.cases
    assert not plan.searches and not plan.search_cases
    name = plan.by_figure["fig3_05"][1]
    assert plan.case(name)["model"] == "model2"
    assert F.targets(cfg) == ["results/figures/fig3_05.png", "results/figures/fig3_06.png"]


def _settled_attrs(**kw):
    """Attributes roll.mapping.records.settled_record writes (values as at Fig. 4.5(a))."""
    a = {"regime": "period-4, 1 impact per 4 T", "regime_code": 4, "regime_period": 4,
         "regime_impacts_per_cycle": 1, "regime_lyapunov": -0.044, "regime_settled": 1,
         "transient_kind": "chaotic_transient", "settle_periods": 2000,
         "periods_classified": 2400, "capsize_period": -1, "record_start_period": 2000,
         "transient": 2000, "periods": 400, "z0": 0.01, "dz0": 0.03}
    a.update(kw)
    return a


def test_each_row_gets_its_window_from_its_settling_time():
    T = 2 * math.pi / 0.88
    e = entry(kind="combined", window=[370, 400])
    dss = [xr.Dataset(attrs=_settled_attrs()), xr.Dataset(attrs=_settled_attrs(
        record_start_period=900, transient=900, transient_kind="decay"))]
    w = F.plot_windows(e, dss)
    assert w == [pytest.approx((2370 * T, 2400 * T)), pytest.approx((1270 * T, 1300 * T))]
    assert F.plot_windows(entry(kind="poincare", window=[370, 400]), dss) is None
    kw = F.plot_arguments(e, dss, "Thesis Figure 4.5.")
    assert kw["t_window"] == w
    # the row titles name the regime classified and the periods discarded
    assert kw["labels"][0].endswith(
        "\nperiod-4, 1 impact per 4 T; chaotic transient, 2,000 periods discarded")
    assert kw["labels"][1].endswith("\nperiod-4, 1 impact per 4 T; 900 periods discarded")
    assert "(b) period-4, 1 impact per 4 T, classified after 900 periods (decay), " \
        "periods 900-1,300 drawn" in kw["caption"]


@pytest.mark.parametrize("kw,note", [
    ({}, "period-4, 1 impact per 4 T; chaotic transient, 2,000 periods discarded"),
    ({"regime": "chaotic", "regime_code": 6, "regime_lyapunov": 0.4296,
      "transient_kind": "decay", "record_start_period": 500},
     r"chaotic, $\lambda = 0.43$; 500 periods discarded"),
    ({"regime": "rollover", "regime_code": 0, "capsize_period": 1234,
      "record_start_period": 835}, "rollover in period 1,235"),  # 0-based 1234
    ({"regime": "unresolved", "regime_code": 7, "periods_classified": 3200},
     "not settled in 3,200 periods"),
])
def test_regime_note(kw, note):
    assert F.regime_note(_settled_attrs(**kw)) == note


def test_records_from_the_initial_condition_have_no_regime_line():
    assert F.regime_note({"periods": 30, "transient": 0}) == ""
    e = entry(kind="overlay", series=[{"model": "rk"}], window=[0, 10])
    ds = xr.Dataset(attrs={"periods": 30, "transient": 0})
    # an overlay drops its transient; a settled record is drawn whole from its own start
    over = F.drawn_record(_dataset(), entry(kind="overlay", series=[{"model": "rk"}], transient=4))
    assert list(over["period"].values) == [4, 5, 6, 7, 8, 9, 10]
    rec = F.steady_state(_dataset(), 3)  # a record that starts at period 3
    assert F.drawn_record(rec, entry()).sizes == rec.sizes
    kw = F.plot_arguments(e, [ds, ds], "c")
    assert kw["t_window"] == pytest.approx((0.0, 10 * 2 * math.pi / 0.88))
    assert "\n" not in kw["group_labels"][0]


def test_the_default_config_draws_at_least_300_settled_strobes():
    """Issue 15: Poincare maps and phase portraits of Chapters 3 and 4 from >= 300
    settled periods; every response row but the overlays' is a settled record, and
    the response classifier is the regime table's."""
    import yaml

    cfg = yaml.safe_load((Path(__file__).resolve().parents[2] / "config/config.yaml").read_text())
    assert cfg["responses"]["classifier"] == cfg["bifurcation"]["classifier"]
    for fig, e in cfg["figures"].items():
        if e.get("kind") in ("poincare", "phase", "combined"):
            assert e["periods"] + 1 >= 300 and not e.get("transient"), fig
