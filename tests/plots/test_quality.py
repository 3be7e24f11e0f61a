"""Tests of roll.plots.quality (the figure check) and its hook in roll.plots.style.save.

Hand-made figures that must pass and must fail each rule, the save hook
(ROLL_FIGURE_CHECK=1 refuses a failing figure, otherwise a warning in the log),
and regressions drawn the way the workflow drew Figs. 3.5 and 4.31 at 685e7b6.
The workflow's smoke run (tests/conftest.py, fixture smoke_run) runs with
ROLL_FIGURE_CHECK=1, so every figure of the smoke config is checked in CI.
"""
from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from roll.plots import basins, response, style
from roll.plots.quality import FigureCheckError, check_figure


def _fig(n=1, **kw):
    return style.panel_grid(n, **kw)


def _labelled(ax, x="$x$ (1)", y="$y$ (1)"):
    ax.set_xlabel(x)
    ax.set_ylabel(y)


def _clean_figure():
    fig, (ax,) = _fig(1, ncols=1)
    x = np.linspace(0.0, 1.0, 200)
    ax.plot(x, np.sin(2 * np.pi * x), label=r"$\sin 2\pi x$")
    ax.set_ylim(-1.0, 2.5)
    ax.legend(loc="upper right")
    ax.set_title(r"$\nu = 0.88$, $a = 0.1$, Model 1")
    _labelled(ax)
    return fig


def test_a_clean_figure_passes():
    assert check_figure(_clean_figure()) == []


def test_text_off_the_canvas_fails():
    fig, axes = _fig(2)
    for ax in axes:
        ax.plot([0, 1], [0, 1])
        _labelled(ax)
    axes[1].set_title("shown: period-3, 2 impacts per cycle, and a much longer note")
    fig.text(0.5, -0.02, "footer below the canvas", ha="center", va="top")
    problems = check_figure(fig)
    assert any("shown: period-3" in p and "past the right edge" in p for p in problems), problems
    assert any("footer below" in p and "past the bottom edge" in p for p in problems), problems


def test_legend_over_points_fails_and_beside_them_passes():
    fig, (ax,) = _fig(1, ncols=1)
    x = np.linspace(0.0, 1.0, 21)
    ax.plot(x, 0.5 + 0 * x, "o", label="points")
    ax.set_ylim(0, 1)
    _labelled(ax)
    ax.legend(loc="center")
    problems = check_figure(fig)
    assert any(p.startswith("legend 'points' lies over") and "data points" in p
               for p in problems), problems
    ax.legend(loc="upper right")  # above the row of points: passes
    assert check_figure(fig) == []


def test_a_curve_through_a_legend_between_vertices_fails():
    fig, (ax,) = _fig(1, ncols=1)
    ax.plot([0.0, 1.0], [0.0, 1.0], label="two vertices only")
    _labelled(ax)
    ax.legend(loc="center")
    assert any("line segments" in p for p in check_figure(fig))


def test_reference_lines_and_shading_are_not_data():
    fig, (ax,) = _fig(1, ncols=1)
    ax.plot([0.0, 1.0], [0.0, 0.1], label="data")
    ax.axhline(0.5, color="0.5", label="reference")
    ax.axvspan(0.3, 0.7, color="0.9", label="band")
    ax.set_ylim(0, 1)
    _labelled(ax)
    ax.legend(loc="center")
    assert check_figure(fig) == []


def test_text_box_over_an_image_fails():
    fig, (ax,) = _fig(1, ncols=1)
    ax.imshow(np.eye(8), aspect="auto")
    _labelled(ax)
    style.corner_text(ax, "$S_f$ = 0.42", "lower")
    problems = check_figure(fig)
    assert any("text box '$S_f$ = 0.42' lies over a colour map" in p for p in problems), problems


def test_scatter_and_error_bars_are_data():
    fig, axes = _fig(2)
    axes[0].scatter([0.5], [0.5])
    axes[1].errorbar([0.5], [0.1], yerr=[0.05], linestyle="none")
    axes[1].errorbar([0.5], [0.5], yerr=[0.4], linestyle="none", marker="none")
    for ax in axes:
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        _labelled(ax)
        ax.text(0.5, 0.5, "box", transform=ax.transAxes, ha="center", va="center",
                bbox={"facecolor": "white"})
    problems = check_figure(fig)
    assert any("axes 1" in p and "1 data points" in p for p in problems), problems
    assert any("axes 2" in p and "line segments" in p for p in problems), problems


def test_offset_axis_fails():
    fig, (ax,) = _fig(1, ncols=1)
    ax.plot([0.0, 1.0], 0.08042099483 + np.array([0.0, 1e-13]), "o")
    _labelled(ax)
    problems = check_figure(fig)
    assert any(p.startswith("y axis of axes 1 uses an offset") for p in problems), problems
    ax.set_ylim(0.07, 0.09)
    assert check_figure(fig) == []


def test_unlabelled_axis_fails_unless_a_shared_neighbour_carries_the_label():
    fig = _fig(1, ncols=1)[0]
    fig.clear()
    top, bottom = fig.subplots(2, 1, sharex=True)
    for ax in (top, bottom):
        ax.plot([0, 1], [0, 1])
        ax.set_ylabel("$y$ (1)")
    bottom.set_xlabel("$x$ (1)")
    assert check_figure(fig) == []
    top.set_ylabel("")
    assert check_figure(fig) == ["axes 1 has no y label"]


def test_colour_bar_needs_its_label():
    fig, (ax,) = _fig(1, ncols=1)
    im = ax.pcolormesh(np.arange(4), np.arange(3), np.ones((2, 3)))
    _labelled(ax)
    cb = fig.colorbar(im, ax=ax)
    assert check_figure(fig) == ["colour bar has no label"]
    cb.set_label("error (%)")
    assert check_figure(fig) == []


def test_lone_panel_tag_code_ids_and_plain_symbols_fail():
    fig, (ax,) = _fig(1, ncols=1)
    ax.plot([0, 1], [0, 1], label="model2, e = 0.7")
    _labelled(ax)
    ax.set_title("nu = 0.88, S_f curve")
    style.panel_label(ax, 0)
    ax.legend(loc="lower right")
    problems = check_figure(fig)
    for want in ("single-panel figure carries the panel tag '(a)'",
                 "shows the code id 'model2'", "writes 'e' in plain text",
                 "writes the symbol 'nu' in plain text", "writes the symbol 'S_f' in plain text"):
        assert any(want in p for p in problems), (want, problems)


def test_the_check_leaves_the_figure_dpi_alone():
    fig = _clean_figure()
    before = fig.dpi
    check_figure(fig, dpi=300)
    assert fig.dpi == before


# --------------------------------------------------------------------------- #
# The hook in style.save
# --------------------------------------------------------------------------- #
def _failing_figure():
    fig, (ax,) = _fig(1, ncols=1)
    ax.plot([0, 1], [0, 1])
    return fig  # no axis labels


def test_save_refuses_a_failing_figure_when_checking(tmp_path, monkeypatch):
    monkeypatch.setenv(style.CHECK_ENV, "1")
    out = tmp_path / "bad.png"
    with pytest.raises(FigureCheckError) as err:
        style.save(_failing_figure(), out, "9.9", "caption")
    assert str(err.value) == f"{out}: axes 1 has no x or y label"
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_save_warns_and_writes_otherwise(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv(style.CHECK_ENV, raising=False)
    out = tmp_path / "bad.png"
    fig = _failing_figure()
    style.save(fig, out, "9.9", "caption")
    assert out.is_file()
    assert f"figure check warning: {out}: axes 1 has no x or y label" in capsys.readouterr().err
    assert fig.axes == []  # closed


def test_save_reports_a_passing_figure(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv(style.CHECK_ENV, "1")
    out = tmp_path / "good.png"
    style.save(_clean_figure(), out, "9.9", "caption")
    assert out.is_file()
    assert f"figure check passed: {out}" in capsys.readouterr().err


# --------------------------------------------------------------------------- #
# Regressions: Figs. 3.5 and 4.31 as the workflow drew them at 685e7b6
# --------------------------------------------------------------------------- #
def _run(a, n=4000, dt=0.05, nu=0.88, qi=0.4):
    tau = np.arange(n) * dt
    q = np.minimum(0.3 * np.sin(nu * tau) + 0.1 * np.sin(nu * tau / 3), qi)
    return xr.Dataset({"q": ("tau", q), "dq": ("tau", np.gradient(q, dt)),
                       "q_strobe": ("period", q[::143]), "dq_strobe": ("period", q[::143]),
                       "capsized": ((), np.int8(0)), "n_impacts": ((), np.int64(2))},
                      coords={"tau": tau}, attrs={"model": "elastic", "nu": nu, "a": a,
                                                  "qi": qi, "e": 1.0})


#: Panel titles of the smoke run's Fig. 3.5 (roll.pipeline.responses.panel_titles).
TITLES_3_5 = [
    "$a = 0.1$,  IC search\nperiod-3 not found (48 ICs); shown: period-3, 2 impacts per cycle",
    "$a = 0.1$,  $(z_0, z_0') = (0.15, 0)$",
    "$a = 0.115$,  $(z_0, z_0') = (0.15, 0)$",
    "$a = 0.12$,  IC search\nperiod-4, 3 impacts per cycle",
]


def test_fig3_05_titles_fit(tmp_path, monkeypatch):
    monkeypatch.setenv(style.CHECK_ENV, "1")
    response.time_history_panels([_run(a) for a in (0.1, 0.1, 0.115, 0.12)], TITLES_3_5,
                                 tmp_path / "fig3_05.png", "3.5", "caption")


def test_fig4_31_legend_stays_off_the_boundaries(tmp_path, monkeypatch):
    monkeypatch.setenv(style.CHECK_ENV, "1")
    nu = np.linspace(0.7, 1.0, 7)
    a = np.linspace(0.0, 0.3, 16)
    models = [dict(label=label, nu=nu, onset=0.05 + 0.1 * (nu - 0.7) + k * 0.01,
                   full=0.2 + 0.2 * (nu - 0.7) + k * 0.01, a=a,
                   sf=np.clip(1 - a[None, :] / (0.2 + 0 * nu[:, None]), 0, 1))
              for k, label in enumerate(("Model 1", "Model 2"))]
    basins.boundary_figure(models, tmp_path / "fig4_31.png", "4.31", "caption")


def test_title_over_the_panel_tag_fails():
    fig, axes = _fig(4, ncols=4)
    for i, ax in enumerate(axes):
        ax.plot([0, 1], [0, 1])
        _labelled(ax)
        ax.set_title(r"$\nu = 0.92$, $S_f = 0.934$")
        style.panel_label(ax, i)
    problems = check_figure(fig)
    assert any("overlaps the text '(a)'" in p for p in problems), problems
    for i, ax in enumerate(axes):  # the shared loop puts the tag into a title that fills the panel
        for t in list(ax.texts):
            t.remove()
        style.title_panel(ax, r"$\nu = 0.92$, $S_f = 0.934$", i, 4)
    assert check_figure(fig) == []
