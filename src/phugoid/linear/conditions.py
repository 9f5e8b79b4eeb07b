"""New flight conditions from old: airspeed, Mach, altitude, mass, inertias, c.g. or derivatives changed.

:func:`vary_condition` is the one place that knows which quantities follow
from which when one input of a :class:`~phugoid.aircraft.FlightCondition`
changes (the trim lift coefficient from the weight and dynamic pressure, the
dynamic pressure from the airspeed and density, the Mach number from the speed
of sound of the aircraft's standard atmosphere, :mod:`phugoid.core.atmosphere`).
Nondimensional derivatives are held.  Parameter studies
(:mod:`phugoid.envelope.study`) and parameter sensitivities
(:mod:`phugoid.linear.sensitivity`) both use it.
"""
from __future__ import annotations

import math
from dataclasses import replace

from phugoid.aircraft import Aircraft, FlightCondition, names_the_aircraft
from phugoid.core.atmosphere import atmosphere
from phugoid.errors import ModelError, PhugoidError

__all__ = ["HOLD", "vary_condition"]

#: largest airspeed [m/s] and Mach number [-] a varied condition may have (hypersonic)
MAX_V, MAX_MACH = 1.0e4, 30.0
#: largest factor by which a mass or an inertia may be scaled from the condition's
MAX_SCALE = 1.0e6


def _in_range(name, value, lo, hi, unit):
    """``float(value)``, or a ModelError saying the sensible range (lo, hi]."""
    v = float(value)
    if not (math.isfinite(v) and lo < v <= hi):
        if lo == 0:
            raise ModelError(f"{name} must be positive and at most {hi:g} {unit}, got {v:g}")
        raise ModelError(f"{name} = {v:g} {unit} is outside the sensible range ({lo:g}, {hi:g}] {unit}")
    return v


#: what is held when the airspeed or the altitude changes
HOLD = ("qbar", "mach", "airspeed")


def _cond(aircraft, condition):
    return condition if isinstance(condition, FlightCondition) else aircraft.condition(condition)


@names_the_aircraft
def vary_condition(aircraft: Aircraft, condition, *, V=None, mach=None, altitude=None, hold: str = "qbar",
                   mass=None, Iy=None, Ix=None, Iz=None, xcg=None, derivatives=None) -> FlightCondition:
    """A new flight condition with some inputs changed and the trim recomputed.

    Parameters
    ----------
    aircraft : Aircraft
    condition : str or FlightCondition
    V : float, optional
        True airspeed [m/s] at the (new) altitude.
    mach : float, optional
        Mach number [-] at the (new) altitude (alternative to ``V``).
    altitude : float, optional
        Geometric altitude [m]; what else is held is set by ``hold``.
    hold : {"qbar", "mach", "airspeed"}
        Quantity held when only the altitude changes.
    mass : float, optional [kg]
    Iy, Ix, Iz : float, optional
        Moments of inertia in the condition's inertia axes [kg m^2].
    xcg : float, optional
        c.g. position [fraction of MAC]; shifts C_m_alpha (module notes).
    derivatives : dict, optional
        Nondimensional (form a) or dimensional (form b) derivatives to set.

    Returns
    -------
    FlightCondition
        Same name; SI units and radians.

    Raises
    ------
    ModelError
        A change this condition's data cannot support (see module notes).
    """
    cond = _cond(aircraft, condition)
    if hold not in HOLD:
        raise ModelError(f"unknown hold '{hold}'; expected one of {', '.join(HOLD)}")
    if cond.form == "matrix":
        raise ModelError(f"condition '{cond.name}' gives its state matrix directly; it cannot be varied "
                         f"(a parameter study needs derivative data)")
    flight = any(x is not None for x in (V, mach, altitude, xcg))
    if cond.form == "dimensional" and flight:
        raise ModelError(f"condition '{cond.name}' gives dimensional derivatives, which depend on airspeed, "
                         f"altitude and c.g. in ways the data do not say; only mass and inertias can be varied")
    if V is not None and mach is not None:
        raise ModelError("give the airspeed or the Mach number, not both")
    ch = {}
    rho, qbar, V0, a, h, M = cond.rho, cond.qbar, cond.V, cond.a, cond.altitude, cond.mach
    Vn = V0
    if altitude is not None:
        if not math.isfinite(h):
            raise ModelError(f"condition '{cond.name}' has no altitude to vary from")
        try:
            s0, s1 = atmosphere(h, model=aircraft.atmosphere), atmosphere(altitude, model=aircraft.atmosphere)
        except PhugoidError as exc:
            raise ModelError(f"altitude {altitude} m: {exc}") from None
        r, ra = float(s1.rho / s0.rho), float(s1.a / s0.a)
        rho = rho * r if math.isfinite(rho) else float(s1.rho)
        a = a * ra if math.isfinite(a) else float(s1.a)
        if hold == "qbar":
            Vn = V0 / math.sqrt(r)
        elif hold == "mach":
            Vn = V0 * ra
            qbar = qbar * r * ra ** 2
        else:
            qbar = qbar * r
        M = M * (Vn / V0) / ra
        h = float(altitude)
    if V is not None:
        V = _in_range("airspeed", V, 0.0, MAX_V, "m/s")
    if mach is not None:
        mach = _in_range("Mach number", mach, 0.0, MAX_MACH, "-")
        if not (math.isfinite(M) and M > 0):
            raise ModelError(f"condition '{cond.name}' has no Mach number to scale the airspeed from")
        V = Vn * float(mach) / M  # ratio: the nominal Mach gives the nominal airspeed exactly
    if V is not None:
        if not V > 0:
            raise ModelError(f"airspeed must be positive, got {V} m/s")
        qbar = qbar * (V / Vn) ** 2
        M = M * V / Vn
        Vn = float(V)
    if not (Vn > 0 and qbar > 0):
        raise ModelError("airspeed and dynamic pressure must stay positive")
    ch.update(V=Vn, qbar=qbar, rho=rho, a=a, altitude=h, mach=M)
    if not (math.isfinite(Vn) and math.isfinite(qbar) and Vn <= MAX_V):
        raise ModelError(f"the varied condition's airspeed ({Vn:g} m/s) or dynamic pressure ({qbar:g} Pa) is "
                         f"out of range")
    m_new = cond.mass if mass is None else _in_range("mass", mass, cond.mass / MAX_SCALE, cond.mass * MAX_SCALE,
                                                      "kg")
    ch["mass"] = m_new
    for key, val in (("Iy", Iy), ("Ix", Ix), ("Iz", Iz)):
        if val is not None:
            base = getattr(cond, key)
            lo, hi = (base / MAX_SCALE, base * MAX_SCALE) if math.isfinite(base) and base > 0 else (0.0, math.inf)
            ch[key] = _in_range(key, val, lo, hi, "kg m^2")
    derivs = dict(cond.derivatives)
    if derivatives:
        derivs.update({k: float(v) for k, v in derivatives.items()})
    if cond.form == "nondimensional":
        if xcg is not None:
            x0 = aircraft.geometry.xcg
            if x0 is None:
                raise ModelError("the aircraft gives no reference c.g. (geometry.xcg); vary 'dxcg' instead")
            derivs["Cm_alpha"] = derivs["Cm_alpha"] + derivs["CL_alpha"] * (float(xcg) - x0)
        co = dict(cond.coefficients)
        k = (m_new / cond.mass) * (cond.qbar / qbar)
        CL0, CD0 = co["CL"], co["CD"]
        CL1 = CL0 * k
        cd_min = derivs.get("CD0")
        if cd_min is not None and CL0 > 0 and CD0 > cd_min:
            CD1 = cd_min + (CD0 - cd_min) * (CL1 / CL0) ** 2
        else:
            CD1 = CD0
        co.update(CL=CL1, CD=CD1, CTx=CD1 + (co.get("CTx", CD0) - CD0) * k)
        ch["coefficients"] = co
        cla = derivs.get("CL_alpha", 0.0)
        if cla > 0:
            ch["alpha0"] = cond.alpha0 + (CL1 - CL0) / cla
    ch["derivatives"] = derivs
    return replace(cond, **ch)
