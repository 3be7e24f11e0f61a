"""The claims registry and its evaluation."""
from pathlib import Path

import numpy as np
import xarray as xr

from roll.replication import claims as CL
from roll.io import write_netcdf

ROOT = Path(__file__).resolve().parents[2]
REGISTRY = ROOT / "docs" / "claims.yaml"


def test_registry_is_well_formed():
    rows = CL.load_registry(REGISTRY)
    assert len(rows) >= 30
    for c in rows:
        assert c["words"] and "tolerance" in c and c.get("tolerance_reason"), c["id"]


def _sf(path, a, sf):
    attrs = {"units": "1", "long_name": "x"}
    ds = xr.Dataset({"stability_fraction": ("a", np.asarray(sf, float), attrs)},
                    coords={"a": ("a", np.asarray(a, float), attrs)})
    write_netcdf(ds, path)


def test_evaluate_statuses(tmp_path):
    a = np.round(np.arange(0.0, 0.3001, 0.004), 3)
    sf = np.clip(1 - (a - 0.084) / 0.05, 0, 1)  # erosion from 0.088, full from 0.136
    _sf(tmp_path / "e.nc", a, sf)
    registry = [
        dict(id="hg", section="3.3", words="H_g", thesis_value=0.0730283, tolerance=5e-8,
             compute=dict(function="grazing_energy")),
        dict(id="on", section="x", words="onset", thesis_value=0.084, tolerance=0.004,
             compute=dict(function="erosion_onset", dataset="sf.nc")),
        dict(id="full", section="x", words="full", thesis_value=0.132, tolerance=0.002,
             compute=dict(function="full_erosion", dataset="sf.nc")),
        dict(id="miss", section="x", words="m", thesis_value=0.1, tolerance=0.004,
             compute=dict(function="erosion_onset", dataset="absent.nc")),
        dict(id="ord", section="x", words="o", thesis_value=True, tolerance=0,
             compute=dict(function="ordered", claims=["on", "full"], relation="<=")),
    ]
    rows = {r["id"]: r for r in CL.evaluate(registry, {"sf.nc": str(tmp_path / "e.nc")})}
    assert rows["hg"]["status"] == "reproduced"
    assert rows["on"]["reproduced"] == 0.088 and rows["on"]["status"] == "reproduced"
    assert rows["full"]["reproduced"] == 0.136 and rows["full"]["status"] == "differs"
    assert rows["miss"]["status"] == "not computable"
    assert rows["ord"]["reproduced"] is True and rows["ord"]["status"] == "reproduced"
    CL.write_reports(list(rows.values()), tmp_path / "c.csv", tmp_path / "c.md")
    md = (tmp_path / "c.md").read_text()
    assert "5 claims: 3 reproduced, 1 differs, 1 not computable." in md
    assert (tmp_path / "c.csv").read_text().count("\n") == 6


def test_one_computation_per_fact_in_the_registry():
    """A rollover-onset statement of the regime text is the same fact as the S_f
    onset claim: the same function on the same S_f dataset; regimes shown in a
    searched figure panel read that panel's search (the run the figure draws)."""
    claims = {c["id"]: c for c in CL.load_registry(ROOT / "docs" / "claims.yaml")}
    for regime, onset in (("regime_06_fig3_10", "onset_elastic_nu0.88"),
                          ("regime_14_fig3_16", "onset_elastic_nu0.94"),
                          ("regime_17_fig3_22", "onset_elastic_nu1.2")):
        assert claims[regime]["compute"] == claims[onset]["compute"]
        assert claims[regime]["thesis_value"] == claims[onset]["thesis_value"]
    for regime in ("regime_03_fig3_5d", "regime_16_fig3_17b"):
        assert claims[regime]["compute"]["table"] == "results/tables/panel_search.csv"
