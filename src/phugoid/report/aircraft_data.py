"""Report sections on the data: the aircraft and its sources, each condition's trim, the validity notes.

These sections show what the data file says (reference geometry, flight
conditions, the file's own notes on inferred inputs and typos) and what the
linear analysis assumes; they compute nothing beyond unit conversion.
"""
from __future__ import annotations

import math

from phugoid.report.context import ReportContext, fmt
from phugoid.report.document import Paragraph, Pre, Table, slug
from phugoid.report.inputs import is_study_aircraft
from phugoid.units import DEG

__all__ = ["aircraft_blocks", "trim_blocks", "validity_blocks"]

#: Words of a data file's notes that mark an input as inferred or assumed.
_INFERRED_WORDS = ("inferred", "assum", "typo", "not in the", "estimate", "likely", "kept as")


def aircraft_blocks(ctx: ReportContext):
    """"Aircraft data and sources": reference data, source, notes of the file, table of its conditions."""
    ac, u = ctx.ac, ctx.u
    geo = ac.geometry
    rows = [("Name", ac.name), ("Title", ac.title or "-"),
            ("Aircraft class (MIL-F-8785C)", ctx.class_category(None)[0] or "not given"),
            ("Default flight-phase category", ctx.class_category(None)[1] or "not given"),
            ("Standard atmosphere", ac.atmosphere), ("Units of the data file", ac.units),
            ("Units of this report", ctx.units)]
    if math.isfinite(geo.S):
        rows += [("Wing area S", u.area(geo.S)), ("Mean aerodynamic chord c", u.length(geo.c)),
                 ("Span b", u.length(geo.b))]
    if geo.xcg is not None:
        rows.append(("c.g. position", f"{geo.xcg:.3g} MAC"))
    blocks = [Table(("Item", "Value"), tuple(rows), caption="Aircraft reference data", id="aircraft-data"),
              Paragraph(f"Source: {' '.join(ac.source.split())}")]
    if ac.notes:
        blocks.append(Paragraph("Notes of the data file (assumptions, inferred inputs, known typos):"))
        blocks.append(Pre(ac.notes.strip()))
    crow = []
    for c in ac.conditions:
        crow.append((c.name, c.title or "-", fmt(c.mach, "{:.3g}"),
                     u.altitude(c.altitude) if math.isfinite(c.altitude) else "-",
                     u.speed(c.V) if math.isfinite(c.V) else "-",
                     u.pressure(c.qbar) if math.isfinite(c.qbar) else "-",
                     u.force(c.weight) if math.isfinite(c.mass) else "-",
                     fmt(c.coefficients.get("CL"), "{:.4g}"), fmt(c.alpha0 / DEG, "{:.3g}"),
                     c.category or ac.category or "-", c.form, ", ".join(c.axes_available)))
    blocks.append(Table(("Condition", "Title", "M", "Altitude", "V", "q̄", "W", "C_L1", "α0 [deg]",
                         "Category", "Data form", "Axes"), tuple(crow),
                        caption="Flight conditions in the data file", id="conditions"))
    return blocks


def trim_blocks(ctx: ReportContext, cond):
    """"Flight condition and trim" of one condition: the steady state the linear models are taken about."""
    u = ctx.u
    co = cond.coefficients
    rows = [("Mach number", fmt(cond.mach, "{:.4g}")),
            ("Altitude", u.altitude(cond.altitude) if math.isfinite(cond.altitude) else "-"),
            ("True airspeed V", u.speed(cond.V) if math.isfinite(cond.V) else "-"),
            ("Dynamic pressure q̄", u.pressure(cond.qbar) if math.isfinite(cond.qbar) else "-"),
            ("Density ρ", u.density(cond.rho) if math.isfinite(cond.rho) else "-"),
            ("Weight W", u.force(cond.weight) if math.isfinite(cond.mass) else "-"),
            ("Lift coefficient C_L1", fmt(co.get("CL"))), ("Drag coefficient C_D1", fmt(co.get("CD"))),
            ("Thrust coefficient C_Tx1", fmt(co.get("CTx"))),
            ("Angle of attack α0", fmt(cond.alpha0 / DEG, "{:.4g}") + " deg"),
            ("Flight-path angle γ0", fmt(cond.gamma0 / DEG, "{:.4g}") + " deg"),
            ("Inertias given in", f"{cond.inertia_axes} axes")]
    for k in ("Ix", "Iy", "Iz", "Ixz"):
        v = getattr(cond, k)
        if math.isfinite(v):
            rows.append((f"{k}", u.inertia(v)))
    if cond.form == "matrix":
        rows.append(("Data", "state matrix given directly (form c)"))
    blocks = [Table(("Quantity", "Value"), tuple(rows), caption=f"Trim of condition {cond.name}",
                    id=f"trim-table-{slug(cond.name)}")]
    if cond.form == "nondimensional":
        blocks.append(Paragraph("Steady, straight, wings-level flight; the trim values are those of the data "
                                "file (C_L1 from W/(q̄S) where the file gives none). The nonlinear trim of "
                                "phugoid.trim is not used for the linear analysis."))
    return blocks


def validity_blocks(ctx: ReportContext):
    """"Validity of the analysis": the limits of the linear analysis and the inputs the data file infers."""
    items = [
        "Small perturbations: the equations are linearised about steady, straight, wings-level flight "
        "(Etkin & Reid (1996), ch. 4); large manoeuvres, stall and nonlinear aerodynamics are "
        "outside their validity. " + (
            "Responses to the 4 deg elevator pulses of Gehlot et al. (2019) are linear extrapolations."
            if is_study_aircraft(ctx.ac) else
            "The time responses' inputs are sized to stay small (about 0.2 g, 5 deg of bank, 2 deg of "
            "sideslip); larger ones are linear extrapolations."),
        "Uncoupled axes: the longitudinal and lateral-directional motions are analysed separately "
        "(symmetric aircraft, symmetric flight); inertial and aerodynamic coupling (e.g. rolling pull-ups, "
        "pitch-yaw coupling in rapid rolls) is not represented.",
        "Controls fixed: the modes are those with the control surfaces held (stick fixed) unless the data "
        "file says otherwise; no flight control system or stability augmentation is modelled.",
        "Quasi-steady aerodynamics as tabulated: the derivatives are used as given (rigid or elastic as the "
        "source states); no unsteady or Mach-rate effects beyond the tabulated derivatives.",
        "Flying qualities are judged against MIL-F-8785C (1980), classes and categories from the data file "
        "or the command line, with the limits listed in docs/flying-qualities.md; criteria marked * use "
        "limits not verified against the specification's text. The source report may have used another "
        "specification, so its verdicts and these need not coincide.",
    ]
    inferred = []
    for line in (ctx.ac.notes or "").splitlines():
        low = line.lower()
        if any(w in low for w in _INFERRED_WORDS):
            inferred.append(line.strip(" -"))
    for c in ctx.ac.conditions:
        if c.notes and any(w in c.notes.lower() for w in ("inferred", "assum")):
            inferred.append(f"{c.name}: {' '.join(c.notes.split())}")
    blocks = [Table(("", "Limitation"), tuple((str(k + 1), t) for k, t in enumerate(items)),
                    caption="Validity of the linear analysis", id="validity-table")]
    if inferred:
        blocks.append(Paragraph("Inputs inferred or assumed by the data file (from its notes; they are not "
                                "in the source's text):"))
        blocks.append(Table(("", "Inferred or assumed input"),
                            tuple((str(k + 1), t) for k, t in enumerate(inferred)), id="inferred-inputs"))
    return blocks
