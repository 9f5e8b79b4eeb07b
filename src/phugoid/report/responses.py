"""Report section "Time responses": the standard manoeuvres flown on the linear models, as figures.

Longitudinal: for the built-in Boeing 747 the five elevator manoeuvres of its stability study
(Gehlot et al. (2019), Appendix A; :func:`phugoid.core.inputs.b747_study_maneuver`), for any
other aircraft an elevator doublet sized to it (about 1/omega_sp wide, about 0.2 g of peak
n_z, about 1.5 phugoid periods long; :mod:`phugoid.report.inputs`), or what the aircraft
file's ``[report]`` table or ``phugoid report --maneuver/--input`` chose; with a table of
the peak excursions, or free responses when the data has no elevator derivatives.
Lateral: for the 747 a rudder doublet and an aileron pulse of 2 deg, 1 s; for any other
aircraft an aileron doublet sized for about 5 deg of bank and a rudder doublet for about
2 deg of sideslip.  The responses are those of
:func:`phugoid.linear.response.simulate_linear` (exact for a zero-order hold,
:mod:`phugoid.core.lsim`).
"""
from __future__ import annotations

from functools import partial

import numpy as np

from phugoid.core.inputs import B747_STUDY_MANEUVERS, b747_study_maneuver, doublet, pulse
from phugoid.linear.forms import lateral_model, longitudinal_model
from phugoid.linear.response import simulate_linear
from phugoid.report.context import ReportContext, fmt
from phugoid.report.document import Note, Table, slug
from phugoid.report.inputs import ReportInputs, choose_inputs, elevator_input, is_study_aircraft, lateral_inputs
from phugoid.units import DEG

__all__ = ["response_blocks"]

#: Recursion of :func:`~phugoid.linear.response.simulate_linear` for the report's responses:
#: numpy.  A report runs some 20 simulations in a fresh process, where loading numba and its
#: compiled kernels (0.3 to 0.6 s) costs more than it saves (0.05 s for all of them in numpy);
#: the two agree to 4e-13 relative (the 747 manoeuvres).
BACKEND = "numpy"


#: Rows of the response figures (:func:`phugoid.plotting.maneuvers.maneuver_grid_plot`, one column per
#: manoeuvre): the input on top, then the states and the load factor.
LON_ROWS = ("elevator", "u", "alpha", "q", "theta", "n_z")
LON_FREE_ROWS = ("u", "alpha", "q", "theta")
LAT_ROWS = ("aileron", "rudder", "beta", "p", "r", "phi")


def _where(ctx: ReportContext, cond) -> str:
    """"AIRCRAFT, condition COND" of a figure title."""
    return f"{ctx.ac.name}, condition {cond.name}"


def _longitudinal(ctx: ReportContext, cond, grid_plot, choice=None):
    units = ctx.units       # the report's unit system (phugoid report --units)
    lon = longitudinal_model(ctx.ac, cond)
    if "elevator" not in lon.inputs:
        t = np.linspace(0.0, 200.0, 8001)
        hist = [simulate_linear(lon, t, x0={"alpha": 1.0 * DEG}, name="alpha(0) = 1 deg", backend=BACKEND),
                simulate_linear(lon, t, x0={"u": 0.05 * lon.V0}, name="u(0) = 5 % of V", backend=BACKEND)]
        return [Note("the data file has no elevator derivatives: the standard elevator manoeuvres "
                     "cannot be flown; free responses to initial disturbances are shown instead", "missing"),
                ctx.fig(partial(grid_plot, hist, LON_FREE_ROWS, labels=[h.name for h in hist],
                                units=units, title=f"{_where(ctx, cond)}: free longitudinal responses"),
                        "Longitudinal free responses to alpha(0) = 1 deg and u(0) = 5 % of V",
                        id=f"fig-lon-{slug(cond.name)}")]
    if choice is not None and not choice.maneuvers:
        return _longitudinal_shaped(ctx, cond, grid_plot, lon, choice)
    names = choice.maneuvers if choice is not None else tuple(B747_STUDY_MANEUVERS)
    hist, labels = [], []
    for name in names:
        what = B747_STUDY_MANEUVERS[name]
        t, de = b747_study_maneuver(name)
        hist.append(simulate_linear(lon, t, {"elevator": de}, name=f"{name}: {what}", backend=BACKEND))
        labels.append(f"{name}: {what}")
    blocks = [ctx.fig(partial(grid_plot, hist, LON_ROWS, labels=labels, units=units,
                              title=f"{_where(ctx, cond)}: elevator manoeuvres of Gehlot et al. (2019)"),
                      _study_caption(names, choice), id=f"fig-lon-{slug(cond.name)}")]
    peaks = []
    for h, lab in zip(hist, labels):
        a, ta = h.peak("alpha")
        th, tt = h.peak("theta")
        peaks.append((lab, fmt(a / DEG, "{:+.3g}"), fmt(ta, "{:.3g}"), fmt(th / DEG, "{:+.3g}"),
                      fmt(tt, "{:.3g}")))
    blocks.append(Table(("manoeuvre", "peak α [deg]", "at [s]", "peak θ [deg]", "at [s]"),
                        tuple(peaks), caption="Peak excursions", id=f"peaks-{slug(cond.name)}"))
    return blocks


def _study_caption(names, choice):
    if choice is None:
        return ("Longitudinal responses to the five standard elevator manoeuvres of "
                "Gehlot et al. (2019), Appendix A, 0-300 s")
    n = len(names)
    return (f"Longitudinal responses to {'the elevator manoeuvre' if n == 1 else f'{n} elevator manoeuvres'} "
            f"{', '.join(names)} of the Boeing 747 study, Gehlot et al. (2019), Appendix A, 0-300 s "
            f"(chosen by {choice.origin}; their 2-4 deg suit the 747, not necessarily this aircraft)")


def _longitudinal_shaped(ctx: ReportContext, cond, grid_plot, lon, choice: ReportInputs):
    """One elevator input, sized by :func:`~phugoid.report.inputs.elevator_input` where not given."""
    fl = elevator_input(lon, ctx.mode_tables(cond)["longitudinal"], choice)
    h = simulate_linear(lon, fl.t, {"elevator": fl.u}, name=fl.label, backend=BACKEND)
    has_nz = "n_z" in h
    variables = LON_ROWS if has_nz else tuple(v for v in LON_ROWS if v != "n_z")
    nz = f"; simulated peak n_z {_peak_nz(h):.3g} g" if has_nz else ""
    caption = (f"Longitudinal response to an {fl.label} ({fl.why}{nz}), 0-{fl.t[-1]:g} s")
    blocks = [ctx.fig(partial(grid_plot, [h], variables, labels=[fl.label], units=ctx.units,
                              title=f"{_where(ctx, cond)}: {fl.label}"),
                      caption, id=f"fig-lon-{slug(cond.name)}")]
    a, ta = h.peak("alpha")
    th, tt = h.peak("theta")
    row = [fl.label, fmt(a / DEG, "{:+.3g}"), fmt(ta, "{:.3g}"), fmt(th / DEG, "{:+.3g}"), fmt(tt, "{:.3g}")]
    head = ["input", "peak α [deg]", "at [s]", "peak θ [deg]", "at [s]"]
    if has_nz:
        n, tn = h.peak("n_z")
        row += [fmt(n, "{:+.3g}"), fmt(tn, "{:.3g}")]
        head += ["peak n_z [g]", "at [s]"]
    blocks.append(Table(tuple(head), (tuple(row),), caption="Peak excursions", id=f"peaks-{slug(cond.name)}"))
    return blocks


def _peak_nz(h) -> float:
    return float(np.max(np.abs(h["n_z"])))


def _lateral_sized(ctx: ReportContext, cond, grid_plot, lat):
    flown = lateral_inputs(lat, ctx.mode_tables(cond)["lateral"])
    hist = [simulate_linear(lat, f.t, {f.input: f.u}, name=f.label, backend=BACKEND) for f in flown]
    if not hist:
        t = np.linspace(0.0, 30.0, 3001)
        hist.append(simulate_linear(lat, t, x0={"beta": 1.0 * DEG}, name="beta(0) = 1 deg", backend=BACKEND))
    why = "; ".join(f"{f.label} ({f.why})" for f in flown) or "beta(0) = 1 deg"
    return [ctx.fig(partial(grid_plot, hist, LAT_ROWS, labels=[h.name for h in hist],
                            units=ctx.units, title=f"{_where(ctx, cond)}: lateral responses"),
                    f"Lateral-directional responses: {why}, 0-{hist[0].t[-1]:g} s",
                    id=f"fig-lat-{slug(cond.name)}")]


def _lateral(ctx: ReportContext, cond, grid_plot, sized=False):
    lat = lateral_model(ctx.ac, cond)
    if sized:
        return _lateral_sized(ctx, cond, grid_plot, lat)
    t = np.linspace(0.0, 30.0, 3001)
    hist = []
    if "rudder" in lat.inputs:
        hist.append(simulate_linear(lat, t, {"rudder": doublet(t, amplitude=2 * DEG, start=1.0, width=1.0)},
                                    name="rudder doublet 2 deg, 1 s", backend=BACKEND))
    if "aileron" in lat.inputs:
        hist.append(simulate_linear(lat, t, {"aileron": pulse(t, amplitude=2 * DEG, start=1.0, width=1.0)},
                                    name="aileron pulse 2 deg, 1 s", backend=BACKEND))
    if not hist:
        hist.append(simulate_linear(lat, t, x0={"beta": 1.0 * DEG}, name="beta(0) = 1 deg", backend=BACKEND))
    return [ctx.fig(partial(grid_plot, hist, LAT_ROWS, labels=[h.name for h in hist],
                            units=ctx.units, title=f"{_where(ctx, cond)}: lateral responses"),
                    "Lateral-directional responses (" + "; ".join(h.name for h in hist) + ")",
                    id=f"fig-lat-{slug(cond.name)}")]


def response_blocks(ctx: ReportContext, cond, inputs: ReportInputs | None | str = "auto"):
    """"Time responses" of one condition: longitudinal and lateral figures, and the peak excursions.

    Parameters
    ----------
    ctx : ReportContext
    cond : FlightCondition
    inputs : ReportInputs, None or "auto"
        The elevator inputs (:func:`phugoid.report.inputs.choose_inputs`); None: the 747 study's
        five manoeuvres and its lateral doublet and pulse; ``"auto"``: as chosen for ``ctx.ac``
        by its ``[report]`` table or, without one, by whether it is the built-in 747.
    """
    from phugoid.plotting.maneuvers import maneuver_grid_plot as grid_plot

    choice = choose_inputs(ctx.ac) if isinstance(inputs, str) else inputs
    # the built-in 747 keeps its study's lateral inputs whatever is flown on the elevator
    sized_lateral = inputs is not None and not is_study_aircraft(ctx.ac)
    blocks = []
    if "longitudinal" in cond.axes_available:
        blocks += _longitudinal(ctx, cond, grid_plot, choice)
    if "lateral" in cond.axes_available:
        blocks += _lateral(ctx, cond, grid_plot, sized_lateral)
    if not blocks:
        blocks.append(Note("no model to simulate at this condition", "missing"))
    return blocks
