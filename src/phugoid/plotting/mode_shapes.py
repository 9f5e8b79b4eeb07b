"""Mode-shape phasor diagrams: the eigenvector of each mode as arrows in the complex plane."""
from __future__ import annotations

import math
import textwrap

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.plotting._common import new_figure
from phugoid.plotting.poles import _PRETTY, _as_table

_SYMBOL = {"u": "u/V0", "V": "V/V0", "w": "w/V0", "v": "v/V0", "alpha": "α", "theta": "θ",
           "gamma": "γ", "beta": "β", "phi": "φ", "psi": "ψ", "q": "q/ωn", "p": "p/ωn", "r": "r/ωn",
           "h": "h/V0", "x": "x/V0"}


def scaled_components(mode, V0: float):
    """Eigenvector components on a common scale, largest magnitude 1.

    Speeds are divided by V0 (dimensionless), rates by omega_n (so that
    ``q/omega_n`` is comparable with ``theta``), angles are kept in radians.

    Returns
    -------
    list of (str, complex)
        ``(label, component)`` per state, phases relative to the largest.
    """
    lam = complex(mode.eigenvalues[0])
    wn = abs(lam) if abs(lam) > 0 else 1.0
    out = []
    for s, v, in zip(mode.states, mode.eigenvector):
        v = complex(v)
        unit_speed = s in ("u", "V", "w", "v")
        if unit_speed or s in ("h", "x"):
            if not (np.isfinite(V0) and V0 > 0):
                continue            # cannot be scaled without an airspeed
            v = v / V0 if unit_speed else v * wn / V0
        elif s in ("q", "p", "r"):
            v = v / wn
        out.append((_SYMBOL.get(s, s), v))
    if not out:
        return out
    big = max(out, key=lambda kv: abs(kv[1]))[1]
    if abs(big) == 0:
        return out
    return [(k, v / big) for k, v in out]


def mode_shape_plot(modes, *, names=None, title: str | None = None, figsize=None, min_fraction: float = 0.0):
    """Phasor diagrams of the oscillatory modes (one polar panel per mode).

    Parameters
    ----------
    modes : ModeTable or LinearModel
        The modes (a LinearModel is passed to :func:`phugoid.find_modes`).
    names : sequence of str, optional
        Modes to draw; every oscillatory mode by default.
    title : str, optional
        Figure title.
    figsize : tuple of float, optional
        Figure size [in].
    min_fraction : float
        Leave out components smaller than this fraction of the largest.

    Returns
    -------
    matplotlib.figure.Figure

    Notes
    -----
    The arrow of each state has the magnitude and phase of its eigenvector
    component (Etkin & Reid, *Dynamics of Flight*, 3rd ed., sec. 6.4, Fig.
    6.4: the phugoid and short-period vector diagrams), after scaling speeds
    by V0 and rates by omega_n so that all components are dimensionless, and
    dividing by the largest.
    """
    table = _as_table(modes)
    V0 = float(getattr(table.model, "V0", float("nan")))
    chosen = [m for m in table.modes if m.oscillatory and m.eigenvector]
    if names is not None:
        want = list(names)
        chosen = [m for m in table.modes if m.name in want and m.eigenvector]
        missing = set(want) - {m.name for m in chosen}
        if missing:
            raise PhugoidError(f"no mode {', '.join(sorted(missing))} with an eigenvector "
                               f"(modes: {', '.join(m.name for m in table.modes)})")
    if not chosen:
        raise PhugoidError("no oscillatory mode to draw")
    n = len(chosen)
    # polar axes with their legends below: constrained layout (drawn twice when saved; not in the report)
    fig = new_figure(figsize=figsize or (max(3.9 * n, 5.6), 4.3), layout="constrained")
    axes = fig.subplots(1, n, subplot_kw={"projection": "polar"}, squeeze=False)[0]
    for ax, mode in zip(axes, chosen):
        comps = [(k, v) for k, v in scaled_components(mode, V0) if abs(v) >= min_fraction]
        placed = []
        for i, (k, v) in enumerate(comps):
            ang, mag = float(np.angle(v)), float(abs(v))
            ax.annotate("", xy=(ang, mag), xytext=(0.0, 0.0),
                        arrowprops=dict(arrowstyle="-|>", color=f"C{i}", lw=1.8, shrinkA=0, shrinkB=0))
            ax.plot([ang], [mag], "o", ms=0.1, color=f"C{i}", label=f"{k}: {mag:.2f} ∠{math.degrees(ang):.0f}°")
            r_lab, a_lab = mag * 1.08 + 0.06, ang
            for a0, r0 in placed:      # keep labels of nearly parallel arrows apart
                if abs(np.angle(np.exp(1j * (a_lab - a0)))) < 0.2 and abs(r_lab - r0) < 0.25:
                    a_lab = a0 - 0.22
            placed.append((a_lab, r_lab))
            ax.text(a_lab, r_lab, k, color=f"C{i}", fontsize=9, ha="center", va="center")
        ax.set_rmax(1.25)
        ax.set_rticks([0.5, 1.0])
        ax.tick_params(labelsize=7)
        head = _PRETTY.get(mode.name, mode.name)
        extra = f"ωn={mode.wn:.3g} rad/s, ζ={mode.zeta:.3g}" if mode.wn is not None else ""
        ax.set_title(f"{head}\n{extra}", fontsize=9)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, frameon=False,
                  handlelength=0)
    text = title if title is not None else "Mode shapes: eigenvector magnitude (scaled, largest = 1) and phase [deg]"
    fig.suptitle(textwrap.fill(text, width=int(fig.get_figwidth() * 11)), fontsize=10)
    return fig
