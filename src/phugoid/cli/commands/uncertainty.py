"""`phugoid uncertainty`: Monte Carlo over uncertain derivatives, the spread of the modes and of the verdicts."""
from __future__ import annotations

from phugoid.cli.common import add_dpi_arg, add_figure_format_arg, finite_float
from phugoid.cli.parallel import add_parallel_args, executor_from_args

NAME = "uncertainty"
HELP = "Monte Carlo over uncertain derivatives: mode spread, MIL-F-8785C Level probabilities, drivers"
DESCRIPTION = (HELP + ". The distributions come from the aircraft file's [uncertainty] table, a separate file "
               "(--uncertainty FILE) or --sigma-pct (docs/uncertainty.md). With --mach and --altitude-ft: "
               "P(Level 1) of each criterion over the grid.")
OUT_FORMATS = ("nc", "json", "csv")


def add_arguments(p):
    from phugoid.cli.common import add_aircraft_args

    add_aircraft_args(p, all_flag=False, jsbsim=False)
    p.add_argument("--samples", "-n", type=int, default=10_000, metavar="N", help="number of samples (default 10000)")
    p.add_argument("--seed", type=int, default=None, metavar="S", help="random seed (default: not reproducible)")
    p.add_argument("--uncertainty", metavar="FILE", help="TOML file with an [uncertainty] table")
    p.add_argument("--sigma-pct", type=finite_float, metavar="PCT",
                   help="normal sigma [%% of nominal] of every derivative the table does not list (or of every "
                        "derivative without a table)")
    p.add_argument("--class", dest="aircraft_class", metavar="CLASS", help="MIL-F-8785C class (default: the file's)")
    p.add_argument("--category", metavar="A|B|C", help="flight-phase category (default: the file's)")
    p.add_argument("--cap-form", default="8785C", metavar="8785C|1797", help="short-period frequency criterion")
    p.add_argument("--mach", metavar="A:B:S", help="Mach grid (with --altitude-ft): verdict probabilities over it")
    p.add_argument("--altitude-ft", dest="grid_altitude_ft", metavar="A:B:S", help="altitude grid [ft] (with --mach)")
    p.add_argument("--top", type=int, default=5, metavar="K", help="drivers shown per mode (default 5)")
    p.add_argument("--format", choices=("table", "json"), default="table")
    p.add_argument("--out", metavar="FILE", help="write the samples (.nc, .csv) or the summary (.json)")
    p.add_argument("--plot", metavar="FILE", help="save histograms with Level boundaries and tornado charts "
                   "(with --mach/--altitude-ft: the P(Level 1) map of each mode)")
    add_dpi_arg(p)
    add_figure_format_arg(p)
    add_parallel_args(p)


def _grid(args):
    from phugoid.envelope.study import parse_range
    from phugoid.errors import PhugoidError
    from phugoid.units import FT

    if (args.mach is None) != (args.grid_altitude_ft is None):
        raise PhugoidError("--mach and --altitude-ft go together (a Mach x altitude grid)")
    if args.mach is None:
        return None
    _, M = parse_range(f"mach={args.mach}", option="--mach")
    _, H = parse_range(f"altitude_ft={args.grid_altitude_ft}", option="--altitude-ft")
    return M, H * FT


def run(args) -> int:
    import numpy as np

    from phugoid.cli.common import dumps, figure_format_for, load_cli_aircraft, save_figure
    from phugoid.envelope.progress import StderrProgress
    from phugoid.envelope.uncertainty import monte_carlo, uncertainty_envelope
    from phugoid.errors import PhugoidError
    from phugoid.io.outputs import FIGURE_FORMATS, OutputFiles

    if args.samples < 2:
        raise PhugoidError(f"--samples must be at least 2, got {args.samples}")
    if args.seed is not None and args.seed < 0:
        raise PhugoidError(f"--seed must be a whole number >= 0, got {args.seed}")
    if args.top < 1:
        raise PhugoidError("--top must be a positive integer")
    if args.sigma_pct is not None and args.sigma_pct < 0:
        raise PhugoidError(f"--sigma-pct must be >= 0, got {args.sigma_pct:g}")
    grid = _grid(args)
    ac = load_cli_aircraft(args)
    protect = [("aircraft file", ac.path or None), ("uncertainty file", args.uncertainty)]
    kw = dict(samples=args.samples, seed=args.seed, uncertainty=args.uncertainty, sigma_pct=args.sigma_pct,
              aircraft_class=args.aircraft_class, category=args.category, cap_form=args.cap_form)
    with OutputFiles(protect=protect) as outputs:
        out = outputs.add(args.out, formats=OUT_FORMATS) if args.out else None
        plot = outputs.add(args.plot, flag="--plot", formats=FIGURE_FORMATS) if args.plot else None
        plot_fmt = figure_format_for(args, args.plot, "--plot") if args.plot else None
        with executor_from_args(args) as ex:
            if grid is not None:
                res = uncertainty_envelope(ac, mach=grid[0], altitude=grid[1], condition=args.condition,
                                           executor=ex, progress=StderrProgress("uncertainty envelope"), **kw)
            else:
                res = monte_carlo(ac, args.condition, executor=ex, progress=StderrProgress("Monte Carlo"), **kw)
        suffix = str(args.out).rsplit(".", 1)[-1].lower() if args.out else ""
        if out is not None:
            if suffix == "nc":
                res.to_xarray().to_netcdf(out, engine="h5netcdf")
            elif suffix == "json":
                out.write_text(dumps(_summary(res, args)) + "\n")
            elif grid is None:
                res.to_csv(out)
            else:
                res.to_xarray().to_dataframe().to_csv(out)
        if plot is not None:
            from phugoid.plotting.uncertainty import probability_map, uncertainty_plot

            if grid is None:
                fig = uncertainty_plot(res, top=max(args.top, 5))
            else:
                mode = next((m for m, c in res.criteria if c == "overall"), res.criteria[0][0])
                fig = probability_map(res, mode)
            save_figure(fig, plot, fmt=plot_fmt, dpi=args.dpi)
        outputs.commit()
    if args.format == "json":
        print(dumps(_summary(res, args)))
    elif grid is None:
        print(res.to_text(top=args.top))
    else:
        print(_envelope_text(res, np))
    for f in (args.out, args.plot):
        if f:
            print(f"wrote {f}")
    return 0


def _summary(res, args) -> dict:
    if hasattr(res, "to_dict"):
        return res.to_dict(top=args.top)
    return {"aircraft": res.aircraft, "condition": res.condition, "samples": res.samples, "seed": res.seed,
            "mach": res.mach.tolist(), "altitude_m": res.altitude.tolist(),
            "p_level1": {f"{m}/{c}": res.probability(m, c).tolist() for m, c in res.criteria},
            "notes": list(res.notes)}


def _envelope_text(res, np) -> str:
    from phugoid.io.tables import render
    from phugoid.units import FT

    rows = []
    for i, M in enumerate(res.mach):
        for j, h in enumerate(res.altitude):
            rows.append([f"{M:.3g}", f"{h / FT:,.0f}"] + [f"{res.probability(m, 'overall')[i, j]:.3f}"
                                                          for m, c in res.criteria if c == "overall"])
    head = ["M", "altitude [ft]"] + [f"P(L1) {m}" for m, c in res.criteria if c == "overall"]
    text = render(head, rows, title=f"{res.aircraft}/{res.condition}: P(Level 1) of each mode, {res.samples} samples"
                                    f" per point (class {res.aircraft_class}, category {res.category})")
    return text + "".join(f"\nnote: {n}" for n in res.notes)
