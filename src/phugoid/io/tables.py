"""Plain-text tables (no pandas needed), laid out like XV-5A Table 3.7.

:func:`render` lays out every text table of phugoid (modes, approximations, sensitivities,
studies, envelope sweeps): numbers right-aligned, one number format per column
(:func:`format_columns`) and one spelling per heading (:func:`heading`).

The dutch roll's roll/slip ratio phi/v_e is shown in degrees per unit speed of
the chosen unit system (``"imperial"``: deg/(ft/s), as GE (1964) Tables 3.10-3.13
print it; ``"SI"``: deg/(m/s)); no other column of a mode table has a length in its unit.
"""
from __future__ import annotations

import dataclasses
import math
import re

from phugoid.errors import DataError
from phugoid.units import DEG, FT, LBF, SLUG, UNIT_SYSTEMS, factor, label


def _fmt(x, spec="{:.4g}"):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return spec.format(x)


def _num(x):
    """A float cell that :func:`render` writes with the column's format (4 significant digits), or "-"."""
    return "-" if x is None or not math.isfinite(x) else float(x)


def _root(lams):
    l = complex(lams[0])
    if len(lams) == 2:
        return f"{l.real:+.4g} ± j{abs(l.imag):.4g}"
    return f"{l.real:+.4g}"


def _system(units):
    if units not in UNIT_SYSTEMS:
        raise DataError(f"units must be one of {', '.join(UNIT_SYSTEMS)}, got {units!r}", key="units")
    return units


def roll_slip_ratio(mode, units="imperial"):
    """Dutch roll roll/slip ratio phi/v_e in degrees per unit speed of ``units``.

    Parameters
    ----------
    mode : Mode
        A mode of :func:`phugoid.find_modes`; its ``roll_slip_ratio_equivalent``
        [rad per m/s] is converted.
    units : {"imperial", "SI"}
        ``"imperial"``: [deg/(ft/s)] (GE (1964) Tables 3.10-3.13, equal to
        ``mode.roll_slip_ratio_deg_per_ftps``); ``"SI"``: [deg/(m/s)].

    Returns
    -------
    float or None
        None when the mode has no roll/slip ratio (not a dutch roll, or no
        named phi and v states).
    """
    r = mode.roll_slip_ratio_equivalent
    if r is None:
        return None
    return r / DEG * factor("speed", _system(units))


def roll_slip_label(units="imperial"):
    """The unit of :func:`roll_slip_ratio`, e.g. ``"deg/(ft/s)"``."""
    return f"deg/({label('speed', _system(units))})"


def mode_header(units="imperial"):
    """Column titles of :func:`mode_rows`; the last (phi/v) is in ``units``' speed."""
    return HEADER[:-1] + [f"phi/v [{roll_slip_label(units)}]"]


def mode_rows(table, units="imperial"):
    """One row of cells per mode, in the columns of :func:`mode_header` (``units``: phi/v's): text, or
    a float that :func:`render` (or :func:`format_columns`) writes in its column's format."""
    rows = []
    for m in table.modes:
        th = m.t_half_s if m.t_half_s is not None else (-m.t_double_s if m.t_double_s is not None else None)
        rows.append([m.name, _root(m.eigenvalues), _num(m.wn), _fmt(m.zeta, "{:.3f}"), _num(th),
                     _num(m.period_s), _fmt(m.inv_cycles_to_half, "{:.3f}"), _num(m.tau_s),
                     _fmt(roll_slip_ratio(m, units), "{:.3g}")])
    return rows


# the imperial header (GE (1964) Table 3.7's phi/v unit); see mode_header for another system
HEADER = ["mode", "root [1/s]", "omega_n [rad/s]", "zeta", "T1/2|T2 [s]", "P [s]", "1/C1/2", "tau [s]",
          "phi/v [deg/(ft/s)]"]


def render(header, rows, title=""):
    """A plain-text table: numbers right-aligned, one number format per column (:func:`format_columns`).

    Parameters
    ----------
    header : sequence of str
        Column titles, spelled as :func:`heading` spells them ("omega_n [rad/s]", "zeta" ...).
    rows : sequence of sequences
        Cells: text, or numbers (float, int); text that is a plain number ("0.5", "+1.2e-05",
        "4*") is a number too.  "-" or None: no value.
    title : str
        A line above the table.
    """
    header = [heading(h) for h in header]
    cells, numeric = format_columns(header, rows)
    widths = [max(len(h), *(len(r[i]) for r in cells)) if cells else len(h) for i, h in enumerate(header)]

    def line(cols):
        return "  ".join(c.rjust(w) if num else c.ljust(w) for c, w, num in zip(cols, widths, numeric)).rstrip()

    out = [title] if title else []
    out += [line(header), "  ".join("-" * w for w in widths)]
    out += [line(r) for r in cells]
    return "\n".join(out)


def mode_table_text(table, title="", *, units="imperial"):
    """A :class:`~phugoid.linear.modes.ModeTable` as text; ``units`` ("imperial" or "SI") sets phi/v's unit
    (lateral tables only; deg/(ft/s) or deg/(m/s))."""
    rows = mode_rows(table, units)
    hdr = mode_header(units)
    if table.model.axes != "lateral":
        hdr, rows = hdr[:-1], [r[:-1] for r in rows]
    return render(hdr, rows, title) + "\n  (T2, time to double, shown negative as in XV-5A Table 3.7)"


# --- headings and number columns ---------------------------------------------------------
#: One spelling of each heading in every table (text and report): the other spellings met in
#: phugoid's tables -> the one shown.
HEADINGS = {
    "wn [rad/s]": "omega_n [rad/s]", "ωn [rad/s]": "omega_n [rad/s]", "ω_n [rad/s]": "omega_n [rad/s]",
    "ζ": "zeta", "τ [s]": "tau [s]",
    "wn err %": "omega_n error [%]", "ωn error [%]": "omega_n error [%]",
    "zeta err %": "zeta error [%]", "ζ error [%]": "zeta error [%]",
    "tau err %": "tau error [%]", "τ error [%]": "tau error [%]",
}

#: Significant digits of a number given as a float (not as text) in a table cell.
DEFAULT_DIGITS = 4
#: A column whose non-zero magnitudes span more than this ratio is written in scientific notation.
SCIENTIFIC_SPAN = 1e5

_NUMBER = re.compile(r"^([+-]?)(\d+\.?\d*|\.\d+)(?:[eE]([+-]?\d+))?(\*?)$")
_MISSING = {"", "-", "none", "nan"}
_NUMERIC_TEXT = re.compile(r"^[+-]?(\d[\d,]*\.?\d*|\.\d+)(e[+-]?\d+)?( ± j\d+\.?\d*(e[+-]?\d+)?)?\*?$")


def heading(text) -> str:
    """The one spelling of a column heading (:data:`HEADINGS`), e.g. ``"ωn [rad/s]"`` -> ``"omega_n [rad/s]"``;
    the heading suffixed by an axis (``"dutch roll ωn [rad/s]"``) too."""
    t = str(text)
    if t in HEADINGS:
        return HEADINGS[t]
    for old, new in HEADINGS.items():
        if t.endswith(" " + old):
            return t[: -len(old)] + new
    return t


def _parse(cell):
    """(value, significant digits, decimals or None for scientific, sign given, suffix) of a number cell,
    or None for text.  A float has :data:`DEFAULT_DIGITS` digits."""
    if isinstance(cell, bool):
        return None
    if isinstance(cell, int):
        return float(cell), len(str(abs(cell))), 0, cell < 0, ""
    if isinstance(cell, float):
        return (cell, DEFAULT_DIGITS, None, False, "") if math.isfinite(cell) else None
    m = _NUMBER.match(str(cell).strip())
    if m is None:
        return None
    sign, mant, exp, star = m.groups()
    digits = mant.replace(".", "").lstrip("0")
    decimals = None if exp is not None else (len(mant.split(".", 1)[1]) if "." in mant else 0)
    return float(f"{sign}{mant}" + (f"e{exp}" if exp else "")), len(digits), decimals, sign == "+", star


def _looks_numeric(cell) -> bool:
    """A number with a mark (``0.8*``), a root ``-0.1 ± j2``, ``S.L.`` or ``inf``: right-aligned as it is."""
    t = str(cell).strip()
    return bool(_NUMERIC_TEXT.match(t)) or t in ("S.L.", "inf", "-inf", "+inf")


def _missing(cell) -> bool:
    return cell is None or (isinstance(cell, float) and not math.isfinite(cell)) or \
        str(cell).strip().lower() in _MISSING


def _fixed(x, digits, plus, e_max):
    """``x`` in fixed notation with ``digits`` significant digits (a zero: the decimals of the largest)."""
    sign = "+" if plus else ""
    if x == 0.0:
        return f"{x:{sign}.{max(0, digits - 1 - e_max)}f}"
    e = math.floor(math.log10(abs(x)))
    d = max(0, digits - 1 - e)
    text = f"{x:{sign}.{d}f}"
    if d > 0 and abs(float(text)) >= 10.0 ** (e + 1):   # rounded up a decade: one decimal fewer
        text = f"{x:{sign}.{d - 1}f}"
    return text


def format_column(cells):
    """The cells of one column written in one format, and whether it is a number column.

    A number column (every cell a number or no value, "-") is right-aligned.  Its cells are
    rewritten unless they already share one fixed format (the same decimals, e.g. ``{:.3f}``):
    every number gets the column's significant digits (the most any cell has; 4 for a float),
    in fixed notation (``4.000``, not ``4``), or, when the column's non-zero magnitudes span more
    than :data:`SCIENTIFIC_SPAN`, the whole column in scientific notation.  A sign ``+`` given to
    one number is given to all.  A column of text that starts like numbers (roots
    ``-0.1 ± j2``, ``S.L.``) is right-aligned as it is; any other text column is left-aligned.

    Returns
    -------
    cells : list of str
    numeric : bool
        Right-align the column.
    """
    parsed = [None if _missing(c) else _parse(c) for c in cells]
    shown = ["-" if c is None or (isinstance(c, float) and not math.isfinite(c)) else str(c) for c in cells]
    numbers = [p for p, c in zip(parsed, cells) if p is not None]
    texts = [c for p, c in zip(parsed, cells) if p is None and not _missing(c)]
    if texts or not numbers:                    # text, or no value at all ("-" right-aligned)
        return shown, all(_looks_numeric(c) for c in texts)
    decimals = {p[2] for p in numbers}
    if len(decimals) == 1 and None not in decimals and all(isinstance(c, str) for c in cells if not _missing(c)):
        return shown, True                      # already one fixed format
    digits = max(1, max(p[1] for p in numbers))
    plus = any(p[3] for p in numbers)
    mags = [abs(p[0]) for p in numbers if p[0] != 0.0]
    e_max = math.floor(math.log10(max(mags))) if mags else 0
    scientific = bool(mags) and max(mags) / min(mags) > SCIENTIFIC_SPAN
    out = []
    for p, text in zip(parsed, shown):
        if p is None:
            out.append(text)
            continue
        x = p[0]
        body = f"{x:{'+' if plus else ''}.{digits - 1}e}" if scientific else _fixed(x, digits, plus, e_max)
        out.append(body + p[4])
    return out, True


def format_columns(header, rows):
    """Every column of ``rows`` through :func:`format_column`: (rows of str, numeric flag per column)."""
    n = len(header)
    cols = [[r[i] if i < len(r) else None for r in rows] for i in range(n)]
    done = [format_column(c) for c in cols]
    cells = [[done[i][0][k] for i in range(n)] for k in range(len(rows))]
    return cells, [d[1] for d in done]


#: SI symbol -> (imperial unit, its size in SI units; exact factors of :mod:`phugoid.units`)
_IMPERIAL = {"m": ("ft", FT), "N": ("lbf", LBF), "kg": ("slug", SLUG), "Pa": ("lbf/ft^2", LBF / FT ** 2)}


def display_unit(unit: str, units: str = "SI") -> tuple[str, float]:
    """(unit shown, factor) of an SI ``unit`` in unit system ``units``: shown value = SI value x factor.

    In the imperial system metres become feet and newtons pounds-force wherever they stand
    and kilograms slugs (``m/s`` -> ``ft/s``, ``(m/s)/(rad)`` -> ``(ft/s)/(rad)``, ``(rad)/(m/s)``,
    ``N s/m`` -> ``lbf s/ft``, ``kg m^2`` -> ``slug ft^2``, ``Pa`` -> ``lbf/ft^2``);
    angles stay in radians and a unit with neither is returned as it is, with factor 1.
    Exact factors of :mod:`phugoid.units` (NIST SP 811).
    """
    _system(units)
    if units == "SI" or not unit:
        return unit, 1.0
    factor_total, pieces = 1.0, []
    stack, pending = [1], False           # sign of the group (1 multiplies, -1 divides); "/" seen
    for tok in re.findall(r"[A-Za-z]+(?:\^\d+)?|\(|\)|/|[^A-Za-z()/]+", unit):
        if tok == "(":
            stack.append(-stack[-1] if pending else stack[-1])
            pending = False
        elif tok == ")":
            if len(stack) > 1:
                stack.pop()
        elif tok == "/":
            pending = True
        elif tok[0].isalpha():
            sym, _, power = tok.partition("^")
            sign = -stack[-1] if pending else stack[-1]
            pending = False
            if sym in _IMPERIAL:
                name, size = _IMPERIAL[sym]
                k = size ** int(power or 1)
                factor_total *= 1.0 / k if sign > 0 else k
                tok = name + (f"^{power}" if power else "")
        pieces.append(tok)
    return "".join(pieces), factor_total


def transfer_function_in_units(tf, units):
    """Transfer function ``tf`` (:class:`phugoid.linear.transfer.TransferFunction`) with its output and
    input in the unit system ``units``.

    G(s) = y(s)/u(s) in display units is the SI G(s) times f_y / f_u, f the factor of
    :func:`display_unit` (1/0.3048 for a speed in ft/s): the numerator, the
    high-frequency and the DC gains scale by it, the zeros and poles do not.
    """
    out_unit, fy = display_unit(tf.output_unit, units)
    in_unit, fu = display_unit(tf.input_unit, units)
    k = fy / fu
    if k == 1.0 and (out_unit, in_unit) == (tf.output_unit, tf.input_unit):
        return tf
    return dataclasses.replace(tf, numerator=tf.numerator * k, gain=tf.gain * k, dc_gain=tf.dc_gain * k,
                               output_unit=out_unit, input_unit=in_unit)
