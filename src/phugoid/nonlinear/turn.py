"""Trim in a steady coordinated turn (the 12-state equations).

The turn of :func:`phugoid.nonlinear.trim.trim` with ``turn_rate``: the
12-state equations of :mod:`phugoid.core.eom`; free: alpha, beta, phi and
elevator, aileron, rudder, throttle; the pitch attitude from the
flight-path constraint and the body rates from the turn rate (Stevens &
Lewis, *Aircraft Control and Simulation*, 2nd ed., section 3.6: theta from
the rate-of-climb constraint; p = -psi_dot sin(theta), q = psi_dot sin(phi)
cos(theta), r = psi_dot cos(phi) cos(theta)); residuals the six
accelerations and, for coordination, the side force (ball centred,
``coordination="ball"``) or sideslip (``coordination="sideslip"``).  The
bank starts from tan(phi) = V psi_dot / g, and a turn that would need more
than :data:`MAX_BANK` is refused before solving.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import ModelError, TrimError
from phugoid.nonlinear.trim_point import _DEG, TrimPoint, _n_z
from phugoid.nonlinear.trim_solver import (free_controls, initial_guess, raise_not_converged, request_text, solve,
                                           validity_warnings, where)

__all__ = ["trim_turn", "MAX_BANK"]

#: Largest bank angle of a turn trim [rad].
MAX_BANK = math.radians(80.0)


def _theta_from_gamma(alpha, beta, phi, gamma):
    """Pitch attitude from the flight-path (rate-of-climb) constraint, Stevens & Lewis section 3.6."""
    a = math.cos(alpha) * math.cos(beta)
    b = math.sin(phi) * math.sin(beta) + math.cos(phi) * math.sin(alpha) * math.cos(beta)
    sg = math.sin(gamma)
    return math.atan2(a * b + sg * math.sqrt(max(a * a - sg * sg + b * b, 0.0)), a * a - sg * sg)


def trim_turn(model, V, h, gamma, psid, *, controls, weights, tol, max_nfev, guess, coordination,
              alpha_limits) -> TrimPoint:
    """Steady coordinated turn at V [m/s], h [m], gamma [rad] and turn rate psid [rad/s].

    The arguments are those of :func:`phugoid.nonlinear.trim.trim`, checked
    there; the throttle limit is applied there too.

    Raises
    ------
    ModelError
        No lateral-directional derivatives, or an unknown ``coordination``.
    TrimError
        The turn needs more bank than the trim allows (:data:`MAX_BANK`), or
        the cost does not reach zero.
    """
    if not model.lateral:
        raise ModelError(f"{where(model)}: a coordinated turn needs lateral-directional derivatives, which this "
                         f"condition does not have")
    if coordination not in ("ball", "sideslip"):
        raise ModelError(f"coordination must be 'ball' or 'sideslip', got {coordination!r}")
    phi0 = math.atan(V * psid / model.g)
    if abs(phi0) > MAX_BANK:
        raise TrimError(f"{request_text(model, 'turn', V, h, gamma)}: a turn rate of {psid * _DEG:.4g} deg/s "
                        f"needs a bank of {phi0 * _DEG:.4g} deg (tan(phi) = V psi_dot / g), beyond the "
                        f"{MAX_BANK * _DEG:.0f} deg the trim allows")
    free_c = free_controls(model, controls, ("elevator", "aileron", "rudder", "throttle"))
    names = ("alpha", "beta", "phi") + free_c
    inputs = model.inputs
    idx = [inputs.index(c) for c in free_c]
    u_base = np.zeros(len(inputs))
    for n, v in guess.items():
        if n in inputs and n not in names:
            u_base[inputs.index(n)] = v
    a0, t0 = initial_guess(model, V, h, gamma, n=1.0 / max(math.cos(phi0), 0.2))
    start = {"alpha": a0, "beta": 0.0, "phi": phi0, "throttle": t0}
    z0 = np.array([guess.get(n, start.get(n, 0.0)) for n in names], dtype=float)
    c, b = model.aero.c, model.aero.b
    g = model.g
    w = np.array([1 / g, 1 / g, 1 / g, 0.5 * b / g, c / g, 0.5 * b / g, 1.0])
    if weights is not None:
        w = w * np.sqrt(np.asarray(weights, dtype=float))
    lims = [alpha_limits, (-math.radians(30), math.radians(30)), (-MAX_BANK, MAX_BANK)] + \
        [model.control_limits.get(cc, (-math.inf, math.inf)) for cc in free_c]
    lo = np.array([l_[0] for l_ in lims], dtype=float)
    hi = np.array([l_[1] for l_ in lims], dtype=float)
    W = model.mass * g

    def assemble(z):
        al, be, ph = z[0], z[1], z[2]
        th = _theta_from_gamma(al, be, ph, gamma)
        u = u_base.copy()
        u[idx] = z[3:]
        p = -psid * math.sin(th)
        q = psid * math.sin(ph) * math.cos(th)
        r = psid * math.cos(ph) * math.cos(th)
        x = np.array([V * math.cos(al) * math.cos(be), V * math.sin(be), V * math.sin(al) * math.cos(be),
                      0.0, 0.0, -h, p, q, r, ph, th, 0.0])
        return x, u

    def fun(z):
        x, u = assemble(z)
        xd = model.f_full(x, u)
        coord = model.side_force(x, u) / W if coordination == "ball" else z[1]
        return np.array([xd[0], xd[1], xd[2], xd[6], xd[7], xd[8], coord]) * w

    scale = np.array([0.1, 0.1, 0.3] + [1.0 if cc == "throttle" else 0.1 for cc in free_c])
    sol = solve(fun, z0, lo, hi, max_nfev, scale)
    x, u = assemble(sol.x)
    res = fun(sol.x)
    converged = bool(np.all(np.abs(res) < tol))
    al, be, ph = (float(v) for v in sol.x[:3])
    ctl = dict(zip(inputs, u))
    point = TrimPoint(model=model, kind="turn", V=V, h=h, gamma=gamma, alpha=al, beta=be, theta=float(x[10]),
                      phi=ph, turn_rate=psid, p=float(x[6]), q=float(x[7]), r=float(x[8]), inputs=inputs, u=u,
                      residual=res, residual_names=("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot",
                                                    "side_force" if coordination == "ball" else "beta"),
                      cost=float(res @ res), iterations=int(sol.nfev), converged=converged, free=names,
                      n_z=_n_z_turn(model, x, ctl, h), warnings=validity_warnings(model, al, V, h))
    if not converged:
        raise_not_converged(point, names, sol.x, lo, hi)
    return point


def _n_z_turn(model, x, ctl, h):
    u, v, w = x[0], x[1], x[2]
    V = math.sqrt(u * u + v * v + w * w)
    alpha = math.atan2(w, u)
    return _n_z(model, V, alpha, ctl, h, q=float(x[7]))
