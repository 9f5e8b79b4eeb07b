"""What every report section shares: the aircraft, the options, cached analyses and cell formatting.

A :class:`ReportContext` is made once per report by
:func:`phugoid.report.build.build_report`.  It holds the aircraft, the
conditions and the options, computes each condition's mode tables
(:func:`phugoid.linear.modes.find_modes`) and MIL-F-8785C verdicts
(:func:`phugoid.qualities.evaluate_modes`) once for all the
sections that show them, runs each section builder so that a failure becomes
a note (:meth:`ReportContext.safe`), and draws figures
(:meth:`ReportContext.fig`).  The section builders live beside it, one module
per group of sections; nothing here prints.
"""
from __future__ import annotations

import io
import math
import traceback

from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.errors import PhugoidError
from phugoid.linear.forms import lateral_model, longitudinal_model, n_alpha
from phugoid.linear.modes import find_modes
from phugoid.qualities import evaluate_modes, format_level
from phugoid.report.document import Figure, Note, Section
from phugoid.units import FT, LBF, SLUG

__all__ = ["ReportContext", "Units", "MODE_TITLES", "fmt", "level_cells"]

#: Titles of the modes in tables and captions.
MODE_TITLES = {"short_period": "Short period", "phugoid": "Phugoid", "dutch_roll": "Dutch roll",
               "roll_mode": "Roll mode", "spiral": "Spiral"}


def fmt(x, spec="{:.4g}", none="-") -> str:
    """A number for a table cell: ``spec`` applied, ``none`` for None or NaN, ``inf``/``-inf`` kept."""
    if x is None:
        return none
    try:
        x = float(x)
    except (TypeError, ValueError):
        return str(x)
    if not math.isfinite(x):
        return "inf" if x == math.inf else ("-inf" if x == -math.inf else none)
    return spec.format(x)


class Units:
    """Display units of the aircraft file: ``"imperial"`` (ft, slug, lbf) or SI.

    Each method takes an SI value (m, m², m/s, Pa, kg/m³, N, kg m²) and
    returns the cell text with its unit.
    """

    def __init__(self, system: str):
        self.imperial = system == "imperial"

    def length(self, x):
        return (fmt(x / FT, "{:,.1f}") + " ft") if self.imperial else (fmt(x, "{:,.2f}") + " m")

    def altitude(self, x):
        return (fmt(x / FT, "{:,.0f}") + " ft") if self.imperial else (fmt(x, "{:,.0f}") + " m")

    def area(self, x):
        return (fmt(x / FT ** 2, "{:,.1f}") + " ft²") if self.imperial else (fmt(x, "{:,.2f}") + " m²")

    def speed(self, x):
        return (fmt(x / FT, "{:,.1f}") + " ft/s") if self.imperial else (fmt(x, "{:,.1f}") + " m/s")

    def pressure(self, x):
        return (fmt(x / (LBF / FT ** 2), "{:,.1f}") + " lbf/ft²") if self.imperial else (fmt(x, "{:,.0f}") + " Pa")

    def density(self, x):
        return (fmt(x / (SLUG / FT ** 3), "{:.5g}") + " slug/ft³") if self.imperial else (fmt(x, "{:.4g}") + " kg/m³")

    def force(self, x):
        return (fmt(x / LBF, "{:,.0f}") + " lbf") if self.imperial else (fmt(x, "{:,.0f}") + " N")

    def inertia(self, x):
        return (fmt(x / (SLUG * FT ** 2), "{:,.4g}") + " slug ft²") if self.imperial else (fmt(x, "{:,.4g}") + " kg m²")


def level_cells(rep, modes, row, levels) -> list[str]:
    """Level cells of one summary-table row.

    Records ``(row, column) -> level`` in ``levels`` (the first two columns
    being the row's labels) so that the renderer colours the cell.
    """
    cells = []
    for k, m in enumerate(modes):
        lv = rep.level(m)
        cells.append(rep.level_text(m) if lv is not None else format_level(lv))
        if lv is not None:
            levels[(row, 2 + k)] = lv
    return cells


def _png(fig, dpi) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    fig.clear()
    return buf.getvalue()


class ReportContext:
    """The aircraft, the conditions and the options of one report, with its cached analyses.

    Parameters
    ----------
    aircraft : Aircraft
    conditions : sequence of FlightCondition
    aircraft_class, category : str or None
        MIL-F-8785C class and flight-phase category overriding the data file.
    figures : bool
        Draw figures; without, a note replaces each.
    envelope : bool
        Add the envelope sweep when several conditions are reported.
    dpi : int
        Resolution of the figures [dots per inch].
    progress : callable or None
        Progress callback of the envelope sweeps.
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion.
    """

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
        self.u = Units(aircraft.units)
        self.problems: list[str] = []
        self.tables: dict = {}   # condition name -> {axis: ModeTable}
        self.reports: dict = {}  # condition name -> QualityReport
        self.n_alpha: dict = {}  # condition name -> n/alpha [g/rad] or None

    def safe(self, title, fn, *, id=""):  # noqa: A002
        """Run a section builder; on failure a section holding a note, and the problem recorded."""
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

    def fig(self, make, caption, *, id=""):  # noqa: A002
        """A :class:`Figure` drawn by ``make()`` (a matplotlib figure), or a note when figures are off."""
        if not self.figures:
            return Note(f"figure omitted: {caption}")
        return Figure(png=_png(make(), self.dpi), caption=caption, alt=caption, id=id)

    def class_category(self, cond: FlightCondition | None):
        """(aircraft class, flight-phase category) of ``cond``: command line, then condition, then aircraft."""
        cls = self.cls_override or self.ac.aircraft_class
        cat = self.cat_override or (cond.category if cond is not None and cond.category else None) \
            or self.ac.category
        return cls, cat

    def mode_tables(self, cond):
        """``{axis: ModeTable}`` of ``cond`` (controls fixed), computed once."""
        if cond.name not in self.tables:
            t = {}
            if "longitudinal" in cond.axes_available:
                t["longitudinal"] = find_modes(longitudinal_model(self.ac, cond))
            if "lateral" in cond.axes_available:
                t["lateral"] = find_modes(lateral_model(self.ac, cond))
            self.tables[cond.name] = t
        return self.tables[cond.name]

    def quality_report(self, cond):
        """The MIL-F-8785C :class:`~phugoid.qualities.QualityReport` of ``cond``, computed once."""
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
                                                     n_alpha=na, cap_form=self.cap_form,
                                                     assumed=getattr(cond, "assumed", None))
        return self.reports[cond.name]
