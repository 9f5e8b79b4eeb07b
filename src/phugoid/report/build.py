"""Assemble the report of an aircraft: which sections, in which order, from which builder.

Sections, and the module that builds each:

============================================  ==============================================
section                                       builder
============================================  ==============================================
Aircraft data and sources                     :mod:`phugoid.report.aircraft_data`
per condition: flight condition and trim      :mod:`phugoid.report.aircraft_data`
per condition: modes, pole map,               :mod:`phugoid.report.modes`
flying qualities (MIL-F-8785C)
per condition: approximations and their       :mod:`phugoid.report.approx_transfer`
errors, transfer functions
per condition: time responses                 :mod:`phugoid.report.responses`
Flying-qualities summary                      :mod:`phugoid.report.modes`
Flight envelope (several conditions)          :mod:`phugoid.report.envelope`
Validity of the analysis                      :mod:`phugoid.report.aircraft_data`
per condition, optional: frequency response,  :mod:`phugoid.report.frequency`
margins, MIL-STD-1797A pitch bandwidth
per condition, optional: damper root loci     :mod:`phugoid.report.feedback`
per condition, optional: turbulence           :mod:`phugoid.report.gust`
per condition, optional: uncertainty          :mod:`phugoid.report.uncertainty`
============================================  ==============================================

``sections=`` (``phugoid report --sections``) picks them by the names of
:data:`SECTIONS`; the default, :data:`DEFAULT_SECTIONS`, is every section but
the optional ones, and the report keeps its order whatever the order asked.

:func:`build_report` runs each builder through
:meth:`~phugoid.report.context.ReportContext.safe`: when one fails (an
optional module missing, data the section needs absent) a note takes its
place and the problem is recorded in :attr:`Document.problems` instead of
stopping the report.  Nothing here prints.
"""
from __future__ import annotations

import datetime as _dt
from functools import partial

from phugoid._version import __version__
from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.errors import DataError
from phugoid.io.aircraft_toml import load_aircraft
from phugoid.io.uncertainty_toml import aircraft_uncertainty
from phugoid.plotting.pool import FIGURE_FORMATS, FigurePool, default_jobs, report_figures
from phugoid.report.aircraft_data import aircraft_blocks, trim_blocks, validity_blocks
from phugoid.report.approx_transfer import approx_blocks, tf_blocks
from phugoid.report.context import ReportContext
from phugoid.report.document import Document, Paragraph, Section, slug
from phugoid.report.envelope import envelope_blocks
from phugoid.report.feedback import feedback_blocks
from phugoid.report.frequency import frequency_blocks
from phugoid.report.gust import gust_blocks
from phugoid.report.modes import mode_blocks, pole_blocks, qualities_blocks, qualities_summary_blocks
from phugoid.report.responses import response_blocks
from phugoid.report.uncertainty import uncertainty_blocks

__all__ = ["build_report", "select_sections", "SECTIONS", "DEFAULT_SECTIONS", "OPTIONAL_SECTIONS"]

#: The sections a report can hold, in its order: name (``--sections``) -> what it holds.
SECTIONS = {
    "data": "aircraft data and sources",
    "trim": "per condition: flight condition and trim",
    "modes": "per condition: mode tables",
    "approx": "per condition: approximations and their errors",
    "transfer": "per condition: transfer functions",
    "responses": "per condition: time responses",
    "poles": "per condition: pole map",
    "qualities": "per condition: MIL-F-8785C verdicts; the flying-qualities summary",
    "frequency": "per condition: Bode diagrams, margins, MIL-STD-1797A pitch bandwidth (optional)",
    "feedback": "per condition: root loci of a pitch-rate damper and a yaw damper (optional)",
    "gust": "per condition: RMS response to turbulence, gust spectra (optional)",
    "uncertainty": "per condition: Monte Carlo over uncertain derivatives, Level probabilities (optional)",
    "envelope": "flight envelope (several conditions)",
    "notes": "validity of the analysis",
}
#: Sections a report holds only when asked for.
OPTIONAL_SECTIONS = ("frequency", "feedback", "gust", "uncertainty")
#: The sections of a report when none are named.
DEFAULT_SECTIONS = tuple(n for n in SECTIONS if n not in OPTIONAL_SECTIONS)

#: The subsections of one condition: (section name, title, id prefix, builder(ctx, cond)).
CONDITION_SECTIONS = (
    ("trim", "Flight condition and trim", "trim", trim_blocks),
    ("modes", "Modes", "modes", mode_blocks),
    ("approx", "Approximations and their errors", "approx", approx_blocks),
    ("transfer", "Transfer functions", "tf", tf_blocks),
    ("responses", "Time responses", "responses", response_blocks),
    ("poles", "Pole map", "poles", pole_blocks),
    ("qualities", "Flying qualities (MIL-F-8785C)", "fq", qualities_blocks),
    ("frequency", "Frequency response and pitch bandwidth", "freq", frequency_blocks),
    ("feedback", "Feedback: pitch-rate and yaw dampers", "feedback", feedback_blocks),
    ("gust", "Turbulence (MIL-F-8785C)", "gust", gust_blocks),
    ("uncertainty", "Uncertainty: how sure the verdicts are", "unc", uncertainty_blocks),
)


def _optional_figures(conds, selected) -> int:
    """Figures the optional sections add: three Bode diagrams, two loci and one spectra chart a condition."""
    per = {"frequency": 3, "feedback": 2, "gust": 1, "uncertainty": 1}
    return len(conds) * sum(per[n] for n in OPTIONAL_SECTIONS if n in selected)


def select_sections(sections=None) -> tuple:
    """The section names of a report, in the report's order.

    Parameters
    ----------
    sections : str or sequence of str, optional
        Names of :data:`SECTIONS`, a comma-separated string or a sequence;
        ``"default"`` stands for :data:`DEFAULT_SECTIONS`, ``"all"`` for every
        section.  None: :data:`DEFAULT_SECTIONS`.

    Returns
    -------
    tuple of str

    Raises
    ------
    DataError
        An unknown name, or no name at all; the message lists the names.
    """
    if sections is None:
        return DEFAULT_SECTIONS
    words = sections.split(",") if isinstance(sections, str) else list(sections)
    names = [str(w).strip().lower() for w in words if str(w).strip()]
    expected = f"expected a comma-separated list of {', '.join(SECTIONS)}, or default or all"
    bad = [n for n in names if n not in SECTIONS and n not in ("all", "default")]
    if bad:
        raise DataError(f"unknown report section{'s' if len(bad) > 1 else ''} {', '.join(bad)}; {expected}")
    if not names:
        raise DataError(f"no report section named; {expected}")
    want = set()
    for n in names:
        want.update(SECTIONS if n == "all" else DEFAULT_SECTIONS if n == "default" else (n,))
    return tuple(n for n in SECTIONS if n in want)


def _condition_section(ctx: ReportContext, cond, selected, inputs="auto") -> Section | None:
    def builder(make):
        return partial(response_blocks, inputs=inputs) if make is response_blocks else make

    subs = [ctx.safe(title, lambda make=builder(make): make(ctx, cond), id=f"{prefix}-{slug(cond.name)}")
            for name, title, prefix, make in CONDITION_SECTIONS if name in selected]
    if not subs:
        return None
    title = f"Condition {cond.name}" + (f": {cond.title}" if cond.title else "")
    intro = []
    if cond.source:
        intro.append(Paragraph(f"Source: {' '.join(cond.source.split())}"))
    if cond.notes:
        intro.append(Paragraph(f"Notes: {' '.join(cond.notes.split())}"))
    return Section(title, tuple(intro), tuple(subs), id=f"condition-{slug(cond.name)}")


def _document(ctx: ReportContext, selected=DEFAULT_SECTIONS, inputs="auto") -> Document:
    ac, conds = ctx.ac, ctx.conds
    sections = []
    if "data" in selected:
        sections.append(ctx.safe("Aircraft data and sources", lambda: aircraft_blocks(ctx), id="aircraft"))
    sections += [s for s in (_condition_section(ctx, cond, selected, inputs) for cond in conds) if s is not None]
    if conds and "qualities" in selected:
        sections.append(ctx.safe("Flying-qualities summary", lambda: qualities_summary_blocks(ctx),
                                 id="qualities-summary"))
    if ctx.envelope and len(conds) > 1 and "envelope" in selected:
        sections.append(ctx.safe("Flight envelope", lambda: envelope_blocks(ctx), id="envelope"))
    if "notes" in selected:
        sections.append(ctx.safe("Validity of the analysis", lambda: validity_blocks(ctx), id="validity"))
    sections = ctx.finish(sections)
    meta = {"generator": f"phugoid {__version__}",
            "date": _dt.date.today().isoformat(),
            "aircraft_file": ac.path or ac.name,
            "conditions": [c.name for c in conds]}
    title = f"Dynamic stability report: {ac.title or ac.name}"
    sub = (f"aircraft '{ac.name}', {len(conds)} flight condition"
           f"{'s' if len(conds) != 1 else ''}; linear small-perturbation analysis, "
           f"MIL-F-8785C flying qualities"
           + (", MIL-STD-1797A pitch bandwidth (boundaries unverified)" if "frequency" in selected else ""))
    return Document(title=title, subtitle=sub, sections=tuple(sections), meta=meta, problems=tuple(ctx.problems))


def build_report(aircraft, conditions=None, *, aircraft_class: str | None = None, category: str | None = None,
                 figures: bool = True, envelope: bool = True, dpi: int = 90, progress=None,
                 cap_form: str = "8785C", figure_format: str = "png", jobs: int | None = None,
                 pool: FigurePool | None = None, sections=None, inputs="auto", units: str | None = None) -> Document:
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
        Resolution of the embedded PNG figures [dots per inch]; an SVG figure
        is shown at the size its PNG would have.
    progress : callable, optional
        Progress callback for the envelope sweeps (:class:`phugoid.envelope.progress.StderrProgress`).
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion.
    figure_format : {"png", "svg", "auto"}
        Format of the embedded figures; "auto": for each figure the smaller of its PNG and SVG
        (both are drawn).
    jobs : int, optional
        Worker processes making and drawing the figures
        (:class:`~phugoid.plotting.pool.FigurePool`, forked when the report
        starts); 1 makes and draws them here, one after the other.  Default:
        one per usable CPU (:func:`~phugoid.plotting.pool.default_jobs`), 1
        for a report of fewer than 4 figures or where ``os.fork`` is missing.
        The document is the same whatever the number.
    pool : FigurePool, optional
        A pool already started (``jobs`` is then ignored): ``phugoid report``
        starts it before it imports the report's modules, so that the workers
        get ready meanwhile.  The caller closes it.
    sections : str or sequence of str, optional
        The sections to include, by the names of :data:`SECTIONS` (``"all"``:
        every one; ``"default"``: :data:`DEFAULT_SECTIONS`, the default, with
        ``uncertainty`` added when the aircraft file has an ``[uncertainty]`` table); see
        :func:`select_sections`.  The report keeps its own order.
    inputs : ReportInputs, None or "auto"
        The elevator inputs of the time responses (:func:`phugoid.report.inputs.choose_inputs`,
        which ``phugoid report --maneuver/--input`` calls); ``"auto"`` (the default): the
        aircraft file's ``[report]`` table, else the built-in 747's study manoeuvres or, for any
        other aircraft, inputs sized to it; None: the 747 study's manoeuvres.
    units : {"SI", "imperial"}, optional
        Unit system of every number shown (trim data, transfer-function gains, figures, envelope
        altitudes); default the aircraft file's (``phugoid report --units``).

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
    if figure_format not in FIGURE_FORMATS:
        raise DataError(f"unknown figure format {figure_format!r}; expected one of {', '.join(FIGURE_FORMATS)}")
    selected = select_sections(sections)
    if sections is None and aircraft_uncertainty(aircraft) is not None:   # the file asks for it
        selected = select_sections(selected + ("uncertainty",))

    def document(p):
        ctx = ReportContext(aircraft, conds, aircraft_class=aircraft_class, category=category, figures=figures,
                            envelope=envelope, dpi=dpi, progress=progress, cap_form=cap_form,
                            figure_format=figure_format, pool=p, units=units)
        return _document(ctx, selected, inputs)

    if pool is not None:
        return document(pool)
    if jobs is None:
        jobs = default_jobs(report_figures(conds, envelope=envelope) + _optional_figures(conds, selected)
                            if figures else 0)
    with FigurePool(jobs, format=figure_format) as p:
        return document(p)
