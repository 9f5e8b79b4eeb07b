"""`phugoid report --sections` (issue 16, item 5): the default report unchanged, the optional frequency,
feedback and turbulence sections in HTML and Markdown, their figures the same bytes from worker processes
as from the serial path, bad names refused in one line, and notes where a section cannot be made.
"""
from __future__ import annotations

import base64
import re

import numpy as np
import pytest

import phugoid
from phugoid.errors import DataError
from phugoid.report import build_report, render
from phugoid.report.build import DEFAULT_SECTIONS, OPTIONAL_SECTIONS, SECTIONS, select_sections

pytest.importorskip("matplotlib")

#: Section titles of the default report of the 747 at cruise_low, as the report had them before
#: ``--sections`` existed (regression list, copied from that report's headings).
DEFAULT_HEADINGS = [
    (0, "Aircraft data and sources", "aircraft"),
    (0, "Condition cruise_low: Cruise (low), 20,000 ft, M 0.65", "condition-cruise_low"),
    (1, "Flight condition and trim", "trim-cruise_low"),
    (1, "Modes", "modes-cruise_low"),
    (1, "Approximations and their errors", "approx-cruise_low"),
    (1, "Transfer functions", "tf-cruise_low"),
    (1, "Time responses", "responses-cruise_low"),
    (1, "Pole map", "poles-cruise_low"),
    (1, "Flying qualities (MIL-F-8785C)", "fq-cruise_low"),
    (0, "Flying-qualities summary", "qualities-summary"),
    (0, "Validity of the analysis", "validity"),
]

NEW_HEADINGS = ("Frequency response and pitch bandwidth", "Feedback: pitch-rate and yaw dampers",
                "Turbulence (MIL-F-8785C)")
NEW_FIGURES = ("fig-bode-cruise_low-theta", "fig-bode-cruise_low-q", "fig-bode-cruise_low-r-p",
               "fig-locus-cruise_low-q-elevator", "fig-locus-cruise_low-r-rudder", "fig-gust-psd-cruise_low")
NEW_TABLES = ("margins-cruise_low", "bandwidth-cruise_low", "bandwidth-levels-cruise_low",
              "locus-cruise_low-q-elevator", "locus-cruise_low-r-rudder", "gust-rms-cruise_low-longitudinal",
              "gust-rms-cruise_low-lateral", "gust-sigma-cruise_low")


def _headings(doc):
    return [(d, s.title, s.anchor) for d, s in doc.walk()]


def test_select_sections():
    assert select_sections(None) == DEFAULT_SECTIONS == select_sections("default")
    assert set(DEFAULT_SECTIONS) | set(OPTIONAL_SECTIONS) == set(SECTIONS)
    assert select_sections("all") == tuple(SECTIONS)
    # the report's order whatever the order given, each once, spaces and case ignored
    assert select_sections(" Gust, frequency,gust ") == ("frequency", "gust")
    assert select_sections(["default", "feedback"]) == tuple(n for n in SECTIONS
                                                             if n not in ("frequency", "gust", "uncertainty"))
    for bad in ("nosuch", "frequency,nosuch", "", " , "):
        with pytest.raises(DataError) as exc:
            select_sections(bad)
        assert "\n" not in str(exc.value) and "frequency, feedback, gust" in str(exc.value)


def test_default_report_unchanged():
    doc = build_report("boeing747", ["cruise_low"], figures=False, envelope=False)
    assert _headings(doc) == DEFAULT_HEADINGS
    for same in ("default", DEFAULT_SECTIONS, "notes,envelope,qualities,poles,responses,transfer,approx,modes,"
                                               "trim,data"):
        other = build_report("boeing747", ["cruise_low"], figures=False, envelope=False, sections=same)
        assert render(other) == render(doc)
    assert not any(h in render(doc) for h in NEW_HEADINGS)
    only = build_report("boeing747", ["cruise_low"], figures=False, sections="data,notes")
    assert [t for _, t, _ in _headings(only)] == ["Aircraft data and sources", "Validity of the analysis"]


@pytest.fixture(scope="module")
def new_sections_html(tmp_path_factory):
    """``phugoid report boeing747 -c cruise_low --sections frequency,feedback,gust`` (two figure workers)."""
    from phugoid.cli.main import main

    out = tmp_path_factory.mktemp("sections") / "r.html"
    assert main(["report", "boeing747", "-c", "cruise_low", "--sections", "frequency,feedback,gust",
                 "--out", str(out), "--dpi", "40", "--jobs", "2", "--figure-format", "png"]) == 0
    return out.read_text(encoding="utf-8")


def test_new_sections_html(new_sections_html):
    html = new_sections_html
    assert "Sections not available" not in html
    for h in NEW_HEADINGS:
        assert f">{h}</h3>" in html, h
    ids = set(re.findall(r'\bid="([^"]+)"', html))
    for i in NEW_FIGURES + NEW_TABLES:
        assert i in ids, i
    assert "Modes</h3>" not in html and "Aircraft data and sources" not in html
    assert html.count('<img src="data:image/png;base64,') == len(NEW_FIGURES)
    # the bandwidth grade is marked unverified, with the reason
    levels = html[html.index('id="bandwidth-levels-cruise_low"'):]
    levels = levels[:levels.index("</table>")]
    assert levels.count("(boundaries unverified)") == 2
    assert "bandwidth boundaries unverified" in html and "TODO: Check these values" in html
    assert "MIL-STD-1797A pitch bandwidth (boundaries unverified)" in html      # the subtitle


def test_new_sections_markdown_same_figures(new_sections_html):
    """The Markdown report (serial path) holds the same headings, notes and figure bytes as the HTML
    drawn by two worker processes."""
    doc = build_report("boeing747", ["cruise_low"], dpi=40, jobs=1, sections="gust,feedback,frequency")
    assert doc.problems == ()
    md = render(doc, format="markdown")
    for h in NEW_HEADINGS:
        assert f"\n### {h}\n" in md, h
    assert md.count("](data:image/png;base64,") == len(NEW_FIGURES)
    assert "| A | 2 (boundaries unverified) |" in md and "| C | 2 (boundaries unverified) |" in md
    assert {f.id for f in doc.figures()} == set(NEW_FIGURES)
    html_figs = [base64.b64decode(m) for m in re.findall(r'src="data:image/png;base64,([^"]+)"', new_sections_html)]
    assert html_figs == [f.data for f in doc.figures()]
    rms = next(t for t in doc.tables() if t.id == "gust-rms-cruise_low-longitudinal")
    assert rms.header == ("output", "unit", "RMS, light", "RMS, moderate", "RMS, severe")
    assert dict((r[0], r[1]) for r in rms.rows)["n_z"] == "g"
    assert dict((r[0], r[1]) for r in rms.rows)["alpha"] == "deg"


def test_bad_section_names_one_line(run_cli, tmp_path):
    out = tmp_path / "r.html"
    for words in ("frequency,nosuch", ""):
        code, stdout, err = run_cli("report", "boeing747", "-c", "cruise_low", "--sections", words, "--out", str(out))
        assert code == 2
        assert err.count("\n") == 1 and err.startswith("phugoid: error:"), err
        assert "data, trim, modes" in err and "frequency, feedback, gust" in err
        assert not out.exists()


def test_matrix_aircraft_all_sections(run_cli, tmp_path):
    """bizjet (state matrix given, longitudinal only, no altitude or airspeed): notes, not a crash."""
    out = tmp_path / "biz.md"
    code, stdout, err = run_cli("report", "bizjet", "--all", "--sections", "all", "--out", str(out), "--dpi", "30")
    assert code == 0, err
    md = out.read_text(encoding="utf-8")
    assert "Sections not available" not in md
    for h in NEW_HEADINGS:
        assert f"### {h}" in md
    assert "Yaw damper: no lateral data at this condition" in md
    assert "the condition has no altitude" in md
    assert "no lateral data at this condition: no r/rudder, p/aileron response" in md
    assert "(boundaries unverified)" in md


def test_gain_range_meets_its_rule():
    """The stated rule: at K_t the short period's damping ratio is the target 2 zeta_0 (at most 1), checked on
    the closed loop's own modes (close_loop + find_modes), and the locus ends at 3 K_t."""
    from phugoid.linear.feedback import close_loop
    from phugoid.report.feedback import gain_range

    lon = phugoid.longitudinal_model(phugoid.load_aircraft("boeing747"), "cruise_low")
    k_max, k_t, zeta0, zeta_t, how = gain_range(lon, "q", "elevator", "short_period")
    sp0 = phugoid.find_modes(lon).get("short_period")
    assert zeta0 == pytest.approx(sp0.zeta, rel=1e-9)
    assert zeta_t == pytest.approx(min(2 * sp0.zeta, 1.0), rel=1e-12)
    sp = phugoid.find_modes(close_loop(lon, "q", "elevator", k_t)).get("short_period")
    assert sp.zeta == pytest.approx(zeta_t, abs=5e-3)     # linear interpolation between search gains
    assert k_max == pytest.approx(3 * k_t, rel=0.05) and "3 K_t" in how
    assert np.isfinite(k_max) and k_max > 0
