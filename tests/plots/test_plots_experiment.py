"""Smoke tests of the chapter-5 figures (roll.plots.experiment): every figure kind of
the shipped config drawn through ``draw_figure`` from short prediction runs."""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from roll.experiment.study import excitation_sensitivity, free_decay_records, predict_responses
from roll.pipeline.experiment import figure_responses, reading_labels, reading_model, reading_names
from roll.plots.experiment import draw_figure

CFG = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())["experiment"]
SHORT = dict(periods=24, transient=12, steps_per_period=64)


@pytest.fixture(scope="module")
def data():
    runs = {(m, law, r): predict_responses(reading_model(CFG, r), CFG["excitation"], m, 0.3,
                                           CFG["barriers_deg"], law, **SHORT, reading=r)
            for r in reading_names(CFG)
            for m in sorted({float(x) for x in CFG["motor_speeds"]}) for law in ("constant", "velocity")}
    sens = excitation_sensitivity(CFG["model"], CFG["excitation"], 2.4, 0.3, CFG["barriers_deg"],
                                  [0.5, 1.0], **SHORT)
    decay = free_decay_records(CFG["model"], 10.0, 4.0, 0.005)
    return runs, sens, decay


@pytest.mark.parametrize("fig", sorted(CFG["figures"]))
def test_every_figure_kind_draws(fig, data, tmp_path):
    from PIL import Image

    runs, sens, decay = data
    entry = CFG["figures"][fig]
    inputs = {"responses": [runs[key] for key in figure_responses(entry)],
              "sensitivity": [sens] if entry["kind"] == "reduction" else [],
              "free_decay": [decay] if entry["kind"] == "free_decay" else []}
    settings = {**{k: CFG[k] for k in ("model", "morlet")}, "reading_labels": reading_labels(CFG)}
    out = draw_figure(entry, inputs, settings, tmp_path / f"{fig}.png", "caption")
    with Image.open(out) as img:
        assert img.info["Title"] == f"Fig. {entry['thesis']}"
