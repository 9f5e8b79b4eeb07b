"""The explorer's tables as HTML text: modes with their Levels, sensitivities, notes and errors.

Pure functions of a :class:`~phugoid.explore.compute.Snapshot` (no web stack), so the page's
numbers are tested without a browser.  Every cell the browser test reads has an id:
``wn-MODE``, ``zeta-MODE``, ``level-MODE`` ... (MODE: ``short_period``, ``phugoid``,
``dutch_roll``, ``roll``, ``spiral``); a Level cell has the class ``level-1`` ... ``level-4``
(worse than Level 3) or ``level-none``, which sets its colour (:data:`LEVEL_COLOURS`).
"""
from __future__ import annotations

import html
import math

from phugoid.explore.compute import Snapshot, mode_rows

__all__ = ["LEVEL_COLOURS", "STYLE", "mode_table_html", "sensitivity_html", "message_html", "fmt"]

#: Background of a Level cell: Level 1 green, 2 amber, 3 orange, worse than 3 red, not graded grey.
LEVEL_COLOURS = {1: "#b7e1b0", 2: "#ffe08a", 3: "#ffb27a", 4: "#f28b82", None: "#e0e0e0"}

STYLE = ("<style>table.ph{border-collapse:collapse;font:13px sans-serif}"
         "table.ph td,table.ph th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
         "table.ph th{background:#f4f4f4}table.ph td.name{text-align:left}"
         + "".join(f"td.level-{k if k else 'none'}{{background:{c}}}" for k, c in LEVEL_COLOURS.items())
         + ".ph-error{color:#a00;font:13px sans-serif}.ph-note{color:#555;font:12px sans-serif}</style>")


def fmt(x, spec="{:.4g}") -> str:
    """A number as shown (``-`` for None or not finite)."""
    if x is None:
        return "-"
    x = float(x)
    return spec.format(x) if math.isfinite(x) else "-"


def _level_text(level) -> str:
    return "-" if level is None else (">3" if level > 3 else str(level))


def mode_table_html(snap: Snapshot) -> str:
    """The mode table: eigenvalue, omega_n, zeta, T1/2 or T2, period, Level and margin per mode."""
    head = ("mode", "eigenvalue [1/s]", "omega_n [rad/s]", "zeta", "T1/2 or T2 [s]", "period [s]", "Level",
            "margin")
    out = [STYLE, '<table class="ph" id="mode-table"><tr>' + "".join(f"<th>{h}</th>" for h in head) + "</tr>"]
    for r in mode_rows(snap):
        lam = r.eigenvalue
        eig = f"{lam.real:.4g} &plusmn; {abs(lam.imag):.4g}j" if r.wn is not None else f"{lam.real:.4g}"
        if r.t_half_s is not None:
            t = f"T1/2 {fmt(r.t_half_s)}"
        elif r.t_double_s is not None:
            t = f"T2 {fmt(r.t_double_s)}"
        else:
            t = "-"
        unit = "" if r.margin_unit in ("-", "") else f" {r.margin_unit}"
        margin = "-" if r.margin is None else f"{r.margin:+.3g}{unit} ({r.criterion})"
        key = html.escape(r.name)
        cls = f"level-{r.level if r.level is None or r.level <= 3 else 4}" if r.level is not None else "level-none"
        out.append(f'<tr><td class="name">{key}</td><td>{eig}</td><td id="wn-{key}">{fmt(r.wn)}</td>'
                   f'<td id="zeta-{key}">{fmt(r.zeta)}</td><td id="time-{key}">{t}</td>'
                   f'<td id="period-{key}">{fmt(r.period_s)}</td>'
                   f'<td id="level-{key}" class="{cls}">{_level_text(r.level)}</td>'
                   f'<td id="margin-{key}">{margin}</td></tr>')
    out.append("</table>")
    q = snap.quality
    if q is not None:
        out.append(f'<div class="ph-note">{q.specification}, class {html.escape(q.aircraft_class)}, category '
                   f'{html.escape(q.category)}; margin: to the nearest Level-1 boundary of the criterion that '
                   f'sets the Level (positive inside Level 1)</div>')
    return "".join(out)


def sensitivity_html(snap: Snapshot, *, top: int = 10) -> str:
    """The ``top`` parameters the selected mode's eigenvalue is most sensitive to (normalised)."""
    s = snap.sensitivities
    if s is None:
        return STYLE + '<div class="ph-note">no sensitivities for this mode</div>'
    by = s.default_rank()
    lam = complex(s.mode.eigenvalue)
    head = ("parameter", "value", f"p d{by}/dp", "d lambda/dp")
    out = [STYLE, f'<div class="ph-note">{html.escape(s.mode.name)}: lambda = {lam.real:.4g} '
                  f'{lam.imag:+.4g}j 1/s; ranked by p d{by}/dp, the change per unit fractional change of '
                  f'the parameter</div>',
           '<table class="ph" id="sensitivity-table"><tr>' + "".join(f"<th>{h}</th>" for h in head) + "</tr>"]
    for row in s.ranked(by, top=top):
        dl = row.dlambda
        out.append(f'<tr><td class="name">{html.escape(row.parameter)}</td><td>{fmt(row.value)}</td>'
                   f'<td>{fmt(row.normalised(by), "{:+.3g}")}</td>'
                   f'<td>{dl.real:+.3g} {dl.imag:+.3g}j</td></tr>')
    out.append("</table>")
    return "".join(out)


def message_html(errors=(), notes=()) -> str:
    """Errors (one line each, red, id ``error``) and notes (grey)."""
    out = [STYLE]
    out += [f'<div class="ph-error" id="error">{html.escape(" ".join(str(e).split()))}</div>' for e in errors]
    out += [f'<div class="ph-note">{html.escape(str(n))}</div>' for n in notes]
    return "".join(out)
