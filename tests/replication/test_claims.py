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


def _write(path, **variables):
    """A small CF dataset: name -> (dims, values) with the coords given as 1-D
    variables of the same name."""
    attrs = {"units": "1", "long_name": "x"}
    coords = {k: (k, np.asarray(v[1], float), attrs) for k, v in variables.items() if v[0] == (k,)}
    data = {k: (v[0], np.asarray(v[1], float), attrs) for k, v in variables.items() if k not in coords}
    write_netcdf(xr.Dataset(data, coords=coords), path)


def _claim(id, value, tolerance=0.0, **compute):
    return dict(id=id, section="x", words=id, thesis_value=value, tolerance=tolerance,
                compute=compute)


def test_chapter3_compute_functions(tmp_path):
    """Zhuravlev restoring moment and potential, the kind of an unperturbed orbit,
    the escape energy V(1), and the S_f statements: eroded, ordered panels, no rise,
    the width of the drop, the edges of a band and a band that widens."""
    a = np.round(np.arange(0.0, 0.3001, 0.004), 3)
    sf = np.clip(1 - (a - 0.084) / 0.05, 0, 1)  # onset 0.088, full 0.136
    sf_rise = sf.copy()
    sf_rise[a == 0.2] = 0.05  # a basin re-emerging above full erosion
    _write(tmp_path / "sf.nc", a=(("a",), a), stability_fraction=(("a",), sf))
    _write(tmp_path / "rise.nc", a=(("a",), a), stability_fraction=(("a",), sf_rise))
    nu = np.round(np.arange(0.6, 1.401, 0.1), 2)
    _write(tmp_path / "bif.nc", nu=(("nu",), nu),
           rollover_fraction=(("nu",), np.where((nu >= 0.9) & (nu <= 1.25), 0.25, 0.0)))
    grid = np.array([[1.0, 1.0, 0.5], [1.0, 0.9, 0.2], [1.0, 1.0, 0.8]])  # (nu, a): band widens
    _write(tmp_path / "map.nc", nu=(("nu",), [0.8, 1.0, 1.2]), a=(("a",), [0.0, 0.1, 0.2]),
           stability_fraction=(("nu", "a"), grid))
    files = {k: str(tmp_path / f"{k}.nc") for k in ("sf", "rise", "bif", "map")}
    reg = [
        _claim("gamma", 0.0, 1e-12, function="zhuravlev_restoring", z=0.4),
        _claim("pi", 0.0, 1e-12, function="zhuravlev_potential", z=-0.4),
        _claim("h11", "impact", function="unperturbed_orbit", H=0.11),
        _claim("h03", "periodic", function="unperturbed_orbit", H=0.03),
        _claim("h30", "unbounded", function="unperturbed_orbit", H=0.3),
        _claim("esc", 0.5 - 1.1 / 4 + 0.1 / 6, 1e-12, function="escape_energy"),
        _claim("er", True, function="sf_eroded", dataset="sf", a=0.092),
        _claim("not_er", False, function="sf_eroded", dataset="sf", a=0.08),
        _claim("seq", True, function="sf_sequence", relation=">",
               points=[dict(dataset="sf", a=x) for x in (0.092, 0.1, 0.12)]),
        _claim("seq_flat", False, function="sf_sequence", relation=">",
               points=[dict(dataset="sf", a=x) for x in (0.14, 0.2)]),
        _claim("mono", True, function="sf_nonincreasing", dataset="sf"),
        _claim("rise", False, function="sf_nonincreasing", dataset="rise"),
        _claim("width", 0.048, 1e-9, function="erosion_width", dataset="sf"),
        _claim("low", 0.9, 1e-9, function="band_edge", dataset="bif", variable="rollover_fraction",
               coord="nu", where="positive", edge="low"),
        _claim("high", 1.2, 1e-9, function="band_edge", dataset="bif", variable="rollover_fraction",
               coord="nu", where="positive", edge="high"),
        _claim("map_low", 1.0, 1e-9, function="band_edge", dataset="map", variable="stability_fraction",
               coord="nu", where="eroded", edge="low", select={"a": 0.1}),
        _claim("widens", True, function="band_widens", dataset="map", coord="nu", along="a"),
    ]
    rows = {r["id"]: r for r in CL.evaluate(reg, files)}
    assert {i: r["status"] for i, r in rows.items() if r["status"] != "reproduced"} == {}
    assert "S_f rises from 0.000 at a = 0.196 to 0.050 at a = 0.2" in rows["rise"]["evidence"]
    assert "nu = 0.9 to 1.2 on the grid, one interval" in rows["low"]["evidence"]
    assert CL.inputs_of([reg[8]]) == ["sf"]  # the datasets of an ordering's points


def test_chapter5_compute_functions(tmp_path):
    """Relations and orderings of table cells (an empty cell, a capsized run, fails
    and says so), the roots of eq. 5.22, the limits of eq. 5.23, successive peaks of
    a record, and a claim no data can check."""
    table = tmp_path / "pred.csv"
    table.write_text("motor,barrier,max_pos,reduction,status\n"
                     "2.4,,58,0,completed\n2.4,-40,46,20.7,completed\n2.4,-10,22,62.1,completed\n"
                     "2.8,,50,0,completed\n2.8,-40,,,capsized\n2.8,-10,45,10,completed\n")
    t = np.linspace(0.0, 6.0, 601)
    _write(tmp_path / "decay.nc", t=(("t",), t),
           ringing=(("t",), 10 * np.exp(-0.6 * t) * np.cos(4.2 * t)),
           stopped=(("t",), np.where(t < 0.75, 10 * np.cos(4.2 * t), 10 * np.cos(4.2 * 0.75))))
    files = {"pred": str(table), "decay": str(tmp_path / "decay.nc")}
    rel = dict(function="table_relation", table="pred")
    seq = dict(function="table_sequence", table="pred", by="barrier", values=["-40", "-10"])
    reg = [
        _claim("gt", True, **rel, row={"motor": "2.4", "barrier": "-40"}, column="max_pos",
               relation=">", than=40),
        _claim("lt_free", True, **rel, row={"motor": "2.4", "barrier": "-40"}, column="max_pos",
               relation="<", than_row={"barrier": ""}),
        _claim("eq", True, **rel, row={"motor": "2.4", "barrier": "-10"}, column="reduction",
               relation="==", than=62.0, tol=0.15),
        _claim("over", False, **rel, row={}, over={"motor": ["2.4", "2.8"], "barrier": ["-40", "-10"]},
               column="reduction", relation=">", than=0),
        _claim("pairwise", True, **rel, row={"motor": "2.8"}, over={"barrier": ["-10"]},
               than_row={"motor": "2.4"}, column="reduction", relation="<"),
        _claim("grows", True, **seq, row={"motor": "2.4"}, column="reduction", relation="<"),
        _claim("grows_capsized", False, **seq, row={"motor": "2.8"}, column="reduction", relation="<"),
        _claim("root82", 81.84, 0.005, function="restoring_root", omega_n=4.2, c3=-10.421, c5=0.87,
               index=0),
        _claim("root180", 180.62, 0.005, function="restoring_root", omega_n=4.2, c3=-10.421, c5=0.87,
               index=1),
        _claim("law", True, function="restitution_limits", c1=-0.209, c2=-0.0296),
        _claim("law_rising", False, function="restitution_limits", c1=0.1, c2=-0.0296),
        _claim("peaks", True, function="successive_peaks", dataset="decay", variable="ringing"),
        _claim("stops", False, function="successive_peaks", dataset="decay", variable="stopped"),
        _claim("nc", 0.73, 0.005, function="not_computable", reason="the records are not available"),
    ]
    rows = {r["id"]: r for r in CL.evaluate(reg, files)}
    status = {i: r["status"] for i, r in rows.items()}
    assert status.pop("nc") == "not computable"
    assert set(status.values()) == {"reproduced"}, status
    assert "motor = 2.8, barrier = -40: capsized" in rows["over"]["evidence"]
    assert "-40: capsized" in rows["grows_capsized"]["evidence"]
    assert rows["nc"]["reproduced"] is None
    assert "(not computable: the records are not available)" in rows["nc"]["evidence"]


def test_new_registry_claims_name_their_thesis_place():
    """The chapter-3 and chapter-5 claims: a section of those chapters, thesis words,
    and a reason for every not-computable one."""
    claims = [c for c in CL.load_registry(REGISTRY) if c["id"].startswith(("ch3_", "ch5_"))]
    assert len(claims) >= 60
    for c in claims:
        assert c["section"].split(".")[0] == c["id"][2], c["id"]
        if c["compute"]["function"] == "not_computable":
            assert len(c["compute"]["reason"]) > 20, c["id"]
