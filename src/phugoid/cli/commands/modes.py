"""`phugoid modes`: eigenvalues and named modes."""
from __future__ import annotations

import csv
import io
import sys

from phugoid.cli.common import add_aircraft_args, add_units_arg, dumps, output_units, selected_conditions
from phugoid.units import label

NAME = "modes"
HELP = "eigenvalues and named modes (short period, phugoid, dutch roll, roll, spiral)"


def add_arguments(p):
    add_aircraft_args(p)
    p.add_argument("--axes", choices=("longitudinal", "lateral", "both"), default="both")
    p.add_argument("--format", choices=("table", "json", "csv"), default="table")
    p.add_argument("--lon-form", default=None,
                   help="longitudinal model form: napolitano, stability, body, hybrid, sixth, matrix (default "
                        "napolitano; matrix when a given matrix has an altitude state)")
    p.add_argument("--lat-form", default=None,
                   help="lateral model form: beta, v, fifth, matrix (default beta; fifth when a given matrix "
                        "couples the heading psi into the other states)")
    p.add_argument("--free", action="append", choices=("elevator", "rudder", "aileron"), default=None,
                   metavar="SURFACE",
                   help="free a control surface on its hinge: elevator, rudder or aileron (repeatable); "
                        "needs the aircraft's [controls] data")
    p.add_argument("--elastic", action="store_true",
                   help="apply the aircraft's elastic/rigid derivative ratios ([controls.aeroelastic]) "
                        "to its rigid derivatives first")
    add_units_arg(p, "the dutch roll's roll/slip ratio phi/v in the table: deg/(ft/s) or deg/(m/s); JSON and CSV "
                     "give both")


def analyse(aircraft, cond, axes="both", lon_form=None, lat_form=None, free=()):
    """{"longitudinal": ModeTable, "lateral": ModeTable} (axes without data omitted).

    ``free``: control surfaces free on their hinges (``phugoid.linear.controls_free``).
    """
    from phugoid.linear.controls_free import free_lateral_model, free_longitudinal_model
    from phugoid.linear.forms import (default_lateral_form, default_longitudinal_form, lateral_model,
                                      longitudinal_model)
    from phugoid.linear.modes import find_modes
    from phugoid.errors import ModelError

    res = {}
    want = ("longitudinal", "lateral") if axes == "both" else (axes,)
    free = tuple(dict.fromkeys(free or ()))
    lon_free = "elevator" in free
    lat_free = tuple(s for s in free if s != "elevator")
    for ax, needed in (("longitudinal", lon_free), ("lateral", bool(lat_free))):
        if needed and ax not in want:
            raise ModelError(f"--free {', '.join(s for s in free if (s == 'elevator') == (ax == 'longitudinal'))}"
                             f" needs the {ax} axes (got --axes {axes})")
    for ax in want:
        if ax not in cond.axes_available:
            if axes != "both":
                raise ModelError(f"{aircraft.path or aircraft.name}: condition '{cond.name}' has no {ax} data "
                                 f"(it has: {', '.join(cond.axes_available)})")
            continue
        if ax == "longitudinal":
            lon_form = lon_form or default_longitudinal_form(aircraft, cond)
            m = (free_longitudinal_model(aircraft, cond, form=lon_form) if lon_free
                 else longitudinal_model(aircraft, cond, form=lon_form))
        else:
            form = lat_form or ("beta" if lat_free else default_lateral_form(aircraft, cond))
            m = (free_lateral_model(aircraft, cond, surfaces=lat_free, form=form) if lat_free
                 else lateral_model(aircraft, cond, form=form))
        res[ax] = find_modes(m)
    return res


def _mode_dict(m) -> dict:
    """``Mode.to_dict()`` with the dutch roll's phi/v_e also in deg per m/s
    (``roll_slip_ratio_deg_per_mps``, beside ``roll_slip_ratio_deg_per_ftps``)."""
    from phugoid.io.tables import roll_slip_ratio

    d = m.to_dict()
    if "roll_slip_ratio_deg_per_ftps" in d:
        items = list(d.items())
        at = [k for k, _ in items].index("roll_slip_ratio_deg_per_ftps")
        x = roll_slip_ratio(m, "SI")
        items.insert(at, ("roll_slip_ratio_deg_per_mps", None if x is None else float(f"{x:.6g}")))
        d = dict(items)
    return d


def _table_dict(t) -> dict:
    d = t.to_dict()
    d["modes"] = [_mode_dict(m) for m in t.modes]
    return d


def run(args) -> int:
    from phugoid.cli.common import load_cli_aircraft
    from phugoid.io.tables import mode_table_text, roll_slip_ratio

    ac = load_cli_aircraft(args)
    units = output_units(args, ac)
    conds = selected_conditions(ac, args)
    if getattr(args, "elastic", False):
        from phugoid.linear.aeroelastic import elastic_aircraft

        ac = elastic_aircraft(ac, conditions=[c.name for c in conds])
        conds = [ac.condition(c.name) for c in conds]
    results = []
    for cond in conds:
        tables = analyse(ac, cond, args.axes, args.lon_form, args.lat_form, free=getattr(args, "free", None))
        results.append((cond, tables))
    if args.format == "json":
        docs = []
        for cond, tables in results:
            d = {"aircraft": ac.name, "condition": cond.name, "units": units}
            for ax, t in tables.items():
                d[ax] = _table_dict(t)
            if ac.extra.get("mode_shifts"):
                d["mode_shifts"] = [m.to_dict() for m in ac.extra["mode_shifts"]]
            docs.append(d)
        print(dumps(docs if args.all else docs[0]))
    elif args.format == "csv":
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["aircraft", "condition", "axes", "mode", "re_1ps", "im_1ps", "wn_radps", "zeta", "period_s",
                    "t_half_s", "t_double_s", "cycles_to_half", "tau_s", "roll_slip_deg_per_mps",
                    "roll_slip_deg_per_ftps", "roll_slip_rad_per_mps"])
        for cond, tables in results:
            for ax, t in tables.items():
                for m in t.modes:
                    l = complex(m.eigenvalues[0])
                    w.writerow([ac.name, cond.name, ax, m.name, f"{l.real:.6g}", f"{abs(l.imag):.6g}"] +
                               ["" if v is None else f"{v:.6g}" for v in
                                (m.wn, m.zeta, m.period_s, m.t_half_s, m.t_double_s, m.cycles_to_half, m.tau_s,
                                 roll_slip_ratio(m, "SI"), m.roll_slip_ratio_deg_per_ftps,
                                 m.roll_slip_ratio_equivalent)])
        sys.stdout.write(buf.getvalue())
    else:
        for cond, tables in results:
            head = f"{ac.name} / {cond.name}" + (f": {cond.title}" if cond.title else "")
            if getattr(args, "free", None):
                head += f" [free: {', '.join(dict.fromkeys(args.free))}]"
            print(head)
            print("=" * len(head))
            for ax, t in tables.items():
                print(mode_table_text(t, title=f"{ax} ({t.model.form} form)", units=units))
                dr = t.get("dutch_roll")
                if dr is not None and dr.roll_slip_ratio_equivalent is not None:
                    per = label("speed", units)  # ft/s or m/s
                    print(f"  dutch roll roll/slip ratio phi/v_e = {roll_slip_ratio(dr, units):.4g} deg per {per}"
                          f" = {dr.roll_slip_ratio_equivalent:.4g} rad per m/s (v_e: equivalent sideslip velocity)")
                print()
            if ac.extra.get("mode_shifts"):
                print(_shift_text(ac.extra["mode_shifts"]))
    return 0


def _shift_text(shifts) -> str:
    """How much keeping the altitude and heading states and the longitudinal-lateral coupling
    moves each named mode (``from_jsbsim(..., keep_states=True)``)."""
    lines = ["kept states (h, psi) and longitudinal-lateral coupling, change of each mode against the "
             "4-state models:"]
    for m in shifts:
        parts = []
        for key, label in (("wn", "wn"), ("zeta", "zeta"), ("tau", "tau")):
            v = getattr(m, key)
            if v is not None:
                parts.append(f"{label} {v[0]:.4g} -> {v[1]:.4g} ({v[2]:+.2f} %)")
        lines.append(f"  {m.name:<13} " + ", ".join(parts))
    return "\n".join(lines)
