"""The report's HTML tables: a CSV table (results/tables/*.csv, the claims) as one
self-contained HTML page, which the Snakemake report shows inline (in a frame,
from a data URI) instead of as a download button.

The page links nothing (its style is inline) and carries the CSV itself, as a
download link.  Written atomically with :func:`roll.io.atomic_text`.
"""
from __future__ import annotations

import base64
import csv
from collections.abc import Iterable, Sequence
from html import escape
from io import StringIO
from pathlib import Path

#: The look of the pages: bordered cells, a sticky header, one background per
#: claim status (``reproduced``, ``differs``, ``not-computable``).
TABLE_CSS = ("body{font:13px/1.4 system-ui,sans-serif;margin:12px;color:#222}"
             "table{border-collapse:collapse}th,td{border:1px solid #ccc;padding:3px 6px;"
             "vertical-align:top;text-align:left;max-width:40em}th{background:#eee;"
             "position:sticky;top:0}tr.reproduced td{background:#e8f5e9}"
             "tr.differs td{background:#fff3e0}tr.not-computable td{background:#eeeeee}")


def html_table(columns: Sequence[str], rows: Iterable[Sequence], title: str, intro: str = "",
               row_class: Sequence[str] | None = None, csv_name: str | None = None,
               csv_body: str | None = None) -> str:
    """A self-contained HTML page: ``title``, the HTML paragraph(s) ``intro``, a
    table of ``rows`` under ``columns`` (cells escaped; ``row_class``: one CSS class
    per row) and, with ``csv_name``/``csv_body``, a link that downloads the CSV."""
    classes = list(row_class or [])
    body = "".join(
        f'<tr class="{escape(classes[i]) if i < len(classes) else ""}">'
        + "".join(f"<td>{escape(str(c))}</td>" for c in row) + "</tr>\n"
        for i, row in enumerate(rows))
    link = ""
    if csv_name and csv_body is not None:
        data = base64.b64encode(csv_body.encode("utf-8")).decode("ascii")
        link = (f'<p><a download="{escape(csv_name)}" href="data:text/csv;base64,{data}">'
                f"Download {escape(csv_name)}</a></p>")
    head = "".join(f"<th>{escape(str(c))}</th>" for c in columns)
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{escape(title)}'
            f"</title><style>{TABLE_CSS}</style></head><body><h2>{escape(title)}</h2>{intro}"
            f"{link}<table><thead><tr>{head}</tr></thead><tbody>\n{body}</tbody></table>"
            "</body></html>\n")


def write_csv_html(csv_path, html_path, title: str, intro: str = "",
                   status_column: str | None = None) -> Path:
    """Write the CSV file ``csv_path`` as an :func:`html_table` page to ``html_path``
    (atomically); ``status_column``: each row's CSS class is that column's value,
    spaces as hyphens (``not computable`` -> ``not-computable``)."""
    from roll.io import atomic_text  # noqa: PLC0415 - keeps this module light

    text = Path(csv_path).read_text(encoding="utf-8")
    columns, *rows = list(csv.reader(StringIO(text))) or [[]]
    col = columns.index(status_column) if status_column in columns else None
    classes = [r[col].replace(" ", "-") for r in rows] if col is not None else None
    return atomic_text(html_path, html_table(columns, rows, title, intro, classes,
                                             Path(csv_path).name, text))
