"""Report section "Flight envelope": the modes and their Levels over a Mach-altitude sweep.

The sweep is :func:`phugoid.envelope.sweep.sweep` (batched eigenvalues and
mode naming of :mod:`phugoid.core.modal`, derivatives interpolated by
:mod:`phugoid.core.envelope`).  When the conditions form a Mach-altitude grid
the derivatives are interpolated over :func:`envelope_grid`; otherwise each
condition's derivatives are held and the Mach number is varied around it.
One chart per mode (with the MIL-F-8785C bands), the mode tables laid out
like GE (1964), Table 3.7, and the Levels over the grid.
"""
from __future__ import annotations

import dataclasses
import math
from functools import partial

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.envelope.sweep import sweep
from phugoid.envelope.tabulated import table_data
from phugoid.errors import PhugoidError
from phugoid.qualities import MODES
from phugoid.report.context import MODE_TITLES, ReportContext, level_cells
from phugoid.report.document import Note, Paragraph, Table, slug
from phugoid.units import FT

__all__ = ["envelope_blocks", "envelope_grid", "envelope_levels"]

_T2_FOOTNOTE = "T2 (time to double) shown negative, as in GE (1964)."


def envelope_grid(aircraft: Aircraft, data, *, units: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Mach numbers and altitudes [m] of the report's envelope charts.

    Mach: from 0.2 below the lowest tabulated Mach number (not below 0.1)
    to the highest one, in steps of 0.025; altitudes: sea level to two
    steps above the highest tabulated altitude, in steps of 10,000 ft
    (3,000 m in SI units), plus the tabulated ones.

    Parameters
    ----------
    aircraft : Aircraft
    data : phugoid.envelope.tabulated.TableData
        The aircraft's Mach-altitude table (``mach_nodes``, ``altitude_nodes`` [m]).
    units : {"SI", "imperial"}, optional
        Unit system of the charts, which sets the altitude step; default the aircraft file's.

    Returns
    -------
    mach, altitude : ndarray
        Mach numbers [-] and altitudes [m], ascending.
    """
    mn, mx = float(np.min(data.mach_nodes)), float(np.max(data.mach_nodes))
    lo = max(0.1, mn - 0.2)
    mach = np.unique(np.round(np.concatenate([np.arange(lo, mx + 1e-9, 0.025), data.mach_nodes]), 6))
    step = 10000 * FT if (units or aircraft.units) == "imperial" else 3000.0
    top = float(np.max(data.altitude_nodes)) + 2 * step
    alt = np.unique(np.round(np.concatenate([np.arange(0.0, top + 1e-6, step), data.altitude_nodes]), 6))
    return mach, alt


def _sweep(ctx: ReportContext, *args, **kw):
    """:func:`~phugoid.envelope.sweep.sweep` with the result in the report's unit system (its altitudes
    in ft or m in the charts and tables)."""
    return dataclasses.replace(sweep(ctx.ac, *args, **kw), units=ctx.units)


def _coarse(mach, n=5):
    """About ``n`` Mach numbers of a chart grid for the tables (both ends kept)."""
    m = np.asarray(mach)
    step = max(1, int(round((m.size - 1) / (n - 1))))
    return np.unique(np.concatenate([m[::step], m[-1:]]))


def _grid_sweeps(ctx: ReportContext, data, cat, blocks):
    """Interpolated sweep over the grid: (results for the charts, chart groups, result for the tables)."""
    mach, alt = envelope_grid(ctx.ac, data, units=ctx.units)
    res = _sweep(ctx, mach=mach, altitude=alt, method="interpolate", progress=ctx.progress)
    blocks.append(Paragraph(
        f"The conditions form a Mach-altitude grid ({', '.join(data.conditions)}): the nondimensional "
        f"derivatives are interpolated bilinearly in Mach and altitude and held at the nearest tabulated "
        f"value outside the tabulated range (dashed lines and '*' in the tables: extrapolated). "
        f"At each point C_L1 = W/(q̄S) in level flight."))
    tab_res = _sweep(ctx, mach=_coarse(mach), altitude=alt, method="interpolate")
    return [res], [(cat, [res])], tab_res


def _held_sweeps(ctx: ReportContext, eligible, blocks):
    """A Mach sweep around each condition, its derivatives held: (results, chart groups by category)."""
    blocks.append(Paragraph(
        "The conditions are not on a Mach-altitude grid (they differ in altitude, weight or "
        "configuration), so the derivatives are not interpolated between them. Around each condition "
        "the sweep holds its nondimensional derivatives fixed and varies the Mach number at the "
        "condition's altitude (C_L1 = W/(q̄S) in level flight); the circle marks the condition itself, "
        "'*' in the tables a point away from it (derivatives held, not tabulated there)."))
    results, by_cat = [], {}
    for c in eligible:
        m = np.linspace(max(0.05, 0.7 * c.mach), min(0.95, 1.3 * c.mach), 13)
        m = np.unique(np.append(m, c.mach))
        r = _sweep(ctx, mach=m, altitude=[c.altitude], method="hold", condition=c.name, progress=ctx.progress)
        results.append(r)
        by_cat.setdefault(ctx.class_category(c)[1], []).append(r)
    return results, list(by_cat.items())


def _held_tables(ctx: ReportContext, results):
    """Mode tables of each held sweep, at a few Mach numbers and the tabulated one."""
    blocks = []
    for r in results:
        c = r.data.conditions[0]
        r = _sweep(ctx, mach=np.unique(np.append(_coarse(r.mach), r.data.mach_nodes)), altitude=r.altitude,
                   method="hold", condition=c)
        for axis in r.axes:
            header, rows = r.table_rows(axis, units=ctx.units)
            blocks.append(Table(tuple(header), tuple(tuple(x) for x in rows),
                                caption=f"{axis.capitalize()} modes, derivatives of '{c}' held "
                                        f"(layout of GE (1964), Table 3.7; * away from the tabulated point)",
                                id=f"envelope-{axis}-{slug(c)}", footnote=_T2_FOOTNOTE))
    return blocks


def envelope_levels(ctx: ReportContext, res, cls, cat) -> Table:
    """The worst Level of each mode at every point of the sweep ``res``."""
    modes = [m for m in MODES if (m in ("short_period", "phugoid") and "longitudinal" in res.axes)
             or (m not in ("short_period", "phugoid") and "lateral" in res.axes)]
    header = ["altitude", "M"] + [MODE_TITLES[m] for m in modes]
    rows, levels = [], {}
    for j, h in enumerate(res.altitude):
        for i, M in enumerate(res.mach):
            rep = res.qualities(i, j, aircraft_class=cls, category=cat, cap_form=ctx.cap_form)
            cells = level_cells(rep, modes, len(rows), levels)
            rows.append((ctx.u.altitude(h) if i == 0 else "",
                         f"{M:.3g}" + ("*" if res.extrapolated[i, j, 0, 0] else ""), *cells))
    return Table(tuple(header), tuple(rows), id="envelope-levels", levels=levels,
                 caption=f"Worst MIL-F-8785C Level of each mode over the envelope (class {cls}, category {cat}; "
                         f"* derivatives extrapolated)")


def envelope_blocks(ctx: ReportContext):
    """"Flight envelope": the paragraph on the method, one chart per mode and group, the tables."""
    from phugoid.plotting.envelope import envelope_plot

    ac = ctx.ac
    cls, cat = ctx.class_category(None)
    blocks = []
    try:
        data = table_data(ac, method="interpolate")
    except PhugoidError:
        data = None
    if data is not None and data.conditions:
        results, groups, tab_res = _grid_sweeps(ctx, data, cat, blocks)
    else:
        eligible = [c for c in ac.conditions if c.form == "nondimensional" and math.isfinite(c.mach)
                    and math.isfinite(c.altitude)]
        if not eligible:
            return [Note("no condition with nondimensional derivatives, Mach and altitude: no envelope "
                         "sweep", "missing")]
        results, groups = _held_sweeps(ctx, eligible, blocks)
        tab_res = None
    modes = ["short_period", "phugoid"] if "longitudinal" in results[0].axes else []
    if "lateral" in results[0].axes and all("lateral" in r.axes for r in results):
        modes += ["dutch_roll", "roll", "spiral"]
    for mode in modes:
        for gcat, rs in groups:
            blocks.append(ctx.fig(partial(envelope_plot, rs, mode, aircraft_class=cls, category=gcat,
                                          cap_form=ctx.cap_form),
                                  f"{MODE_TITLES.get(mode, mode.capitalize())} over the envelope "
                                  f"(MIL-F-8785C class {cls}, category {gcat}"
                                  + (f"; {', '.join(r.data.conditions[0] for r in rs)}" if len(groups) > 1
                                     else "") + ")",
                                  id=f"fig-envelope-{mode}" + (f"-{slug(gcat or '')}" if len(groups) > 1 else "")))
    if tab_res is not None:
        for axis in tab_res.axes:
            header, rows = tab_res.table_rows(axis, units=ctx.units)
            blocks.append(Table(tuple(header), tuple(tuple(r) for r in rows),
                                caption=f"{axis.capitalize()} modes over the envelope, laid out like GE (1964), "
                                        f"Table 3.7 (* derivatives extrapolated)",
                                id=f"envelope-{axis}", footnote=_T2_FOOTNOTE))
        if cls and cat:
            blocks.append(envelope_levels(ctx, tab_res, cls, cat))
    else:
        blocks += _held_tables(ctx, results)
    blocks.append(Paragraph("Sweep assumptions: " + "; ".join(results[0].notes[1:]) + "."))
    return blocks
