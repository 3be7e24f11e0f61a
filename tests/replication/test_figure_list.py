"""Tests of roll.replication.figure_list: every thesis figure of chapters 3-5 is drawn by
an entry of config/config.yaml or listed in docs/figures_not_regenerated.yaml with a
reason, never both; and the table results/tables/thesis_figures.csv made from them."""
from __future__ import annotations

import csv

import pytest
import yaml

from conftest import ROOT
from roll.pipeline import config as CFG
from roll.pipeline import report as RP
from roll.replication import figure_list as FL

REGISTRY = ROOT / RP.FIGURE_REGISTRY
CAPTIONS = ROOT / "workflow" / "report"


@pytest.fixture(scope="module")
def drawn():
    """The figure entries of the default config (the thesis study), as the rule sees them."""
    config = CFG.load(ROOT / "config" / "config.yaml")
    CFG.label_figures(config)
    return RP.drawn_figures(config, CAPTIONS)


def test_every_thesis_figure_is_drawn_or_listed_with_a_reason(drawn):
    registry = FL.load_registry(REGISTRY)
    assert registry["chapters"] == {3: 25, 4: 54, 5: 32}  # the thesis's captions 3.1-5.32
    numbers = [d["thesis"] for d in drawn]
    assert FL.coverage_problems(numbers, registry) == []
    every = FL.thesis_numbers(registry["chapters"])
    assert len(every) == 111 and every[0] == "3.1" and every[-1] == "5.32"
    assert set(numbers) | set(registry["figures"]) == set(every)
    assert not set(numbers) & set(registry["figures"])
    assert all(len(e["reason"]) > 20 for e in registry["figures"].values())
    # the figures the issue names, each decided: 4.35 drawn, the others listed
    assert "4.35" in numbers
    for n in ("3.1", "4.1", "5.12", "5.16", "5.21", "5.30", "5.31", "5.32"):
        assert n in registry["figures"], n


def test_table_rows_and_csv(drawn, tmp_path):
    out = tmp_path / "thesis_figures.csv"
    rows = FL.write_table(drawn, REGISTRY, out)
    with open(out, encoding="utf-8", newline="") as fh:
        table = list(csv.DictReader(fh))
    assert [r["thesis_figure"] for r in table] == FL.thesis_numbers({3: 25, 4: 54, 5: 32})
    assert table == [{k: str(v) for k, v in r.items()} for r in rows]
    by = {r["thesis_figure"]: r for r in table}
    assert by["3.1"]["status"] == "not regenerated" and "schematic" in by["3.1"]["reason"]
    assert by["4.35"]["status"] == "regenerated as fig4_35"
    assert by["4.35"]["caption"] == "Typical response of ship roll experiencing impact with a barrier"
    assert "eqdamp.figures.fig4_35 (kind impact_arc)" in by["4.35"]["reason"]
    assert by["3.10"]["reason"].endswith("(kind bifurcation, a sweep)")
    assert all(r["caption"] for r in table), [r["thesis_figure"] for r in table if not r["caption"]]
    assert sum(r["status"] == "not regenerated" for r in table) == 19  # 3.1, 4.1, 5.1-5.12, ...


def test_a_figure_neither_drawn_nor_listed_fails(drawn, tmp_path):
    text = yaml.safe_load(REGISTRY.read_text(encoding="utf-8"))
    text["figures"].pop("5.30")
    text["figures"]["3.5"] = {"caption": "c", "reason": "r"}
    bad = tmp_path / "registry.yaml"
    bad.write_text(yaml.safe_dump(text), encoding="utf-8")
    with pytest.raises(ValueError) as info:
        FL.write_table(drawn, bad, tmp_path / "t.csv")
    assert "Fig. 5.30: neither drawn by a config entry nor listed with a reason" in str(info.value)
    assert "Fig. 3.5: drawn by a config entry and also listed" in str(info.value)
    assert not (tmp_path / "t.csv").exists()
    registry = FL.load_registry(REGISTRY)
    assert FL.coverage_problems(["3.26"] + [d["thesis"] for d in drawn], registry) == [
        "Fig. 3.26: drawn by a config entry, but chapters {3: 25, 4: 54, 5: 32} have no such figure"]


@pytest.mark.parametrize("entry, match", [
    ({"5.33": {"caption": "c", "reason": "r"}}, "the thesis has no such figure"),
    ({"fig5": {"caption": "c", "reason": "r"}}, "not a thesis figure number"),
    ({"5.30": {"caption": "c", "reason": " "}}, r"missing \['reason'\]"),
])
def test_registry_entries_are_checked(tmp_path, entry, match):
    path = tmp_path / "r.yaml"
    path.write_text(yaml.safe_dump({"chapters": {5: 32}, "figures": entry}), encoding="utf-8")
    with pytest.raises(ValueError, match=match):
        FL.load_registry(path)


def test_short_caption():
    text = ("**Thesis Figure 5.13.** Measured time history records of the model response "
            "under motor speed N\\ :sub:`m` = 2.4 rad/s: (a) in the absence of barrier, (b) ...\n\n"
            "*Replication:* ...")
    assert FL.short_caption(text) == ("Measured time history records of the model response "
                                      "under motor speed N_m = 2.4 rad/s")
    assert FL.short_caption("**Thesis Figure 3.2.** (a) Restoring moment, and (b) Potential.") == (
        "(a) Restoring moment, and (b) Potential")
    long = FL.short_caption("**Thesis Figure 9.9.** " + "word " * 60)
    assert len(long) <= FL.CAPTION_WIDTH + 2 and long.endswith(" …")


def test_notes_mark_predictions_drawn_in_place_of_measurements(drawn, tmp_path):
    rows = {r["thesis_figure"]: r for r in FL.figure_rows(drawn, FL.load_registry(REGISTRY))}
    for n in ("5.13", "5.14", "5.15", "5.17", "5.20", "5.22", "5.25", "5.28", "5.29"):
        assert rows[n]["status"].startswith("regenerated as") and "not printed" in rows[n]["reason"], n
    assert "not printed" not in rows["5.26"]["reason"]
    registry = FL.load_registry(REGISTRY)
    registry["notes"]["3.1"] = "a note on a figure that is not drawn"
    assert FL.coverage_problems([d["thesis"] for d in drawn], registry) == [
        "Fig. 3.1: has a note but is not drawn by a config entry"]
