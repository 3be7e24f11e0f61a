"""Figures of the random-seas stage (roll.plots.random_seas): every kind draws from
small sweeps and passes the figure check (ROLL_FIGURE_CHECK=1: a failing figure
raises), with zero-capsize points drawn as upper bounds."""
import numpy as np
import pytest
from PIL import Image

from roll.excitation.ice import IceLoads
from roll.excitation.spectrum import ForcingSpectrum
from roll.mapping.capsize_sweep import SweepPoint, capsize_sweep, forcing_sample, prefix_estimates
from roll.params import Numerics, RollParams
from roll.plots.random_seas import FIGURES

NUM = Numerics(64)
P = RollParams()
RUN = dict(params=P, seed=5, n=60, periods=6, numerics=NUM)


def sea(nu_p=0.94, s=0.06):
    return ForcingSpectrum("jonswap", nu_p=nu_p, sigma_f=s, gamma=3.3)


@pytest.fixture(scope="module")
def sweeps():
    out = {}
    for nu in (0.88, 1.2):
        vals = [0.01, 0.06, 0.1]  # sigma_F = 0.01: no capsize (an upper bound)
        out[f"sigma_nu{nu}"] = capsize_sweep(points=[SweepPoint("model2", 0.8, sea(nu, v)) for v in vals],
                                             values=vals, swept="sigma_f", **RUN)
    for e in (0.8, 1.0):
        ms = ["model2", "rk", "eqdamp"] + (["elastic"] if e == 1.0 else [])
        out[f"models_e{e:g}"] = capsize_sweep(points=[SweepPoint(m, e, sea()) for m in ms],
                                              values=ms, swept="model", **RUN)
    out["eqdamp_eqdamp"] = capsize_sweep(points=[SweepPoint("eqdamp", 0.6, sea())], values=[0.6],
                                         swept="e", **RUN)
    ice = [IceLoads(rate=r, mean=0.2, nu=0.94) for r in (0.5, 2.0)]
    out["ice_rate"] = capsize_sweep(points=[SweepPoint("model2", 0.8, None, i, 0.94) for i in ice],
                                    values=[0.5, 2.0], swept="ice_rate", **RUN)
    ice = [IceLoads(rate=1.0, mean=m, nu=0.94) for m in (0.02, 0.3)]
    out["ice_mean"] = capsize_sweep(points=[SweepPoint("model2", 0.8, None, i, 0.94) for i in ice],
                                    values=[0.02, 0.3], swept="ice_mean", **RUN)
    return out


def draw(kind, datasets, tmp_path, monkeypatch, **entry):
    monkeypatch.setenv("ROLL_FIGURE_CHECK", "1")
    out = tmp_path / f"{kind}.png"
    FIGURES[kind](datasets, {"kind": kind, **entry}, out, "R.1", "test caption")
    with Image.open(out) as im:
        assert im.size[0] > 1000 and im.info["Title"] == "Fig. R.1"
    return out


def test_zero_capsizes_are_upper_bounds_not_zero(sweeps):
    ds = sweeps["sigma_nu0.88"]
    assert float(ds.capsize_probability[0]) == 0.0  # sigma_F = 0.01 capsizes nothing
    assert float(ds.capsize_probability_upper[0]) == pytest.approx(ds.attrs["smallest_resolved_probability"])


@pytest.mark.parametrize("kind, names, entry", [
    ("probability", ["sigma_nu0.88", "sigma_nu1.2"], {}),
    ("survival", ["sigma_nu0.88"], {}),
    ("models", ["models_e0.8", "models_e1"], {}),
    ("eqdamp", ["models_e0.8", "models_e1", "eqdamp_eqdamp"], {}),
    ("ice", ["ice_rate", "ice_mean"], {}),
])
def test_every_sweep_figure_draws_and_passes_the_check(sweeps, kind, names, entry, tmp_path, monkeypatch):
    draw(kind, [sweeps[n] for n in names], tmp_path, monkeypatch, **entry)


def test_forcing_and_convergence_figures(sweeps, tmp_path, monkeypatch):
    fs = forcing_sample(sea(s=0.05), 1, 8, 64, NUM)
    draw("forcing", [fs], tmp_path, monkeypatch)
    pre = prefix_estimates(sweeps["sigma_nu0.88"], 0.1, [10, 30, 60])
    pre.attrs["sweep"] = "sigma_nu0.88"
    assert np.all(pre.capsize_probability_upper.values >= pre.capsize_probability.values)
    draw("convergence", [pre], tmp_path, monkeypatch)
