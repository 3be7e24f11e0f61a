"""The Snakemake report of the smoke run: it builds, its captions are valid RST, and
it renders in a real browser.

* every caption file workflow/report/*.rst parses with docutils without a warning or
  error (``|x|`` read as a substitution, a broken table, ...);
* ``snakemake --report`` builds one HTML file, without docutils messages;
* headless chromium (Debian's ``/usr/bin/chromium``, driven over the DevTools
  protocol on a pipe: no extra package) opens it, and the page shows the claims
  summary on the landing page, the figure gallery of a thesis section (entries, and a
  figure that decodes) and the claims table (one row per claim, inside its frame).

The browser tests carry the marker ``browser``; tests/conftest.py deselects them,
with a note, where /usr/bin/chromium is missing (.ci/run installs it).
"""
from __future__ import annotations

import csv
import io
import json
import os
import re
import select
import subprocess
import time
from pathlib import Path

import pytest

from conftest import CHROMIUM, ROOT, SMOKE, output, snakemake  # noqa: E402

pytestmark = pytest.mark.workflow

CAPTIONS = sorted((ROOT / "workflow" / "report").glob("*.rst"))


def rst_messages(text: str, **settings) -> list[str]:
    """docutils' messages of level >= 2 (warning, error, severe) on the RST ``text``."""
    import docutils.core

    stream = io.StringIO()
    docutils.core.publish_doctree(text, settings_overrides={
        "report_level": 2, "halt_level": 5, "warning_stream": stream, **settings})
    return re.findall(r"\((?:WARNING|ERROR|SEVERE)/\d\) .*", stream.getvalue())


@pytest.mark.parametrize("path", CAPTIONS, ids=[p.name for p in CAPTIONS])
def test_caption_is_valid_rst(path, tmp_path, monkeypatch):
    """docutils reports nothing of level >= 2 (warning) for the caption, rendered as
    Snakemake renders it: Jinja first (``snakemake.params.caption``, ``files`` with the
    claims table, so that workflow.rst includes the claims summary), then the report's
    link targets of the categories appended."""
    from types import SimpleNamespace

    from jinja2 import Environment

    from roll.replication.claims import summary_rst

    monkeypatch.chdir(tmp_path)  # workflow.rst includes results/report/claims_summary.rst
    (tmp_path / "results" / "report").mkdir(parents=True)
    (tmp_path / "results" / "report" / "claims_summary.rst").write_text(
        summary_rst([{"status": "reproduced"}, {"status": "differs"}]), encoding="utf-8")
    sm = SimpleNamespace(config={}, params=SimpleNamespace(caption="caption"))
    env = Environment(trim_blocks=True, lstrip_blocks=True)
    text = env.from_string(path.read_text(encoding="utf-8")).render(
        snakemake=sm, categories={}, files=[SimpleNamespace(name="claims.html")])
    text += "\n\n.. _Claims: #\n"
    assert not rst_messages(text)


def test_docutils_flags_a_substitution():
    """The check above catches the error Figs. 4.32-4.34 had (``|Δq|``)."""
    assert rst_messages("max |Δq| over the record") == [
        '(ERROR/3) Undefined substitution referenced: "Δq".']
    assert not rst_messages(r"max \|Δq\| over the record")


@pytest.fixture(scope="module")
def report(smoke_run) -> Path:
    """results/report.html of the smoke run (``snakemake --report``)."""
    t0 = time.monotonic()
    res = snakemake(smoke_run, "--report", "results/report.html", *SMOKE)
    assert res.returncode == 0, output(res)
    assert "ERROR/" not in output(res) and "WARNING/" not in output(res), output(res)
    path = smoke_run / "results" / "report.html"
    print(f"report: {time.monotonic() - t0:.1f} s, {path.stat().st_size / 1e6:.1f} MB")
    return path


def test_smoke_report(report, smoke_run):
    html = report.read_text(encoding="utf-8")
    assert "Thesis Figure 3.5" in html and "Chapter 3" in html
    categories = json.loads(re.search(r"var categories = (\{.*?\});?\n", html).group(1))
    assert "Other" not in categories and not any("Other" in c for c in categories.values())
    assert "3.4.1.1 Elastic impact, excitation amplitude, ν = 0.88" in categories["Chapter 3"]
    tables = [Path(p).name for sub in categories["Tables"].values() for p in sub]
    assert sorted(tables) == sorted(f"{t}.html" for t in (
        "basin_thresholds", "panel_search", "regimes", "eqdamp_quoted_errors",
        "experiment_identification", "experiment_predictions", "experiment_sensitivity",
        "thesis_figures", "integrity"))
    assert categories["Tables"]["Thesis figures of chapters 3-5"] == [
        "results/tables/thesis_figures.html"]
    assert categories["Claims"] == {"Thesis chapters 3-5": ["results/report/claims.html"]}
    summary = (smoke_run / "results" / "report" / "claims_summary.rst").read_text()
    counts = claim_counts(smoke_run)
    values = [str(counts[k]) for k in ("reproduced", "differs", "not computable", "total")]
    assert summary.splitlines()[-4:] == [f"   * - {values[0]}"] + [
        f"     - {v}" for v in values[1:]], (summary, counts)


def claim_counts(run: Path) -> dict[str, int]:
    with open(run / "results" / "report" / "claims.csv", newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    out = {s: sum(r["status"] == s for r in rows) for s in ("reproduced", "differs",
                                                             "not computable")}
    out["total"] = len(rows)
    return out


# --------------------------------------------------------------------------- #
# headless chromium over the DevTools protocol (--remote-debugging-pipe: JSON
# messages ending in NUL, read by chromium from fd 3, written to fd 4)
# --------------------------------------------------------------------------- #
class Browser:
    """A headless chromium page driven over the DevTools protocol on a pipe."""

    def __init__(self, profile: Path):
        to_r, self._w = os.pipe()
        self._r, from_w = os.pipe()

        def child_fds():  # runs before the child closes every fd but pass_fds
            r, w = os.dup(to_r), os.dup(from_w)  # (to_r or from_w may be 3 or 4)
            os.dup2(r, 3)
            os.dup2(w, 4)

        self.proc = subprocess.Popen(
            [str(CHROMIUM), "--headless", "--no-sandbox", "--disable-gpu",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--no-first-run", "--window-size=1400,1000", f"--user-data-dir={profile}",
             "--remote-debugging-pipe", "about:blank"],
            pass_fds=(3, 4), preexec_fn=child_fds,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_r)
        os.close(from_w)
        self._buf, self._id, self.events = b"", 0, []
        page = next(t for t in self.call("Target.getTargets")["targetInfos"]
                    if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", targetId=page["targetId"],
                                 flatten=True)["sessionId"]
        self.call("Page.enable", session=True)

    def call(self, method: str, session: bool = False, timeout: float = 60, **params):
        """Send one command (to the page's session if ``session``) and return its result."""
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params}
        if session:
            msg["sessionId"] = self.session
        os.write(self._w, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self._next(deadline)
            if reply.get("id") == self._id:
                assert "error" not in reply, (method, reply["error"])
                return reply.get("result", {})
            self.events.append(reply)

    def _next(self, deadline: float) -> dict:
        while b"\0" not in self._buf:
            left = deadline - time.monotonic()
            assert left > 0, "chromium did not answer in time"
            ready, _, _ = select.select([self._r], [], [], left)
            if ready:
                chunk = os.read(self._r, 1 << 20)
                assert chunk, "chromium closed the pipe"
                self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def js(self, expression: str, context: int | None = None):
        """The value of a JavaScript expression in the page (or in ``context``)."""
        params = {"expression": expression, "returnByValue": True, "awaitPromise": True}
        if context is not None:
            params["contextId"] = context
        res = self.call("Runtime.evaluate", session=True, **params)
        assert "exceptionDetails" not in res, res["exceptionDetails"]
        return res["result"].get("value")

    def wait_for(self, expression: str, timeout: float = 30, context: int | None = None):
        """Poll ``expression`` until it is truthy; return its value."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            value = self.js(expression, context)
            if value:
                return value
            time.sleep(0.2)
        raise AssertionError(f"timed out waiting for: {expression}")

    def frame_context(self, url_prefix: str) -> int:
        """An execution context inside the child frame whose URL starts with ``url_prefix``."""
        deadline = time.monotonic() + 30
        while True:  # until the frame has navigated to its data URI
            tree = self.call("Page.getFrameTree", session=True)["frameTree"]
            frames = [f["frame"] for f in tree.get("childFrames", [])
                      if f["frame"]["url"].startswith(url_prefix)]
            if frames:
                break
            assert time.monotonic() < deadline, [f["frame"]["url"][:40]
                                                 for f in tree.get("childFrames", [])]
            time.sleep(0.2)
        return self.call("Page.createIsolatedWorld", session=True, frameId=frames[0]["id"],
                         worldName="test")["executionContextId"]

    def close(self):
        try:
            self.call("Browser.close", timeout=10)
        except AssertionError:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._w)
        os.close(self._r)


#: Click the view (eye) button of the gallery row whose label cell starts with a text.
CLICK_ROW = """(() => {{
  const row = [...document.querySelectorAll('tr')].find(
      r => r.cells.length && r.cells[0].innerText.trim().startsWith({label}));
  if (!row) return false;
  row.querySelector('a').click();
  return true;
}})()"""


def open_report(report: Path, tmp_path: Path) -> Browser:
    """chromium with the report loaded and its React app rendered."""
    browser = Browser(tmp_path / "chromium-profile")
    browser.call("Page.navigate", session=True, url=report.as_uri())
    browser.wait_for("typeof app !== 'undefined' && document.body.innerText.includes('Claims')",
                     timeout=60)
    return browser


@pytest.mark.browser
def test_report_renders_in_chromium(report, smoke_run, tmp_path):
    """The landing page's claims summary, the figure gallery of Sec. 3.4.1.1 with a
    figure that decodes, and the claims table with one row per claim."""
    counts = claim_counts(smoke_run)
    browser = open_report(report, tmp_path)
    try:
        # landing page: the summary table of the claims, with the counts of claims.csv
        cells = browser.js("[...document.querySelectorAll('table')].map(t => t.innerText)"
                           ".find(t => t.includes('not computable')) || ''").split()
        assert cells[-4:] == [str(counts[k]) for k in ("reproduced", "differs",
                                                       "not computable", "total")], cells

        # figure gallery: Chapter 3 lists its sections; Sec. 3.4.1.1 lists its figures
        browser.js("app.showCategory('Chapter 3')")
        text = browser.wait_for("document.body.innerText.includes('3.3 Unperturbed ship "
                                "dynamics') && document.body.innerText")
        assert "3.4.1.1 Elastic impact, excitation amplitude, ν = 0.88" in text
        assert "Other" not in text
        browser.js("app.setView({navbarMode: 'subcategory', category: 'Chapter 3', "
                   "subcategory: '3.4.1.1 Elastic impact, excitation amplitude, ν = 0.88'})")
        gallery = browser.wait_for("document.body.innerText.includes('fig3_05 (Fig. 3.5)') "
                                   "&& document.body.innerText")
        for fig in ("fig3_06 (Fig. 3.6)", "fig3_09 (Fig. 3.9)", "fig3_10 (Fig. 3.10)"):
            assert fig in gallery
        assert browser.js(CLICK_ROW.format(label=json.dumps("fig3_05")))
        size = browser.wait_for("(() => { const i = document.querySelector("
                                "'img[src^=\"data:image/png\"]'); return i && i.complete "
                                "&& i.naturalWidth && [i.naturalWidth, i.naturalHeight]; })()")
        assert size[0] > 500 and size[1] > 300, size

        # the claims table: shown inline (a frame), one row per claim, coloured by status
        browser.js("app.setView({navbarMode: 'menu'})")  # back to the menu, as a click does
        browser.wait_for("app.state.navbarMode === 'menu'")
        browser.js("app.showCategory('Claims')")
        browser.wait_for("document.body.innerText.includes('TABLE')")  # the label header
        assert browser.js(CLICK_ROW.format(label=json.dumps("claims")))
        browser.wait_for("!!document.querySelector('iframe[src^=\"data:text/html\"]')")
        frame = browser.frame_context("data:text/html")
        # the frame parses its (240 kB) table progressively: wait for the document to be
        # complete, then count
        browser.wait_for("document.readyState === 'complete'", context=frame)
        rows = browser.js("document.querySelectorAll('tbody tr').length", context=frame)
        assert rows == counts["total"]
        status = browser.js("[...document.querySelectorAll('tbody tr')].map(r => r.className)",
                            context=frame)
        assert status.count("reproduced") == counts["reproduced"]
        assert status.count("not-computable") == counts["not computable"]
        heading = browser.js("document.querySelector('h2').innerText", context=frame)
        assert heading == "Replication claims"
    finally:
        browser.close()
