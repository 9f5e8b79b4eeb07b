"""Text tables (issue 15, "Tables"): numbers right-aligned, one number format per column, one
spelling of each heading.

Checked on the tables of ``phugoid modes``, ``qualities``, ``approx``, a sweep's ``table_text``
and ``phugoid study``: every number column ends at the same character, no column mixes fixed
and scientific notation, and a column with decimals writes 4 as ``4.000``, not ``4``.  The
rules themselves are checked on hand-made columns (the expected cells written out by hand).
"""
import re

import pytest

import phugoid
from phugoid.io.tables import HEADINGS, display_unit, format_column, heading, render
from phugoid.units import FT, LBF, SLUG

_NUM = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?\*?$")


def _tables(out: str):
    """(header, rows of (cell, end column)) of every table in ``out``: a line of dash runs under a header."""
    lines = out.splitlines()
    found = []
    for k, line in enumerate(lines):
        if k == 0 or not line.strip() or set(line.replace(" ", "")) != {"-"}:
            continue
        spans = [(m.start(), m.end()) for m in re.finditer(r"-+", line)]
        rows = []
        for row in lines[k + 1:]:
            if not row.strip() or row.startswith(("  (", "  T2", "note:", "*", "  dutch roll")):
                break
            rows.append([(row[a:b if i + 1 < len(spans) else None].strip(), a, b) for i, (a, b) in enumerate(spans)])
        found.append((lines[k - 1], spans, rows, [l for l in lines[k + 1:k + 1 + len(rows)]]))
    return found


def _check_columns(out: str, min_tables=1):
    tables = _tables(out)
    assert len(tables) >= min_tables, out
    n_numeric = 0
    for head, spans, rows, raw in tables:
        for i, (a, b) in enumerate(spans):
            cells = [r[i][0] for r in rows]
            nums = [c for c in cells if _NUM.match(c)]
            if not nums or any(c and c != "-" and not _NUM.match(c) for c in cells):
                continue
            n_numeric += 1
            for line, c in zip(raw, cells):
                if c:   # right-aligned: the cell ends where the column's dashes end
                    assert line[:b].rstrip().endswith(c) and len(line[:b].rstrip()) == b, (head, line, c)
            sci = {"e" in c for c in nums}
            assert len(sci) == 1, f"mixed notation in column {i} of {head!r}: {nums}"
            if any("." in c for c in nums):
                for c in nums:
                    assert "." in c or "e" in c or abs(float(c.rstrip("*"))) >= 1000, (head, nums)
    assert n_numeric >= 2
    return tables


def test_modes_table(run_cli):
    code, out, err = run_cli("modes", "boeing747", "-c", "cruise_high")
    assert code == 0, err
    tables = _check_columns(out, min_tables=2)
    assert all("omega_n [rad/s]" in t[0] and " zeta " in t[0] for t in tables)


def test_qualities_table(run_cli):
    code, out, err = run_cli("qualities", "boeing747", "-c", "cruise_high")
    assert code == 0, err
    _check_columns(out)


def test_approx_table(run_cli):
    for axes in ("longitudinal", "lateral"):
        code, out, err = run_cli("approx", "boeing747", "-c", "cruise_high", "--axes", axes)
        assert code == 0, err
        tables = _check_columns(out, min_tables=2)
        assert "omega_n error [%]" in tables[1][0] and "wn" not in tables[1][0]


def test_sweep_table_text():
    ac = phugoid.load_aircraft("xv5a")
    res = phugoid.sweep(ac, mach=[0.6, 0.7, 0.8], altitude=[0.0, 6096.0], method="interpolate")
    for axis in ("longitudinal", "lateral"):
        text = res.table_text(axis)
        _check_columns(text)
        assert "omega_n [rad/s]" in text and "ωn" not in text


def test_study_table(run_cli):
    code, out, err = run_cli("study", "boeing747", "-c", "cruise_high", "--vary", "airspeed=200:260:20")
    assert code == 0, err
    _check_columns(out, min_tables=2)


# --- the rules, on hand-made columns ------------------------------------------------------
def test_significant_digits_kept_and_padded():
    # %.4g cells of one column: 4 is 4.000, 12.35 stays, 0.0712 (three digits shown) is 0.07120
    cells, numeric = format_column(["0.8123", "4", "12.35", "0.0712", "-"])
    assert numeric and cells == ["0.8123", "4.000", "12.35", "0.07120", "-"]


def test_fixed_format_column_kept():
    cells, numeric = format_column(["0.355", "0.050", "1.000"])       # one {:.3f} format already
    assert numeric and cells == ["0.355", "0.050", "1.000"]


def test_wide_column_is_scientific_throughout():
    cells, _ = format_column([265.48, 2.8854e5, 4.49e7, 0.01])
    assert all("e" in c for c in cells) and cells[0] == "2.655e+02"


def test_no_exponent_halfway_down():
    cells, _ = format_column(["1.234e-05", "0.5", "0.01"])           # span 4e4 < 1e5: fixed
    assert cells == ["0.00001234", "0.5000", "0.01000"]


def test_sign_and_marks():
    # the most digits any cell shows (2, "1.5") for all; a "+" given once is given to all; "*" kept
    cells, _ = format_column(["+0.05", "-1.5", "2*"])
    assert cells == ["+0.050", "-1.5", "+2.0*"]


def test_render_right_aligns_numbers_left_aligns_text():
    text = render(["mode", "wn [rad/s]"], [["phugoid", 0.0347], ["short_period", 1.322]])
    lines = text.splitlines()
    assert lines[0] == "mode          omega_n [rad/s]"
    assert lines[2] == "phugoid               0.03470"
    assert lines[3] == "short_period            1.322"


def test_one_spelling_per_heading():
    assert heading("ωn [rad/s]") == heading("wn [rad/s]") == "omega_n [rad/s]"
    assert heading("ζ") == "zeta" and heading("dutch roll ωn [rad/s]") == "dutch roll omega_n [rad/s]"
    assert set(HEADINGS.values()) <= {"omega_n [rad/s]", "zeta", "tau [s]", "omega_n error [%]",
                                      "zeta error [%]", "tau error [%]"}


@pytest.mark.parametrize("unit, shown, factor", [
    # exact factors, NIST SP 811: 1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N, 1 slug = 1 lbf s^2/ft
    ("m/s", "ft/s", 1 / FT), ("m", "ft", 1 / FT), ("m/s^2", "ft/s^2", 1 / FT), ("N", "lbf", 1 / LBF),
    ("(m/s)/(rad)", "(ft/s)/(rad)", 1 / FT), ("(rad)/(m/s)", "(rad)/(ft/s)", FT), ("kg m^2", "slug ft^2",
                                                                                  1 / (SLUG * FT ** 2)),
    ("N s/m", "lbf s/ft", FT / LBF), ("Pa", "lbf/ft^2", FT ** 2 / LBF), ("rad/s", "rad/s", 1.0),
    ("(g)/(rad)", "(g)/(rad)", 1.0)])
def test_display_unit(unit, shown, factor):
    assert display_unit(unit, "SI") == (unit, 1.0)
    u, f = display_unit(unit, "imperial")
    assert u == shown and f == pytest.approx(factor, rel=1e-14)
