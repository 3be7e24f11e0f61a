"""The first-passage figure (roll.plots.first_passage) draws on a small comparison
dataset, through its FIGURES registry, with the automated figure check enforced."""
import numpy as np

from roll.excitation.spectrum import ForcingSpectrum
from roll.mapping.first_passage import first_passage_comparison
from roll.params import Numerics, RollParams
from roll.plots import first_passage as plots


def test_first_passage_figure_draws_and_passes_the_check(tmp_path, monkeypatch):
    from PIL import Image

    monkeypatch.setenv("ROLL_FIGURE_CHECK", "1")
    sea = ForcingSpectrum("pierson_moskowitz", nu_p=0.6, sigma_f=0.02, gamma=1.0)
    ds = first_passage_comparison(RollParams(zeta=0.002, qi=-0.6), sea, 3, 24, 150, (1.0, 0.95),
                                  Numerics(64))
    assert np.isfinite(ds.mean_energy_passage.values).all()
    out = plots.FIGURES["first_passage"]([ds], {"kind": "first_passage"},
                                         tmp_path / "first_passage.png", "issue 20", "caption")
    with Image.open(out) as img:
        assert img.info["Title"] == "Fig. issue 20"
        assert img.size[0] > 1000
