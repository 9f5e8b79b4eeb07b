"""`phugoid sweep`: the modes and MIL-F-8785C Levels over a Mach x altitude (x weight) grid, in parallel and
resumable (docs/scale.md)."""
from __future__ import annotations

from phugoid.cli.common import AIRCRAFT_HELP, add_dpi_arg, add_figure_format_arg, finite_float
from phugoid.cli.parallel import add_parallel_args

NAME = "sweep"
HELP = "modes and MIL-F-8785C Levels over a flight-envelope grid, saved to a resumable NetCDF store"
DESCRIPTION = (HELP + ". Ranges are START:STOP:STEP (STOP included) or V1,V2,...; e.g. `phugoid sweep xv5a "
               "--mach 0.3:0.9:0.05 --altitude-ft 0:40000:5000 --out envelope.nc`. Rerunning the same command "
               "computes only the points not yet in --out. A JSBSim aircraft (jsbsim:NAME) is trimmed and "
               "linearised by JSBSim at every point (--mach or --speed-kts).")
_MODES = ("short_period", "phugoid", "dutch_roll", "roll", "spiral")


def add_arguments(p) -> None:
    p.add_argument("aircraft", metavar="AIRCRAFT", help=AIRCRAFT_HELP)
    g = p.add_argument_group("grid")
    g.add_argument("--mach", metavar="RANGE", help="Mach numbers, e.g. 0.3:0.9:0.05")
    g.add_argument("--speed-kts", metavar="RANGE", help="true airspeeds [kt] instead of --mach (JSBSim aircraft)")
    g.add_argument("--altitude-ft", metavar="RANGE", help="altitudes [ft], e.g. 0:40000:5000")
    g.add_argument("--altitude-m", metavar="RANGE", help="altitudes [m] (instead of --altitude-ft)")
    g.add_argument("--weight", metavar="RANGE", help="weights in the aircraft file's units (lbf for an imperial "
                   "file, N for SI); default as tabulated")
    a = p.add_argument_group("model")
    a.add_argument("--condition", "-c", metavar="NAME", help="hold this condition's derivatives at every point "
                   "(default: interpolate between the conditions where they form a Mach-altitude grid)")
    a.add_argument("--extrapolate", choices=("hold", "linear"), default="hold",
                   help="derivatives outside the tabulated range (default hold; such points are flagged)")
    a.add_argument("--axes", choices=("longitudinal", "lateral", "both"), default="both",
                   help="axes swept (default both, where the data have them)")
    a.add_argument("--trim", action="store_true", help="trim the nonlinear model of --condition at every point")
    a.add_argument("--class", dest="aircraft_class", metavar="CLASS", help="MIL-F-8785C class (default: the file's)")
    a.add_argument("--category", metavar="CAT", help="flight-phase category A, B or C (default: the file's)")
    a.add_argument("--cap-form", choices=("8785C", "1797"), default="8785C", help="short-period criterion")
    a.add_argument("--no-levels", action="store_true", help="skip the MIL-F-8785C Levels")
    j = p.add_argument_group("JSBSim aircraft", "trimmed by JSBSim at every point (docs/jsbsim.md)")
    j.add_argument("--gamma-deg", type=finite_float, default=0.0, metavar="DEG", help="flight-path angle [deg]")
    j.add_argument("--flaps", type=finite_float, default=0.0, metavar="F", help="flap setting 0-1")
    j.add_argument("--gear-down", action="store_true", help="gear down")
    j.add_argument("--jsbsim-root", metavar="DIR", help="a JSBSim tree to find NAME in")
    j.add_argument("--linearization", choices=("phugoid", "jsbsim"), default="phugoid",
                   help="phugoid's central differences (default) or JSBSim's FGLinearization")
    add_parallel_args(p)
    o = p.add_argument_group("output")
    o.add_argument("--out", required=True, metavar="FILE", help="the store (.nc, NetCDF 4; resumable) or, with "
                   "--format csv, a flat table")
    o.add_argument("--format", choices=("netcdf", "csv"), help="default: csv for a .csv --out, else netcdf")
    o.add_argument("--force", action="store_true", help="start over: ignore and replace an existing --out store")
    o.add_argument("--retry-failed", action="store_true", help="compute again the points the store has as failed")
    o.add_argument("--plot", metavar="FILE", help="the report's envelope figure of --plot-mode (.png, .pdf, .svg; "
                   "phugoid aircraft)")
    o.add_argument("--plot-mode", choices=_MODES, default="short_period", help="mode drawn by --plot")
    add_dpi_arg(p)
    add_figure_format_arg(p)


def _range(text, option):
    """Values of a command-line range (``a:b:step`` or a list), one-line DataError naming ``option``."""
    from phugoid.envelope.study import parse_range
    from phugoid.errors import DataError

    try:
        return parse_range(f"v={text}", option=option)[1]
    except DataError as exc:
        msg = str(exc).replace(f"'v={text}'", repr(text)).replace("NAME=START:STOP:STEP", "START:STOP:STEP")
        msg = msg.replace("NAME=V1,V2,...", "V1,V2,...").replace(" (e.g. airspeed=100:300:20)", "")
        raise DataError(msg) from None


def _grid(args, jsbsim):
    from phugoid.errors import DataError
    from phugoid.units import FT, KT

    if (args.altitude_ft is None) == (args.altitude_m is None):
        raise DataError("give the altitudes with --altitude-ft or --altitude-m (one of them)")
    alt = (_range(args.altitude_ft, "--altitude-ft") * FT if args.altitude_ft is not None
           else _range(args.altitude_m, "--altitude-m"))
    if args.speed_kts is not None and not jsbsim:
        raise DataError(f"--speed-kts applies to JSBSim aircraft (jsbsim:NAME); sweep '{args.aircraft}' over --mach")
    if (args.mach is None) == (args.speed_kts is None):
        raise DataError("give the Mach numbers with --mach" + (" or the speeds with --speed-kts" if jsbsim else ""))
    mach = _range(args.mach, "--mach") if args.mach is not None else None
    speed = _range(args.speed_kts, "--speed-kts") * KT if args.speed_kts is not None else None
    for name, v in (("--mach", mach), ("--speed-kts", speed)):
        if v is not None and not (v > 0).all():
            raise DataError(f"{name}: every value must be positive, got {min(v):g}")
    return mach, speed, alt


def _jsbsim_options(args) -> dict:
    from phugoid.units import DEG

    return dict(gamma=args.gamma_deg * DEG, flaps=args.flaps, gear_down=True if args.gear_down else None,
                root=args.jsbsim_root, method=args.linearization)


def run(args) -> int:
    import time

    from phugoid.cli.common import figure_format_for
    from phugoid.cli.parallel import executor_from_args
    from phugoid.envelope.parallel_sweep import sweep_grid
    from phugoid.envelope.progress import StderrProgress
    from phugoid.errors import DataError
    from phugoid.interop.jsbsim_session import is_jsbsim_ref
    from phugoid.io.outputs import FIGURE_FORMATS, OutputFiles, check_output

    jsbsim = is_jsbsim_ref(args.aircraft)
    mach, speed, alt = _grid(args, jsbsim)
    fmt = args.format or ("csv" if str(args.out).lower().endswith(".csv") else "netcdf")
    axes = None if args.axes == "both" else [args.axes]
    common = dict(altitude=alt, axes=axes, levels=False if args.no_levels else None,
                  aircraft_class=args.aircraft_class, category=args.category, cap_form=args.cap_form)
    if jsbsim:
        for flag, given in (("--weight", args.weight), ("--condition", args.condition), ("--trim", args.trim),
                            ("--plot", args.plot)):
            if given:
                raise DataError(f"{flag} applies to phugoid aircraft, not to the JSBSim aircraft '{args.aircraft}'")
        target, kw, ac = args.aircraft, dict(mach=mach, speed=speed, jsbsim=_jsbsim_options(args)), None
        protect = []
    else:
        from phugoid import load_aircraft
        from phugoid.units import LBF

        ac = load_aircraft(args.aircraft)
        weight = None
        if args.weight is not None:
            weight = _range(args.weight, "--weight") * (LBF if ac.units == "imperial" else 1.0)
            if not (weight > 0).all():
                raise DataError("--weight: every value must be positive")
        kw = dict(mach=mach, weight=weight, method="hold" if args.condition else "auto", condition=args.condition,
                  extrapolate=args.extrapolate, trim=args.trim)
        target, protect = ac, [("aircraft file", ac.path or None)]
    out = check_output(args.out, flag="--out", protect=protect)
    store = str(out) if fmt == "netcdf" else None
    t0 = time.perf_counter()
    with OutputFiles(protect=protect) as outputs:
        csv_tmp = outputs.add(args.out, flag="--out") if fmt == "csv" else None
        plot_tmp = outputs.add(args.plot, flag="--plot", formats=FIGURE_FORMATS) if args.plot else None
        plot_fmt = figure_format_for(args, args.plot, "--plot") if args.plot else None
        with executor_from_args(args) as ex:
            res = sweep_grid(target, executor=ex, progress=StderrProgress("sweep"), store=store, force=args.force,
                             retry_failed=args.retry_failed, **common, **kw)
        if csv_tmp is not None:
            res.store.to_dataframe().to_csv(csv_tmp, index=False)
        if plot_tmp is not None:
            _plot(ac, mach, alt, kw, args, plot_tmp, plot_fmt)
        outputs.commit()
    _summary(args, res, time.perf_counter() - t0)
    return 0


def _plot(ac, mach, alt, kw, args, tmp, fmt) -> None:
    """The report's envelope figure (:func:`phugoid.plotting.envelope.envelope_plot`) of one serial sweep."""
    from phugoid.cli.common import save_figure
    from phugoid.envelope.sweep import sweep
    from phugoid.plotting.envelope import envelope_plot

    res = sweep(ac, mach=mach, altitude=alt, weight=None if kw["weight"] is None else kw["weight"][:1],
                method=kw["method"], condition=kw["condition"], extrapolate=kw["extrapolate"], trim=kw["trim"])
    fig = envelope_plot(res, args.plot_mode, aircraft_class=args.aircraft_class, category=args.category,
                        cap_form=args.cap_form)
    save_figure(fig, tmp, fmt=fmt, dpi=args.dpi)


def _summary(args, res, elapsed) -> None:
    import numpy as np

    st = res.store
    dims = " x ".join(f"{st.coords[d].size} {d}" for d in st.dims)
    print(f"phugoid sweep: {st.attrs.get('aircraft', args.aircraft)}, {dims} = {st.size} points")
    if res.resumed:
        print(f"resumed: {res.resumed} of {st.size} points already in {args.out}")
    print(f"computed {res.computed} points in {elapsed:.1f} s; {res.failed} failed")
    ext = int(np.count_nonzero(st.data["extrapolated"] == 1)) if "extrapolated" in st.data else 0
    if ext:
        print(f"{ext} points extrapolated (derivatives outside the tabulated range, '*' in the report; "
              f"variable 'extrapolated')")
    for name in ("short_period", "phugoid", "dutch_roll", "roll", "spiral"):
        lv = st.data.get(f"{name}_level")
        if lv is None:
            continue
        ok = st.status == 1
        counts = [int(np.count_nonzero(ok & (lv == k))) for k in (1, 2, 3, 4, 0)]
        print(f"  {name.replace('_', ' ')}: Level 1 {counts[0]}, Level 2 {counts[1]}, Level 3 {counts[2]}, "
              f"worse {counts[3]}, not graded {counts[4]}")
    flat_err, flat_status = st.error.reshape(-1), st.status.reshape(-1)
    failed = np.flatnonzero(flat_status == 2)
    for i in failed[:5]:
        where = ", ".join(_coord(args, d, st.coords[d][k]) for d, k in zip(st.dims, np.unravel_index(i, st.shape)))
        print(f"  failed at {where}: {flat_err[i]}")
    if failed.size > 5:
        print(f"  ... and {failed.size - 5} more (variable 'error')")
    print(f"wrote {args.out}" + (f" and {args.plot}" if args.plot else ""))


def _coord(args, dim, value) -> str:
    """A grid coordinate in the units of the command line."""
    from phugoid.units import FT, KT

    if dim == "altitude" and args.altitude_ft is not None:
        return f"{value / FT:,.0f} ft"
    if dim == "altitude":
        return f"{value:,.0f} m"
    if dim == "speed":
        return f"{value / KT:.1f} kt"
    if dim == "weight":
        return f"weight {value:,.0f} N"
    return f"M {value:.3g}"
