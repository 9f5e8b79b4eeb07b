"""Report section "Time responses": the standard manoeuvres flown on the linear models, as figures.

Longitudinal: the five elevator manoeuvres of the Boeing 747 stability study
(Gehlot et al. (2019), Appendix A; :func:`phugoid.core.inputs.b747_study_maneuver`)
with a table of the peak excursions, or free responses when the data has no
elevator derivatives.  Lateral: a rudder doublet and an aileron pulse.  The
responses are those of :func:`phugoid.linear.response.simulate_linear`
(exact for a zero-order hold, :mod:`phugoid.core.lsim`).
"""
from __future__ import annotations

from functools import partial

import numpy as np

from phugoid.core.inputs import B747_STUDY_MANEUVERS, b747_study_maneuver, doublet, pulse
from phugoid.linear.forms import lateral_model, longitudinal_model
from phugoid.linear.response import simulate_linear
from phugoid.report.context import ReportContext, fmt
from phugoid.report.document import Note, Table, slug
from phugoid.units import DEG

__all__ = ["response_blocks"]

#: Recursion of :func:`~phugoid.linear.response.simulate_linear` for the report's responses:
#: numpy.  A report runs some 20 simulations in a fresh process, where loading numba and its
#: compiled kernels (0.3 to 0.6 s) costs more than it saves (0.05 s for all of them in numpy);
#: the two agree to 4e-13 relative (the 747 manoeuvres).
BACKEND = "numpy"


def _longitudinal(ctx: ReportContext, cond, overlay_plot):
    units = ctx.ac.units
    lon = longitudinal_model(ctx.ac, cond)
    if "elevator" not in lon.inputs:
        t = np.linspace(0.0, 200.0, 8001)
        hist = [simulate_linear(lon, t, x0={"alpha": 1.0 * DEG}, name="alpha(0) = 1 deg", backend=BACKEND),
                simulate_linear(lon, t, x0={"u": 0.05 * lon.V0}, name="u(0) = 5 % of V", backend=BACKEND)]
        return [Note("the data file has no elevator derivatives: the standard elevator manoeuvres "
                     "cannot be flown; free responses to initial disturbances are shown instead", "missing"),
                ctx.fig(partial(overlay_plot, hist, ("alpha", "u", "theta", "q"), labels=[h.name for h in hist],
                                units=units, title=f"{ctx.ac.name}/{cond.name}: free longitudinal responses"),
                        "Longitudinal free responses to alpha(0) = 1 deg and u(0) = 5 % of V",
                        id=f"fig-lon-{slug(cond.name)}")]
    hist, labels = [], []
    for name, what in B747_STUDY_MANEUVERS.items():
        t, de = b747_study_maneuver(name)
        hist.append(simulate_linear(lon, t, {"elevator": de}, name=f"{name}: {what}", backend=BACKEND))
        labels.append(f"{name}: {what}")
    blocks = [ctx.fig(partial(overlay_plot, hist, ("alpha", "u", "theta", "elevator"), labels=labels, units=units,
                              title=f"{ctx.ac.name}/{cond.name}: elevator manoeuvres of Gehlot et al. (2019)"),
                      "Longitudinal responses to the five standard elevator manoeuvres of "
                      "Gehlot et al. (2019), Appendix A, 0-300 s", id=f"fig-lon-{slug(cond.name)}")]
    peaks = []
    for h, lab in zip(hist, labels):
        a, ta = h.peak("alpha")
        th, tt = h.peak("theta")
        peaks.append((lab, fmt(a / DEG, "{:+.3g}"), fmt(ta, "{:.3g}"), fmt(th / DEG, "{:+.3g}"),
                      fmt(tt, "{:.3g}")))
    blocks.append(Table(("manoeuvre", "peak α [deg]", "at [s]", "peak θ [deg]", "at [s]"),
                        tuple(peaks), caption="Peak excursions", id=f"peaks-{slug(cond.name)}"))
    return blocks


def _lateral(ctx: ReportContext, cond, overlay_plot):
    lat = lateral_model(ctx.ac, cond)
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
    return [ctx.fig(partial(overlay_plot, hist, ("beta", "p", "r", "phi"), labels=[h.name for h in hist],
                            units=ctx.ac.units, title=f"{ctx.ac.name}/{cond.name}: lateral responses"),
                    "Lateral-directional responses (" + "; ".join(h.name for h in hist) + ")",
                    id=f"fig-lat-{slug(cond.name)}")]


def response_blocks(ctx: ReportContext, cond):
    """"Time responses" of one condition: longitudinal and lateral figures, and the peak excursions."""
    from phugoid.plotting import overlay_plot

    blocks = []
    if "longitudinal" in cond.axes_available:
        blocks += _longitudinal(ctx, cond, overlay_plot)
    if "lateral" in cond.axes_available:
        blocks += _lateral(ctx, cond, overlay_plot)
    if not blocks:
        blocks.append(Note("no model to simulate at this condition", "missing"))
    return blocks
