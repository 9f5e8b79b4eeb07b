"""`phugoid linearize`: Jacobians F, G of the nonlinear model at a trim point."""
from __future__ import annotations

import numpy as np

from phugoid.cli.common import dumps
from phugoid.cli.commands.trim import add_model_args, trim_from_args

NAME = "linearize"
HELP = "linearise the nonlinear model at a trim point: F and G (numerical or Stengel's analytical)"
DESCRIPTION = (
    "Trim the nonlinear model (as `phugoid trim`), then linearise it: central differences "
    "(--method numerical, any form) or Stengel's term-by-term hybrid-form formulas (--method analytical). "
    "Prints F and G with state and input names and units (speeds and altitudes in the --units system, default "
    "the aircraft file's; angles in radians), and the eigenvalues.")


def add_arguments(p):
    add_model_args(p)
    p.add_argument("--method", choices=("numerical", "analytical"), default="numerical")
    p.add_argument("--form", choices=("hybrid", "body", "body6", "hybrid6", "full"), default="hybrid",
                   help="state vector (default hybrid: V, gamma, q, alpha)")
    p.add_argument("--format", choices=("table", "json"), default="table")


def _matrix(M, rows, cols):
    width = max(12, max((len(c) for c in cols), default=0) + 2)
    rw = max(len(r) for r in rows)
    out = [" " * (rw + 2) + "".join(f"{c:>{width}}" for c in cols)]
    for r, line in zip(rows, M):
        out.append(f"  {r:<{rw}}" + "".join(f"{v:>{width}.5g}" for v in line))
    return "\n".join(out)


def in_units(J, units):
    """The Jacobians ``J`` with the states and inputs in ``units``: F' = D F D^-1, G' = D G E^-1,
    L' = D L W^-1 with D, E, W the diagonal factors of :func:`phugoid.io.tables.display_unit`
    (ft per m for a speed or altitude state; the eigenvalues do not change)."""
    import dataclasses

    from phugoid.io.tables import display_unit

    def scale(names):
        shown = [display_unit(u, units) for u in names]
        return [s[0] for s in shown], np.array([s[1] for s in shown])

    su, d = scale(J.state_units)
    iu, e = scale(J.input_units)
    wu, k = scale(J.disturbance_units)
    L = J.L * d[:, None] / k[None, :] if np.size(J.L) else J.L
    return dataclasses.replace(J, F=J.F * d[:, None] / d[None, :], G=J.G * d[:, None] / e[None, :], L=L,
                               state_units=tuple(su), input_units=tuple(iu), disturbance_units=tuple(wu))


def run(args) -> int:
    from phugoid.nonlinear.linearize import linearize

    from phugoid.cli.commands.trim import json_doc

    pt = trim_from_args(args)
    J = in_units(linearize(pt, form=args.form, method=args.method), args.units)
    ev = np.linalg.eigvals(J.F)
    if args.format == "json":
        d = {"units": args.units, **J.to_dict()}
        d["trim"] = json_doc(pt, args.units)
        d["eigenvalues"] = [[float(e.real), float(e.imag)] for e in ev]
        print(dumps(d))
        return 0
    srows = [f"{s}_dot" for s in J.states]
    print(f"{J.name}: {pt.kind} trim, {args.form} form, {args.method} Jacobians ({args.units} units, radians)")
    print("states: " + ", ".join(f"{s} [{u}]" for s, u in zip(J.states, J.state_units)))
    print("inputs: " + ", ".join(f"{s} [{u}]" for s, u in zip(J.inputs, J.input_units)))
    print("\nF = df/dx")
    print(_matrix(J.F, srows, list(J.states)))
    print("\nG = df/du")
    print(_matrix(J.G, srows, list(J.inputs)))
    print("\neigenvalues [1/s]: " + ", ".join(f"{e.real:.5g}{e.imag:+.5g}j" for e in sorted(ev, key=lambda z: -abs(z))))
    return 0
