"""Assemble linear state-space matrices from dimensional derivatives.

Everything broadcasts over leading array dimensions (one per flight
condition), so a whole envelope is built in one call; the ``*_scalar`` twins
evaluate the same rows in Python floats for one condition (no numpy call per
entry).  The equations are written with a mass matrix, E x_dot = A0 x + B0 u,
and E (block-triangular) is eliminated exactly in closed form, so the w_dot
(alpha_dot) and I_xz terms are kept without approximation.

Notes
-----
Longitudinal, axes with steady velocity (U0, W0) and pitch theta0 (Etkin &
Reid, *Dynamics of Flight*, 3rd ed., eq. 4.9,18 with X_w_dot kept)::

    m (u_dot + W0 q)        = X_u u + X_w w + X_q q + X_udot u_dot + X_wdot w_dot - m g cos(theta0) theta
    m (w_dot - U0 q)        = Z_u u + Z_w w + Z_q q + Z_udot u_dot + Z_wdot w_dot - m g sin(theta0) theta
    I_y q_dot               = M_u u + M_w w + M_q q + M_udot u_dot + M_wdot w_dot
    theta_dot               = q

Lateral (Etkin & Reid eq. 4.9,19)::

    m (v_dot + U0 r - W0 p) = Y_v v + Y_p p + Y_r r + m g cos(theta0) phi
    I_x p_dot - I_xz r_dot  = L_v v + L_p p + L_r r
    I_z r_dot - I_xz p_dot  = N_v v + N_p p + N_r r
    phi_dot                 = p + tan(theta0) r
    psi_dot                 = sec(theta0) r

In stability axes U0 = V, W0 = 0 and theta0 = gamma0.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.core.derivatives import ZeroDefault

LON_KEYS = ("Xu", "Xw", "Xq", "Xw_dot", "Zu", "Zw", "Zq", "Zw_dot", "Mu", "Mw", "Mq", "Mw_dot",
            "Xu_dot", "Zu_dot", "Mu_dot")
LAT_KEYS = ("Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr")


def _lon_rows(get, m, Iy, U0, W0, cth, sth, g, controls):
    """A (4 x 4) and B (4 x len(controls)) as flat row-major lists, the mass matrix eliminated in closed form.

    Every argument is a Python float or an array (the arithmetic broadcasts); ``get(key)`` returns a
    derivative (0 where absent); ``cth``, ``sth`` are cos and sin of theta0.

    Notes
    -----
    With the u rows R_X, R_Z, R_M of A0: (m - X_udot) u_dot - X_wdot w_dot = R_X and
    -Z_udot u_dot + (m - Z_wdot) w_dot = R_Z, so w_dot = (R_Z + Z_udot R_X/(m - X_udot))/den with
    den = m - Z_wdot - Z_udot X_wdot/(m - X_udot), u_dot = (R_X + X_wdot w_dot)/(m - X_udot) and
    q_dot = (R_M + M_udot u_dot + M_wdot w_dot)/I_y, theta_dot = q (Etkin & Reid eq. 4.9,18 solved
    exactly for the rates).  Without u-dot derivatives every operation gives the same float as the
    block-triangular elimination (adding 0.0).
    """
    xud, zud, mud = get("Xu_dot"), get("Zu_dot"), get("Mu_dot")
    xwd, mwd = get("Xw_dot"), get("Mw_dot")
    if xud.__class__ is float and zud.__class__ is float and mud.__class__ is float and not (xud or zud or mud):
        # no u-dot derivatives (the usual case, one condition in Python floats): the block-triangular
        # elimination, (m - Z_wdot) w_dot = R_Z, with the same floats and fewer operations
        den = m - get("Zw_dot")
        mg = m * g
        w0, w1, w2, w3 = get("Zu") / den, get("Zw") / den, (get("Zq") + m * U0) / den, -mg * sth / den
        A = [(get("Xu") + xwd * w0) / m, (get("Xw") + xwd * w1) / m, (get("Xq") - m * W0 + xwd * w2) / m,
             (-mg * cth + xwd * w3) / m,
             w0, w1, w2, w3,
             (get("Mu") + mwd * w0) / Iy, (get("Mw") + mwd * w1) / Iy, (get("Mq") + mwd * w2) / Iy,
             (0.0 + mwd * w3) / Iy,
             0.0, 0.0, 1.0, 0.0]
        bx, bw, bq = [], [], []
        for s in controls:
            x = get("Z_" + s) / den
            bx.append((get("X_" + s) + xwd * x) / m)
            bw.append(x)
            bq.append((get("M_" + s) + mwd * x) / Iy)
        return A, bx + bw + bq + [0.0] * len(controls)
    mx = m - xud
    den = m - get("Zw_dot") - zud * xwd / mx
    mg = m * g
    rx = (get("Xu"), get("Xw"), get("Xq") - m * W0, -mg * cth)
    rz = (get("Zu"), get("Zw"), get("Zq") + m * U0, -mg * sth)
    rm = (get("Mu"), get("Mw"), get("Mq"), 0.0)
    w = [(z + zud * x / mx) / den for x, z in zip(rx, rz)]
    u = [(x + xwd * wj) / mx for x, wj in zip(rx, w)]
    A = u + w + [(r + mud * uj + mwd * wj) / Iy for r, uj, wj in zip(rm, u, w)] + [0.0, 0.0, 1.0, 0.0]
    bx, bw, bq = [], [], []
    for s in controls:
        X = get("X_" + s)
        x = (get("Z_" + s) + zud * X / mx) / den
        ux = (X + xwd * x) / mx
        bx.append(ux)
        bw.append(x)
        bq.append((get("M_" + s) + mud * ux + mwd * x) / Iy)
    return A, bx + bw + bq + [0.0] * len(controls)


def _lat_rows(get, m, Ix, Iz, Ixz, U0, W0, cth, tth, g, controls):
    """A (5 x 5) and B (5 x len(controls)) as flat row-major lists, the mass matrix eliminated in closed form.

    Notes
    -----
    Etkin & Reid eq. 4.9,19: [[I_x, -I_xz], [-I_xz, I_z]] (p_dot, r_dot) = (L, N), so
    p_dot = (I_z L + I_xz N)/D and r_dot = (I_xz L + I_x N)/D with D = I_x I_z - I_xz^2;
    v_dot = (Y row)/m; phi_dot = p + tan(theta0) r; psi_dot = r/cos(theta0).
    """
    D = Ix * Iz - Ixz * Ixz
    Lv, Lp, Lr = get("Lv"), get("Lp"), get("Lr")
    Nv, Np, Nr = get("Nv"), get("Np"), get("Nr")
    A = [get("Yv") / m, (get("Yp") + m * W0) / m, (get("Yr") - m * U0) / m, m * g * cth / m, 0.0,
         (Iz * Lv + Ixz * Nv) / D, (Iz * Lp + Ixz * Np) / D, (Iz * Lr + Ixz * Nr) / D, 0.0, 0.0,
         (Ixz * Lv + Ix * Nv) / D, (Ixz * Lp + Ix * Np) / D, (Ixz * Lr + Ix * Nr) / D, 0.0, 0.0,
         0.0, 1.0, tth, 0.0, 0.0,
         0.0, 0.0, 1.0 / cth, 0.0, 0.0]
    bv, bp, br = [], [], []
    for s in controls:
        Ls, Ns = get("L_" + s), get("N_" + s)
        bv.append(get("Y_" + s) / m)
        bp.append((Iz * Ls + Ixz * Ns) / D)
        br.append((Ixz * Ls + Ix * Ns) / D)
    return A, bv + bp + br + [0.0] * (2 * len(controls))


def _assemble(flat, n, m, shape):
    """An array ``shape + (n, m)`` from a flat row-major list of n m broadcastable entries."""
    out = np.empty(shape + (n * m,))
    for k, x in enumerate(flat):
        out[..., k] = x
    return out.reshape(shape + (n, m))


def _singular_check(*pivots):
    """Raise LinAlgError as ``np.linalg.solve`` does when a pivot of the mass matrix is exactly 0."""
    for p in pivots:
        if np.any(np.asarray(p) == 0):
            raise np.linalg.LinAlgError("Singular matrix")


def longitudinal_matrices(d, *, mass, Iy, U0, W0, theta0, g, controls=()):
    """A (..., 4, 4) and B (..., 4, m) for states (u, w, q, theta) [SI, rad].

    Parameters
    ----------
    d : mapping
        Absolute dimensional derivatives (``Xu`` [N s/m] ... ``M_de`` [N m/rad]).
    mass [kg], Iy [kg m^2], U0, W0 [m/s], theta0 [rad], g [m/s^2] : array_like
    controls : sequence of str
        Control suffixes (``"de"``, ``"dT"`` ...) whose columns make up B.

    Notes
    -----
    The mass matrix is eliminated in closed form (:func:`_lon_rows`); a zero pivot (m, I_y or
    m - Z_wdot) raises ``numpy.linalg.LinAlgError`` as a general solve would.
    :func:`longitudinal_matrices_scalar` evaluates the same rows in Python floats.
    """
    get = lambda k: np.asarray(d.get(k, 0.0), dtype=float)  # noqa: E731
    m, Iy, U0, W0, th, g = (np.asarray(x, dtype=float) for x in (mass, Iy, U0, W0, theta0, g))
    controls = tuple(controls)
    _singular_check(m, Iy, m - get("Xu_dot"), m - get("Zw_dot") - get("Zu_dot") * get("Xw_dot") / (m - get("Xu_dot")))
    keys = LON_KEYS + tuple(f"{f}_{s}" for s in controls for f in ("X", "Z", "M"))
    shape = np.broadcast_shapes(m.shape, Iy.shape, U0.shape, W0.shape, th.shape, g.shape,
                                *(np.shape(d[k]) for k in keys if k in d))
    A, B = _lon_rows(get, m, Iy, U0, W0, np.cos(th), np.sin(th), g, controls)
    return _assemble(A, 4, 4, shape), _assemble(B, 4, len(controls), shape)


def lateral_matrices(d, *, mass, Ix, Iz, Ixz, U0, W0, theta0, g, controls=()):
    """A (..., 5, 5) and B (..., 5, m) for states (v, p, r, phi, psi) [SI, rad].

    Parameters
    ----------
    d : mapping
        Absolute dimensional derivatives (``Yv`` [N s/m] ... ``N_dr`` [N m/rad]).
    mass [kg], Ix, Iz, Ixz [kg m^2] (the axes of ``d``), U0, W0 [m/s], theta0 [rad],
    g [m/s^2] : array_like
    controls : sequence of str
        Control suffixes (``"da"``, ``"dr"``) whose columns make up B.

    Notes
    -----
    Closed-form elimination of the mass matrix (:func:`_lat_rows`); a zero pivot (m or
    I_x I_z - I_xz^2) raises ``numpy.linalg.LinAlgError``.
    """
    get = lambda k: np.asarray(d.get(k, 0.0), dtype=float)  # noqa: E731
    m, Ix, Iz, Ixz, U0, W0, th, g = (np.asarray(x, dtype=float) for x in (mass, Ix, Iz, Ixz, U0, W0, theta0, g))
    controls = tuple(controls)
    _singular_check(m, Ix * Iz - Ixz * Ixz)
    keys = LAT_KEYS + tuple(f"{f}_{s}" for s in controls for f in ("Y", "L", "N"))
    shape = np.broadcast_shapes(m.shape, Ix.shape, Iz.shape, Ixz.shape, U0.shape, W0.shape, th.shape, g.shape,
                                *(np.shape(d[k]) for k in keys if k in d))
    A, B = _lat_rows(get, m, Ix, Iz, Ixz, U0, W0, np.cos(th), np.tan(th), g, controls)
    return _assemble(A, 5, 5, shape), _assemble(B, 5, len(controls), shape)


def longitudinal_matrices_scalar(d, *, mass, Iy, U0, W0, theta0, g, controls=()):
    """One condition's A (4 x 4) and B (4 x m) as flat row-major lists of Python floats (u, w, q, theta).

    The same equations and arguments as :func:`longitudinal_matrices`, every argument and value of
    ``d`` a Python float; about fifty float operations instead of a numpy call per entry.  A zero
    pivot raises ``ZeroDivisionError``.
    """
    get = (d if type(d) is ZeroDefault else ZeroDefault(d)).__getitem__
    return _lon_rows(get, mass, Iy, U0, W0, math.cos(theta0), math.sin(theta0), g, tuple(controls))


def lateral_matrices_scalar(d, *, mass, Ix, Iz, Ixz, U0, W0, theta0, g, controls=()):
    """One condition's A (5 x 5) and B (5 x m) as flat row-major lists of Python floats (v, p, r, phi, psi).

    The same equations and arguments as :func:`lateral_matrices`, in Python floats.  A zero pivot
    raises ``ZeroDivisionError``.
    """
    get = (d if type(d) is ZeroDefault else ZeroDefault(d)).__getitem__
    return _lat_rows(get, mass, Ix, Iz, Ixz, U0, W0, math.cos(theta0), math.tan(theta0), g, tuple(controls))


def body_to_stability_lon(alpha0):
    """T (4x4) with x_stab = T x_body for (u, w, q, theta); alpha0 [rad]."""
    c, s = np.cos(alpha0), np.sin(alpha0)
    return np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def body_to_stability_lat(alpha0, gamma0):
    """T (5x5) with x_stab = T x_body for (v, p, r, phi, psi).

    Notes
    -----
    p_s = p cos a + r sin a, r_s = -p sin a + r cos a (stability x axis along
    the relative wind).  Linearising the Euler kinematics of both frames about
    wings-level flight gives phi_s = phi_b cos(theta0)/cos(gamma0) and
    psi_s = psi_b - phi_b sin(alpha0)/cos(gamma0) (derived in
    docs/equations.md).
    """
    c, s = np.cos(alpha0), np.sin(alpha0)
    th = alpha0 + gamma0
    return np.array([[1, 0, 0, 0, 0],
                     [0, c, s, 0, 0],
                     [0, -s, c, 0, 0],
                     [0, 0, 0, np.cos(th) / np.cos(gamma0), 0],
                     [0, 0, 0, -s / np.cos(gamma0), 1.0]])
