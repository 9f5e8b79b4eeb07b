"""``phugoid report``: the whole dynamic-stability report of an aircraft in one file.

:func:`phugoid.report.build_report` assembles it (:mod:`phugoid.report.build` lists each section
and the module that builds it) and :func:`phugoid.report.write_report` writes it.
"""
from __future__ import annotations

import sys

from phugoid.errors import DataError

NAME = "report"
HELP = "dynamic-stability report (HTML or Markdown): modes, responses, flying qualities, envelope"
DESCRIPTION = (
    "Write a self-contained report of an aircraft: data and sources, each condition's trim, mode "
    "tables, approximations and their errors, main transfer functions, time responses (the built-in "
    "747: its study's manoeuvres; any other aircraft: inputs sized to it; or chosen by --maneuver, "
    "--input or the file's [report] table), pole map and MIL-F-8785C verdicts, a flying-qualities "
    "summary with charts, envelope "
    "sweeps when there are several conditions, and the validity notes; on request (--sections) Bode "
    "diagrams with margins and the MIL-STD-1797A pitch bandwidth, damper root loci, the RMS "
    "response to turbulence and a Monte Carlo over uncertain derivatives. HTML embeds its figures, PNG or SVG (no network needed), and prints cleanly."
)


def add_arguments(p) -> None:
    from phugoid.cli.common import AIRCRAFT_HELP, add_jsbsim_args

    p.add_argument("aircraft", metavar="AIRCRAFT", help=AIRCRAFT_HELP)
    p.add_argument("--condition", "-c", metavar="NAME", help="one flight condition")
    p.add_argument("--all", action="store_true", help="every condition of the aircraft")
    p.add_argument("--out", "-o", metavar="FILE", required=True,
                   help="output file, e.g. report.html. An existing regular file of that name is replaced "
                        "(the report is written beside it and renamed over it when complete); a symbolic "
                        "link is followed, so its target is replaced and the link stays; a directory, a "
                        "device, FIFO or socket, and the aircraft file itself are refused")
    p.add_argument("--format", choices=("html", "markdown"),
                   help="output format (default: from the file name, .md = markdown, else html)")
    p.add_argument("--class", dest="aircraft_class", metavar="CLASS",
                   help="MIL-F-8785C aircraft class, overriding the aircraft file")
    p.add_argument("--category", metavar="CAT", help="flight-phase category A, B or C, overriding the file")
    p.add_argument("--cap-form", choices=("8785C", "1797"), default="8785C",
                   help="short-period frequency criterion (default 8785C)")
    p.add_argument("--sections", metavar="LIST",
                   help="comma-separated sections to include, in the report's order whatever the order given: "
                        "data, trim, modes, approx, transfer, responses, poles, qualities, frequency, feedback, "
                        "gust, uncertainty, envelope, notes; 'default' (the default) is all but the optional "
                        "frequency (Bode, margins, MIL-STD-1797A pitch bandwidth), feedback (pitch-rate and yaw "
                        "damper root loci), gust (RMS response to turbulence, gust spectra) and uncertainty "
                        "(Monte Carlo over the file's [uncertainty] table, or 10 %% on every derivative: "
                        "spread of the modes, probability of each Level); 'all' is every one. "
                        "E.g. --sections default,frequency")
    p.add_argument("--maneuver", metavar="NAME[,NAME]",
                   help="elevator manoeuvres of the Boeing 747 study to fly in the time responses, b747-study-1 ... "
                        "b747-study-5 (default: the built-in 747 flies all five; any other aircraft an elevator "
                        "doublet sized to it, or what its file's [report] table says)")
    p.add_argument("--input", choices=("doublet", "step", "pulse", "3211"),
                   help="fly one elevator input of this shape instead; what --amplitude-deg, --width and --t-end "
                        "leave out is sized to the aircraft (width about 1/omega_sp, about 0.2 g peak n_z, about "
                        "1.5 phugoid periods)")
    p.add_argument("--amplitude-deg", type=float, metavar="A",
                   help="amplitude of the elevator input [deg], the sign of its first half (positive: trailing "
                        "edge down)")
    p.add_argument("--width", type=float, metavar="S",
                   help="half-width of a doublet, width of a pulse, unit of a 3211 [s]")
    p.add_argument("--t-end", type=float, metavar="S", help="length of the longitudinal responses [s]")
    p.add_argument("--no-envelope", action="store_true", help="leave out the envelope sweep")
    p.add_argument("--dpi", type=int, default=150, help="resolution of PNG figures [dots per inch] (default 150)")
    p.add_argument("--figure-format", choices=("png", "svg", "auto"), default="svg",
                   help="format of the embedded figures: svg (the default: vector, sharp at any zoom, and smaller "
                        "than 150-dpi PNGs: 2.6 against 4.1 MB for the 747 --all report), png, or auto (for each "
                        "figure the smaller of the two; both are drawn, so it takes longer)")
    p.add_argument("--jobs", "-j", type=int, default=0, metavar="N",
                   help="worker processes making and drawing the figures (default 0: one per usable CPU, "
                        "none for fewer than 4 figures; 1: none); the report is the same whatever the number")
    from phugoid.cli.common import add_units_arg

    add_units_arg(p, "every number of the report: trim data, transfer-function gains, time-history figures, "
                     "envelope altitudes")
    add_jsbsim_args(p)


def _planned(aircraft, args):
    """The conditions the report will have, to size the pool of figure workers (a wrong choice is
    reported later, in its turn)."""
    from phugoid.errors import PhugoidError

    if getattr(args, "all", False):
        return list(aircraft.conditions)
    try:
        return [aircraft.condition(args.condition)]
    except PhugoidError:
        return []


def _optional_figures(args, n_conditions):
    """Figures the optional sections add (an estimate from the words of --sections, to size the pool;
    the names are checked later, in their turn)."""
    words = {w.strip().lower() for w in (args.sections or "").split(",")}
    per = {"frequency": 3, "feedback": 2, "gust": 1, "uncertainty": 1}
    return n_conditions * sum(n for k, n in per.items() if k in words or "all" in words)


def run(args) -> int:
    from phugoid.cli.common import load_cli_aircraft
    from phugoid.plotting.pool import FigurePool, default_jobs, report_figures

    fmt = args.format or ("markdown" if str(args.out).lower().endswith((".md", ".markdown")) else "html")
    ac = load_cli_aircraft(args)
    protect = [ac.path] if ac.path else []
    planned = _planned(ac, args)
    jobs = args.jobs if 0 < args.jobs <= 64 else default_jobs(report_figures(planned, envelope=not args.no_envelope)
                                                              + _optional_figures(args, len(planned)))
    # the figure workers start now: they import matplotlib while the report's modules load
    with FigurePool(jobs, format=args.figure_format) as pool:
        from phugoid.cli.common import output_units, selected_conditions
        from phugoid.envelope.progress import StderrProgress
        from phugoid.qualities import normalize_category, normalize_class
        from phugoid.report import build_report, check_output_path
        from phugoid.report.build import select_sections
        from phugoid.report.inputs import choose_inputs

        sections = select_sections(args.sections)    # an unknown name: one line, before the work
        inputs = choose_inputs(ac, maneuver=args.maneuver, input=args.input, amplitude_deg=args.amplitude_deg,
                               width=args.width, t_end=args.t_end)

        check_output_path(args.out, protect=protect)  # fail before the work (also /proc, a read-only folder)
        if args.aircraft_class:
            normalize_class(args.aircraft_class)
        if args.category:
            normalize_category(args.category)
        if not 20 <= args.dpi <= 600:
            raise DataError(f"--dpi must be between 20 and 600, got {args.dpi}")
        if not 0 <= args.jobs <= 64:
            raise DataError(f"--jobs must be 0 (one per CPU) or a number of processes up to 64, got {args.jobs}")
        conds = selected_conditions(ac, args)
        doc = build_report(ac, [c.name for c in conds], aircraft_class=args.aircraft_class,
                           category=args.category, envelope=not args.no_envelope, dpi=args.dpi,
                           cap_form=args.cap_form, progress=StderrProgress("envelope sweep"),
                           figure_format=args.figure_format, pool=pool, sections=sections,
                           inputs=inputs, units=output_units(args, ac))
    from phugoid.report import write_report

    path = write_report(doc, args.out, format=fmt, protect=protect)
    n_fig = len(doc.figures())
    print(f"wrote {path} ({fmt}, {len(conds)} condition{'s' if len(conds) != 1 else ''}, {n_fig} figures, "
          f"{len(doc.tables())} tables)")
    for p in dict.fromkeys(doc.problems):          # each note once, in order
        print(f"phugoid: note: {p}", file=sys.stderr)
    return 0
