"""Assemble the report of an aircraft: data, modes, approximations, transfer functions,
responses, pole maps, flying-qualities verdicts, envelope sweeps and validity notes.

Every section is built by its own function; :func:`build_report` runs each
one and, when it fails (an optional module missing, data the section needs
absent), puts a note in its place and records the problem in
:attr:`Document.problems` instead of stopping.  Nothing here prints.
"""
from __future__ import annotations

import datetime as _dt
import io
import math
import traceback

import numpy as np

from phugoid._version import __version__
from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.errors import PhugoidError
from phugoid.units import DEG, FT, LBF, SLUG
from phugoid.qualities.mil_f_8785c import format_band, format_level
from phugoid.report.document import Document, Figure, Note, Paragraph, Pre, Section, Table, slug
from phugoid.io.tables import HEADER, mode_rows
from phugoid.linear.approx import approximations
from phugoid.linear.transfer import condition_characteristic_equation, condition_model, transfer_function
from phugoid.core.inputs import SEED003_MANEUVERS, doublet, pulse, seed003_maneuver
from phugoid.linear.forms import lateral_model, longitudinal_model
from phugoid.linear.response import simulate_linear
from phugoid.qualities.mil_f_8785c import MODES
from phugoid.envelope.sweep import sweep, table_data
from phugoid.io.aircraft_toml import load_aircraft
from phugoid.linear.modes import find_modes
from phugoid.linear.forms import n_alpha
from phugoid.qualities.mil_f_8785c import evaluate_modes

__all__ = ["build_report", "envelope_grid"]

_MODE_TITLES = {"short_period": "Short period", "phugoid": "Phugoid", "dutch_roll": "Dutch roll",
                "roll_mode": "Roll mode", "spiral": "Spiral"}


# ---------------------------------------------------------------------------
# small helpers
# ---------------------------------------------------------------------------
def _f(x, spec="{:.4g}", none="-"):
    if x is None:
        return none
    try:
        x = float(x)
    except (TypeError, ValueError):
        return str(x)
    if not math.isfinite(x):
        return "inf" if x == math.inf else ("-inf" if x == -math.inf else none)
    return spec.format(x)


class _Units:
    """Display units of the aircraft file (imperial or SI)."""

    def __init__(self, system: str):
        self.imperial = system == "imperial"

    def length(self, x):
        return (_f(x / FT, "{:,.1f}") + " ft") if self.imperial else (_f(x, "{:,.2f}") + " m")

    def altitude(self, x):
        return (_f(x / FT, "{:,.0f}") + " ft") if self.imperial else (_f(x, "{:,.0f}") + " m")

    def area(self, x):
        return (_f(x / FT ** 2, "{:,.1f}") + " ft²") if self.imperial else (_f(x, "{:,.2f}") + " m²")

    def speed(self, x):
        return (_f(x / FT, "{:,.1f}") + " ft/s") if self.imperial else (_f(x, "{:,.1f}") + " m/s")

    def pressure(self, x):
        return (_f(x / (LBF / FT ** 2), "{:,.1f}") + " lbf/ft²") if self.imperial else (_f(x, "{:,.0f}") + " Pa")

    def density(self, x):
        return (_f(x / (SLUG / FT ** 3), "{:.5g}") + " slug/ft³") if self.imperial else (_f(x, "{:.4g}") + " kg/m³")

    def force(self, x):
        return (_f(x / LBF, "{:,.0f}") + " lbf") if self.imperial else (_f(x, "{:,.0f}") + " N")

    def inertia(self, x):
        return (_f(x / (SLUG * FT ** 2), "{:,.4g}") + " slug ft²") if self.imperial else (_f(x, "{:,.4g}") + " kg m²")


def _png(fig, dpi) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    fig.clear()
    return buf.getvalue()


class _Builder:
    def __init__(self, aircraft: Aircraft, conditions, *, aircraft_class, category, figures, envelope, dpi,
                 progress, cap_form):
        self.ac = aircraft
        self.conds = list(conditions)
        self.cls_override = aircraft_class
        self.cat_override = category
        self.figures = figures
        self.envelope = envelope
        self.dpi = dpi
        self.progress = progress
        self.cap_form = cap_form
        self.u = _Units(aircraft.units)
        self.problems: list[str] = []
        self.tables: dict = {}   # condition name -> {axis: ModeTable}
        self.reports: dict = {}  # condition name -> QualityReport
        self.n_alpha: dict = {}

    # -- framework ---------------------------------------------------------
    def safe(self, title, fn, *, id=""):
        """Run a section builder; on failure a section holding a note."""
        try:
            res = fn()
        except (ImportError, ModuleNotFoundError) as exc:
            name = getattr(exc, "name", None) or str(exc)
            msg = f"{title}: not available, a module it needs is not installed ({name})"
            self.problems.append(msg)
            return Section(title, (Note(msg, "missing"),), id=id)
        except Exception as exc:  # noqa: BLE001 - a report section must not stop the report
            if isinstance(exc, PhugoidError):
                msg = f"{title}: not available: {' '.join(str(exc).split())}"
            else:
                last = traceback.extract_tb(exc.__traceback__)[-1]
                msg = (f"{title}: could not be built ({type(exc).__name__}: {' '.join(str(exc).split())}; "
                       f"at {last.filename.rsplit('/', 1)[-1]}:{last.lineno})")
            self.problems.append(msg)
            return Section(title, (Note(msg, "missing"),), id=id)
        if isinstance(res, Section):
            return res
        return Section(title, tuple(res), id=id)

    def fig(self, make, caption, *, id=""):
        if not self.figures:
            return Note(f"figure omitted: {caption}")
        return Figure(png=_png(make(), self.dpi), caption=caption, alt=caption, id=id)

    def class_category(self, cond: FlightCondition | None):
        cls = self.cls_override or self.ac.aircraft_class
        cat = self.cat_override or (cond.category if cond is not None and cond.category else None) \
            or self.ac.category
        return cls, cat

    def mode_tables(self, cond):
        if cond.name not in self.tables:

            t = {}
            if "longitudinal" in cond.axes_available:
                t["longitudinal"] = find_modes(longitudinal_model(self.ac, cond))
            if "lateral" in cond.axes_available:
                t["lateral"] = find_modes(lateral_model(self.ac, cond))
            self.tables[cond.name] = t
        return self.tables[cond.name]

    def quality_report(self, cond):
        if cond.name not in self.reports:

            cls, cat = self.class_category(cond)
            if cls is None or cat is None:
                raise PhugoidError("no aircraft class or flight-phase category in the aircraft file "
                                   "(give --class and --category)")
            tabs = self.mode_tables(cond)
            na = None
            if "longitudinal" in tabs:
                try:
                    na = n_alpha(self.ac, cond)
                except PhugoidError:
                    na = None
            self.n_alpha[cond.name] = na
            self.reports[cond.name] = evaluate_modes(*tabs.values(), aircraft_class=cls, category=cat,
                                                     n_alpha=na, cap_form=self.cap_form)
        return self.reports[cond.name]

    # -- the document ------------------------------------------------------
    def build(self) -> Document:

        sections = [self.safe("Aircraft data and sources", self.aircraft_section, id="aircraft")]
        for cond in self.conds:
            sections.append(self.condition_section(cond))
        if self.conds:
            sections.append(self.safe("Flying-qualities summary", self.qualities_summary, id="qualities-summary"))
        if self.envelope and len(self.conds) > 1:
            sections.append(self.safe("Flight envelope", self.envelope_section, id="envelope"))
        sections.append(self.safe("Validity of the analysis", self.validity_section, id="validity"))
        meta = {"generator": f"phugoid {__version__}",
                "date": _dt.date.today().isoformat(),
                "aircraft_file": self.ac.path or self.ac.name,
                "conditions": [c.name for c in self.conds]}
        title = f"Dynamic stability report: {self.ac.title or self.ac.name}"
        sub = (f"aircraft '{self.ac.name}', {len(self.conds)} flight condition"
               f"{'s' if len(self.conds) != 1 else ''}; linear small-perturbation analysis, "
               f"MIL-F-8785C flying qualities")
        return Document(title=title, subtitle=sub, sections=tuple(sections), meta=meta,
                        problems=tuple(self.problems))

    # -- aircraft ----------------------------------------------------------
    def aircraft_section(self):
        ac, u = self.ac, self.u
        geo = ac.geometry
        rows = [("Name", ac.name), ("Title", ac.title or "-"),
                ("Aircraft class (MIL-F-8785C)", self.class_category(None)[0] or "not given"),
                ("Default flight-phase category", self.class_category(None)[1] or "not given"),
                ("Standard atmosphere", ac.atmosphere), ("Units of the data file", ac.units)]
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
            crow.append((c.name, c.title or "-", _f(c.mach, "{:.3g}"),
                         u.altitude(c.altitude) if math.isfinite(c.altitude) else "-",
                         u.speed(c.V) if math.isfinite(c.V) else "-",
                         u.pressure(c.qbar) if math.isfinite(c.qbar) else "-",
                         u.force(c.weight) if math.isfinite(c.mass) else "-",
                         _f(c.coefficients.get("CL"), "{:.4g}"), _f(c.alpha0 / DEG, "{:.3g}"),
                         c.category or ac.category or "-", c.form, ", ".join(c.axes_available)))
        blocks.append(Table(("Condition", "Title", "M", "Altitude", "V", "q̄", "W", "C_L1", "α0 [deg]",
                             "Category", "Data form", "Axes"), tuple(crow),
                            caption="Flight conditions in the data file", id="conditions"))
        return blocks

    # -- one condition -----------------------------------------------------
    def condition_section(self, cond):
        subs = [self.safe("Flight condition and trim", lambda: self.trim_blocks(cond), id=f"trim-{slug(cond.name)}"),
                self.safe("Modes", lambda: self.mode_blocks(cond), id=f"modes-{slug(cond.name)}"),
                self.safe("Approximations and their errors", lambda: self.approx_blocks(cond),
                          id=f"approx-{slug(cond.name)}"),
                self.safe("Transfer functions", lambda: self.tf_blocks(cond), id=f"tf-{slug(cond.name)}"),
                self.safe("Time responses", lambda: self.response_blocks(cond), id=f"responses-{slug(cond.name)}"),
                self.safe("Pole map", lambda: self.pole_blocks(cond), id=f"poles-{slug(cond.name)}"),
                self.safe("Flying qualities (MIL-F-8785C)", lambda: self.qualities_blocks(cond),
                          id=f"fq-{slug(cond.name)}")]
        title = f"Condition {cond.name}" + (f": {cond.title}" if cond.title else "")
        intro = []
        if cond.source:
            intro.append(Paragraph(f"Source: {' '.join(cond.source.split())}"))
        if cond.notes:
            intro.append(Paragraph(f"Notes: {' '.join(cond.notes.split())}"))
        return Section(title, tuple(intro), tuple(subs), id=f"condition-{slug(cond.name)}")

    def trim_blocks(self, cond):
        u = self.u
        co = cond.coefficients
        rows = [("Mach number", _f(cond.mach, "{:.4g}")),
                ("Altitude", u.altitude(cond.altitude) if math.isfinite(cond.altitude) else "-"),
                ("True airspeed V", u.speed(cond.V) if math.isfinite(cond.V) else "-"),
                ("Dynamic pressure q̄", u.pressure(cond.qbar) if math.isfinite(cond.qbar) else "-"),
                ("Density ρ", u.density(cond.rho) if math.isfinite(cond.rho) else "-"),
                ("Weight W", u.force(cond.weight) if math.isfinite(cond.mass) else "-"),
                ("Lift coefficient C_L1", _f(co.get("CL"))), ("Drag coefficient C_D1", _f(co.get("CD"))),
                ("Thrust coefficient C_Tx1", _f(co.get("CTx"))),
                ("Angle of attack α0", _f(cond.alpha0 / DEG, "{:.4g}") + " deg"),
                ("Flight-path angle γ0", _f(cond.gamma0 / DEG, "{:.4g}") + " deg"),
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

    def mode_blocks(self, cond):

        blocks = []
        for axis, tab in self.mode_tables(cond).items():
            rows = mode_rows(tab)
            hdr = list(HEADER)
            if axis != "lateral":
                hdr, rows = hdr[:-1], [r[:-1] for r in rows]
            rows = [[r[0].replace("_", " ")] + r[1:] for r in rows]
            notes = [m.note for m in tab.modes if m.note and m.name == "aperiodic"]
            blocks.append(Table(tuple(hdr), tuple(tuple(r) for r in rows),
                                caption=f"{axis.capitalize()} modes ({tab.model.form} form, controls fixed)",
                                id=f"modes-{slug(cond.name)}-{axis}",
                                footnote="T1/2|T2: time to half amplitude, or time to double shown negative "
                                         "(as in XV-5A Table 3.7)." + (f" {notes[0]}." if notes else "")))
        if not blocks:
            blocks.append(Note("no longitudinal or lateral model at this condition", "missing"))
        return blocks

    def approx_blocks(self, cond):

        blocks = []
        for axis in ("longitudinal", "lateral"):
            if axis not in cond.axes_available:
                continue
            tab = approximations(self.ac, cond, axes=axis)
            rows = []
            for a in tab.approximations:
                rows.append((a.mode.replace("_", " "), a.method, _f(a.wn), _f(a.zeta, "{:.4f}"),
                             _f(a.tau_s), _f(a.wn_error_pct, "{:+.2f}"), _f(a.zeta_error_pct, "{:+.2f}"),
                             _f(a.tau_error_pct, "{:+.2f}"), a.description or ""))
            blocks.append(Table(("mode", "method", "ωn [rad/s]", "ζ", "τ [s]", "ωn error [%]", "ζ error [%]",
                                 "τ error [%]", "what it is"), tuple(rows),
                                caption=f"{axis.capitalize()} approximations against the exact modes "
                                        f"(layout of seed 003 Tables 4.1-4.3)",
                                id=f"approx-{slug(cond.name)}-{axis}"))
        if not blocks:
            blocks.append(Note("no derivative-based model at this condition", "missing"))
        return blocks

    def tf_blocks(self, cond):

        blocks = []
        main = {"longitudinal": (("u", "elevator"), ("alpha", "elevator"), ("theta", "elevator"),
                                 ("n_z", "elevator"), ("u", "throttle"), ("gamma", "throttle")),
                "lateral": (("beta", "rudder"), ("r", "rudder"), ("p", "aileron"), ("phi", "aileron"),
                            ("beta", "aileron"), ("phi", "rudder"))}
        for axis in ("longitudinal", "lateral"):
            if axis not in cond.axes_available:
                continue
            ce = condition_characteristic_equation(self.ac, cond, axis)
            coef = "  ".join(f"{c:+.6g}" for c in ce.coefficients)
            blocks.append(Paragraph(f"{axis.capitalize()} characteristic equation det(sI - A), monic, "
                                    f"highest power first [1/s^k]:"))
            blocks.append(Pre(coef))
            model = condition_model(self.ac, cond, axis, wind=False)
            rows, skipped = [], []
            for out, inp in main[axis]:
                if inp not in model.inputs:
                    continue
                try:
                    tf = transfer_function(model, output=out, input=inp)
                except PhugoidError as exc:
                    skipped.append(f"{out}/{inp}: {' '.join(str(exc).split())}")
                    continue
                rows.append((f"{out}/{inp}", tf.factored(), _f(tf.dc_gain, "{:.5g}"), _f(tf.gain, "{:.5g}"),
                             tf.units["gain"]))
            for msg in skipped:
                blocks.append(Note(f"transfer function {msg}", "missing"))
            if rows:
                blocks.append(Table(("output/input", "factored form k (zeros)/(poles)", "DC gain",
                                     "high-frequency gain", "unit"), tuple(rows),
                                    caption=f"Main {axis} transfer functions (SI units, radians)",
                                    id=f"tf-{slug(cond.name)}-{axis}"))
            else:
                blocks.append(Note(f"no {axis} control derivatives in the data: no {axis} control transfer "
                                   f"function", "missing"))
        if not blocks:
            blocks.append(Note("no derivative-based model at this condition", "missing"))
        return blocks

    def response_blocks(self, cond):
        from phugoid.plotting import overlay_plot

        units = self.ac.units
        blocks = []
        if "longitudinal" in cond.axes_available:
            lon = longitudinal_model(self.ac, cond)
            if "elevator" in lon.inputs:
                hist, labels = [], []
                for name, what in SEED003_MANEUVERS.items():
                    t, de = seed003_maneuver(name)
                    hist.append(simulate_linear(lon, t, {"elevator": de}, name=f"{name}: {what}"))
                    labels.append(f"{name}: {what}")
                blocks.append(self.fig(lambda: overlay_plot(hist, ("alpha", "u", "theta", "elevator"),
                                                            labels=labels, units=units,
                                                            title=f"{self.ac.name}/{cond.name}: elevator "
                                                                  f"manoeuvres of seed 003"),
                                       f"Longitudinal responses to the five standard elevator manoeuvres of "
                                       f"seed 003 (Appendix A), 0-300 s", id=f"fig-lon-{slug(cond.name)}"))
                peaks = []
                for h, lab in zip(hist, labels):
                    a, ta = h.peak("alpha")
                    th, tt = h.peak("theta")
                    peaks.append((lab, _f(a / DEG, "{:+.3g}"), _f(ta, "{:.3g}"), _f(th / DEG, "{:+.3g}"),
                                  _f(tt, "{:.3g}")))
                blocks.append(Table(("manoeuvre", "peak α [deg]", "at [s]", "peak θ [deg]", "at [s]"),
                                    tuple(peaks), caption="Peak excursions", id=f"peaks-{slug(cond.name)}"))
            else:
                t = np.linspace(0.0, 200.0, 8001)
                hist = [simulate_linear(lon, t, x0={"alpha": 1.0 * DEG}, name="alpha(0) = 1 deg"),
                        simulate_linear(lon, t, x0={"u": 0.05 * lon.V0}, name="u(0) = 5 % of V")]
                blocks.append(Note("the data file has no elevator derivatives: the standard elevator manoeuvres "
                                   "cannot be flown; free responses to initial disturbances are shown instead",
                                   "missing"))
                blocks.append(self.fig(lambda: overlay_plot(hist, ("alpha", "u", "theta", "q"),
                                                            labels=[h.name for h in hist], units=units,
                                                            title=f"{self.ac.name}/{cond.name}: free "
                                                                  f"longitudinal responses"),
                                       "Longitudinal free responses to alpha(0) = 1 deg and u(0) = 5 % of V",
                                       id=f"fig-lon-{slug(cond.name)}"))
        if "lateral" in cond.axes_available:
            lat = lateral_model(self.ac, cond)
            t = np.linspace(0.0, 30.0, 3001)
            hist = []
            if "rudder" in lat.inputs:
                hist.append(simulate_linear(lat, t, {"rudder": doublet(t, amplitude=2 * DEG, start=1.0, width=1.0)},
                                            name="rudder doublet 2 deg, 1 s"))
            if "aileron" in lat.inputs:
                hist.append(simulate_linear(lat, t, {"aileron": pulse(t, amplitude=2 * DEG, start=1.0, width=1.0)},
                                            name="aileron pulse 2 deg, 1 s"))
            if not hist:
                hist.append(simulate_linear(lat, t, x0={"beta": 1.0 * DEG}, name="beta(0) = 1 deg"))
            blocks.append(self.fig(lambda: overlay_plot(hist, ("beta", "p", "r", "phi"),
                                                        labels=[h.name for h in hist], units=units,
                                                        title=f"{self.ac.name}/{cond.name}: lateral responses"),
                                   "Lateral-directional responses (" + "; ".join(h.name for h in hist) + ")",
                                   id=f"fig-lat-{slug(cond.name)}"))
        if not blocks:
            blocks.append(Note("no model to simulate at this condition", "missing"))
        return blocks

    def pole_blocks(self, cond):
        from phugoid.plotting import pole_map_plot

        tabs = self.mode_tables(cond)
        if not tabs:
            return [Note("no model at this condition", "missing")]
        return [self.fig(lambda: pole_map_plot(list(tabs.values()), labels=list(tabs), annotate="all",
                                               title=f"{self.ac.name}/{cond.name}: poles"),
                         f"Poles of the {' and '.join(tabs)} models in the s-plane",
                         id=f"fig-poles-{slug(cond.name)}")]

    def qualities_blocks(self, cond):
        rep = self.quality_report(cond)
        rows, levels = [], {}
        for c in rep.entries():
            bands = {lv: (lo, hi) for lv, lo, hi in c.limits}
            r = len(rows)
            rows.append((_MODE_TITLES.get(c.mode, c.mode) if c.criterion != "overall" else "",
                         c.criterion + ("" if c.verified else " *"), _f(c.value),
                         ">3" if c.level >= 4 else str(c.level), _f(c.margin, "{:+.4g}"),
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

    # -- all conditions ----------------------------------------------------
    def qualities_summary(self):

        rows, levels = [], {}
        sp_pts, dr_pts = [], []
        for cond in self.conds:
            try:
                rep = self.quality_report(cond)
            except PhugoidError as exc:
                rows.append((cond.name, "-", *(["-"] * len(MODES)), " ".join(str(exc).split())))
                continue
            cells = _level_cells(rep, MODES, len(rows), levels)
            rows.append((cond.name, f"{rep.aircraft_class}/{rep.category}", *cells,
                         "; ".join(rep.notes) or ""))
            tabs = self.mode_tables(cond)
            sp = tabs.get("longitudinal").get("short_period") if "longitudinal" in tabs else None
            if sp is not None and sp.wn and self.n_alpha.get(cond.name):
                sp_pts.append((cond.name, self.n_alpha[cond.name], sp.wn, self.class_category(cond)))
            dr = tabs.get("lateral").get("dutch_roll") if "lateral" in tabs else None
            if dr is not None and dr.wn:
                dr_pts.append((cond.name, dr.wn, dr.zeta, self.class_category(cond)))
        blocks = [Table(("condition", "class/category", *(_MODE_TITLES[m] for m in MODES), "notes"),
                        tuple(rows), caption="Worst MIL-F-8785C Level of each mode (1 best; >3 worse than Level 3)",
                        id="qualities-summary-table", levels=levels)]
        from phugoid.plotting.envelope import cap_chart, dutch_roll_chart

        for pts, chart, what in ((sp_pts, cap_chart, "short-period frequency (CAP)"),
                                 (dr_pts, dutch_roll_chart, "dutch roll")):
            groups: dict = {}
            for p in pts:
                groups.setdefault(p[3], []).append(p[:3])
            for (cls, cat), g in groups.items():
                kw = {"cap_form": self.cap_form} if chart is cap_chart else {}
                blocks.append(self.fig(lambda g=g, cls=cls, cat=cat, chart=chart, kw=kw:
                                       chart(g, aircraft_class=cls, category=cat, **kw),
                                       f"Flying qualities, {what}: class {cls}, category {cat}",
                                       id=f"fig-fq-{slug(what)}-{slug(cat)}"))
        return blocks

    def envelope_section(self):
        from phugoid.plotting.envelope import envelope_plot

        ac = self.ac
        cls, cat = self.class_category(None)
        blocks = []
        try:
            data = table_data(ac, method="interpolate")
        except PhugoidError:
            data = None
        results = []
        groups = []          # (category, [results]) drawn on one chart per mode
        if data is not None and data.conditions:
            mach, alt = envelope_grid(ac, data)
            res = sweep(ac, mach=mach, altitude=alt, method="interpolate", progress=self.progress)
            results = [res]
            groups = [(cat, results)]
            blocks.append(Paragraph(
                f"The conditions form a Mach-altitude grid ({', '.join(data.conditions)}): the nondimensional "
                f"derivatives are interpolated bilinearly in Mach and altitude and held at the nearest tabulated "
                f"value outside the tabulated range (dashed lines and '*' in the tables: extrapolated). "
                f"At each point C_L1 = W/(q̄S) in level flight."))
            tab_res = sweep(ac, mach=_coarse(mach), altitude=alt, method="interpolate")
        else:
            eligible = [c for c in ac.conditions if c.form == "nondimensional" and math.isfinite(c.mach)
                        and math.isfinite(c.altitude)]
            if not eligible:
                return [Note("no condition with nondimensional derivatives, Mach and altitude: no envelope "
                             "sweep", "missing")]
            blocks.append(Paragraph(
                "The conditions are not on a Mach-altitude grid (they differ in altitude, weight or "
                "configuration), so the derivatives are not interpolated between them. Around each condition "
                "the sweep holds its nondimensional derivatives fixed and varies the Mach number at the "
                "condition's altitude (C_L1 = W/(q̄S) in level flight); the circle marks the condition itself, "
                "'*' in the tables a point away from it (derivatives held, not tabulated there)."))
            by_cat: dict = {}
            for c in eligible:
                m = np.linspace(max(0.05, 0.7 * c.mach), min(0.95, 1.3 * c.mach), 13)
                m = np.unique(np.append(m, c.mach))
                r = sweep(ac, mach=m, altitude=[c.altitude], method="hold", condition=c.name,
                          progress=self.progress)
                results.append(r)
                by_cat.setdefault(self.class_category(c)[1], []).append(r)
            groups = list(by_cat.items())
            tab_res = None
        modes = ["short_period", "phugoid"] if "longitudinal" in results[0].axes else []
        if "lateral" in results[0].axes and all("lateral" in r.axes for r in results):
            modes += ["dutch_roll", "roll", "spiral"]
        for mode in modes:
            for gcat, rs in groups:
                blocks.append(self.fig(lambda mode=mode, rs=rs, gcat=gcat:
                                       envelope_plot(rs, mode, aircraft_class=cls, category=gcat,
                                                     cap_form=self.cap_form),
                                       f"{_MODE_TITLES.get(mode, mode.capitalize())} over the envelope "
                                       f"(MIL-F-8785C class {cls}, category {gcat}"
                                       + (f"; {', '.join(r.data.conditions[0] for r in rs)}" if len(groups) > 1
                                          else "") + ")",
                                       id=f"fig-envelope-{mode}" + (f"-{slug(gcat or '')}" if len(groups) > 1
                                                                   else "")))
        if tab_res is not None:
            for axis in tab_res.axes:
                header, rows = tab_res.table_rows(axis)
                blocks.append(Table(tuple(header), tuple(tuple(r) for r in rows),
                                    caption=f"{axis.capitalize()} modes over the envelope, laid out like XV-5A "
                                            f"Table 3.7 (* derivatives extrapolated)",
                                    id=f"envelope-{axis}",
                                    footnote="T2 (time to double) shown negative, as in the XV-5A report."))
            if cls and cat:
                blocks.append(self.envelope_levels(tab_res, cls, cat))
        else:
            for r in results:
                c = r.data.conditions[0]
                m = r.mach
                r = sweep(ac, mach=np.unique(np.append(_coarse(m), r.data.mach_nodes)), altitude=r.altitude,
                          method="hold", condition=c)
                for axis in r.axes:
                    header, rows = r.table_rows(axis)
                    blocks.append(Table(tuple(header), tuple(tuple(x) for x in rows),
                                        caption=f"{axis.capitalize()} modes, derivatives of '{c}' held "
                                                f"(layout of XV-5A Table 3.7; * away from the tabulated point)",
                                        id=f"envelope-{axis}-{slug(c)}",
                                        footnote="T2 (time to double) shown negative, as in the XV-5A report."))
        blocks.append(Paragraph("Sweep assumptions: " + "; ".join(results[0].notes[1:]) + "."))
        return blocks

    def envelope_levels(self, res, cls, cat):

        modes = [m for m in MODES if (m in ("short_period", "phugoid") and "longitudinal" in res.axes)
                 or (m not in ("short_period", "phugoid") and "lateral" in res.axes)]
        header = ["altitude", "M"] + [_MODE_TITLES[m] for m in modes]
        rows, levels = [], {}
        for j, h in enumerate(res.altitude):
            for i, M in enumerate(res.mach):
                rep = res.qualities(i, j, aircraft_class=cls, category=cat, cap_form=self.cap_form)
                cells = _level_cells(rep, modes, len(rows), levels)
                rows.append((self.u.altitude(h) if i == 0 else "",
                             f"{M:.3g}" + ("*" if res.extrapolated[i, j, 0, 0] else ""), *cells))
        return Table(tuple(header), tuple(rows), id="envelope-levels", levels=levels,
                     caption=f"Worst MIL-F-8785C Level of each mode over the envelope (class {cls}, category {cat}; "
                             f"* derivatives extrapolated)")

    # -- validity ----------------------------------------------------------
    def validity_section(self):
        items = [
            "Small perturbations: the equations are linearised about steady, straight, wings-level flight "
            "(Etkin & Reid, Dynamics of Flight, ch. 4); large manoeuvres, stall and nonlinear aerodynamics are "
            "outside their validity. Responses to the 4 deg elevator pulses of seed 003 are linear "
            "extrapolations.",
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
        for line in (self.ac.notes or "").splitlines():
            low = line.lower()
            if any(w in low for w in ("inferred", "assum", "typo", "not in the", "estimate", "likely", "kept as")):
                inferred.append(line.strip(" -"))
        for c in self.ac.conditions:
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




def _coarse(mach, n=5):
    """About ``n`` Mach numbers of a chart grid for the tables (both ends kept)."""
    m = np.asarray(mach)
    step = max(1, int(round((m.size - 1) / (n - 1))))
    return np.unique(np.concatenate([m[::step], m[-1:]]))


def envelope_grid(aircraft: Aircraft, data) -> tuple[np.ndarray, np.ndarray]:
    """Mach numbers and altitudes [m] of the report's envelope charts.

    Mach: from 0.2 below the lowest tabulated Mach number (not below 0.1)
    to the highest one, in steps of 0.025; altitudes: sea level to two
    steps above the highest tabulated altitude, in steps of 10,000 ft
    (3,000 m for SI files), plus the tabulated ones.
    """
    mn, mx = float(np.min(data.mach_nodes)), float(np.max(data.mach_nodes))
    lo = max(0.1, mn - 0.2)
    mach = np.unique(np.round(np.concatenate([np.arange(lo, mx + 1e-9, 0.025), data.mach_nodes]), 6))
    step = 10000 * FT if aircraft.units == "imperial" else 3000.0
    top = float(np.max(data.altitude_nodes)) + 2 * step
    alt = np.unique(np.round(np.concatenate([np.arange(0.0, top + 1e-6, step), data.altitude_nodes]), 6))
    return mach, alt


def build_report(aircraft, conditions=None, *, aircraft_class: str | None = None, category: str | None = None,
                 figures: bool = True, envelope: bool = True, dpi: int = 90, progress=None,
                 cap_form: str = "8785C") -> Document:
    """The report of an aircraft as a :class:`~phugoid.report.document.Document`.

    Parameters
    ----------
    aircraft : Aircraft or str
        The aircraft, a built-in name or a file path.
    conditions : sequence of str, optional
        Conditions to report (default: all).
    aircraft_class, category : str, optional
        MIL-F-8785C class and category, overriding the data file.
    figures : bool
        Draw figures (needs matplotlib); without, a note replaces each.
    envelope : bool
        Add the envelope sweep when several conditions are reported.
    dpi : int
        Resolution of the embedded PNG figures [dots per inch].
    progress : callable, optional
        Progress callback for the envelope sweeps (:class:`phugoid.envelope.sweep.StderrProgress`).
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion.

    Returns
    -------
    Document
    """
    if not isinstance(aircraft, Aircraft):

        aircraft = load_aircraft(aircraft)
    if conditions is None:
        conds = list(aircraft.conditions)
    else:
        conds = [c if isinstance(c, FlightCondition) else aircraft.condition(c) for c in conditions]
    return _Builder(aircraft, conds, aircraft_class=aircraft_class, category=category, figures=figures,
                    envelope=envelope, dpi=dpi, progress=progress, cap_form=cap_form).build()


def _level_cells(rep, modes, row, levels):
    """Level cells of one summary-table row; records (row, column) -> level in ``levels`` for colouring."""
    cells = []
    for k, m in enumerate(modes):
        lv = rep.level(m)
        cells.append(format_level(lv))
        if lv is not None:
            levels[(row, 2 + k)] = lv
    return cells
