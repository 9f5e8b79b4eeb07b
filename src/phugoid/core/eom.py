"""Nonlinear rigid-body equations of motion (flat earth, symmetric aircraft).

Plain functions of the state components and the applied forces and moments,
SI units and radians.  Every function accepts Python floats (then it uses
:mod:`math`, fast for one trajectory) or numpy arrays of any broadcastable
shape (one element per flight condition or per perturbation, for batched
trim and linearisation) and returns a tuple of state derivatives.

Three forms (Stengel (2012) and Stengel (2014b)):

``body_longitudinal``
    (u, w, q, theta) and optionally range x and altitude z (down), body axes.
``hybrid_longitudinal``
    (V, gamma, q, alpha) with the thrust at incidence ``i`` to the body x
    axis, optionally range x and height h.
``rigid_body``
    the 12 states (u, v, w, x, y, z, p, q, r, phi, theta, psi) with I_xz.

Angle-of-attack-rate terms
--------------------------
Aerodynamic forces that depend on alpha_dot (downwash lag, C_L_alphadot,
C_m_alphadot) make the equations implicit in the state derivative.  Each
function takes the force and moment *per unit alpha_dot* (``X_ad`` ... [N s]
or [N m s]), assumed constant over the step (they are linear in alpha_dot in
every aerodynamic model of phugoid), and solves the implicit equation exactly:
alpha_dot is one scalar, so the solve is a division.  With the ``*_ad``
arguments left at 0 the equations are the explicit textbook ones.

The alpha_dot of these terms is the rate of the *air-relative* angle of
attack, the one the forces depend on.  The states are earth-relative; in a
wind, pass the air-relative velocity as well (``u_air``, ``w_air`` of the
body forms, ``V_air`` with ``eps`` of the hybrid form).  In a steady uniform
wind the air-relative velocity obeys the same equations as the
earth-relative one in still air (the wind's body components turn with the
body: d/dt of the wind in body axes is -omega x wind), so for the same
air-relative state the air-relative derivatives do not depend on the wind.

Sign conventions: body x forward, y right, z down; earth x north (forward
for the longitudinal forms), z down; the product of inertia
I_xz = integral of x z dm enters the inertia tensor as -I_xz (Etkin & Reid,
*Dynamics of Flight*, 3rd ed., eq. 4.5,4 ff.).
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["body_longitudinal", "hybrid_longitudinal", "rigid_body", "euler_rates",
           "earth_velocity", "body_to_earth", "hybrid_from_body", "body_from_hybrid",
           "rotational_accelerations", "stability_wind_to_earth"]


def _zero(*values) -> bool:
    """True when every value is a Python/numpy scalar equal to 0 (nothing to solve)."""
    return all(isinstance(v, (float, int)) and v == 0 for v in values)


def _ns(*values):
    """:mod:`math` when every value is a Python (or numpy) scalar float, else :mod:`numpy`."""
    for v in values:
        if not isinstance(v, (float, int)):
            return np
    return math


# ---------------------------------------------------------------------------
# kinematics
# ---------------------------------------------------------------------------

def euler_rates(p, q, r, phi, theta):
    """Euler-angle rates (phi_dot, theta_dot, psi_dot) [rad/s] from body rates.

    Parameters
    ----------
    p, q, r : float or array
        Body-axis angular rates [rad/s].
    phi, theta : float or array
        Bank and pitch angles [rad] (|theta| < 90 deg).

    Notes
    -----
    Stengel (2014b), "Rate of change of angular position":
    phi_dot = p + (q sin phi + r cos phi) tan theta,
    theta_dot = q cos phi - r sin phi,
    psi_dot = (q sin phi + r cos phi) sec theta.
    """
    m = _ns(phi, theta)
    sp, cp, ct = m.sin(phi), m.cos(phi), m.cos(theta)
    qr = q * sp + r * cp
    return p + qr * m.tan(theta), q * cp - r * sp, qr / ct


def body_to_earth(phi, theta, psi):
    """Direction-cosine matrix H (earth components = H @ body components), shape (..., 3, 3).

    Parameters
    ----------
    phi, theta, psi : float or array
        Euler angles [rad], 3-2-1 sequence.

    Notes
    -----
    Stengel (2014b), "Rate of change of translational position".
    """
    phi, theta, psi = np.broadcast_arrays(np.asarray(phi, float), np.asarray(theta, float),
                                          np.asarray(psi, float))
    sf, cf, st, ct, ss, cs = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta), np.sin(psi), np.cos(psi)
    H = np.stack([
        np.stack([ct * cs, -cf * ss + sf * st * cs, sf * ss + cf * st * cs], axis=-1),
        np.stack([ct * ss, cf * cs + sf * st * ss, -sf * cs + cf * st * ss], axis=-1),
        np.stack([-st, sf * ct, cf * ct], axis=-1)], axis=-2)
    return H


def earth_velocity(u, v, w, phi, theta, psi):
    """Earth-axis velocity (x_dot, y_dot, z_dot) [m/s] from body velocity (u, v, w) [m/s].

    Notes
    -----
    Stengel (2014b): x_dot = cos(theta) cos(psi) u + (-cos(phi) sin(psi) + sin(phi)
    sin(theta) cos(psi)) v + (sin(phi) sin(psi) + cos(phi) sin(theta) cos(psi)) w,
    and likewise for y and z (z down).
    """
    m = _ns(phi, theta, psi)
    sf, cf, st, ct, ss, cs = m.sin(phi), m.cos(phi), m.sin(theta), m.cos(theta), m.sin(psi), m.cos(psi)
    xd = ct * cs * u + (-cf * ss + sf * st * cs) * v + (sf * ss + cf * st * cs) * w
    yd = ct * ss * u + (cf * cs + sf * st * ss) * v + (-sf * cs + cf * st * ss) * w
    zd = -st * u + sf * ct * v + cf * ct * w
    return xd, yd, zd


def stability_wind_to_earth(dw, gamma0: float):
    """Earth-axis wind from components along the trim stability axes.

    Parameters
    ----------
    dw : array_like, shape (..., 2) or (..., 3)
        Wind along the trim velocity (positive forward), [to the right,] and
        normal to it (positive down) [m/s]: (u_wind, w_wind) or (u_wind,
        v_wind, w_wind); these directions are fixed in the earth (heading 0).
    gamma0 : float
        Trim flight-path angle [rad].

    Returns
    -------
    ndarray, the shape of ``dw``
        (x forward, [y right,] z down) earth-axis wind [m/s].
    """
    dw = np.asarray(dw, dtype=float)
    cg, sg = math.cos(gamma0), math.sin(gamma0)
    if dw.shape[-1] == 3:
        uw, vw, ww = dw[..., 0], dw[..., 1], dw[..., 2]
        return np.stack([uw * cg + ww * sg, vw, -uw * sg + ww * cg], axis=-1)
    uw, ww = dw[..., 0], dw[..., 1]
    return np.stack([uw * cg + ww * sg, -uw * sg + ww * cg], axis=-1)


def rotational_accelerations(p, q, r, L, M, N, *, Ix, Iy, Iz, Ixz):
    """Body angular accelerations (p_dot, q_dot, r_dot) [rad/s^2] from moments [N m].

    Parameters
    ----------
    p, q, r : float or array
        Body rates [rad/s].
    L, M, N : float or array
        Rolling, pitching and yawing moments about the c.g., body axes [N m].
    Ix, Iy, Iz, Ixz : float
        Body-axis moments and product of inertia [kg m^2] (I_xy = I_yz = 0).

    Notes
    -----
    Euler's equations I w_dot + w x (I w) = M with the inertia tensor
    [[Ix, 0, -Ixz], [0, Iy, 0], [-Ixz, 0, Iz]], solved for the rates
    (Stevens & Lewis, *Aircraft Control and Simulation*, 2nd ed., section 1.5;
    Stengel (2014b), "Rate of change of angular velocity"):
    Gamma = Ix Iz - Ixz^2,
    p_dot = (Iz L' + Ixz N') / Gamma, r_dot = (Ixz L' + Ix N') / Gamma with
    L' = L + q (Ixz p + (Iy - Iz) r), N' = N + q ((Ix - Iy) p - Ixz r), and
    q_dot = (M - (Ix - Iz) p r - Ixz (p^2 - r^2)) / Iy.
    The extracted text of Stengel (2014b) used for phugoid has lost the sign
    of the q-coupling group of its r_dot line; the expression here is derived directly from Euler's
    equations (tests/test_eom.py checks energy and angular-momentum
    conservation in torque-free motion).
    """
    gam = Ix * Iz - Ixz * Ixz
    Lp = L + q * (Ixz * p + (Iy - Iz) * r)
    Np = N + q * ((Ix - Iy) * p - Ixz * r)
    pd = (Iz * Lp + Ixz * Np) / gam
    rd = (Ixz * Lp + Ix * Np) / gam
    qd = (M - (Ix - Iz) * p * r - Ixz * (p * p - r * r)) / Iy
    return pd, qd, rd


# ---------------------------------------------------------------------------
# longitudinal, body axes
# ---------------------------------------------------------------------------

def _alpha_dot(ua, wa, ua_dot0, wa_dot0, X_ad, Z_ad, mass):
    """Air-relative alpha_dot solved with the forces per unit alpha_dot [rad/s].

    alpha = atan(w_a/u_a), so alpha_dot = (u_a w_a_dot - w_a u_a_dot)/(u_a^2 + w_a^2)
    with u_a_dot = u_a_dot0 + X_ad alpha_dot/m, w_a_dot = w_a_dot0 + Z_ad alpha_dot/m: one
    linear equation in alpha_dot.
    """
    V2 = ua * ua + wa * wa
    ad0 = (ua * wa_dot0 - wa * ua_dot0) / V2
    return ad0 / (1.0 - (ua * Z_ad - wa * X_ad) / (mass * V2))


def body_longitudinal(u, w, q, theta, X, Z, M, *, mass, Iy, g, X_ad=0.0, Z_ad=0.0, M_ad=0.0,
                      u_air=None, w_air=None):
    """Longitudinal equations in body axes.

    Parameters
    ----------
    u, w : float or array
        Body-axis velocity components of the c.g. relative to the earth [m/s].
    q : float or array
        Pitch rate [rad/s].
    theta : float or array
        Pitch attitude [rad].
    X, Z, M : float or array
        Aerodynamic plus thrust force along body x, z [N] and pitching moment
        [N m], evaluated with alpha_dot = 0.
    mass : float or array
        Mass [kg].
    Iy : float or array
        Pitch moment of inertia [kg m^2].
    g : float
        Gravitational acceleration [m/s^2].
    X_ad, Z_ad, M_ad : float or array
        Force [N s/rad] and moment [N m s/rad] per unit alpha_dot.
    u_air, w_air : float or array, optional
        Body-axis velocity relative to the air [m/s], in a steady uniform
        wind; default (still air) ``u``, ``w``.

    Returns
    -------
    tuple
        (u_dot, w_dot, q_dot, theta_dot, x_dot, z_dot): accelerations
        [m/s^2], [rad/s^2], rates [rad/s] and the earth-axis velocity of the
        c.g. [m/s] (z down).

    Notes
    -----
    Stengel (2012), "6th-order longitudinal equations of motion":
    u_dot = X/m - g sin(theta) - q w, w_dot = Z/m + g cos(theta) + q u,
    x_dot = cos(theta) u + sin(theta) w, z_dot = -sin(theta) u + cos(theta) w,
    q_dot = M/I_yy, theta_dot = q.  With the air-relative angle of attack
    alpha = atan(w_a/u_a), alpha_dot = (u_a w_a_dot - w_a u_a_dot)/(u_a^2 + w_a^2)
    is solved together with the forces that depend on it, where (steady
    wind) u_a_dot = X/m - g sin(theta) - q w_a and w_a_dot = Z/m + g cos(theta) + q u_a.
    """
    m = _ns(theta)
    st, ct = m.sin(theta), m.cos(theta)
    ud = X / mass - g * st - q * w
    wd = Z / mass + g * ct + q * u
    qd = M / Iy
    if not _zero(X_ad, Z_ad, M_ad):
        if u_air is None:
            ad = _alpha_dot(u, w, ud, wd, X_ad, Z_ad, mass)
        else:
            ua, wa = u_air, w_air
            ad = _alpha_dot(ua, wa, X / mass - g * st - q * wa, Z / mass + g * ct + q * ua, X_ad, Z_ad, mass)
        ud = ud + X_ad * ad / mass
        wd = wd + Z_ad * ad / mass
        qd = qd + M_ad * ad / Iy
    return ud, wd, qd, q, ct * u + st * w, -st * u + ct * w


# ---------------------------------------------------------------------------
# longitudinal, hybrid (V, gamma, q, alpha)
# ---------------------------------------------------------------------------

def hybrid_longitudinal(V, gamma, q, alpha, T, D, L, M, *, mass, Iy, g, thrust_incidence=0.0,
                        D_ad=0.0, L_ad=0.0, M_ad=0.0, eps=0.0, V_air=None):
    """Stengel's hybrid longitudinal equations.

    Parameters
    ----------
    V : float or array
        Speed of the c.g. relative to the earth [m/s].
    gamma : float or array
        Flight-path angle [rad].
    q : float or array
        Pitch rate [rad/s].
    alpha : float or array
        Angle of attack of the body x axis to the earth-relative velocity [rad].
    T : float or array
        Thrust [N], along a line at ``thrust_incidence`` above the body x axis.
    D, L : float or array
        Drag and lift [N], along and normal to the air-relative velocity,
        evaluated with alpha_dot = 0.
    M : float or array
        Pitching moment, aerodynamic plus thrust [N m].
    mass, Iy, g : float
        Mass [kg], pitch inertia [kg m^2], gravity [m/s^2].
    thrust_incidence : float
        Stengel's i: angle of the thrust line above the body x axis [rad];
        the thrust makes the angle alpha + i with the velocity.
    D_ad, L_ad, M_ad : float or array
        Drag, lift [N s/rad] and moment [N m s/rad] per unit alpha_dot of the
        air-relative angle of attack.
    eps : float or array
        Angle from the earth-relative to the air-relative velocity [rad]
        (a wind normal to the flight path; 0 in still air): the lift and drag
        vectors are turned by it.
    V_air : float or array, optional
        Speed relative to the air [m/s], in a steady uniform wind; default
        (still air) ``V``.

    Returns
    -------
    tuple
        (V_dot, gamma_dot, q_dot, alpha_dot, x_dot, h_dot) [m/s^2, rad/s,
        rad/s^2, rad/s, m/s, m/s] (h up).

    Notes
    -----
    Stengel (2012), "Hybrid longitudinal equations of motion":
    V_dot = [T cos(alpha + i) - D - m g sin(gamma)] / m,
    gamma_dot = [T sin(alpha + i) + L - m g cos(gamma)] / (m V),
    q_dot = M / I_yy, alpha_dot = q - gamma_dot; and x_dot = V cos(gamma),
    h_dot = V sin(gamma).  The alpha_dot terms are solved exactly: in still
    air alpha_dot = (q - gamma_dot_0) / (1 + L_ad / (m V)).  In a steady
    wind the forces see the air-relative angle of attack, whose rate is
    q minus the turning rate of the air-relative velocity,
    (V gamma_dot cos(eps) - V_dot sin(eps)) / V_air (the wind is constant, so
    the air-relative velocity changes as the earth-relative one does).
    """
    m = _ns(V, gamma, alpha)
    sg, cg = m.sin(gamma), m.cos(gamma)
    ai = alpha + thrust_incidence
    still = _zero(eps) and V_air is None
    if still:
        Ft = T * m.cos(ai) - D
        Fn = T * m.sin(ai) + L
    else:
        se, ce = m.sin(eps), m.cos(eps)
        Ft = T * m.cos(ai) - D * ce - L * se
        Fn = T * m.sin(ai) + L * ce - D * se
    Vd = Ft / mass - g * sg
    gd = (Fn / mass - g * cg) / V
    qd = M / Iy
    ad = q - gd
    if not _zero(L_ad, D_ad, M_ad):
        if still:
            ad = ad / (1.0 + L_ad / (mass * V))
            gd = q - ad
            Vd = Vd - D_ad * ad / mass
            qd = qd + M_ad * ad / Iy
        else:
            Va = V if V_air is None else V_air
            # V_dot = Vd + aV ada, gamma_dot = gd + ag ada, ada = q - (V gamma_dot ce - V_dot se) / Va
            aV = -(D_ad * ce + L_ad * se) / mass
            ag = (L_ad * ce - D_ad * se) / (mass * V)
            ada = (q - (V * gd * ce - Vd * se) / Va) / (1.0 + (V * ag * ce - aV * se) / Va)
            Vd = Vd + aV * ada
            gd = gd + ag * ada
            qd = qd + M_ad * ada / Iy
            ad = q - gd
    return Vd, gd, qd, ad, V * cg, V * sg


def hybrid_from_body(u, w, theta):
    """(V [m/s], gamma [rad], alpha [rad]) from body velocity (u, w) [m/s] and pitch theta [rad]."""
    m = _ns(u, w)
    alpha = m.atan2(w, u)
    return m.sqrt(u * u + w * w), theta - alpha, alpha


def body_from_hybrid(V, gamma, alpha):
    """(u, w [m/s], theta [rad]) from (V [m/s], gamma, alpha [rad])."""
    m = _ns(V, alpha)
    return V * m.cos(alpha), V * m.sin(alpha), gamma + alpha


# ---------------------------------------------------------------------------
# full rigid body, 12 states
# ---------------------------------------------------------------------------

def rigid_body(u, v, w, p, q, r, phi, theta, psi, X, Y, Z, L, M, N, *, mass, Ix, Iy, Iz, Ixz, g,
               X_ad=0.0, Z_ad=0.0, M_ad=0.0, u_air=None, v_air=None, w_air=None):
    """The 12-state rigid-body equations (Stengel (2014b)).

    Parameters
    ----------
    u, v, w : float or array
        Body-axis velocity of the c.g. relative to the earth [m/s].
    p, q, r : float or array
        Body-axis angular rates [rad/s].
    phi, theta, psi : float or array
        Euler angles [rad].
    X, Y, Z : float or array
        Aerodynamic plus thrust forces, body axes [N], at alpha_dot = 0.
    L, M, N : float or array
        Moments about the c.g., body axes [N m], at alpha_dot = 0.
    mass [kg], Ix, Iy, Iz, Ixz [kg m^2], g [m/s^2] : float
    X_ad, Z_ad, M_ad : float or array
        Body x, z force [N s/rad] and pitching moment [N m s/rad] per unit
        alpha_dot (alpha = atan(w_a/u_a), air-relative).
    u_air, v_air, w_air : float or array, optional
        Body-axis velocity relative to the air [m/s], in a steady uniform
        wind; default (still air) ``u``, ``v``, ``w``.

    Returns
    -------
    tuple
        (u_dot, v_dot, w_dot, x_dot, y_dot, z_dot, p_dot, q_dot, r_dot,
        phi_dot, theta_dot, psi_dot), in the state order of Stengel (2014b).

    Notes
    -----
    Stengel (2014b), "Rigid-body equations":
    u_dot = X/m - g sin(theta) + r v - q w,
    v_dot = Y/m + g sin(phi) cos(theta) - r u + p w,
    w_dot = Z/m + g cos(phi) cos(theta) + q u - p v;
    rotational equations :func:`rotational_accelerations`; kinematics
    :func:`earth_velocity` and :func:`euler_rates`.  With v = p = r = phi =
    psi = 0 these reduce to :func:`body_longitudinal`.  The alpha_dot terms
    are solved with the air-relative velocity, whose rates in a steady wind
    are the same equations with (u_a, v_a, w_a) in the rate terms.
    """
    m = _ns(phi, theta)
    sf, cf, st, ct = m.sin(phi), m.cos(phi), m.sin(theta), m.cos(theta)
    ud = X / mass - g * st + r * v - q * w
    vd = Y / mass + g * sf * ct - r * u + p * w
    wd = Z / mass + g * cf * ct + q * u - p * v
    pd, qd, rd = rotational_accelerations(p, q, r, L, M, N, Ix=Ix, Iy=Iy, Iz=Iz, Ixz=Ixz)
    if not _zero(X_ad, Z_ad, M_ad):
        if u_air is None:
            ad = _alpha_dot(u, w, ud, wd, X_ad, Z_ad, mass)
        else:
            ua, va, wa = u_air, v_air, w_air
            ad = _alpha_dot(ua, wa, X / mass - g * st + r * va - q * wa, Z / mass + g * cf * ct + q * ua - p * va,
                            X_ad, Z_ad, mass)
        ud = ud + X_ad * ad / mass
        wd = wd + Z_ad * ad / mass
        qd = qd + M_ad * ad / Iy
    xd, yd, zd = earth_velocity(u, v, w, phi, theta, psi)
    phid, thd, psid = euler_rates(p, q, r, phi, theta)
    return ud, vd, wd, xd, yd, zd, pd, qd, rd, phid, thd, psid
