"""Controls-free linear models: elevator, rudder and aileron (or aileron tab) free on their hinges.

The hinge equations and participation factors are in :mod:`phugoid.core.controls_free`.

The hinge equation of each free surface is added as a degree of freedom to
the controls-fixed model of :mod:`phugoid.linear.forms` (XV-5A report, GE
R64FPD151, appendix 6.4; derivation in ``docs/controls-free.md``)::

    delta_ddot + (airframe angular acceleration about the hinge)
        = K_s C_h + HM / I_s,          K_s = q0 (S c)_s / I_s,

with rate derivatives normalised by c_s/(2 U0), c_s the surface's own
chord.  The surface data (hinge-moment derivatives by Mach number, area aft
of the hinge line, chord, inertia, tab gearing) come from the aircraft
file's ``[controls]`` table (``docs/aircraft-format.md``).

Models get two extra states per free surface, ``delta_X`` [rad] and
``delta_X_dot`` [rad/s] (X = e, r, a); the surface's deflection input is
replaced by the applied hinge moment ``<surface>_hinge_moment`` [N m].
:func:`phugoid.find_modes` names the control-surface modes ``elevator``,
``rudder`` and ``aileron`` (via :func:`phugoid.linear.modes.surface_modes`).

>>> import phugoid
>>> from phugoid.linear.controls_free import free_longitudinal_model
>>> ac = phugoid.load_aircraft("xv5a")
>>> t = phugoid.find_modes(free_longitudinal_model(ac, "m06_sl"))
>>> round(t["elevator"].eigenvalue.real, 1)  # XV-5A Table 3.9: -77.4
-77.4
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.aircraft import Aircraft, FlightCondition, names_the_aircraft
from phugoid.core import controls_free as CF
from phugoid.errors import DataError, ModelError
from phugoid.linear.model import LinearModel
from phugoid.surfaces import SURFACE_STATES, Controls, HingeSurface
from phugoid.linear.forms import longitudinal_model
from phugoid.linear.forms import lateral_model

SURFACES = tuple(SURFACE_STATES)
LON_FREE_FORMS = ("napolitano", "stability", "body", "hybrid")
LAT_FREE_FORMS = ("beta", "v")


def controls_data(aircraft: Aircraft) -> Controls:
    """The aircraft's ``[controls]`` table, validated and converted to SI.

    Raises
    ------
    DataError
        No ``[controls]`` table, or an invalid one (unknown key, wrong type ...).
    """
    if aircraft.controls is None:
        raise DataError("no [controls] table: controls-free and aeroelastic analyses need the "
                        "hinge-moment data of docs/aircraft-format.md", source=aircraft.path or aircraft.name,
                        key="controls")
    return aircraft.controls


def _resolve(aircraft, condition) -> FlightCondition:
    if isinstance(condition, FlightCondition):
        return condition
    return aircraft.condition(condition)


def _need(cond, aircraft, what):
    for key in ("V", "qbar", "mach"):
        v = getattr(cond, key)
        if not math.isfinite(v):
            raise ModelError(f"{aircraft.path or aircraft.name}: condition '{cond.name}': {what} needs "
                             f"'{key}' (give altitude and mach or V)")


def _lon_T(form, V, alpha0):
    """x_form = T x for x = stability-axis (u, w, q, theta)."""
    if form == "stability":
        return np.eye(4), ("u", "w", "q", "theta"), ("m/s", "m/s", "rad/s", "rad")
    if form == "napolitano":
        return np.diag([1.0, 1.0 / V, 1.0, 1.0]), ("u", "alpha", "q", "theta"), ("m/s", "rad", "rad/s", "rad")
    if form == "hybrid":
        T = np.array([[1, 0, 0, 0], [0, -1 / V, 0, 1], [0, 0, 1, 0], [0, 1 / V, 0, 0]], dtype=float)
        return T, ("V", "gamma", "q", "alpha"), ("m/s", "rad", "rad/s", "rad")
    c, s = math.cos(alpha0), math.sin(alpha0)
    T = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float)
    return T, ("u", "w", "q", "theta"), ("m/s", "m/s", "rad/s", "rad")


def _finish(base, A, B, inputs, input_units, surfaces, T4, states4, units4, form):
    n_extra = A.shape[0] - 4
    T = np.eye(A.shape[0])
    T[:4, :4] = T4
    Ti = np.linalg.inv(T)
    states, units = list(states4), list(units4)
    for s in surfaces:
        st, sd, _ = SURFACE_STATES[s]
        states += [st, sd]
        units += ["rad", "rad/s"]
    assert len(states) == 4 + n_extra
    return LinearModel(T @ A @ Ti, T @ B, tuple(states), tuple(units), tuple(inputs), tuple(input_units),
                       axes=base.axes, form=f"{form}+free-{'-'.join(surfaces)}", V0=base.V0, g=base.g,
                       name=base.name, rho=base.rho)


def _augment(A, B, inputs, input_units, surf: HingeSurface, rows, where):
    name = surf.name
    if name not in inputs:
        raise ModelError(f"{where}: the {name} has no effect on the airframe in this condition "
                         f"(no {name} derivatives such as "
                         f"{'CL_de, Cm_de' if name == 'elevator' else ('Cl_da' if name == 'aileron' else 'CY_dr, Cn_dr')}"
                         "); a free surface needs them")
    col = list(inputs).index(name)
    h, d, c, Hd, Hdd = rows
    A, B = CF.augment(A, B, col, h, d, c, Hd, Hdd, inertia=surf.inertia, gearing=surf.gearing)
    others = [j for j in range(len(inputs)) if j != col]
    return (A, B, [inputs[j] for j in others] + [f"{name}_hinge_moment"],
            [input_units[j] for j in others] + ["N m"])


@names_the_aircraft
def free_longitudinal_model(aircraft: Aircraft, condition=None, *, form: str = "napolitano",
                            controls: Controls | None = None) -> LinearModel:
    """The longitudinal model with the elevator free on its hinge (6th order).

    Parameters
    ----------
    aircraft : Aircraft
    condition : str or FlightCondition
    form : str
        Airframe states as in :func:`phugoid.longitudinal_model`:
        ``"napolitano"`` (u, alpha, q, theta), ``"stability"``, ``"body"``
        (u, w, q, theta) or ``"hybrid"`` (V, gamma, q, alpha); then
        ``delta_e`` [rad], ``delta_e_dot`` [rad/s] (trailing edge down positive).
    controls : Controls, optional
        Hinge data; default :func:`controls_data` of ``aircraft``.

    Returns
    -------
    LinearModel
        Inputs: the controls-fixed inputs other than the elevator, then
        ``elevator_hinge_moment`` [N m] (positive trailing edge down).

    Notes
    -----
    XV-5A report appendix 6.4, fourth longitudinal equation: delta_e_ddot +
    theta_ddot = H_u u + H_alphadot w_dot/U0 + H_alpha w/U0 + H_q q + H_qdot q_dot
    + H_deltadot delta_e_dot + H_delta delta_e, H = K_e C_h (static) and
    K_e c_e/(2 U0) C_h (rates), K_e = q0 (S c)_e / I_e.  Derivation and the
    locked-surface reduction: ``docs/controls-free.md``.
    """

    cond = _resolve(aircraft, condition)
    if form not in LON_FREE_FORMS:
        raise ModelError(f"unknown form '{form}' for a controls-free longitudinal model; expected one of "
                         f"{', '.join(LON_FREE_FORMS)}")
    where = f"{aircraft.path or aircraft.name}: condition '{cond.name}'"
    _need(cond, aircraft, "the free-elevator model")
    controls = controls if controls is not None else controls_data(aircraft)
    surf = controls.surface("elevator", where=aircraft.path or aircraft.name)
    base = longitudinal_model(aircraft, cond, form="stability")
    ch = surf.at(cond.mach)
    if ch.get("Ch_mach", 0.0) and not math.isfinite(cond.a):
        raise ModelError(f"{where}: 'Ch_mach' needs the speed of sound (give the altitude)")
    K = CF.hinge_constant(cond.qbar, surf.area, surf.chord, surf.inertia)
    rows = CF.elevator_hinge_rows(ch, K=K, chord=surf.chord, U0=cond.V,
                                  a=cond.a if math.isfinite(cond.a) else 1.0)
    A, B, inputs, units = _augment(base.A, base.B, base.inputs, base.input_units, surf, rows, where)
    T4, st4, un4 = _lon_T(form, cond.V, cond.alpha0)
    return _finish(base, A, B, inputs, units, ("elevator",), T4, st4, un4, form)


@names_the_aircraft
def free_lateral_model(aircraft: Aircraft, condition=None, *, surfaces=("rudder",), form: str = "beta",
                       controls: Controls | None = None) -> LinearModel:
    """The lateral-directional model with the rudder and/or the aileron (tab) free.

    Parameters
    ----------
    aircraft : Aircraft
    condition : str or FlightCondition
    surfaces : str or sequence of str
        ``"rudder"``, ``"aileron"`` or both (each adds two states, in the order given).
    form : str
        ``"beta"`` (beta, p, r, phi) or ``"v"`` (v, p, r, phi), stability axes;
        then ``delta_r``/``delta_r_dot`` (trailing edge left positive) and/or
        ``delta_a``/``delta_a_dot`` (differential aileron delta_aL - delta_aR, the
        deflection that C_l_da multiplies).
    controls : Controls, optional

    Returns
    -------
    LinearModel
        Inputs: the remaining controls-fixed inputs, then one
        ``<surface>_hinge_moment`` [N m] per free surface (on the tab for a
        tab-driven aileron).

    Notes
    -----
    XV-5A report appendix 6.4, fourth (rudder) and fifth (aileron) lateral
    equations.  With ``free = "tab"`` the aileron follows its tab,
    delta_a = G delta_t (G = d delta_a/d delta_t, -2.0 for the XV-5A), and the
    tab hinge-moment derivatives are the differential ones (left minus right
    tab), as the report's C_h_t_beta = -2 Gamma C_h_t_alpha implies.
    """

    cond = _resolve(aircraft, condition)
    if isinstance(surfaces, str):
        surfaces = (surfaces,)
    surfaces = tuple(surfaces)
    if not surfaces:
        raise ModelError("free_lateral_model needs at least one free surface ('rudder' or 'aileron')")
    for s in surfaces:
        if s not in ("rudder", "aileron"):
            raise ModelError(f"'{s}' is not a lateral control surface; expected 'rudder' or 'aileron'")
    if len(set(surfaces)) != len(surfaces):
        raise ModelError(f"surface given twice: {', '.join(surfaces)}")
    if form not in LAT_FREE_FORMS:
        raise ModelError(f"unknown form '{form}' for a controls-free lateral model; expected one of "
                         f"{', '.join(LAT_FREE_FORMS)}")
    where = f"{aircraft.path or aircraft.name}: condition '{cond.name}'"
    _need(cond, aircraft, "the controls-free lateral model")
    controls = controls if controls is not None else controls_data(aircraft)
    base = lateral_model(aircraft, cond, form="v")
    A, B, inputs, units = base.A, base.B, list(base.inputs), list(base.input_units)
    for s in surfaces:
        surf = controls.surface(s, where=aircraft.path or aircraft.name)
        ch = surf.at(cond.mach)
        K = CF.hinge_constant(cond.qbar, surf.area, surf.chord, surf.inertia)
        rows = CF.lateral_hinge_rows(ch, K=K, chord=surf.chord, U0=cond.V,
                                     axis="yaw" if s == "rudder" else "none", gearing=surf.gearing)
        A, B, inputs, units = _augment(A, B, inputs, units, surf, rows, where)
    V = cond.V
    if form == "beta":
        T4, st4 = np.diag([1.0 / V, 1.0, 1.0, 1.0]), ("beta", "p", "r", "phi")
    else:
        T4, st4 = np.eye(4), ("v", "p", "r", "phi")
    un4 = ("rad" if form == "beta" else "m/s", "rad/s", "rad/s", "rad")
    return _finish(base, A, B, inputs, units, surfaces, T4, st4, un4, form)


@names_the_aircraft
def controls_free_model(aircraft: Aircraft, condition=None, *, free, form: str | None = None,
                        controls: Controls | None = None) -> LinearModel:
    """Controls-free model for ``free`` = ``"elevator"``, ``"rudder"``, ``"aileron"`` (or a sequence
    of lateral surfaces); ``form`` defaults to ``"napolitano"`` / ``"beta"``."""
    names = (free,) if isinstance(free, str) else tuple(free)
    for s in names:
        if s not in SURFACES:
            raise ModelError(f"unknown control surface '{s}'; expected one of {', '.join(SURFACES)}")
    axes = {SURFACE_STATES[s][2] for s in names}
    if len(axes) != 1:
        raise ModelError("free surfaces must all belong to one axis (elevator: longitudinal; "
                         "rudder, aileron: lateral)")
    if axes == {"longitudinal"}:
        return free_longitudinal_model(aircraft, condition, form=form or "napolitano", controls=controls)
    return free_lateral_model(aircraft, condition, surfaces=names, form=form or "beta", controls=controls)


# ---------------------------------------------------------------------------
# Mode naming hook used by phugoid.linear.modes.find_modes
