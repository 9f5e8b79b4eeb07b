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
    """Constant-zeta rays and constant-omega_n arcs in the left half plane."""
    left, top = -min(xlim[0], -1e-12), max(abs(ylim[0]), abs(ylim[1]))
    R = math.hypot(left, top)
    kw = dict(color="0.6", lw=0.6, ls=":", zorder=0)
    for z in zetas:
        th = math.acos(min(max(z, 0.0), 1.0))
        c, s = math.cos(th), math.sin(th)
        for sgn in (1, -1):
            ax.plot([0, -R * c], [0, sgn * R * s], **kw)
        # label on the upper ray, just inside the frame
        reach = min(left / c if c > 1e-12 else np.inf, ylim[1] / s if s > 1e-12 else np.inf)
        if np.isfinite(reach):
            ax.text(-0.93 * reach * c, 0.93 * reach * s, f"ζ={z:g}", fontsize=7, color="0.35",
                    ha="center", va="center", bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none"))
    phi = np.linspace(math.pi / 2, 3 * math.pi / 2, 181)
    for w in wns:
        ax.plot(w * np.cos(phi), w * np.sin(phi), **kw)
        if -w > xlim[0]:
            ax.text(-w, -0.04 * top, f"{w:g}", fontsize=7, color="0.35", ha="center", va="top")
    if wns:
        ax.text(0.99, 0.01, "arcs: ωn [rad/s]", transform=ax.transAxes, fontsize=7, color="0.35",
                ha="right", va="bottom")


def _place_labels(ax, labelled, points, *, offset=8.0, marker=6.0, pad=2.5):
    """Put each mode label beside its pole: inside the axes, off the other labels and poles.

    For each label, in order, the first of the four corners around its pole
    (up-right first, as matplotlib's ``xytext=(8, 8)``; then up-left,
    down-right, down-left; then those corners slid inside the axes) whose
    box stays in the axes, overlaps no label placed before and covers no
    pole marker; failing that, the candidate with the least overlap.
    Positions in points [pt] from the axes' lower-left corner.
    """
    box = ax.get_position()
    W, H = (float(v) * 72 for v in ax.get_figure(root=True).get_size_inches())
    aw, ah = box.width * W, box.height * H
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()

    def to_pt(x, y):
        return (x - x0) / (x1 - x0) * aw, (y - y0) / (y1 - y0) * ah

    poles = [to_pt(p.real, p.imag) for p in points]
    placed = []

    def overlap(a, b):
        return max(0.0, min(a[2], b[2]) - max(a[0], b[0])) * max(0.0, min(a[3], b[3]) - max(a[1], b[1]))

    for ann in labelled:
        px, py = to_pt(*ann.xy)
        w, h = text_size(ann.get_text(), ann.get_fontproperties())
        w, h = w + 2 * pad, h + 2 * pad
        corners = [(px + offset, py + offset), (px - offset - w, py + offset),
                   (px + offset, py - offset - h), (px - offset - w, py - offset - h)]
        slid = [(min(max(cx, 0.0), aw - w), min(max(cy, 0.0), ah - h)) for cx, cy in corners]
        best, best_cost = None, None
        for k, (cx, cy) in enumerate(corners + slid):
            b = (cx, cy, cx + w, cy + h)
            outside = max(0.0, -cx) + max(0.0, -cy) + max(0.0, b[2] - aw) + max(0.0, b[3] - ah)
            covered = sum(1 for qx, qy in poles
                          if b[0] - marker < qx < b[2] + marker and b[1] - marker < qy < b[3] + marker)
            cost = (outside > 0.5, covered > 0, sum(overlap(b, o) for o in placed), outside, k)
            if best_cost is None or cost < best_cost:
                best, best_cost = b, cost
            if cost[:3] == (False, False, 0):
                break
        placed.append(best)
        ann.set_ha("left")
        ann.set_va("bottom")
        ann.xyann = (best[0] + pad - px, best[1] + pad - py)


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
    for k_panel, (ax, pts, sub) in enumerate(panels):
        xlim, ylim = extent(pts)
        rmax = math.hypot(min(xlim[0], 0.0), ylim[1])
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
                        fontsize=8, bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.7", alpha=0.9))))
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_xlabel("Real part σ [1/s]")
        ax.set_ylabel("Imaginary part ω [rad/s]")
        ax.set_title(sub, fontsize=10)
    if len(tables) > 1:
        axes[0].legend(fontsize=8, loc="lower left")
    fig.suptitle(title if title is not None else "Poles in the s-plane", fontsize=11)
    fit_grid(fig, axes)
    for ax, pts, _ in panels:
        _place_labels(ax, [a for x, a in labelled if x is ax], allp)
    return fig
