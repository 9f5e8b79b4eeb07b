"""Helpers shared by the command modules."""
from __future__ import annotations

import argparse
import json
import math

from phugoid.errors import PhugoidError


def finite_float(text: str) -> float:
    """argparse type: a finite number (``nan``, ``inf`` and overflowing literals are refused)."""
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got '{text}'") from None
    if not math.isfinite(x):
        raise argparse.ArgumentTypeError(f"expected a finite number, got '{text}'")
    return x


AIRCRAFT_HELP = ("built-in aircraft name (see `phugoid list`), path to a .toml file, an AVL geometry (path ending "
                 "in .avl, with --mass and --alpha-deg or --cl), or a JSBSim aircraft: "
                 "jsbsim:NAME (see `phugoid list --jsbsim`) or the path of a JSBSim aircraft folder or XML file")


def float_list(text: str) -> tuple[float, ...]:
    """argparse type: one finite number or a comma-separated list of them."""
    parts = [t for t in text.replace(" ", "").split(",")]
    if not parts or any(not t for t in parts):
        raise argparse.ArgumentTypeError(f"expected a number or a comma-separated list of numbers, got '{text}'")
    return tuple(finite_float(t) for t in parts)


def add_aircraft_args(p, *, all_flag=True, jsbsim=True, form="matrix"):
    p.add_argument("aircraft", metavar="AIRCRAFT", help=AIRCRAFT_HELP)
    p.add_argument("--condition", "-c", metavar="NAME", help="flight condition name")
    if all_flag:
        p.add_argument("--all", action="store_true", help="every condition of the aircraft")
    if jsbsim:
        add_jsbsim_args(p, form=form)


def add_avl_args(p):
    """Options of an AVL aircraft (AIRCRAFT ending in .avl): where AVL trims it (docs/avl.md).

    --speed-kts and --altitude-ft are shared with the JSBSim group (one value for AVL).
    """
    g = p.add_argument_group("AVL aircraft", "trimmed by AVL (OptVL) at this condition; --speed-kts and "
                             "--altitude-ft (JSBSim group) apply too (docs/avl.md)")
    g.add_argument("--mass", metavar="FILE.mass", help="AVL mass file (default: the .mass beside the .avl)")
    g.add_argument("--alpha-deg", type=finite_float, metavar="DEG", help="angle of attack [deg] AVL trims at")
    g.add_argument("--cl", type=finite_float, metavar="CL", help="lift coefficient AVL trims to (instead of "
                   "--alpha-deg)")
    g.add_argument("--speed-mps", type=finite_float, metavar="M/S", help="true airspeed [m/s] (or --speed-kts; "
                   "default: the level-flight speed from the weight)")
    g.add_argument("--altitude-m", type=finite_float, metavar="M", help="altitude [m] (or --altitude-ft; default 0)")
    g.add_argument("--cd0", type=finite_float, metavar="CD0", help="drag coefficient added to AVL's CDp (default 0)")
    g.add_argument("--polar-k", type=finite_float, metavar="K",
                   help="add k CL^2 to AVL's drag (profile drag only: AVL's induced drag is in already)")


AVL_OPTIONS = ("mass", "alpha_deg", "cl", "speed_mps", "altitude_m", "cd0", "polar_k")


def is_avl_ref(text) -> bool:
    """True for an AVL geometry: a path ending in ``.avl``."""
    return str(text).lower().endswith(".avl")


def _one(values, opt):
    if values is None or isinstance(values, float):
        return values
    if len(values) != 1:
        raise PhugoidError(f"{opt} takes one value for an AVL aircraft, got {len(values)}")
    return values[0]


def avl_kwargs(args) -> dict:
    """:func:`phugoid.interop.avl.from_avl` keywords (SI) from the AVL options (one-line errors)."""
    from phugoid.units import DEG, FT, KT

    for opt, given in (("--gamma-deg", getattr(args, "gamma_deg", 0.0)), ("--flaps", getattr(args, "flaps", 0.0)),
                       ("--gear-down", getattr(args, "gear_down", False)),
                       ("--jsbsim-root", getattr(args, "jsbsim_root", None))):
        if given:
            raise PhugoidError(f"{opt} applies to JSBSim aircraft only, not to the AVL geometry '{args.aircraft}'")
    alpha, cl = getattr(args, "alpha_deg", None), getattr(args, "cl", None)
    if (alpha is None) == (cl is None):
        raise PhugoidError(f"{args.aircraft}: an AVL aircraft needs exactly one of --alpha-deg and --cl "
                           f"({'both' if alpha is not None else 'neither'} given)")
    kts, mps = _one(getattr(args, "speed_kts", None), "--speed-kts"), getattr(args, "speed_mps", None)
    ft, m = _one(getattr(args, "altitude_ft", None), "--altitude-ft"), getattr(args, "altitude_m", None)
    if kts is not None and mps is not None:
        raise PhugoidError("give --speed-kts or --speed-mps, not both")
    if ft is not None and m is not None:
        raise PhugoidError("give --altitude-ft or --altitude-m, not both")
    speed = kts * KT if kts is not None else mps
    if speed is not None and not speed > 0:
        raise PhugoidError(f"{args.aircraft}: the speed must be positive, got {kts if kts is not None else mps:g}")
    k = getattr(args, "polar_k", None)
    cd0 = getattr(args, "cd0", None) or 0.0
    return dict(mass_file=getattr(args, "mass", None), alpha=None if alpha is None else alpha * DEG, CL=cl,
                speed=speed, altitude=ft * FT if ft is not None else (m or 0.0),
                CD0=cd0 if k is None else 0.0, CD_polar=None if k is None else (cd0, k))


def add_jsbsim_args(p, *, grid=True, linear=True, form="matrix", required=True, avl=None):
    """Options of a JSBSim aircraft (AIRCRAFT = jsbsim:NAME or a JSBSim folder/XML): where to trim it.

    ``grid``: --altitude-ft and --speed-kts take lists (one condition per point); ``linear``: the
    linearisation options; ``form``: the default of --jsbsim-form (None: no such option);
    ``required``: --altitude-ft and --speed-kts required when not ``grid``; ``avl`` (default
    ``grid``): add the AVL group too (:func:`add_avl_args`), as every analysis command has it.
    """
    g = p.add_argument_group("JSBSim aircraft", "trimmed by JSBSim at this flight condition (docs/jsbsim.md)")
    if grid:
        g.add_argument("--altitude-ft", type=float_list, metavar="FT[,FT...]",
                       help="altitude above sea level [ft] (required); a list makes a grid with --speed-kts, "
                            "one condition per point that trims")
        g.add_argument("--speed-kts", type=float_list, metavar="KT[,KT...]", help="true airspeed [kt] (required)")
    else:
        g.add_argument("--altitude-ft", type=finite_float, required=required, metavar="FT",
                       help="altitude above sea level [ft]")
        g.add_argument("--speed-kts", type=finite_float, required=required, metavar="KT", help="true airspeed [kt]")
    g.add_argument("--gamma-deg", type=finite_float, default=0.0, metavar="DEG",
                   help="flight-path angle [deg] (default 0: level flight)")
    g.add_argument("--flaps", type=finite_float, default=0.0, metavar="F",
                   help="flap setting, fraction of full travel 0-1 (default 0)")
    g.add_argument("--gear-down", action="store_true", help="gear down (default up where retractable)")
    g.add_argument("--jsbsim-root", metavar="DIR",
                   help="a JSBSim tree (aircraft/, engine/, systems/) to find NAME in (default: the one "
                        "bundled with the jsbsim package)")
    if form is not None:
        g.add_argument("--jsbsim-form", choices=("matrix", "derivatives"), default=form,
                       help=f"the JSBSim aircraft as its linear model ('matrix') or as stability derivatives at "
                            f"the trim point ('derivatives', as `phugoid import jsbsim` writes; default {form})")
    if linear:
        g.add_argument("--linearization", choices=("phugoid", "jsbsim"), default="phugoid",
                       help="phugoid's central differences (default) or JSBSim's FGLinearization")
        g.add_argument("--keep-states", action="store_true",
                       help="keep the heading and altitude states in the linear model")
    if grid if avl is None else avl:
        add_avl_args(p)


JSBSIM_OPTIONS = ("altitude_ft", "speed_kts", "jsbsim_root")


def load_cli_aircraft(args):
    """The aircraft named on the command line: a phugoid file or built-in name, an AVL geometry
    trimmed by AVL (:func:`phugoid.from_avl`), or a JSBSim model trimmed and linearised at
    --altitude-ft, --speed-kts (:func:`phugoid.from_jsbsim`)."""
    from phugoid.interop.jsbsim_session import is_jsbsim_ref

    if is_avl_ref(args.aircraft):
        from phugoid.interop.avl import from_avl

        return from_avl(args.aircraft, **avl_kwargs(args))
    given = [o for o in AVL_OPTIONS if getattr(args, o, None) is not None]
    if given:
        raise PhugoidError(f"--{given[0].replace('_', '-')} applies to AVL aircraft (a .avl file) only, not to "
                           f"'{args.aircraft}'")
    if not is_jsbsim_ref(args.aircraft):
        given = [o for o in JSBSIM_OPTIONS if getattr(args, o, None) is not None]
        if given:
            opt = "--" + given[0].replace("_", "-")
            raise PhugoidError(f"{opt} applies to JSBSim aircraft (jsbsim:NAME) only, not to '{args.aircraft}'")
        from phugoid import load_aircraft
        return load_aircraft(args.aircraft)
    from phugoid.units import DEG, FT, KT

    for opt in ("altitude_ft", "speed_kts"):
        if getattr(args, opt, None) is None:
            raise PhugoidError(f"{args.aircraft}: a JSBSim aircraft needs --{opt.replace('_', '-')} "
                               "(where to trim it)")
    options = dict(gamma=args.gamma_deg * DEG, flaps=args.flaps, gear_down=True if args.gear_down else None,
                   root=args.jsbsim_root, method=args.linearization, keep_states=args.keep_states,
                   form=args.jsbsim_form)
    hs = [h * FT for h in args.altitude_ft]
    vs = [v * KT for v in args.speed_kts]
    if len(hs) == 1 and len(vs) == 1:
        from phugoid.interop.jsbsim import from_jsbsim

        return from_jsbsim(args.aircraft, altitude=hs[0], speed=vs[0], **options)
    import warnings

    from phugoid.envelope.jsbsim_envelope import jsbsim_envelope
    from phugoid.envelope.progress import StderrProgress
    from phugoid.errors import PhugoidWarning

    env = jsbsim_envelope(args.aircraft, altitudes=hs, speeds=vs, progress=StderrProgress("trim"), **options)
    for f in env.failures:
        warnings.warn(PhugoidWarning(f"point left out: {f.message}"))
    return env.aircraft


def selected_conditions(aircraft, args):
    if getattr(args, "all", False):
        if args.condition:
            raise PhugoidError("give --condition NAME or --all, not both")
        return list(aircraft.conditions)
    return [aircraft.condition(args.condition)]


def _clean(o):
    if isinstance(o, float):
        return o if math.isfinite(o) else None
    if isinstance(o, dict):
        return {k: _clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_clean(v) for v in o]
    return o


def dumps(obj) -> str:
    return json.dumps(_clean(obj), indent=2)


#: Resolution of the figures the commands save [dots per inch] (issue 15: sharp in the docs).
DEFAULT_DPI = 150
#: The --dpi values accepted [dots per inch] (those of `phugoid report --dpi`).
DPI_RANGE = (20, 600)


def dpi_type(text: str) -> int:
    """argparse type of --dpi: a whole number of dots per inch in :data:`DPI_RANGE`."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of dots per inch, got '{text}'") from None
    lo, hi = DPI_RANGE
    if not lo <= n <= hi:
        raise argparse.ArgumentTypeError(f"must be between {lo} and {hi} [dots per inch], got {n}")
    return n


def add_dpi_arg(p):
    """Add ``--dpi N`` (resolution of the saved figure; default :data:`DEFAULT_DPI`) to parser or group ``p``."""
    lo, hi = DPI_RANGE
    p.add_argument("--dpi", type=dpi_type, default=DEFAULT_DPI, metavar="N",
                   help=f"resolution of a saved PNG figure [dots per inch], {lo}-{hi} (default {DEFAULT_DPI}; "
                        "SVG and PDF figures are vector drawings)")


def add_figure_format_arg(p):
    """Add ``--figure-format png|svg`` (default: the file's extension; see :func:`figure_format_for`,
    which the command must call where it checks its output files) to parser or group ``p``."""
    p.add_argument("--figure-format", choices=FIGURE_FORMAT_CHOICES, default=None,
                   help="format of the saved figure: png or svg (default: the file's extension); a file name "
                        "with another figure extension is refused")


#: The formats --figure-format names.
FIGURE_FORMAT_CHOICES = ("png", "svg")


def figure_format_for(args, path, flag: str) -> str:
    """The format to save the figure file ``path`` (given with ``flag``) in: --figure-format if given, else
    the file's extension, else png.  A --figure-format the extension contradicts is an error (one line,
    exit 2), raised before any work when called where the output files are checked."""
    ext = figure_format(path)
    chosen = getattr(args, "figure_format", None)
    if chosen is None:
        return ext or "png"
    if ext and ext != chosen:
        raise PhugoidError(f"{flag} '{path}' is a .{ext} file but --figure-format is {chosen}: give a "
                           f".{chosen} file name or leave out --figure-format")
    return chosen


def save_figure(fig, path, *, fmt=None, dpi=DEFAULT_DPI):
    """Save a matplotlib figure to ``path`` (a temporary file of :class:`phugoid.io.outputs.OutputFiles`).

    ``dpi`` [dots per inch] sets the pixel size of a PNG (figure size [in] times dpi) and
    is recorded in its metadata.  The figures of :mod:`phugoid.plotting` are made without
    pyplot, so there is nothing to close (and pyplot, with its backend, is not imported).
    """
    try:
        fig.savefig(path, dpi=dpi, format=fmt)
    except OSError as exc:
        raise PhugoidError(f"cannot write {path}: {exc.strerror or exc}") from None
    except ValueError as exc:
        raise PhugoidError(f"cannot save figure {path}: {exc}") from None


def figure_format(path) -> str:
    """The figure format named by the extension of ``path`` (``png``, ``pdf`` ...)."""
    import os

    return os.path.splitext(os.fspath(path))[1].lstrip(".").lower()


#: What --units says in every command's help (see :func:`file_units` for the default).
UNITS_HELP = ("unit system of the numbers shown: SI (m, m/s, N, kg) or imperial (ft, ft/s, lbf, slug); default the "
              "aircraft file's (its `units`); a JSBSim aircraft counts as imperial (its XML is in ft, lbf, slug), "
              "an AVL geometry as SI (phugoid reads its lengths in metres)")


def add_units_arg(p, what: str = "") -> None:
    """Add ``--units SI|imperial`` (default None: :func:`file_units`) to parser or group ``p``.

    ``what``: which numbers of the command follow it, appended to :data:`UNITS_HELP`.
    """
    from phugoid.units import UNIT_SYSTEMS

    p.add_argument("--units", choices=UNIT_SYSTEMS, default=None,
                   help=UNITS_HELP + (f"; {what}" if what else ""))


def file_units(aircraft, ref=None) -> str:
    """The unit system of an aircraft's own file: ``"SI"`` or ``"imperial"``.

    A phugoid TOML file: its ``units`` (``Aircraft.units``). A JSBSim aircraft (``ref`` a
    ``jsbsim:NAME``, folder or XML): imperial, the system of JSBSim's XML and of the
    --altitude-ft/--speed-kts options that place it. An AVL geometry (``ref`` ending in
    ``.avl``): SI (phugoid reads AVL lengths in metres and its options are --speed-mps,
    --altitude-m). Anything else: SI.
    """
    from phugoid.units import UNIT_SYSTEMS

    if ref is not None:
        from phugoid.interop.jsbsim_session import is_jsbsim_ref

        if is_avl_ref(ref):
            return "SI"
        if is_jsbsim_ref(ref):
            return "imperial"
    units = getattr(aircraft, "units", None)
    return units if units in UNIT_SYSTEMS else "SI"


def output_units(args, aircraft) -> str:
    """The unit system of a command's output: ``--units`` when given, else :func:`file_units`."""
    choice = getattr(args, "units", None)
    return choice if choice is not None else file_units(aircraft, getattr(args, "aircraft", None))
