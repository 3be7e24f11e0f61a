"""CF-1.10 compliance of the datasets roll writes (compliance-checker's ``cf:1.10`` suite).

Fresh small datasets of every kind (trajectory, basin, S_f sweep, integrity chart,
bifurcation sweep, equivalent-damping surface, initial-condition search, chapter-5
run) are written with :func:`roll.io.write_netcdf` and checked: no high-priority
failure, no medium one (printed if any), every flag variable's values among its
``flag_values`` and its meanings words, no ``_FillValue`` on coordinate variables,
and the global attributes CF 2.6.2 suggests.  The golden files are checked too.
"""
from __future__ import annotations

from pathlib import Path

import netCDF4
import numpy as np
import pytest
from compliance_checker.runner import CheckSuite

from roll.analysis.classify import ClassifySettings
from roll.eqdamp.study import error_surface
from roll.experiment.model import ExperimentParams, WaveExcitation
from roll.experiment.simulate import run_dataset
from roll.experiment.simulate import simulate as simulate_experiment
from roll.integrate.trajectory import simulate, trajectory_dataset
from roll.io import REFERENCES, write_netcdf
from roll.mapping.basins import basin_sweep, compute_basin
from roll.mapping.bifurcation import bifurcation_sweep
from roll.mapping.charts import stability_map
from roll.mapping.search import search_initial_condition
from roll.params import Numerics, RollParams

GOLDEN = Path(__file__).resolve().parent / "golden"
NUM = Numerics(32, 256)
QUICK = ClassifySettings(k_max=4, window=8, chunk=12, settle_max=24, plateau_chunks=1,
                         lyap_periods=24, zero_one_c=4)
P = RollParams(model="elastic", nu=0.88, a=0.094)

CASES = {
    "trajectory_elastic": lambda: trajectory_dataset(
        simulate(RollParams(model="elastic", nu=0.88, a=0.12), -0.2, 0.0, 4, NUM)),
    "trajectory_model2": lambda: trajectory_dataset(
        simulate(RollParams(model="model2", nu=0.88, a=0.12, e=0.8), -0.2, 0.0, 4, NUM)),
    "trajectory_rk": lambda: trajectory_dataset(
        simulate(RollParams(model="rk", nu=0.88, a=0.12, e=0.8), -0.2, 0.0, 4, NUM)),
    "basin": lambda: compute_basin(P, 7, 6, NUM),
    "sf_sweep": lambda: basin_sweep(P, [0.05, 0.1], 7, 6, NUM),
    "chart": lambda: stability_map(P, [0.8, 1.0], [0.05, 0.1], 5, 4, NUM),
    "bifurcation": lambda: bifurcation_sweep(P, "a", [0.02, 0.1], n_ic=2, numerics=NUM,
                                             settings=QUICK, n_samples=8),
    "eqdamp_surface": lambda: error_surface(qi=[-0.2], a=[0.08], nu=[1.0, 1.2], e=[0.9, 1.0],
                                            periods=20, transient=10, n_per_period=16,
                                            numerics=NUM),
    "search": lambda: search_initial_condition(P, {"regime": "period_one"}, n_ic=2,
                                               numerics=NUM, settings=QUICK),
    "chapter5_run": lambda: run_dataset(simulate_experiment(ExperimentParams(barrier_deg=-10.0),
                                                            WaveExcitation(), 3)),
}


@pytest.fixture(scope="module")
def suite():
    cs = CheckSuite()
    cs.load_all_available_checkers()
    return cs


def cf_findings(suite, path) -> tuple[list, list, dict]:
    """(high-priority failures, medium ones, checker exceptions) of ``path``."""
    ds = suite.load_dataset(str(path))
    try:
        groups, errors = suite.run_all(ds, ["cf:1.10"], skip_checks=[])["cf:1.10"]
    finally:
        ds.close()
    high, medium = [], []
    for r in groups:
        v = r.value
        ok = v[0] == v[1] if isinstance(v, tuple) else bool(v)
        if not ok:
            (high if r.weight == 3 else medium if r.weight == 2 else []).append((r.name, r.msgs))
    return high, medium, errors


def check_file(suite, path) -> None:
    """Assert ``path`` passes cf:1.10 with no high-priority failure and the roll extras."""
    high, medium, errors = cf_findings(suite, path)
    for name, msgs in medium:
        print(f"{path.name}: medium: {name}: {msgs}")
    assert not high, f"{path.name}: {high}"
    assert not errors, f"{path.name}: the checker raised in {sorted(errors)}"
    with netCDF4.Dataset(path) as nc:
        assert nc.Conventions == "CF-1.10"
        assert nc.references == REFERENCES and "Wayne State University" in nc.references
        for key in ("title", "institution", "source", "history"):
            assert isinstance(getattr(nc, key), str) and getattr(nc, key), key
        for name, var in nc.variables.items():
            if var.dimensions == (name,):
                assert "_FillValue" not in var.ncattrs(), f"coordinate {name} has _FillValue"
            for dim in var.dimensions:  # every time axis is its own coordinate variable
                assert dim not in ("time",) or dim in nc.variables, (name, dim)
            if "flag_meanings" in var.ncattrs():
                words = var.flag_meanings.split()
                values = np.atleast_1d(var.flag_values)
                assert len(words) == values.size, name
                assert all(w.replace("_", "").isalnum() for w in words), (name, words)
                assert values.dtype == var.dtype, name
                data = np.asarray(var[:]).ravel()
                assert np.isin(data, values).all(), \
                    f"{name}: values {sorted(set(data) - set(values))} not in flag_values"


@pytest.mark.parametrize("kind", sorted(CASES))
def test_fresh_dataset_passes_cf_1_10(kind, suite, tmp_path):
    path = write_netcdf(CASES[kind](), tmp_path / f"{kind}.nc", inputs={"case": kind})
    check_file(suite, path)


def test_trajectory_dimension_is_its_coordinate_and_mode_is_a_flag():
    ds = CASES["trajectory_model2"]()
    assert ds["q"].dims == ("tau",) and "tau" in ds.indexes
    seen = set(np.unique(ds["mode"].values).tolist())
    assert seen <= {-1, 0, 1, 2, 3} and len(seen) >= 2, seen  # v changes sign on the way
    assert ds["mode"].attrs["flag_meanings"].split()[0] == "capsized"
    np.testing.assert_array_equal(ds["mode"].attrs["flag_values"], [-1, 0, 1, 2, 3])


def test_writer_refuses_nan_coordinates_and_prose_flags(tmp_path):
    ds = CASES["trajectory_rk"]()
    bad = ds.assign_coords(period=("period", np.where(ds["period"] == 0, np.nan, 1.0 * ds["period"]),
                                   ds["period"].attrs))
    with pytest.raises(ValueError, match="coordinate 'period' holds NaN"):
        write_netcdf(bad, tmp_path / "a.nc")
    ds["status"].attrs["flag_meanings"] = "completed capsized; values >= 2 overflow"
    with pytest.raises(ValueError, match="data variable 'status'"):
        write_netcdf(ds, tmp_path / "b.nc")
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("name", sorted(p.name for p in GOLDEN.glob("*.nc")))
def test_golden_passes_cf_1_10(name, suite):
    check_file(suite, GOLDEN / name)
