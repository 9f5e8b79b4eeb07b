"""Monte Carlo charts: mode-parameter histograms with the MIL-F-8785C Level boundaries, a tornado
chart of the drivers (first-order Sobol indices) and verdict-probability maps over the envelope.

The boundaries come from :func:`phugoid.qualities.limits` (the data file of the specification).
matplotlib is imported only when a function here is called.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.envelope.uncertainty_result import DRIVER_QUANTITY
from phugoid.errors import PhugoidError
from phugoid.plotting._common import new_figure
from phugoid.qualities import limits
from phugoid.units import FT

__all__ = ["uncertainty_plot", "probability_map"]

_PRETTY = {"short_period": "Short period", "phugoid": "Phugoid", "dutch_roll": "Dutch roll", "roll": "Roll mode",
           "spiral": "Spiral"}
_SYMBOL = {"wn": ("ω_n", "rad/s"), "zeta": ("ζ", "-"), "tau": ("τ_R", "s"), "sigma": ("Re λ", "1/s")}
_LEVEL_COLOURS = {1: "tab:green", 2: "tab:orange", 3: "tab:red"}
#: histogram panels per mode: (quantity, qualities mode, criterion whose bands are drawn)
_PANELS = {"short_period": (("wn", "short_period", "omega_n"), ("zeta", "short_period", "zeta")),
           "phugoid": (("wn", None, None), ("zeta", "phugoid", "zeta")),
           "dutch_roll": (("wn", "dutch_roll", "omega_n"), ("zeta", "dutch_roll", "zeta")),
           "roll": (("tau", "roll_mode", "tau"),),
           "spiral": (("sigma", "spiral", "t_double"),)}


def _bands(result, qmode, criterion):
    if qmode is None or not (result.aircraft_class and result.category):
        return ()
    try:
        return limits(qmode, aircraft_class=result.aircraft_class, category=result.category).get(criterion, ())
    except PhugoidError:
        return ()


def _edges(bands, quantity):
    """(value, Level) of the finite boundaries; a spiral T2 minimum is drawn as Re lambda = ln 2/T2."""
    out = []
    for lv, lo, hi in bands:
        for e in (lo, hi):
            if e is not None and math.isfinite(e):
                out.append((math.log(2.0) / e if quantity == "sigma" else e, lv))
    return out


def uncertainty_plot(result, *, top: int = 8, bins: int = 60):
    """Histograms of each mode's quantities with the Level boundaries, and a tornado chart per mode.

    Parameters
    ----------
    result : UncertaintyResult
    top : int
        Parameters shown in each tornado chart (largest first-order Sobol index).
    bins : int
        Histogram bins.

    Returns
    -------
    matplotlib.figure.Figure
        One row per mode present: its histograms (omega_n [rad/s], zeta [-]; tau_R [s] for the
        roll mode; Re lambda [1/s] for the spiral, whose T2 limits are drawn as ln 2/T2), each
        with the MIL-F-8785C boundaries as vertical lines coloured by Level, and the tornado chart
        of the quantity the drivers are ranked by, with its 95 % interval.
    """
    modes = result.modes()
    if not modes:
        raise PhugoidError("no mode is present in any sample: nothing to plot")
    fig = new_figure(figsize=(13.0, 2.6 * len(modes) + 0.6), layout="constrained")
    axes = fig.subplots(len(modes), 3, squeeze=False)
    for r, mode in enumerate(modes):
        panels = _PANELS[mode]
        for c in range(2):
            ax = axes[r, c]
            if c >= len(panels):
                ax.set_visible(False)
                continue
            q, qmode, crit = panels[c]
            v = result.quantity(mode, q)
            v = v[np.isfinite(v)]
            if v.size == 0:
                ax.set_visible(False)
                continue
            ax.hist(v, bins=bins, color="0.55", edgecolor="none")
            lo, hi = np.quantile(v, [0.0, 1.0])
            span = max(hi - lo, 1e-12)
            shown = set()
            for e, lv in _edges(_bands(result, qmode, crit), q):
                if lo - 0.5 * span <= e <= hi + 0.5 * span:
                    ax.axvline(e, color=_LEVEL_COLOURS.get(lv, "k"), ls="--", lw=1.2,
                               label=None if lv in shown else f"Level {lv} boundary")
                    shown.add(lv)
            sym, unit = _SYMBOL[q]
            ax.set_xlabel(f"{sym} [{unit}]")
            ax.set_ylabel("samples")
            ax.set_title(f"{_PRETTY[mode]}: {sym}", fontsize=10)
            if shown:
                ax.legend(fontsize=7, loc="best")
        ax = axes[r, 2]
        rows = [x for x in result.sobol(mode) if math.isfinite(x[1])][:top]
        names = [p for p, *_ in rows][::-1]
        s1 = np.array([s for _, s, _, _ in rows][::-1])
        lo = np.array([l for _, _, l, _ in rows][::-1])
        hi = np.array([h for _, _, _, h in rows][::-1])
        y = np.arange(len(names))
        ax.barh(y, s1, color="tab:blue")
        err = np.vstack([np.clip(s1 - lo, 0, None), np.clip(hi - s1, 0, None)])
        if np.all(np.isfinite(err)):
            ax.errorbar(s1, y, xerr=err, fmt="none", ecolor="k", lw=0.8, capsize=2)
        ax.set_yticks(y, names, fontsize=8)
        ax.set_xlim(0, max(1.0, float(np.nanmax(hi)) if hi.size else 1.0))
        q = DRIVER_QUANTITY[mode]
        ax.set_xlabel(f"first-order Sobol index of {_SYMBOL[q][0]} [-]")
        ax.set_title(f"{_PRETTY[mode]}: drivers", fontsize=10)
    fig.suptitle(f"{result.aircraft}/{result.condition}: {result.samples} samples", fontsize=11)
    return fig


def probability_map(envelope, mode: str, criterion: str = "overall", *, level: int = 1):
    """P(Level ``level``) of a criterion over the Mach-altitude grid, a filled contour map.

    Parameters
    ----------
    envelope : UncertaintyEnvelope
    mode : str
        ``short_period``, ``phugoid``, ``dutch_roll``, ``roll_mode`` or ``spiral``.
    criterion : str
        A criterion of the mode, or ``"overall"`` (its worst).
    level : int

    Returns
    -------
    matplotlib.figure.Figure
        Mach [-] across, altitude [ft] up, probability [-] from 0 to 1.
    """
    P = envelope.probability(mode, criterion, level)
    fig = new_figure(figsize=(6.4, 4.6), layout="constrained")
    ax = fig.subplots()
    M, H = envelope.mach, envelope.altitude / FT
    if M.size > 1 and H.size > 1:
        cs = ax.contourf(M, H, P.T, levels=np.linspace(0.0, 1.0, 11), cmap="RdYlGn", vmin=0, vmax=1)
    else:
        cs = ax.scatter(np.repeat(M, H.size), np.tile(H, M.size), c=P.ravel(), cmap="RdYlGn", vmin=0, vmax=1, s=80)
    fig.colorbar(cs, ax=ax, label=f"P(Level {level}) [-]")
    ax.set_xlabel("Mach number [-]")
    ax.set_ylabel("altitude [ft]")
    ax.set_title(f"{envelope.aircraft}: P(Level {level}), {mode.replace('_', ' ')} {criterion} "
                 f"({envelope.samples} samples)", fontsize=10)
    return fig
