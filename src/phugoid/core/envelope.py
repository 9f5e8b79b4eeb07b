"""Interpolation on a Mach-altitude table, vectorised trim helpers and level-flight state matrices.

Plain functions on numpy arrays, SI units and radians, used by
:mod:`phugoid.envelope.sweep` to spread tabulated nondimensional derivatives over a
flight envelope.  :func:`level_longitudinal_matrices` and
:func:`level_lateral_matrices` take dimensional derivatives (any broadcast
shape); :func:`level_longitudinal_entries` and :func:`level_lateral_entries`
go from the nondimensional derivatives straight to the entries of the
matrices, with the same equations and a few numpy operations per entry (the
sweep's path; the entries feed the eigenvalue kernels of
:mod:`phugoid.core.modal` directly, their zeros known).
"""
from __future__ import annotations

import numpy as np

__all__ = ["axis_weights", "interpolate2", "rotate_inertia", "level_flight_CL", "level_longitudinal_matrices",
           "level_lateral_matrices", "level_longitudinal_entries", "level_lateral_entries", "fill_matrices",
           "NODE_RTOL"]

#: Two node values closer than this (relative) are the same node.
NODE_RTOL = 1e-9


def axis_weights(nodes, x, *, extrapolate: str = "hold"):
    """Index and weight of each query point between the nodes of one table axis.

    Parameters
    ----------
    nodes : array_like, shape (n,)
        Node values, strictly increasing [any unit].
    x : array_like
        Query values [same unit].
    extrapolate : {"hold", "linear"}
        Outside the nodes: ``"hold"`` keeps the value of the nearest end node
        (the weight is clipped to [0, 1]); ``"linear"`` extends the end
        segment.

    Returns
    -------
    i : ndarray of int
        Lower node index (``0 <= i <= n - 2``; 0 when ``n == 1``).
    t : ndarray of float
        Weight of node ``i + 1`` (value = (1 - t) f[i] + t f[i + 1]).
    outside : ndarray of bool
        True where ``x`` lies outside [nodes[0], nodes[-1]] (with one node:
        wherever ``x`` differs from it).

    Notes
    -----
    Piecewise-linear interpolation (e.g. Press et al., *Numerical Recipes*,
    3rd ed., sec. 3.1).
    """
    nodes = np.asarray(nodes, dtype=float)
    x = np.asarray(x, dtype=float)
    n = nodes.size
    lo, hi = (float(nodes[0]), float(nodes[-1])) if n else (0.0, 0.0)
    tol = NODE_RTOL * max(1.0, abs(lo), abs(hi)) if n else 0.0       # increasing: the largest |node| is an end
    if n == 1:
        i = np.zeros(x.shape, dtype=int)
        return i, np.zeros(x.shape), np.abs(x - lo) > tol
    i = nodes[1:-1].searchsorted(x, side="right")                   # segment: 0 <= i <= n - 2
    left = nodes[i]
    t = (x - left) / (nodes[i + 1] - left)
    outside = (x < lo - tol) | (x > hi + tol)
    if extrapolate == "hold":
        t = np.minimum(np.maximum(t, 0.0), 1.0)
    return i, t, outside


def interpolate2(table, w1, w2):
    """Bilinear interpolation of a table given per-axis indices and weights.

    Parameters
    ----------
    table : array_like, shape (n1, n2)
        Values at the nodes.
    w1, w2 : tuple (i, t)
        From :func:`axis_weights` for each axis (query shapes broadcast).

    Returns
    -------
    ndarray
        (1-t)(1-s) f[i, j] + t (1-s) f[i+1, j] + (1-t) s f[i, j+1] + t s f[i+1, j+1].
    """
    f = np.asarray(table, dtype=float)
    i, t = w1
    j, s = w2
    i1 = np.minimum(i + 1, f.shape[0] - 1)
    j1 = np.minimum(j + 1, f.shape[1] - 1)
    return ((1 - t) * (1 - s) * f[i, j] + t * (1 - s) * f[i1, j]
            + (1 - t) * s * f[i, j1] + t * s * f[i1, j1])


def rotate_inertia(Ix, Iz, Ixz, eps):
    """Rotate (Ix, Iz, Ixz) to axes turned by ``eps`` about y, element-wise.

    Parameters
    ----------
    Ix, Iz, Ixz : array_like
        Moments and product of inertia [kg m^2].
    eps : array_like
        Rotation angle [rad]; body to stability axes: eps = alpha0.

    Returns
    -------
    tuple of ndarray
        (Ix', Iz', Ixz') [kg m^2].

    Notes
    -----
    Same formulas as :func:`phugoid.aircraft.rotate_inertia` (rotation of the
    inertia tensor about the y axis): Ix' = Ix cos^2 e + Iz sin^2 e
    - Ixz sin 2e, Iz' = Ix sin^2 e + Iz cos^2 e + Ixz sin 2e,
    Ixz' = (Ix - Iz)/2 sin 2e + Ixz cos 2e.
    """
    eps = np.asarray(eps, dtype=float)
    c2, s2 = np.cos(eps) ** 2, np.sin(eps) ** 2
    s2e, c2e = np.sin(2 * eps), np.cos(2 * eps)
    Ix, Iz, Ixz = (np.asarray(v, dtype=float) for v in (Ix, Iz, Ixz))
    return (Ix * c2 + Iz * s2 - Ixz * s2e,
            Ix * s2 + Iz * c2 + Ixz * s2e,
            0.5 * (Ix - Iz) * s2e + Ixz * c2e)


def level_flight_CL(weight, qbar, S):
    """Trim lift coefficient of steady level flight, C_L1 = W / (qbar S).

    Parameters
    ----------
    weight : array_like
        Weight [N].
    qbar : array_like
        Dynamic pressure [Pa].
    S : float
        Reference area [m^2].

    Notes
    -----
    Lift equals weight in level, unaccelerated flight, the thrust component
    normal to the flight path neglected (Nelson, *Flight Stability and
    Automatic Control*, 2nd ed., ch. 2), as the XV-5A report assumes for its
    "trimmed level flight" conditions (GE (1964)).
    """
    return np.asarray(weight, dtype=float) / (np.asarray(qbar, dtype=float) * S)


def level_longitudinal_matrices(d, *, mass, Iy, U0, g, theta0=0.0):
    """State matrices (..., 4, 4), states (u, w, q, theta), stability axes, W0 = 0.

    The same equations as :func:`phugoid.core.linear.longitudinal_matrices`
    with W0 = 0 (stability axes), the mass matrix eliminated in closed form
    instead of by a general solve (about ten times faster on a large stack;
    ``tests/test_sweep.py`` checks the two agree).

    Parameters
    ----------
    d : mapping
        Absolute dimensional derivatives (``Xu`` [N s/m] ... ``Mw_dot``
        [N m s^2/m]), arrays broadcasting together.
    mass [kg], Iy [kg m^2], U0 [m/s], g [m/s^2], theta0 [rad] : array_like

    Notes
    -----
    Etkin & Reid, *Dynamics of Flight*, 3rd ed., eq. 4.9,18 with X_w_dot
    kept: the w equation gives w_dot = (Z_u u + Z_w w + (Z_q + m U0) q
    - m g sin(theta0) theta) / (m - Z_w_dot), which is substituted in the u
    and q equations.
    """
    get = lambda k: np.asarray(d.get(k, 0.0), dtype=float)  # noqa: E731
    m = np.asarray(mass, dtype=float)
    U0 = np.asarray(U0, dtype=float)
    th = np.asarray(theta0, dtype=float)
    g = np.asarray(g, dtype=float)
    shape = np.broadcast_shapes(m.shape, U0.shape, np.shape(Iy), *(np.shape(v) for v in d.values()))
    A = np.zeros(shape + (4, 4))
    den = m - get("Zw_dot")
    w = (get("Zu") / den, get("Zw") / den, (get("Zq") + m * U0) / den, -m * g * np.sin(th) / den)
    xwd, mwd = get("Xw_dot"), get("Mw_dot")
    u = (get("Xu"), get("Xw"), get("Xq"), -m * g * np.cos(th))
    q = (get("Mu"), get("Mw"), get("Mq"), 0.0)
    for j in range(4):
        A[..., 1, j] = w[j]
        A[..., 0, j] = (u[j] + xwd * w[j]) / m
        A[..., 2, j] = (q[j] + mwd * w[j]) / Iy
    A[..., 3, 2] = 1.0
    return A


def level_lateral_matrices(d, *, mass, Ix, Iz, Ixz, U0, g, theta0=0.0):
    """State matrices (..., 4, 4), states (v, p, r, phi), stability axes, W0 = 0.

    The same equations as :func:`phugoid.core.linear.lateral_matrices` with
    W0 = 0, without the heading psi, and the roll-yaw inertia coupling
    solved in closed form.

    Parameters
    ----------
    d : mapping
        Absolute dimensional derivatives (``Yv`` [N s/m] ... ``Nr`` [N m s]).
    mass [kg], Ix, Iz, Ixz [kg m^2] (stability axes), U0 [m/s], g [m/s^2],
    theta0 [rad] : array_like

    Notes
    -----
    Etkin & Reid eq. 4.9,19: [[Ix, -Ixz], [-Ixz, Iz]] (p_dot, r_dot) = (L, N),
    so p_dot = (Iz L + Ixz N)/D and r_dot = (Ixz L + Ix N)/D with
    D = Ix Iz - Ixz^2, equivalent to the primed-derivative form of the lateral equations
    (docs/equations.md, "Linear equations").
    """
    get = lambda k: np.asarray(d.get(k, 0.0), dtype=float)  # noqa: E731
    m = np.asarray(mass, dtype=float)
    U0 = np.asarray(U0, dtype=float)
    th = np.asarray(theta0, dtype=float)
    Ix, Iz, Ixz = (np.asarray(v, dtype=float) for v in (Ix, Iz, Ixz))
    shape = np.broadcast_shapes(m.shape, U0.shape, Ix.shape, Iz.shape, Ixz.shape,
                                *(np.shape(v) for v in d.values()))
    A = np.zeros(shape + (4, 4))
    D = Ix * Iz - Ixz * Ixz
    L = (get("Lv"), get("Lp"), get("Lr"))
    N = (get("Nv"), get("Np"), get("Nr"))
    A[..., 0, 0] = get("Yv") / m
    A[..., 0, 1] = get("Yp") / m
    A[..., 0, 2] = (get("Yr") - m * U0) / m
    A[..., 0, 3] = g * np.cos(th)
    for j in range(3):
        A[..., 1, j] = (Iz * L[j] + Ixz * N[j]) / D
        A[..., 2, j] = (Ixz * L[j] + Ix * N[j]) / D
    A[..., 3, 1] = 1.0
    A[..., 3, 2] = np.tan(th)
    return A


def level_longitudinal_entries(cf, *, qS, V, c, CL1, CD1, Cm1, CmT1, mass, Iy, g):
    """Entries of the longitudinal state matrices of level flight, straight from the nondimensional derivatives.

    The equations of :func:`phugoid.core.derivatives.longitudinal` (with
    C_Tx1 = C_D1) followed by :func:`level_longitudinal_matrices` (theta0 = 0),
    entry by entry, each derivative absent from ``cf`` skipped (taken as 0).

    Parameters
    ----------
    cf : mapping
        Nondimensional derivatives (``CD_u``, ``CTx_u``, ``CD_alpha``,
        ``CD_q``, ``CD_alphadot``, ``CL_u``, ``CL_alpha``, ``CL_q``, ``CL_alphadot``, ``Cm_u``,
        ``CmT_u``, ``Cm_alpha``, ``CmT_alpha``, ``Cm_q``, ``Cm_alphadot``;
        per rad, rates per c/2V), arrays of shape (n,) or floats.
    qS : ndarray, shape (n,), or float
        Dynamic pressure times wing area [N].
    V : ndarray, shape (n,), or float
        Airspeed U0 [m/s].
    c : float
        Mean aerodynamic chord [m].
    CL1, CD1, Cm1, CmT1 : ndarray or float
        Trim coefficients [-].
    mass [kg], Iy [kg m^2], g [m/s^2] : ndarray or float
        (all arguments may be Python floats, then the arithmetic is in floats)

    Returns
    -------
    list of 16
        Entry (i, j) of the matrices, states (u, w, q, theta) [SI], at
        position 4 i + j: ``None`` where the equations give 0 in every
        matrix, else a float or an array (the layout of
        :func:`phugoid.core.modal.poly.sparse_entries`; :func:`fill_matrices`
        writes them into a stack).

    Notes
    -----
    Roskam Part I Table 5.1 and Etkin & Reid eq. 4.9,18, as the two functions
    named above (``tests/test_speed_sweep.py`` checks the equality).
    """
    get = cf.get
    k = qS / V                                             # qS/U1 [N s/m]
    kc = k * c                                             # qS c/U1
    inv_m = 1.0 / mass
    Zu = -k * (get("CL_u", 0.0) + 2.0 * CL1)
    Zw = -k * (get("CL_alpha", 0.0) + CD1)
    Zq = -0.5 * kc * get("CL_q") if "CL_q" in cf else 0.0
    den = mass - (-0.5 * kc * get("CL_alphadot") / V) if "CL_alphadot" in cf else mass
    inv_den = 1.0 / den
    w0, w1, w2 = Zu * inv_den, Zw * inv_den, (Zq + mass * V) * inv_den
    a00 = k * (get("CTx_u", 0.0) - get("CD_u", 0.0)) * inv_m if ("CD_u" in cf or "CTx_u" in cf) else None
    a01 = -k * (get("CD_alpha", 0.0) - CL1) * inv_m
    a02 = -0.5 * kc * get("CD_q") * inv_m if "CD_q" in cf else None
    if "CD_alphadot" in cf:                                # X_wdot = -qSc C_D_alphadot/(2 U1^2): u row += X_wdot w row / m
        xwd = -0.5 * kc * get("CD_alphadot") / V * inv_m
        a00 = (0.0 if a00 is None else a00) + xwd * w0
        a01 = a01 + xwd * w1
        a02 = (0.0 if a02 is None else a02) + xwd * w2
    cmu = get("Cm_u", 0.0) + get("CmT_u", 0.0) + 2.0 * (Cm1 + CmT1)
    Mu = kc * cmu
    Mw = kc * (get("Cm_alpha", 0.0) + get("CmT_alpha", 0.0))
    Mq = 0.5 * kc * c * get("Cm_q") if "Cm_q" in cf else 0.0
    inv_I = 1.0 / Iy
    if "Cm_alphadot" in cf:
        Mwd = 0.5 * kc * c * get("Cm_alphadot") / V
        Mu, Mw, Mq = Mu + Mwd * w0, Mw + Mwd * w1, Mq + Mwd * w2
    return [a00, a01, a02, -g,
            w0, w1, w2, None,
            Mu * inv_I, Mw * inv_I, Mq * inv_I, None,
            None, None, 1.0, None]


def level_lateral_entries(cf, *, qS, V, b, mass, Ix, Iz, Ixz, g):
    """Entries of the lateral state matrices of level flight, straight from the nondimensional derivatives.

    The equations of :func:`phugoid.core.derivatives.lateral` followed by
    :func:`level_lateral_matrices` (theta0 = 0), entry by entry, each
    derivative absent from ``cf`` skipped (taken as 0).

    Parameters
    ----------
    cf : mapping
        ``CY_beta``, ``CY_p``, ``CY_r``, ``Cl_beta``, ``Cl_p``, ``Cl_r``,
        ``Cn_beta``, ``Cn_p``, ``Cn_r`` (per rad, rates per b/2V), arrays of
        shape (n,) or floats.
    qS [N], V [m/s] : ndarray, shape (n,), or float
    b : float
        Wing span [m].
    mass [kg], Ix, Iz, Ixz [kg m^2] (stability axes), g [m/s^2] : ndarray or float

    Returns
    -------
    list of 16
        Entry (i, j), states (v, p, r, phi) [SI], at position 4 i + j, as for
        :func:`level_longitudinal_entries`.

    Notes
    -----
    Roskam Part I Table 5.3 and Etkin & Reid eq. 4.9,19, as the two functions
    named above (``tests/test_speed_sweep.py`` checks the equality).
    """
    get = cf.get
    k = qS / V
    kb = k * b
    inv_m = 1.0 / mass
    a00 = k * get("CY_beta") * inv_m if "CY_beta" in cf else None
    a01 = 0.5 * kb * get("CY_p") * inv_m if "CY_p" in cf else None
    a02 = (0.5 * kb * get("CY_r", 0.0) - mass * V) * inv_m
    inv_D = 1.0 / (Ix * Iz - Ixz * Ixz)
    p1, p2 = Iz * inv_D, Ixz * inv_D                       # p_dot = (Iz L + Ixz N)/D
    r1, r2 = Ixz * inv_D, Ix * inv_D                       # r_dot = (Ixz L + Ix N)/D
    rows_p, rows_r = [], []
    for cl, cn, f in (("Cl_beta", "Cn_beta", kb), ("Cl_p", "Cn_p", 0.5 * kb * b), ("Cl_r", "Cn_r", 0.5 * kb * b)):
        L = f * get(cl, 0.0)
        N = f * get(cn, 0.0)
        rows_p.append(p1 * L + p2 * N)
        rows_r.append(r1 * L + r2 * N)
    return [a00, a01, a02, g,
            rows_p[0], rows_p[1], rows_p[2], None,
            rows_r[0], rows_r[1], rows_r[2], None,
            None, 1.0, None, None]


def fill_matrices(ents, out):
    """Write entries (:func:`level_longitudinal_entries` layout) into a zeroed stack ``out`` (n, 4, 4)."""
    flat = out.reshape(out.shape[0], 16)
    for k, e in enumerate(ents):
        if e is not None:
            flat[:, k] = e
    return out
