"""`phugoid simulate`: time response of the linear model to a pilot input, a wind or an initial condition."""
from __future__ import annotations

import math
import sys
from pathlib import Path

from phugoid.cli.common import (add_aircraft_args, add_dpi_arg, add_figure_format_arg, add_units_arg, figure_format_for,
                                finite_float, output_units, save_figure)

NAME = "simulate"
HELP = "time response to an input (doublet, step, Gehlot et al. (2019) manoeuvre, CSV file, wind) or initial condition"
DESCRIPTION = (
    "Simulate the linear model of an aircraft at a flight condition (exact zero-order hold) and write "
    "the time history as CSV (--out) and/or a figure (--plot). Angles on the command line and in the "
    "output are in degrees; speeds and lengths follow --units (default: the aircraft file's unit system).")

SHAPES = ("step", "pulse", "impulse", "doublet", "3211", "chirp", "ramp")
_LATERAL = {"aileron", "rudder", "beta_wind", "v_wind"}
_FROM_SHORT = {"de": "elevator", "da": "aileron", "dr": "rudder", "dT": "throttle", "df": "flap",
               "ih": "stabilizer"}


def add_arguments(p):
    add_aircraft_args(p, all_flag=False)
    src = p.add_argument_group("input (one of)")
    src.add_argument("--input", choices=SHAPES, help="input shape on --control")
    src.add_argument("--maneuver", metavar="NAME",
                     help="Gehlot et al. (2019) elevator manoeuvre: b747-study-1 (single doublet impulse), b747-study-2 "
                          "(multiple doublet impulses), b747-study-3 (single doublet), b747-study-4 (multiple "
                          "doublets), b747-study-5 (custom sequence); 0-300 s at 0.025 s")
    src.add_argument("--input-csv", metavar="FILE",
                     help="user input from a CSV file of time [s], value rows (header such as t_s,de_deg)")
    src.add_argument("--x0", metavar="STATE=VALUE", action="append", default=[],
                     help="initial state (deg, deg/s, or speed in --units); repeatable")
    shp = p.add_argument_group("input shape")
    shp.add_argument("--control", metavar="NAME",
                     help="channel: elevator, throttle, stabilizer, aileron, rudder, or a wind "
                          "(u_wind, w_wind, alpha_wind, v_wind, beta_wind); default elevator "
                          "(aileron for --axes lateral)")
    shp.add_argument("--amplitude-deg", type=finite_float, metavar="DEG", help="amplitude of an angle input [deg]")
    shp.add_argument("--amplitude", type=finite_float, metavar="A",
                     help="amplitude of a non-angle input (wind speed in m/s or ft/s per --units, throttle)")
    shp.add_argument("--start", type=finite_float, default=1.0, metavar="S", help="start time [s] (default 1)")
    shp.add_argument("--width", type=finite_float, default=1.0, metavar="S",
                     help="pulse width, doublet half-width, 3-2-1-1 unit [s] (default 1)")
    shp.add_argument("--duration", type=finite_float, default=None, metavar="S", help="chirp or ramp duration [s]")
    shp.add_argument("--f0-hz", type=finite_float, default=0.05, help="chirp start frequency [Hz] (default 0.05)")
    shp.add_argument("--f1-hz", type=finite_float, default=2.0, help="chirp end frequency [Hz] (default 2)")
    shp.add_argument("--csv-column", metavar="COL", help="value column of --input-csv (default: the second)")
    shp.add_argument("--csv-unit", metavar="UNIT",
                     help="unit of the --input-csv values if its header has none (deg, rad, mps, ftps)")
    sim = p.add_argument_group("simulation and output")
    sim.add_argument("--axes", choices=("longitudinal", "lateral"), help="model axes (default from --control)")
    sim.add_argument("--form", help="model form (napolitano, stability, body, hybrid; beta, v)")
    sim.add_argument("--t-end", type=finite_float, default=None, metavar="S", help="end time [s] (default 100)")
    sim.add_argument("--dt", type=finite_float, default=None, metavar="S", help="time step [s] (default 0.025)")
    sim.add_argument("--nz-x", type=finite_float, default=None, metavar="X",
                     help="also give n_z at X ahead of the c.g. (m or ft per --units)")
    add_units_arg(sim, "speeds and lengths of the CSV, the figure, the summary and of --x0, --amplitude "
                       "and --nz-x (angles are in degrees whatever the system)")
    sim.add_argument("--out", metavar="FILE",
                     help="write the time history as CSV ('-' for standard output); an existing file of that "
                          "name is replaced once every output is ready, a link is followed, input files are never "
                          "overwritten")
    sim.add_argument("--plot", metavar="FILE", help="save a time-history figure (.png, .pdf, .svg)")
    add_dpi_arg(sim)
    add_figure_format_arg(sim)
    sim.add_argument("--nonlinear", action="store_true",
                     help="simulate the nonlinear equations of motion (trimmed at the condition) instead of the linear model")
    sim.add_argument("--method", default="RK45", choices=("RK45", "DOP853", "LSODA", "BDF", "Radau", "RK23", "RK4"),
                     help="integrator for --nonlinear (scipy solve_ivp methods, or fixed-step RK4; default RK45)")
    sim.add_argument("--turbulence", choices=("light", "moderate", "severe"), default=None,
                     help="also fly through Dryden turbulence of MIL-F-8785C 3.7 at the condition's altitude "
                          "(u and w gusts longitudinal, v lateral; with --nonlinear too); may be the only input")
    sim.add_argument("--seed", type=int, default=None, metavar="N",
                     help="seed of the turbulence (numpy PCG64): the same seed gives the same gusts "
                          "(default: a fresh random seed)")
    sim.add_argument("--backend", choices=("auto", "numba", "numpy"), default=None,
                     help="numba or numpy: for a linear run the recursion (default numpy: one run per command "
                          "does not pay numba's import and cache load, about 0.5 s), with --nonlinear the "
                          "right-hand side and RK4 loop (default auto: numba for a long run when installed)")
    from phugoid.cli.commands.replay import add_flightgear_args

    add_flightgear_args(p)


def _speed_factor(units):
    from phugoid.units import FT

    return FT if units == "imperial" else 1.0


def _to_si(value, unit, units, what):
    """A command-line number in display units (deg, deg/s, m/s or ft/s, m or ft) to SI."""
    from phugoid.errors import PhugoidError

    if unit in ("rad", "rad/s"):
        return math.radians(value)
    if unit in ("m/s", "m"):
        return value * _speed_factor(units)
    if unit in ("-", "1", ""):
        return value
    raise PhugoidError(f"cannot convert {what} to {unit}")


def _model(ac, cond, axes, form):
    from phugoid import lateral_model, longitudinal_model

    if axes == "lateral":
        return lateral_model(ac, cond, form=form or "beta")
    return longitudinal_model(ac, cond, form=form or "napolitano")


def build_inputs(args, model, t):
    """{name: array [SI]} for the selected input source."""
    from phugoid.core import inputs as I
    from phugoid.errors import PhugoidError
    from phugoid.linear.response import WIND_INPUTS

    control = args.control or ("aileron" if model.axes == "lateral" else "elevator")
    if args.maneuver is not None:
        if control != "elevator":
            raise PhugoidError("the Gehlot et al. (2019) manoeuvres are elevator inputs; drop --control")
        _, de = I.b747_study_maneuver(args.maneuver)
        return {"elevator": de[:t.size]}, "elevator"
    if args.input_csv is not None:
        from phugoid.io.inputs_csv import read_input_csv

        tab = read_input_csv(args.input_csv, column=args.csv_column, unit=args.csv_unit)
        if args.control is None:
            control = _FROM_SHORT.get(tab.name, tab.name)
        if control not in model.inputs and control not in WIND_INPUTS:
            raise PhugoidError(f"{args.input_csv}: column '{tab.name}' is not an input of the model "
                               f"(inputs: {', '.join(model.inputs)}); choose one with --control")
        return {control: I.from_samples(t, tab.t, tab.values, kind="hold")}, control
    if args.input is None:
        return {}, None
    unit = WIND_INPUTS.get(control)
    if unit is None:
        if control not in model.inputs:
            raise PhugoidError(f"model has no input '{control}' (inputs: {', '.join(model.inputs)}, "
                               f"or a wind: {', '.join(WIND_INPUTS)})")
        unit = model.input_units[model.input_index(control)]
    if unit == "rad":
        if args.amplitude_deg is None:
            raise PhugoidError(f"--input {args.input} on {control} needs --amplitude-deg")
        if not abs(args.amplitude_deg) <= 90.0:
            raise PhugoidError(f"--amplitude-deg {args.amplitude_deg:g}: a linear model describes small "
                               f"perturbations; give at most 90 deg")
        amp = math.radians(args.amplitude_deg)
    else:
        if args.amplitude is None:
            raise PhugoidError(f"--input {args.input} on {control} [{unit}] needs --amplitude "
                               f"(not --amplitude-deg)")
        amp = _to_si(args.amplitude, unit, args.units, "--amplitude")
        V0 = float(model.V0)
        if unit == "m/s" and math.isfinite(V0) and not abs(amp) <= V0:
            raise PhugoidError(f"--amplitude {args.amplitude:g}: a linear model describes small perturbations; "
                               f"a speed input must be smaller than the airspeed ({V0:.4g} m/s)")
        if unit not in ("m/s",) and not abs(amp) <= 100.0:
            raise PhugoidError(f"--amplitude {args.amplitude:g} [{unit}]: too large for a small-perturbation "
                               f"model (at most 100)")
    dur = args.duration if args.duration is not None else max(t[-1] - args.start, args.width)
    params = {"amplitude": amp, "area": amp * args.width, "start": args.start, "width": args.width,
              "unit": args.width, "duration": dur, "f0_hz": args.f0_hz, "f1_hz": args.f1_hz}
    return {control: I.make_input(args.input, t, **params)}, control


def _x0(args, model):
    from phugoid.errors import PhugoidError

    x0 = {}
    for item in args.x0:
        name, sep, val = item.partition("=")
        if not sep:
            raise PhugoidError(f"--x0 expects STATE=VALUE, got '{item}'")
        i = model.state_index(name.strip())
        try:
            v = float(val)
        except ValueError:
            raise PhugoidError(f"--x0 {name}: '{val}' is not a number") from None
        if not math.isfinite(v):
            raise PhugoidError(f"--x0 {name}: expected a finite number, got '{val}'")
        x0[name.strip()] = _to_si(v, model.state_units[i], args.units, f"--x0 {name}")
    return x0


def _time(args):
    import numpy as np

    from phugoid.core.inputs import b747_study_time
    from phugoid.errors import PhugoidError

    if args.maneuver is not None:
        if args.dt is not None and abs(args.dt - 0.025) > 1e-12:
            raise PhugoidError("the Gehlot et al. (2019) manoeuvres are sampled at 0.025 s; drop --dt")
        t = b747_study_time()
        if args.t_end is not None:
            if not 0 < args.t_end <= 300:
                raise PhugoidError("--t-end must be in (0, 300] s for a Gehlot et al. (2019) manoeuvre")
            t = t[: int(round(args.t_end / 0.025)) + 1]
        return t
    dt = 0.025 if args.dt is None else args.dt
    t_end = 100.0 if args.t_end is None else args.t_end
    if not (dt > 0 and math.isfinite(dt)):
        raise PhugoidError("--dt must be a positive time step [s]")
    if not (t_end > dt and math.isfinite(t_end)):
        raise PhugoidError("--t-end must be larger than --dt [s]")
    if not t_end / dt <= 5_000_000:
        raise PhugoidError(f"--t-end {t_end:.4g} s at --dt {dt:.4g} s is {t_end / dt:.3g} samples, too many "
                           f"(at most 5e6); raise --dt or lower --t-end")
    n = int(math.floor(t_end / dt + 1e-9))
    if n > 5_000_000:
        raise PhugoidError(f"{n + 1} samples is too many; raise --dt or lower --t-end")
    return np.arange(n + 1) * dt


def _add_turbulence(args, model, cond, t, inputs):
    """The input histories plus the Dryden gusts (MIL-F-8785C 3.7) as wind inputs [m/s]."""
    from phugoid.errors import PhugoidError
    from phugoid.linear.gust import turbulence_inputs

    h = float(getattr(cond, "altitude", float("nan")))
    if not math.isfinite(h):
        raise PhugoidError(f"condition '{cond.name}' has no altitude; --turbulence needs one")
    if t.size > 1 and not abs((t[-1] - t[0]) / (t.size - 1) - (t[1] - t[0])) <= 1e-9 * max(t[-1], 1.0):
        raise PhugoidError("--turbulence needs uniform time steps")
    gusts = turbulence_inputs(model, t, altitude=h, severity=args.turbulence, seed=args.seed)
    out = dict(inputs)
    for key, val in gusts.items():
        out[key] = out[key] + val if key in out else val
    return out


def summary_lines(th, units):
    from phugoid.plotting._common import display_units  # pure python, no matplotlib import

    backend = getattr(th, "backend", "") or (th.meta or {}).get("backend", "")
    rows = [f"{th.name}: {th.t.size} samples, 0 .. {th.t[-1]:g} s" + (f", backend {backend}" if backend else ""),
            f"  {'variable':<12} {'unit':<6} {'peak':>12} {'at [s]':>9} {'final':>12}"]
    for name in th.names:
        lab, f = display_units(th.unit(name), units)
        x = th.get(name)
        if not x.any():
            continue
        v, tk = th.peak(name)
        rows.append(f"  {name:<12} {lab:<6} {v * f:12.5g} {tk:9.3f} {x[-1] * f:12.5g}")
    return rows


def run(args) -> int:
    import numpy as np

    from phugoid.cli.common import load_cli_aircraft
    from phugoid.core.inputs import maneuver_name
    from phugoid.errors import ModelError, PhugoidError
    from phugoid.io.outputs import FIGURE_FORMATS, OutputFiles
    from phugoid.linear.response import simulate_linear
    from phugoid.cli.commands.replay import check_flightgear_args, wants_flightgear

    sources = [s for s in ("input", "maneuver", "input_csv") if getattr(args, s) is not None]
    if len(sources) > 1:
        raise PhugoidError("give one of --input, --maneuver, --input-csv")
    if not sources and not args.x0 and args.turbulence is None:
        raise PhugoidError("nothing to simulate: give --input, --maneuver, --input-csv, --turbulence or --x0")
    if args.seed is not None and args.turbulence is None:
        raise PhugoidError("--seed applies to --turbulence; give --turbulence light, moderate or severe")
    if args.seed is not None and args.seed < 0:
        raise PhugoidError(f"--seed must be a whole number >= 0, got {args.seed}")
    if wants_flightgear(args):
        check_flightgear_args(args)
    ac = load_cli_aircraft(args)
    args.units = output_units(args, ac)     # the file's system unless --units says otherwise
    protect = [("aircraft file", ac.path or None), ("input CSV file", args.input_csv)]
    with OutputFiles(protect=protect) as outputs:
        # every output is checked (and its temporary file made) before any work is done
        csv_tmp = outputs.add(args.out, flag="--out") if args.out and args.out != "-" else None
        plot_tmp = outputs.add(args.plot, flag="--plot", formats=FIGURE_FORMATS) if args.plot else None
        plot_fmt = figure_format_for(args, args.plot, "--plot") if args.plot else None
        cond = ac.condition(args.condition)
        axes = args.axes or ("lateral" if (args.control in _LATERAL) else "longitudinal")
        if args.maneuver is not None and axes == "lateral":
            raise PhugoidError("the Boeing 747 study's manoeuvres are longitudinal (elevator)")
        model = _model(ac, cond, axes, args.form)
        t = _time(args)
        inputs, control = build_inputs(args, model, t)
        if args.turbulence is not None:
            inputs = _add_turbulence(args, model, cond, t, inputs)
        nz_x = None if args.nz_x is None else args.nz_x * _speed_factor(args.units)
        label = f"{ac.name} {cond.name}" + (f", {maneuver_name(args.maneuver)}" if args.maneuver else
                                             f", {args.input} on {control}" if args.input else
                                             f", {Path(args.input_csv).name}" if args.input_csv else
                                             "" if args.turbulence else ", initial condition")
        if args.turbulence is not None:
            label += f", {args.turbulence} turbulence" + (f" (seed {args.seed})" if args.seed is not None else "")
        if args.nonlinear:
            from phugoid.nonlinear.simulate import simulate_nonlinear

            if axes == "lateral":
                raise PhugoidError("--nonlinear simulates the longitudinal equations here; drop --axes lateral")
            th = simulate_nonlinear(ac, cond, t, inputs, method=args.method, x0=_x0(args, model) or None,
                                    name=label + f", nonlinear {args.method}", backend=args.backend or "auto")
        else:
            th = simulate_linear(model, t, inputs, x0=_x0(args, model) or None, nz_x=nz_x,
                                 gamma0=float(getattr(cond, "gamma0", 0.0) or 0.0), backend=args.backend or "numpy",
                                 name=label)
        bad = [n for n in th.names if not np.all(np.isfinite(th.get(n)))]
        if bad:
            raise ModelError(f"the response of {bad[0]} overflows (not finite); the input or initial "
                             f"condition is too large for the model (nothing written)")
        if plot_tmp is not None:
            # every state and output under the inputs that move, titled "AIRCRAFT, condition COND: INPUT"
            what = label.removeprefix(f"{ac.name} {cond.name}").removeprefix(", ") or "response"
            fig = th.plot(units=args.units, title=f"{ac.name}, condition {cond.name}: {what}"
                          + (f" (nonlinear, {args.method})" if args.nonlinear else ""))
            save_figure(fig, plot_tmp, fmt=plot_fmt, dpi=args.dpi)
        if csv_tmp is not None:
            try:
                th.to_csv(csv_tmp, units=args.units)
            except OSError as exc:
                raise PhugoidError(f"cannot write {args.out}: {exc.strerror}") from None
        outputs.commit()   # all files written: now they replace the targets, together
    fg_lines = []
    if wants_flightgear(args):
        from phugoid.cli.commands.replay import run_flightgear

        fg_lines = run_flightgear(args, th, None if args.nonlinear else cond, ac.name)
    if args.out == "-":
        import io

        cols = th.columns(args.units)
        buf = io.StringIO()
        buf.write(",".join(cols) + "\n")
        np.savetxt(buf, np.column_stack(list(cols.values())), delimiter=",", fmt="%.10g")
        sys.stdout.write(buf.getvalue())
        if fg_lines:
            print("\n".join(fg_lines), file=sys.stderr)
        return 0
    lines = summary_lines(th, args.units)
    if args.out:
        lines.append(f"wrote {args.out} ({th.t.size} rows: {', '.join(th.columns(args.units))})")
    if args.plot:
        lines.append(f"wrote {args.plot}")
    print("\n".join(lines + fg_lines))
    return 0
