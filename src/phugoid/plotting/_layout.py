"""A fixed figure layout computed once, from text metrics, before the figure is drawn.

matplotlib's constrained layout draws a figure to measure it and ``savefig``
then draws it again (three passes over every tick label of a report
figure).  :func:`fit_grid` instead formats the tick labels of each axes with
its own locator and formatter (no tick artists are made), measures them and
the axis labels, titles and notes with the font's metrics (FreeType, the
same numbers the Agg renderer uses), and sets the subplot parameters so
that every label fits inside the figure.  The figure is then drawn once, by
``savefig``.

Margins are in points [pt] (1/72 in), so they do not depend on the
resolution the figure is saved at.  Only the decorations of a regular grid
of Cartesian axes are measured: tick labels, axis labels, axes titles, the
offset text of a scalar formatter, the figure's ``suptitle`` and a note
along the bottom edge; a legend or an annotation placed outside the axes is
not (the plotting functions keep those inside).  A figure changed after it
was made can be laid out again with ``fig.set_layout_engine("constrained")``.
"""
from __future__ import annotations

import functools

import numpy as np

__all__ = ["fit_grid", "text_size", "clip_ticks", "wrap_text", "legend_size"]

#: Space at the figure's edges and between neighbouring decorations [pt] (those of
#: matplotlib's constrained layout: 3 pt around each axes).
EDGE_PAD = 3.0
GAP_PAD = 6.0
#: Line spacing of multi-line text, as matplotlib's (a multiple of the line height).
LINE_SPACING = 1.2


@functools.lru_cache(maxsize=1)
def _renderer():
    from matplotlib.backends.backend_agg import RendererAgg

    return RendererAgg(1, 1, 72)      # 72 dpi: sizes come out in points


@functools.lru_cache(maxsize=4096)
def _line_width(s: str, prop) -> float:
    from matplotlib import cbook

    if not s:
        return 0.0
    ismath = bool(cbook.is_math_text(s))
    w, _, _ = _renderer().get_text_width_height_descent(s, prop, ismath=ismath)
    return float(w)


@functools.lru_cache(maxsize=4096)
def _line_height(s: str, prop) -> float:
    from matplotlib import cbook

    ismath = bool(cbook.is_math_text(s))
    _, h, _ = _renderer().get_text_width_height_descent(s or "lp", prop, ismath=ismath)
    return float(h)


@functools.lru_cache(maxsize=4)
def _renderer_at(dpi: float):
    from matplotlib.backends.backend_agg import RendererAgg

    return RendererAgg(1, 1, dpi)


def legend_size(legend) -> tuple[float, float]:
    """(width, height) [pt] of a legend as it will be drawn (its own layout, no figure draw).

    Measured at the figure's resolution (the legend's spacings are in font
    sizes, its text in the font's metrics at that resolution) and given in
    points, so it holds at any resolution the figure is saved at.
    """
    dpi = float(legend.get_figure(root=True).dpi)
    bb = legend.get_window_extent(_renderer_at(dpi))
    return bb.width * 72 / dpi, bb.height * 72 / dpi


def text_size(s: str, prop) -> tuple[float, float]:
    """(width, height) [pt] of the unrotated text ``s`` drawn with ``prop`` (a FontProperties).

    The width is the widest line's advance as FreeType lays it out; a
    line is as high as its glyphs, at least as high as "lp" (ascender to
    descender, matplotlib's minimum), and each further line adds
    :data:`LINE_SPACING` times the font's line pitch (taken as 1.2 times
    the font size: DejaVu Sans' ascender, descender and line gap).
    """
    if not s:
        return 0.0, 0.0
    lines = str(s).split("\n")
    lp = _line_height("lp", prop)
    h = max(lp, max(_line_height(ln, prop) for ln in lines if ln) if any(lines) else lp)
    pitch = LINE_SPACING * max(lp, 1.2 * prop.get_size_in_points())
    return max(_line_width(ln, prop) for ln in lines), h + pitch * (len(lines) - 1)


@functools.lru_cache(maxsize=1)
def _in_view_class():
    from matplotlib.ticker import Locator

    class InView(Locator):
        """The ticks of another locator that lie in the view interval (the others are never drawn).

        matplotlib makes a tick artist (two lines, a grid line, two texts) for
        every location a locator returns, in view or not, and formats and
        moves it at every draw; a wrapped ``AutoLocator`` returns about two
        outside the view per axis.  The ticks are kept for as long as the
        view interval and the axis length are the same.
        """

        def __init__(self, base):
            self.base = base
            self._memo = (None, None)

        def set_axis(self, axis):
            super().set_axis(axis)
            self.base.set_axis(axis)
            self._memo = (None, None)

        def __call__(self):
            # a draw asks three times for the same ticks: they depend on the view and the
            # axis length only (the "auto" number of bins), so they are worked out once
            lo, hi = sorted(self.axis.get_view_interval())
            key = (lo, hi, self.axis.get_tick_space())
            if self._memo[0] != key:
                locs = np.asarray(self.base(), dtype=float)
                tol = 1e-10 * max(hi - lo, abs(lo), abs(hi), 1e-300)
                self._memo = (key, locs[(locs >= lo - tol) & (locs <= hi + tol)])
            return self._memo[1]

        def tick_values(self, vmin, vmax):
            return self.base.tick_values(vmin, vmax)

        def nonsingular(self, v0, v1):
            return self.base.nonsingular(v0, v1)

        def view_limits(self, vmin, vmax):
            return self.base.view_limits(vmin, vmax)

    return InView


def clip_ticks(ax) -> None:
    """Give both axes of ``ax`` locators that return only the ticks in view (same ticks drawn).

    The axes keep the scale's defaults in the sense that a later
    ``set_xscale``/``set_yscale`` replaces them as it would the defaults.
    """
    cls = _in_view_class()
    for axis in (ax.xaxis, ax.yaxis):
        for which in ("major", "minor"):
            getter = getattr(axis, f"get_{which}_locator")
            loc = getter()
            if type(loc).__name__ in ("NullLocator", "FixedLocator") or isinstance(loc, cls):
                continue
            default = getattr(axis, f"isDefault_{which[:3]}loc")
            getattr(axis, f"set_{which}_locator")(cls(loc))
            setattr(axis, f"isDefault_{which[:3]}loc", default)


@functools.lru_cache(maxsize=1024)
def wrap_text(s: str, prop, width: float) -> str:
    """``s`` with line breaks between words so that no line is wider than ``width`` [pt].

    A line's width is the sum of its words' and spaces' advances (each word
    measured once, whatever line it is tried on; kerning across a space is
    left out, a fraction of a point); the same text, font and width give the
    same lines from a cache (a report wraps the same axis labels in every
    figure).
    """
    space = _line_width("a a", prop) - _line_width("aa", prop)
    lines = []
    for para in str(s).split("\n"):
        line, used = "", 0.0
        for word in para.split(" "):
            w = _line_width(word, prop)
            if line and used + space + w > width:
                lines.append(line)
                line, used = word, w
            else:
                line, used = (f"{line} {word}", used + space + w) if line else (word, w)
        lines.append(line)
    return "\n".join(lines)


def _text_of(t):
    """(width, height) [pt] of a Text artist (zero when empty or hidden), rotation ignored."""
    if t is None or not t.get_visible() or not t.get_text():
        return 0.0, 0.0
    return text_size(t.get_text(), t.get_fontproperties())


def _tick_labels(axis):
    """Labels of the major ticks inside the view limits, formatted as the draw will, and their font."""
    lo, hi = sorted(axis.get_view_interval())
    locs = np.asarray(axis.get_major_locator()(), dtype=float)
    tol = 1e-9 * max(abs(lo), abs(hi), 1e-300)
    locs = locs[(locs >= lo - tol) & (locs <= hi + tol)]
    fmt = axis.get_major_formatter()
    labels = fmt.format_ticks(list(locs)) if locs.size else []
    offset = fmt.get_offset() if hasattr(fmt, "get_offset") else ""
    tick = axis.majorTicks[0]          # the prototype tick (the draw reuses it)
    return labels, tick, offset


def _axis_room(axis, which):
    """Room [pt] the decorations of one axis take outside its axes, and the tick labels' overhang.

    Returns ``(depth, overhang, offset_h)``: ``depth`` from the axes edge to
    the outer side of the axis label, ``overhang`` the half width (x axis) or
    half height (y axis) of the tick labels beyond the axes' ends, and
    ``offset_h`` the height of the offset text ("1e-5").
    """
    labels, tick, offset = _tick_labels(axis)
    shown = tick.label1.get_visible() if tick is not None else True
    prop = tick.label1.get_fontproperties()
    sizes = [text_size(s, prop) for s in labels] if shown else []
    pad = tick.get_tick_padding() + tick.get_pad()
    if which == "x":
        depth = pad + max((h for _, h in sizes), default=0.0)
        over = max((w for w, _ in sizes), default=0.0) / 2
    else:
        depth = pad + max((w for w, _ in sizes), default=0.0)
        over = max((h for _, h in sizes), default=0.0) / 2
    lab_h = _text_of(axis.label)[1]
    if lab_h:
        depth += axis.labelpad + lab_h
    off_h = text_size(offset, prop)[1] if offset else 0.0
    return depth, over, off_h


def _title_height(ax):
    from matplotlib import rcParams

    h = max(_text_of(t)[1] for t in (ax.title, ax._left_title, ax._right_title))
    return h + rcParams["axes.titlepad"] if h else 0.0


def _room(ax):
    """(left, right, bottom, top) [pt] an axes needs around it for its own decorations."""
    x_depth, x_over, x_off = _axis_room(ax.xaxis, "x")
    y_depth, y_over, y_off = _axis_room(ax.yaxis, "y")
    top = max(_title_height(ax), y_off + 2.0, y_over)
    return max(y_depth, x_over), x_over, max(x_depth, y_over) + x_off, top


def fit_grid(fig, axes, *, bottom_note=None, passes: int = 2, top_legend=None, right_legend=None,
             extra_top: float = 0.0) -> None:
    """Set ``fig``'s subplot parameters so that the decorations of a grid of axes fit.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure without a layout engine (:func:`phugoid.plotting._common.new_figure`).
    axes : 2-D array of matplotlib.axes.Axes
        The grid made by ``fig.subplots(nrows, ncols, squeeze=False)``; hidden
        axes are ignored.
    bottom_note : matplotlib.text.Text, optional
        A figure text along the bottom edge (it is moved to sit in the margin
        it gets; a long note is broken into lines as wide as the figure).
    passes : int
        Layout passes: the second one re-formats the tick labels for the axes
        size the first one gave (the number of ticks depends on it).
    top_legend : matplotlib.legend.Legend, optional
        A figure legend (``fig.legend``) to sit centred under the suptitle,
        outside the axes (measured by :func:`legend_size`).
    right_legend : matplotlib.legend.Legend, optional
        A figure legend to sit right of the axes, centred on them.
    extra_top : float
        Room [pt] kept above the first row for texts placed there (column
        titles of :mod:`phugoid.plotting.maneuvers`).

    Notes
    -----
    Left margin = the widest left decoration of the first column (tick
    length and pad + widest tick label + labelpad + axis label); gap between
    columns = the right decorations of one column + the left ones of the
    next + ``GAP_PAD``; the same for rows with the x axes and the titles;
    top margin = suptitle + the first row's titles.  All in points, turned
    into fractions of the figure size for ``Figure.subplots_adjust``.
    """
    grid = np.asarray(axes, dtype=object)
    if grid.ndim == 1:
        grid = grid[None, :]
    nrows, ncols = grid.shape
    W, H = (float(v) * 72 for v in fig.get_size_inches())
    sup_h = _text_of(getattr(fig, "_suptitle", None))[1]
    leg_h = legend_size(top_legend)[1] if top_legend is not None else 0.0
    leg_w = legend_size(right_legend)[0] if right_legend is not None else 0.0
    note_h = 0.0
    if bottom_note is not None and bottom_note.get_text():
        # a little narrower than the figure: hinting and pixel snapping make drawn lines up to ~2 % wider
        bottom_note.set_text(wrap_text(bottom_note.get_text(), bottom_note.get_fontproperties(),
                                       0.96 * (W - 2 * EDGE_PAD)))
        bottom_note.set_wrap(False)          # wrapped here, once (matplotlib re-wraps at every draw)
        note_h = _text_of(bottom_note)[1]
    for ax in grid.flat:
        if ax is not None and ax.name == "rectilinear":
            clip_ticks(ax)
    for _ in range(max(1, passes)):
        rooms = np.zeros((nrows, ncols, 4))
        for (i, j), ax in np.ndenumerate(grid):
            if ax is not None and ax.get_visible():
                rooms[i, j] = _room(ax)
        left = EDGE_PAD + rooms[:, 0, 0].max()
        right = EDGE_PAD + rooms[:, -1, 1].max() + (leg_w + GAP_PAD if leg_w else 0.0)
        bottom = EDGE_PAD + rooms[-1, :, 2].max() + (note_h + EDGE_PAD if note_h else 0.0)
        top = (EDGE_PAD + rooms[0, :, 3].max() + (sup_h + EDGE_PAD if sup_h else 0.0)
               + (leg_h + EDGE_PAD if leg_h else 0.0) + extra_top)
        gap_w = max((rooms[:, j - 1, 1].max() + rooms[:, j, 0].max() for j in range(1, ncols)), default=0.0)
        gap_h = max((rooms[i - 1, :, 2].max() + rooms[i, :, 3].max() for i in range(1, nrows)), default=0.0)
        gap_w += GAP_PAD if ncols > 1 else 0.0
        gap_h += GAP_PAD if nrows > 1 else 0.0
        aw = max((W - left - right - (ncols - 1) * gap_w) / ncols, 0.2 * W / ncols)
        ah = max((H - bottom - top - (nrows - 1) * gap_h) / nrows, 0.2 * H / nrows)
        fig.subplots_adjust(left=left / W, right=1 - right / W, bottom=bottom / H, top=1 - top / H,
                            wspace=gap_w / aw, hspace=gap_h / ah)
    if sup_h:
        fig._suptitle.set_y(1 - EDGE_PAD / H)
        fig._suptitle.set_va("top")
    if leg_w:
        right_legend.set_loc("center right")
        right_legend.set_bbox_to_anchor((1 - EDGE_PAD / W, (bottom + (H - top)) / 2 / H), transform=fig.transFigure)
    if leg_h:
        top_legend.set_loc("upper center")
        top_legend.set_bbox_to_anchor((0.5, 1 - (EDGE_PAD + (sup_h + EDGE_PAD if sup_h else 0.0)) / H),
                                      transform=fig.transFigure)
    if note_h:
        bottom_note.set_y(EDGE_PAD / H)
        bottom_note.set_va("bottom")
