"""`phugoid report`: content, refusals, atomic writing, graceful degradation, and the HTML in a browser.

The browser test opens the report in headless Chromium (Debian package
``chromium``, ``/usr/bin/chromium``) and checks that every image decoded
(naturalWidth > 0) and that the key tables are in the DOM; it is skipped,
with the reason, when Chromium is not installed.
"""
from __future__ import annotations

import re
import shutil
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
    assert main(["report", "xv5a", "--all", "--out", str(out), "--dpi", "60", "--figure-format", "png"]) == 0
    return out


def test_cli_report_content(xv5a_html, capsys):
    html = xv5a_html.read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>")
    ids = _ids(html)
    for key in KEY_TABLES_XV5A:
        assert key in ids, key
    # self-contained: images inline, nothing fetched from anywhere (PNG asked for; SVG is the default)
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
    import phugoid.report.approx_transfer as B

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


def test_html_in_headless_chromium(xv5a_html, chromium_dom):
    dom, n, ok = chromium_dom(xv5a_html.read_text(encoding="utf-8"))
    assert n >= 10 and ok == n, f"{ok} of {n} images loaded"
    ids = _ids(dom)
    for key in KEY_TABLES_XV5A:
        assert key in ids, key
    assert dom.count("<table") >= 20


# ---------------------------------------------------------------------------
# --out: what may be replaced (issue 10). Each refusal is one line, exit 2, before the work.
# ---------------------------------------------------------------------------
def _one_line_error(code, err, *words):
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2, err
    assert len(lines) == 1 and lines[0].startswith("phugoid: error: "), err
    for w in words:
        assert w in lines[0], (w, err)


def test_out_in_a_folder_that_cannot_be_written_is_one_line_error(run_cli):
    """`report --out /proc/r.html` raised FileNotFoundError from the temporary file (exit 70)."""
    code, out, err = run_cli("report", "bizjet", "--out", "/proc/r.html", "--dpi", "20")
    _one_line_error(code, err, "--out", "/proc")
    assert out == ""


def test_out_file_name_too_long_is_one_line_error(tmp_path, run_cli):
    """A 300-character file name raised OSError (File name too long, exit 70)."""
    name = "r" * 295 + ".html"
    code, _, err = run_cli("report", "bizjet", "--out", str(tmp_path / name), "--dpi", "20")
    _one_line_error(code, err, "--out", "file name")
    assert list(tmp_path.iterdir()) == []


def test_out_fifo_device_or_link_to_a_device_is_refused(tmp_path, run_cli):
    """The rename replaced a FIFO, a device node or a link to one by a regular file; they are refused
    and stay what they were."""
    import os
    import stat

    fifo = tmp_path / "pipe.html"
    os.mkfifo(fifo)
    code, _, err = run_cli("report", "bizjet", "--out", str(fifo), "--dpi", "20")
    _one_line_error(code, err, "--out", "not a regular file")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)

    link = tmp_path / "null.html"
    link.symlink_to(os.devnull)
    code, _, err = run_cli("report", "bizjet", "--out", str(link), "--dpi", "20")
    _one_line_error(code, err, "--out", "not a regular file")
    assert link.is_symlink() and os.readlink(link) == os.devnull

    dev = tmp_path / "dev.html"
    try:   # a copy of /dev/null's node; needs CAP_MKNOD (root), otherwise that part is skipped
        os.mknod(dev, 0o600 | stat.S_IFCHR, os.stat(os.devnull).st_rdev)
    except (PermissionError, OSError):
        return
    code, _, err = run_cli("report", "bizjet", "--out", str(dev), "--dpi", "20")
    _one_line_error(code, err, "--out", "not a regular file")
    assert stat.S_ISCHR(os.lstat(dev).st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dev.html", "null.html", "pipe.html"]


def test_out_symlink_is_written_through_to_its_target(tmp_path, run_cli):
    """A symbolic link named by --out stays a link; its target receives the report (documented in --help)."""
    target = tmp_path / "real.html"
    target.write_text("old")
    target.chmod(0o640)
    link = tmp_path / "link.html"
    link.symlink_to(target.name)
    code, stdout, err = run_cli("report", "bizjet", "--out", str(link), "--dpi", "20")
    assert code == 0, err
    assert link.is_symlink() and target.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    assert (target.stat().st_mode & 0o777) == 0o640          # the replaced file keeps its permissions
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.html", "real.html"]


def test_help_says_what_out_replaces(run_cli):
    code, out, _ = run_cli("report", "--help")
    text = " ".join(out.split())
    assert code == 0
    for words in ("existing regular file of that name is replaced", "symbolic link is followed",
                  "device, FIFO or socket"):
        assert words in text, words


def test_html_is_autoescaped():
    """The HTML comes from an autoescaped template: text from the data file cannot inject markup."""
    from phugoid.report.document import Document, Paragraph, Section, Table

    doc = Document(title="<script>x</script>", subtitle="a & b", meta={"aircraft_file": '"f".toml'},
                   sections=(Section("S <i>", (Paragraph("<b>bold</b>"), Table(("<h>",), (("<c>",),), id='a"b')),),))
    page = render(doc)
    assert "<script>x" not in page and "&lt;script&gt;x&lt;/script&gt;" in page
    assert "&lt;b&gt;bold&lt;/b&gt;" in page and "<th>&lt;h&gt;</th>" in page
    assert 'id="a"b"' not in page and ('id="a&#34;b"' in page or 'id="a&quot;b"' in page)
    md = render(doc, format="markdown")
    assert "<b>bold</b>" in md                                   # Markdown is text: not escaped


def test_cli_report_embeds_svg_by_default(tmp_path):
    """The command's default figures are SVG (vector), embedded inline: no PNG, nothing fetched."""
    from phugoid.cli.main import main

    out = tmp_path / "b.html"
    assert main(["report", "bizjet", "--all", "--no-envelope", "--out", str(out)]) == 0
    html = out.read_text(encoding="utf-8")
    assert html.count('src="data:image/svg+xml;base64,') >= 2 and "data:image/png" not in html
    assert not re.search(r'(src|href)="(https?:)?//', html)
