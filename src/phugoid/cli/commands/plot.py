"""`phugoid plot`: figures of the linear model (pole map, mode shapes)."""
from __future__ import annotations

import os
import re

from phugoid.cli.common import add_aircraft_args, add_dpi_arg, add_figure_format_arg

NAME = "plot"
HELP = "figures: s-plane pole map (poles) or mode-shape phasor diagrams (shapes)"
DESCRIPTION = ("Draw a figure of an aircraft's linear model at a flight condition: 'poles' is the "
               "s-plane pole map with omega_n and zeta grid lines and the modes named; 'shapes' the "
               "mode-shape phasor diagrams. Time histories come from `phugoid simulate --plot`. "
               "File names: 'shapes' draws one axis per figure, so without --axes a condition with both "
               "axes gives FILE_longitudinal.EXT and FILE_lateral.EXT (one axis: FILE itself); --all "
               "adds the condition name, FILE_CONDITION.EXT (and FILE_CONDITION_longitudinal.EXT ...). "
               "Every file is written, or none.")


def add_arguments(p):
    p.add_argument("kind", choices=("poles", "shapes"), help="which figure")
    add_aircraft_args(p, all_flag=True)
    p.add_argument("--axes", choices=("longitudinal", "lateral", "both"), default="both",
                   help="model axes (default: every axis the condition has; 'shapes' draws one figure per "
                        "axis, FILE_longitudinal.EXT and FILE_lateral.EXT)")
    p.add_argument("--lon-form", default="napolitano", help="longitudinal model form (default napolitano)")
    p.add_argument("--lat-form", default=None, help="lateral model form (default beta; fifth when a given "
                                                      "matrix couples the heading into the other states)")
    p.add_argument("--out", metavar="FILE", required=True,
                   help="figure file (.png, .pdf, .svg); with --all, or 'shapes' of both axes, the stem of "
                        "the files (see above)")
    add_dpi_arg(p)
    add_figure_format_arg(p)


def suffixed(path: str, *parts: str) -> str:
    """``path`` with ``_part`` added to its stem for each part (``s.png``, ``lateral`` -> ``s_lateral.png``).

    Characters other than letters, digits, ``.``, ``-`` and ``_`` in a part become ``_``.
    """
    stem, ext = os.path.splitext(path)
    for part in parts:
        stem += "_" + re.sub(r"[^\w.-]", "_", part)
    return stem + ext


def _shape_axes(cond, args) -> list:
    """The axes drawn one figure each: those of the condition for 'shapes' without --axes, else [None]."""
    if args.kind == "shapes" and args.axes == "both":
        axes = [ax for ax in ("longitudinal", "lateral") if ax in cond.axes_available]
        if len(axes) > 1:
            return axes
    return [None]


def _figures(ac, cond, args, axes) -> dict:
    """{axis or None: Figure} of one condition, keyed as :func:`_shape_axes` planned them."""
    from phugoid.cli.commands.modes import analyse
    from phugoid.errors import PhugoidError

    tables = analyse(ac, cond, args.axes, args.lon_form, args.lat_form)
    if not tables:
        raise PhugoidError(f"condition '{cond.name}' has no model data to plot")
    title = f"{ac.name} {cond.name}" + (f": {cond.title}" if cond.title else "")
    if args.kind == "poles":
        from phugoid.plotting import pole_map_plot

        return {None: pole_map_plot(list(tables.values()), labels=list(tables), title=f"Poles, {title}",
                                    annotate="all")}
    from phugoid.plotting import mode_shape_plot

    if axes == [None]:
        (table,) = tables.values()
        return {None: mode_shape_plot(table, title=f"Mode shapes, {title}")}
    return {ax: mode_shape_plot(tables[ax], title=f"Mode shapes, {ax}, {title}") for ax in axes}


def run(args) -> int:
    from phugoid.cli.common import figure_format_for, load_cli_aircraft, save_figure, selected_conditions
    from phugoid.io.outputs import FIGURE_FORMATS, OutputFiles

    ac = load_cli_aircraft(args)
    conds = selected_conditions(ac, args)
    fmt = figure_format_for(args, args.out, "--out")
    with OutputFiles(protect=[("aircraft file", ac.path or None)]) as outputs:
        plan = []          # every output file is checked before the work starts
        for cond in conds:
            axes = _shape_axes(cond, args)
            names = {ax: suffixed(args.out, *((cond.name,) if args.all else ()), *((ax,) if ax else ()))
                     for ax in axes}
            plan.append((cond, axes, names, {ax: outputs.add(n, flag="--out", formats=FIGURE_FORMATS)
                                             for ax, n in names.items()}))
        for cond, axes, _, tmps in plan:
            for ax, fig in _figures(ac, cond, args, axes).items():
                save_figure(fig, tmps[ax], fmt=fmt, dpi=args.dpi)
        outputs.commit()
    for *_, names, _ in plan:
        for name in names.values():
            print(f"wrote {name}")
    return 0
