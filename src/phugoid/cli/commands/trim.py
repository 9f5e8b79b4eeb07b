"""`phugoid trim`: trim the nonlinear model (level flight, climb or descent, coordinated turn).

The trim is :func:`phugoid.nonlinear.trim.trim` (the trim-error cost and its
least-squares solution); the equations it balances are those of
:mod:`phugoid.core.eom`, with the forces of :mod:`phugoid.nonlinear.model`.
"""
from __future__ import annotations

import math

from phugoid.cli.common import add_aircraft_args, add_units_arg, dumps, finite_float, output_units

NAME = "trim"
HELP = "trim the nonlinear model: level flight, climb/descent at --gamma-deg, coordinated turn"
DESCRIPTION = (
    "Build the nonlinear model of the aircraft from the derivatives of a flight condition and trim it by "
    "least squares on the trim-error cost (Stengel): level flight by default, a steady climb or descent "
    "with --gamma-deg, a steady coordinated turn with --turn-rate-degps. Prints controls, angle of "
    "attack, pitch attitude, residual and iterations. Speed and altitude default to the condition's. "
    "A trim that needs more throttle than --max-throttle (default 1: the thrust of the file condition) "
    "is printed with a warning on its throttle line, or with --max-throttle-strict fails.")

#: trim() argument -> the option that sets it, for the messages of a refused request
OPTIONS = {"V": "--speed", "h": "--altitude", "gamma": "--gamma-deg", "turn_rate": "--turn-rate-degps",
           "max_throttle": "--max-throttle"}


def add_model_args(p):
    """Options shared by `trim` and `linearize`."""
    add_aircraft_args(p, all_flag=False, jsbsim=False)
    p.add_argument("--gamma-deg", type=finite_float, default=0.0, metavar="DEG",
                   help="flight-path angle [deg] (positive climbing, negative descending; -90 to 90; default 0)")
    p.add_argument("--turn-rate-degps", type=finite_float, default=0.0, metavar="DEG_S",
                   help="turn rate [deg/s] for a steady coordinated turn (needs lateral derivatives)")
    p.add_argument("--speed", type=finite_float, default=None, metavar="V",
                   help="true airspeed in --units (m/s or ft/s; default the condition's)")
    p.add_argument("--altitude", type=finite_float, default=None, metavar="H",
                   help="altitude in --units (m or ft; default the condition's)")
    add_units_arg(p, "--speed [m/s or ft/s], --altitude [m or ft] and the speed, altitude and thrust printed")
    p.add_argument("--reference", choices=("condition", "zero"), default="condition",
                   help="expansion point of the coefficient build-up (default: the file condition)")
    p.add_argument("--max-throttle", type=finite_float, default=1.0, metavar="T",
                   help="most throttle the trim may need [-] (default 1: the thrust of the file condition; "
                        "inf: no limit)")
    p.add_argument("--max-throttle-strict", action="store_true",
                   help="above --max-throttle, fail (exit 2) instead of printing the trim with a warning")


def trim_from_args(args):
    """The trim point of the command line (phugoid's warnings reach stderr as one line each through
    :func:`phugoid.cli.main.main`)."""
    from phugoid import load_aircraft
    from phugoid.nonlinear.model import nonlinear_model
    from phugoid.nonlinear.trim import trim
    from phugoid.errors import TrimError
    from phugoid.nonlinear.trim_solver import THROTTLE_HINT, check_request
    from phugoid.units import FT

    ac = load_aircraft(args.aircraft)
    cond = ac.condition(args.condition)
    model = nonlinear_model(ac, cond, reference=args.reference)
    args.units = output_units(args, ac)     # the file's system unless --units says otherwise
    f = FT if args.units == "imperial" else 1.0
    V = model.V_ref if args.speed is None else args.speed * f
    h = model.h_ref if args.altitude is None else args.altitude * f
    gamma, turn_rate = math.radians(args.gamma_deg), math.radians(args.turn_rate_degps)
    check_request(model, V=V, h=h, gamma=gamma, turn_rate=turn_rate, max_throttle=args.max_throttle,
                  names=OPTIONS)
    try:
        return trim(model, V=V, h=h, gamma=gamma, turn_rate=turn_rate, max_throttle=args.max_throttle,
                    on_max_throttle="raise" if args.max_throttle_strict else "warn")
    except TrimError as exc:
        if THROTTLE_HINT not in str(exc):
            raise
        raise TrimError(str(exc).replace(THROTTLE_HINT, "; allow more with --max-throttle, or drop "
                                         "--max-throttle-strict"), residual=exc.residual, point=exc.point) from None


def json_doc(pt, units) -> dict:
    """``pt.to_dict()`` (SI keys, named with their unit) with ``units`` and, for imperial output, the
    speed, altitude and thrust also in ft/s, ft and lbf (``V_ftps``, ``h_ft``, ``thrust_lbf``)."""
    from phugoid.units import FT, LBF

    d = {"units": units, **pt.to_dict()}
    if units == "imperial":
        out = {}
        for k, v in d.items():
            out[k] = v
            extra = {"V_mps": ("V_ftps", FT), "h_m": ("h_ft", FT), "thrust_N": ("thrust_lbf", LBF)}.get(k)
            if extra is not None and isinstance(v, float):
                out[extra[0]] = v / extra[1]
        d = out
    return d


def add_arguments(p):
    add_model_args(p)
    p.add_argument("--format", choices=("table", "json"), default="table")


def run(args) -> int:
    from phugoid.units import FT, LBF

    pt = trim_from_args(args)
    if args.format == "json":
        print(dumps(json_doc(pt, args.units)))
        return 0
    d = pt.to_dict()
    print(f"{pt.model.name}: {pt.description} trim, " + ("converged" if pt.converged else "not converged")
          + f" in {pt.iterations} residual evaluations")
    imp = args.units == "imperial"
    f, ftxt = (FT, "ft") if imp else (1.0, "m")
    rows = [("V", f"{pt.V / f:.6g}", f"{ftxt}/s"), ("h", f"{pt.h / f:.6g}", ftxt),
            ("gamma", f"{d['gamma_deg']:.6g}", "deg"),
            ("alpha", f"{d['alpha_deg']:.6g}", "deg"), ("theta", f"{d['theta_deg']:.6g}", "deg")]
    if pt.kind == "turn":
        rows += [("turn rate", f"{d['turn_rate_degps']:.6g}", "deg/s"), ("phi", f"{d['phi_deg']:.6g}", "deg"),
                 ("beta", f"{d['beta_deg']:.6g}", "deg"), ("p", f"{d['p_degps']:.6g}", "deg/s"),
                 ("q", f"{d['q_degps']:.6g}", "deg/s"), ("r", f"{d['r_degps']:.6g}", "deg/s")]
    for n, v in d["controls"].items():
        unit = d["control_units"][n]
        if n == "throttle" and pt.over_max_throttle:
            unit += f"  above --max-throttle {pt.max_throttle:g}"
        rows.append((n, f"{v:.6g}", unit))
    rows += [("thrust", f"{pt.thrust / (LBF if imp else 1.0):.6g}", "lbf" if imp else "N"),
             ("n_z", f"{pt.n_z:.6g}", "-")]
    w = max(len(r[0]) for r in rows)
    for n, v, u in rows:
        print(f"  {n:<{w}}  {v:>12}  {u}")
    print("  residual [g]: " + ", ".join(f"{k} {v:.3g}" for k, v in d["residual_g"].items())
          + f"; cost {pt.cost:.3g}")
    for msg in pt.warnings:
        print(f"  warning: {msg}")
    return 0
