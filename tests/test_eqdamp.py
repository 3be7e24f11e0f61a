"""Tests of the equivalent viscous damping study (thesis section 4.5, roll.eqdamp.study).

Hand-computed checkpoints of eqs. 4.27-4.29, 4.32-4.34, the numerical energy balance
of the linear oscillator with a barrier, the steady-state impact statement of
Figs. 4.36-4.40 (docs/errata.md entry 16), the figures, and a golden coarse error
surface.  Regenerate the golden file with

    ROLL_REGEN_GOLDEN=1 python -m pytest tests/test_eqdamp.py -k golden
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from roll import physics
from roll.io import PROVENANCE_KEYS, read_netcdf, write_netcdf
from roll.params import Numerics, ParameterError
from roll.eqdamp import study as Q

GOLDEN = Path(__file__).parent / "golden" / "eqdamp_surface_coarse.nc"
#: The coarse surface of the golden file (smoke-sized).
COARSE = dict(qi=[-0.2, -0.3], a=[0.08, 0.08], nu=[0.8, 1.0, 1.2], e=[0.9, 0.95, 1.0],
              z0=0.01, dz0=0.01, periods=60, transient=30, n_per_period=16)
COARSE_NUMERICS = Numerics(64)


# --------------------------------------------------------------------------- #
# zeta_eq: eqs. 4.27-4.29
# --------------------------------------------------------------------------- #
def test_zeta_eq_hand_value():
    # (1 - 0.09)(1 - 0.49) / (4 (arccos(-0.3) + 0.3 sqrt(0.91)))
    #   = 0.4641 / (4 (1.8754889808 + 0.2861817604)) = 0.4641 / 8.6466829650
    assert Q.zeta_eq(0.7, -0.3) == pytest.approx(0.0536737616, rel=1e-9)
    # eq. 4.27 with (phi_A, phi_i) = (1, -0.3): the same number, positive (errata 12)
    assert Q.zeta_eq_from_amplitude(0.7, 1.0, -0.3) == pytest.approx(0.0536737616, rel=1e-9)
    assert Q.zeta_eq_from_amplitude(0.7, 2.0, -0.6) == pytest.approx(0.0536737616, rel=1e-9)
    # e = 1: no loss, no equivalent damping
    assert Q.zeta_eq(1.0, -0.5) == 0.0


def test_zeta_eq_small_epsilon_limit():
    for e in (0.5, 0.8, 0.995):
        assert Q.zeta_eq(e, 0.0) == pytest.approx((1 - e**2) / (2 * math.pi), rel=1e-14)
        assert Q.zeta_eq_limit(e) == pytest.approx((1 - e**2) / (2 * math.pi), rel=1e-14)
    assert Q.zeta_eq_limit(0.8) == pytest.approx(0.0572957795, rel=1e-9)  # 0.36 / (2 pi)
    # first order: zeta_eq = limit (1 + 4 eps / pi + O(eps^2)) (docs/derivations.md section 4)
    for eps in (1e-3, -1e-3):
        ratio = Q.zeta_eq(0.5, eps) / Q.zeta_eq_limit(0.5)
        assert ratio == pytest.approx(1 + 4 * eps / math.pi, abs=1e-6)
    # far from the limit for the thesis's barriers: eps = -0.5 gives 0.0742 (1 - e^2)
    assert Q.zeta_eq(0.0 + 1e-12, -0.5) == pytest.approx(0.0742, abs=5e-5)
    # broadcasting
    got = Q.zeta_eq(np.array([0.9, 0.8]), np.array([0.0, 0.0]))
    np.testing.assert_allclose(got, [0.19, 0.36] / np.array(2 * math.pi), rtol=1e-14)


@pytest.mark.parametrize(("call", "key", "allowed"), [
    (lambda: Q.zeta_eq(1.2, 0.0), "e", "(0, 1]"),
    (lambda: Q.zeta_eq(0.0, 0.0), "e", "(0, 1]"),
    (lambda: Q.zeta_eq(0.9, 1.0), "eps", "(-1, 1)"),
    (lambda: Q.zeta_eq_limit(-0.1), "e", "(0, 1]"),
    (lambda: Q.zeta_eq_from_amplitude(0.9, 1.0, -1.5), "phi_i", "(-1.0, 1.0)"),
    (lambda: Q.energy_balance(0.9, 0.0, omega_n=0.0), "omega_n", "(0.0, inf)"),
])
def test_bad_input_names_key_and_range(call, key, allowed):
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.key == key
    assert allowed in str(info.value)


# --------------------------------------------------------------------------- #
# The numerical energy balance (eqs. 4.14-4.26)
# --------------------------------------------------------------------------- #
@pytest.mark.parametrize(("e", "eps", "omega_n"), [(0.7, -0.3, 1.3), (0.9, -0.5, 1.0),
                                                   (0.99, 0.2, 2.0), (0.5, 0.0, 1.0)])
def test_energy_balance_matches_eq_4_28(e, eps, omega_n):
    b = Q.energy_balance(e, eps, omega_n)
    # the undamped arc: eq. 4.21's duration and the impact speed omega_n sqrt(phi_A^2 - phi_i^2)
    assert b.arc_time == pytest.approx(b.arc_time_formula, rel=1e-10)
    assert b.impact_speed == pytest.approx(b.impact_speed_formula, rel=1e-10)
    # eq. 4.23: Delta E_eq = zeta x loss_per_zeta, with int phi'^2 integrated numerically
    assert -2 * omega_n * b.velocity_integral == pytest.approx(b.loss_per_zeta_formula, rel=1e-10)
    # eq. 4.26 (sign corrected): a loss
    assert b.loss_impact == pytest.approx(0.5 * omega_n**2 * (1 - eps**2) * (e**2 - 1), rel=1e-10)
    assert b.loss_impact < 0
    # the balance reproduces eq. 4.28
    assert b.zeta_quadrature == pytest.approx(b.zeta_formula, rel=1e-9)


def test_energy_balance_example_of_errata_12():
    b = Q.energy_balance(0.7, -0.3, omega_n=1.3)
    assert b.loss_impact == pytest.approx(-0.392165, abs=1e-6)
    assert b.zeta_formula == pytest.approx(0.05367, abs=1e-5)


def test_damped_arc_tends_to_eq_4_28_as_e_tends_to_1():
    """The exact equivalent damping (damped arc loses the impact loss) differs from
    eq. 4.28 at order zeta: the thesis's small-damping step (eq. 4.18)."""
    gaps = []
    for e in (0.9, 0.99, 0.999):
        b = Q.energy_balance(e, -0.5)
        gap = b.zeta_damped / b.zeta_formula - 1
        assert 0 < gap < 5 * b.zeta_formula
        gaps.append(gap)
    assert gaps[0] > gaps[1] > gaps[2]
    assert gaps[2] == pytest.approx(6.1e-4, rel=0.1)


def test_zeta_eq_check_dataset():
    ds = Q.zeta_eq_check([0.9, 0.99], [-0.5, 0.0, 0.5])
    assert ds["zeta_eq_formula"].dims == ("e", "eps")
    np.testing.assert_allclose(ds["zeta_eq_quadrature"], ds["zeta_eq_formula"], rtol=1e-9)
    np.testing.assert_allclose(ds["zeta_eq_formula"].sel(eps=0.0), ds["zeta_eq_limit"].sel(eps=0.0),
                               rtol=1e-14)
    for name in ds.variables:
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"]


# --------------------------------------------------------------------------- #
# Energy (eq. 4.32) and error (eqs. 4.33-4.34)
# --------------------------------------------------------------------------- #
def test_energy_hand_value():
    # 0.2^2/2 + 0.5^2/2 (1 - 1.1 * 0.25 / 2 + 0.1 * 0.0625 / 3) = 0.02 + 0.125 * 0.86458333
    assert Q.energy(0.5, 0.2) == pytest.approx(0.128072916667, rel=1e-11)
    assert Q.energy(0.0, 0.0) == 0.0
    # equals V(q) + q'^2/2 of roll.physics, and the grazing energy V(q_i) at rest on the barrier
    q = np.linspace(-0.9, 0.9, 7)
    np.testing.assert_allclose(Q.energy(q, 0.3 * q), physics.energy(q, 0.3 * q), rtol=1e-14)
    assert Q.energy(-0.4, 0.0) == pytest.approx(0.0730283, abs=1e-7)


def test_error_functions_hand_values():
    E_ref, E_test = [1.0, 2.0, 3.0, 4.0], [1.0, 2.0, 3.0, 2.0]
    assert Q.rms(E_ref) == pytest.approx(math.sqrt(7.5), rel=1e-14)  # sqrt(30 / 4)
    # printed: sqrt(0 + 0 + 0 + 4) / sqrt(7.5); relative RMS: sqrt(4 / 4) / sqrt(7.5)
    assert Q.error_printed(E_ref, E_test) == pytest.approx(0.7302967433, rel=1e-10)
    assert Q.error_relative_rms(E_ref, E_test) == pytest.approx(0.3651483717, rel=1e-10)
    assert Q.error_printed(E_ref, E_ref) == 0.0
    assert math.isnan(Q.error_relative_rms([1.0, np.nan], [1.0, 1.0]))


def test_printed_error_grows_like_sqrt_nmax():
    rng = np.random.default_rng(1)
    E_ref = 0.05 + 0.01 * rng.random(400)
    E_test = E_ref * (1 + 0.02 * rng.standard_normal(400))
    assert Q.error_printed(E_ref, E_test) == pytest.approx(
        math.sqrt(400) * Q.error_relative_rms(E_ref, E_test), rel=1e-12)


def test_error_input_checks():
    with pytest.raises(ParameterError, match="E_ref"):
        Q.error_printed([], [])
    with pytest.raises(ParameterError, match="E_test"):
        Q.error_relative_rms([1.0, 2.0], [1.0])


def test_sample_indices():
    idx = Q.sample_indices(128, 32, 3)
    assert idx.size == 96 and idx[0] == 4 and idx[-1] == 384  # tau_i = i T / 32, i = 1..96
    steady = Q.sample_indices(128, 32, 3, start_period=1)
    assert steady[0] == 132 and steady.size == 64  # i = 33 .. 96
    assert Q.sample_indices(64, 1, 5).tolist() == [64, 128, 192, 256, 320]
    with pytest.raises(ParameterError) as info:
        Q.sample_indices(128, 48, 3)
    assert info.value.key == "n_per_period" and "divisors of 128" in str(info.value)


def test_record_errors_windows():
    N, P, tr = 8, 4, 2
    tau = np.arange(P * N + 1)
    E_ref = np.ones(tau.size)
    E_test = np.where(tau > tr * N, 0.5, 1.0)  # differs only in the steady state
    out = Q.record_errors(E_ref, E_test, N, 2, P, tr)
    # whole record: 8 samples, 4 of them off by 0.5; steady state: 4 samples, all off
    assert out["rms_whole"] == pytest.approx(math.sqrt(4 * 0.25 / 8), rel=1e-14)
    assert out["rms_steady"] == pytest.approx(0.5, rel=1e-14)
    assert out["printed_whole"] == pytest.approx(1.0, rel=1e-14)  # sqrt(4 x 0.25) / 1
    assert out["printed_steady"] == pytest.approx(1.0, rel=1e-14)


# --------------------------------------------------------------------------- #
# Comparison runs
# --------------------------------------------------------------------------- #
@pytest.fixture(scope="module")
def run_e05():
    return Q.compare_run(-0.2, 1.2, 0.08, 0.5, periods=300, transient=200, n_per_period=16,
                         numerics=Numerics(64))


def test_compare_run_e05_impact_statement(run_e05):
    """Sec. 4.5.2: at e = 0.5 eqdamp stops impacting while Model 2 and R.K. impact
    once per period - under the (1-e^2) nu / pi reading; eq. 4.31's 2pi keeps impacting."""
    ds = run_e05
    rate = ds["impacts_per_period_steady"].to_series()
    assert rate["model2"] == 1.0 and rate["rk"] == 1.0
    assert rate["eqdamp_pi"] == 0.0
    assert rate["eqdamp_2pi"] == 1.0
    gap = float(ds["q_min_steady"].sel(series="eqdamp_pi")) - (-0.2)
    assert gap == pytest.approx(0.062, abs=2e-3)  # q in [-0.138, 0.138] (errata entry 16)
    # damping actually integrated: 0.01 + 0.75 x 1.2 / pi and 0.01 + 0.75 x 1.2 / (2 pi)
    zeff = ds["zeta_effective"].to_series()
    assert zeff["eqdamp_pi"] == pytest.approx(0.2964789, rel=1e-6)
    assert zeff["eqdamp_2pi"] == pytest.approx(0.1532394, rel=1e-6)


def test_compare_run_rk_matches_model2(run_e05):
    ds = run_e05
    assert float(ds["error_rms_whole"].sel(series="model2")) == 0.0
    assert float(ds["error_rms_whole"].sel(series="rk")) < 1e-6
    assert float(ds["error_rms_steady"].sel(series="eqdamp_pi")) > 0.3
    assert ds["q"].dims == ("series", "time") and ds["q"].shape[1] == 300 * 64 + 1
    np.testing.assert_allclose(ds["energy"], Q.energy(ds["q"], ds["dq"]), rtol=1e-14)
    # the steady amplitude of Model 2 is far from the small-epsilon assumption
    eps = float(ds["epsilon_steady"].sel(series="model2"))
    assert -0.75 < eps < -0.6
    assert float(ds["zeta_eq_steady"].sel(series="model2")) < 0.5 * ds.attrs["zeta_eq_limit"]


def test_compare_run_writes_cf_netcdf(run_e05, tmp_path):
    path = write_netcdf(run_e05, tmp_path / "run.nc")
    back = read_netcdf(path)
    assert list(back["series"].values) == list(Q.SERIES)
    for name in back.variables:
        assert back[name].attrs.get("units") and back[name].attrs.get("long_name")


# --------------------------------------------------------------------------- #
# Error surface: golden regression
# --------------------------------------------------------------------------- #
def _coarse_surface():
    return Q.error_surface(**COARSE, numerics=COARSE_NUMERICS)


def test_error_surface_golden(tmp_path):
    ds = _coarse_surface()
    assert ds["error_rms_whole_pi"].dims == ("qi", "nu", "e")
    names = [f"error_{d}_{w}_{r}" for d in ("printed", "rms") for w in ("whole", "steady")
             for r in ("pi", "2pi")]
    assert all(n in ds for n in names)
    # e = 1: both models are the elastic impact oscillator, error 0 (thesis: "practically 0 %"),
    # or both capsize (q_i = -0.3, nu = 1.2), where no error is defined
    at1 = ds.sel(e=1.0)
    both = (at1["capsized_model2"] == 1) & (at1["capsized_eqdamp_pi"] == 1)
    assert int(both.sum()) == 1 and bool(both.sel(qi=-0.3, nu=1.2))
    np.testing.assert_allclose(at1["error_rms_whole_pi"].where(~both, 0.0), 0.0, atol=1e-10)
    assert np.isnan(float(at1["error_rms_whole_pi"].sel(qi=-0.3, nu=1.2)))
    # the numerical floor (R.K. against Model 2, the same physics) is tiny except at
    # q_i = -0.3, nu = 0.8 (the thesis's 50.4 % case), where the motion is chaotic at
    # 64 steps per period and the two integrations separate within 60 periods
    floor = ds["floor_rms_whole"]
    chaotic = floor.sel(qi=-0.3, nu=0.8)
    assert float(chaotic.sel(e=0.9)) > 0.1 and float(chaotic.sel(e=1.0)) < 1e-10
    assert float(floor.where(~((floor.qi == -0.3) & (floor.nu == 0.8))).max()) < 1e-3
    # printed = sqrt(n_max) x relative RMS, n_max = 16 x 60
    np.testing.assert_allclose(ds["error_printed_whole_pi"], math.sqrt(960) * ds["error_rms_whole_pi"],
                               rtol=1e-12)
    if os.environ.get("ROLL_REGEN_GOLDEN"):
        write_netcdf(ds, GOLDEN, inputs=COARSE)
    gold = read_netcdf(GOLDEN)
    for attr in PROVENANCE_KEYS:
        gold.attrs.pop(attr, None)
    # tight comparison where the motion is not chaotic (floor < 1e-3: rounding-level
    # differences between machines stay small); elsewhere only the NaN pattern
    regular = np.asarray(gold["floor_rms_whole"].values) < 1e-3
    for name in gold.data_vars:
        got, want = np.asarray(ds[name].values), np.asarray(gold[name].values)
        np.testing.assert_array_equal(np.isnan(got), np.isnan(want), err_msg=name)
        np.testing.assert_allclose(got[regular], want[regular], rtol=1e-7, atol=1e-10,
                                   err_msg=name)
    for name in gold.coords:
        np.testing.assert_array_equal(ds[name].values, gold[name].values)


def test_error_surface_input_checks():
    with pytest.raises(ParameterError) as info:
        Q.error_surface(qi=[-0.2, -0.3], a=[0.08], nu=[1.0], e=[0.9])
    assert info.value.key == "a"
    with pytest.raises(ParameterError) as info:
        Q.error_surface(qi=[-0.2], a=[0.08], nu=[1.0], e=[1.1], periods=10, transient=5)
    assert info.value.key == "e"


def test_surface_grid():
    nu, e = Q.surface_grid(0.6, 1.4, 0.05, 0.9, 1.0, 11)
    assert nu.size == 17 and nu[0] == 0.6 and nu[-1] == 1.4
    np.testing.assert_allclose(e, np.round(np.arange(0.9, 1.0001, 0.01), 12))
    nu, _ = Q.surface_grid(0.6, 1.4, 0.02, 0.99, 1.0, 11)
    assert nu.size == 41 and nu[-1] == 1.4
    with pytest.raises(ParameterError) as info:
        Q.surface_grid(0.6, 1.4, 0.0, 0.9, 1.0, 11)
    assert info.value.key == "nu_step"


# --------------------------------------------------------------------------- #
# Sensitivity and the quoted-errors table
# --------------------------------------------------------------------------- #
def test_sensitivity_and_table():
    cases = {"e0998": dict(qi=-0.2, nu=1.2, a=0.08, e=0.998, window="whole", thesis_percent=0.54)}
    sens = Q.sensitivity(cases, periods=20, transient=10, n_per_period=8, record_periods=(10, 20),
                         n_values=(1, 8), ic_z0=(0.01, 0.02), ic_dz0=(0.01,),
                         numerics=Numerics(64))
    # the record scan at P = periods equals the nominal value, and so does n = n_per_period
    np.testing.assert_allclose(sens["record_error_rms_whole"].sel(record=20),
                               sens["nominal_error_rms_whole"], rtol=1e-14)
    np.testing.assert_allclose(sens["nsamp_error_rms_whole"].sel(n=8),
                               sens["nominal_error_rms_whole"], rtol=1e-14)
    np.testing.assert_allclose(sens["ic_error_rms_whole"].sel(ic_z0=0.01, ic_dz0=0.01),
                               sens["nominal_error_rms_whole"], rtol=1e-14)
    # printed with n = 1 over 20 periods: sqrt(20) x its relative RMS
    np.testing.assert_allclose(sens["nsamp_error_printed_whole"].sel(n=1),
                               math.sqrt(20) * sens["nsamp_error_rms_whole"].sel(n=1), rtol=1e-12)
    # R.K. against Model 2 (the same physics): the numerical floor of the comparison
    assert float(sens["floor_error_rms_whole"].sel(case="e0998")) < 1e-6
    table = Q.quoted_errors_table(sens)
    assert list(table["case"]) == ["e0998"]
    row = table.iloc[0]
    assert row["thesis_percent"] == 0.54 and row["window"] == "whole"
    for col in ("printed_pi_percent", "rms_pi_percent", "printed_2pi_percent", "rms_2pi_percent"):
        assert float(row[col]) >= 0
    # 20 periods of the nearly elastic case: eq. 4.31's reading stays within 1 % (0.49 %),
    # the pi reading does not (6.1 %)
    assert float(row["rms_2pi_percent"]) == pytest.approx(0.49, abs=0.02)
    assert float(row["rms_pi_percent"]) == pytest.approx(6.1, abs=0.1)


# --------------------------------------------------------------------------- #
# Config layer and figures
# --------------------------------------------------------------------------- #
def _config():
    return {
        "z0": 0.01, "dz0": 0.01, "n_per_period": 8, "periods": 40, "transient": 20,
        "window_periods": 10,
        "runs": {"r1": {"qi": -0.2, "nu": 1.2, "a": 0.08, "e": 0.5}},
        "surfaces": {"qi": [-0.2], "a": [0.08], "nu_min": 1.0, "nu_max": 1.2, "nu_step": 0.2,
                     "e_ranges": {"wide": [0.9, 1.0]}, "n_e": 2, "periods": 20, "transient": 10},
        "sensitivity": {"quoted": {"c": {"run": "r1", "window": "steady", "thesis_percent": 50.0}},
                        "record_periods": [10, 20], "n_per_period": [1, 8], "z0": [0.01],
                        "dz0": [0.01]},
        "figures": {"fig4_40": {"kind": "overlay", "thesis": "4.40", "run": "r1",
                                "history_window": "start", "phase_window": "end"},
                    "fig4_52": {"kind": "contour", "thesis": "4.52", "qi": -0.2, "error": "rms",
                                "window": "whole", "readings": ["pi", "2pi"]}},
    }


def test_check_config_names_keys():
    physics, numerics = {"q_capsize": 1.0}, {"steps_per_period": 64}
    Q.check_config(_config(), physics, numerics)
    bad = _config()
    bad["n_per_period"] = 48
    with pytest.raises(ParameterError) as info:
        Q.check_config(bad, physics, numerics)
    assert info.value.key == "eqdamp.n_per_period"
    bad = _config()
    bad["figures"]["fig4_40"]["run"] = "nope"
    with pytest.raises(ParameterError) as info:
        Q.check_config(bad, physics, numerics)
    assert info.value.key == "eqdamp.figures.fig4_40.run"
    bad = _config()
    bad["runs"]["r1"]["e"] = 1.5
    with pytest.raises(ParameterError) as info:
        Q.check_config(bad, physics, numerics)
    assert info.value.key == "eqdamp.runs.r1.e"
    bad = _config()
    bad["window_periods"] = 30
    with pytest.raises(ParameterError) as info:
        Q.check_config(bad, physics, numerics)
    assert info.value.key == "eqdamp.window_periods"


def test_window_periods():
    assert Q.window_periods("start", 600, 40) == (0.0, 40.0)
    assert Q.window_periods("end", 600, 40) == (560.0, 600.0)
    assert Q.window_periods("whole", 600, 40) == (0.0, 600.0)
    with pytest.raises(ParameterError):
        Q.window_periods("middle", 600, 40)


def test_figures_write_pngs(run_e05, tmp_path):
    from PIL import Image

    from roll.plots import eqdamp as plots

    cfg = _config()
    entry = cfg["figures"]["fig4_40"]
    name, args, kw = Q.figure_call(entry, [run_e05], cfg["window_periods"])
    assert name == "overlay_figure" and kw["phase_window"] == (290.0, 300.0)
    out = getattr(plots, name)(*args, tmp_path / "fig4_40.png", "4.40", "caption", **kw)
    with Image.open(out) as img:
        assert img.info["Title"] == "Fig. 4.40" and img.info["Description"] == "caption"
    for kind in ("history", "energy"):
        e2 = {"kind": kind, "thesis": "4.41", "run": "r1", "windows": ["start", "end"]}
        name, args, kw = Q.figure_call(e2, [run_e05], 10)
        assert name == "history_figure" and args[1] == ("q" if kind == "history" else "energy")
        getattr(plots, name)(*args, tmp_path / f"{kind}.png", "4.41", "caption", **kw)
    surface = Q.error_surface(qi=[-0.2], a=[0.08], nu=[1.0, 1.1, 1.2], e=[0.98, 0.99, 1.0],
                              periods=20, transient=10, n_per_period=8, numerics=Numerics(64))
    for kind in ("surface", "contour"):
        e3 = {"kind": kind, "thesis": "4.48", "qi": -0.2, "error": "rms", "window": "whole",
              "readings": ["pi", "2pi"]}
        name, args, kw = Q.figure_call(e3, [surface], 10, ["wide"])
        out = getattr(plots, name)(*args, tmp_path / f"{kind}.png", "4.48", "caption", **kw)
        with Image.open(out) as img:
            assert img.info["Title"] == "Fig. 4.48"
    assert isinstance(surface, xr.Dataset)
