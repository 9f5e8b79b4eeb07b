"""`phugoid sensitivity`: what drives a mode (eigenvalue sensitivities, ranked)."""
from __future__ import annotations

from phugoid.cli.commands._analysis import add_common, load

NAME = "sensitivity"
HELP = "eigenvalue sensitivities of a mode to derivatives, mass, inertia and speed, ranked"


def add_arguments(p):
    add_common(p, axes=False, units="the value of each dimensional or physical parameter and the derivatives "
                                     "per unit of it (speed, mass, inertia, dimensional derivatives)")
    p.add_argument("--mode", "-m", default="phugoid",
                   help="short_period, phugoid (default), dutch_roll, roll or spiral")
    p.add_argument("--by", default=None,
                   help="rank by zeta (default for a pair), wn, real, imag or tau (default for a real root)")
    p.add_argument("--kind", default=None,
                   help="comma-separated kinds: nondimensional, dimensional, physical, matrix "
                        "(default: all but matrix)")
    p.add_argument("--top", type=int, default=None, help="show only the first N")
    p.add_argument("--check", action="store_true", help="also compute each derivative by finite differences")


def run(args) -> int:
    from phugoid.linear.sensitivity import KINDS, mode_sensitivities
    from phugoid.errors import PhugoidError
    from phugoid.cli.common import dumps, output_units

    ac, cond = load(args)
    kinds = None
    if args.kind:
        kinds = tuple(k.strip() for k in args.kind.split(",") if k.strip())
        bad = [k for k in kinds if k not in KINDS]
        if bad:
            raise PhugoidError(f"unknown kind '{bad[0]}'; expected one of {', '.join(KINDS)}")
    if args.top is not None and args.top < 1:
        raise PhugoidError("--top must be a positive integer")
    table = in_units(mode_sensitivities(ac, cond, args.mode, check=args.check), output_units(args, ac))
    if args.format == "json":
        d = {"aircraft": ac.name, "condition": cond.name}
        d.update(table.to_dict(args.by, kinds=kinds, top=args.top))
        print(dumps(d))
    else:
        print(table.to_text(args.by, kinds=kinds, top=args.top))
    return 0


def in_units(table, units):
    """``table`` (a :class:`~phugoid.linear.sensitivity.SensitivityTable`) with each parameter in
    ``units``: value x f, derivatives per unit of it / f, f of :func:`phugoid.io.tables.display_unit`
    (p d/dp, the change per fractional change, is the same in every system)."""
    import dataclasses

    from phugoid.io.tables import display_unit

    rows = []
    for s in table.sensitivities:
        unit, f = display_unit(s.unit, units)
        if f != 1.0:
            s = dataclasses.replace(s, value=s.value * f, unit=unit, dlambda=s.dlambda / f,
                                    dwn=None if s.dwn is None else s.dwn / f,
                                    dzeta=None if s.dzeta is None else s.dzeta / f,
                                    dtau=None if s.dtau is None else s.dtau / f,
                                    fd_dlambda=None if s.fd_dlambda is None else s.fd_dlambda / f)
        rows.append(s)
    return dataclasses.replace(table, sensitivities=tuple(rows))
