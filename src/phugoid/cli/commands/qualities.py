"""``phugoid qualities``: MIL-F-8785C verdicts of one flight condition."""
from __future__ import annotations

import dataclasses
import json
import math
import sys
from typing import Any

from phugoid.errors import DataError, ModelError, PhugoidError, UnknownConditionError

NAME = "qualities"
HELP = "flying-qualities verdicts (MIL-F-8785C) of one flight condition"
DESCRIPTION = (
    "Check the short period, phugoid, dutch roll, roll mode and spiral of one flight "
    "condition against MIL-F-8785C (1980): Level 1, 2, 3 or >3 per criterion, the margin "
    "to the nearest Level-1 boundary (positive inside Level 1, in the criterion's unit) "
    "and the paragraph. Class and category come from the aircraft file unless given. "
    "Criteria marked * use limits not verified against the specification's text "
    "(docs/flying-qualities.md). Verdicts of modes whose numbers the aircraft file marks as "
    "resting on assumed data (its 'assumed' table) are shown as estimates: \"3 (estimate)\" "
    "in the table, \"estimate\": true with its \"basis\" in JSON. The unit column (JSON: \"units\", "
    "criterion to unit) is that of the value, the margin and the limits: CAP in 1/(g s^2), "
    "frequencies in rad/s, times in s, \"-\" for a ratio."
)


def add_arguments(parser) -> None:
    from phugoid.cli.common import AIRCRAFT_HELP, add_jsbsim_args

    parser.add_argument("aircraft", metavar="AIRCRAFT", help=AIRCRAFT_HELP)
    add_jsbsim_args(parser)
    parser.add_argument("--condition", "-c", metavar="C",
                        help="flight condition name (needed when the aircraft has several)")
    parser.add_argument("--class", dest="aircraft_class", metavar="CLASS",
                        help="aircraft class I, II (= II-L), II-L, II-C, III or IV "
                             "(overrides the aircraft file)")
    parser.add_argument("--category", metavar="CAT",
                        help="flight phase category A, B or C (overrides the aircraft file)")
    parser.add_argument("--flight-phase", metavar="PHASE",
                        help="flight phase code, e.g. CO or GA (Table VI's Class IV combat row)")
    parser.add_argument("--cap-form", choices=("8785C", "1797"), default="8785C",
                        help="short-period frequency check: MIL-F-8785C Figures 1-3 "
                             "(default) or the MIL-HDBK-1797 CAP form")
    parser.add_argument("--format", choices=("table", "json"), default="table",
                        help="output format (default: table)")
    from phugoid.cli.common import add_units_arg

    add_units_arg(parser, "no criterion has a length, force or mass in its unit (CAP 1/(g s^2), rad/s, s, -), "
                          "so the system changes nothing here")


def _api(name: str):
    import phugoid

    fn = getattr(phugoid, name, None)
    if fn is None:
        raise PhugoidError(f"phugoid.{name} is not available in this installation; "
                           "the qualities command needs it")
    return fn


def _condition(aircraft: Any, name: str | None):
    conds = tuple(getattr(aircraft, "conditions", ()) or ())
    names = [c.name for c in conds]
    label = getattr(aircraft, "name", "aircraft")
    if name is None:
        if len(conds) == 1:
            return conds[0]
        raise DataError(f"give --condition, one of: {', '.join(names) or '(none)'}",
                        source=label, key="condition")
    for c in conds:
        if c.name == name:
            return c
    raise UnknownConditionError(f"no such condition; known: {', '.join(names) or '(none)'}",
                                source=label, condition=name)


def _pick(*values: Any) -> str | None:
    for v in values:
        if v is not None and str(v).strip():
            return str(v).strip()
    return None


def _round(x: Any) -> Any:
    if isinstance(x, float):
        return float(f"{x:.6g}") if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _round(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_round(v) for v in x]
    return x


def run(args) -> int:
    from phugoid.qualities import evaluate_modes, normalize_category, normalize_class

    from phugoid.cli.common import load_cli_aircraft

    aircraft = load_cli_aircraft(args)
    cond = _condition(aircraft, args.condition)
    label = getattr(aircraft, "name", args.aircraft)
    cls = _pick(args.aircraft_class, getattr(cond, "aircraft_class", None),
                getattr(aircraft, "aircraft_class", None))
    cat = _pick(args.category, getattr(cond, "category", None),
                getattr(aircraft, "category", None))
    if cls is None:
        raise DataError("no aircraft class in the aircraft file; give --class I, II, II-L, "
                        "II-C, III or IV", source=label, condition=cond.name)
    if cat is None:
        raise DataError("no flight phase category in the aircraft file; give --category A, "
                        "B or C", source=label, condition=cond.name)
    normalize_class(cls)
    normalize_category(cat)

    find_modes = _api("find_modes")
    from phugoid.linear.forms import default_longitudinal_form

    # a given matrix with an altitude state (JSBSim --keep-states) is analysed as given
    lon_kw = ({"form": "matrix"} if getattr(cond, "form", None) == "matrix"
              and default_longitudinal_form(aircraft, cond) == "matrix" else {})
    tables = [find_modes(_api("longitudinal_model")(aircraft, cond.name, **lon_kw))]
    notes: list[str] = []
    try:
        tables.append(find_modes(_api("lateral_model")(aircraft, cond.name)))
    except ModelError as exc:
        notes.append(f"lateral modes not checked: {' '.join(str(exc).split())}")
    try:
        n_alpha = _api("n_alpha")(aircraft, cond.name)
    except PhugoidError as exc:
        n_alpha = None
        notes.append(f"n/alpha not available ({' '.join(str(exc).split())})")

    report = evaluate_modes(*tables, aircraft_class=cls, category=cat, n_alpha=n_alpha,
                            flight_phase=args.flight_phase, cap_form=args.cap_form,
                            assumed=getattr(cond, "assumed", None))
    report = dataclasses.replace(report, notes=report.notes + tuple(notes))

    if args.format == "json":
        doc = report.to_dict()
        # the unit of each criterion's value and margin ("-": dimensionless), before the entries
        doc = {"class": doc.pop("class"), "category": doc.pop("category"), "units": report.units(), **doc}
        print(json.dumps(_round(doc), indent=2))
        for note in report.notes:  # keep stdout pure JSON
            print(f"phugoid: note: {note}", file=sys.stderr)
    else:
        print(f"{label}  condition {cond.name}")
        print(report.table())
    return 0


