"""The result of a trim: :class:`TrimPoint`, and the file condition as an operating point.

A :class:`TrimPoint` is what :func:`phugoid.nonlinear.trim.trim` returns (and
what :func:`phugoid.nonlinear.linearize.linearize` and
:func:`phugoid.nonlinear.simulate.simulate_nonlinear` start from): the
trimmed state, the inputs, the weighted residual of the trim-error cost and
the warnings.  :func:`reference_point` gives the file's own condition as an
operating point without solving anything.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phugoid.errors import ModelError
from phugoid.nonlinear.model import FORMS, NonlinearModel, nonlinear_model

__all__ = ["TrimPoint", "reference_point", "THROTTLE_ROUNDING"]

_DEG = 180.0 / math.pi

#: A trim may need this much more throttle than ``max_throttle`` (relative) and still pass: the
#: files give their trim coefficients to about three figures, so their own conditions can need up
#: to about 0.6 % more thrust than C_Tx1 (Boeing 747 approach and cruise-low).
THROTTLE_ROUNDING = 0.01


def over_max_throttle(throttle, max_throttle):
    """True where ``throttle`` [-] exceeds ``max_throttle`` [-] by more than :data:`THROTTLE_ROUNDING`."""
    return throttle > max_throttle * (1.0 + THROTTLE_ROUNDING)


def flight_description(kind: str, gamma: float) -> str:
    """The flight in words: level, climb, descent, turn, climbing or descending turn, reference."""
    if kind in ("level", "reference"):
        return kind
    sense = "climb" if gamma > 0 else ("descent" if gamma < 0 else "")
    if kind == "turn":
        return {"climb": "climbing turn", "descent": "descending turn"}.get(sense, "turn")
    return sense or "level"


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
        E.g. the trim lies outside the range where the aerodynamic model is
        valid, or needs more throttle than ``max_throttle`` (when asked to
        warn rather than fail).
    max_throttle : float
        The throttle limit the trim was checked against [-] (inf: none).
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
    max_throttle: float = math.inf

    def __post_init__(self):
        for k in ("u", "residual"):
            a = np.array(getattr(self, k), dtype=float)
            a.setflags(write=False)
            object.__setattr__(self, k, a)

    # -- access -----------------------------------------------------------------
    @property
    def description(self) -> str:
        """The flight in words: level, climb, descent, turn, climbing or descending turn, reference."""
        return flight_description(self.kind, self.gamma)

    @property
    def over_max_throttle(self) -> bool:
        """Whether the trim needs more than ``max_throttle`` (beyond :data:`THROTTLE_ROUNDING`)."""
        return bool(over_max_throttle(self.throttle, self.max_throttle))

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
        model = self.model
        names = model.inputs_for(form)
        if self.inputs == model.inputs:
            return self.u[model._input_index["full" if form == "full" else "lon"]]
        return np.array([self.control(n) for n in names])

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
                "warnings": list(self.warnings), "max_throttle": self.max_throttle}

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


def _model(model, condition, **opts) -> NonlinearModel:
    """``model`` itself, or the model of an Aircraft built with ``opts``."""
    if isinstance(model, NonlinearModel):
        if opts:
            raise ModelError("model options apply when building from an Aircraft, not to a NonlinearModel")
        return model
    return nonlinear_model(model, condition, **opts)


def _alt(model, h):
    """The altitude argument for the 4-state forms: None at the reference altitude (exact reference air)."""
    return None if (h is None or h == model.h_ref) else float(h)


def _n_z(model, V, alpha, controls, h, q=0.0):
    """Load factor normal to the flight path, (L + T sin(alpha + i)) / W [-]."""
    rho, a = model.air(_alt(model, h))
    T, D, L, M, *_ = model.longitudinal_forces(V, alpha, q, controls, rho, a)
    return float((L + T * math.sin(alpha + model.thrust.incidence)) / (model.mass * model.g))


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
