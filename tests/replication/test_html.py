"""The report's HTML tables (roll.replication.html) and the claims summary and
table that rule claims writes for the report (roll.replication.claims)."""
import base64
import io
import re
from html.parser import HTMLParser

import docutils.core
import docutils.nodes

from roll.replication import claims as CL
from roll.replication.html import html_table, write_csv_html


class Cells(HTMLParser):
    """The rows of <tbody> as lists of cell texts, and each row's class."""

    def __init__(self):
        super().__init__()
        self.rows, self.classes, self.heads, self._in = [], [], [], None

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self.rows.append([])
            self.classes.append(dict(attrs).get("class", ""))
        if tag in ("td", "th"):
            self._in = tag
            (self.rows[-1] if tag == "td" else self.heads).append("")

    def handle_endtag(self, tag):
        if tag in ("td", "th"):
            self._in = None

    def handle_data(self, data):
        if self._in == "td":
            self.rows[-1][-1] += data
        elif self._in == "th":
            self.heads[-1] += data


def parse(page: str) -> Cells:
    p = Cells()
    p.feed(page)
    p.rows = [r for r in p.rows if r]  # the header row holds th only
    p.classes = p.classes[1:]
    return p


def test_html_table_escapes_and_links_the_csv():
    page = html_table(["a", "b<"], [["1", "<x> & y"], ["2", ""]], "T & t",
                      intro="<p>two rows</p>", row_class=["ok", "bad"],
                      csv_name="t.csv", csv_body="a,b<\n1,<x> & y\n2,\n")
    cells = parse(page)
    assert cells.heads == ["a", "b<"]
    assert cells.rows == [["1", "<x> & y"], ["2", ""]] and cells.classes == ["ok", "bad"]
    assert "<x>" not in page and "&lt;x&gt; &amp; y" in page
    assert "<title>T &amp; t</title>" in page and "<p>two rows</p>" in page
    data = re.search(r'download="t.csv" href="data:text/csv;base64,([^"]+)"', page).group(1)
    assert base64.b64decode(data).decode() == "a,b<\n1,<x> & y\n2,\n"
    assert "<link" not in page and "<script" not in page  # self-contained


def test_write_csv_html_round_trips_a_csv(tmp_path):
    csv_path = tmp_path / "claims.csv"
    csv_path.write_text('id,status,words\nx,reproduced,"a, b"\ny,not computable,"q\nr"\n',
                        encoding="utf-8")
    out = write_csv_html(csv_path, tmp_path / "claims.html", "Claims", status_column="status")
    cells = parse(out.read_text(encoding="utf-8"))
    assert cells.heads == ["id", "status", "words"]
    assert cells.rows == [["x", "reproduced", "a, b"], ["y", "not computable", "q\nr"]]
    assert cells.classes == ["reproduced", "not-computable"]


def _rows():
    return ([{"id": f"r{i}", "section": "3.3", "words": "w", "thesis_value": 1.0,
              "reproduced": 1.0, "status": "reproduced"} for i in range(3)]
            + [{"id": "d", "section": "4.3.2", "words": "w", "thesis_value": 0.2,
                "reproduced": 0.24, "status": "differs"},
               {"id": "n", "section": "5.4", "words": "w", "thesis_value": 0.2,
                "reproduced": None, "status": "not computable"}])


def test_claims_summary_is_a_valid_rst_table():
    rst = CL.summary_rst(_rows())
    stream = io.StringIO()
    doc = docutils.core.publish_doctree(rst, settings_overrides={
        "report_level": 2, "halt_level": 5, "warning_stream": stream})
    assert stream.getvalue() == ""
    table = [[e.astext() for e in row.findall(docutils.nodes.entry)]
             for row in doc.findall(docutils.nodes.row)]
    assert table == [["reproduced", "differs", "not computable", "total"], ["3", "1", "1", "5"]]


def test_claims_report_files(tmp_path):
    paths = [tmp_path / n for n in ("c.csv", "c.md", "c.html", "summary.rst")]
    CL.write_reports(_rows(), *paths)
    cells = parse(paths[2].read_text(encoding="utf-8"))
    assert len(cells.rows) == 5
    assert cells.classes == ["reproduced"] * 3 + ["differs", "not-computable"]
    assert "5 claims</b>: 3 reproduced, 1 differs, 1 not computable." in paths[2].read_text()
    assert paths[3].read_text() == CL.summary_rst(_rows())
