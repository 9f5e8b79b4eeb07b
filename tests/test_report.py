"""`phugoid report`: content, refusals, atomic writing, graceful degradation, and the HTML in a browser.

The browser test opens the report in headless Chromium (Debian package
``chromium``, ``/usr/bin/chromium``) and checks that every image decoded
(naturalWidth > 0) and that the key tables are in the DOM; it is skipped,
with the reason, when Chromium is not installed.
"""
from __future__ import annotations

import re
import shutil
import subprocess
import sys

import pytest

from phugoid.errors import ModelError

import phugoid
from phugoid.report import build_report, render, write_report
from phugoid.report.document import Figure, Note

pytest.importorskip("matplotlib")

KEY_TABLES_XV5A = ["aircraft-data", "conditions", "modes-m06_sl-longitudinal", "modes-m06_sl-lateral",
                   "qualities-m06_sl", "qualities-m08_20k", "qualities-summary-table", "envelope-longitudinal",
                   "envelope-lateral", "envelope-levels", "validity-table"]


def _ids(html):
    return set(re.findall(r'\bid="([^"]+)"', html))


@pytest.fixture(scope="module")
def xv5a_html(tmp_path_factory):
    """The XV-5A report written by the command line (all conditions)."""
    from phugoid.cli.main import main

    out = tmp_path_factory.mktemp("report") / "xv5a.html"
    assert main(["report", "xv5a", "--all", "--out", str(out), "--dpi", "60"]) == 0
    return out


def test_cli_report_content(xv5a_html, capsys):
    html = xv5a_html.read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>")
    ids = _ids(html)
    for key in KEY_TABLES_XV5A:
        assert key in ids, key
    # self-contained: images inline, nothing fetched from anywhere
    assert html.count('<img src="data:image/png;base64,') >= 10
    assert not re.search(r'(src|href)="(https?:)?//', html)
    assert "<link" not in html and "<script" not in html
    assert "@media print" in html
    # no section failed
    assert "Sections not available" not in html
    for text in ("Short period", "Phugoid", "Dutch roll", "3.2.2.1.2", "Small perturbations",
                 "Uncoupled axes", "trim drag coefficient C_D1 = 0.025"):
        assert text in html, text
    # no temporary file left next to the report
    assert [p.name for p in xv5a_html.parent.iterdir()] == ["xv5a.html"]


def test_b747_report_and_markdown(tmp_path):
    doc = build_report("boeing747", dpi=40)
    assert doc.problems == ()
    ids = {t.id for t in doc.tables()}
    for key in ("qualities-cruise_high", "modes-cruise_high-longitudinal", "approx-cruise_high-longitudinal",
                "tf-cruise_high-longitudinal", "peaks-cruise_high", "qualities-summary-table",
                "envelope-longitudinal-cruise_high"):
        assert key in ids, key
    md = render(doc, format="markdown")
    assert md.startswith("# Dynamic stability report") and "| condition |" in md
    assert md.count("](data:image/png;base64,") == len(doc.figures())
    out = write_report(doc, tmp_path / "b747.md", format="markdown")
    assert out.read_text(encoding="utf-8") == md


def test_refusals(tmp_path, run_cli):
    src = phugoid.load_aircraft("xv5a").path
    copy = tmp_path / "plane.toml"
    shutil.copyfile(src, copy)
    before = copy.read_bytes()
    code, _, err = run_cli("report", str(copy), "-c", "m06_sl", "--out", str(copy))
    assert code == 2 and "aircraft file" in err and copy.read_bytes() == before
    code, _, err = run_cli("report", "xv5a", "-c", "m06_sl", "--out", str(tmp_path))
    assert code == 2 and "directory" in err
    code, _, err = run_cli("report", "xv5a", "-c", "m06_sl", "--out", str(tmp_path / "nowhere" / "r.html"))
    assert code == 2 and "does not exist" in err
    code, _, err = run_cli("report", "xv5a", "--out", str(tmp_path / "r.html"))
    assert code == 2 and "--all" in err                       # several conditions, none chosen
    assert not (tmp_path / "r.html").exists()


def test_overwrites_a_previous_report_atomically(tmp_path, run_cli):
    out = tmp_path / "r.html"
    out.write_text("old")
    code, stdout, err = run_cli("report", "bizjet", "--out", str(out), "--dpi", "40")
    assert code == 0 and "wrote" in stdout and "note:" not in err     # every section built
    assert out.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.html"]


def test_sections_degrade_to_notes(monkeypatch):
    """A section whose analysis fails (here the approximations and the transfer functions) leaves a
    note in place of the section instead of stopping the report."""
    import phugoid.report.build as B

    def broken(*args, **kwargs):
        raise ModelError("broken on purpose")

    monkeypatch.setattr(B, "approximations", broken)
    monkeypatch.setattr(B, "condition_characteristic_equation", broken)
    doc = build_report("xv5a", ["m06_sl"], figures=False, envelope=False)
    assert any("Approximations" in p and "broken on purpose" in p for p in doc.problems)
    assert any("Transfer functions" in p for p in doc.problems)
    notes = [b for _, s in doc.walk() for b in s.blocks if isinstance(b, Note) and b.kind == "missing"]
    assert len(notes) >= 2
    assert not any(isinstance(b, Figure) for _, s in doc.walk() for b in s.blocks)
    html = render(doc)
    assert "Sections not available" in html and "qualities-m06_sl" in _ids(html)


CHECK = """
<script>
window.addEventListener("load", function () {
  var imgs = Array.prototype.slice.call(document.images);
  var ok = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  var d = document.createElement("div");
  d.id = "phugoid-check";
  d.setAttribute("data-images", String(imgs.length));
  d.setAttribute("data-loaded", String(ok));
  document.body.appendChild(d);
});
</script>
"""


def test_html_in_headless_chromium(xv5a_html, tmp_path):
    exe = shutil.which("chromium") or ("/usr/bin/chromium" if shutil.os.path.exists("/usr/bin/chromium") else None)
    if exe is None:
        pytest.skip("Chromium not installed (Debian: apt-get install -y chromium); browser check skipped")
    page = tmp_path / "check.html"
    page.write_text(xv5a_html.read_text(encoding="utf-8").replace("</body>", CHECK + "</body>"), encoding="utf-8")
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=10000", "--dump-dom",
           page.as_uri()]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    dom = proc.stdout
    m = re.search(r'id="phugoid-check" data-images="(\d+)" data-loaded="(\d+)"', dom)
    assert m, f"no check marker in Chromium's DOM (rc {proc.returncode}): {proc.stderr[-500:]}"
    n, ok = int(m.group(1)), int(m.group(2))
    assert n >= 10 and ok == n, f"{ok} of {n} images loaded"
    ids = _ids(dom)
    for key in KEY_TABLES_XV5A:
        assert key in ids, key
    assert dom.count("<table") >= 20
