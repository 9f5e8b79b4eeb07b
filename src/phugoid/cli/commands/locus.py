"""`phugoid locus`: close a feedback loop OUTPUT -> INPUT and follow the poles against the gain."""
from __future__ import annotations

from phugoid.cli.common import add_aircraft_args, add_dpi_arg, add_figure_format_arg, finite_float

NAME = "locus"
HELP = "root locus of a feedback loop (q:elevator, r:rudder with washout, alpha or n_z:elevator)"
DESCRIPTION = ("Close the loop INPUT = v + K OUTPUT (K > 0 damps with phugoid's surface signs: a pitch-rate damper "
               "q:elevator, a yaw damper r:rudder) for every gain and list the closed-loop modes; --plot draws the "
               "locus with the open-loop modes named. Negative gains: --gains=-5:0.")


def gains_type(text):
    """argparse type: LO:HI[:N] (N gains, default 101) or a comma-separated list."""
    import argparse

    import numpy as np

    t = text.replace(" ", "")
    try:
        if ":" in t:
            parts = t.split(":")
            if len(parts) not in (2, 3):
                raise ValueError
            lo, hi = finite_float(parts[0]), finite_float(parts[1])
            n = int(parts[2]) if len(parts) == 3 else 101
            if not (2 <= n <= 10000) or not hi > lo:
                raise ValueError
            return tuple(np.linspace(lo, hi, n).tolist())
        vals = tuple(finite_float(x) for x in t.split(","))
        if not vals:
            raise ValueError
        return vals
    except (ValueError, argparse.ArgumentTypeError):
        raise argparse.ArgumentTypeError(f"expected LO:HI[:N] with LO < HI and 2 <= N <= 10000, or a list "
                                         f"K1,K2,..., got '{text}'") from None


def add_arguments(p):
    add_aircraft_args(p, all_flag=False)
    p.add_argument("--loop", required=True, metavar="OUTPUT:INPUT", help="fed-back output and the input it drives, "
                   "e.g. q:elevator, r:rudder, alpha:elevator, n_z:elevator")
    p.add_argument("--gains", type=gains_type, default=None, metavar="LO:HI[:N]",
                   help="gains K [input unit per output unit, SI] (default 0:1:101)")
    p.add_argument("--washout-s", type=finite_float, metavar="TAU", help="feed the output back through a washout "
                   "tau s/(tau s + 1) [s]")
    p.add_argument("--plot", metavar="FILE", help="save the locus figure (.png, .pdf, .svg)")
    add_dpi_arg(p)
    add_figure_format_arg(p)
    p.add_argument("--format", choices=("table", "json"), default="table")


def run(args) -> int:
    import numpy as np

    from phugoid.cli.commands._analysis import load
    from phugoid.linear.transfer import axes_of_output
    from phugoid.cli.common import dumps, figure_format_for, save_figure
    from phugoid.errors import PhugoidError
    from phugoid.io.outputs import FIGURE_FORMATS, OutputFiles
    from phugoid.linear.feedback import close_loop, root_locus
    from phugoid.linear.modes import find_modes
    from phugoid.linear.transfer import condition_model

    if args.loop.count(":") != 1 or not all(args.loop.split(":")):
        raise PhugoidError(f"--loop must be OUTPUT:INPUT (e.g. q:elevator), got '{args.loop}'")
    out, inp = args.loop.split(":")
    gains = np.asarray(args.gains if args.gains is not None else np.linspace(0.0, 1.0, 101))
    ac, cond = load(args)
    with OutputFiles(protect=[("aircraft file", ac.path or None)]) as outputs:
        tmp = outputs.add(args.plot, flag="--plot", formats=FIGURE_FORMATS) if args.plot else None
        fmt = figure_format_for(args, args.plot, "--plot") if args.plot else None
        model = condition_model(ac, cond, axes_of_output(out), wind=False)
        rl = root_locus(model, out, inp, gains, washout_s=args.washout_s)
        if tmp is not None:
            from phugoid.plotting.locus import locus_plot

            fig = locus_plot(rl, title=f"{ac.name} {cond.name}: root locus, {inp} = v + K {out}"
                             + (f" (washout {args.washout_s:g} s)" if args.washout_s else ""))
            save_figure(fig, tmp, fmt=fmt, dpi=args.dpi)
        outputs.commit()
    if args.format == "json":
        d = rl.to_dict()
        d.update(aircraft=ac.name, condition=cond.name)
        print(dumps(d))
        return 0
    head = f"{ac.name} / {cond.name}: root locus of {inp} = v + K {out}" + \
        (f" (washout {args.washout_s:g} s)" if args.washout_s else "")
    print(head)
    print("=" * len(head))
    print("open loop: " + ", ".join(f"{lab or '?'} {p.real:.4g}{p.imag:+.4g}j" for p, lab in zip(rl.open_loop, rl.labels)
                                    if p.imag >= -1e-12))
    if rl.zeros.size:
        print("zeros:     " + ", ".join(f"{z.real:.4g}{z.imag:+.4g}j" for z in rl.zeros))
    idx = sorted(set(np.linspace(0, gains.size - 1, min(gains.size, 6)).round().astype(int).tolist()))
    for i in idx:
        k = float(gains[i])
        table = find_modes(close_loop(model, out, inp, k, washout_s=args.washout_s))
        parts = []
        for m in table.modes:
            if m.wn is not None and m.zeta is not None:
                parts.append(f"{m.name} wn {m.wn:.4g} rad/s zeta {m.zeta:.3g}")
            else:
                parts.append(f"{m.name} {complex(m.eigenvalues[0]).real:.4g} 1/s")
        print(f"K = {k:<10.4g} " + "; ".join(parts))
    if args.plot:
        print(f"wrote {args.plot}")
    return 0
