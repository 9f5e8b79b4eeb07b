"""Figures: time histories, manoeuvre grids, pole maps, mode shapes, overlays.

matplotlib is imported only when a function here is called (``pip install
'phugoid[plot]'``).  Every function returns a :class:`matplotlib.figure.Figure`
built without pyplot, so it works with any backend or none; save it with
``fig.savefig("name.png")``.  Angles are shown in degrees and every axis
carries its unit.

The figures are laid out once, when they are made, from the sizes of their
labels (:mod:`phugoid.plotting._layout`), so that saving draws them once; a
figure changed afterwards can be laid out again with
``fig.set_layout_engine("constrained")``.  :mod:`phugoid.plotting.pool` draws
many figures to PNG or SVG bytes, in worker processes where that helps (the
report's figures).
"""
from __future__ import annotations

__all__ = ["time_history_plot", "overlay_plot", "maneuver_grid_plot", "pole_map_plot", "mode_shape_plot",
           "variable_label", "display_units"]


def time_history_plot(history, variables=None, **kwargs):
    """A history stacked on one time axis; see :func:`phugoid.plotting.time_history.time_history_plot`."""
    from phugoid.plotting.time_history import time_history_plot as f

    return f(history, variables, **kwargs)


def overlay_plot(histories, variables=None, **kwargs):
    """Several histories on the same axes; see :func:`phugoid.plotting.time_history.overlay_plot`."""
    from phugoid.plotting.time_history import overlay_plot as f

    return f(histories, variables, **kwargs)


def maneuver_grid_plot(histories, variables=None, **kwargs):
    """One panel per manoeuvre and variable; see :func:`phugoid.plotting.maneuvers.maneuver_grid_plot`."""
    from phugoid.plotting.maneuvers import maneuver_grid_plot as f

    return f(histories, variables, **kwargs)


def pole_map_plot(modes, **kwargs):
    """s-plane pole map; see :func:`phugoid.plotting.poles.pole_map_plot`."""
    from phugoid.plotting.poles import pole_map_plot as f

    return f(modes, **kwargs)


def mode_shape_plot(modes, **kwargs):
    """Mode-shape phasor diagrams; see :func:`phugoid.plotting.mode_shapes.mode_shape_plot`."""
    from phugoid.plotting.mode_shapes import mode_shape_plot as f

    return f(modes, **kwargs)


def variable_label(name, unit, units="SI"):
    """Axis label such as ``"Angle of attack α [deg]"``."""
    from phugoid.plotting._common import variable_label as f

    return f(name, unit, units)


def display_units(unit, units="SI"):
    """(label, factor from SI) used on the axes."""
    from phugoid.plotting._common import display_units as f

    return f(unit, units)
