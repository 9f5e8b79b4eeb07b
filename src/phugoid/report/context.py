"""What every report section shares: the aircraft, the options, cached analyses and cell formatting.

A :class:`ReportContext` is made once per report by
:func:`phugoid.report.build.build_report`.  It holds the aircraft, the
conditions and the options, computes each condition's mode tables
(:func:`phugoid.linear.modes.find_modes`) and MIL-F-8785C verdicts
(:func:`phugoid.qualities.evaluate_modes`) once for all the
sections that show them, runs each section builder so that a failure becomes
a note (:meth:`ReportContext.safe`), and draws figures
(:meth:`ReportContext.fig`: made and drawn to PNG or SVG bytes by the
:class:`~phugoid.plotting.pool.FigurePool`, at once or in a worker process,
and put in place by :meth:`ReportContext.finish`).  The section builders live
beside it, one module per group of sections; nothing here prints.
"""
from __future__ import annotations

import bisect
import dataclasses
import math
import traceback

from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.errors import DataError, PhugoidError
from phugoid.linear.forms import lateral_model, longitudinal_model, n_alpha
from phugoid.linear.modes import find_modes
from phugoid.qualities import evaluate_modes, format_level
from phugoid.report.document import Figure, Note, Section
from phugoid.plotting.pool import FIGURE_FORMATS, FigurePool, figure_format_of
from phugoid.units import FT, LBF, SLUG, UNIT_SYSTEMS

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


@dataclasses.dataclass(frozen=True)
class _PendingFigure:
    """A figure being drawn: :meth:`ReportContext.finish` puts the :class:`Figure` in its place."""

    ticket: int
    caption: str
    id: str
    format: str


_oid = id   # the builtin (``id`` is a parameter name below)


def _failure(title, exc, id):  # noqa: A002
    """(message, section holding it as a note) of a section builder that raised ``exc``."""
    if isinstance(exc, ImportError):
        name = getattr(exc, "name", None) or str(exc)
        msg = f"{title}: not available, a module it needs is not installed ({name})"
    elif isinstance(exc, PhugoidError):
        msg = f"{title}: not available: {' '.join(str(exc).split())}"
    else:
        last = traceback.extract_tb(exc.__traceback__)[-1]
        msg = (f"{title}: could not be built ({type(exc).__name__}: {' '.join(str(exc).split())}; "
               f"at {last.filename.rsplit('/', 1)[-1]}:{last.lineno})")
    return msg, Section(title, (Note(msg, "missing"),), id=id)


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
    figure_format : {"png", "svg", "auto"}
        Format of the embedded figures ("auto": the smaller of PNG and SVG, figure by figure).
    pool : FigurePool, optional
        Makes and draws the figures (default: each at once, in this process).
    units : {"SI", "imperial"}, optional
        Unit system of every number the report shows (tables, figures, transfer-function gains);
        default the aircraft file's (``aircraft.units``).  Held as :attr:`units`, with the cell
        formatter :attr:`u` (:class:`Units`).
    """

    def __init__(self, aircraft: Aircraft, conditions, *, aircraft_class, category, figures, envelope, dpi,
                 progress, cap_form, figure_format="png", pool=None, units=None):
        if figure_format not in FIGURE_FORMATS:
            raise PhugoidError(f"unknown figure format {figure_format!r}; expected one of "
                               f"{', '.join(FIGURE_FORMATS)}")
        self.ac = aircraft
        self.conds = list(conditions)
        self.cls_override = aircraft_class
        self.cat_override = category
        self.figures = figures
        self.envelope = envelope
        self.dpi = dpi
        self.progress = progress
        self.cap_form = cap_form
        self.figure_format = figure_format
        self.pool = pool if pool is not None else FigurePool(1)
        if units is None:
            units = aircraft.units if aircraft.units in UNIT_SYSTEMS else "SI"
        if units not in UNIT_SYSTEMS:
            raise DataError(f"unknown unit system {units!r}; expected one of {', '.join(UNIT_SYSTEMS)}",
                            key="units")
        self.units = units
        self.u = Units(units)
        self.problems: list[str] = []
        self._problem_keys: list[int] = []   # order of the builder that recorded each problem
        self._built = {}                     # id of a section built by safe -> (order, title, id)
        self._order = 0
        self.tables: dict = {}   # condition name -> {axis: ModeTable}
        self.reports: dict = {}  # condition name -> QualityReport
        self.n_alpha: dict = {}  # condition name -> n/alpha [g/rad] or None

    def _problem(self, order, msg):
        k = bisect.bisect_right(self._problem_keys, order)
        self._problem_keys.insert(k, order)
        self.problems.insert(k, msg)

    def safe(self, title, fn, *, id=""):  # noqa: A002
        """Run a section builder; on failure a section holding a note, and the problem recorded."""
        order = self._order
        self._order += 1
        try:
            res = fn()
        except Exception as exc:  # noqa: BLE001 - a report section must not stop the report
            msg, sec = _failure(title, exc, id)
            self._problem(order, msg)
            return sec
        sec = res if isinstance(res, Section) else Section(title, tuple(res), id=id)
        self._built[_oid(sec)] = (order, title, id)
        return sec

    def fig(self, make, caption, *, id=""):  # noqa: A002
        """The figure ``make()`` returns, or a note when figures are off.

        ``make`` is a picklable recipe (a :func:`functools.partial` of a
        :mod:`phugoid.plotting` function): :attr:`pool` runs it here at once
        (an error fails the section, as any other) or in a worker process
        (an error fails the section in :meth:`finish`, with the same note).
        The block returned is a placeholder until :meth:`finish`.
        """
        if not self.figures:
            return Note(f"figure omitted: {caption}")
        ticket = self.pool.submit(make, format=self.figure_format, dpi=self.dpi)
        return _PendingFigure(ticket, caption, id, self.figure_format)

    def finish(self, sections):
        """``sections`` with every figure placeholder replaced by its :class:`Figure`.

        A section whose figure could not be made (in a worker) becomes the
        note :meth:`safe` gives, its problem recorded in document order.
        """
        def fill(s):
            if not isinstance(s, Section):
                return s
            blocks, failed = [], None
            for b in s.blocks:
                if not isinstance(b, _PendingFigure):
                    blocks.append(b)
                    continue
                try:
                    data, (w, h) = self.pool.result(b.ticket)
                except Exception as exc:  # noqa: BLE001 - as safe() would have caught it
                    failed = failed or exc
                    continue
                fmt_ = figure_format_of(data) if b.format == "auto" else b.format   # auto: the smaller one
                size = (round(w * self.dpi), round(h * self.dpi)) if fmt_ == "svg" else (0, 0)
                blocks.append(Figure(data=data, caption=b.caption, alt=b.caption, id=b.id, format=fmt_,
                                     width=size[0], height=size[1]))
            subs = tuple(fill(x) for x in s.subsections)
            if failed is not None:
                order, title, sid = self._built.get(_oid(s), (self._order, s.title, s.id))
                msg, note = _failure(title, failed, sid)
                self._problem(order, msg)
                return note
            return dataclasses.replace(s, blocks=tuple(blocks), subsections=subs)

        return [fill(s) for s in sections]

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
