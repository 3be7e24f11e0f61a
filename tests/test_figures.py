"""Tests for roll.pipeline.figures: config entries -> cases, names, checks, drawing arguments."""
from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from roll.pipeline import figures as F
from roll import physics
from roll.params import Numerics, ParameterError, RollParams

PHYSICS = {"zeta": 0.01, "gamma": 0.005, "c3": -1.1, "c5": 0.1, "qi": -0.4,
           "q_capsize": 1.0, "eqdamp_reading": "pi", "model1_jump": "delta_limit",
           "v_stick": 1e-7}
NUMERICS = {"steps_per_period": 128, "max_events_per_step": 256}


def entry(**kw):
    e = {"kind": "time_history", "thesis": "3.5", "model": "elastic", "nu": 0.88, "e": 1.0,
         "periods": 200, "transient": 100, "window": None, "ncols": 2,
         "panels": [{"a": 0.02, "z0": 0.2, "dz0": 0.0, "model": None, "e": None},
                    {"a": 0.094, "z0": 0.2, "dz0": -0.1, "model": "model2", "e": 0.8}]}
    e.update(kw)
    return e


def test_figures_module_imports_only_params():
    """The workflow reruns a rule when a module it imports changes; roll.pipeline.figures is
    imported by every script, so it must not pull in the integrator or plots."""
    tree = ast.parse(Path(F.__file__).read_text())
    names = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    names |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    assert {n for n in names if n and n.startswith("roll")} == {"roll.params", "roll.analysis.regimes"}
    regimes = ast.parse(Path(F.__file__).with_name("regimes.py").read_text())
    names = {n.module for n in ast.walk(regimes) if isinstance(n, ast.ImportFrom)}
    assert {n for n in names if n and n.startswith("roll")} == {"roll.params"}


@pytest.mark.parametrize("x,text", [(0.094, "0.094"), (1.0, "1"), (1, "1"), (-0.0, "0"),
                                    (0.0, "0"), (-0.2, "-0.2"), (1e-7, "0.0000001"),
                                    (0.0730283, "0.0730283"), (250.0, "250")])
def test_format_number(x, text):
    assert F.format_number(x) == text


def test_format_number_rejects_nan():
    with pytest.raises(ValueError):
        F.format_number(float("nan"))


def test_case_names_and_overrides():
    cases = F.figure_cases(entry(), PHYSICS, NUMERICS)
    assert [F.case_name(c) for c in cases] == [
        "elastic_nu0.88_a0.02_e1_z0.2_dz0_P200_N128_M256",
        "model2_nu0.88_a0.094_e0.8_z0.2_dz-0.1_P200_N128_M256",
    ]
    assert cases[0]["qi"] == -0.4 and cases[0]["steps_per_period"] == 128
    assert set(cases[0]) == set(RollParams.field_names()) | {
        "z0", "dz0", "periods", "steps_per_period", "max_events_per_step"}


def test_figures_of_the_same_runs_share_cases():
    names = {kind: [F.case_name(c) for c in F.figure_cases(entry(kind=kind), PHYSICS, NUMERICS)]
             for kind in F.RESPONSE_KINDS}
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
    with pytest.raises(ParameterError, match=r"figures\.fig3_05\.window"):
        F.check_figure("fig3_05", entry(window=[150, 201]), PHYSICS, NUMERICS)
    bad = entry()
    bad["panels"] = [dict(bad["panels"][0]), dict(bad["panels"][1], z0=2.0)]
    with pytest.raises(ParameterError, match=r"figures\.fig3_05\.panels\[1\]: z0"):
        F.check_figure("fig3_05", bad, PHYSICS, NUMERICS)
    F.check_figure("fig3_02", {"kind": "potential", "thesis": "3.2"}, PHYSICS, NUMERICS)


def test_check_globals():
    F.check_globals(PHYSICS, NUMERICS)
    with pytest.raises(ParameterError, match="physics: qi"):
        F.check_globals(dict(PHYSICS, q_capsize=0.3), NUMERICS)
    with pytest.raises(ParameterError, match="numerics: steps_per_period"):
        F.check_globals(PHYSICS, dict(NUMERICS, steps_per_period=8.5))


def _dataset(periods=10, N=8, nu=0.88):
    h = 2 * math.pi / nu / N
    tau = np.arange(periods * N + 1) * h
    return xr.Dataset(
        {"q": ("time", np.sin(tau)), "q_strobe": ("period", np.arange(periods + 1.0)),
         "impact_time": ("impact", np.array([1.0, 30.0, 60.0]))},
        coords={"tau": ("time", tau), "period": ("period", np.arange(periods + 1))},
        attrs={"steps_per_period": N, "nu": nu, "transient": 0},
    )


def test_steady_state():
    ds = _dataset()
    out = F.steady_state(ds, 4)
    T = 2 * math.pi / 0.88
    assert out["tau"].values[0] == pytest.approx(4 * T)
    assert out.sizes["time"] == 6 * 8 + 1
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
    assert F.plain_caption(rst) == "Thesis Figure 3.2. (a) qi > 0, see docs/errata.md. Replication: x."
    note = F.run_note(entry(window=[150, 200]), PHYSICS, NUMERICS)
    assert "200 forcing periods" in note and "first 100" in note and "150 to 200" in note
    assert "q\\ :sub:`i` = -0.4" in F.run_note({"kind": "potential"}, PHYSICS, NUMERICS)
    assert F.thesis_chapter("3.5") == "Chapter 3" and F.thesis_chapter("4.12") == "Chapter 4"


def _potential(z):
    return physics.zhuravlev_potential(z, -0.4, -1.1, 0.1)


def _check_on_level(z, dz, H):
    ok = np.isfinite(z)
    np.testing.assert_allclose(0.5 * dz[ok] ** 2 + _potential(z[ok]), H, atol=1e-12)


def test_level_set_below_grazing_is_two_closed_loops():
    z, dz = F.level_set_curves(0.03, _potential, -1.4, 1.4, n=201)
    parts = np.split(np.arange(z.size), np.flatnonzero(np.isnan(z)))
    loops = [np.array([i for i in p if not np.isnan(z[i])]) for p in parts]
    assert len(loops) == 2
    for idx in loops:
        assert z[idx[0]] == z[idx[-1]] and dz[idx[0]] == dz[idx[-1]] == 0.0  # closed, no gap
        assert np.all(np.abs(z[idx]) > 0)  # no impact
    _check_on_level(z, dz, 0.03)
    assert np.nanmin(z) == pytest.approx(-np.nanmax(z))  # mirror images


def test_level_set_above_grazing_crosses_the_barrier():
    H = 0.11
    z, dz = F.level_set_curves(H, _potential, -1.4, 1.4, n=401)
    assert not np.isnan(z).any()  # one closed loop
    _check_on_level(z, dz, H)
    Hg = physics.grazing_energy()
    at0 = np.interp(0.0, z[: z.size // 2 + 1], dz[: z.size // 2 + 1])
    assert at0 == pytest.approx(math.sqrt(2 * (H - Hg)), rel=1e-4)


def test_level_set_edge_cases():
    z, dz = F.level_set_curves(0.3, _potential, -1.4, 1.4)  # above the capsize level: open
    assert np.isnan(z).sum() == 1 and z[0] == -1.4
    z, dz = F.level_set_curves(-0.1, _potential, -1.4, 1.4)  # below the minimum: nothing
    assert z.size == 0 and dz.size == 0
    with pytest.raises(ValueError):
        F.level_set_curves(0.1, _potential, 1.0, -1.0)


def test_orbit_curves_grazing_is_dashed():
    Hg = physics.grazing_energy()
    orbits = F.orbit_curves([{"H": 0.11, "label": "impact orbit"}, {"H": "grazing", "label": ""}],
                            _potential, Hg, [-1.4, 1.4], n=101)
    assert [o["linestyle"] for o in orbits] == ["-", "--"]
    assert orbits[1]["H"] == Hg and orbits[1]["label"] is None
    _check_on_level(orbits[1]["z"], orbits[1]["dz"], Hg)
