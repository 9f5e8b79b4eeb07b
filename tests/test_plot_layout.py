"""Figures of issue 15, checked on the drawn figure: pole-map labels off each other and off the poles,
the report's manoeuvre grid (one panel per manoeuvre), the flying-qualities charts' Level regions."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402

import phugoid  # noqa: E402
from phugoid.core.inputs import B747_STUDY_MANEUVERS, b747_study_maneuver, doublet, pulse  # noqa: E402
from phugoid.linear.response import simulate_linear  # noqa: E402
from phugoid.plotting import pole_map_plot  # noqa: E402
from phugoid.plotting._levels import LEVEL_FILL, strips  # noqa: E402
from phugoid.plotting.envelope import cap_chart, dutch_roll_chart, envelope_plot  # noqa: E402
from phugoid.plotting.maneuvers import maneuver_grid_plot  # noqa: E402
from phugoid.qualities import limits  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
POLE_CASES = ([("examples/navion.toml", "cruise")]
              + [("boeing747", c) for c in ("approach", "cruise_low", "cruise_high")]
              + [("xv5a", c) for c in ("m06_sl", "m08_sl", "m06_20k", "m08_20k")])


def _drawn(fig):
    FigureCanvasAgg(fig)
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def _hit(a, b, tol=0.5):
    """Two display boxes share more than ``tol`` pixels each way."""
    return min(a.x1, b.x1) - max(a.x0, b.x0) > tol and min(a.y1, b.y1) - max(a.y0, b.y0) > tol


def _pole_map(ref, cond):
    ac = phugoid.load_aircraft(ROOT / ref if ref.endswith(".toml") else ref)
    c = ac.condition(cond)
    tabs = {}
    if "longitudinal" in c.axes_available:
        tabs["longitudinal"] = phugoid.find_modes(phugoid.longitudinal_model(ac, cond))
    if "lateral" in c.axes_available:
        tabs["lateral"] = phugoid.find_modes(phugoid.lateral_model(ac, cond))
    # as `phugoid plot poles` and the report draw it
    return pole_map_plot(list(tabs.values()), labels=list(tabs), annotate="all", title=f"Poles, {ac.name} {cond}")


@pytest.mark.parametrize("ref, cond", POLE_CASES, ids=[f"{r.split('/')[-1]}-{c}" for r, c in POLE_CASES])
def test_pole_map_labels_cover_no_label_and_no_pole(ref, cond):
    """Issue 15: no mode-label box over another label (mode or grid), a pole marker or the legend;
    grid labels (zeta at the panel edge, omega_n under the axis) off each other; all inside their axes.
    Measured on the drawn figure (matplotlib get_window_extent, pixels at the figure's dpi)."""
    fig = _pole_map(ref, cond)
    r = _drawn(fig)
    legends = [leg.get_window_extent(r) for leg in fig.legends]
    n_labels = 0
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        frame = ax.get_window_extent(r)
        modes = [t for t in ax.texts if hasattr(t, "xyann")]
        boxes = [t.get_bbox_patch().get_window_extent(r) for t in modes]
        grid = [t.get_window_extent(r) for t in ax.texts if not hasattr(t, "xyann") and t.get_visible()]
        n_labels += len(modes)
        poles = []
        for ln in ax.get_lines():
            if ln.get_linestyle() in ("None", "", " ") and ln.get_marker() not in (None, "None", ""):
                rad = (ln.get_markersize() / 2 + ln.get_markeredgewidth()) * fig.dpi / 72
                for x, y in ax.transData.transform(np.column_stack([ln.get_xdata(), ln.get_ydata()])):
                    if frame.x0 <= x <= frame.x1 and frame.y0 <= y <= frame.y1:
                        poles.append((x, y, rad))
        for i, b in enumerate(boxes):
            text = modes[i].get_text().split("\n")[0]
            assert frame.x0 - 1 <= b.x0 and b.x1 <= frame.x1 + 1 and frame.y0 - 1 <= b.y0 and b.y1 <= frame.y1 + 1, text
            for j, o in enumerate(boxes[i + 1:]):
                assert not _hit(b, o), (text, modes[i + 1 + j].get_text())
            for g in grid + legends:
                assert not _hit(b, g), (text, "grid label or legend")
            for x, y, rad in poles:
                assert not (b.x0 - rad < x < b.x1 + rad and b.y0 - rad < y < b.y1 + rad), (text, "covers a pole")
        for i, g in enumerate(grid):
            assert frame.x0 - 1 <= g.x0 and g.x1 <= frame.x1 + 1, "grid label out of its axes"
            assert not any(_hit(g, o) for o in grid[i + 1:]), "grid labels pile up"
    assert n_labels >= 4


def test_zoom_panel_zeta_labels_at_the_edge_once_each():
    """The zoom panel's zeta labels: each value once, each where its ray leaves the view (top or left edge)."""
    fig = _pole_map("boeing747", "cruise_high")
    r = _drawn(fig)
    zoom = [ax for ax in fig.axes if ax.get_visible()][1]
    frame = zoom.get_window_extent(r)
    zetas = [t for t in zoom.texts if t.get_text().startswith("ζ=")]
    assert zetas and len({t.get_text() for t in zetas}) == len(zetas)
    for t in zetas:
        e = t.get_window_extent(r)
        assert e.y1 >= frame.y1 - 6 or e.x0 <= frame.x0 + 6, t.get_text()


@pytest.fixture(scope="module")
def study_histories():
    lon = phugoid.longitudinal_model(phugoid.load_aircraft("boeing747"), "cruise_high")
    out = []
    for name in B747_STUDY_MANEUVERS:
        t, de = b747_study_maneuver(name)
        out.append(simulate_linear(lon, t, {"elevator": de}, name=name))
    return out


def test_maneuver_grid_one_panel_per_manoeuvre(study_histories):
    """The report's figure of the 747 study: a row per variable (the elevator on top), a framed panel per
    manoeuvre in each row, each manoeuvre's lines inside its own panel, titles above the columns, no
    legend over the data."""
    rows = ("elevator", "u", "alpha", "q", "theta", "n_z")
    fig = maneuver_grid_plot(study_histories, rows, labels=list(B747_STUDY_MANEUVERS), units="imperial",
                             title="boeing747, condition cruise_high: elevator manoeuvres")
    axes = [ax for ax in fig.axes if ax.get_visible()]
    assert len(axes) == len(rows)
    assert [ax.get_ylabel().replace("\n", " ").split(" [")[0] for ax in axes] == [
        "Elevator δe", "Axial speed change u", "Angle of attack α", "Pitch rate q", "Pitch angle θ",
        "Normal load factor Δn_z"]
    assert all(ax.get_legend() is None for ax in axes) and not fig.legends
    titles = [t.get_text().replace("\n", " ") for t in axes[0].texts]
    assert titles == list(B747_STUDY_MANEUVERS)
    for ax in axes:
        data = [ln for ln in ax.get_lines() if ln.get_transform() == ax.transData]
        assert len(data) == 5                                          # one line per manoeuvre
        spans = sorted((float(np.nanmin(ln.get_xdata())), float(np.nanmax(ln.get_xdata()))) for ln in data)
        assert all(a1 < b0 for (_, a1), (b0, _) in zip(spans, spans[1:]))   # each in its own panel
    # the panels show the responses: alpha of manoeuvre 3 in degrees, in the third panel
    alpha = [ln for ln in axes[2].get_lines() if ln.get_transform() == axes[2].transData][2]
    assert np.max(np.abs(alpha.get_ydata())) == pytest.approx(np.degrees(np.max(np.abs(study_histories[2]["alpha"]))),
                                                             rel=1e-9)
    assert axes[-1].get_xlabel() == "Time [s]" and all(not ax.get_xlabel() for ax in axes[:-1])


def test_maneuver_grid_lateral_inputs_named():
    """Two lateral manoeuvres moving different controls: one input row, each panel naming its input."""
    lat = phugoid.lateral_model(phugoid.load_aircraft("boeing747"), "cruise_high")
    t = np.linspace(0.0, 30.0, 3001)
    hs = [simulate_linear(lat, t, {"rudder": doublet(t, amplitude=0.035, start=1.0, width=1.0)}, name="rudder doublet"),
          simulate_linear(lat, t, {"aileron": pulse(t, amplitude=0.035, start=1.0, width=1.0)}, name="aileron pulse")]
    fig = maneuver_grid_plot(hs, ("aileron", "rudder", "beta", "p", "r", "phi"))
    axes = [ax for ax in fig.axes if ax.get_visible()]
    assert len(axes) == 5
    assert axes[0].get_ylabel().replace("\n", " ") == "Control input [deg]"
    assert [t.get_text() for t in axes[0].texts if t.get_text().startswith(("Rudder", "Aileron"))] == [
        "Rudder δr", "Aileron δa"]
    one = maneuver_grid_plot(hs[:1], ("aileron", "rudder", "beta"))        # the aileron never moves: one input
    assert one.axes[0].get_ylabel().replace("\n", " ") == "Rudder δr [deg]"


def test_level_strips_partition_the_bands():
    """strips(): each Level's part not covered by a better Level (MIL-F-8785C short-period zeta, category C:
    Level 1 0.35-1.30, Level 2 0.25-2.0, Level 3 0.15 and up; limits() from docs/flying-qualities.md)."""
    bands = limits("short_period", aircraft_class="III", category="C")["zeta"]
    assert strips(bands) == {1: [(0.35, 1.3)], 2: [(0.25, 0.35), (1.3, 2.0)], 3: [(0.15, 0.25), (2.0, math.inf)]}


def _fills(ax):
    out = []
    for p in (*ax.patches, *ax.collections):
        fc = np.asarray(p.get_facecolor(), dtype=float).reshape(-1, 4)
        out += [tuple(round(float(c), 3) for c in row[:3]) for row in fc]
    return out


def _rgb(hexcolor):
    from matplotlib.colors import to_rgb

    return tuple(round(c, 3) for c in to_rgb(hexcolor))


@pytest.fixture(scope="module")
def b747_sweep():
    return phugoid.sweep(phugoid.load_aircraft("boeing747"), mach=np.linspace(0.16, 0.24, 5), altitude=[0.0],
                         method="hold", condition="approach")


def test_envelope_zeta_panel_shows_its_level_1_lines_and_every_point(b747_sweep):
    """Issue 15: the envelope's damping panel is not cropped below its Level-1 line: its y-limits hold both
    Level-1 edges (0.35 and 1.30, MIL-F-8785C category C) and every point; the Level regions are shaded
    and each label sits inside its strip, off the boundary lines."""
    fig = envelope_plot(b747_sweep, "short_period", aircraft_class="III", category="C")
    r = _drawn(fig)
    zeta = [ax for ax in fig.axes if ax.get_visible()][1]
    lo, hi = zeta.get_ylim()
    y = np.concatenate([ln.get_ydata() for ln in zeta.get_lines() if ln.get_transform() == zeta.transData
                        and np.size(ln.get_ydata()) > 2])
    y = y[np.isfinite(y)]
    assert lo < 0.35 and hi > 1.30 and lo <= y.min() and y.max() <= hi
    assert _rgb(LEVEL_FILL[1]) in _fills(zeta)
    lines = [ln.get_ydata()[0] for ln in zeta.get_lines() if ln.get_transform() != zeta.transData]
    labels = [t for t in zeta.texts if t.get_text().startswith("Level")]
    assert labels
    for t in labels:
        e = t.get_window_extent(r)
        for v in lines:
            py = zeta.transData.transform((0.0, v))[1]
            assert not (e.y0 - 1 < py < e.y1 + 1), (t.get_text(), v)
    assert [leg.get_texts()[0].get_text() for leg in fig.legends] == ["S.L."]   # outside the panels


@pytest.mark.parametrize("chart", ["cap", "dutch_roll"])
def test_criterion_charts_shade_levels_with_a_legend_outside(chart):
    """CAP and dutch-roll charts: Level 1, 2 and 3 regions filled, named (with their limits) in a legend
    right of the axes, no text drawn on the boundary lines."""
    if chart == "cap":
        fig = cap_chart([("approach", 3.3, 0.76)], aircraft_class="III", category="C")
    else:
        fig = dutch_roll_chart([("approach", 0.75, 0.095)], aircraft_class="III", category="C")
    r = _drawn(fig)
    (ax,) = fig.axes
    assert {_rgb(LEVEL_FILL[k]) for k in (1, 2, 3)} <= set(_fills(ax))
    assert not ax.texts and ax.get_legend() is None
    (legend,) = fig.legends
    texts = [t.get_text().replace("\n", " ") for t in legend.get_texts()]
    assert texts[0] == "approach" and [s.split(":")[0] for s in texts[1:]] == ["Level 1", "Level 2", "Level 3"]
    assert legend.get_window_extent(r).x0 >= ax.get_window_extent(r).x1       # outside the axes
    assert fig.get_tightbbox(r).x1 <= fig.get_size_inches()[0] + 1e-6          # inside the figure [in]


def test_auto_figure_format_embeds_the_smaller():
    """``--figure-format auto``: each figure drawn as PNG and SVG, the smaller embedded (a PNG at 20 dpi has
    few pixels; at 300 dpi the vector drawing is smaller)."""
    from phugoid.plotting.pool import figure_bytes, figure_format_of
    from phugoid.report import build_report, render

    fig = pole_map_plot(phugoid.find_modes(phugoid.longitudinal_model(phugoid.load_aircraft("boeing747"),
                                                                      "cruise_high")))
    for dpi, expected in ((20, "png"), (300, "svg")):
        png, svg = figure_bytes(fig, format="png", dpi=dpi), figure_bytes(fig, format="svg", dpi=dpi)
        auto = figure_bytes(fig, format="auto", dpi=dpi)
        assert auto == min(png, svg, key=len) and figure_format_of(auto) == expected
    doc = build_report("bizjet", figure_format="auto", dpi=20, jobs=1, envelope=False)
    assert doc.figures() and all(f.format == "png" and f.data[:4] == b"\x89PNG" for f in doc.figures())
    html = render(doc)
    assert html.count("data:image/png;base64,") == len(doc.figures())
