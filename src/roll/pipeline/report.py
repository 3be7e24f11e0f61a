"""Stage report: where every output sits in the Snakemake report (category,
subcategory, label), and the HTML tables the report shows inline.

The thesis study files its figures by thesis chapter (the category, e.g.
"Chapter 3") and by the thesis section whose text discusses them (the
subcategory, :data:`SECTIONS`, e.g. "4.3 Model 2 (non-smooth transformation)").
A study of one's own files its figures under its own name, one subcategory per
figure kind.  Every CSV table of ``results/tables/`` is shown as an HTML table
(:func:`table_targets`: ``results/tables/<name>.html``, written by rule
``html_table`` with :func:`roll.replication.html.write_csv_html`) under "Tables" (a study's:
under its name, subcategory "Tables"), with its caption file
``workflow/report/<caption>.rst`` (:data:`TABLES`).  The thesis study's table of
every thesis figure of chapters 3-5 (:data:`FIGURE_TABLE`, rule ``figure_list``) is
made from the config's figure entries (:func:`drawn_figures`) and the registry
:data:`FIGURE_REGISTRY` of those not regenerated.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from roll.pipeline.common import is_thesis, study_of, thesis_chapter
from roll.pipeline.config import figure_entries

#: (chapter, first figure, last figure, subcategory): the thesis section whose text
#: discusses each figure (chapters 3-5; a figure's first mention in its section).
SECTIONS = (
    (3, 1, 1, "3.2 Elastic impact loading"),
    (3, 2, 4, "3.3 Unperturbed ship dynamics"),
    (3, 5, 10, "3.4.1.1 Elastic impact, excitation amplitude, ν = 0.88"),
    (3, 11, 16, "3.4.1.2 Elastic impact, excitation amplitude, ν = 0.94"),
    (3, 17, 22, "3.4.1.3 Elastic impact, excitation amplitude, ν = 1.2"),
    (3, 23, 23, "3.4.1.4 Stability fraction"),
    (3, 24, 25, "3.4.2 Excitation frequency as control parameter"),
    (4, 1, 16, "4.2 Model 1 (constraint-eliminating coordinate)"),
    (4, 17, 31, "4.3 Model 2 (non-smooth coordinate-velocity transformation)"),
    (4, 32, 34, "4.4 Runge-Kutta solution and validation"),
    (4, 35, 40, "4.5.1-4.5.2 Equivalent viscous damping"),
    (4, 41, 54, "4.5.3 Equivalent damping under other dynamic conditions"),
    (5, 1, 11, "5.2-5.3 Ship model and experimental set-up"),
    (5, 12, 26, "5.4 Experimental results"),
    (5, 27, 32, "5.5 Experiment and analytical model compared"),
)

#: Table name (results/tables/<name>.csv) -> (caption file stem, subcategory).
TABLES = {
    "basin_thresholds": ("basin_thresholds", "3.4.1, 4.2.2, 4.3.2 Erosion thresholds"),
    "panel_search": ("panel_search", "3.4.1 Regime searches of the response panels"),
    "regimes": ("regimes", "3.4.1, 4.2.2, 4.3.2 Regimes named in the text"),
    "integrity": ("integrity_table", "Beyond the thesis: attractors and dynamical integrity"),
    "eqdamp_quoted_errors": ("eqdamp_table", "4.5.3 Equivalent viscous damping"),
    "experiment_identification": ("experiment_identification", "5.5 Experiment"),
    "experiment_predictions": ("experiment_predictions", "5.5 Experiment"),
    "experiment_sensitivity": ("experiment_sensitivity", "5.5 Experiment"),
    "thesis_figures": ("thesis_figures", "Thesis figures of chapters 3-5"),
}

#: The registry of the thesis figures roll does not regenerate (relative to the repository).
FIGURE_REGISTRY = "docs/figures_not_regenerated.yaml"
#: The table of every thesis figure of chapters 3-5: drawn by which figure, or why not.
FIGURE_TABLE = "results/tables/thesis_figures.csv"

#: Report category and subcategory of the figures beyond the thesis (labels "I.<k>",
#: the integrity stage).
BEYOND = ("Beyond the thesis", "Attractors and dynamical integrity (issue 18)")
#: The same for the random-seas stage (labels "R.<k>", config random_seas.figures).
RANDOM_SEAS = ("Beyond the thesis", "Random seas and ice loads (issue 20)")
#: Label prefix -> (category, subcategory) of the figures beyond the thesis.
BEYOND_LABELS = {"I.": BEYOND, "R.": RANDOM_SEAS}

#: Where rule html_table writes the HTML table of results/tables/<name>.csv.
TABLE_HTML = "results/tables/{table}.html"


def thesis_section(thesis: str) -> str:
    """Report subcategory of a thesis figure number: the section that discusses it
    (``"4.24" -> "4.3 Model 2 (...)"``); a number outside :data:`SECTIONS`: its
    chapter (``"Chapter 6"``)."""
    chapter, _, number = str(thesis).partition(".")
    try:
        ch, n = int(chapter), int("".join(c for c in number if c.isdigit()) or -1)
    except ValueError:
        return thesis_chapter(thesis)
    for c, first, last, label in SECTIONS:
        if c == ch and first <= n <= last:
            return label
    return thesis_chapter(thesis)


def _beyond(label) -> tuple[str, str] | None:
    """(category, subcategory) of a figure beyond the thesis ("I.<k>", "R.<k>"), or None."""
    return next((v for k, v in BEYOND_LABELS.items() if str(label).startswith(k)), None)


def _entry(config: Mapping, name: str) -> tuple[str, Mapping]:
    for section, fig, entry in figure_entries(config):
        if fig == name:
            return section, entry
    raise KeyError(f"no figure {name!r} in the config")


def figure_category(config: Mapping, name: str) -> str:
    """Report category of figure ``name``: the thesis chapter (``"Chapter 3"``), or
    a study's name."""
    if not is_thesis(config):
        return study_of(config)
    label = _entry(config, name)[1]["thesis"]
    beyond = _beyond(label)
    return beyond[0] if beyond else thesis_chapter(label)


def figure_subcategory(config: Mapping, name: str) -> str:
    """Report subcategory of figure ``name``: its thesis section
    (:func:`thesis_section`), or, in a study, its kind (``"basins"``)."""
    section, entry = _entry(config, name)
    if is_thesis(config):
        beyond = _beyond(entry["thesis"])
        return beyond[1] if beyond else thesis_section(entry["thesis"])
    return str(entry.get("kind") or section.split(".")[0]).replace("_", " ")


def figure_labels(config: Mapping, name: str) -> dict:
    """The gallery label of figure ``name``: ``{"figure": "fig3_05 (Fig. 3.5)"}``
    (one label: the report sorts by it, and the ids sort in thesis order; a study's
    figure: its id)."""
    thesis = _entry(config, name)[1].get("thesis", name)
    return {"figure": f"{name} (Fig. {thesis})" if is_thesis(config) else str(name)}


def drawn_figures(config: Mapping, caption_dir) -> list[dict]:
    """Every thesis figure entry of the config (not the figures beyond the thesis,
    labelled "I.<k>") as the plain mapping that
    :func:`roll.replication.figure_list.figure_rows` reads: ``figure`` (id),
    ``thesis`` (number), ``section`` (config section), ``kind`` (a bifurcation
    diagram: "bifurcation, <sweep> sweep") and ``caption`` (its caption file's text,
    "" without one)."""
    out = []
    for section, name, entry in figure_entries(config):
        if _beyond(entry.get("thesis", "")):
            continue  # beyond the thesis (integrity, random seas): not a thesis figure
        path = Path(caption_dir) / f"{name}.rst"
        kind = entry.get("kind") or (f"bifurcation, {entry['sweep']} sweep" if "sweep" in entry
                                     else "figure")
        out.append({"figure": str(name), "thesis": str(entry.get("thesis", name)),
                    "section": section, "kind": str(kind),
                    "caption": path.read_text(encoding="utf-8") if path.is_file() else ""})
    return out


def table_targets(targets: Sequence[str]) -> list[str]:
    """The HTML tables of every CSV table among ``targets`` (results/tables/*.csv)."""
    return [TABLE_HTML.format(table=Path(p).stem) for p in targets
            if p.startswith("results/tables/") and p.endswith(".csv")]


def table_category(config: Mapping) -> str:
    """Report category of the tables: "Tables", or a study's name."""
    return "Tables" if is_thesis(config) else study_of(config)


def table_subcategory(config: Mapping, table: str) -> str:
    """Report subcategory of table ``table``: its thesis section (:data:`TABLES`),
    or "Tables" (a study's, or a table not in :data:`TABLES`)."""
    return TABLES[table][1] if is_thesis(config) and table in TABLES else "Tables"


def table_caption(caption_dir, table: str) -> str:
    """The caption (RST) of table ``table``: its caption file in ``caption_dir``
    (:data:`TABLES` names it), or a default naming the CSV file."""
    path = Path(caption_dir) / f"{TABLES.get(table, (table,))[0]}.rst"
    if path.is_file():
        return path.read_text(encoding="utf-8").strip()
    return f"**Table {table}** (``results/tables/{table}.csv``, shown as a table)."
