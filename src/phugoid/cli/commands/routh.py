"""`phugoid routh`: Routh-Hurwitz test of the characteristic equation."""
from __future__ import annotations

from phugoid.cli.commands._analysis import add_common, check_axes, load

NAME = "routh"
HELP = "Routh-Hurwitz stability test of the characteristic equation (array, sign changes, diagnosis)"


def add_arguments(p):
    add_common(p, units="Gehlot et al. (2019)'s A..E (the monic equation times V - Z_alphadot [m/s or ft/s])")


def run(args) -> int:
    from phugoid.linear.transfer import condition_characteristic_equation
    from phugoid.cli.common import dumps, output_units
    from phugoid.io.tables import display_unit

    ac, cond = load(args)
    ce = condition_characteristic_equation(ac, cond, check_axes(args.axes))
    res = ce.routh()
    if args.format == "json":
        print(dumps(res.to_dict()))
        return 0
    n = len(res.coefficients) - 1
    print(f"{ac.name} / {cond.name}: {args.axes} characteristic equation (monic)")
    print("  " + " ".join(f"{c:+.6g} s^{n - k}" if n - k else f"{c:+.6g}" for k, c in enumerate(res.coefficients)))
    if ce.cramer_quartic is not None:
        unit, f = display_unit("m/s", output_units(args, ac))
        print(f"  Gehlot et al. (2019) form (times A1 = V - Z_alphadot [{unit}]): "
              + ", ".join(f"{k} = {v * f:.6g}" for k, v in zip("ABCDE", ce.cramer_quartic)))
    print("Routh array:")
    for k, row in enumerate(res.array):
        print(f"  s^{n - k:<2} " + "  ".join(f"{x:12.6g}" for x in row))
    q = res.quartic
    if q is not None:
        print(f"quartic conditions: A..E > 0: {min(q.A, q.B, q.C, q.D, q.E) > 0}, "
              f"R = D(BC - AD) - B^2 E = {q.R:.6g} ({'> 0' if q.R > 0 else '<= 0'})")
    print(f"sign changes: {res.sign_changes}; stable: {res.stable}")
    print(f"diagnosis: {res.diagnosis}")
    return 0
