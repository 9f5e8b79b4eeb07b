"""Small multiples of manoeuvres: one panel per manoeuvre and variable, inputs on top.

Each row of :func:`maneuver_grid_plot` is one variable, each column one
manoeuvre, so that the responses to the manoeuvres are compared across a row
on one scale and each response is read down its column from its input.  A
row is drawn as one matplotlib axes whose time axis is cut into one segment
(framed panel) per manoeuvre: the figure costs what a column of panels
costs, not one axes per panel (a report draws three of them; axes and their
tick artists are most of a figure's drawing time).
"""
from __future__ import annotations

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.plotting._common import DECIMATE_BUCKETS, LABELS, decimate, display_units, template_figure, variable_label
from phugoid.plotting._layout import fit_grid, text_size, wrap_text
from phugoid.plotting.time_history import INPUT_ORDER, RESPONSE_ORDER, _ordered

__all__ = ["maneuver_grid_plot"]

#: Gap between two manoeuvres' panels, as a fraction of a panel's width.
GAP = 0.08
#: Row height [in]; width of the figure per manoeuvre [in] (at least 7.5 in in all).
ROW_H = 1.0
COL_W = 2.1


def _font(size):
    """The default font at ``size`` [pt] (what a label's text is measured with, whatever the axes had)."""
    from matplotlib.font_manager import FontProperties

    return FontProperties(size=size)


def _nice_step(span, n=3):
    """A 1-2-5 step giving about ``n`` intervals over ``span``."""
    if not span > 0:
        return 1.0
    raw = span / n
    mag = 10 ** np.floor(np.log10(raw))
    return float(min((m * mag for m in (1, 2, 5, 10) if m * mag >= raw), default=10 * mag))


def _moved(h):
    return [n for n in h.input_names if np.any(h.get(n) != 0)]


def _rows(histories, variables):
    """(input names, response names) of the grid: the inputs any manoeuvre moves, then the responses."""
    if variables is not None:
        for v in variables:
            if not any(v in h for h in histories):
                raise PhugoidError(f"no time history has variable '{v}'")
        names = list(variables)
        given = [v for v in names if any(v in h.input_names for h in histories)]
        # an input no manoeuvre moves has no row (the rudder of an aileron-only set)
        return [v for v in given if any(v in _moved(h) for h in histories)], [v for v in names if v not in given]
    moved = list(dict.fromkeys(n for h in histories for n in _moved(h)))
    responses = list(dict.fromkeys(n for h in histories for n in (*h.state_names, *h.output_names)))
    return _ordered(moved, INPUT_ORDER), _ordered(responses, RESPONSE_ORDER)


def maneuver_grid_plot(histories, variables=None, *, labels=None, units: str = "SI", title: str | None = None,
                       figsize=None, decimate_to: int | None = DECIMATE_BUCKETS):
    """One panel per manoeuvre (column) and variable (row), the inputs in the top row.

    Parameters
    ----------
    histories : sequence of TimeHistory
        The responses, one per manoeuvre.
    variables : sequence of str, optional
        Rows, top to bottom; inputs among them are drawn in one input row.
        Default: the inputs any manoeuvre moves, then every state and output
        (:data:`~phugoid.plotting.time_history.RESPONSE_ORDER`).
    labels : sequence of str, optional
        Column titles; the histories' names by default.
    units : {"SI", "imperial"}
        Lengths and speeds in m, m/s or ft, ft/s; angles in degrees.
    title : str, optional
        Figure title.
    figsize : tuple of float, optional
        Figure size [in].
    decimate_to : int or None
        Pixel columns long lines are decimated for (:func:`phugoid.plotting._common.decimate`),
        over the whole row; None draws every sample.

    Returns
    -------
    matplotlib.figure.Figure
        Rows share their y scale (the manoeuvres compared on it); each
        column has its own time axis, labelled under the last row.  The
        input row is labelled with the input's name when every manoeuvre
        moves the same one; otherwise each input panel names its input(s).
    """
    histories = list(histories)
    if not histories:
        raise PhugoidError("maneuver_grid_plot needs at least one time history")
    labels = [h.name or f"manoeuvre {i + 1}" for i, h in enumerate(histories)] if labels is None else list(labels)
    if len(labels) != len(histories):
        raise PhugoidError(f"got {len(labels)} labels for {len(histories)} time histories")
    inputs, responses = _rows(histories, variables)
    rows = ([inputs] if inputs else []) + [[r] for r in responses]
    if not rows:
        raise PhugoidError("nothing to plot: the time histories have no variable")
    n = len(histories)
    size = figsize or (max(7.5, COL_W * n + 1.2), 1.2 + ROW_H * len(rows))
    fig, axes = template_figure("maneuver_grid_plot", figsize=size, nrows=len(rows), ncols=1)
    axes = axes[:, 0]
    width = 1.0                               # a panel's width in the row's x units
    starts = [j * (width + GAP) for j in range(n)]
    x_end = starts[-1] + width
    spans = [(float(h.t[0]), float(h.t[-1])) for h in histories]
    row_h_pt = 72 * (size[1] - 1.2) / len(rows)
    buckets = None if decimate_to is None else max(64, decimate_to // n)
    for r, (ax, names) in enumerate(zip(axes, rows)):
        is_input = r == 0 and bool(inputs)
        unit = next(h.unit(names[0]) for h in histories if names[0] in h)
        _, factor = display_units(unit, units)
        for j, h in enumerate(histories):
            t0, t1 = spans[j]
            scale = width / (t1 - t0) if t1 > t0 else 1.0
            shown = [v for v in names if v in h and (not is_input or np.any(h.get(v) != 0))]
            for k, v in enumerate(shown):
                tt, yy = decimate(h.t, h.get(v) * display_units(h.unit(v), units)[1], buckets)
                ax.plot(starts[j] + (tt - t0) * scale, yy, color="tab:purple" if is_input else f"C{k}",
                        ls=("-", "--", ":")[k % 3], lw=1.1, label=v)
            if is_input and len(inputs) > 1 and shown:    # which input this panel's line is
                # at the panel's right, where a manoeuvre's input has usually ended
                ax.text(starts[j] + width - 0.02, 0.95, ", ".join(LABELS.get(v, v) for v in shown),
                        transform=ax.get_xaxis_transform(), fontsize=7, ha="right", va="top", color="0.25")
        if is_input and len(inputs) == 1:
            label = variable_label(inputs[0], unit, units)
        elif is_input:
            label = f"Control input [{display_units(unit, units)[0]}]"
        else:
            label = variable_label(names[0], unit, units)
        ax.set_ylabel(wrap_text(label, _font(8), 0.95 * row_h_pt), fontsize=8)
        _segments(ax, starts, width, spans, bottom=r == len(rows) - 1)
        ax.set_xlim(0.0, x_end)
        ax.tick_params(axis="y", labelsize=8)
    top = axes[0]
    prop = _font(8)
    pw = 72 * size[0] * 0.8 * width / x_end      # about a panel's width [pt]
    # one manoeuvre named in the figure's title already: no column title
    shown = [] if n == 1 and title and labels[0] in title else labels
    titles = [wrap_text(lab, prop, pw) for lab in shown]
    for j, lab in enumerate(titles):
        top.text(starts[j] + width / 2, 1.0, lab, transform=top.get_xaxis_transform(), ha="center", va="bottom",
                 fontsize=8)
    extra = max((text_size(s, prop)[1] + 3.0 for s in titles), default=0.0)
    axes[-1].set_xlabel("Time [s]", fontsize=9)
    if title:
        fig.suptitle(title, fontsize=11)
    fit_grid(fig, axes[:, None], extra_top=extra)
    return fig


def _segments(ax, starts, width, spans, *, bottom):
    """Frame each manoeuvre's panel in one row, blank the gaps, and tick each panel's own time axis.

    The frames are one polyline and the gaps one collection (in the row's x data and axes y
    coordinates), so that a row costs a few artists whatever the number of manoeuvres.
    """
    from matplotlib import rcParams
    from matplotlib.collections import PolyCollection

    tr = ax.get_xaxis_transform()
    for s in ax.spines.values():
        s.set_visible(False)
    fx, fy, gaps, locs, texts = [], [], [], [], []
    for j, (x0, (t0, t1)) in enumerate(zip(starts, spans)):
        fx += [x0, x0 + width, x0 + width, x0, x0, np.nan]
        fy += [0.0, 0.0, 1.0, 1.0, 0.0, np.nan]
        if j:
            g0 = starts[j - 1] + width
            gaps.append([(g0, 0.0), (x0, 0.0), (x0, 1.0), (g0, 1.0)])
        step = _nice_step(t1 - t0)
        # not at the panel's right end: its label would run into the next panel's first one
        ticks = np.arange(np.ceil(t0 / step) * step, t1 - 0.1 * (t1 - t0), step)
        scale = width / (t1 - t0) if t1 > t0 else 1.0
        locs += list(x0 + (ticks - t0) * scale)
        texts += [f"{v:g}" for v in ticks]
    ax.plot(fx, fy, color="black", lw=0.8, transform=tr, scalex=False, scaley=False, zorder=2.5, clip_on=False,
            solid_joinstyle="miter")
    if gaps:
        ax.add_collection(PolyCollection(gaps, transform=tr, facecolors="white", edgecolors="none", zorder=1.8),
                          autolim=False)
    # the time grid as one polyline: only the last row has time ticks (a tick is a few artists to make
    # and draw; 15 of them a row would double the figure's cost)
    gx = [v for x in locs for v in (x, x, np.nan)]
    gy = [v for _ in locs for v in (0.0, 1.0, np.nan)]
    ax.plot(gx, gy, color=rcParams["grid.color"], lw=rcParams["grid.linewidth"], alpha=0.4, transform=tr,
            scalex=False, scaley=False, zorder=1.5)
    ax.set_xticks(locs if bottom else [], texts if bottom else [])
    ax.tick_params(axis="x", labelsize=8, labelbottom=bottom)
    ax.grid(True, axis="y", alpha=0.4)
