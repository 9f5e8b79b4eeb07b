"""Trim: steady level flight, steady climb or descent, steady coordinated turn.

Trim is posed as in Stengel (seed 001, "Flight conditions for steady, level
flight"): the state derivative f(x, u) of the nonlinear model vanishes in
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

* level flight and climb (``gamma``): the hybrid equations (V, gamma, q,
  alpha) with q = 0; free: alpha, elevator, throttle (the controls listed in
  ``controls`` that the aircraft has); residuals V_dot, gamma_dot, q_dot.
* coordinated turn (``turn_rate``): the 12-state equations; free: alpha,
  beta, phi and elevator, aileron, rudder, throttle; the pitch attitude from
  the flight-path constraint and the body rates from the turn rate
  (Stevens & Lewis, *Aircraft Control and Simulation*, 2nd ed., section 3.6:
  theta from the rate-of-climb constraint; p = -psi_dot sin(theta),
  q = psi_dot sin(phi) cos(theta), r = psi_dot cos(phi) cos(theta));
  residuals the six accelerations and, for coordination, the side force
  (ball centred, ``coordination="ball"``) or sideslip
  (``coordination="sideslip"``).

:func:`trim_grid` trims along a grid of speeds and altitudes, each point
started from its neighbour; :func:`trim_batch` solves many level-flight or
climb trims at once by a vectorised Newton iteration on the same residual
(used by the benchmark and by ``trim_grid(method="batch")``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phugoid.errors import ModelError, TrimError
from phugoid.nonlinear.model import FORMS, NonlinearModel, nonlinear_model

__all__ = ["TrimPoint", "TrimGrid", "trim", "trim_grid", "trim_batch", "reference_point"]

_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class TrimPoint:
    """A trimmed (or closest-to-trimmed) flight condition of a nonlinear model.

    Attributes
    ----------
    model : NonlinearModel
    kind : str
        ``"level"``, ``"climb"`` (gamma != 0, also descent), ``"turn"`` or ``"reference"``
        (the file condition taken as it is, not solved).
    V [m/s], h [m], gamma [rad], alpha [rad], beta [rad], theta [rad], phi [rad] : float
    turn_rate : float
        psi_dot [rad/s].
    p, q, r : float
        Body rates [rad/s].
    inputs : tuple of str
        All inputs of the model; ``u`` their values [rad; throttle -].
    u : ndarray
    residual : ndarray
        Weighted residuals at the solution [g]; ``residual_names`` names them.
    residual_names : tuple of str
    cost : float
        J = sum of squared weighted residuals [g^2].
    iterations : int
        Residual evaluations of the solver.
    converged : bool
    free : tuple of str
        The variables the trim solved for.
    n_z : float
        Load factor normal to the flight path, (L + T sin(alpha + i)) / W [-].
    warnings : tuple of str
        E.g. the trim lies outside the range where the aerodynamic model is valid.
    """

    model: NonlinearModel = field(repr=False, compare=False)
    kind: str
    V: float
    h: float
    gamma: float
    alpha: float
    beta: float
    theta: float
    phi: float
    turn_rate: float
    p: float
    q: float
    r: float
    inputs: tuple[str, ...]
    u: np.ndarray
    residual: np.ndarray
    residual_names: tuple[str, ...]
    cost: float
    iterations: int
    converged: bool
    free: tuple[str, ...] = ()
    n_z: float = 1.0
    warnings: tuple[str, ...] = ()

    def __post_init__(self):
        for k in ("u", "residual"):
            a = np.array(getattr(self, k), dtype=float)
            a.setflags(write=False)
            object.__setattr__(self, k, a)

    # -- access -----------------------------------------------------------------
    def control(self, name: str) -> float:
        """Value of one input [rad; throttle -]; nan if the model has no such input."""
        return float(self.u[self.inputs.index(name)]) if name in self.inputs else float("nan")

    @property
    def elevator(self) -> float:
        """Elevator [rad] (nan if the aircraft has none)."""
        return self.control("elevator")

    @property
    def throttle(self) -> float:
        """Throttle [-] (1 = the thrust of the file condition, unless the file gives C_Tx_dT)."""
        return self.control("throttle")

    @property
    def aileron(self) -> float:
        return self.control("aileron")

    @property
    def rudder(self) -> float:
        return self.control("rudder")

    @property
    def thrust(self) -> float:
        """Thrust [N]."""
        rho, a = self.model.air(self.h if self.h != self.model.h_ref else None)
        return float(self.model.thrust.thrust(self.throttle, self.V, rho, self.V / a))

    def state(self, form: str = "hybrid") -> np.ndarray:
        """The trim state in one of the model's forms (:data:`phugoid.nonlinear.model.FORMS`)."""
        if form not in FORMS:
            raise ModelError(f"unknown form '{form}'; expected one of {', '.join(FORMS)}")
        V, a, b = self.V, self.alpha, self.beta
        u, v, w = V * math.cos(a) * math.cos(b), V * math.sin(b), V * math.sin(a) * math.cos(b)
        if form != "full" and (self.kind == "turn" or abs(self.phi) > 0 or abs(self.beta) > 0):
            raise ModelError(f"a {self.kind} trim with bank or sideslip has no {form} (longitudinal) state; "
                             f"use form='full'")
        if form == "hybrid":
            return np.array([V, self.gamma, self.q, a])
        if form == "hybrid6":
            return np.array([V, self.gamma, self.q, a, 0.0, self.h])
        if form == "body":
            return np.array([u, w, self.q, self.theta])
        if form == "body6":
            return np.array([u, w, self.q, self.theta, 0.0, -self.h])
        return np.array([u, v, w, 0.0, 0.0, -self.h, self.p, self.q, self.r, self.phi, self.theta, 0.0])

    def input_vector(self, form: str = "hybrid") -> np.ndarray:
        """The trim inputs in the order of ``model.inputs_for(form)``."""
        return np.array([self.control(n) for n in self.model.inputs_for(form)])

    def to_dict(self) -> dict:
        return {"aircraft": self.model.aircraft_name, "condition": self.model.condition_name, "kind": self.kind,
                "V_mps": self.V, "h_m": self.h, "gamma_deg": self.gamma * _DEG, "alpha_deg": self.alpha * _DEG,
                "beta_deg": self.beta * _DEG, "theta_deg": self.theta * _DEG, "phi_deg": self.phi * _DEG,
                "turn_rate_degps": self.turn_rate * _DEG,
                "p_degps": self.p * _DEG, "q_degps": self.q * _DEG, "r_degps": self.r * _DEG,
                "controls": {n: (float(v) * (_DEG if n != "throttle" else 1.0)) for n, v in zip(self.inputs, self.u)},
                "control_units": {n: ("-" if n == "throttle" else "deg") for n in self.inputs},
                "thrust_N": self.thrust, "n_z": self.n_z,
                "residual_g": dict(zip(self.residual_names, self.residual.tolist())), "cost": self.cost,
                "iterations": self.iterations, "converged": self.converged, "free": list(self.free),
                "warnings": list(self.warnings)}

    def __repr__(self) -> str:
        rows = [f"TrimPoint {self.model.name!r} {self.kind}: "
                + ("converged" if self.converged else "NOT converged") + f" in {self.iterations} evaluations",
                f"  V {self.V:.4g} m/s, h {self.h:.5g} m, gamma {self.gamma * _DEG:.4g} deg, "
                f"alpha {self.alpha * _DEG:.4g} deg, theta {self.theta * _DEG:.4g} deg"]
        if self.kind == "turn":
            rows.append(f"  turn rate {self.turn_rate * _DEG:.4g} deg/s, phi {self.phi * _DEG:.4g} deg, "
                        f"beta {self.beta * _DEG:.4g} deg, n_z {self.n_z:.4g}")
        rows.append("  " + ", ".join(f"{n} {v * (_DEG if n != 'throttle' else 1):.4g}"
                                     + ("" if n == "throttle" else " deg") for n, v in zip(self.inputs, self.u)))
        rows.append(f"  cost {self.cost:.3g} g^2, max |residual| {np.max(np.abs(self.residual)):.3g} g")
        rows.extend(f"  warning: {w}" for w in self.warnings)
        return "\n".join(rows)


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------

def _model(model, condition, **opts) -> NonlinearModel:
    if isinstance(model, NonlinearModel):
        if opts:
            raise ModelError("model options apply when building from an Aircraft, not to a NonlinearModel")
        return model
    return nonlinear_model(model, condition, **opts)


def _alt(model, h):
    """The altitude argument for the 4-state forms: None at the reference altitude (exact reference air)."""
    return None if (h is None or h == model.h_ref) else float(h)


def _n_z(model, V, alpha, controls, h, q=0.0):
    rho, a = model.air(_alt(model, h))
    T, D, L, M, *_ = model.longitudinal_forces(V, alpha, q, controls, rho, a)
    return float((L + T * math.sin(alpha + model.thrust.incidence)) / (model.mass * model.g))


def _validity(model, alpha, V, h):
    out = []
    lo, hi = model.aero.validity.get("alpha", (-math.inf, math.inf))
    if not (lo <= alpha <= hi):
        out.append(f"alpha {alpha * _DEG:.3g} deg is outside the range where the aerodynamic model is "
                   f"regarded as valid ({lo * _DEG:.3g} to {hi * _DEG:.3g} deg)")
    _, a = model.air(_alt(model, h))
    mlo, mhi = model.aero.validity.get("mach", (0, math.inf))
    M = V / a
    if not (mlo <= M <= mhi):
        out.append(f"Mach {M:.3g} is outside the range where the aerodynamic model is regarded as valid "
                   f"({mlo:.3g} to {mhi:.3g})")
    return tuple(out)


def _guess(model, V, h, gamma, n=1.0):
    """Small-angle estimate of (alpha, throttle) for a straight or turning flight."""
    ae = model.aero
    rho, a = model.air(_alt(model, h))
    qS = 0.5 * rho * V * V * ae.S
    W = model.mass * model.g
    CLa = ae.derivs["CL"]["alpha"] or 5.0
    CL0 = ae.longitudinal(ae.alpha_ref, V / a, 0.0, {}, V=V)[0]
    alpha = ae.alpha_ref + (n * W * math.cos(gamma) / qS - CL0) / CLa
    alpha = float(np.clip(alpha, -0.3, 0.6))
    CD = ae.longitudinal(alpha, V / a, 0.0, {}, V=V)[1]
    T = qS * CD + W * math.sin(gamma)
    per = model.thrust.thrust(1.0, V, rho, V / a)
    thr = T / per if per else 0.0
    lo, hi = model.control_limits.get("throttle", (0.0, math.inf))
    return alpha, float(np.clip(thr, lo, hi if math.isfinite(hi) else thr + 1))


def _closest_text(names, values):
    parts = []
    for n, v in zip(names, values):
        parts.append(f"{n} {v:.4g}" if n == "throttle" else f"{n} {v * _DEG:.4g} deg")
    return ", ".join(parts)


# ---------------------------------------------------------------------------
# trim
# ---------------------------------------------------------------------------

def trim(model, condition=None, *, V=None, h=None, gamma: float = 0.0, turn_rate: float = 0.0, controls=None,
         weights=None, tol: float = 1e-8, max_nfev: int = 400, guess=None, coordination: str = "ball",
         alpha_limits=(-math.radians(20), math.radians(40)), **model_options) -> TrimPoint:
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
        (seed 001's positive-definite cost).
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

    Returns
    -------
    TrimPoint

    Raises
    ------
    TrimError
        The cost could not be driven to zero (e.g. a control at its limit, a
        throttle that would have to be negative in a steep descent, or no pitch
        control); the message names the largest residuals and the closest
        point, and ``err.residual`` / ``err.point`` hold them.
    ModelError
        A turn on an aircraft without lateral-directional derivatives.

    Notes
    -----
    Stengel, MAE 331 (seed 001): "define a scalar, positive-definite trim
    error cost function" and minimise it; here with
    :func:`scipy.optimize.least_squares` (method ``"trf"``).
    """
    model = _model(model, condition, **model_options)
    V = model.V_ref if V is None else float(V)
    h = model.h_ref if h is None else float(h)
    if not (V > 0 and math.isfinite(V)):
        raise ModelError(f"trim speed V must be a positive number of m/s, got {V}")
    if turn_rate != 0.0:
        return _trim_turn(model, V, h, float(gamma), float(turn_rate), controls, weights, tol, max_nfev,
                          guess or {}, coordination, alpha_limits)
    return _trim_straight(model, V, h, float(gamma), controls, weights, tol, max_nfev, guess or {}, alpha_limits)


def _free_controls(model, controls, default):
    if controls is None:
        return tuple(c for c in default if c in model.inputs)
    bad = [c for c in controls if c not in model.inputs]
    if bad:
        raise ModelError(f"trim controls {', '.join(bad)} are not inputs of {model.name} "
                         f"(inputs: {', '.join(model.inputs)})")
    return tuple(controls)


def _solve(fun, z0, lo, hi, max_nfev, scale):
    from scipy.optimize import least_squares

    fin_lo, fin_hi = np.isfinite(lo), np.isfinite(hi)
    lo_in = np.where(fin_lo, lo + 1e-10 * (1.0 + np.abs(np.where(fin_lo, lo, 0.0))), lo)
    hi_in = np.where(fin_hi, hi - 1e-10 * (1.0 + np.abs(np.where(fin_hi, hi, 0.0))), hi)
    z0 = np.clip(z0, lo_in, hi_in)
    return least_squares(fun, z0, bounds=(lo, hi), method="trf", xtol=1e-14, ftol=1e-15, gtol=1e-15,
                         max_nfev=max_nfev, x_scale=scale)


def _trim_straight(model, V, h, gamma, controls, weights, tol, max_nfev, guess, alpha_limits):
    free_c = _free_controls(model, controls, ("elevator", "throttle"))
    names = ("alpha",) + free_c
    lon_inputs = model.inputs_for("hybrid")
    for c in free_c:
        if c not in lon_inputs:
            raise ModelError(f"'{c}' is not a longitudinal control; level or climbing trim moves "
                             f"{', '.join(lon_inputs)}")
    ha = _alt(model, h)
    u_base = np.zeros(len(lon_inputs))
    a0, t0 = _guess(model, V, h, gamma)
    z0 = []
    for n in names:
        if n == "alpha":
            z0.append(guess.get("alpha", a0))
        elif n == "throttle":
            z0.append(guess.get("throttle", t0))
        else:
            z0.append(guess.get(n, 0.0))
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

    def assemble(z):
        u = u_base.copy()
        u[idx] = z[1:]
        return np.array([V, gamma, 0.0, z[0]]), u

    def fun(z):
        x, u = assemble(z)
        return model.f_hybrid(x, u, h=ha)[:3] * w

    scale = np.array([0.1] + [1.0 if c == "throttle" else 0.1 for c in free_c])
    sol = _solve(fun, np.array(z0, float), lo, hi, max_nfev, scale)
    x, u = assemble(sol.x)
    res = fun(sol.x)
    u_all = np.array([u[lon_inputs.index(n)] if n in lon_inputs else 0.0 for n in model.inputs])
    ctl = dict(zip(lon_inputs, u))
    converged = bool(np.all(np.abs(res) < tol))
    kind = "level" if gamma == 0.0 else "climb"
    point = TrimPoint(model=model, kind=kind, V=V, h=h, gamma=gamma, alpha=float(x[3]), beta=0.0,
                      theta=float(x[3] + gamma), phi=0.0, turn_rate=0.0, p=0.0, q=0.0, r=0.0,
                      inputs=model.inputs, u=u_all, residual=res, residual_names=("V_dot", "gamma_dot", "q_dot"),
                      cost=float(res @ res), iterations=int(sol.nfev), converged=converged, free=names,
                      n_z=_n_z(model, V, float(x[3]), ctl, h), warnings=_validity(model, float(x[3]), V, h))
    if not converged:
        _raise(point, names, sol.x, lo, hi)
    return point


def _raise(point, names, z, lo, hi):
    order = np.argsort(-np.abs(point.residual))
    worst = ", ".join(f"{point.residual_names[i]} {point.residual[i]:.3g} g" for i in order[:3])
    at_lim = [n for n, v, a, b in zip(names, z, lo, hi)
              if (math.isfinite(a) and abs(v - a) <= 1e-6 * max(1, abs(a))) or
              (math.isfinite(b) and abs(v - b) <= 1e-6 * max(1, abs(b)))]
    hint = f"; at its limit: {', '.join(at_lim)}" if at_lim else ""
    if len(names) < len(point.residual_names) and not at_lim:
        hint += f"; only {len(names)} free variables ({', '.join(names)}) for {len(point.residual_names)} equations"
    raise TrimError(f"trim of {point.model.name} ({point.kind}, V {point.V:.4g} m/s, h {point.h:.5g} m, "
                    f"gamma {point.gamma * _DEG:.3g} deg) did not converge: residual {worst}{hint}; "
                    f"closest point {_closest_text(names, z)}", residual=point.residual, point=point)


def _theta_from_gamma(alpha, beta, phi, gamma):
    """Pitch attitude from the flight-path (rate-of-climb) constraint, Stevens & Lewis section 3.6."""
    a = math.cos(alpha) * math.cos(beta)
    b = math.sin(phi) * math.sin(beta) + math.cos(phi) * math.sin(alpha) * math.cos(beta)
    sg = math.sin(gamma)
    return math.atan2(a * b + sg * math.sqrt(max(a * a - sg * sg + b * b, 0.0)), a * a - sg * sg)


def _trim_turn(model, V, h, gamma, psid, controls, weights, tol, max_nfev, guess, coordination, alpha_limits):
    if not model.lateral:
        raise ModelError(f"{model.name}: a coordinated turn needs lateral-directional derivatives, which this "
                         f"condition does not have")
    if coordination not in ("ball", "sideslip"):
        raise ModelError(f"coordination must be 'ball' or 'sideslip', got {coordination!r}")
    free_c = _free_controls(model, controls, ("elevator", "aileron", "rudder", "throttle"))
    names = ("alpha", "beta", "phi") + free_c
    inputs = model.inputs
    idx = [inputs.index(c) for c in free_c]
    u_base = np.zeros(len(inputs))
    for n, v in guess.items():
        if n in inputs and n not in names:
            u_base[inputs.index(n)] = v
    phi0 = math.atan(V * psid / model.g)
    a0, t0 = _guess(model, V, h, gamma, n=1.0 / max(math.cos(phi0), 0.2))
    start = {"alpha": a0, "beta": 0.0, "phi": phi0, "throttle": t0}
    z0 = np.array([guess.get(n, start.get(n, 0.0)) for n in names], dtype=float)
    c, b = model.aero.c, model.aero.b
    g = model.g
    w = np.array([1 / g, 1 / g, 1 / g, 0.5 * b / g, c / g, 0.5 * b / g, 1.0])
    if weights is not None:
        w = w * np.sqrt(np.asarray(weights, dtype=float))
    lims = [alpha_limits, (-math.radians(30), math.radians(30)), (-math.radians(80), math.radians(80))] + \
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
    sol = _solve(fun, z0, lo, hi, max_nfev, scale)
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
                      n_z=_n_z_turn(model, x, ctl, h), warnings=_validity(model, al, V, h))
    if not converged:
        _raise(point, names, sol.x, lo, hi)
    return point


def _n_z_turn(model, x, ctl, h):
    u, v, w = x[0], x[1], x[2]
    V = math.sqrt(u * u + v * v + w * w)
    alpha = math.atan2(w, u)
    return _n_z(model, V, alpha, ctl, h, q=float(x[7]))


def reference_point(model, condition=None, **model_options) -> TrimPoint:
    """The file condition itself as a (not re-solved) operating point.

    With the default build-up (``reference="condition"``) the file condition
    is a trim point of the model with all controls at 0 and throttle at its
    reference value, up to the file's own rounding (e.g. C_L1 against
    W/(qbar S)); this returns it with its residual, for linearising exactly
    where the file's derivatives were given.
    """
    model = _model(model, condition, **model_options)
    inputs = model.inputs
    u = np.array([model.thrust.throttle_ref if n == "throttle" else 0.0 for n in inputs])
    alpha = model.alpha_s
    gamma = model.gamma_ref
    x = np.array([model.V_ref, gamma, 0.0, alpha])
    uh = np.array([u[inputs.index(n)] for n in model.inputs_for("hybrid")])
    w = np.array([1.0 / model.g, model.V_ref / model.g, model.aero.c / model.g])
    res = model.f_hybrid(x, uh)[:3] * w
    return TrimPoint(model=model, kind="reference", V=model.V_ref, h=model.h_ref, gamma=gamma, alpha=alpha,
                     beta=0.0, theta=alpha + gamma, phi=0.0, turn_rate=0.0, p=0.0, q=0.0, r=0.0, inputs=inputs,
                     u=u, residual=res, residual_names=("V_dot", "gamma_dot", "q_dot"), cost=float(res @ res),
                     iterations=0, converged=False, free=(), n_z=_n_z(model, model.V_ref, alpha,
                                                                      dict(zip(inputs, u)), model.h_ref))


# ---------------------------------------------------------------------------
# many trims
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class TrimGrid:
    """Trims over a grid of speeds and altitudes (arrays of shape (n_h, n_V)).

    Attributes
    ----------
    V : ndarray, shape (n_V,)
        Speeds [m/s].
    h : ndarray, shape (n_h,)
        Altitudes [m].
    gamma : float
        Flight-path angle [rad].
    alpha, theta, elevator [rad], throttle [-], cost [g^2] : ndarray
        nan where the trim failed.
    converged : ndarray of bool
    iterations : ndarray of int
    points : tuple of TrimPoint
        The individual trims in the order they were solved (sequential method).
    """

    V: np.ndarray
    h: np.ndarray
    gamma: float
    alpha: np.ndarray
    theta: np.ndarray
    elevator: np.ndarray
    throttle: np.ndarray
    cost: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    points: tuple = field(default=(), repr=False)
    method: str = "sequential"

    def to_dict(self) -> dict:
        f = (lambda a: np.where(np.isfinite(a), a, np.nan).tolist())
        return {"V_mps": self.V.tolist(), "h_m": self.h.tolist(), "gamma_deg": self.gamma * _DEG,
                "alpha_deg": f(self.alpha * _DEG), "theta_deg": f(self.theta * _DEG),
                "elevator_deg": f(self.elevator * _DEG), "throttle": f(self.throttle),
                "converged": self.converged.tolist(), "method": self.method}


def trim_grid(model, condition=None, *, V, h, gamma: float = 0.0, method: str = "sequential",
              on_error: str = "nan", tol: float = 1e-8, **model_options) -> TrimGrid:
    """Trim level flight (or a climb at ``gamma``) over a grid of speeds and altitudes.

    Parameters
    ----------
    model : NonlinearModel or Aircraft
    condition : str, optional
        With an Aircraft: the condition whose data define the model.
    V : array_like
        Speeds [m/s].
    h : array_like
        Altitudes [m].
    gamma : float
        Flight-path angle [rad].
    method : {"sequential", "batch"}
        ``"sequential"``: :func:`trim` point by point along a serpentine path
        through the grid, each point starting from its neighbour's solution
        (alpha and throttle moved by the change of the small-angle estimate
        between the two points, the other controls as the neighbour's);
        ``"batch"``: :func:`trim_batch` on all points at once.
    on_error : {"nan", "raise"}
        A point that does not trim is left as nan (and ``converged`` False),
        or raises its :class:`TrimError`.
    tol : float
        Convergence tolerance [g].
    """
    model = _model(model, condition, **model_options)
    Vs = np.atleast_1d(np.asarray(V, dtype=float))
    hs = np.atleast_1d(np.asarray(h, dtype=float))
    shape = (hs.size, Vs.size)
    if method == "batch":
        HH, VV = np.meshgrid(hs, Vs, indexing="ij")
        res = trim_batch(model, VV.ravel(), HH.ravel(), gamma=gamma, tol=tol)
        if on_error == "raise" and not np.all(res["converged"]):
            k = int(np.argmin(res["converged"]))
            trim(model, V=VV.ravel()[k], h=HH.ravel()[k], gamma=gamma, tol=tol)
        ok = res["converged"]
        nanif = (lambda a: np.where(ok, a, np.nan).reshape(shape))
        return TrimGrid(V=Vs, h=hs, gamma=gamma, alpha=nanif(res["alpha"]), theta=nanif(res["alpha"] + gamma),
                        elevator=nanif(res["elevator"]), throttle=nanif(res["throttle"]),
                        cost=nanif(res["cost"]), converged=ok.reshape(shape),
                        iterations=np.full(shape, res["iterations"]), method="batch")
    if method != "sequential":
        raise ModelError(f"method must be 'sequential' or 'batch', got {method!r}")
    if on_error not in ("nan", "raise"):
        raise ModelError(f"on_error must be 'nan' or 'raise', got {on_error!r}")
    out = {k: np.full(shape, np.nan) for k in ("alpha", "theta", "elevator", "throttle", "cost")}
    conv = np.zeros(shape, dtype=bool)
    its = np.zeros(shape, dtype=int)
    points = []
    last = None
    for i in range(shape[0]):
        cols = range(shape[1]) if i % 2 == 0 else range(shape[1] - 1, -1, -1)
        for j in cols:
            guess = {} if last is None else _neighbour_guess(model, last, Vs[j], hs[i], gamma)
            try:
                pt = trim(model, V=Vs[j], h=hs[i], gamma=gamma, guess=guess, tol=tol)
            except TrimError as exc:
                if on_error == "raise":
                    raise
                pt = exc.point
                points.append(pt)
                its[i, j] = pt.iterations
                continue
            last = pt
            points.append(pt)
            out["alpha"][i, j], out["theta"][i, j] = pt.alpha, pt.theta
            out["elevator"][i, j], out["throttle"][i, j] = pt.elevator, pt.throttle
            out["cost"][i, j] = pt.cost
            conv[i, j], its[i, j] = True, pt.iterations
    return TrimGrid(V=Vs, h=hs, gamma=gamma, converged=conv, iterations=its, points=tuple(points),
                    method="sequential", **out)


def _neighbour_guess(model, nb, V, h, gamma):
    """Start from the neighbour's solution, carried over by the small-angle estimate's change.

    alpha = alpha_nb + (alpha_est(V, h) - alpha_est(nb)); throttle scaled by the estimate's ratio;
    the other controls as the neighbour's.
    """
    a1, t1 = _guess(model, V, h, gamma)
    a0, t0 = _guess(model, nb.V, nb.h, gamma)
    out = {n: nb.control(n) for n in nb.free if n != "alpha"}
    out["alpha"] = nb.alpha + (a1 - a0)
    if "throttle" in out and t0 > 0:
        out["throttle"] = nb.throttle * t1 / t0
    return out


def trim_batch(model: NonlinearModel, V, h, *, gamma=0.0, tol: float = 1e-8, max_iter: int = 20,
               pitch_control: str = "elevator") -> dict:
    """Vectorised level-flight or climb trim of many conditions at once.

    Parameters
    ----------
    model : NonlinearModel
    V : array_like, shape (N,)
        Speeds [m/s].
    h : array_like, shape (N,)
        Altitudes [m].
    gamma : float or array_like
        Flight-path angles [rad].
    tol : float
        Convergence: every weighted residual below this [g].
    max_iter : int
        Newton iterations.
    pitch_control : str
        The control trimming the pitching moment.

    Returns
    -------
    dict
        ``alpha`` [rad], ``elevator`` (the pitch control) [rad], ``throttle``
        [-], ``cost`` [g^2], ``converged`` (bool), ``iterations`` (int),
        ``x`` (N, 4) hybrid states, ``u`` (N, m) inputs (order
        ``model.inputs_for("hybrid")``).

    Notes
    -----
    The residual is that of :func:`trim` (seed 001's weighted trim error);
    Newton's method with a forward-difference Jacobian, all conditions
    stacked on the leading axis of one model evaluation, and a step halving
    when a step would raise the cost.  Points not converged after
    ``max_iter`` iterations are flagged, not raised.
    """
    inputs = model.inputs_for("hybrid")
    if pitch_control not in inputs or "throttle" not in inputs:
        raise ModelError(f"{model.name}: batch trim needs '{pitch_control}' and 'throttle' among the inputs "
                         f"({', '.join(inputs)})")
    V = np.atleast_1d(np.asarray(V, dtype=float))
    h = np.broadcast_to(np.asarray(h, dtype=float), V.shape).copy()
    gam = np.broadcast_to(np.asarray(gamma, dtype=float), V.shape).copy()
    N = V.size
    ie, it = inputs.index(pitch_control), inputs.index("throttle")
    m = len(inputs)
    rho, a = model.air(h)
    ae = model.aero
    qS = 0.5 * rho * V * V * ae.S
    W = model.mass * model.g
    CL0 = ae.longitudinal(ae.alpha_ref, V / a, 0.0, {}, V=V)[0]
    alpha = ae.alpha_ref + (W * np.cos(gam) / qS - CL0) / (ae.derivs["CL"]["alpha"] or 5.0)
    CD = ae.longitudinal(alpha, V / a, 0.0, {}, V=V)[1]
    thr = (qS * CD + W * np.sin(gam)) / model.thrust.thrust(1.0, V, rho, V / a)
    z = np.stack([alpha, np.zeros(N), thr], axis=-1)
    wts = np.stack([np.full(N, 1.0 / model.g), V / model.g, np.full(N, ae.c / model.g)], axis=-1)
    steps = np.array([1e-7, 1e-7, 1e-7])
    lims = np.array([[-math.radians(20), math.radians(40)], model.control_limits.get(pitch_control),
                     model.control_limits.get("throttle")], dtype=float)

    def resid(zz):
        """zz (N, k, 3) -> weighted residuals (N, k, 3)."""
        k = zz.shape[1]
        x = np.stack([np.broadcast_to(V[:, None], (N, k)), np.broadcast_to(gam[:, None], (N, k)),
                      np.zeros((N, k)), zz[..., 0]], axis=-1)
        u = np.zeros((N, k, m))
        u[..., ie] = zz[..., 1]
        u[..., it] = zz[..., 2]
        return model.f_hybrid(x, u, h=h[:, None])[..., :3] * wts[:, None, :]

    it_done = 0
    r = resid(z[:, None, :])[:, 0]
    for it_done in range(1, max_iter + 1):
        cost = np.sum(r * r, axis=-1)
        if np.all(np.max(np.abs(r), axis=-1) < tol):
            it_done -= 1
            break
        dzs = steps[None, :] * np.maximum(1.0, np.abs(z))
        Z = np.repeat(z[:, None, :], 4, axis=1)
        for j in range(3):
            Z[:, j + 1, j] += dzs[:, j]
        R = resid(Z)
        J = (R[:, 1:, :] - R[:, :1, :]).transpose(0, 2, 1) / dzs[:, None, :]
        try:
            dz = -np.linalg.solve(J, r[..., None])[..., 0]
        except np.linalg.LinAlgError:
            dz = -np.linalg.lstsq(J.reshape(-1, 3), r.reshape(-1), rcond=None)[0].reshape(N, 3)
        lam = np.ones(N)
        for _ in range(8):
            zn = np.clip(z + lam[:, None] * dz, lims[:, 0], lims[:, 1])
            rn = resid(zn[:, None, :])[:, 0]
            worse = np.sum(rn * rn, axis=-1) > cost
            if not np.any(worse):
                break
            lam = np.where(worse, lam * 0.5, lam)
        z, r = zn, rn
    cost = np.sum(r * r, axis=-1)
    conv = np.max(np.abs(r), axis=-1) < tol
    x = np.stack([V, gam, np.zeros(N), z[:, 0]], axis=-1)
    u = np.zeros((N, m))
    u[:, ie], u[:, it] = z[:, 1], z[:, 2]
    return {"alpha": z[:, 0], "elevator": z[:, 1], "throttle": z[:, 2], "cost": cost, "converged": conv,
            "iterations": it_done, "x": x, "u": u}
