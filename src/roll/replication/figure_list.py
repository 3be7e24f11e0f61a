"""Which thesis figures roll regenerates, and why the others are not.

Every figure of thesis chapters 3-5 is either drawn by a figure entry of the
workflow config (its ``thesis`` number) or listed in the registry
``docs/figures_not_regenerated.yaml`` with the reason it is not (a schematic, a
photograph, a measured record the thesis does not print); its ``notes`` say where a
drawn figure is not what the thesis drew (a prediction in place of a measured record).
:func:`load_registry`
reads and checks the registry, :func:`coverage_problems` states every thesis figure
that is neither drawn nor listed, or both, :func:`figure_rows` builds the report's
table (one row per thesis figure: number, short caption, status, reason) and
:func:`write_table` writes it as ``results/tables/thesis_figures.csv``.

The drawn figures come in as plain mappings (``figure``, ``thesis``, ``caption``,
``kind``, ``section``), made from the config by
:func:`roll.pipeline.report.drawn_figures`; this module knows nothing of the config.
"""
from __future__ import annotations

import re
from collections.abc import Mapping, Sequence

import yaml

from roll.io import write_csv

__all__ = ["COLUMNS", "load_registry", "thesis_numbers", "short_caption", "coverage_problems",
           "figure_rows", "write_table"]

#: Columns of the table (results/tables/thesis_figures.csv).
COLUMNS = ("thesis_figure", "caption", "status", "reason")
#: Longest short caption (characters) before it is cut at a word with an ellipsis.
CAPTION_WIDTH = 110


def _number_key(number: str) -> tuple[int, int]:
    chapter, _, n = str(number).partition(".")
    return int(chapter), int(n)


def load_registry(path) -> dict:
    """The registry at ``path``, checked: ``chapters`` (chapter -> figure count),
    ``figures`` (thesis number -> ``caption``, ``reason``) and ``notes`` (thesis number
    of a drawn figure -> one line), every number a figure of a listed chapter.  Raises
    ValueError naming the entry."""
    with open(path, encoding="utf-8") as fh:
        doc = yaml.safe_load(fh) or {}
    chapters = {int(c): int(n) for c, n in (doc.get("chapters") or {}).items()}
    if not chapters or any(n < 1 for n in chapters.values()):
        raise ValueError(f"{path}: 'chapters' must map each chapter to its figure count (>= 1)")

    def checked(section, number):
        number = str(number)
        if not re.fullmatch(r"\d+\.\d+", number):
            raise ValueError(f"{path}: {section}.{number}: not a thesis figure number "
                             "like \"5.12\"")
        chapter, n = _number_key(number)
        if chapter not in chapters or not 1 <= n <= chapters[chapter]:
            raise ValueError(f"{path}: {section}.{number}: the thesis has no such figure "
                             f"(chapters: {chapters})")
        return number

    notes = {}
    for number, note in (doc.get("notes") or {}).items():
        number = checked("notes", number)
        if not str(note or "").strip():
            raise ValueError(f"{path}: notes.{number}: empty note")
        notes[number] = str(note).strip()
    figures = {}
    for number, entry in (doc.get("figures") or {}).items():
        number = checked("figures", number)
        missing = [k for k in ("caption", "reason") if not str((entry or {}).get(k) or "").strip()]
        if missing:
            raise ValueError(f"{path}: figures.{number}: missing {missing}")
        figures[number] = {"caption": str(entry["caption"]).strip(),
                           "reason": str(entry["reason"]).strip()}
    return {"chapters": chapters, "figures": figures, "notes": notes}


def thesis_numbers(chapters: Mapping[int, int]) -> list[str]:
    """Every figure number of ``chapters`` (chapter -> count), in thesis order."""
    return [f"{c}.{n}" for c in sorted(chapters) for n in range(1, chapters[c] + 1)]


def short_caption(text: str, width: int = CAPTION_WIDTH) -> str:
    """The thesis caption of a caption file, shortened for the table: the text after
    ``**Thesis Figure x.y.**`` up to the end of its paragraph, RST markup removed,
    cut before a list of panels ``: (a) ...`` (where 40 characters come before it)
    and at ``width`` characters."""
    para = str(text).strip().split("\n\n")[0]
    para = re.sub(r"^\*\*Thesis Figure [^*]*\*\*\s*", "", para)
    para = re.sub(r"\\ :sub:`([^`]*)`", r"_\1", para)  # N\ :sub:`m` -> N_m
    para = re.sub(r":\w+:`([^`]*)`", r"\1", para).replace("**", "").replace("*", "")
    para = " ".join(para.replace("\\", "").split())
    head = re.split(r"[:;]\s*\(a\)", para)[0]
    para = (head if len(head) >= 40 else para).rstrip(" :;,.")
    if len(para) > width:
        para = para[:width].rsplit(" ", 1)[0].rstrip(" :;,.") + " …"
    return para


def coverage_problems(drawn: Sequence[str], registry: Mapping) -> list[str]:
    """What breaks the rule "every thesis figure is drawn or listed with a reason,
    never both": one line per figure that is neither, listed although drawn, or drawn
    under a number the thesis does not have (``drawn``: thesis numbers of the
    config's figure entries).  Empty when the rule holds."""
    numbers = thesis_numbers(registry["chapters"])
    drawn, listed = set(map(str, drawn)), set(registry["figures"])
    out = [f"Fig. {n}: neither drawn by a config entry nor listed with a reason"
           for n in numbers if n not in drawn and n not in listed]
    out += [f"Fig. {n}: drawn by a config entry and also listed as not regenerated"
            for n in numbers if n in drawn and n in listed]
    out += [f"Fig. {n}: has a note but is not drawn by a config entry"
            for n in numbers if n in registry.get("notes", {}) and n not in drawn]
    out += [f"Fig. {n}: drawn by a config entry, but chapters {registry['chapters']} have "
            "no such figure"
            for n in sorted(drawn - set(numbers), key=str)
            if re.fullmatch(r"\d+\.\d+", n) and int(n.partition(".")[0]) in registry["chapters"]]
    return out


def figure_rows(drawn: Sequence[Mapping], registry: Mapping) -> list[dict]:
    """One row per thesis figure of the registry's chapters, in thesis order:
    ``thesis_figure`` ("3.5"), ``caption`` (short), ``status`` ("regenerated as
    fig3_05" or "not regenerated") and ``reason`` (for a drawn figure: the config
    entry and kind that draw it, and the registry's note on it).  Raises ValueError
    listing every :func:`coverage_problems` line."""
    by_number: dict[str, list[Mapping]] = {}
    for d in drawn:
        by_number.setdefault(str(d["thesis"]), []).append(d)
    problems = coverage_problems(list(by_number), registry)
    if problems:
        raise ValueError("thesis figures not accounted for (draw them, or list them in "
                         "docs/figures_not_regenerated.yaml with a reason):\n  "
                         + "\n  ".join(problems))
    rows = []
    for number in thesis_numbers(registry["chapters"]):
        if number in registry["figures"]:
            entry = registry["figures"][number]
            rows.append({"thesis_figure": number, "caption": entry["caption"],
                         "status": "not regenerated", "reason": entry["reason"]})
            continue
        figs = sorted(by_number[number], key=lambda d: str(d["figure"]))
        note = registry.get("notes", {}).get(number)
        rows.append({
            "thesis_figure": number,
            "caption": short_caption(figs[0].get("caption", "")),
            "status": "regenerated as " + ", ".join(str(d["figure"]) for d in figs),
            "reason": "; ".join(f"drawn by roll: config {d.get('section', 'figures')}."
                                f"{d['figure']} (kind {d.get('kind') or 'figure'})"
                                for d in figs) + (f"; {note}" if note else "")})
    return rows


def write_table(drawn: Sequence[Mapping], registry_path, out) -> list[dict]:
    """:func:`figure_rows` of ``drawn`` and the registry at ``registry_path``,
    written to ``out`` (CSV, :data:`COLUMNS`); returns the rows."""
    rows = figure_rows(drawn, load_registry(registry_path))
    write_csv(out, rows, COLUMNS)
    return rows
