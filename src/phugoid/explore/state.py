"""The explorer's state: the sliders of one flight condition and the condition they give.

Pure Python (no web stack), so every rule here is tested without a browser.

Sliders (:func:`sliders`), all in SI units and radians, each centred on the file's value:

* every derivative of the condition (form a: nondimensional, per rad; form b: dimensional,
  absolute SI), grouped as longitudinal, lateral and control derivatives;
* ``mass`` [kg] and the inertias ``Ix``, ``Iy``, ``Iz`` [kg m^2] in the file's inertia axes;
* form a only: ``xcg`` [fraction of MAC] (when the geometry gives the reference c.g.),
  ``V`` [m/s] (true airspeed) and ``altitude`` [m].

A slider spans the value +-50 % (:data:`SPAN`); a zero value gets +-:data:`ZERO_SPAN` (form a) or
+-5 % of the largest value of the same kind (form b); an altitude of 0 spans 0 to
:data:`ALTITUDE_SPAN`.  Its step is a round number near 1/100 of the half-span, and the file's
value lies on the step grid (``value + k step``), so the slider shows the file's value exactly.

:func:`modified_condition` turns slider values into a new condition with one call of
:func:`phugoid.linear.conditions.vary_condition`, the rule that parameter studies use: the
nondimensional derivatives held unless set, the trim (C_L1, C_D1, alpha0) recomputed, a c.g. shift
moving C_m_alpha by C_L_alpha (x_cg - x_cg,0) on top of the C_m_alpha slider, altitude and airspeed
together giving qbar = qbar0 (rho/rho0) (V/V0)^2.

The state in a URL (:func:`query_text`, :func:`parse_assignments`) is ``aircraft``,
``condition`` and the changed values, e.g. ``?aircraft=boeing747&condition=cruise_high&Cm_alpha=-2.4``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping
from urllib.parse import urlencode

from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.errors import DataError
from phugoid.io.schema import DIM_LAT, DIM_LON, NONDIM_LON
from phugoid.linear.conditions import vary_condition

__all__ = ["Slider", "SPAN", "ZERO_SPAN", "ALTITUDE_SPAN", "sliders", "modified_condition", "changed",
           "parse_assignments", "query_text", "snap"]

#: Half-width of a slider as a fraction of the file's value [-].
SPAN = 0.5
#: Half-width of the slider of a nondimensional derivative whose value is 0 [per rad].
ZERO_SPAN = 0.1
#: Range above an altitude of 0 [m].
ALTITUDE_SPAN = 5000.0
#: Keys of the URL that are not slider values.
RESERVED = ("aircraft", "condition", "input", "mode")
_CONTROL_SUFFIXES = ("_de", "_ih", "_df", "_dT", "_da", "_dr")
#: nondimensional derivatives per radian (of an angle, a rate c/2V or b/2V, a surface)
_PER_RAD = ("_alpha", "_alphadot", "_q", "_beta", "_p", "_r", "_de", "_ih", "_df", "_da", "_dr")

GROUPS = ("flight condition", "mass and inertia", "longitudinal derivatives", "lateral derivatives",
          "control derivatives")


@dataclass(frozen=True)
class Slider:
    """One slider: the quantity ``key``, its file value, range and step (SI units, radians).

    Attributes
    ----------
    key : str
        The parameter's name, also its URL key (``Cm_alpha``, ``mass``, ``V`` ...).
    label : str
        The name with its unit, e.g. ``"mass [kg]"``.
    unit : str
    group : str
        One of :data:`GROUPS`.
    value, start, end, step : float
        The file's value, the range and the step [unit].
    """

    key: str
    label: str
    unit: str
    group: str
    value: float
    start: float
    end: float
    step: float

    @property
    def decimals(self) -> int:
        """Decimal places that show every value on the step grid."""
        return max(0, -int(math.floor(math.log10(self.step) + 1e-9)))


def _nice_step(half_span: float) -> float:
    """A step of 1, 2 or 5 times a power of ten near ``half_span / 100``."""
    raw = half_span / 100.0
    p = 10.0 ** math.floor(math.log10(raw))
    for m in (1.0, 2.0, 5.0, 10.0):
        if m * p >= raw * 0.999:
            return m * p
    return 10.0 * p  # pragma: no cover


def _slider(key, unit, group, value, half_span, lo=None) -> Slider:
    step = _nice_step(half_span)
    n = int(round(half_span / step))
    start = value - n * step
    if lo is not None and start < lo:
        start = value - math.floor((value - lo) / step + 1e-9) * step
    return Slider(key=key, label=f"{key} [{unit}]", unit=unit, group=group, value=float(value),
                  start=float(start), end=float(value + n * step), step=step)


def _derivative_group(name: str, cond: FlightCondition) -> str:
    if name.endswith(_CONTROL_SUFFIXES):
        return "control derivatives"
    lon = NONDIM_LON if cond.form == "nondimensional" else DIM_LON
    return "longitudinal derivatives" if name in lon else "lateral derivatives"


def _dim_unit(name: str) -> str:
    (kind, per), _, _ = {**DIM_LON, **DIM_LAT}[name]
    return {("force", "velocity"): "N s/m", ("force", "rate"): "N s/rad", ("force", "accel"): "N s^2/m",
            ("force", "control"): "N/rad", ("moment", "velocity"): "N s", ("moment", "rate"): "N m s/rad",
            ("moment", "accel"): "N s^2", ("moment", "control"): "N m/rad"}[(kind, per)]


def sliders(aircraft: Aircraft, cond: FlightCondition) -> tuple[Slider, ...]:
    """The sliders of ``cond`` (module notes); none for a state matrix given directly (form c).

    Parameters
    ----------
    aircraft : Aircraft
    cond : FlightCondition

    Returns
    -------
    tuple of Slider
        In the order of :data:`GROUPS`, derivatives in the file's order.
    """
    if cond.form == "matrix":
        return ()
    out = []
    if cond.form == "nondimensional":
        if math.isfinite(cond.V) and cond.V > 0:
            out.append(_slider("V", "m/s", GROUPS[0], cond.V, SPAN * cond.V))
        if math.isfinite(cond.altitude):
            h = cond.altitude
            out.append(_slider("altitude", "m", GROUPS[0], h, SPAN * abs(h) if h else ALTITUDE_SPAN, lo=0.0))
    out.append(_slider("mass", "kg", GROUPS[1], cond.mass, SPAN * cond.mass))
    for k in ("Ix", "Iy", "Iz"):
        v = getattr(cond, k)
        if math.isfinite(v) and v > 0:
            out.append(_slider(k, "kg m^2", GROUPS[1], v, SPAN * v))
    if cond.form == "nondimensional" and aircraft.geometry.xcg is not None and "Cm_alpha" in cond.derivatives:
        x0 = aircraft.geometry.xcg
        out.append(_slider("xcg", "MAC", GROUPS[1], x0, SPAN * abs(x0) if x0 else ZERO_SPAN))
    derivs = {k: float(v) for k, v in cond.derivatives.items()}
    biggest = {}
    for k, v in derivs.items():
        biggest[k[0]] = max(biggest.get(k[0], 0.0), abs(v))
    rows = []
    for k, v in derivs.items():
        if cond.form == "nondimensional":
            unit, half = "1/rad" if k.endswith(_PER_RAD) else "-", SPAN * abs(v) if v else ZERO_SPAN
        else:
            unit, half = _dim_unit(k), SPAN * abs(v) if v else 0.05 * (biggest[k[0]] or 1.0)
        rows.append(_slider(k, unit, _derivative_group(k, cond), v, half))
    order = {g: i for i, g in enumerate(GROUPS)}
    rows.sort(key=lambda s: order[s.group])  # stable: the file's order within a group
    return tuple(out + rows)


def snap(slider: Slider, x: float) -> float:
    """``x`` on the slider's grid ``value + k step``, without float noise (12 significant digits)."""
    k = round((float(x) - slider.value) / slider.step)
    return float(f"{slider.value + k * slider.step:.12g}")


def changed(slider_list, values: Mapping[str, float]) -> dict:
    """The values that differ from the file's by more than a millionth of a step, by key."""
    out = {}
    for s in slider_list:
        v = values.get(s.key)
        if v is not None and not abs(float(v) - s.value) <= 1e-6 * s.step:
            out[s.key] = float(v)
    return out


def modified_condition(aircraft: Aircraft, cond: FlightCondition, values: Mapping[str, float]) -> FlightCondition:
    """The condition with the slider ``values`` applied (by key; keys absent keep the file's value).

    Parameters
    ----------
    aircraft : Aircraft
    cond : FlightCondition
        The file's condition.
    values : mapping of str to float
        Slider values [SI, rad] by :attr:`Slider.key`.

    Returns
    -------
    FlightCondition
        ``cond`` itself when nothing changed.

    Raises
    ------
    ModelError
        A value the model cannot take (e.g. a mass of 0: "mass must be positive ...").
    DataError
        A key that is no slider of this condition.
    """
    known = {s.key: s for s in sliders(aircraft, cond)}
    bad = [k for k in values if k not in known]
    if bad:
        raise DataError(f"'{bad[0]}' is not a parameter of condition '{cond.name}'; expected one of: "
                        f"{', '.join(known) or '(none: the condition gives its state matrix directly)'}")
    ch = changed(known.values(), values)
    if not ch:
        return cond
    kw = {}
    derivs = {k: v for k, v in ch.items() if k in cond.derivatives}
    if derivs:
        kw["derivatives"] = derivs
    for k in ("V", "altitude", "mass", "Ix", "Iy", "Iz", "xcg"):
        if k in ch:
            kw[k] = ch[k]
    if "altitude" in kw and "V" not in kw:
        kw["V"] = cond.V     # altitude at constant true airspeed (the airspeed slider stays where it is)
    return vary_condition(aircraft, cond, **kw)


def parse_assignments(pairs, slider_list) -> tuple[dict, list]:
    """Slider values from ``(key, text)`` pairs (a URL's query or ``NAME=VALUE`` words).

    Parameters
    ----------
    pairs : iterable of (str, str)
        Keys of :data:`RESERVED` are skipped.
    slider_list : sequence of Slider

    Returns
    -------
    values : dict
        Key -> float, for the pairs that parse.
    errors : list of str
        One line per pair that does not (unknown key, not a finite number).
    """
    known = {s.key for s in slider_list}
    values, errors = {}, []
    for key, text in pairs:
        if key in RESERVED:
            continue
        if key not in known:
            errors.append(f"'{key}' is not a parameter of this condition")
            continue
        try:
            v = float(str(text).strip())
        except ValueError:
            errors.append(f"{key}: '{text}' is not a number")
            continue
        if not math.isfinite(v):
            errors.append(f"{key}: '{text}' is not a finite number")
            continue
        values[key] = v
    return values, errors


def query_text(aircraft_ref: str, condition: str, values: Mapping[str, float], slider_list, *,
               extra: Mapping[str, str] | None = None) -> str:
    """``aircraft=...&condition=...&KEY=VALUE...``: the changed values, each with 12 significant digits."""
    items = [("aircraft", aircraft_ref), ("condition", condition)]
    items += [(k, str(v)) for k, v in (extra or {}).items()]
    items += [(k, f"{v:.12g}") for k, v in changed(slider_list, values).items()]
    return urlencode(items)
