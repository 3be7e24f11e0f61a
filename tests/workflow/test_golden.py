"""Golden datasets: the smoke workflow must reproduce tests/golden/*.nc.

The smoke run is shared with tests/workflow/test_workflow.py (fixture ``smoke_run``).
Regenerate the goldens with ``python tools/regen_goldens.py``.
"""
from pathlib import Path

import numpy as np
import pytest

from roll.golden import compare, compare_file, load_manifest
from roll.io import read_netcdf
from roll.mapping.basins import basin_sweep
from roll.params import Numerics, RollParams

GOLDEN = Path(__file__).resolve().parents[1] / "golden"
MANIFEST = load_manifest(GOLDEN / "manifest.yaml")


def test_every_golden_file_is_listed_and_present():
    listed = set(MANIFEST["goldens"]) | set(MANIFEST.get("library_goldens") or {})
    on_disk = {p.name for p in GOLDEN.iterdir() if p.suffix in (".nc", ".csv")}
    assert listed == on_disk, f"missing: {listed - on_disk}, unlisted: {on_disk - listed}"


@pytest.mark.workflow
@pytest.mark.parametrize("name", sorted(MANIFEST["goldens"]))
def test_smoke_output_matches_golden(smoke_run, name):
    entry = MANIFEST["goldens"][name]
    compare_file(smoke_run / entry["output"], GOLDEN / name, entry)


def _recompute(golden, **change):
    """The golden basin sweep recomputed from its own attributes, with changes."""
    a = golden.attrs
    P = RollParams(**{k: a[k] for k in RollParams.field_names() if k != "a"}, a=0.0).replace(**change)
    return basin_sweep(P, golden.a.values, a["grid_n"], a["periods"],
                       Numerics(a["steps_per_period"], a["max_events_per_step"]),
                       window=a["attractor_window"],
                       max_attractors=golden.sizes["attractor_id"])


def test_recomputed_golden_matches_and_a_perturbed_parameter_fails():
    """The library reproduces a golden basin sweep from its attributes alone; a
    perturbed parameter (zeta + 1 %) must make the comparison fail."""
    golden = read_netcdf(GOLDEN / "basins_elastic_nu0.88_e1.nc")
    fresh = _recompute(golden)
    fresh.attrs.update({k: v for k, v in golden.attrs.items() if k not in fresh.attrs})
    compare(fresh, golden)
    perturbed = _recompute(golden, zeta=golden.attrs["zeta"] * 1.01)
    perturbed.attrs.update({k: v for k, v in golden.attrs.items() if k not in perturbed.attrs})
    with pytest.raises(AssertionError):
        compare(perturbed, golden)


def test_compare_tolerates_only_what_is_stated():
    golden = read_netcdf(GOLDEN / "sf_model1_nu0.88_e0.8.nc")
    shifted = golden.copy(deep=True)
    shifted["stability_fraction"] = shifted.stability_fraction + 1e-6
    with pytest.raises(AssertionError, match="stability_fraction"):
        compare(shifted, golden)
    compare(shifted, golden, {"variables": {"stability_fraction": {"atol": 2e-6}}})
    flipped = read_netcdf(GOLDEN / "basins_elastic_nu0.88_e1.nc")
    ref = flipped.copy(deep=True)
    b = flipped.basin.values.copy()
    b.flat[np.flatnonzero(b.ravel() == 1)[0]] = 2
    flipped["basin"] = (flipped.basin.dims, b, flipped.basin.attrs)
    with pytest.raises(AssertionError, match="basin"):
        compare(flipped, ref)
    compare(flipped, ref, {"variables": {"basin": {"max_mismatch_fraction": 0.01}}})


def test_compare_treats_nan_coordinates_as_equal_and_still_sees_changes():
    """A NaN coordinate value (e.g. `barrier` of an experiment response without a
    barrier) equals itself; a changed or missing coordinate is reported."""
    import xarray as xr

    ds = xr.Dataset({"q": ("case", [0.1, 0.2])},
                    coords={"case": [0, 1], "barrier": ("case", [np.nan, 0.2])})
    compare(ds.copy(deep=True), ds, {"rtol": 0.0, "atol": 0.0})
    moved = ds.assign_coords(barrier=("case", [np.nan, 0.3]))
    with pytest.raises(AssertionError, match="coordinate barrier differs"):
        compare(moved, ds)
    with pytest.raises(AssertionError, match="coordinate barrier differs"):
        compare(ds.drop_vars("barrier"), ds)
    filled = ds.assign_coords(barrier=("case", [0.0, 0.2]))
    with pytest.raises(AssertionError, match="coordinate barrier differs"):
        compare(filled, ds)
