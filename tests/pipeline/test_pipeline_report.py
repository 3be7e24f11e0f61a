"""Where every output sits in the report (roll.pipeline.report)."""
from pathlib import Path

import pytest
import yaml

from roll.pipeline import report as RP
from roll.pipeline.config import figure_entries

ROOT = Path(__file__).resolve().parents[2]


def thesis_config():
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text(encoding="utf-8"))


@pytest.mark.parametrize("thesis, section", [
    ("3.2", "3.3 Unperturbed ship dynamics"),
    ("3.10", "3.4.1.1 Elastic impact, excitation amplitude, ν = 0.88"),
    ("3.23", "3.4.1.4 Stability fraction"),
    ("4.16", "4.2 Model 1 (constraint-eliminating coordinate)"),
    ("4.24", "4.3 Model 2 (non-smooth coordinate-velocity transformation)"),
    ("4.33", "4.4 Runge-Kutta solution and validation"),
    ("4.54", "4.5.3 Equivalent damping under other dynamic conditions"),
    ("5.29", "5.5 Experiment and analytical model compared"),
    ("6.1", "Chapter 6"),
])
def test_thesis_section(thesis, section):
    assert RP.thesis_section(thesis) == section


def test_sections_cover_chapters_3_to_5_without_overlap():
    for chapter, last in ((3, 25), (4, 54), (5, 32)):
        spans = sorted((a, b) for c, a, b, _ in RP.SECTIONS if c == chapter)
        assert spans[0][0] == 1 and spans[-1][1] == last
        assert all(b + 1 == a2 for (_, b), (a2, _) in zip(spans, spans[1:])), spans


def test_every_thesis_figure_has_a_section_and_its_chapter():
    config = thesis_config()
    names = [name for _, name, _ in figure_entries(config)]
    assert len(names) > 80
    beyond = [n for s, n, _ in figure_entries(config) if s == "integrity.figures"]
    seas = [n for s, n, _ in figure_entries(config) if s == "random_seas.figures"]
    assert len(beyond) == 19 and len(seas) == 8
    for name in names:
        sub = RP.figure_subcategory(config, name)
        chapter = RP.figure_category(config, name)
        if name in beyond:  # labels "I.<k>": the figures beyond the thesis (issue 18)
            assert (chapter, sub) == RP.BEYOND, name
            continue
        if name in seas:  # labels "R.<k>": random seas and ice (issue 20)
            assert (chapter, sub) == RP.RANDOM_SEAS, name
            continue
        assert not sub.startswith("Chapter") and chapter == f"Chapter {sub[0]}", (name, sub)
    assert RP.figure_labels(config, "fig3_05") == {"figure": "fig3_05 (Fig. 3.5)"}
    assert RP.figure_labels(config, "integrity_run_length") == {
        "figure": "integrity_run_length (Fig. I.11)"}


def test_a_study_files_its_figures_under_its_name():
    config = {"study": "example_ship", "figures": {"basin_a": {"kind": "basins", "thesis": "basin_a"}},
              "bifurcation": {"diagrams": {"bif_nu": {"thesis": "bif_nu"}}}}
    assert RP.figure_category(config, "basin_a") == "example_ship"
    assert RP.figure_subcategory(config, "basin_a") == "basins"
    assert RP.figure_subcategory(config, "bif_nu") == "bifurcation"
    assert RP.figure_labels(config, "basin_a") == {"figure": "basin_a"}
    assert RP.table_category(config) == "example_ship"
    assert RP.table_subcategory(config, "regimes") == "Tables"


def test_tables():
    targets = ["results/figures/fig3_05.png", "results/tables/regimes.csv",
               "results/sims/x.nc", "results/tables/basin_thresholds.csv"]
    assert RP.table_targets(targets) == ["results/tables/regimes.html",
                                         "results/tables/basin_thresholds.html"]
    config = thesis_config()
    assert RP.table_category(config) == "Tables"
    assert RP.table_subcategory(config, "eqdamp_quoted_errors").startswith("4.5")
    captions = ROOT / "workflow" / "report"
    for table, (caption, _) in RP.TABLES.items():
        assert (captions / f"{caption}.rst").is_file(), table
        assert RP.table_caption(captions, table).startswith("**"), table
    assert "results/tables/new.csv" in RP.table_caption(captions, "new")
