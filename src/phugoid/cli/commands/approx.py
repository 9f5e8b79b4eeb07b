"""`phugoid approx`: approximate modes against the exact ones (Gehlot et al. (2019) Tables 4.1-4.3)."""
from __future__ import annotations

from phugoid.cli.commands._analysis import add_common, check_axes, load

NAME = "approx"
HELP = "second-order (and lateral) mode approximations with %% error against the exact modes"
DESCRIPTION = (HELP + ". Methods: short period stengel, napolitano, literal, nelson; phugoid stengel, "
               "napolitano, literal, lanchester; lateral: roll literal, spiral residual and ratio, "
               "dutch roll beta_r, 3rd-order beta_p_r (see docs/analysis.md).")


def add_arguments(p):
    add_common(p)   # --units: omega_n, zeta, tau and % errors have no length in their unit


def run(args) -> int:
    from phugoid.linear.approx import approximations
    from phugoid.cli.common import dumps

    ac, cond = load(args)
    table = approximations(ac, cond, axes=check_axes(args.axes))
    if args.format == "json":
        print(dumps(table.to_dict()))
    else:
        print(table.to_text())
    return 0
