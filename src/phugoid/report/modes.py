"""Report sections on the modes and their flying qualities: mode tables, pole map, MIL-F-8785C verdicts.

The modes are those of :func:`phugoid.linear.modes.find_modes` (eigenvalues
of the controls-fixed state matrix, named by their shape; the mode metrics
are in :mod:`phugoid.core.eigen`); the verdicts are those of
:func:`phugoid.qualities.evaluate_modes`, with the MIL-F-8785C limits of
``docs/flying-qualities.md``.  Both are computed once per condition by the
:class:`~phugoid.report.context.ReportContext` and shown here per condition
and, in the flying-qualities summary, for all conditions with the
short-period (CAP) and dutch-roll charts.
"""
from __future__ import annotations

from functools import partial

from phugoid.errors import PhugoidError
from phugoid.io.tables import format_columns, mode_header, mode_rows
from phugoid.qualities import MODES, format_band
from phugoid.report.context import MODE_TITLES, ReportContext, fmt, level_cells
from phugoid.report.document import Note, Table, slug

__all__ = ["mode_blocks", "pole_blocks", "qualities_blocks", "qualities_summary_blocks"]


def mode_blocks(ctx: ReportContext, cond):
    """"Modes": one table per axis, laid out like GE (1964), Table 3.7."""
    blocks = []
    for axis, tab in ctx.mode_tables(cond).items():
        rows = mode_rows(tab, ctx.units)          # phi/v in the report's unit system
        hdr = list(mode_header(ctx.units))
        if axis != "lateral":
            hdr, rows = hdr[:-1], [r[:-1] for r in rows]
        rows, _ = format_columns(hdr, rows)       # one number format per column
        rows = [[r[0].replace("_", " ")] + r[1:] for r in rows]
        notes = [m.note for m in tab.modes if m.note and m.name == "aperiodic"]
        blocks.append(Table(tuple(hdr), tuple(tuple(r) for r in rows),
                            caption=f"{axis.capitalize()} modes ({tab.model.form} form, controls fixed)",
                            id=f"modes-{slug(cond.name)}-{axis}",
                            footnote="T1/2|T2: time to half amplitude, or time to double shown negative "
                                     "(as in GE (1964), Table 3.7)." + (f" {notes[0]}." if notes else "")))
    if not blocks:
        blocks.append(Note("no longitudinal or lateral model at this condition", "missing"))
    return blocks


def pole_blocks(ctx: ReportContext, cond):
    """"Pole map": the roots of every axis in the s-plane."""
    from phugoid.plotting import pole_map_plot

    tabs = ctx.mode_tables(cond)
    if not tabs:
        return [Note("no model at this condition", "missing")]
    return [ctx.fig(partial(pole_map_plot, list(tabs.values()), labels=list(tabs), annotate="all",
                            title=f"{ctx.ac.name}/{cond.name}: poles"),
                    f"Poles of the {' and '.join(tabs)} models in the s-plane",
                    id=f"fig-poles-{slug(cond.name)}")]


def qualities_blocks(ctx: ReportContext, cond):
    """"Flying qualities (MIL-F-8785C)" of one condition: every criterion with its value, Level and limits."""
    rep = ctx.quality_report(cond)
    rows, levels = [], {}
    for c in rep.entries():
        bands = {lv: (lo, hi) for lv, lo, hi in c.limits}
        r = len(rows)
        rows.append((MODE_TITLES.get(c.mode, c.mode) if c.criterion != "overall" else "",
                     c.criterion + ("" if c.verified else " *"), c.value_text(),
                     c.level_text(), fmt(c.margin, "{:+.4g}"),
                     *(format_band(bands.get(lv), unicode=True) for lv in (1, 2, 3)), c.paragraph))
        levels[(r, 3)] = c.level
    blocks = [Table(("mode", "criterion", "value", "Level", "margin to Level 1", "Level 1", "Level 2", "Level 3",
                     "paragraph"), tuple(rows),
                    caption=f"MIL-F-8785C verdicts, class {rep.aircraft_class}, category {rep.category}",
                    id=f"qualities-{slug(cond.name)}", levels=levels,
                    footnote="Margin: signed distance to the nearest Level-1 boundary in the criterion's "
                             "unit (positive inside Level 1). * limits not verified against the "
                             "specification's text (docs/flying-qualities.md).")]
    for n in rep.notes:
        blocks.append(Note(n))
    return blocks


def qualities_summary_blocks(ctx: ReportContext):
    """"Flying-qualities summary": the worst Level of each mode per condition, and the criterion charts."""
    from phugoid.plotting.envelope import cap_chart, dutch_roll_chart

    rows, levels = [], {}
    sp_pts, dr_pts = [], []
    for cond in ctx.conds:
        try:
            rep = ctx.quality_report(cond)
        except PhugoidError as exc:
            rows.append((cond.name, "-", *(["-"] * len(MODES)), " ".join(str(exc).split())))
            continue
        cells = level_cells(rep, MODES, len(rows), levels)
        rows.append((cond.name, f"{rep.aircraft_class}/{rep.category}", *cells,
                     "; ".join(rep.notes) or ""))
        tabs = ctx.mode_tables(cond)
        sp = tabs.get("longitudinal").get("short_period") if "longitudinal" in tabs else None
        if sp is not None and sp.wn and ctx.n_alpha.get(cond.name):
            sp_pts.append((cond.name, ctx.n_alpha[cond.name], sp.wn, ctx.class_category(cond)))
        dr = tabs.get("lateral").get("dutch_roll") if "lateral" in tabs else None
        if dr is not None and dr.wn:
            dr_pts.append((cond.name, dr.wn, dr.zeta, ctx.class_category(cond)))
    blocks = [Table(("condition", "class/category", *(MODE_TITLES[m] for m in MODES), "notes"),
                    tuple(rows), caption="Worst MIL-F-8785C Level of each mode (1 best; >3 worse than Level 3)",
                    id="qualities-summary-table", levels=levels)]
    for pts, chart, what in ((sp_pts, cap_chart, "short-period frequency (CAP)"),
                             (dr_pts, dutch_roll_chart, "dutch roll")):
        groups: dict = {}
        for p in pts:
            groups.setdefault(p[3], []).append(p[:3])
        for (cls, cat), g in groups.items():
            kw = {"cap_form": ctx.cap_form} if chart is cap_chart else {}
            blocks.append(ctx.fig(partial(chart, g, aircraft_class=cls, category=cat, **kw),
                                  f"Flying qualities, {what}: class {cls}, category {cat}",
                                  id=f"fig-fq-{slug(what)}-{slug(cat)}"))
    return blocks
