"""Shared helpers of the plotting modules: figures without pyplot, labels and units."""
from __future__ import annotations

import math

from phugoid.errors import PhugoidError
from phugoid.units import FT, LBF

#: Long names of the usual variables (symbol included).
LABELS = {
    "u": "Axial speed change u", "V": "Airspeed change V", "w": "Normal speed change w",
    "alpha": "Angle of attack α", "q": "Pitch rate q", "theta": "Pitch angle θ",
    "gamma": "Flight-path angle γ", "h": "Altitude change h", "x": "Range change x",
    "beta": "Sideslip angle β", "v": "Side speed change v", "p": "Roll rate p",
    "r": "Yaw rate r", "phi": "Bank angle φ", "psi": "Heading ψ",
    "n_z": "Normal load factor Δn_z", "n_z_x": "Load factor ahead of c.g. Δn_z",
    "n_y": "Lateral load factor Δn_y",
    "elevator": "Elevator δe", "stabilizer": "Stabilizer i_h", "throttle": "Throttle δT",
    "flap": "Flap δf", "aileron": "Aileron δa", "rudder": "Rudder δr",
    "u_wind": "Axial wind u_w", "w_wind": "Normal wind w_w", "alpha_wind": "Wind angle α_w",
    "v_wind": "Lateral wind v_w", "beta_wind": "Wind sideslip β_w",
}

#: Short titles (Gehlot et al. (2019) style) for the grid panels.
TITLES = {
    "alpha": "Alpha vs time", "u": "Velocity vs time", "V": "Velocity vs time",
    "theta": "Theta vs time", "elevator": "Elevator deflection vs time",
}


def display_units(unit: str, units: str = "SI") -> tuple[str, float]:
    """Axis unit label and factor from SI: radians become degrees.

    Parameters
    ----------
    unit : str
        SI unit of the data (``"rad"``, ``"rad/s"``, ``"m/s"``, ``"m"``, ``"g"`` ...).
    units : {"SI", "imperial"}
        Unit system for lengths and speeds.
    """
    if units not in ("SI", "imperial"):
        raise PhugoidError(f"units must be 'SI' or 'imperial', got {units!r}")
    imp = units == "imperial"
    table = {
        "rad": ("deg", 180 / math.pi), "rad/s": ("deg/s", 180 / math.pi),
        "rad/s^2": ("deg/s²", 180 / math.pi),
        "m/s": ("ft/s", 1 / FT) if imp else ("m/s", 1.0),
        "m/s^2": ("ft/s²", 1 / FT) if imp else ("m/s²", 1.0),
        "m": ("ft", 1 / FT) if imp else ("m", 1.0),
        "N": ("lbf", 1 / LBF) if imp else ("N", 1.0),
        "g": ("g", 1.0), "s": ("s", 1.0), "1": ("-", 1.0), "-": ("-", 1.0), "": ("-", 1.0),
    }
    return table.get(unit, (unit, 1.0))


def variable_label(name: str, unit: str, units: str = "SI") -> str:
    """Axis label with the display unit, e.g. ``"Angle of attack α [deg]"``."""
    lab, _ = display_units(unit, units)
    return f"{LABELS.get(name, name)} [{lab}]"


def new_figure(*, figsize, **kw):
    """A :class:`matplotlib.figure.Figure` that needs no pyplot or GUI backend."""
    try:
        from matplotlib.figure import Figure
    except ImportError as exc:  # pragma: no cover - depends on install
        raise PhugoidError("plotting needs matplotlib: pip install 'phugoid[plot]'") from exc
    return Figure(figsize=figsize, layout="constrained", **kw)
