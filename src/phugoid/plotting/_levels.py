"""Flying-qualities Levels on a chart: light fills of the Level 1, 2 and 3 regions and their labels.

The regions are those of :func:`phugoid.qualities.limits` (MIL-F-8785C):
each Level's band contains the better Levels' bands, so the fills are laid
from Level 3 up (each opaque, so that a point sees the best Level it is
in), and what is worse than Level 3 stays white.  A horizontal strip (one
Level and not a better one) is labelled inside itself with its range, clear
of the boundary lines; the sloping regions of the CAP and dutch-roll charts
are named in a legend instead (:func:`level_handles`).
"""
from __future__ import annotations

import math

__all__ = ["LEVEL_FILL", "LEVEL_TEXT", "strips", "shade_bands", "label_strips", "level_handles"]

#: Fill of each Level's region (Level 1 green, 2 amber, 3 red; light, under the data).
LEVEL_FILL = {1: "#dcefd6", 2: "#fbeccb", 3: "#f8dcdc"}
#: Text colour of each Level's labels (dark shades of the fills).
LEVEL_TEXT = {1: "#2e7d32", 2: "#a86200", 3: "#b71c1c"}


def _minus(pieces, lo, hi):
    out = []
    for a, b in pieces:
        if hi <= a or lo >= b:
            out.append((a, b))
            continue
        if a < lo:
            out.append((a, lo))
        if hi < b:
            out.append((hi, b))
    return out


def strips(bands) -> dict:
    """``{level: [(lo, hi), ...]}``: the intervals of each Level that no better Level covers.

    Parameters
    ----------
    bands : sequence of (level, lo, hi)
        A criterion's limits (:func:`phugoid.qualities.limits`), edges may be infinite.
    """
    out, better = {}, []
    for level, lo, hi in sorted(bands):
        pieces = [(lo, hi)]
        for a, b in better:
            pieces = _minus(pieces, a, b)
        out[level] = [p for p in pieces if p[1] > p[0]]
        better.append((lo, hi))
    return out


def shade_bands(ax, bands, ylim) -> None:
    """Fill each Level's horizontal band inside ``ylim`` (Level 3 first, Level 1 on top), under the data."""
    y0, y1 = ylim
    for level, lo, hi in sorted(bands, reverse=True):
        a, b = max(lo, y0), min(hi, y1)
        if b > a:
            ax.axhspan(a, b, fc=LEVEL_FILL.get(level, "0.95"), ec="none", lw=0, zorder=0.2)


def _range_text(a, b):
    if not math.isfinite(a):
        return f"≤ {b:g}"
    if not math.isfinite(b):
        return f"≥ {a:g}"
    return f"{a:g}–{b:g}"


def label_strips(ax, bands, *, fontsize: float = 7.0) -> None:
    """Label each Level's strips inside themselves, at the right, where the strip is tall enough.

    Call after the axes is placed (:func:`phugoid.plotting._layout.fit_grid`): the label of a strip
    lower than its text (plus 1.5 pt each side) is left out rather than drawn over a boundary line.
    """
    y0, y1 = ax.get_ylim()
    box = ax.get_position()
    h_pt = box.height * float(ax.get_figure(root=True).get_size_inches()[1]) * 72
    if not (y1 > y0 and h_pt > 0):
        return
    need = (fontsize * 1.2 + 3.0) / h_pt * (y1 - y0)
    for level, pieces in strips(bands).items():
        for a, b in pieces:
            lo, hi = max(a, y0), min(b, y1)
            if hi - lo < need:
                continue
            ax.text(0.985, (lo + hi) / 2, f"Level {level} ({_range_text(a, b)})", transform=ax.get_yaxis_transform(),
                    ha="right", va="center", fontsize=fontsize, color=LEVEL_TEXT.get(level, "0.3"), zorder=1)


def level_handles(texts) -> list:
    """Legend handles (filled patches) for ``{level: text}``, Level 1 first."""
    from matplotlib.patches import Patch

    return [Patch(fc=LEVEL_FILL.get(k, "0.95"), ec="0.6", lw=0.5, label=t) for k, t in sorted(texts.items())]
