"""Tests of the equivalent viscous damping studies (thesis section 4.5, roll.eqdamp.study):
the steady-state impact statement of Figs. 4.36-4.40 (docs/errata.md entry 16), a golden
coarse error surface, the surface grid, the sensitivity runs and the quoted-errors table.
Regenerate the golden file with

    ROLL_REGEN_GOLDEN=1 python -m pytest tests/eqdamp/test_eqdamp_study.py -k golden
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

from roll.eqdamp import study as Q
from roll.eqdamp.errors import energy
from roll.eqdamp.series import SERIES, surface_grid
from roll.eqdamp.tables import quoted_errors_table
from roll.io import PROVENANCE_KEYS, read_netcdf, write_netcdf
from roll.params import Numerics, ParameterError

GOLDEN = Path(__file__).parents[1] / "golden" / "eqdamp_surface_coarse.nc"
#: The coarse surface of the golden file (smoke-sized).
COARSE = dict(qi=[-0.2, -0.3], a=[0.08, 0.08], nu=[0.8, 1.0, 1.2], e=[0.9, 0.95, 1.0],
              z0=0.01, dz0=0.01, periods=60, transient=30, n_per_period=16)
COARSE_NUMERICS = Numerics(64)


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
    assert ds["q"].dims == ("series", "tau") and ds["q"].shape[1] == 300 * 64 + 1
    np.testing.assert_allclose(ds["energy"], energy(ds["q"], ds["dq"]), rtol=1e-14)
    # the steady amplitude of Model 2 is far from the small-epsilon assumption
    eps = float(ds["epsilon_steady"].sel(series="model2"))
    assert -0.75 < eps < -0.6
    assert float(ds["zeta_eq_steady"].sel(series="model2")) < 0.5 * ds.attrs["zeta_eq_limit"]


def test_compare_run_writes_cf_netcdf(run_e05, tmp_path):
    path = write_netcdf(run_e05, tmp_path / "run.nc")
    back = read_netcdf(path)
    assert list(back["series"].values) == list(SERIES)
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
    nu, e = surface_grid(0.6, 1.4, 0.05, 0.9, 1.0, 11)
    assert nu.size == 17 and nu[0] == 0.6 and nu[-1] == 1.4
    np.testing.assert_allclose(e, np.round(np.arange(0.9, 1.0001, 0.01), 12))
    nu, _ = surface_grid(0.6, 1.4, 0.02, 0.99, 1.0, 11)
    assert nu.size == 41 and nu[-1] == 1.4
    with pytest.raises(ParameterError) as info:
        surface_grid(0.6, 1.4, 0.0, 0.9, 1.0, 11)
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
    table = quoted_errors_table(sens)
    assert list(table["case"]) == ["e0998"]
    row = table.iloc[0]
    assert row["thesis_percent"] == 0.54 and row["window"] == "whole"
    for col in ("printed_pi_percent", "rms_pi_percent", "printed_2pi_percent", "rms_2pi_percent"):
        assert float(row[col]) >= 0
    # 20 periods of the nearly elastic case: eq. 4.31's reading stays within 1 % (0.49 %),
    # the pi reading does not (6.1 %)
    assert float(row["rms_2pi_percent"]) == pytest.approx(0.49, abs=0.02)
    assert float(row["rms_pi_percent"]) == pytest.approx(6.1, abs=0.1)
