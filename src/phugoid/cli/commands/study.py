"""`phugoid study`: modes against airspeed, altitude, mass, inertia or c.g. (Stengel (2012)'s fighter tables),
or against an AVL geometry parameter with AVL re-run per point (``--vary avl:NAME=...``, docs/avl.md)."""
from __future__ import annotations

from phugoid.cli.commands._analysis import add_common, check_axes, load
from phugoid.cli.common import add_dpi_arg, add_figure_format_arg

NAME = "study"
HELP = "parameter study: modes against one or two varied inputs"
DESCRIPTION = (HELP + ". Parameters (units): airspeed [m/s], airspeed_kt [kt], airspeed_fps [ft/s], mach, "
               "altitude [m], altitude_ft [ft], mass [kg], mass_lb [lb], mass_pct [% change], Iyy [kg m^2], "
               "Iyy_slugft2, Iyy_pct, Ixx, Izz (and _pct), xcg [fraction of MAC], dxcg, or any nondimensional "
               "derivative of the condition (e.g. Cm_alpha). Ranges: NAME=START:STOP:STEP (STOP included) or "
               "NAME=V1,V2,... For an AVL geometry (AIRCRAFT.avl), avl:NAME changes AVL's input and re-runs AVL "
               "per point: avl:xcg [fraction of Cref aft of the wing's MAC leading edge], avl:xcg_m [m], "
               "avl:tail_area or avl:area@SURFACE [area factor], avl:sweep or avl:sweep@SURFACE [deg, leading "
               "edge] (docs/avl.md)")


def add_arguments(p):
    add_common(p, theta1=False, form="derivatives",   # a study varies derivative data
               units="V and qbar in the tables (each varied parameter keeps its own unit)")
    p.add_argument("--vary", required=True, metavar="NAME=RANGE",
                   help="e.g. airspeed=100:300:20, or avl:xcg=0.1:0.3:0.05 for an AVL geometry")
    p.add_argument("--vary2", metavar="NAME=RANGE", help="a second parameter (grid of every combination)")
    p.add_argument("--hold", default="qbar", metavar="qbar|mach|airspeed",
                   help="held when the altitude varies (default qbar)")
    p.add_argument("--plot", metavar="FILE", help="save the eigenvalue loci (.png, .pdf, .svg; one --vary only)")
    add_dpi_arg(p)
    add_figure_format_arg(p)


def _avl_study(args, v1, v2):
    """(name, files to protect, the study to run) of a study over AVL parameters (checked first)."""
    from pathlib import Path

    from phugoid.cli.common import avl_kwargs, is_avl_ref
    from phugoid.envelope.avl_study import avl_study, is_avl_parameter
    from phugoid.envelope.progress import StderrProgress
    from phugoid.errors import PhugoidError

    if not is_avl_ref(args.aircraft):
        raise PhugoidError(f"--vary {v1[0]}: an AVL parameter needs an AVL geometry (AIRCRAFT ending in .avl), "
                           f"not '{args.aircraft}'")
    if v2 is not None and not is_avl_parameter(v2[0]):
        raise PhugoidError(f"--vary2 {v2[0]}: with an AVL parameter in --vary, --vary2 must be one too (avl:NAME)")
    if args.condition:
        raise PhugoidError("--condition does not apply to an AVL study (AVL trims at --alpha-deg or --cl)")
    kw = avl_kwargs(args)
    protect = [("AVL geometry", args.aircraft),
               ("AVL mass file", kw["mass_file"] or str(Path(args.aircraft).with_suffix(".mass")))]
    axes = check_axes(args.axes)
    return Path(args.aircraft).stem, protect, lambda: avl_study(args.aircraft, vary=v1, vary2=v2, axes=axes,
                                                                progress=StderrProgress("AVL study"), **kw)


def run(args) -> int:
    from phugoid.cli.common import dumps, figure_format_for, file_units, output_units, save_figure
    from phugoid.envelope.avl_study import is_avl_parameter
    from phugoid.envelope.study import parameter_study, parse_range
    from phugoid.errors import PhugoidError
    from phugoid.io.outputs import FIGURE_FORMATS, OutputFiles

    v1 = parse_range(args.vary)
    v2 = parse_range(args.vary2, option="--vary2") if args.vary2 else None
    if is_avl_parameter(v1[0]):
        name, protect, study = _avl_study(args, v1, v2)
        cond_name = "avl"
        units = args.units or file_units(None, args.aircraft)
    else:
        if v2 is not None and is_avl_parameter(v2[0]):
            raise PhugoidError(f"--vary2 {v2[0]}: an AVL parameter goes in --vary (and --vary2 may be a second one)")
        ac, cond = load(args)
        name, cond_name, protect = ac.name, cond.name, [("aircraft file", ac.path or None)]
        units = output_units(args, ac)

        def study():
            return parameter_study(ac, cond, vary=v1, vary2=v2, axes=check_axes(args.axes), hold=args.hold)
    with OutputFiles(protect=protect) as outputs:
        tmp = outputs.add(args.plot, flag="--plot", formats=FIGURE_FORMATS) if args.plot else None
        fmt = figure_format_for(args, args.plot, "--plot") if args.plot else None
        res = study()
        if tmp is not None:
            from phugoid.plotting.loci import loci_plot

            save_figure(loci_plot(res), tmp, fmt=fmt, dpi=args.dpi)
        outputs.commit()
    if res.left_out:
        import warnings

        from phugoid.errors import PhugoidWarning

        for line in res.left_out:
            warnings.warn(PhugoidWarning(f"point left out: {line}"))
    if args.format == "json":
        d = {"aircraft": name, "condition": cond_name}
        d.update(res.to_dict())
        print(dumps(d))
    else:
        print(res.to_text(units=units))
        if args.plot:
            print(f"wrote {args.plot}")
    return 0
