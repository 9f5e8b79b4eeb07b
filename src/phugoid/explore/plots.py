"""The explorer's Bokeh figures: the two pole maps and the time response, and their data.

The pole maps show the current poles (filled, coloured by mode), the file's poles as ghosts
(hollow grey) and the path the poles travelled while the sliders moved (small dots, the last
:data:`TRAIL` positions).  The response shows four channels of the model flown (states in deg,
deg/s or m/s), at most :data:`~phugoid.explore.compute.MAX_PLOT_POINTS` samples each.
"""
from __future__ import annotations

import math

import numpy as np
from bokeh.models import ColumnDataSource, HoverTool, Span
from bokeh.plotting import figure

from phugoid.explore.compute import MAX_PLOT_POINTS, Snapshot

__all__ = ["PoleMap", "ResponsePlot", "MODE_COLOURS", "TRAIL"]

#: Most positions of the path travelled kept per axis.
TRAIL = 600
#: Marker colour of each mode.
MODE_COLOURS = {"short_period": "#d62728", "phugoid": "#1f77b4", "dutch_roll": "#9467bd", "roll": "#2ca02c",
                "spiral": "#ff7f0e"}
_OTHER = "#555555"
_DEG_UNITS = {"rad": ("deg", 180.0 / math.pi), "rad/s": ("deg/s", 180.0 / math.pi)}
_LINE_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd")


def _pole_data(snap: Snapshot | None, axes: str) -> dict:
    x, y, names, colours = [], [], [], []
    table = None if snap is None else (snap.lon if axes == "longitudinal" else snap.lat)
    if table is not None:
        for m in table.modes:
            for lam in m.eigenvalues:
                for root in ((lam, lam.conjugate()) if abs(complex(lam).imag) > 0 else (lam,)):
                    x.append(float(complex(root).real))
                    y.append(float(complex(root).imag))
                    names.append(m.name)
                    colours.append(MODE_COLOURS.get(m.name, _OTHER))
    return {"x": x, "y": y, "name": names, "colour": colours}


class PoleMap:
    """One axis' pole map (a Bokeh figure) with its three sources: now, ghosts, trail."""

    def __init__(self, axes: str, *, width=430, height=330):
        self.axes = axes
        self.now = ColumnDataSource(_pole_data(None, axes))
        self.ghost = ColumnDataSource(_pole_data(None, axes))
        self.trail = ColumnDataSource({"x": [], "y": [], "colour": []})
        f = figure(title=f"{axes} poles", width=width, height=height, x_axis_label="real part [1/s]",
                   y_axis_label="imaginary part [rad/s]", tools="pan,wheel_zoom,box_zoom,reset,save",
                   name=f"poles-{axes}", css_classes=[f"ph-poles-{axes}"])
        f.add_layout(Span(location=0, dimension="height", line_color="#999", line_dash="dashed"))
        f.add_layout(Span(location=0, dimension="width", line_color="#999"))
        f.scatter("x", "y", source=self.trail, size=3, color="colour", alpha=0.35)
        f.scatter("x", "y", source=self.ghost, size=11, fill_color=None, line_color="#888888", line_width=1.5,
                  legend_label="file")
        r = f.scatter("x", "y", source=self.now, size=10, color="colour", marker="x", line_width=3,
                      legend_label="now")
        f.add_tools(HoverTool(renderers=[r], tooltips=[("mode", "@name"), ("real", "@x{0.0000}"),
                                                       ("imag", "@y{0.0000}")]))
        f.legend.label_text_font_size = "9pt"
        f.add_layout(f.legend[0], "below")
        f.legend.orientation = "horizontal"
        self.figure = f

    def reset(self, base: Snapshot | None) -> None:
        """The file's poles as ghosts and as the current poles; the trail cleared."""
        d = _pole_data(base, self.axes)
        self.ghost.data = d
        self.now.data = dict(d)
        self.trail.data = {"x": [], "y": [], "colour": []}

    def update(self, snap: Snapshot) -> None:
        """Current poles from ``snap``; the previous ones join the trail."""
        old = self.now.data
        d = _pole_data(snap, self.axes)
        if len(old["x"]):
            t = self.trail.data
            keep = slice(-(TRAIL - len(old["x"])), None)
            self.trail.data = {"x": list(t["x"])[keep] + list(old["x"]), "y": list(t["y"])[keep] + list(old["y"]),
                               "colour": list(t["colour"])[keep] + list(old["colour"])}
        self.now.data = d


class ResponsePlot:
    """The time response figure: four channels of the model's states against time."""

    def __init__(self, *, width=870, height=280):
        self.source = ColumnDataSource({"t": [], **{f"y{k}": [] for k in range(4)}})
        f = figure(title="time response (linear)", width=width, height=height, x_axis_label="time [s]",
                   y_axis_label="perturbation", tools="pan,wheel_zoom,box_zoom,reset,save", name="response",
                   css_classes=["ph-response"])
        self.lines = [f.line("t", f"y{k}", source=self.source, color=c, line_width=1.5, legend_label=f"y{k}")
                      for k, c in enumerate(_LINE_COLOURS)]
        f.legend.location = "top_right"
        f.legend.label_text_font_size = "9pt"
        f.legend.click_policy = "hide"
        self.figure = f

    def update(self, snap: Snapshot | None, label: str = "") -> None:
        h = None if snap is None else snap.response
        if h is None:
            self.source.data = {"t": [], **{f"y{k}": [] for k in range(4)}}
            self.figure.title.text = "time response (no input for this condition)"
            return
        step = max(1, int(math.ceil(h.t.size / MAX_PLOT_POINTS)))
        data = {"t": np.asarray(h.t[::step])}
        for k, (name, unit) in enumerate(zip(h.state_names[:4], h.state_units[:4])):
            shown, f = _DEG_UNITS.get(unit, (unit, 1.0))
            data[f"y{k}"] = np.asarray(h[name][::step]) * f
            self.figure.legend.items[k].label = {"value": f"{name} [{shown}]"}
        for k in range(len(h.state_names[:4]), 4):
            data[f"y{k}"] = np.full(data["t"].size, np.nan)
        self.source.data = data
        self.figure.title.text = f"time response (linear): {label}"
