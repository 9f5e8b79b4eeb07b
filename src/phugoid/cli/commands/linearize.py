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
    "Prints F and G with state and input names, SI units and radians, and the eigenvalues.")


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


def run(args) -> int:
    from phugoid.nonlinear.linearize import linearize

    pt = trim_from_args(args)
    J = linearize(pt, form=args.form, method=args.method)
    ev = np.linalg.eigvals(J.F)
    if args.format == "json":
        d = J.to_dict()
        d["trim"] = pt.to_dict()
        d["eigenvalues"] = [[float(e.real), float(e.imag)] for e in ev]
        print(dumps(d))
        return 0
    srows = [f"{s}_dot" for s in J.states]
    print(f"{J.name}: {pt.kind} trim, {args.form} form, {args.method} Jacobians (SI units, radians)")
    print("states: " + ", ".join(f"{s} [{u}]" for s, u in zip(J.states, J.state_units)))
    print("inputs: " + ", ".join(f"{s} [{u}]" for s, u in zip(J.inputs, J.input_units)))
    print("\nF = df/dx")
    print(_matrix(J.F, srows, list(J.states)))
    print("\nG = df/du")
    print(_matrix(J.G, srows, list(J.inputs)))
    print("\neigenvalues [1/s]: " + ", ".join(f"{e.real:.5g}{e.imag:+.5g}j" for e in sorted(ev, key=lambda z: -abs(z))))
    return 0
