"""Tests for roll.plots: every figure function writes a PNG carrying its thesis metadata."""
from __future__ import annotations

import os

import numpy as np
import pytest
import xarray as xr

from roll.plots import response, style, unperturbed
from roll.plots.quality import check_figure

try:
    from PIL import Image
except ImportError:  # pragma: no cover - PIL ships with matplotlib
    Image = None


def _check_png(path, thesis_figure, caption):
    assert os.path.isfile(path)
    assert [n for n in os.listdir(os.path.dirname(path)) if n.endswith(".tmp")] == []
    if Image is None:
        assert os.path.getsize(path) > 10_000
        return
    with Image.open(path) as img:
        assert img.format == "PNG"
        info = dict(img.info)
        width, height = img.size
    assert info["Title"] == f"Fig. {thesis_figure}"
    assert info["Description"] == caption
    assert info["Software"] == "roll"
    # page width 6.5 in at 200 dpi (constrained layout, no bbox cropping)
    assert width == pytest.approx(style.FIG_WIDTH_IN * style.DPI, abs=2) or \
        width == pytest.approx(0.6 * style.FIG_WIDTH_IN * style.DPI, abs=2)
    assert height > 200


def _sim(a, nu=0.88, qi=0.4, capsized=False, n=2000, dt=0.1, periods=40):
    tau = np.arange(n) * dt
    q = 0.3 * np.sin(nu * tau) + 0.05 * np.sin(3 * nu * tau)
    dq = 0.3 * nu * np.cos(nu * tau) + 0.15 * nu * np.cos(3 * nu * tau)
    q = np.minimum(q, qi)  # crude stand-in for the barrier
    if capsized:
        q[n // 2:] = np.nan
        dq[n // 2:] = np.nan
    phase = 2 * np.pi * np.arange(periods) / 7.0
    ds = xr.Dataset(
        {
            "q": ("tau", q, {"units": "1", "long_name": "roll angle"}),
            "dq": ("tau", dq, {"units": "1", "long_name": "roll rate"}),
            "q_strobe": ("period", 0.3 * np.sin(phase), {"units": "1", "long_name": "strobe q"}),
            "dq_strobe": ("period", 0.2 * np.cos(phase), {"units": "1", "long_name": "strobe dq"}),
            "capsized": ((), np.int8(capsized)),
            "n_impacts": ((), np.int64(3)),
        },
        coords={"tau": ("tau", tau, {"units": "1", "long_name": "nondimensional time"})},
        attrs={"model": "zhuravlev", "nu": nu, "a": a, "e": 1.0, "qi": qi},
    )
    return ds


@pytest.fixture
def sims():
    return [_sim(0.02), _sim(0.046, qi=0.25), _sim(0.084, capsized=True)]


def test_style_apply_and_grid():
    style.apply()
    import matplotlib as mpl

    assert 9 <= mpl.rcParams["font.size"] <= 10
    assert mpl.rcParams["savefig.dpi"] == 200
    colours = [c["color"].upper() for c in mpl.rcParams["axes.prop_cycle"]]
    assert sorted(colours) == sorted(c.upper() for c in style.OKABE_ITO)
    fig, axes = style.panel_grid(5, ncols=2)
    assert len(axes) == 5 and len(fig.axes) == 5
    assert fig.get_size_inches()[0] == pytest.approx(style.FIG_WIDTH_IN)
    style.panel_label(axes[0], "a")
    assert any(t.get_text() == "(a)" for t in axes[0].texts)  # annotations are texts
    fig.clear()


def test_save_is_atomic_on_error(tmp_path, monkeypatch):
    fig, (ax,) = style.panel_grid(1, ncols=1)
    ax.plot([0, 1], [0, 1])

    class Boom(Exception):
        pass

    def broken(*args, **kwargs):
        raise Boom

    fig.savefig = broken
    with pytest.raises(Boom):
        style.save(fig, tmp_path / "f.svg", "3.5", "caption")
    assert os.listdir(tmp_path) == []
    # a PNG is written from the pixels the figure check rendered (no second draw)
    fig, (ax,) = style.panel_grid(1, ncols=1)
    ax.plot([0, 1], [0, 1])
    monkeypatch.setattr("matplotlib.image.imsave", broken)
    with pytest.raises(Boom):
        style.save(fig, tmp_path / "f.png", "3.5", "caption")
    assert os.listdir(tmp_path) == []


def test_png_from_the_checked_pixels_equals_savefig(tmp_path):
    def figure():
        fig, axes = style.panel_grid(2, ncols=2)
        for ax in axes:
            ax.plot([0, 1], [0, 1], label="x")
            ax.set_xlabel("x")
            ax.set_ylabel("y")
        return fig

    def drawn_twice(*args, **kwargs):
        raise AssertionError("save() drew the figure again instead of writing the checked pixels")

    first = figure()
    assert first.dpi != style.DPI  # the figure is made at screen dpi, saved at DPI
    first.savefig = drawn_twice
    out = style.save(first, tmp_path / "a.png", "3.5", "caption")
    fig = figure()
    check_figure(fig, dpi=style.DPI)
    fig.savefig(tmp_path / "b.png", dpi=style.DPI)
    if Image is not None:
        a = np.asarray(Image.open(out))
        b = np.asarray(Image.open(tmp_path / "b.png"))
        assert a.shape == b.shape and np.array_equal(a, b)
    # a dpi that check_figure had to change is restored
    fig = figure()
    check_figure(fig, dpi=style.DPI)
    assert fig.dpi == 100.0


def test_fig3_02(tmp_path):
    z = np.linspace(-1.2, 1.2, 401)
    qi, c3, c5 = -0.4, -1.1, 0.1
    s = np.sign(z)
    u = z * s - qi
    gamma = z + s * (-qi + c3 * u**3 + c5 * u**5)
    pi = np.concatenate([[0.0], np.cumsum(0.5 * (gamma[1:] + gamma[:-1]) * np.diff(z))])
    cap = "Restoring moment and potential"
    out = unperturbed.fig3_02(z, gamma, pi - pi.min(), qi, tmp_path / "fig3_02.png", cap)
    _check_png(out, "3.2", cap)


def test_fig3_03(tmp_path):
    th = np.linspace(0, 2 * np.pi, 200)
    orbits = [
        {"H": 0.03, "z": 0.3 * np.cos(th), "dz": 0.25 * np.sin(th), "label": "periodic",
         "linestyle": "-"},
        {"H": 0.0730283, "z": 0.5 * np.cos(th), "dz": 0.4 * np.sin(th), "label": "grazing",
         "linestyle": "--"},
        {"H": 0.11, "z": 0.7 * np.cos(th), "dz": 0.5 * np.sin(th)},
    ]
    cap = "Phase portraits"
    out = unperturbed.fig3_03(orbits, tmp_path / "fig3_03.png", cap)
    _check_png(out, "3.3", cap)


@pytest.mark.parametrize("func,number", [
    (response.time_history_panels, "3.5"),
    (response.fft_panels, "3.6"),
    (response.phase_panels, "3.7"),
    (response.poincare_panels, "3.8"),
])
def test_dataset_panels(tmp_path, sims, func, number):
    cap = f"Figure {number} test caption, v = 0.88"
    out = func(sims, ["a = 0.02", "a = 0.046", "a = 0.084"], tmp_path / f"fig{number}.png",
               number, cap)
    _check_png(out, number, cap)


def test_dataset_panels_default_labels_and_window(tmp_path, sims):
    out = response.time_history_panels(sims * 2, None, tmp_path / "th.png", "3.11", "c",
                                       t_window=(50.0, 150.0))
    _check_png(out, "3.11", "c")
    out = response.fft_panels(sims[:2], None, tmp_path / "fft.png", "3.18", "c",
                              t_window=(20.0, None), ncols=3)
    _check_png(out, "3.18", "c")


def test_dataset_panels_label_mismatch(tmp_path, sims):
    with pytest.raises(ValueError):
        response.phase_panels(sims, ["only one"], tmp_path / "x.png", "3.7", "c")


def test_fft_rejects_nonuniform_time(tmp_path):
    ds = _sim(0.02)
    ds = ds.assign_coords(tau=("tau", np.sort(np.random.default_rng(0).uniform(0, 200, 2000)),
                               ds["tau"].attrs))
    with pytest.raises(ValueError, match="uniform"):
        response.fft_panels([ds], None, tmp_path / "x.png", "3.6", "c")
    assert os.listdir(tmp_path) == []


def test_overlay_panels(tmp_path):
    groups = [[_sim(0.02), _sim(0.021)], [_sim(0.094), _sim(0.095)]]
    cap = "Zhuravlev vs impact-map integration"
    out = response.overlay_panels(
        groups, ["a = 0.02", "a = 0.094"], ["Zhuravlev", "impact map"],
        tmp_path / "overlay.png", "A.1", cap,
        texts=[["max |Δq| = 1.2e-3", None], ["max |Δq| = 4.0e-3", "max |Δq'| = 1e-2"]])
    _check_png(out, "A.1", cap)
    out = response.overlay_panels(groups, ["g1", "g2"], ["m1", "m2"], tmp_path / "o2.png",
                                  "A.2", cap, variables=("q",), texts=["t1", "t2"],
                                  t_window=(0, 100))
    _check_png(out, "A.2", cap)
    with pytest.raises(ValueError):
        response.overlay_panels(groups, ["g1"], ["m1", "m2"], tmp_path / "o3.png", "A.3", cap)
