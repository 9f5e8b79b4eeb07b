"""Time-history figures: one column of panels on a shared time axis, inputs on top, for one or several responses."""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.plotting._common import (DECIMATE_BUCKETS, decimate, display_units, new_figure, template_figure,
                                      variable_label)
from phugoid.plotting._layout import fit_grid, wrap_text

__all__ = ["time_history_plot", "overlay_plot", "peak_table", "panel_order", "history_title",
           "B747_STUDY_VARIABLES", "INPUT_ORDER", "RESPONSE_ORDER"]

#: Gehlot et al. (2019)'s four panels (alpha, u, theta, elevator).
B747_STUDY_VARIABLES = ("alpha", "u", "theta", "elevator")

#: Order of the input panels (on top): controls, then wind.
INPUT_ORDER = ("elevator", "stabilizer", "throttle", "flap", "aileron", "rudder",
               "u_wind", "w_wind", "alpha_wind", "v_wind", "beta_wind")
#: Order of the state and output panels: longitudinal (speed, incidence, pitch, path, load factor,
#: position), then lateral-directional; names not listed follow in the history's order.
RESPONSE_ORDER = ("u", "V", "w", "alpha", "q", "theta", "gamma", "n_z", "n_z_x", "h", "x",
                  "beta", "v", "p", "r", "phi", "psi", "n_y")

_COLORS = {"alpha": "tab:red", "u": "tab:green", "V": "tab:green", "theta": "tab:blue", "q": "tab:orange",
           "gamma": "tab:brown", "n_z": "tab:pink", "h": "tab:gray", "beta": "tab:red", "p": "tab:orange",
           "r": "tab:cyan", "phi": "tab:blue", "n_y": "tab:pink",
           "elevator": "tab:purple", "aileron": "tab:purple", "rudder": "tab:purple"}
_STYLES = ("-", "--", "-.", ":")
#: Height of one panel [in] and of the title and time axis around the column [in].
PANEL_H = 1.25
FRAME_H = 1.0


def _ordered(names, order):
    rank = {n: k for k, n in enumerate(order)}
    return sorted(names, key=lambda n: (rank.get(n, len(order)), list(names).index(n)))


def panel_order(history, *, all_inputs: bool = False) -> list[str]:
    """The panels of a history, top to bottom: its inputs, then every state and output.

    Parameters
    ----------
    history : TimeHistory
    all_inputs : bool
        Keep inputs that stay zero (by default an input never moved, such as
        the 747's stabilizer during an elevator manoeuvre, has no panel).

    Returns
    -------
    list of str
        Inputs in :data:`INPUT_ORDER`, then states and outputs in
        :data:`RESPONSE_ORDER` (other names after them, in the history's order).
    """
    inputs = [n for n in history.input_names if all_inputs or np.any(history.get(n) != 0)]
    responses = list(history.state_names) + list(history.output_names)
    return _ordered(inputs, INPUT_ORDER) + _ordered(responses, RESPONSE_ORDER)


def _moved_inputs(history) -> list[str]:
    return [n for n in history.input_names if np.any(history.get(n) != 0)]


def history_title(history) -> str:
    """"AIRCRAFT, condition COND: INPUT" of a history, from its meta and name.

    ``history.meta`` keys ``aircraft``, ``condition`` and ``input`` are used
    when present; otherwise a name of the form ``AIRCRAFT/COND`` (a linear
    model's name, the default name of a simulation) gives the aircraft and
    condition and the input is named from the inputs that move ("elevator
    input", or "free response" when none does).  Any other name is the title
    as it is.
    """
    meta = history.meta or {}
    ac, cond, what = meta.get("aircraft"), meta.get("condition"), meta.get("input")
    name = history.name or ""
    if ac is None and cond is None and "/" in name and " " not in name.strip():
        ac, _, cond = name.strip().partition("/")
    if ac is None and cond is None:
        return name
    if what is None:
        moved = _moved_inputs(history)
        what = f"{', '.join(moved)} input" if moved else "free response"
    head = ", ".join(s for s in (ac, f"condition {cond}" if cond else None) if s)
    return f"{head}: {what}" if head else what


def _resolve(history, variables):
    """The variables asked for, each checked to be in the history."""
    out = []
    for v in variables:
        if v not in history:
            raise PhugoidError(f"time history has no variable '{v}' (has: {', '.join(history.names)})")
        out.append(v)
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


def _column_shape(n, ncols):
    ncols = max(1, min(int(ncols), n))
    return math.ceil(n / ncols), ncols


def _stack_axes(axes, n):
    """The first ``n`` axes of a grid, column by column (each column a stack on the shared time axis);
    the others hidden.  Tick labels of time on the lowest panel of each column only."""
    nrows, ncols = axes.shape
    used = []
    for j in range(ncols):
        col = [axes[i, j] for i in range(nrows) if j * nrows + i < n]
        for i in range(nrows):
            ax = axes[i, j]
            shown = j * nrows + i < n
            ax.set_visible(shown)
            last = shown and ax is col[-1]
            ax.tick_params(axis="x", labelbottom=last)
            ax.set_xlabel("Time [s]" if last else "")
        used += col
    return used


def _ylabel(ax, name, unit, units, panel_h_pt):
    """The panel's y label, its words wrapped to the panel's height."""
    from matplotlib.font_manager import FontProperties

    label = variable_label(name, unit, units)
    # measured in the label's own font (a reused axes keeps the font its last label had)
    ax.set_ylabel(wrap_text(label, FontProperties(size=9), 0.95 * panel_h_pt), fontsize=9)


def time_history_plot(history, variables=None, *, units: str = "SI", ncols: int = 1,
                      title: str | None = None, figsize=None, t_range=None,
                      decimate_to: int | None = DECIMATE_BUCKETS):
    """A history as a column of panels sharing the time axis: inputs on top, then every state and output.

    Parameters
    ----------
    history : TimeHistory
        The response.
    variables : sequence of str, optional
        Variables to show, top to bottom; default :func:`panel_order` (the
        inputs that move, then the states and outputs: u, alpha, q, theta,
        gamma, n_z, h ... or beta, p, r, phi, n_y ...).
    units : {"SI", "imperial"}
        Lengths and speeds in m, m/s or ft, ft/s; angles always in degrees.
    ncols : int
        Columns of panels (each a stack on its own time axis); 1 by default.
    title : str, optional
        Figure title; :func:`history_title` by default ("AIRCRAFT, condition
        COND: INPUT").
    figsize : tuple of float, optional
        Figure size [in]; by default 7.5 in wide and :data:`PANEL_H` per panel.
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
    Stacked on one time axis as flight-test records are (inputs on top), so
    that the response to each input is read straight down the page.
    Gehlot et al. (2019) (Appendix A) shows alpha [deg], velocity [ft/s],
    theta [deg] and elevator [deg] against time: ``variables=B747_STUDY_VARIABLES``.
    """
    names = panel_order(history) if variables is None else _resolve(history, tuple(variables))
    if not names:
        raise PhugoidError("nothing to plot: the time history has no variable")
    nrows, ncols = _column_shape(len(names), ncols)
    fig = new_figure(figsize=figsize or (7.5 if ncols == 1 else 4.6 * ncols, FRAME_H + PANEL_H * nrows))
    axes = fig.subplots(nrows, ncols, squeeze=False, sharex="col")
    panel_h = 72 * (fig.get_size_inches()[1] - FRAME_H) / nrows
    used = _stack_axes(axes, len(names))
    t = history.t
    for k, (ax, name) in enumerate(zip(used, names)):
        unit = history.unit(name)
        _, factor = display_units(unit, units)
        ax.plot(*_line(t, history.get(name) * factor, t_range, decimate_to), color=_COLORS.get(name, f"C{k % 10}"),
                lw=1.2, label=name)
        _ylabel(ax, name, unit, units, panel_h)
        ax.grid(True, alpha=0.4)
        ax.set_xlim(*(t_range if t_range is not None else (t[0], t[-1])))
    fig.suptitle(history_title(history) if title is None else title, fontsize=11)
    fit_grid(fig, axes)
    return fig


def overlay_plot(histories, variables=None, *, labels=None, units: str = "SI", ncols: int = 1,
                 title: str | None = None, figsize=None, t_range=None, decimate_to: int | None = DECIMATE_BUCKETS):
    """Several time histories on the same panels (e.g. exact vs approximation), stacked on one time axis.

    Parameters
    ----------
    histories : sequence of TimeHistory
        The responses; the first is drawn solid, the others dashed, dash-dot, dotted.
    variables : sequence of str, optional
        Variables to show, top to bottom; default: the panels of the first
        history (:func:`panel_order`) that another history has too (all of
        them for one history).
    labels : sequence of str, optional
        Legend entries; the histories' names by default.
    units : {"SI", "imperial"}
        Unit system for lengths and speeds (angles in degrees).
    ncols : int
        Columns of panels; 1 by default.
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
        One legend, under the title, outside the panels.  A variable a
        history lacks (a 2x2 approximation has only two states) is left out
        of that panel.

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
        first = panel_order(histories[0])
        names = [s for s in first if len(histories) == 1 or any(s in h for h in histories[1:])] or first
    else:
        names = list(variables)
        for v in names:
            if not any(v in h for h in histories):
                raise PhugoidError(f"no time history has variable '{v}'")
    nrows, ncols = _column_shape(len(names), ncols)
    size = figsize or (7.5 if ncols == 1 else 4.6 * ncols, FRAME_H + 0.25 + PANEL_H * nrows)
    fig, axes = template_figure("overlay_plot", figsize=size, nrows=nrows, ncols=ncols, sharex="col")
    panel_h = 72 * (size[1] - FRAME_H) / nrows
    used = _stack_axes(axes, len(names))
    lo = min(h.t[0] for h in histories)
    hi = max(h.t[-1] for h in histories)
    handles = {}
    for ax, name in zip(used, names):
        unit = next(h.unit(name) for h in histories if name in h)
        _, factor = display_units(unit, units)
        for i, (h, lab) in enumerate(zip(histories, labels)):
            if name in h:
                (ln,) = ax.plot(*_line(h.t, h.get(name) * factor, t_range, decimate_to), _STYLES[i % len(_STYLES)],
                                color=f"C{i}", lw=1.3, label=lab)
                handles.setdefault(i, ln)
        _ylabel(ax, name, unit, units, panel_h)
        ax.grid(True, alpha=0.4)
        ax.set_xlim(*(t_range if t_range is not None else (lo, hi)))
    if title:
        fig.suptitle(title, fontsize=11)
    order = sorted(handles)
    legend = fig.legend([handles[i] for i in order], [labels[i] for i in order], fontsize=8,
                        ncols=min(len(order), 3), frameon=False, borderaxespad=0.0, loc="upper center")
    fit_grid(fig, axes, top_legend=legend)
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
