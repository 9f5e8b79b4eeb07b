"""Shared helpers of the plotting modules: figures without pyplot, labels and units, line decimation."""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.units import FT, LBF

#: Long names of the usual variables (symbol included).
LABELS = {
    "u": "Axial speed change u", "V": "Airspeed change V", "w": "Normal speed change w",
    "alpha": "Angle of attack α", "q": "Pitch rate q", "theta": "Pitch angle θ",
    "gamma": "Flight-path angle γ", "h": "Altitude change h", "x": "Range change x",
    "beta": "Sideslip angle β", "v": "Side speed change v", "p": "Roll rate p",
    "r": "Yaw rate r", "phi": "Bank angle φ", "psi": "Heading ψ",
    "n_z": "Normal load factor Δn_z", "n_z_x": "Load factor ahead of c.g. Δn_z",
    "n_y": "Lateral load factor Δn_y",
    "elevator": "Elevator δe", "stabilizer": "Stabilizer i_h", "throttle": "Throttle δT",
    "flap": "Flap δf", "aileron": "Aileron δa", "rudder": "Rudder δr",
    "u_wind": "Axial wind u_w", "w_wind": "Normal wind w_w", "alpha_wind": "Wind angle α_w",
    "v_wind": "Lateral wind v_w", "beta_wind": "Wind sideslip β_w",
}

#: Short titles (Gehlot et al. (2019) style) for the grid panels.
TITLES = {
    "alpha": "Alpha vs time", "u": "Velocity vs time", "V": "Velocity vs time",
    "theta": "Theta vs time", "elevator": "Elevator deflection vs time",
}


def display_units(unit: str, units: str = "SI") -> tuple[str, float]:
    """Axis unit label and factor from SI: radians become degrees.

    Parameters
    ----------
    unit : str
        SI unit of the data (``"rad"``, ``"rad/s"``, ``"m/s"``, ``"m"``, ``"g"`` ...).
    units : {"SI", "imperial"}
        Unit system for lengths and speeds.
    """
    if units not in ("SI", "imperial"):
        raise PhugoidError(f"units must be 'SI' or 'imperial', got {units!r}")
    imp = units == "imperial"
    table = {
        "rad": ("deg", 180 / math.pi), "rad/s": ("deg/s", 180 / math.pi),
        "rad/s^2": ("deg/s²", 180 / math.pi),
        "m/s": ("ft/s", 1 / FT) if imp else ("m/s", 1.0),
        "m/s^2": ("ft/s²", 1 / FT) if imp else ("m/s²", 1.0),
        "m": ("ft", 1 / FT) if imp else ("m", 1.0),
        "N": ("lbf", 1 / LBF) if imp else ("N", 1.0),
        "g": ("g", 1.0), "s": ("s", 1.0), "1": ("-", 1.0), "-": ("-", 1.0), "": ("-", 1.0),
    }
    return table.get(unit, (unit, 1.0))


def variable_label(name: str, unit: str, units: str = "SI") -> str:
    """Axis label with the display unit, e.g. ``"Angle of attack α [deg]"``."""
    lab, _ = display_units(unit, units)
    return f"{LABELS.get(name, name)} [{lab}]"


def new_figure(*, figsize, layout=None, **kw):
    """A :class:`matplotlib.figure.Figure` that needs no pyplot or GUI backend.

    Without a layout engine by default: the plotting functions place their
    axes once with :func:`phugoid.plotting._layout.fit_grid`, so ``savefig``
    draws the figure once (a layout engine makes it draw twice, and
    constrained layout measures every tick label twice more).
    """
    try:
        from matplotlib.figure import Figure
    except ImportError as exc:  # pragma: no cover - depends on install
        raise PhugoidError("plotting needs matplotlib: pip install 'phugoid[plot]'") from exc
    return Figure(figsize=figsize, layout=layout, **kw)


#: Figures given back by :func:`release_figure`, by layout key, for :func:`template_figure`.
_TEMPLATES: dict = {}


def template_figure(key, *, figsize, nrows: int = 1, ncols: int = 1, sharex=False, sharey=False):
    """``(figure, 2-D array of axes)`` of a plotting function: reused if one of this layout was released.

    Parameters
    ----------
    key : hashable
        The layout: the plotting function and what shapes its axes (grid,
        figure size [in], scales).  Two calls with the same key must set up
        their axes the same way; only the data, texts and limits may differ.
    figsize : tuple of float
        Figure size [in].
    nrows, ncols : int
        Grid of axes.
    sharex, sharey : bool or {"row", "col", "all"}
        Axes sharing their x or y limits (``Figure.subplots``).

    Notes
    -----
    Making an axes and the tick artists it draws is about a third of the
    cost of a report figure.  A figure is reused only after its owner gave
    it back with :func:`release_figure` (the report does, once the figure
    is drawn to bytes); a figure returned to a user is never reused.  The
    reused figure is drawn exactly as a new one would be
    (tests/test_speed_report.py compares the bytes).
    """
    full = (key, tuple(figsize), nrows, ncols, sharex, sharey)
    fig = _TEMPLATES.pop(full, None)
    if fig is not None:
        return fig, fig._phugoid_template[1]
    fig = new_figure(figsize=figsize)
    axes = fig.subplots(nrows, ncols, squeeze=False, sharex=sharex, sharey=sharey)
    fig._phugoid_template = (full, axes)
    return fig, axes


def release_figure(fig) -> None:
    """Give back a figure of :func:`template_figure` that its owner is done with, to be reused.

    Its data, texts, legends and limits are removed and its axes made as
    :func:`template_figure` gave them (the axis and tick artists stay).
    Figures not made by :func:`template_figure` are left alone.
    """
    tmpl = getattr(fig, "_phugoid_template", None)
    if tmpl is None:
        return
    from matplotlib import rcParams

    key, axes = tmpl
    for ax in axes.flat:
        for a in (*ax.lines, *ax.patches, *ax.texts, *ax.collections, *ax.images, *ax.tables, *ax.artists):
            a.remove()
        if ax.legend_ is not None:
            ax.legend_.remove()
        for t in (ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label):
            t.set_text("")
        ax.set_prop_cycle(None)
        ax.set_visible(True)
        # scales and limits as a new axes has them (limits from artists in axes coordinates,
        # axhline, are computed through the current view: it must be the same)
        if ax.get_xscale() != "linear":
            ax.set_xscale("linear")
        if ax.get_yscale() != "linear":
            ax.set_yscale("linear")
        ax.set_xmargin(rcParams["axes.xmargin"])
        ax.set_ymargin(rcParams["axes.ymargin"])
        ax.set_xlim(0.0, 1.0, auto=True)
        ax.set_ylim(0.0, 1.0, auto=True)
        ax.relim()
    for t in list(fig.texts):
        t.remove()
    fig._suptitle = None
    fig.legends.clear()
    _TEMPLATES[key] = fig


#: Buckets of :func:`decimate` for a time-history panel: one per pixel column of a 3.4 in axes
#: at 300 dpi, so that a line is drawn as the full one would be up to that resolution
#: (a report panel at 90 dpi is about 300 pixels wide).
DECIMATE_BUCKETS = 1024


def decimate(t, y, buckets: int | None = DECIMATE_BUCKETS):
    """The samples of the line ``(t, y)`` that its drawing at ``buckets`` pixel columns needs.

    Parameters
    ----------
    t : array_like
        Abscissae, ascending (time [s]).
    y : array_like
        Ordinates, same length.
    buckets : int or None
        Equal-width intervals of ``t``; None (or a line with fewer than
        ``4 * buckets`` samples, or non-finite values) returns the line as it is.

    Returns
    -------
    t, y : ndarray
        The first, last, smallest and largest sample of each interval, in
        their original order (at most ``4 * buckets`` points).

    Notes
    -----
    The "M4" aggregation of Jugel et al., "M4: a visualization-oriented time
    series data aggregation", Proc. VLDB Endowment 7(10), 2014: a line
    chart drawn from these points sets the same pixels as one drawn from
    all the samples when each interval is at most one pixel column wide,
    up to antialiasing (tests/test_plotting.py: RMS difference of about 2
    of 255 for a 12,001-sample line at 90 to 300 dpi).
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    n = t.size
    if buckets is None or n < 4 * buckets or n != y.size or not (np.all(np.isfinite(y)) and np.all(np.isfinite(t))):
        return t, y
    if np.any(np.diff(t) < 0):
        return t, y
    edges = np.linspace(t[0], t[-1], buckets + 1)
    starts = np.unique(np.searchsorted(t, edges[:-1], side="left"))
    starts = starts[starts < n]
    seg = np.repeat(np.arange(starts.size), np.diff(np.append(starts, n)))
    lo = np.minimum.reduceat(y, starts)
    hi = np.maximum.reduceat(y, starts)
    ends = np.append(starts[1:], n) - 1
    keep = np.zeros(n, dtype=bool)
    keep[starts] = True
    keep[ends] = True
    for ext in (lo, hi):
        hit = np.flatnonzero(y == ext[seg])
        first = np.unique(seg[hit], return_index=True)[1]
        keep[hit[first]] = True
    return t[keep], y[keep]
