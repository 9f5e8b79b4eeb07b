"""Shared options of the analysis commands (approx, tf, routh, sensitivity, study)."""
from __future__ import annotations

from dataclasses import replace

from phugoid.errors import PhugoidError

AXES = ("longitudinal", "lateral")


def add_common(p, *, theta1=True, axes=True, form="matrix", units=""):
    """The options every analysis command has; ``units``: which of its numbers follow ``--units``
    (:func:`phugoid.cli.common.add_units_arg`)."""
    from phugoid.cli.common import add_aircraft_args, add_units_arg
    add_aircraft_args(p, all_flag=False, form=form)
    add_units_arg(p, units or "no number of this command has a length, force or mass in its unit "
                  "(rad/s, s, %%), so the system changes nothing here")
    if axes:
        p.add_argument("--axes", default="longitudinal", metavar="AXES",
                       help="longitudinal (default) or lateral")
    if theta1:
        p.add_argument("--theta1", default="gamma", metavar="gamma|alpha",
                       help="attitude in the g sin/cos(theta1) terms: 'gamma' (stability axes, default) or "
                            "'alpha' (theta1 = alpha1, as in the script of the 747 stability study, Gehlot et al. 2019)")
    p.add_argument("--format", choices=("table", "json"), default="table")


def check_axes(axes):
    if axes not in AXES:
        raise PhugoidError(f"unknown axes '{axes}'; expected 'longitudinal' or 'lateral'")
    return axes


def load(args):
    """(aircraft, condition) with the --theta1 convention applied."""
    from phugoid.cli.common import load_cli_aircraft
    ac = load_cli_aircraft(args)
    cond = ac.condition(args.condition)
    t1 = getattr(args, "theta1", "gamma")
    if t1 == "alpha":
        cond = replace(cond, gamma0=cond.alpha0)
        ac = ac.with_condition(cond)
    elif t1 != "gamma":
        raise PhugoidError(f"unknown --theta1 '{t1}'; expected 'gamma' or 'alpha'")
    return ac, cond
