"""`phugoid list`: the built-in aircraft and their flight conditions."""
from __future__ import annotations

import math

NAME = "list"
HELP = "list the built-in aircraft and their flight conditions"


def add_arguments(p):
    p.add_argument("--format", choices=("table", "json"), default="table")


def run(args) -> int:
    from phugoid.io.aircraft_toml import builtin_names, load_aircraft
    from phugoid.cli.common import dumps
    from phugoid.units import FT

    out = []
    for name in builtin_names():
        ac = load_aircraft(name)
        conds = []
        for c in ac.conditions:
            conds.append({"name": c.name, "title": c.title, "altitude_m": c.altitude, "mach": c.mach,
                          "V_mps": c.V, "axes": list(c.axes_available), "form": c.form})
        out.append({"name": ac.name, "title": ac.title, "conditions": conds})
    if args.format == "json":
        print(dumps(out))
        return 0
    for ac in out:
        print(f"{ac['name']}: {ac['title']}")
        for c in ac["conditions"]:
            alt = "" if not math.isfinite(c["altitude_m"]) else f"h {c['altitude_m'] / FT:,.0f} ft  "
            m = "" if not math.isfinite(c["mach"]) else f"M {c['mach']:.3g}  "
            print(f"  {c['name']:<12} {alt}{m}[{', '.join(c['axes'])}; {c['form']}]  {c['title']}")
    return 0
