"""Tests of the figures of the eqdamp study (roll.plots.eqdamp) drawn through the
config layer's plotting calls (roll.pipeline.eqdamp.figure_call) and the registry
roll.plots.eqdamp.FIGURES."""
from __future__ import annotations

import pytest

from roll.eqdamp.study import compare_run, error_surface
from roll.params import Numerics
from roll.pipeline import eqdamp as P
from roll.plots import eqdamp as plots


@pytest.fixture(scope="module")
def run_e05():
    return compare_run(-0.2, 1.2, 0.08, 0.5, periods=300, transient=200, n_per_period=16,
                       numerics=Numerics(64))


def _entry():
    return {"kind": "overlay", "thesis": "4.40", "run": "r1", "history_window": "start",
            "phase_window": "end"}


def test_registry_draws_every_config_kind():
    assert set(plots.FIGURES) == set(P.FIGURE_KINDS)


def test_figures_write_pngs(run_e05, tmp_path):
    from PIL import Image

    args, kw = P.figure_call(_entry(), [run_e05], 10)
    assert kw["phase_window"] == (290.0, 300.0)
    out = plots.FIGURES["overlay"](*args, tmp_path / "fig4_40.png", "4.40", "caption", **kw)
    with Image.open(out) as img:
        assert img.info["Title"] == "Fig. 4.40" and img.info["Description"] == "caption"
    for kind in ("history", "energy"):
        e2 = {"kind": kind, "thesis": "4.41", "run": "r1", "windows": ["start", "end"]}
        args, kw = P.figure_call(e2, [run_e05], 10)
        assert plots.FIGURES[kind] is plots.history_figure
        assert args[1] == ("q" if kind == "history" else "energy")
        plots.FIGURES[kind](*args, tmp_path / f"{kind}.png", "4.41", "caption", **kw)
    surface = error_surface(qi=[-0.2], a=[0.08], nu=[1.0, 1.1, 1.2], e=[0.98, 0.99, 1.0],
                            periods=20, transient=10, n_per_period=8, numerics=Numerics(64))
    for kind in ("surface", "contour"):
        e3 = {"kind": kind, "thesis": "4.48", "qi": -0.2, "error": "rms", "window": "whole",
              "readings": ["pi", "2pi"]}
        args, kw = P.figure_call(e3, [surface], 10, ["wide"])
        out = plots.FIGURES[kind](*args, tmp_path / f"{kind}.png", "4.48", "caption", **kw)
        with Image.open(out) as img:
            assert img.info["Title"] == "Fig. 4.48"


def test_figure_call_rejects_an_unknown_kind(run_e05):
    from roll.params import ParameterError

    with pytest.raises(ParameterError) as info:
        P.figure_call({"kind": "spiral"}, [run_e05], 10)
    assert info.value.key == "kind"


def test_impact_arc_figure_passes_the_figure_check(tmp_path, monkeypatch):
    """Fig. 4.35 (kind impact_arc) from its dataset, through figure_call, with the
    automated figure check enforced (ROLL_FIGURE_CHECK=1)."""
    from PIL import Image

    from roll.eqdamp.theory import impact_response

    monkeypatch.setenv("ROLL_FIGURE_CHECK", "1")
    for e in (1.0, 0.8):
        entry = {"kind": "impact_arc", "thesis": "4.35", "eps": -0.4, "e": e, "arcs": 3}
        args, kw = P.figure_call(entry, [impact_response(-0.4, e=e)], 10)
        assert kw == {}
        out = plots.FIGURES["impact_arc"](*args, tmp_path / f"fig4_35_{e}.png", "4.35", "caption")
        with Image.open(out) as img:
            assert img.info["Title"] == "Fig. 4.35"
