"""Interpolation on a Mach-altitude table and vectorised trim helpers.

Plain functions on numpy arrays, SI units and radians, used by
:mod:`phugoid.envelope.sweep` to spread tabulated nondimensional derivatives over a
flight envelope.
"""
from __future__ import annotations

import numpy as np

__all__ = ["axis_weights", "interpolate2", "rotate_inertia", "level_flight_CL", "level_longitudinal_matrices",
           "level_lateral_matrices", "NODE_RTOL"]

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
    tol = NODE_RTOL * max(1.0, float(np.max(np.abs(nodes)))) if nodes.size else 0.0
    if nodes.size == 1:
        i = np.zeros(x.shape, dtype=int)
        return i, np.zeros(x.shape), np.abs(x - nodes[0]) > tol
    i = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, nodes.size - 2)
    t = (x - nodes[i]) / (nodes[i + 1] - nodes[i])
    outside = (x < nodes[0] - tol) | (x > nodes[-1] + tol)
    if extrapolate == "hold":
        t = np.clip(t, 0.0, 1.0)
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
