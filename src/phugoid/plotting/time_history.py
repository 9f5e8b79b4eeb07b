"""Time-history figures: the Gehlot et al. (2019) grid and overlays of several responses."""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.plotting._common import (DECIMATE_BUCKETS, TITLES, decimate, display_units, new_figure, template_figure,
                                      variable_label)
from phugoid.plotting._layout import fit_grid

#: Gehlot et al. (2019)'s four panels (alpha, u, theta, elevator).
B747_STUDY_VARIABLES = ("alpha", "u", "theta", "elevator")

_COLORS = {"alpha": "tab:red", "u": "tab:green", "V": "tab:green", "theta": "tab:blue",
           "elevator": "tab:purple"}
_STYLES = ("-", "--", "-.", ":")


def _resolve(history, variables, *, strict: bool):
    """Variables present in the history; substitute V for u and so on in the defaults."""
    subst = {"u": ("V",), "V": ("u",), "alpha": ("w",), "theta": ("gamma",), "elevator": ("aileron", "rudder")}
    out = []
    for v in variables:
        if v in history:
            out.append(v)
            continue
        alt = next((a for a in subst.get(v, ()) if a in history and a not in variables), None)
        if alt is not None and not strict:
            out.append(alt)
        elif strict:
            raise PhugoidError(f"time history has no variable '{v}' (has: {', '.join(history.names)})")
    return out


def _line(t, y, t_range, buckets):
    """The samples of a line to draw: those in ``t_range`` (and one beyond each end), decimated."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if buckets is None:
        return t, y
    if t_range is not None and t.size:
        i0 = max(int(np.searchsorted(t, min(t_range), side="left")) - 1, 0)
        i1 = min(int(np.searchsorted(t, max(t_range), side="right")) + 1, t.size)
        t, y = t[i0:i1], y[i0:i1]
    return decimate(t, y, buckets)


def _grid(n, ncols):
    ncols = max(1, min(ncols, n))
    return math.ceil(n / ncols), ncols


def time_history_plot(history, variables=None, *, units: str = "SI", ncols: int = 2,
                      title: str | None = None, figsize=None, t_range=None,
                      decimate_to: int | None = DECIMATE_BUCKETS):
    """A grid of time histories, one variable per panel (Gehlot et al. (2019)'s layout by default).

    Parameters
    ----------
    history : TimeHistory
        The response.
    variables : sequence of str, optional
        Variables to show; default ``("alpha", "u", "theta", "elevator")``
        (with ``V`` for ``u`` and so on when the model's states differ).
    units : {"SI", "imperial"}
        Lengths and speeds in m, m/s or ft, ft/s; angles always in degrees.
    ncols : int
        Panels per row.
    title : str, optional
        Figure title; the history's name by default.
    figsize : tuple of float, optional
        Figure size [in].
    t_range : tuple of float, optional
        Time axis limits [s].
    decimate_to : int or None
        Long lines are drawn through the samples :func:`phugoid.plotting._common.decimate`
        keeps for this many pixel columns (the first, last, smallest and
        largest sample of each: the same line up to antialiasing, to 300 dpi
        on the default size); None draws every sample.

    Returns
    -------
    matplotlib.figure.Figure

    Notes
    -----
    Gehlot et al. (2019) (Appendix A, ``subplot(221)`` ... ``subplot(224)``) shows alpha
    [deg], velocity [ft/s], theta [deg] and elevator [deg] against time.
    """
    strict = variables is not None
    names = _resolve(history, B747_STUDY_VARIABLES if variables is None else tuple(variables), strict=strict)
    if not names:
        raise PhugoidError("nothing to plot: none of the variables is in the time history")
    nrows, ncols = _grid(len(names), ncols)
    # constrained layout (drawn twice when saved): the interactive and ``simulate --plot`` figure,
    # not in the report; its baseline image (tests/baseline) is drawn so
    fig = new_figure(figsize=figsize or (4.2 * ncols, 2.7 * nrows), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False)
    t = history.t
    for k, ax in enumerate(axes.flat):
        if k >= len(names):
            ax.set_visible(False)
            continue
        name = names[k]
        unit = history.unit(name)
        _, factor = display_units(unit, units)
        ax.plot(*_line(t, history.get(name) * factor, t_range, decimate_to), color=_COLORS.get(name, f"C{k}"), lw=1.2,
                label=name)
        ax.set_xlabel("Time [s]")
        ax.set_ylabel(variable_label(name, unit, units))
        ax.set_title(TITLES.get(name, variable_label(name, unit, units).split(" [")[0]), fontsize=10)
        ax.grid(True, alpha=0.4)
        if t_range is not None:
            ax.set_xlim(*t_range)
        else:
            ax.set_xlim(t[0], t[-1])
    fig.suptitle(history.name if title is None else title, fontsize=11)
    return fig


def overlay_plot(histories, variables=None, *, labels=None, units: str = "SI", ncols: int = 2,
                 title: str | None = None, figsize=None, t_range=None, decimate_to: int | None = DECIMATE_BUCKETS):
    """Several time histories on the same axes (e.g. exact vs approximation).

    Parameters
    ----------
    histories : sequence of TimeHistory
        The responses; the first is drawn solid, the others dashed, dash-dot, dotted.
    variables : sequence of str, optional
        Variables to show; default: the states of the first history that
        every history has.
    labels : sequence of str, optional
        Legend entries; the histories' names by default.
    units : {"SI", "imperial"}
        Unit system for lengths and speeds (angles in degrees).
    ncols : int
        Panels per row.
    title : str, optional
        Figure title.
    figsize : tuple of float, optional
        Figure size [in].
    t_range : tuple of float, optional
        Time axis limits [s].
    decimate_to : int or None
        Pixel columns long lines are decimated for (see :func:`time_history_plot`);
        None draws every sample.

    Returns
    -------
    matplotlib.figure.Figure
        One legend, in the first panel.  A variable a history lacks (a 2x2
        approximation has only two states) is left out of that panel.

    Notes
    -----
    Stengel (Stengel (2012)), "Comparison of bizjet fourth- and second-order model
    responses": the 4th-order response and the 2nd-order approximations
    plotted together on the phugoid (0-100 s) and short-period (0-6 s) scales.
    """
    histories = list(histories)
    if not histories:
        raise PhugoidError("overlay_plot needs at least one time history")
    if labels is None:
        labels = [h.name or f"response {i + 1}" for i, h in enumerate(histories)]
    labels = list(labels)
    if len(labels) != len(histories):
        raise PhugoidError(f"got {len(labels)} labels for {len(histories)} time histories")
    if variables is None:
        names = [s for s in histories[0].state_names if any(s in h for h in histories[1:]) or len(histories) == 1]
        names = names or list(histories[0].state_names)
    else:
        names = list(variables)
        for v in names:
            if not any(v in h for h in histories):
                raise PhugoidError(f"no time history has variable '{v}'")
    nrows, ncols = _grid(len(names), ncols)
    fig, axes = template_figure("overlay_plot", figsize=figsize or (4.2 * ncols, 2.7 * nrows), nrows=nrows,
                                ncols=ncols)
    for k, ax in enumerate(axes.flat):
        if k >= len(names):
            ax.set_visible(False)
            continue
        name = names[k]
        unit = next(h.unit(name) for h in histories if name in h)
        _, factor = display_units(unit, units)
        for i, (h, lab) in enumerate(zip(histories, labels)):
            if name in h:
                ax.plot(*_line(h.t, h.get(name) * factor, t_range, decimate_to), _STYLES[i % len(_STYLES)],
                        color=f"C{i}", lw=1.3, label=lab)
        ax.set_xlabel("Time [s]")
        ax.set_ylabel(variable_label(name, unit, units))
        ax.grid(True, alpha=0.4)
        if t_range is not None:
            ax.set_xlim(*t_range)
        else:
            ax.set_xlim(min(h.t[0] for h in histories), max(h.t[-1] for h in histories))
    axes.flat[0].legend(fontsize=8, loc="best")
    if title:
        fig.suptitle(title, fontsize=11)
    fit_grid(fig, axes)
    return fig


def peak_table(history, variables=None, *, units: str = "SI"):
    """Rows ``(name, display unit, peak value, time)`` of the largest excursions."""
    names = list(history.names if variables is None else variables)
    rows = []
    for n in names:
        lab, f = display_units(history.unit(n), units)
        x = history.get(n)
        k = int(np.argmax(np.abs(x)))
        rows.append((n, lab, float(x[k] * f), float(history.t[k])))
    return rows
