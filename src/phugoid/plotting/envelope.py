"""Envelope charts: a mode's frequency and damping against Mach, one line per altitude.

Like the XV-5A report's Figures 3.32 (short period) and 3.34 (phugoid), with
the MIL-F-8785C boundaries of :func:`phugoid.qualities.limits` drawn on the
same axes.  matplotlib is imported only when a function here is called.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.units import FT
from phugoid.plotting._common import template_figure
from phugoid.plotting._layout import fit_grid
from phugoid.plotting._levels import LEVEL_FILL, label_strips, level_handles, shade_bands
from phugoid.qualities import limits

__all__ = ["envelope_plot", "cap_chart", "dutch_roll_chart", "ENVELOPE_MODES"]

_PRETTY = {"short_period": "Short period", "phugoid": "Phugoid", "dutch_roll": "Dutch roll",
           "roll": "Roll mode", "spiral": "Spiral"}

#: Modes :func:`envelope_plot` can draw.
ENVELOPE_MODES = tuple(_PRETTY)

_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")

_LEVEL_STYLE = {1: dict(color="tab:green", ls="--", lw=1.0), 2: dict(color="tab:orange", ls="-.", lw=1.0),
                3: dict(color="tab:red", ls=":", lw=1.0)}


def _alt_label(result, h):
    if result.units == "imperial":
        return "S.L." if h == 0 else f"{h / FT:,.0f} ft"
    return "S.L." if h == 0 else f"{h:,.0f} m"


def _finite_band(lo, hi, data_lo, data_hi):
    """Band edges clipped to a range a little wider than the data."""
    span = max(data_hi - data_lo, abs(data_hi) * 0.2, 1e-6)
    return max(lo, data_lo - span), min(hi, data_hi + span)


def _draw_levels(ax, bands):
    """Horizontal Level boundaries of a criterion (finite edges only; the strips between them are
    labelled by :func:`phugoid.plotting._levels.label_strips`)."""
    drawn = set()
    for level, lo, hi in bands:
        for edge in (lo, hi):
            if edge is None or not math.isfinite(edge):
                continue
            key = (level, round(edge, 12))
            if key in drawn:
                continue
            drawn.add(key)
            ax.axhline(edge, **_LEVEL_STYLE.get(level, _LEVEL_STYLE[3]), zorder=1)


#: The criterion of :func:`phugoid.qualities.limits` each panel's metric is judged by.
_CRITERION = {"wn": "omega_n", "zeta": "zeta", "zw": "zeta_omega_n", "tau": "tau", "t2": "t_double"}


def _metric(mg, name):
    return {"wn": mg.wn, "zeta": mg.zeta, "zw": mg.zeta * mg.wn, "tau": mg.tau_s,
            "t2": mg.t_double_s}[name]


def envelope_plot(results, mode: str = "short_period", *, aircraft_class: str | None = None,
                  category: str | None = None, weight_index: int = 0, dxcg_index: int = 0,
                  cap_form: str = "8785C", title: str | None = None, figsize=None):
    """Frequency and damping of one mode against Mach, per altitude, with MIL-F-8785C boundaries.

    Parameters
    ----------
    results : SweepResult or sequence of SweepResult
        Sweeps (:func:`phugoid.envelope.sweep.sweep`); several are drawn on the same
        axes (e.g. one sweep around each tabulated condition).
    mode : {"short_period", "phugoid", "dutch_roll", "roll", "spiral"}
        The mode.
    aircraft_class, category : str, optional
        MIL-F-8785C class and flight-phase category; from the sweep's
        aircraft by default.  Without them no boundaries are drawn.
    weight_index, dxcg_index : int
        Which weight and c.g. of the grid to draw.
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion.
    title : str, optional
        Figure title.
    figsize : tuple of float, optional
        Figure size [in].

    Returns
    -------
    matplotlib.figure.Figure

    Notes
    -----
    Panels: short period omega_n [rad/s] and zeta; phugoid omega_n and zeta;
    dutch roll omega_n, zeta and zeta omega_n [rad/s]; roll-mode time
    constant [s]; spiral time to double [s].  The short-period frequency
    boundaries are lines of constant CAP = omega_n^2/(n/alpha)
    (MIL-F-8785C 3.2.2.1.1), so they are drawn per altitude as
    omega_n = sqrt(CAP n/alpha(M, h)) in the altitude's colour; the other
    boundaries are the horizontal Level limits of
    :func:`phugoid.qualities.limits`.  A line is dashed where the sweep's
    derivatives are extrapolated beyond the tabulated conditions; circles mark
    the tabulated conditions (interpolated sweeps) or the condition whose
    derivatives are held.  Points where the mode does not exist (a phugoid
    split into real roots) are left as gaps and marked ``x`` on the Mach axis.
    The Level regions are shaded (Level 1 green, 2 amber, 3 red) and each strip
    is labelled inside itself with its range.  One legend, under the title
    (the colours are the same in every panel).
    """

    if mode not in _PRETTY:
        raise PhugoidError(f"unknown mode '{mode}' for an envelope chart; expected one of "
                           f"{', '.join(_PRETTY)}")
    res_list = list(results) if isinstance(results, (list, tuple)) else [results]
    if not res_list:
        raise PhugoidError("no sweep to plot")
    first = res_list[0]
    cls = aircraft_class or first.aircraft_class
    cat = category or first.category
    panels = {"short_period": [("wn", "Natural frequency ωn [rad/s]"), ("zeta", "Damping ratio ζ [-]")],
              "phugoid": [("wn", "Natural frequency ωn [rad/s]"), ("zeta", "Damping ratio ζ [-]")],
              "dutch_roll": [("wn", "Natural frequency ωn [rad/s]"), ("zeta", "Damping ratio ζ [-]"),
                             ("zw", "ζ ωn [rad/s]")],
              "roll": [("tau", "Roll-mode time constant τR [s]")],
              "spiral": [("t2", "Spiral time to double T2 [s]")]}[mode]
    qmode = "roll_mode" if mode == "roll" else mode
    bands = {}
    if cls and cat:
        try:
            bands = limits(qmode, aircraft_class=cls, category=cat, cap_form=cap_form)
        except PhugoidError:
            bands = {}
    fig, axes = template_figure("envelope_plot", figsize=figsize or (max(5.0 * len(panels), 7.0), 4.3),
                                ncols=len(panels))
    axes = axes[0]
    mach_all = np.concatenate([r.mach for r in res_list])
    xlim = (float(np.min(mach_all)), float(np.max(mach_all)))
    if xlim[0] == xlim[1]:
        xlim = (xlim[0] * 0.9, xlim[1] * 1.1)
    any_extrap = False
    missing_any = False
    color_k = 0
    for r in res_list:
        mg = r.mode(mode)
        hold = r.method == "hold"
        for j, h in enumerate(r.altitude):
            color = f"C{color_k % 10}"
            color_k += 1
            lab = _alt_label(r, h)
            if len(res_list) > 1 and hold:
                lab = f"{r.data.conditions[0]}, {lab}"
            ex = r.extrapolated[:, j, weight_index, dxcg_index]
            for ax, (key, ylabel) in zip(axes, panels):
                y = _metric(mg, key)[:, j, weight_index, dxcg_index]
                if hold:
                    ax.plot(r.mach, y, "-", color=color, lw=1.5, label=lab)
                else:
                    solid = np.where(ex, np.nan, y)
                    ax.plot(r.mach, y, "--", color=color, lw=1.0)
                    ax.plot(r.mach, solid, "-", color=color, lw=1.8, label=lab)
                    any_extrap |= bool(np.any(ex & np.isfinite(y)))
                miss = ~np.isfinite(y)
                if np.any(miss):
                    missing_any = True
                    ax.plot(r.mach[miss], np.zeros(int(miss.sum())), "x", color=color, ms=5, clip_on=False,
                            transform=ax.get_xaxis_transform())
                if key == "wn" and mode == "short_period" and "cap" in bands:
                    # Level-1 lower CAP limit at this altitude: omega_n = sqrt(CAP_min n/alpha)
                    na = r.n_alpha[:, j, weight_index, dxcg_index]
                    cap_lo = bands["cap"][0][1]
                    if math.isfinite(cap_lo) and cap_lo > 0:
                        ax.plot(r.mach, np.sqrt(cap_lo * na), color=color, ls=":", lw=1.2, alpha=0.9)
            # tabulated or held conditions
            nodes_m = r.data.mach_nodes
            at_node_h = np.any(np.isclose(h, r.data.altitude_nodes, rtol=1e-9, atol=1e-6))
            if at_node_h:
                for mn in nodes_m:
                    k = np.flatnonzero(np.isclose(r.mach, mn, rtol=1e-9))
                    if k.size:
                        for ax, (key, _) in zip(axes, panels):
                            y = _metric(mg, key)[k, j, weight_index, dxcg_index]
                            ax.plot(r.mach[k], y, "o", color=color, ms=5, mfc="white", zorder=4)
    for ax, (key, ylabel) in zip(axes, panels):
        ax.set_xlabel("Mach number M [-]")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.35)
        ax.set_xlim(*xlim)
        ys = np.concatenate([_metric(r.mode(mode), key)[..., weight_index, dxcg_index].ravel()
                             for r in res_list])
        ys = ys[np.isfinite(ys)]
        crit = _CRITERION[key]
        if ys.size:
            lo, hi = float(np.min(ys)), float(np.max(ys))
            pad = 0.15 * max(hi - lo, abs(hi) * 0.1, 1e-3)
            ymin, ymax = lo - pad, hi + pad
            if crit in bands:
                # every Level-1 line, and the other Levels' lines near the data
                for level, blo, bhi in bands[crit]:
                    for edge in (blo, bhi):
                        if math.isfinite(edge) and (level == 1 or (ymin - 3 * pad) <= edge <= (ymax + 3 * pad)):
                            ymin, ymax = min(ymin, edge - pad), max(ymax, edge + pad)
            if key in ("wn", "tau", "t2") or (key == "zeta" and lo >= 0):
                ymin = max(ymin, 0.0) if lo >= 0 else ymin
            ax.set_ylim(ymin, ymax)
        if crit in bands:
            _draw_levels(ax, bands[crit])
            ylim = ax.get_ylim()          # with the lines (a panel without data is scaled by them)
            shade_bands(ax, bands[crit], ylim)
            ax.set_ylim(*ylim)
    # one legend, under the title (the colours are the same in every panel)
    handles, labs = axes[0].get_legend_handles_labels()
    legend = fig.legend(handles, labs, fontsize=7, ncols=min(len(labs), 6) or 1, frameon=False, borderaxespad=0.0,
                        title="altitude" if len(res_list) == 1 else None, title_fontsize=7)
    notes = []
    if cls and cat:
        notes.append(f"MIL-F-8785C class {cls}, category {cat}")
        if mode == "short_period" and "cap" in bands:
            cap_lo = bands["cap"][0][1]
            notes.append(f"dotted: Level-1 CAP floor √({cap_lo:g}·n/α) per altitude")
    else:
        notes.append("no class/category: boundaries not drawn")
    if any_extrap:
        notes.append("dashed: derivatives extrapolated")
    if any(r.method == "hold" for r in res_list):
        notes.append("derivatives held at the circled condition")
    if missing_any:
        notes.append("x: mode absent (split into real roots)")
    fig.suptitle(title if title is not None else
                 f"{first.aircraft}: {_PRETTY[mode].lower()} over the envelope", fontsize=11)
    if cls and cat:
        notes.append("shaded: Level 1 green, 2 amber, 3 red")
    note = fig.text(0.5, 0.01, "; ".join(notes), ha="center", va="bottom", fontsize=7, color="0.3", wrap=True)
    fit_grid(fig, axes, bottom_note=note, top_legend=legend)
    for ax, (key, _) in zip(axes, panels):
        if _CRITERION[key] in bands:
            label_strips(ax, bands[_CRITERION[key]])
    return fig


def cap_chart(points, *, aircraft_class: str, category: str, cap_form: str = "8785C", title: str | None = None,
              figsize=None):
    """Short-period frequency against n/alpha with the MIL-F-8785C Level boundaries (Figures 1-3).

    Parameters
    ----------
    points : sequence of (label, n_alpha, omega_n)
        One marker per flight condition: n/alpha [g/rad] and the short-period
        natural frequency omega_nsp [rad/s].
    aircraft_class, category : str
        MIL-F-8785C class and flight-phase category.
    cap_form : {"8785C", "1797"}
        Criterion (see :func:`phugoid.qualities.limits`).
    title : str, optional
    figsize : tuple of float, optional

    Returns
    -------
    matplotlib.figure.Figure

    Notes
    -----
    Log-log axes as in MIL-F-8785C Figures 1-3: the sloping boundaries are
    lines of constant CAP = omega_nsp^2/(n/alpha) (3.2.2.1.1), drawn as
    omega = sqrt(CAP n/alpha); the horizontal ones are the omega_nsp floors
    where the data file has them.
    """

    pts = [(str(l), float(n), float(w)) for l, n, w in points
           if n is not None and w is not None and math.isfinite(n) and math.isfinite(w) and n > 0 and w > 0]
    if not pts:
        raise PhugoidError("no short-period point with n/alpha to draw")
    bands = limits("short_period", aircraft_class=aircraft_class, category=category, cap_form=cap_form)
    fig, ((ax,),) = template_figure("cap_chart", figsize=figsize or (7.6, 4.6))
    na = np.array([p[1] for p in pts])
    lo_x, hi_x = min(1.0, na.min() / 2), max(100.0, na.max() * 2)
    x = np.geomspace(lo_x, hi_x, 64)      # the CAP lines are straight on log-log axes
    ws = np.array([p[2] for p in pts])
    ylim = (min(0.1, ws.min() / 2), max(10.0 * math.sqrt(max(1.0, na.max() / 10)), ws.max() * 2))
    floors = {level: lo for level, lo, _ in bands.get("omega_n", ()) if math.isfinite(lo) and lo > 0}
    texts = {}
    for level, lo, hi in sorted(bands["cap"], reverse=True):      # Level 3 first: Level 1 drawn over it
        lower = np.sqrt(max(lo, 0.0) * x) if math.isfinite(lo) else np.zeros_like(x)
        lower = np.maximum(lower, floors.get(level, 0.0))
        upper = np.sqrt(hi * x) if math.isfinite(hi) else np.full_like(x, ylim[1])
        ax.fill_between(x, np.clip(lower, ylim[0], ylim[1]), np.clip(upper, ylim[0], ylim[1]),
                        where=upper > lower, fc=LEVEL_FILL[level], ec="none", lw=0, zorder=0.2)
        cap = (f"CAP {lo:g}–{hi:g}" if math.isfinite(hi) else f"CAP ≥ {lo:g}") + " 1/(g\u00a0s²)"
        texts[level] = f"Level {level}: {cap}" + (f", ωn ≥ {floors[level]:g}\u00a0rad/s" if level in floors else "")
    for level, lo, hi in bands["cap"]:
        for edge in (lo, hi):
            if math.isfinite(edge) and edge > 0:
                ax.plot(x, np.sqrt(edge * x), **_LEVEL_STYLE[level], label=None)
    for level, lo in floors.items():
        ax.axhline(lo, **_LEVEL_STYLE[level])
    for k, (lab, n, w) in enumerate(pts):
        ax.plot([n], [w], _MARKERS[k % len(_MARKERS)], color=f"C{k % 10}", ms=8, mfc="none", mew=1.8, label=lab,
                zorder=4)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo_x, hi_x)
    ax.set_ylim(*ylim)
    ax.set_xlabel("n/α [g/rad]")
    ax.set_ylabel("Short-period natural frequency ωn,sp [rad/s]")
    ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(title or f"Short-period frequency, MIL-F-8785C 3.2.2.1.1 (class {aircraft_class}, "
                          f"category {category})", fontsize=10)
    fit_grid(fig, [[ax]], right_legend=_chart_legend(fig, ax, texts))
    return fig


def _chart_legend(fig, ax, texts):
    """The figure legend right of a criterion chart: the conditions' markers, then the Level regions."""
    import textwrap

    handles, labels = ax.get_legend_handles_labels()
    patches = level_handles({k: textwrap.fill(t, 34) for k, t in texts.items()})
    return fig.legend(handles + patches, labels + [p.get_label() for p in patches], fontsize=7, frameon=False,
                      borderaxespad=0.0, title="condition", title_fontsize=7)


def dutch_roll_chart(points, *, aircraft_class: str, category: str, title: str | None = None, figsize=None):
    """Dutch-roll damping against frequency with the MIL-F-8785C Table VI minimums.

    Parameters
    ----------
    points : sequence of (label, omega_n, zeta)
        One marker per flight condition [rad/s, -].
    aircraft_class, category : str
        MIL-F-8785C class and flight-phase category.
    title : str, optional
    figsize : tuple of float, optional

    Returns
    -------
    matplotlib.figure.Figure

    Notes
    -----
    Table VI (3.3.1.1) sets minimums of zeta_d, zeta_d omega_nd and omega_nd;
    the zeta omega_n minimum is the hyperbola zeta = (zeta omega_n)_min/omega_n.
    The |phi/beta| increment of the table is not drawn (it depends on each
    point's mode shape; the verdict tables include it).
    """

    pts = [(str(l), float(w), float(z)) for l, w, z in points
           if w is not None and z is not None and math.isfinite(w) and math.isfinite(z)]
    if not pts:
        raise PhugoidError("no dutch-roll point to draw")
    bands = limits("dutch_roll", aircraft_class=aircraft_class, category=category)
    fig, ((ax,),) = template_figure("dutch_roll_chart", figsize=figsize or (7.6, 4.6))
    ws = np.array([p[1] for p in pts])
    zs = np.array([p[2] for p in pts])
    x = np.linspace(0.05, max(6.0, ws.max() * 1.3), 160)
    top = max(0.5, zs.max() * 1.3)
    mins = {c: {level: lo for level, lo, _ in bands[c] if math.isfinite(lo) and lo > 0}
            for c in ("zeta", "zeta_omega_n", "omega_n")}
    texts = {}
    for level in sorted({lv for lv, _, _ in bands["zeta"]}, reverse=True):    # Level 3 first
        z, zw, w = (mins[c].get(level) for c in ("zeta", "zeta_omega_n", "omega_n"))
        lower = np.maximum(z or 0.0, (zw or 0.0) / x)
        ok = (x >= (w or 0.0)) & (lower < top)
        ax.fill_between(x, np.minimum(lower, top), top, where=ok, fc=LEVEL_FILL[level], ec="none", lw=0,
                        zorder=0.2)
        parts = [f"ζ ≥ {z:g}" if z else None, f"ζωn ≥ {zw:g}\u00a0rad/s" if zw else None,
                 f"ωn ≥ {w:g}\u00a0rad/s" if w else None]
        texts[level] = f"Level {level}: " + ", ".join(p for p in parts if p) if any(parts) else f"Level {level}"
    for level, lo in mins["zeta"].items():
        ax.axhline(lo, **_LEVEL_STYLE[level])
    for level, lo in mins["zeta_omega_n"].items():
        ax.plot(x, lo / x, **_LEVEL_STYLE[level])
    for level, lo in mins["omega_n"].items():
        ax.axvline(lo, **_LEVEL_STYLE[level])
    for k, (lab, w, z) in enumerate(pts):
        ax.plot([w], [z], _MARKERS[k % len(_MARKERS)], color=f"C{k % 10}", ms=8, mfc="none", mew=1.8, label=lab,
                zorder=4)
    ax.set_xlim(0, x[-1])
    ax.set_ylim(0, top)
    ax.set_xlabel("Dutch-roll natural frequency ωn,d [rad/s]")
    ax.set_ylabel("Dutch-roll damping ratio ζd [-]")
    ax.grid(True, alpha=0.3)
    fig.suptitle(title or f"Dutch roll, MIL-F-8785C 3.3.1.1 Table VI (class {aircraft_class}, "
                          f"category {category})", fontsize=10)
    fit_grid(fig, [[ax]], right_legend=_chart_legend(fig, ax, texts))
    return fig
