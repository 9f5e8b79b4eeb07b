"""`phugoid bode`: frequency response of an output/input pair (Bode or Nichols), margins, pitch bandwidth."""
from __future__ import annotations

from phugoid.cli.common import add_aircraft_args, add_dpi_arg, add_figure_format_arg, add_units_arg, finite_float

NAME = "bode"
HELP = "frequency response output/input: gain and phase, margins of a closed loop, MIL-STD-1797A bandwidth"
DESCRIPTION = (HELP + ". Outputs: u, V, alpha, w, q, theta, gamma, n_z (longitudinal); beta, v, p, r, phi "
               "(lateral). Inputs: the model's controls and wind_V, wind_alpha, wind_beta. --loop-gain K reports "
               "the gain and phase margins of the loop INPUT = v + K OUTPUT (return ratio -K G; the sign of "
               "`phugoid locus`). Gain in dB of the ratio in the --units system (rad, m/s or ft/s, g), phase "
               "in degrees.")


def add_arguments(p):
    add_aircraft_args(p, all_flag=False)
    p.add_argument("--output", "-y", required=True, help="output name (q, theta, n_z, r ...)")
    p.add_argument("--input", "-u", required=True, help="input name (elevator, rudder, wind_alpha ...)")
    p.add_argument("--w-min", type=finite_float, metavar="RAD_S", help="lowest frequency [rad/s] (default: "
                   "a tenth of the slowest root)")
    p.add_argument("--w-max", type=finite_float, metavar="RAD_S", help="highest frequency [rad/s] (default: "
                   "ten times the fastest root)")
    p.add_argument("--points", type=int, default=500, metavar="N", help="number of frequencies (default 500)")
    p.add_argument("--loop-gain", type=finite_float, metavar="K",
                   help="report the gain and phase margins of the loop INPUT = v + K OUTPUT")
    p.add_argument("--delay-s", type=finite_float, default=0.0, metavar="S",
                   help="pure time delay in the response [s] (default 0)")
    p.add_argument("--bandwidth", choices=("A", "C"), metavar="CATEGORY",
                   help="MIL-STD-1797A pitch-attitude bandwidth and phase delay, graded for Category A or C "
                        "(needs --output theta; boundaries unverified, see docs/frequency.md)")
    p.add_argument("--nichols", action="store_true", help="with --plot: a Nichols chart instead of a Bode diagram")
    p.add_argument("--plot", metavar="FILE", help="save the figure (.png, .pdf, .svg)")
    add_dpi_arg(p)
    add_figure_format_arg(p)
    p.add_argument("--format", choices=("table", "json", "csv"), default="table")
    add_units_arg(p, "the gain of a speed output or input (u, V, w, v; wind_V) and --loop-gain K [input per "
                     "output unit]")


def frequencies(args, poles):
    """The frequency grid of --w-min, --w-max, --points [rad/s]."""
    import numpy as np

    from phugoid.errors import PhugoidError
    from phugoid.linear.frequency import default_frequencies

    if not 2 <= args.points <= 100000:
        raise PhugoidError(f"--points must be 2 to 100000, got {args.points}")
    base = default_frequencies(poles, n=args.points)
    lo = base[0] if args.w_min is None else args.w_min
    hi = base[-1] if args.w_max is None else args.w_max
    if not (lo > 0 and hi > lo):
        raise PhugoidError(f"need 0 < --w-min < --w-max [rad/s], got {lo:g} and {hi:g}")
    return np.logspace(np.log10(lo), np.log10(hi), args.points)


def run(args) -> int:
    import dataclasses

    import numpy as np

    from phugoid.cli.commands._analysis import load
    from phugoid.cli.common import dumps, figure_format_for, output_units, save_figure
    from phugoid.io.tables import display_unit
    from phugoid.errors import ModelError, PhugoidError
    from phugoid.io.outputs import FIGURE_FORMATS, OutputFiles
    from phugoid.linear.frequency import frequency_response
    from phugoid.linear.transfer import axes_of_output, condition_model

    if args.delay_s < 0:
        raise PhugoidError(f"--delay-s must be >= 0 [s], got {args.delay_s:g}")
    if args.nichols and not args.plot:
        raise PhugoidError("--nichols draws a figure: give --plot FILE")
    if args.bandwidth and args.output != "theta":
        raise PhugoidError("--bandwidth is the pitch-attitude criterion: use --output theta")
    ac, cond = load(args)
    with OutputFiles(protect=[("aircraft file", ac.path or None)]) as outputs:
        tmp = outputs.add(args.plot, flag="--plot", formats=FIGURE_FORMATS) if args.plot else None
        fmt = figure_format_for(args, args.plot, "--plot") if args.plot else None
        model = condition_model(ac, cond, axes_of_output(args.output))
        w = frequencies(args, model.eigenvalues())
        fr = frequency_response(model, args.output, args.input, w, delay_s=args.delay_s)
        if not np.any(fr.response):
            raise ModelError(f"{args.output} does not respond to {args.input} in this model (zero response)")
        # the ratio in the output unit system: G x f_y / f_u (a K given in it is K x f_u / f_y in SI)
        units = output_units(args, ac)
        (yu, fy), (uu, fu) = display_unit(fr.output_unit, units), display_unit(fr.input_unit, units)
        loop = margins = None
        if args.loop_gain is not None:
            loop = frequency_response(model, args.output, args.input, w, gain=-args.loop_gain * fy / fu,
                                      delay_s=args.delay_s)
            margins = loop.margins()
        bw = grade = None
        if args.bandwidth:
            from phugoid.qualities.bandwidth import grade_bandwidth, pitch_bandwidth

            bw = pitch_bandwidth(model, output="theta", input=args.input, delay_s=args.delay_s)
            grade = grade_bandwidth(bw, category=args.bandwidth) if bw.omega_bw is not None else None
        if fy / fu != 1.0 or (yu, uu) != (fr.output_unit, fr.input_unit):
            fr = dataclasses.replace(fr, response=fr.response * (fy / fu), output_unit=yu, input_unit=uu,
                                     evaluate=None)
        if tmp is not None:
            from phugoid.plotting.bode import bode_plot, nichols_plot

            title = f"{ac.name} {cond.name}: {args.output}/{args.input}"
            shown = loop if loop is not None else fr
            fig = (nichols_plot if args.nichols else bode_plot)(shown, margins=margins, title=title)
            save_figure(fig, tmp, fmt=fmt, dpi=args.dpi)
        outputs.commit()
    _print(args, ac, cond, fr, margins, bw, grade, dumps)
    return 0


def _print(args, ac, cond, fr, margins, bw, grade, dumps):
    import math

    if args.format == "json":
        d = fr.to_dict()
        d.update(aircraft=ac.name, condition=cond.name)
        if margins is not None:
            d["loop"] = {"law": f"{args.input} = v + K {args.output}", "K": args.loop_gain,
                         "margins": margins.to_dict()}
        if bw is not None:
            d["bandwidth"] = bw.to_dict()
            if grade is not None:
                d["bandwidth"]["grade"] = grade.to_dict()
        print(dumps(d))
    elif args.format == "csv":
        print("omega_rad_s,magnitude,magnitude_db,phase_deg")
        for w, m, db, ph in zip(fr.omega, fr.magnitude, fr.magnitude_db, fr.phase_deg):
            print(f"{w:.10g},{m:.10g},{db:.10g},{ph:.10g}")
    else:
        head = f"{ac.name} / {cond.name}: {fr.output}/{fr.input} frequency response ({fr.output_unit}/{fr.input_unit})"
        print(head)
        print("=" * len(head))
        print(f"{'omega [rad/s]':>14} {'gain [dB]':>11} {'phase [deg]':>12}")
        idx = sorted(set(int(round(x)) for x in [k * (fr.omega.size - 1) / 20 for k in range(21)]))
        for i in idx:
            print(f"{fr.omega[i]:14.5g} {fr.magnitude_db[i]:11.4f} {fr.phase_deg[i]:12.3f}")
        print(f"({fr.omega.size} frequencies; --format csv prints every one)")
        if margins is not None:
            def f(x, unit):
                return f"{x:.4g} {unit}" if math.isfinite(x) else "none in the range"
            print(f"loop {args.input} = v + {args.loop_gain:g} {args.output} (return ratio -K G):")
            print(f"  gain margin  {f(margins.gain_margin_db, 'dB')}"
                  + (f" at {margins.phase_crossover:.4g} rad/s" if margins.phase_crossover is not None else ""))
            print(f"  phase margin {f(margins.phase_margin_deg, 'deg')}"
                  + (f" at {margins.gain_crossover:.4g} rad/s" if margins.gain_crossover is not None else ""))
        if bw is not None:
            print(f"MIL-STD-1797A pitch-attitude bandwidth (theta/{args.input}, sign {bw.sign:+g}):")
            for lab, x in (("omega_BW", bw.omega_bw), ("omega_BW phase (-135 deg)", bw.omega_bw_phase),
                           ("omega_BW gain (6 dB)", bw.omega_bw_gain), ("omega_180", bw.omega_180)):
                print(f"  {lab:<26} " + (f"{x:.4g} rad/s" if x is not None and math.isfinite(x) else "none"))
            print(f"  tau_p                      {bw.tau_p:.4g} s" + (f"  ({bw.note})" if bw.note else ""))
            if grade is not None:
                print(f"  Category {args.bandwidth}: Level {grade.level} (boundaries unverified: see docs/frequency.md)")
