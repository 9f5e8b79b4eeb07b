"""A nonlinear simulation as a :class:`~phugoid.linear.timehistory.TimeHistory` of perturbations.

:func:`as_history` turns the absolute states of
:func:`phugoid.nonlinear.simulate.simulate_nonlinear` into perturbations from
the trim trajectory (:func:`nominal`: constant dynamic states, positions and,
in a turn, heading moving with their trim rates) and adds the derived outputs
of :func:`derived_outputs` (V, alpha, beta, theta, gamma, h and the normal
load factor n_z), with the column names of the linear responses.  The state
derivatives the load factor needs come from the model's right-hand side
(the equations of motion through :class:`~phugoid.nonlinear.model.NonlinearModel`,
or its compiled form), passed in by the caller.
"""
from __future__ import annotations

import numpy as np

from phugoid.linear.timehistory import TimeHistory
from phugoid.nonlinear.aero import LAT_AERO_CONTROLS, LON_AERO_CONTROLS
from phugoid.nonlinear.model import FORMS, UNITS

__all__ = ["as_history", "derived_outputs", "nominal", "POSITIONS"]

#: state columns that move along the trim trajectory (positions, and heading in a turn)
POSITIONS = {"body6": (4, 5), "hybrid6": (4, 5), "full": (3, 4, 5, 11)}
#: the altitude column of each form and its sign (altitude = sign * state)
ALTITUDE = {"body6": (5, -1.0), "hybrid6": (5, 1.0), "full": (5, -1.0)}


def derived_outputs(form, X, Xd, g):
    """Absolute V, alpha, beta, theta, gamma, h and n_z [g] for states X (N, n) with derivatives Xd.

    Notes
    -----
    Normal load factor, longitudinal forms: n_z = (V gamma_dot + g cos(gamma)) / g
    (Stengel (2014a)); 12 states: the specific force along -z of the stability
    axes in g, from u_dot - r v + q w - g H_31 and w_dot - q u + p v - g H_33
    (H the body-to-earth direction cosines, :func:`phugoid.core.eom.body_to_earth`:
    H_31 = -sin(theta), H_33 = cos(phi) cos(theta)), and the flight-path angle from
    the earth-axis climb rate, gamma = asin(-z_dot / V), z_dot the state derivative.
    """
    cols = {}
    if form.startswith("hybrid"):
        V, gam, al = X[:, 0], X[:, 1], X[:, 3]
        cols.update(V=V, alpha=al, theta=gam + al, gamma=gam)
        if form == "hybrid6":
            cols["h"] = X[:, 5]
        gd = Xd[:, 1]
    elif form.startswith("body"):
        u, w, th = X[:, 0], X[:, 1], X[:, 3]
        V, al = np.hypot(u, w), np.arctan2(w, u)
        cols.update(V=V, alpha=al, theta=th, gamma=th - al)
        if form == "body6":
            cols["h"] = -X[:, 5]
        ad = (u * Xd[:, 1] - w * Xd[:, 0]) / (u * u + w * w)
        gd = Xd[:, 3] - ad  # gamma_dot = theta_dot - alpha_dot (states u, w, q, theta)
    else:
        u, v, w = X[:, 0], X[:, 1], X[:, 2]
        V = np.sqrt(u * u + v * v + w * w)
        th = X[:, 10]
        st, cfct = np.sin(th), np.cos(X[:, 9]) * np.cos(th)
        zd = Xd[:, 5]               # z_dot of the equations: eom.earth_velocity, z component
        al = np.arctan2(w, u)
        cols.update(V=V, alpha=al, beta=np.arcsin(v / V), theta=th,
                    gamma=np.arcsin(np.clip(-zd / V, -1, 1)), h=-X[:, 5])
        ax = Xd[:, 0] - X[:, 8] * v + X[:, 7] * w + g * st
        az = Xd[:, 2] - X[:, 7] * u + X[:, 6] * v - g * cfct
        Vp = np.hypot(u, w)             # cos(alpha) = u / Vp, sin(alpha) = w / Vp
        cols["n_z"] = -(az * u - ax * w) / (g * Vp)
        return cols
    cols["n_z"] = (cols["V"] * gd + g * np.cos(cols["gamma"])) / g
    return cols


def nominal(form, Xtrim, xd_trim, t, turn_rate):
    """The trim trajectory (N, n): constant dynamic states, positions (and heading) moving with the trim rates.

    ``xd_trim`` is the state derivative at the trim point.
    """
    Xn = np.repeat(Xtrim[None, :], t.size, axis=0)
    for i, col in nominal_columns(form, Xtrim, xd_trim, t, turn_rate).items():
        Xn[:, i] = col
    return Xn


def _moves_in_altitude(form, xd_trim) -> bool:
    """Whether the altitude changes along the trim trajectory (a climb or descent of a 6- or 12-state form)."""
    return form in ALTITUDE and xd_trim[ALTITUDE[form][0]] != 0.0


def nominal_columns(form, Xtrim, xd_trim, t, turn_rate):
    """{column: samples} of the states that move along the trim trajectory (those of :func:`nominal`)."""
    if form not in POSITIONS:
        return {}
    tt = t - t[0]
    out = {}
    if form == "full" and turn_rate != 0.0:
        w = turn_rate
        vx, vy = xd_trim[3], xd_trim[4]
        s_, c_ = np.sin(w * tt), np.cos(w * tt)
        out[3] = Xtrim[3] + (vx * s_ + vy * (c_ - 1.0)) / w
        out[4] = Xtrim[4] + (vx * (1.0 - c_) + vy * s_) / w
        out[5] = Xtrim[5] + xd_trim[5] * tt
        out[11] = Xtrim[11] + w * tt
        return out
    for i in POSITIONS[form]:
        out[i] = Xtrim[i] + xd_trim[i] * tt
    return out


def as_history(name, model, form, t, X, Xd, Xtrim, xd_trim, U, Utrim, inputs_names, wind_names, wind_vals, point,
               meta, f_nominal):
    """The :class:`TimeHistory` of a simulation: states X (N, n) and their derivatives Xd.

    ``f_nominal(rows)`` is the still-air derivative with the trim inputs.
    """
    states = FORMS[form]
    g = model.g
    if _moves_in_altitude(form, xd_trim):
        Xn = nominal(form, Xtrim, xd_trim, t, point.turn_rate)
        dX = X - Xn
        der0 = derived_outputs(form, Xn, f_nominal(Xn), g)
    else:       # only positions (and heading) move along the trajectory: no (N, n) nominal array
        dX = X - Xtrim
        Xn1 = Xtrim[None, :]
        one = derived_outputs(form, Xn1, f_nominal(Xn1), g)
        der0 = {k: v[0] for k, v in one.items()}
        cols = nominal_columns(form, Xtrim, xd_trim, t, point.turn_rate)
        for i, col in cols.items():
            dX[:, i] = X[:, i] - col
        if "h" in der0:
            ic, sign = ALTITUDE[form]
            der0["h"] = sign * cols[ic] if ic in cols else der0["h"]
    der = derived_outputs(form, X, Xd, g)
    out_names = [k for k in ("V", "alpha", "beta", "theta", "gamma", "n_z", "h") if k in der and k not in states]
    meta["absolute_states"] = X
    outs = np.empty((t.size, len(out_names)))
    for j, k in enumerate(out_names):
        np.subtract(der[k], der0[k], out=outs[:, j])
    out_units = tuple("g" if k == "n_z" else UNITS[k] for k in out_names)
    in_names = tuple(inputs_names) + tuple(wind_names)
    ins = np.empty((t.size, len(in_names)))
    for j in range(len(inputs_names)):
        np.subtract(U[:, j], Utrim[j], out=ins[:, j])
    for j, v in enumerate(wind_vals):
        ins[:, len(inputs_names) + j] = v
    in_units = tuple("-" if n == "throttle" else ("rad" if n in LON_AERO_CONTROLS + LAT_AERO_CONTROLS
                                                  or n.endswith("_wind") and n[0] in "ab" else "m/s")
                     for n in in_names)
    return TimeHistory(t=t, states=dX, outputs=outs, inputs=ins, state_names=states,
                       state_units=tuple(UNITS[s] for s in states), output_names=tuple(out_names),
                       output_units=out_units, input_names=in_names, input_units=in_units, name=name,
                       V0=float(point.V), meta=meta)
