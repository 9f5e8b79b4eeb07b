"""Longitudinal state matrices over a sweep grid from the trimmed nonlinear model (``sweep(trim=True)``).

At every point the nonlinear model of one condition
(:func:`phugoid.nonlinear.model.nonlinear_model`, equations of motion of
:mod:`phugoid.core.eom`) is trimmed in level flight with
:func:`phugoid.nonlinear.grid.trim_batch` and linearised by central
differences with :func:`phugoid.nonlinear.linearize.linearize_batch`, in the
hybrid states (V, gamma, q, alpha) of Stengel (2012), then transformed
exactly to the stability-axis states (u, w, q, theta) of the derivative
build-up (:mod:`phugoid.envelope.buildup`).
"""
from __future__ import annotations

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.errors import TrimError
from phugoid.nonlinear.linearize import linearize_batch
from phugoid.nonlinear.model import nonlinear_model
from phugoid.nonlinear.grid import trim_batch

__all__ = ["trimmed_longitudinal"]


def trimmed_longitudinal(aircraft: Aircraft, condition: str, V, h):
    """Trim and linearise the nonlinear model at each point of a sweep.

    Parameters
    ----------
    aircraft : Aircraft
    condition : str
        The condition whose data define the nonlinear model.
    V : ndarray, shape (N,)
        True airspeeds [m/s].
    h : ndarray, shape (N,)
        Altitudes [m].

    Returns
    -------
    A : ndarray, shape (N, 4, 4)
        Longitudinal state matrices, states (u, w, q, theta), stability axes [SI].
    alpha0 : ndarray, shape (N,)
        Trim angles of attack [rad].

    Raises
    ------
    TrimError
        A point does not trim (the message names the first and how many).

    Notes
    -----
    With x_h = (V, gamma, q, alpha) = T x, x = (u, w, q, theta): V = u,
    gamma = theta - w/V0, alpha = w/V0 (small perturbations about level flight),
    so A = T^-1 F T for the hybrid Jacobian F.
    """
    nm = nonlinear_model(aircraft, condition)
    res = trim_batch(nm, V, h)
    bad = np.flatnonzero(~np.asarray(res["converged"], dtype=bool))
    if bad.size:
        i = int(bad[0])
        raise TrimError(f"{bad.size} of {V.size} sweep points did not trim (first: V {V[i]:.1f} m/s, "
                        f"h {h[i]:.0f} m, cost {float(res['cost'][i]):.3g} g^2)",
                        residual=float(res["cost"][i]), point={"V": float(V[i]), "h": float(h[i])})
    F, _ = linearize_batch(nm, res["x"], res["u"], form="hybrid", h=h)
    # hybrid (V, gamma, q, alpha) = T (u, w, q, theta): V = u, gamma = theta - w/V0, alpha = w/V0
    n = V.size
    T = np.zeros((n, 4, 4))
    T[:, 0, 0] = 1.0
    T[:, 1, 1], T[:, 1, 3] = -1.0 / V, 1.0
    T[:, 2, 2] = 1.0
    T[:, 3, 1] = 1.0 / V
    A = np.linalg.solve(T, F @ T)
    return A, np.asarray(res["alpha"], dtype=float)

