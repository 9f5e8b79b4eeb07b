"""s-plane pole maps with natural-frequency and damping-ratio grid lines."""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.plotting._common import template_figure
from phugoid.plotting._layout import fit_grid, text_size
from phugoid.linear.model import LinearModel
from phugoid.linear.modes import find_modes

_PRETTY = {"short_period": "short period", "phugoid": "phugoid", "dutch_roll": "Dutch roll",
           "roll": "roll", "spiral": "spiral", "roll_spiral": "roll-spiral"}
_MARKERS = ("x", "o", "s", "^", "D")


def _as_table(obj):
    """A ModeTable from a ModeTable or a LinearModel."""
    if hasattr(obj, "modes") and hasattr(obj, "eigenvalues"):
        return obj

    if isinstance(obj, LinearModel):

        return find_modes(obj)
    raise PhugoidError(f"expected a ModeTable or LinearModel, got {type(obj).__name__}")


def _nice_wn_levels(wmax):
    """Natural frequencies 1-2-5 x 10^k between wmax/10 and wmax [rad/s]."""
    if not (wmax > 0):
        return []
    k0 = math.floor(math.log10(wmax / 10))
    levels = [m * 10 ** k for k in range(k0, k0 + 3) for m in (1, 2, 5)]
    return [v for v in levels if wmax / 10 <= v <= wmax]


def _draw_grid(ax, xlim, ylim, zetas, wns):
    """Constant-zeta rays and constant-omega_n arcs in the left half plane (their labels: :func:`_grid_labels`)."""
    left, top = -min(xlim[0], -1e-12), max(abs(ylim[0]), abs(ylim[1]))
    R = math.hypot(left, top)
    kw = dict(color="0.6", lw=0.6, ls=":", zorder=0)
    for z in zetas:
        th = math.acos(min(max(z, 0.0), 1.0))
        c, s = math.cos(th), math.sin(th)
        ax.plot([-R * c, 0, -R * c], [R * s, 0, -R * s], **kw)
    phi = np.linspace(math.pi / 2, 3 * math.pi / 2, 181)
    for w in wns:
        ax.plot(w * np.cos(phi), w * np.sin(phi), **kw)


class _Frame:
    """Points [pt] from an axes' lower-left corner, for data coordinates of its current view."""

    def __init__(self, ax):
        box = ax.get_position()
        W, H = (float(v) * 72 for v in ax.get_figure(root=True).get_size_inches())
        self.w, self.h = box.width * W, box.height * H
        (self.x0, self.x1), (self.y0, self.y1) = ax.get_xlim(), ax.get_ylim()

    def pt(self, x, y):
        return (x - self.x0) / (self.x1 - self.x0) * self.w, (y - self.y0) / (self.y1 - self.y0) * self.h


def _overlap(a, b, pad=0.0):
    """Area [pt²] two boxes ``(x0, y0, x1, y1)`` share, each grown by ``pad``."""
    return (max(0.0, min(a[2], b[2]) - max(a[0], b[0]) + 2 * pad)
            * max(0.0, min(a[3], b[3]) - max(a[1], b[1]) + 2 * pad))


def _grid_labels(ax, frame, zetas, wns, *, fontsize=7, pad=0.35):
    """Boxes and texts of the grid's labels, not yet drawn: ``[(box [pt], x, y, text, ha, va), ...]``.

    A zeta label sits where its upper ray leaves the view (at the top or the
    left edge, inside the frame), only for rays that reach the view; one
    that would run into a label placed before it (rays close together near
    the origin) is left out.  An omega_n label sits under the real axis at
    its arc; the key to the arcs in the lower right corner.
    """
    from matplotlib.font_manager import FontProperties

    prop = FontProperties(size=fontsize)
    out = []

    def box_at(cx, cy, text):
        w, h = text_size(text, prop)
        return (cx - w / 2 - pad, cy - h / 2 - pad, cx + w / 2 + pad, cy + h / 2 + pad)

    left, top = -frame.x0, frame.y1
    if left > 0 and top > 0:
        for z in zetas:
            th = math.acos(min(max(z, 0.0), 1.0))
            c, s = math.cos(th), math.sin(th)
            text = f"ζ={z:g}"
            w, h = text_size(text, prop)
            reach = min(left / c if c > 1e-12 else math.inf, top / s if s > 1e-12 else math.inf)
            px, py = frame.pt(-reach * c, reach * s)
            if top / s <= left / c if c > 1e-12 else True:     # leaves through the top edge
                cx, cy = min(max(px, w / 2 + 2), frame.w - w / 2 - 2), frame.h - h / 2 - 2
            else:                                              # through the left edge
                cx, cy = w / 2 + 2, min(max(py, h / 2 + 2), frame.h - h / 2 - 2)
            b = box_at(cx, cy, text)
            if any(_overlap(b, o[0], 1.0) > 0 for o in out):
                continue
            out.append((b, cx, cy, text, "center", "center"))
    ax_y = frame.pt(0.0, 0.0)[1]
    for w in wns:
        if -w > frame.x0:
            text = f"{w:g}"
            tw, th_ = text_size(text, prop)
            cx, cy = frame.pt(-w, 0.0)[0], ax_y - 2 - th_ / 2
            b = box_at(cx, cy, text)
            if not any(_overlap(b, o[0], 1.0) > 0 for o in out):
                out.append((b, cx, cy, text, "center", "center"))
    if wns:
        text = "arcs: ωn [rad/s]"
        tw, th_ = text_size(text, prop)
        cx, cy = frame.w - 2 - tw / 2, 2 + th_ / 2
        out.append((box_at(cx, cy, text), cx, cy, text, "center", "center"))
    return out


def _draw_grid_labels(ax, frame, labels, taken, points, *, fontsize=7, marker=6.0):
    """Draw the grid labels that no mode label and no pole marker covers (they matter more)."""
    poles = [frame.pt(p.real, p.imag) for p in points]
    for b, cx, cy, text, ha, va in labels:
        if any(_overlap(b, o) > 0 for o in taken) or any(
                b[0] - marker < qx < b[2] + marker and b[1] - marker < qy < b[3] + marker for qx, qy in poles):
            continue
        x = frame.x0 + cx / frame.w * (frame.x1 - frame.x0)
        y = frame.y0 + cy / frame.h * (frame.y1 - frame.y0)
        ax.text(x, y, text, fontsize=fontsize, color="0.35", ha=ha, va=va, zorder=1,
                bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none"))


def _place_labels(ax, labelled, points, *, frame=None, obstacles=(), soft=(), offset=8.0, marker=6.0, pad=2.5):
    """Put each mode label beside its pole: inside the axes, off the other labels and the poles.

    For each label, in order, the first of eight places around its pole
    (the four corners, up-right first as matplotlib's ``xytext=(8, 8)``,
    then above, below, left and right), then of those places further out,
    then slid inside the axes, whose box stays in the axes, covers no pole
    marker, no label placed before and none of ``obstacles``, and whose
    leader line's extent meets no other label's; failing that, the place
    with the least of these.
    Overlapping a box of ``soft`` (the grid's labels, which then give way)
    costs least.  A label not at the first distance is joined to its pole
    by a thin leader line (the annotation's arrow; removed from the others).
    Positions in points [pt] from the axes' lower-left corner.  Returns the
    boxes placed, each with its leader line's extent.
    """
    frame = frame or _Frame(ax)
    aw, ah = frame.w, frame.h
    poles = [frame.pt(p.real, p.imag) for p in points]
    poles = [(x, y) for x, y in poles if -marker <= x <= aw + marker and -marker <= y <= ah + marker]
    placed, boxes = [], []      # each label's extent with its leader line, and its box
    for ann in labelled:
        px, py = frame.pt(*ann.xy)
        w, h = text_size(ann.get_text(), ann.get_fontproperties())
        w, h = w + 2 * pad, h + 2 * pad
        spots = []
        for d in (offset, 2.5 * offset, 5 * offset, 8 * offset, 12 * offset):
            spots += [(px + d, py + d), (px - d - w, py + d), (px + d, py - d - h), (px - d - w, py - d - h),
                      (px - w / 2, py + d), (px - w / 2, py - d - h), (px - d - w, py - h / 2), (px + d, py - h / 2)]
        spots += [(min(max(cx, 0.0), aw - w), min(max(cy, 0.0), ah - h)) for cx, cy in spots[:8]]
        best, best_cost = None, None
        for k, (cx, cy) in enumerate(spots):
            b = (cx, cy, cx + w, cy + h)
            # with a leader line: the extent from the box to the pole
            full = b if k < 8 else (min(cx, px), min(cy, py), max(b[2], px), max(b[3], py))
            outside = max(0.0, -cx) + max(0.0, -cy) + max(0.0, b[2] - aw) + max(0.0, b[3] - ah)
            covered = sum(1 for qx, qy in poles
                          if b[0] - marker < qx < b[2] + marker and b[1] - marker < qy < b[3] + marker)
            hard = sum(_overlap(b, o, 1.0) for o in (*boxes, *obstacles))
            # a leader's extent over another label's (poles close together: both point into one spot)
            lead = sum(_overlap(full, o, 1.0) for o in placed)
            cost = (outside > 0.5, covered > 0, hard > 0, lead > 0, sum(_overlap(b, o) > 0 for o in soft), hard,
                    outside, k)
            if best_cost is None or cost < best_cost:
                best, best_full, best_cost = b, full, cost
            if cost[:5] == (False, False, False, False, 0):
                break
        placed.append(best_full)
        boxes.append(best)
        ann.set_ha("left")
        ann.set_va("bottom")
        ann.xyann = (best[0] + pad - px, best[1] + pad - py)
        if best_cost[-1] < 8:            # beside its pole: no leader line
            ann.arrowprops = None
            ann.arrow_patch = None
    return placed


def _mode_label(mode):
    name = _PRETTY.get(mode.name, mode.name.replace("_", " "))
    if mode.wn is not None and mode.zeta is not None:
        return f"{name}\nωn={mode.wn:.3g} rad/s, ζ={mode.zeta:.3g}"
    lam = complex(mode.eigenvalues[0]).real
    return f"{name}\nλ={lam:.3g} 1/s"


def pole_map_plot(modes, *, labels=None, zetas=(0.1, 0.2, 0.4, 0.7, 0.9), wns=None,
                  zoom: str | None = "auto", annotate: str = "first", title: str | None = None,
                  figsize=None):
    """Poles in the s-plane, labelled by mode, with omega_n and zeta grid lines.

    Parameters
    ----------
    modes : ModeTable or LinearModel, or a sequence of them
        The poles; several sets are drawn with different markers (e.g. the
        4th-order model and its 2nd-order approximations).
    labels : sequence of str, optional
        Legend entry per set; the model names by default.
    zetas : sequence of float
        Damping ratios of the grid rays [-].
    wns : sequence of float, optional
        Natural frequencies of the grid arcs [rad/s]; chosen from the poles
        by default.
    zoom : {"auto", None} or str
        ``"auto"`` adds a second panel around the slowest mode when the
        modes differ in frequency by more than 8x (the phugoid would sit on
        the origin at the short-period scale); a mode name zooms on that mode.
    annotate : {"first", "all"}
        Label the modes of the first pole set only (an exact model against
        its approximations) or of every set (longitudinal and lateral).
    title : str, optional
        Figure title.
    figsize : tuple of float, optional
        Figure size [in].

    Returns
    -------
    matplotlib.figure.Figure

    Notes
    -----
    For a pole ``s = -zeta omega_n +/- j omega_n sqrt(1 - zeta^2)`` the
    constant-zeta loci are rays at ``arccos(zeta)`` from the negative real
    axis and the constant-omega_n loci are circles about the origin.
    """
    if annotate not in ("first", "all"):
        raise PhugoidError(f"annotate must be 'first' or 'all', got {annotate!r}")
    sets = list(modes) if isinstance(modes, (list, tuple)) else [modes]
    tables = [_as_table(m) for m in sets]
    if labels is None:
        labels = [getattr(tb.model, "name", "") or f"model {i + 1}" for i, tb in enumerate(tables)]
    labels = list(labels)
    if len(labels) != len(tables):
        raise PhugoidError(f"got {len(labels)} labels for {len(tables)} pole sets")
    allp = np.concatenate([np.asarray(tb.eigenvalues, dtype=complex) for tb in tables])
    if allp.size == 0:
        raise PhugoidError("no poles to plot")

    # which mode (if any) deserves a zoomed panel
    focus = None
    named = [m for tb in tables for m in tb.modes]
    if zoom == "auto":
        # the slowest oscillatory mode (the phugoid) sits on the origin at the
        # scale of the fastest pole: give it its own panel
        osc = [m for m in named if m.oscillatory and abs(complex(m.eigenvalues[0])) > 0]
        if osc:
            slow = min(osc, key=lambda m: abs(complex(m.eigenvalues[0])))
            if np.max(np.abs(allp)) > 8 * abs(complex(slow.eigenvalues[0])):
                focus = slow
    elif zoom:
        focus = next((m for m in named if m.name == zoom), None)
        if focus is None:
            raise PhugoidError(f"no mode '{zoom}' to zoom on (modes: {', '.join(m.name for m in named)})")
    r_zoom = 3 * abs(complex(focus.eigenvalues[0])) if focus is not None else 0.0

    ncols = 2 if focus is not None else 1
    fig, axes = template_figure("pole_map_plot", figsize=figsize or (5.2 * ncols, 4.4), ncols=ncols)
    axes = axes[0]

    def extent(points):
        re = np.real(points)
        im = np.imag(points)
        span = max(np.max(np.abs(re)), np.max(np.abs(im)), 1e-6)
        x0 = min(np.min(re), 0.0) - 0.15 * span
        x1 = max(np.max(re), 0.0) + 0.15 * span
        y = max(np.max(np.abs(im)), 0.3 * span) * 1.25
        return (x0, x1), (-y, y)

    panels = [(axes[0], allp, "all modes")]
    if focus is not None:
        fl = complex(focus.eigenvalues[0])
        near = allp[np.abs(allp) <= r_zoom]
        panels.append((axes[1], near if near.size else np.array([fl]),
                       f"zoom: {_PRETTY.get(focus.name, focus.name)}"))

    labelled = []
    rmaxes = []         # radius of each panel's view [rad/s]: the omega_n levels of its arcs
    for k_panel, (ax, pts, sub) in enumerate(panels):
        xlim, ylim = extent(pts)
        rmax = math.hypot(min(xlim[0], 0.0), ylim[1])
        rmaxes.append(rmax)
        _draw_grid(ax, xlim, ylim, zetas, wns if wns is not None else _nice_wn_levels(rmax))
        ax.axhline(0, color="0.3", lw=0.8)
        ax.axvline(0, color="0.3", lw=0.8)
        for i, (tb, lab) in enumerate(zip(tables, labels)):
            p = np.asarray(tb.eigenvalues, dtype=complex)
            ax.plot(p.real, p.imag, _MARKERS[i % len(_MARKERS)], color=f"C{i}", ms=8 if i == 0 else 7,
                    mew=2 if i == 0 else 1.3, mfc="none" if i else f"C{i}", label=lab, zorder=3)
            if i == 0 or annotate == "all":
                for m in tb.modes:
                    lam = complex(m.eigenvalues[0])
                    lam = complex(lam.real, abs(lam.imag))
                    if not (xlim[0] <= lam.real <= xlim[1] and ylim[0] <= lam.imag <= ylim[1]):
                        continue
                    if k_panel == 0 and focus is not None and abs(lam) <= r_zoom:
                        continue        # labelled in the zoom panel
                    labelled.append((ax, ax.annotate(
                        _mode_label(m), (lam.real, lam.imag), xytext=(8, 8), textcoords="offset points",
                        fontsize=8, bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.7", alpha=0.9),
                        arrowprops=dict(arrowstyle="-", color="0.55", lw=0.6, shrinkA=0, shrinkB=4), zorder=4)))
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_xlabel("Real part σ [1/s]")
        ax.set_ylabel("Imaginary part ω [rad/s]")
        ax.set_title(sub, fontsize=10)
    fig.suptitle(title if title is not None else "Poles in the s-plane", fontsize=11)
    legend = None
    if len(tables) > 1:        # under the title, off the poles
        legend = fig.legend(*axes[0].get_legend_handles_labels(), fontsize=8, ncols=len(tables), frameon=False,
                            borderaxespad=0.0)
    fit_grid(fig, axes, top_legend=legend)
    for (ax, _, _), rmax in zip(panels, rmaxes):
        frame = _Frame(ax)
        grid = _grid_labels(ax, frame, zetas, wns if wns is not None else _nice_wn_levels(rmax))
        taken = _place_labels(ax, [a for x, a in labelled if x is ax], allp, frame=frame, soft=[g[0] for g in grid])
        _draw_grid_labels(ax, frame, grid, taken, allp)
    return fig
