"""Erosion thresholds, the integrity chart and the basin figures."""
import numpy as np
import pytest
from PIL import Image

from roll.mapping.basins import basin_sweep
from roll.mapping.charts import erosion_recovery, erosion_thresholds, stability_map
from roll.mapping.sampling import basin_grid
from roll.params import ParameterError, RollParams
from roll.plots import basins as PB


def test_erosion_thresholds_on_hand_made_curves():
    a = np.array([0.0, 0.01, 0.02, 0.03, 0.04, 0.05])
    assert erosion_thresholds(a, [1, 1, 0.8, 0.2, 0, 0]) == (0.02, 0.04)
    # a non-monotone tail: full erosion is the first S_f = 0, the recovery is reported
    assert erosion_thresholds(a, [1, 0.5, 0, 0.1, 0, 0]) == (0.01, 0.02)
    assert erosion_recovery(a, [1, 0.5, 0, 0.1, 0, 0]) == 0.03
    assert np.isnan(erosion_recovery(a, [1, 1, 0.8, 0.2, 0, 0]))
    onset, full = erosion_thresholds(a, [1, 1, 1, 1, 1, 1])
    assert np.isnan(onset) and np.isnan(full)
    onset, full = erosion_thresholds(a, [1, 1, 1, 0.9, 0.5, 0.1])
    assert onset == 0.03 and np.isnan(full)
    with pytest.raises(ParameterError):
        erosion_thresholds(a[::-1], [1] * 6)


def test_stability_map_matches_sweep_and_orders():
    P = RollParams(model="elastic")
    a = [0.06, 0.1, 0.14]
    m = stability_map(P, [0.88, 1.2], a, 15, 40)
    s = basin_sweep(P.replace(nu=0.88), a, 15, 40)
    np.testing.assert_array_equal(m.stability_fraction.sel(nu=0.88).values,
                                  s.stability_fraction.values)
    assert m.stability_fraction.shape == (2, 3)
    assert np.all(np.diff(m.stability_fraction.values, axis=1) <= 1e-12)  # erodes with a here


def test_basin_figures_write_png(tmp_path):
    P = RollParams(model="elastic", nu=0.88)
    ds = basin_sweep(P, [0.1, 0.12], 11, 20)
    z0, dz0, inside = basin_grid(P, 11)
    out = PB.grid_figure(z0, dz0, inside, P.qi, P.c3, P.c5, tmp_path / "g.png", "3.4", "grid")
    panels = [dict(basin=ds.basin.isel(a=i).values, z0=z0, dz0=dz0, title=f"a = {a}", qi=P.qi,
                   c3=P.c3, c5=P.c5, sf=float(ds.stability_fraction[i]))
              for i, a in enumerate(ds.a.values)]
    out2 = PB.basin_panels(panels, tmp_path / "b.png", "3.9", "basins")
    from roll.analysis.intervals import wilson_interval

    lo, hi = wilson_interval(ds.n_safe.values, int(ds.attrs["n_inside"]))
    curves = [dict(a=ds.a.values, sf=ds.stability_fraction.values, lo=lo, hi=hi, label="elastic")]
    out3 = PB.sf_panels([dict(title="nu = 0.88", curves=curves)], tmp_path / "s.png", "3.23", "S_f")
    for o, title in ((out, "Fig. 3.4"), (out2, "Fig. 3.9"), (out3, "Fig. 3.23")):
        img = Image.open(o)
        assert img.info["Title"] == title
        assert img.size[0] > 800
