"""`phugoid gust`: RMS response to MIL-F-8785C turbulence by covariance analysis (Lyapunov equation)."""
from __future__ import annotations

from phugoid.cli.commands._analysis import add_common, check_axes
from phugoid.cli.common import add_dpi_arg, add_figure_format_arg

NAME = "gust"
HELP = "RMS response of every state and n_z to Dryden turbulence (MIL-F-8785C 3.7), exact by a Lyapunov equation"
DESCRIPTION = (HELP + ". The aircraft's linear model is driven by the Dryden shaping filters (u and w gusts for "
               "--axes longitudinal, v for lateral) at the condition's altitude and airspeed; angles in degrees, "
               "speeds and lengths in the --units system (default the aircraft file's).")


def add_arguments(p):
    add_common(p, theta1=False, units="the altitude, airspeed, gust intensities, scale lengths and RMS speeds")
    p.add_argument("--intensity", "--severity", dest="intensity", default="moderate",
                   choices=("light", "moderate", "severe"),
                   help="turbulence severity: probability of exceedance 1e-2, 1e-3, 1e-5 at medium/high "
                        "altitude; wind at 20 ft 15, 30, 45 kt at low altitude (default moderate)")
    p.add_argument("--psd-plot", metavar="FILE", help="also save the gust spectra (filter and specification) figure")
    add_dpi_arg(p)
    add_figure_format_arg(p)


def run(args) -> int:
    import math

    from phugoid import lateral_model, longitudinal_model
    from phugoid.cli.common import dumps, load_cli_aircraft
    from phugoid.errors import PhugoidError
    from phugoid.linear.gust import gust_covariance

    from phugoid.io.outputs import FIGURE_FORMATS, OutputFiles

    ac = load_cli_aircraft(args)
    with OutputFiles(protect=[("aircraft file", ac.path or None)]) as outputs:
        # the figure's temporary file is made before any work is done
        tmp = outputs.add(args.psd_plot, flag="--psd-plot", formats=FIGURE_FORMATS) if args.psd_plot else None
        from phugoid.cli.common import figure_format_for

        fmt = figure_format_for(args, args.psd_plot, "--psd-plot") if args.psd_plot else None
        cond = ac.condition(args.condition)
        axes = check_axes(args.axes)
        h = float(getattr(cond, "altitude", float("nan")))
        if not math.isfinite(h):
            raise PhugoidError(f"{ac.name} condition '{cond.name}' has no altitude; turbulence needs one")
        model = lateral_model(ac, cond) if axes == "lateral" else longitudinal_model(ac, cond)
        cov = gust_covariance(model, altitude=h, severity=args.intensity)
        if tmp is not None:
            from phugoid.cli.common import save_figure
            from phugoid.plotting.gust import gust_psd_plot

            span = getattr(getattr(ac, "geometry", None), "b", None)
            span = span if span is not None and math.isfinite(span) and span > 0 else None
            fig = gust_psd_plot(V=model.V0, altitude=h, severity=args.intensity, span=span)
            save_figure(fig, tmp, fmt=fmt, dpi=args.dpi)
        outputs.commit()
    if args.format == "json":
        print(dumps(cov.to_dict()))
        return 0
    from phugoid.cli.common import output_units
    from phugoid.io.tables import display_unit

    m = cov.model
    units = output_units(args, ac)
    ln, fl = display_unit("m", units)
    sp, fs = display_unit("m/s", units)
    print(f"{ac.name} / {cond.name}: {axes} RMS response to {args.intensity} turbulence "
          f"(MIL-F-8785C Dryden, h {h * fl:.0f} {ln}, V {m.V0 * fs:.4g} {sp})")
    print(f"  sigma_u, sigma_v, sigma_w = {m.sigma[0] * fs:.4g}, {m.sigma[1] * fs:.4g}, {m.sigma[2] * fs:.4g} {sp}; "
          f"L_u, L_v, L_w = {m.L[0] * fl:.4g}, {m.L[1] * fl:.4g}, {m.L[2] * fl:.4g} {ln}")
    print(f"  {'output':<8} {'RMS':>12} unit")
    for name, unit in zip(cov.names, cov.units):
        v = cov[name]
        if unit in ("rad", "rad/s"):
            v, unit = math.degrees(v), unit.replace("rad", "deg")
        else:
            unit, f = display_unit(unit, units)
            v *= f
        print(f"  {name:<8} {v:12.5g} {unit}")
    if args.psd_plot:
        print(f"wrote {args.psd_plot}")
    return 0
