"""Trim: steady level flight, steady climb or descent, steady coordinated turn.

Trim is posed as in Stengel (2014a), "Flight conditions for steady, level
flight": the state derivative f(x, u) of the nonlinear model vanishes in
equilibrium, but not for arbitrary controls and angle of attack, so define
the positive-definite trim-error cost

    J = f^T W f = sum_i w_i f_i^2

and minimise it over the free variables.  :func:`trim` minimises it with
scipy's ``least_squares`` (trust-region reflective, so control and angle
limits are bounds), on the residual r = W^(1/2) f.  The default weights make
every residual an acceleration in g: V_dot / g, V gamma_dot / g and
q_dot c / g (and likewise for the 12 states of a turn), so the cost is
comparable between aircraft.  A trim is converged when every weighted
residual is below ``tol`` (default 1e-8 g); otherwise :class:`TrimError`
carries the residual and the closest point found.

* level flight and climb or descent (``gamma``): the hybrid equations
  (V, gamma, q, alpha) of :mod:`phugoid.core.eom` with q = 0; free: alpha,
  elevator, throttle (the controls listed in ``controls`` that the aircraft
  has); residuals V_dot, gamma_dot, q_dot.  With as many free variables as
  residuals the zero of the residual is found first by Newton's method on
  the compiled equations (``core.flight_loops``, through
  :mod:`phugoid.nonlinear.compiled`), and by ``least_squares`` when that
  does not converge (bounds active, no trim), which gives the errors.
* coordinated turn (``turn_rate``): the 12-state equations, in
  :mod:`phugoid.nonlinear.turn`.

A trim that needs more throttle than ``max_throttle`` (default 1, the thrust
of the file condition) fails, or warns on request: nothing in the aircraft
file says how much more thrust the engines have.  The pieces shared by both
kinds of trim (checks of the request, starting estimate, solver, errors) are
in :mod:`phugoid.nonlinear.trim_solver`; the result is a
:class:`~phugoid.nonlinear.trim_point.TrimPoint`; many trims at once are
:mod:`phugoid.nonlinear.grid`.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import ModelError, PhugoidError, TrimError
from phugoid.core.flight_loops import POLISH
from phugoid.nonlinear.compiled import BACKENDS, python_kernels, resolve
from phugoid.nonlinear.trim_point import TrimPoint, _alt, _model, _n_z
from phugoid.nonlinear.trim_solver import (check_request, check_throttle, free_controls, initial_guess,
                                           raise_not_converged, request_text, solve, validity_warnings)
from phugoid.nonlinear.turn import trim_turn

__all__ = ["trim"]


def trim(model, condition=None, *, V=None, h=None, gamma: float = 0.0, turn_rate: float = 0.0, controls=None,
         weights=None, tol: float = 1e-8, max_nfev: int = 400, guess=None, coordination: str = "ball",
         alpha_limits=(-math.radians(20), math.radians(40)), max_throttle: float = 1.0,
         on_max_throttle: str = "warn", backend: str = "auto", **model_options) -> TrimPoint:
    """Trim the nonlinear model in steady level flight, climb/descent or a coordinated turn.

    Parameters
    ----------
    model : NonlinearModel or Aircraft
        A model, or an aircraft (then ``condition`` and ``model_options``
        build one with :func:`phugoid.nonlinear.model.nonlinear_model`).
    condition : str or FlightCondition, optional
        With an Aircraft: the condition whose data define the model.
    V : float, optional
        True airspeed [m/s]; default the file condition's.
    h : float, optional
        Altitude [m]; default the file condition's.
    gamma : float
        Flight-path angle [rad] (positive climbing).
    turn_rate : float
        Turn rate psi_dot [rad/s] (positive to the right); non-zero selects a
        coordinated turn of the 12-state model.
    controls : sequence of str, optional
        Controls the trim may move; default elevator and throttle (level,
        climb) and also aileron and rudder (turn), those the aircraft has.
    weights : sequence of float, optional
        Extra weights w_i multiplying the default g-normalised residuals
        (the positive-definite cost of Stengel (2014a)).
    tol : float
        Convergence: every weighted residual below this [g].
    max_nfev : int
        Maximum residual evaluations.
    guess : mapping, optional
        Starting values by name (``alpha`` [rad], ``elevator`` [rad],
        ``throttle`` [-], ``phi``, ``beta`` [rad] ...).
    coordination : {"ball", "sideslip"}
        Turn coordination: zero side force, or zero sideslip.
    alpha_limits : tuple of float
        Bounds on the angle of attack [rad].
    max_throttle : float
        The most throttle the trim may need [-] (default 1: the thrust of
        the file condition, unless the file gives C_Tx_dT; ``math.inf``:
        no limit).  Up to 1 % more passes
        (:data:`~phugoid.nonlinear.trim_point.THROTTLE_ROUNDING`: the files'
        trim coefficients are rounded).
    on_max_throttle : {"warn", "raise"}
        Above ``max_throttle``: return the point with a warning in
        ``warnings`` (default), or raise :class:`TrimError`.
    backend : {"auto", "numba", "numpy"}
        Straight flight with two free controls: Newton's method on the
        compiled right-hand side (``"numba"``; ``"auto"`` where numba is
        installed and the model has no user callable, compiled once numba is
        loaded and run as Python before, see :mod:`phugoid.nonlinear.compiled`),
        falling back to the least-squares solver when it does not converge;
        ``"numpy"``: the least-squares solver on the Python right-hand side.
        They give the same trim (to about 1e-12 rad) and the same errors.

    Returns
    -------
    TrimPoint

    Raises
    ------
    TrimError
        The cost could not be driven to zero (e.g. a control at its limit, a
        throttle that would have to be negative in a steep descent, or no pitch
        control); the message names the largest residuals and the closest
        point, and ``err.residual`` / ``err.point`` hold them.  Also: the
        trim needs more than ``max_throttle`` (the message says how much), a
        turn needs more bank than the trim allows, or the equations cannot be
        evaluated at the request (overflow).
    DataError
        A speed, altitude, flight-path angle, turn rate or ``max_throttle``
        that is not a flight condition (not finite, not positive, beyond
        +/-90 deg, outside the atmosphere table; see
        :func:`~phugoid.nonlinear.trim_solver.check_request`).
    ModelError
        A turn on an aircraft without lateral-directional derivatives.

    Notes
    -----
    Stengel (2014a): "define a scalar, positive-definite trim error cost
    function" and minimise it; here with :func:`scipy.optimize.least_squares`
    (method ``"trf"``), or, for straight flight with as many free variables
    as residuals, by Newton's method on the same weighted residual with a
    forward-difference Jacobian carried by Broyden's update
    (:func:`phugoid.core.flight_loops.trims`),
    whose zero is the cost's minimum J = 0.
    """
    model = _model(model, condition, **model_options)
    V = model.V_ref if V is None else float(V)
    h = model.h_ref if h is None else float(h)
    gamma, turn_rate = float(gamma), float(turn_rate)
    check_request(model, V=V, h=h, gamma=gamma, turn_rate=turn_rate, max_throttle=float(max_throttle))
    if on_max_throttle not in ("raise", "warn"):
        raise ModelError(f"on_max_throttle must be 'raise' or 'warn', got {on_max_throttle!r}")
    if backend not in BACKENDS:
        raise ModelError(f"unknown backend {backend!r}; expected one of {', '.join(BACKENDS)}")
    try:
        if turn_rate != 0.0:
            point = trim_turn(model, V, h, gamma, turn_rate, controls=controls, weights=weights, tol=tol,
                              max_nfev=max_nfev, guess=guess or {}, coordination=coordination,
                              alpha_limits=alpha_limits)
        else:
            point = _trim_straight(model, V, h, gamma, controls, weights, tol, max_nfev, guess or {}, alpha_limits,
                                   float(max_throttle), backend)
    except PhugoidError:
        raise
    except (ArithmeticError, ValueError) as exc:    # overflow or 0/0 in the equations at this request
        kind = "turn" if turn_rate != 0.0 else "climb"
        raise TrimError(f"{request_text(model, kind, V, h, gamma)} failed: the equations of motion cannot be "
                        f"evaluated there ({type(exc).__name__}: {' '.join(str(exc).split())})") from None
    return check_throttle(point, max_throttle, on_max_throttle)


def _trim_straight(model, V, h, gamma, controls, weights, tol, max_nfev, guess, alpha_limits, max_throttle,
                   backend):
    free_c = free_controls(model, controls, ("elevator", "throttle"))
    names = ("alpha",) + free_c
    lon_inputs = model.inputs_for("hybrid")
    for c in free_c:
        if c not in lon_inputs:
            raise ModelError(f"'{c}' is not a longitudinal control; level or climbing trim moves "
                             f"{', '.join(lon_inputs)}")
    ha = _alt(model, h)
    u_base = np.zeros(len(lon_inputs))
    for n, v in guess.items():
        if n in lon_inputs and n not in names:
            u_base[lon_inputs.index(n)] = v
    idx = [lon_inputs.index(c) for c in free_c]
    w = np.array([1.0 / model.g, V / model.g, model.aero.c / model.g])
    if weights is not None:
        w = w * np.sqrt(np.asarray(weights, dtype=float))
    lims = [alpha_limits] + [model.control_limits.get(c, (-math.inf, math.inf)) for c in free_c]
    lo = np.array([l_[0] for l_ in lims], dtype=float)
    hi = np.array([l_[1] for l_ in lims], dtype=float)
    kern, P, tab = None, None, None
    if len(free_c) == 2:
        kern, P, tab, _ = resolve(model, backend, 30)
        if kern is None and backend == "auto":     # numba not loaded: the same Newton loop, uncompiled
            kern, P, tab = python_kernels(model) or (None, None, None)
    if kern is not None:
        point = _newton(model, kern, P, tab, V, h, ha, gamma, names, guess, u_base, idx, w, lo, hi, tol, max_throttle)
        if point is not None:
            return point
    a0, t0 = initial_guess(model, V, h, gamma)
    z0 = [guess.get(n, a0 if n == "alpha" else (t0 if n == "throttle" else 0.0)) for n in names]

    def assemble(z):
        u = u_base.copy()
        u[idx] = z[1:]
        return np.array([V, gamma, 0.0, z[0]]), u

    def fun(z):
        x, u = assemble(z)
        return model.f_hybrid(x, u, h=ha)[:3] * w

    scale = np.array([0.1] + [1.0 if c == "throttle" else 0.1 for c in free_c])
    sol = solve(fun, np.array(z0, float), lo, hi, max_nfev, scale)
    x, u = assemble(sol.x)
    res = fun(sol.x)
    ctl = dict(zip(lon_inputs, u))
    converged = bool(np.all(np.abs(res) < tol))
    point = _point(model, V, h, gamma, float(x[3]), u, res, int(sol.nfev), converged, names, _n_z(model, V, float(x[3]),
                                                                                                 ctl, h), max_throttle)
    if not converged:
        raise_not_converged(point, names, sol.x, lo, hi)
    return point


def _point(model, V, h, gamma, alpha, u_lon, res, nfev, converged, names, n_z, max_throttle):
    u_all = np.zeros(len(model.inputs))
    u_all[model._input_index["lon"]] = u_lon
    return TrimPoint(model=model, kind="level" if gamma == 0.0 else "climb", V=V, h=h, gamma=gamma, alpha=alpha,
                     beta=0.0, theta=alpha + gamma, phi=0.0, turn_rate=0.0, p=0.0, q=0.0, r=0.0, inputs=model.inputs,
                     u=u_all, residual=res, residual_names=_RESIDUALS, cost=float(res @ res), iterations=nfev,
                     converged=converged, free=names, n_z=n_z, warnings=validity_warnings(model, alpha, V, h),
                     max_throttle=max_throttle)


_RESIDUALS = ("V_dot", "gamma_dot", "q_dot")
#: Newton iterations of the compiled straight trim before the least-squares solver takes over
NEWTON_ITERATIONS = 30


def _newton(model, kern, P, tab, V, h, ha, gamma, names, guess, u_base, idx, w, lo, hi, tol, max_throttle):
    """The trim by Newton's method on the kernel equations (compiled or not), or None when it does not converge."""
    thr_lo, thr_hi = model.control_limits.get("throttle", (0.0, math.inf))
    Z = np.array([[float(guess.get(n, 0.0)) for n in names]])
    out, x, u = np.empty((1, 8)), np.empty((1, 4)), np.empty((1, u_base.size))
    H = np.array([0.0 if ha is None else ha])
    given = np.array([n in guess for n in names])
    with np.errstate(all="ignore"):    # uncompiled: numpy scalars; a non-finite residual leaves it unconverged
        kern["trims"](P, tab, np.array([V]), np.array([gamma]), ha is None, H, u_base, idx[0], idx[1], w.reshape(1, 3),
                      lo, hi, tol, NEWTON_ITERATIONS, POLISH, True, float(thr_lo), float(thr_hi), given, Z, out, x, u)
    if out[0, 4] == 0.0:
        return None
    return _point(model, V, h, gamma, float(Z[0, 0]), u[0], out[0, :3], int(out[0, 6]), True, names,
                  float(out[0, 5]), max_throttle)
