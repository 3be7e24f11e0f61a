"""Tests of the figures of the integrity stage (roll.plots.integrity, with the
attractor names and colours of roll.plots.attractor_legend): every kind of
the registry drawn from small datasets of roll.mapping.profiles.integrity_sweep and
roll.mapping.integrity_study, with the figure check enforced, and what each figure
says (legend entries naming the attractors, the colour of each basin cell, the
marked thresholds and Dover cliffs, the parameter value of each basin panel)."""
from __future__ import annotations

import numpy as np
import pytest
from matplotlib.colors import to_rgb
from matplotlib.legend import Legend

from roll.mapping.integrity_study import resolution_study, run_length_study
from roll.mapping.profiles import integrity_sweep
from roll.params import RollParams
from roll.plots import attractor_legend as L
from roll.plots import integrity as P
from roll.plots import style

A = [0.06, 0.1, 0.14]
SMALL = {"n": 15, "periods": 20, "settle": 20, "window": 32}


@pytest.fixture(scope="module")
def sweeps():
    """Elastic and Model 2 at nu = 0.88 over three amplitudes, elastic over nu."""
    out = [integrity_sweep(RollParams(model=m, e=e, nu=0.88, a=0.0), "a", A, **SMALL)
           for m, e in (("elastic", 1.0), ("model2", 0.8))]
    nu = integrity_sweep(RollParams(nu=0.8, a=0.08), "nu", [0.8, 0.88, 0.96], **SMALL)
    return out, nu


@pytest.fixture(scope="module")
def studies():
    p = RollParams(nu=0.88, a=0.1)
    rl = run_length_study(p, [0.1, 0.13], 15, [20, 40], 20, window=32)
    rs = resolution_study(p, [0.1, 0.13], [11, 15], 20, 20, window=32)
    return rl, rs


@pytest.fixture
def drawn(monkeypatch):
    """Figures saved by roll.plots.style.save, as {legend, titles, figure facts},
    before they are closed; the figure check is enforced (ROLL_FIGURE_CHECK=1: save
    raises on any problem of roll.plots.quality)."""
    monkeypatch.setenv(style.CHECK_ENV, "1")
    seen = []
    real = style.save

    def save(fig, path, thesis_figure, caption):
        seen.append({
            "legend": [t.get_text() for leg in fig.findobj(Legend) for t in leg.get_texts()],
            "titles": [ax.get_title() for ax in fig.get_axes()],
            "suptitle": fig.get_suptitle(),
            "images": [im.get_array().copy() for ax in fig.get_axes() for im in ax.get_images()],
            "markers": [(ln.get_marker(), np.asarray(ln.get_xdata(), float).tolist(),
                         np.asarray(ln.get_ydata(), float).tolist())
                        for ax in fig.get_axes() for ln in ax.get_lines()],
        })
        return real(fig, path, thesis_figure, caption)

    monkeypatch.setattr(style, "save", save)
    return seen


def _flat(text):
    return style.thesis_text(text).replace("\n", " ")


def _png(path, thesis):
    from PIL import Image

    with Image.open(path) as img:
        assert img.info["Title"] == f"Fig. {thesis}" and img.info["Description"] == "caption"
        assert img.size[0] == pytest.approx(style.FIG_WIDTH_IN * style.DPI, abs=2)


def test_registry_matches_the_pipeline_kinds():
    from roll.pipeline.integrity import KINDS

    assert set(P.FIGURES) == set(KINDS)


def test_attractor_colour_is_one_colour_per_id():
    colours = [L.attractor_colour(g) for g in range(1, len(L.PALETTE) + 1)]
    assert len(set(colours)) == len(L.PALETTE)
    assert L.attractor_colour(3) == L.attractor_colour(3 + len(L.PALETTE))
    assert L.attractor_colour(-1) == "white" and L.attractor_colour(-2) == L.OUTSIDE_FACE
    assert "white" not in colours and L.OUTSIDE_FACE not in colours


def test_events_are_parsed():
    text = ("birth of 1 at a = 0.06 (chaotic (λ = 0.195/period)); merge of 1 into 3 at a = 0.1 "
            "(chaotic); death of 12 at nu = 1.25 (period-3, 0.666667 impacts/period)")
    assert L.parse_events(text) == [
        {"kind": "birth", "attractor": 1, "into": -1, "value": 0.06},
        {"kind": "merge", "attractor": 1, "into": 3, "value": 0.1},
        {"kind": "death", "attractor": 12, "into": -1, "value": 1.25}]


def test_attractor_text_reads_the_largest_share(sweeps):
    ds = sweeps[0][0].copy(deep=True)
    codes = {v: k for k, v in L.kind_names(ds).items()}
    g = 1
    j = list(ds["attractor_id"].values).index(g)
    ds["attractor_kind"][:, j] = codes["periodic"]
    ds["attractor_period"][:, j] = [1, 2, 2]
    ds["attractor_impacts_per_period"][:, j] = [2.0, 0.5, 0.5]
    ds["attractor_fraction"][:, j] = [0.1, 0.6, 0.3]
    # the states along the branch, in order
    assert L.attractor_text(ds, g) == ("1: period-1, 2 impacts/period \u2192 "
                                       "period-2, 1 impact/2 periods")
    ds["attractor_period"][:, j] = 2
    assert L.attractor_text(ds, g) == "1: period-2, 1 impact/2 periods"
    ds["attractor_kind"][:, j] = codes["chaotic"]
    ds["attractor_lyapunov"][:, j] = [0.1, 0.31, 0.2]
    ds["attractor_impacts_per_period"][:, j] = [0.2, 0.25, 0.3]
    # one state: read where the share is largest (a = 0.1); wrapped outside math only
    text = L.attractor_text(ds, g, width=12)
    assert text.replace("\n", " ") == "1: chaotic, $\\lambda = 0.31$, 0.25 impacts/period"
    assert "$\\lambda = 0.31$" in text.split("\n")[1]
    assert L.model_name(sweeps[0][1], with_e=True) == "Model 2 ($e = 0.8$)"
    assert L.model_name(sweeps[0][0]) == "elastic"


def test_profile_marks_thresholds_and_dover_cliffs(sweeps, drawn, tmp_path):
    profs = [ds.copy() for ds in sweeps[0]]
    profs[0]["dover_cliff"][:] = [0.1, np.nan]  # a known cliff, one radius only
    profs[1] = profs[1].drop_vars("dover_cliff")  # not in the dataset: none drawn
    thresholds = {"elastic": {"onset": 0.08, "full": 0.12}, "model2": {"onset": float("nan")}}
    out = P.FIGURES["profile"](profs, {"kind": "profile", "nu": 0.88}, tmp_path / "p.png",
                               "x", "caption", thresholds)
    _png(out, "x")
    fig = drawn[-1]
    for label in ("elastic ($e = 1$)", "Model 2 ($e = 0.8$)", "(a) GIM",
                  "(a) IIM, opening radius $r = 0.02$", "(a) IIM, opening radius $r = 0.05$",
                  "erosion onset (thesis)", "full erosion (thesis)", "Dover cliff of IIM"):
        assert label in fig["legend"]
    triangles = sorted(x[0] for m, x, _ in fig["markers"] if m == "v")
    assert triangles == [0.08, 0.12]  # model 2's NaN onset is not marked
    diamonds = [(x[0], y[0]) for m, x, y in fig["markers"] if m == "D"]
    iim = profs[0]["iim"].values[:, 0]
    assert diamonds == [(0.1, pytest.approx(np.interp(0.1, A, iim)))]
    assert "$\\nu = 0.88$" in fig["titles"][0]


def test_shares_stack_every_attractor(sweeps, drawn, tmp_path):
    profs = sweeps[0]
    out = P.FIGURES["shares"](profs, {"kind": "shares", "nu": 0.88}, tmp_path / "s.png", "x",
                              "caption")
    _png(out, "x")
    fig = drawn[-1]
    for ds in profs:
        frac = ds["attractor_fraction"]
        big = [int(g) for g in ds["attractor_id"].values
               if float(frac.sel(attractor_id=g).max()) >= 0.01]
        assert big, "the sweep has attractors"
        for g in big:
            assert _flat(L.attractor_text(ds, g)) in [_flat(t) for t in fig["legend"]]
        # the shares and the capsize share fill the unit interval
        np.testing.assert_allclose(frac.sum("attractor_id") + (1 - ds["gim"]), 1.0, atol=1e-12)
    assert fig["legend"].count("capsize (1 \u2212 GIM)") == 1  # one legend below the panels


def test_continuation_names_each_bounded_attractor(sweeps, drawn, tmp_path):
    profs, nu = sweeps
    P.FIGURES["continuation"](profs, {"kind": "continuation", "nu": 0.88}, tmp_path / "c.png",
                              "x", "caption")
    out = P.FIGURES["continuation"]([nu], {"kind": "continuation", "case": "c"},
                                    tmp_path / "cn.png", "x", "caption")
    _png(out, "x")
    for fig, datasets in zip(drawn, (profs, [nu])):
        for ds in datasets:
            codes = [k for k, v in L.kind_names(ds).items() if v in ("periodic", "chaotic")]
            bounded = [int(g) for j, g in enumerate(ds["attractor_id"].values)
                       if np.isin(ds["attractor_kind"].values[:, j], codes).any()]
            assert bounded
            for g in bounded:
                assert _flat(L.attractor_text(ds, g)) in [_flat(t) for t in fig["legend"]]
    assert "$a = 0.08$" in drawn[-1]["titles"][0]


def test_basins_colour_each_cell_by_its_attractor(sweeps, drawn, tmp_path):
    ds = sweeps[0][0]
    out = P.FIGURES["basins"]([ds], {"kind": "basins", "nu": 0.88, "a": [0.07, 0.14]},
                              tmp_path / "b.png", "x", "caption")
    _png(out, "x")
    fig = drawn[-1]
    # nearest values on the axis: 0.07 -> 0.06; S_f at the horizon in the title
    for title, k in zip(fig["titles"], (0, 2)):
        assert f"$a = {A[k]:g}$" in title
        assert f"$S_f = {float(ds['sf_horizon'][k]):.3f}$" in title
    assert fig["suptitle"] == "elastic ($e = 1$), $\\nu = 0.88$"
    for img, k in zip(fig["images"], (0, 2)):
        lab = ds["attractor"].values[k].T  # drawn (dz0, z0)
        for value in np.unique(lab):
            want = to_rgb(L.attractor_colour(int(value)))
            np.testing.assert_allclose(img[lab == value][:, :3], np.broadcast_to(want, (
                int((lab == value).sum()), 3)))
        for g in np.unique(lab[lab >= 1]):
            assert _flat(L.attractor_text(ds, int(g))) in [_flat(t) for t in fig["legend"]]
    assert {"capsized", "outside the grazing orbit"} <= set(fig["legend"])


def test_run_length_and_resolution_figures(studies, drawn, tmp_path):
    rl, rs = studies
    _png(P.FIGURES["run_length"]([rl], {"kind": "run_length"}, tmp_path / "r.png", "x",
                                 "caption"), "x")
    _png(P.FIGURES["resolution"]([rs], {"kind": "resolution"}, tmp_path / "n.png", "x",
                                 "caption"), "x")
    run, res = drawn
    assert len(run["legend"]) == 2
    for label, a in zip(run["legend"], (0.1, 0.13)):
        assert label.startswith(f"$a = {a:g}$. $N = 20$: ") and "\n$N = 40$: " in label
        assert "λ" not in label  # written as math text
    # the S_f plotted is the dataset's, one line per a
    sf = [y for m, x, y in run["markers"] if m == "o" and x == [20, 40]]
    np.testing.assert_allclose(sf[0], rl["sf_horizon"].values[0])
    assert "IIM, opening radius $r = 0.05$" in res["legend"] and "$a = 0.13$" in res["legend"]
