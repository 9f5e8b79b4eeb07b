"""Helpers shared by the command modules."""
from __future__ import annotations

import json
import math

from phugoid.errors import PhugoidError


def add_aircraft_args(p, *, all_flag=True):
    p.add_argument("aircraft", metavar="AIRCRAFT", help="built-in aircraft name (see `phugoid list`) or path to a .toml file")
    p.add_argument("--condition", "-c", metavar="NAME", help="flight condition name")
    if all_flag:
        p.add_argument("--all", action="store_true", help="every condition of the aircraft")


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
