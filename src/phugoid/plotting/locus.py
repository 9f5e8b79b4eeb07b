"""Root-locus figure: closed-loop poles against a feedback gain, gains labelled along the branches."""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.plotting._common import new_figure
from phugoid.plotting._layout import fit_grid
from phugoid.plotting.poles import _PRETTY, _draw_grid, _draw_grid_labels, _Frame, _grid_labels, _nice_wn_levels


def locus_plot(locus, *, zetas=(0.1, 0.2, 0.4, 0.7, 0.9), n_labels: int = 4, title=None, figsize=(7.0, 5.6)):
    """Branches of a :class:`phugoid.linear.feedback.RootLocus` in the s-plane.

    Open-loop poles (crosses) carry their mode names, zeros are circles, the
    last gain's poles are squares; each branch is labelled with the gain at
    ``n_labels`` points; constant-zeta rays and omega_n arcs as in the pole map.

    Parameters
    ----------
    locus : RootLocus
    zetas : sequence of float
        Damping ratios of the grid rays [-].
    n_labels : int
        Gain labels per branch.
    title : str, optional
    figsize : tuple of float
        Figure size [in].

    Returns
    -------
    matplotlib.figure.Figure
    """
    R = np.asarray(locus.roots)
    if R.size == 0:
        raise PhugoidError("the locus has no roots to plot")
    pts = np.concatenate([R.ravel(), locus.open_loop, locus.zeros])
    pts = pts[np.isfinite(pts)]
    span = max(float(np.max(np.abs(pts.real))), float(np.max(np.abs(pts.imag))), 1e-6)
    # the scale of the poles, not of a far zero
    core = np.concatenate([R.ravel(), locus.open_loop])
    s2 = max(float(np.max(np.abs(core.real))), float(np.max(np.abs(core.imag))), 1e-6)
    span = min(span, 2.0 * s2)
    x0 = min(float(np.min(core.real)), 0.0) - 0.15 * span
    x1 = max(float(np.max(core.real)), 0.0) + 0.15 * span
    y = max(float(np.max(np.abs(core.imag))), 0.3 * span) * 1.2
    fig = new_figure(figsize=figsize)
    ax = fig.subplots(1, 1)
    wns = _nice_wn_levels(math.hypot(min(x0, 0.0), y))
    _draw_grid(ax, (x0, x1), (-y, y), zetas, wns)
    ax.axhline(0, color="0.3", lw=0.8)
    ax.axvline(0, color="0.3", lw=0.8)
    G = R.shape[0]
    marks = np.unique(np.linspace(0, G - 1, max(2, n_labels + 1)).round().astype(int))[1:]
    for i in range(R.shape[1]):
        br = R[:, i]
        ax.plot(br.real, br.imag, "-", color=f"C{i % 10}", lw=1.3)
        ax.plot(br.real[-1], br.imag[-1], "s", color=f"C{i % 10}", ms=5)
        if br.imag[0] < -1e-9 or np.max(np.abs(br - br[0])) < 0.03 * s2:
            continue        # label the upper branch of a pair once; skip branches that barely move
        for k in marks:
            ax.annotate(f"{locus.gains[k]:.3g}", (br.real[k], br.imag[k]), xytext=(3, 3),
                        textcoords="offset points", fontsize=7, color=f"C{i % 10}")
    ax.plot(locus.open_loop.real, locus.open_loop.imag, "x", color="k", ms=8, mew=2, label="open loop (K = 0)")
    if locus.zeros.size:
        z = locus.zeros
        ax.plot(z.real, z.imag, "o", mfc="none", mec="k", ms=7, label="zeros")
    done = set()
    for p, name in zip(locus.open_loop, locus.labels):
        if not name or name in done or p.imag < -1e-12:
            continue
        done.add(name)
        ax.annotate(_PRETTY.get(name, name.replace("_", " ")), (p.real, p.imag), xytext=(6, -12),
                    textcoords="offset points", fontsize=8,
                    bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.7", alpha=0.9))
    ax.set_xlim(x0, x1)
    ax.set_ylim(-y, y)
    ax.set_xlabel("Real part σ [1/s]")
    ax.set_ylabel("Imaginary part ω [rad/s]")
    ax.plot([], [], "s", color="0.3", ms=5, label=f"K = {locus.gains[-1]:.3g}")
    ax.legend(fontsize=8, loc="lower left")
    law = f"{locus.input} = v + K·{locus.output}" + (f", washout {locus.washout_s:g} s" if locus.washout_s else "")
    fig.suptitle(title if title is not None else f"Root locus: {law}", fontsize=11)
    ax.set_title(f"K from {locus.gains[0]:.3g} to {locus.gains[-1]:.3g}; labels: K along the branches", fontsize=9)
    fit_grid(fig, [[ax]])
    frame = _Frame(ax)        # the grid's labels at the panel's edges, off the open-loop poles
    _draw_grid_labels(ax, frame, _grid_labels(ax, frame, zetas, wns), [], locus.open_loop)
    return fig
