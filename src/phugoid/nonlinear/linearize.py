"""Linearisation of the nonlinear model about a trim point: F, G and L.

Stengel (2012), Stengel (2014a) and Stengel (2014b): the perturbation
dynamics about a nominal (trimmed) point are dx_dot = F dx + G du + L dw
with the Jacobians F = df/dx, G = df/du, L = df/dw of the nonlinear
equations (:mod:`phugoid.nonlinear.model`, :mod:`phugoid.core.eom`).  Two ways:

``method="numerical"`` (every form)
    Central differences (Stengel (2014a), "Numerical calculation of the
    sensitivity matrices"; Stengel (2014b), "Numerical estimation of the
    Jacobian matrix"),
    column j = [f(x + h_j e_j) - f(x - h_j e_j)] / (2 h_j), with the step
    rule h_j = eps^(1/3) max(|x_j|, s_j): eps the machine precision, s_j a
    typical size of the variable (the trim speed for velocities, 1 rad for
    angles, 1 rad/s for rates, 1 for throttle, 1000 m for positions).  The
    cube root balances the O(h^2) truncation error of the central difference
    against the O(eps/h) rounding error, leaving about eps^(2/3) ~ 4e-11
    relative error.

``method="analytical"`` (hybrid form)
    Stengel's term-by-term formulas (Stengel (2012), "Sensitivity of velocity
    dynamics to state perturbations" and the following slides), with the
    thrust incidence i kept, evaluated with the coefficient partials of the
    aerodynamic model (:meth:`phugoid.nonlinear.aero.AeroModel.longitudinal_partials`),
    then corrected for the alpha_dot derivatives (which the slides leave
    out) by solving the implicit equation: F = (I - a e_4^T)^-1 F_0 with
    a = (-D_ad/m, L_ad/(mV), M_ad/I_yy, -L_ad/(mV)), the force and moment per
    unit alpha_dot.  Valid at equilibrium points (alpha_dot = 0).

Disturbances are a wind along the trim stability axes (fixed in the earth):
``u_wind`` along the trim velocity (positive forward: a tailwind), ``w_wind``
normal to it (positive down), ``v_wind`` to the right (12-state), all
[m/s], as in :func:`phugoid.linear.response.simulate_linear`.  For the hybrid form
the exact derivative differs from Stengel (2012)'s shortcut df/dalpha_wind =
-df/dalpha by the tilt of the lift and drag with the relative wind: row 1
has (C_D_alpha - C_L) qbar S / m where -df/dalpha has (C_T sin(alpha + i) +
C_D_alpha) qbar S / m.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phugoid.errors import ModelError
from phugoid.linear.model import LinearModel
from phugoid.core.eom import stability_wind_to_earth
from phugoid.nonlinear.compiled import FORM_CODES, altitude_error, resolve
from phugoid.nonlinear.model import FORMS, UNITS, NonlinearModel
from phugoid.nonlinear.trim_point import TrimPoint, _alt

__all__ = ["Jacobians", "linearize", "central_difference", "step_sizes", "hybrid_jacobians",
           "linearize_batch"]

EPS_STEP = np.finfo(float).eps ** (1.0 / 3.0)

LON_STATES = ("u", "w", "q", "theta")
LAT_STATES = ("v", "p", "r", "phi", "psi")


@dataclass(frozen=True)
class Jacobians:
    """F, G and L of the nonlinear model at a trim point.

    Attributes
    ----------
    F : ndarray (n, n)
        df/dx [SI].
    G : ndarray (n, m)
        df/du.
    L : ndarray (n, k)
        df/dw for the wind disturbances.
    states, state_units, inputs, input_units, disturbances, disturbance_units : tuple of str
    form : str
        ``body``, ``body6``, ``hybrid``, ``hybrid6`` or ``full``.
    method : str
        ``numerical`` or ``analytical``.
    name : str
    V0 [m/s], g [m/s^2], rho [kg/m^3] : float
    point : TrimPoint
    """

    F: np.ndarray
    G: np.ndarray
    L: np.ndarray
    states: tuple[str, ...]
    state_units: tuple[str, ...]
    inputs: tuple[str, ...]
    input_units: tuple[str, ...]
    disturbances: tuple[str, ...]
    disturbance_units: tuple[str, ...]
    form: str
    method: str
    name: str = ""
    V0: float = float("nan")
    g: float = 9.80665
    rho: float = float("nan")
    point: TrimPoint | None = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        for k in ("F", "G", "L"):
            a = np.array(getattr(self, k), dtype=float)
            a.setflags(write=False)
            object.__setattr__(self, k, a)

    def linear_model(self, *, with_disturbances: bool = False) -> LinearModel:
        """The (F, G) pair as a :class:`~phugoid.linear.model.LinearModel`.

        For the 12-state form use :meth:`longitudinal` or :meth:`lateral`.
        With ``with_disturbances`` the L columns are appended to B.
        """
        B, inp, iu = self.G, self.inputs, self.input_units
        if with_disturbances:
            B = np.hstack([self.G, self.L])
            inp, iu = inp + self.disturbances, iu + self.disturbance_units
        axes = "longitudinal" if self.form != "full" else "full"
        return LinearModel(self.F, B, self.states, self.state_units, inp, iu, axes=axes, form=f"nonlinear-{self.form}",
                           V0=self.V0, g=self.g, name=self.name, rho=self.rho)

    def _block(self, states, axes):
        idx = [self.states.index(s) for s in states]
        lon_in = {"elevator", "stabilizer", "flap", "throttle"}
        jin = [j for j, n in enumerate(self.inputs) if (n in lon_in) == (axes == "longitudinal")]
        return LinearModel(self.F[np.ix_(idx, idx)], self.G[np.ix_(idx, jin)], tuple(states),
                           tuple(self.state_units[i] for i in idx), tuple(self.inputs[j] for j in jin),
                           tuple(self.input_units[j] for j in jin), axes=axes,
                           form=f"nonlinear-{self.form}-block", V0=self.V0, g=self.g, name=self.name, rho=self.rho)

    def longitudinal(self) -> LinearModel:
        """The longitudinal block (u, w, q, theta) of a 12-state linearisation."""
        if self.form != "full":
            return self.linear_model()
        return self._block(LON_STATES, "longitudinal")

    def lateral(self) -> LinearModel:
        """The lateral-directional block (v, p, r, phi, psi) of a 12-state linearisation (body axes)."""
        if self.form != "full":
            raise ModelError(f"a {self.form} linearisation has no lateral states; use form='full'")
        return self._block(LAT_STATES, "lateral")

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of F [1/s]."""
        return np.linalg.eigvals(self.F)

    def to_dict(self) -> dict:
        return {"F": self.F.tolist(), "G": self.G.tolist(), "L": self.L.tolist(), "states": list(self.states),
                "state_units": list(self.state_units), "inputs": list(self.inputs),
                "input_units": list(self.input_units), "disturbances": list(self.disturbances),
                "disturbance_units": list(self.disturbance_units), "form": self.form, "method": self.method,
                "name": self.name, "V0": self.V0}

    def __repr__(self) -> str:
        rows = [f"Jacobians {self.name!r} ({self.form}, {self.method}), states "
                + ", ".join(f"{s} [{u}]" for s, u in zip(self.states, self.state_units)),
                "  inputs " + ", ".join(f"{s} [{u}]" for s, u in zip(self.inputs, self.input_units))]
        with np.printoptions(precision=5, linewidth=140):
            rows += ["  F =\n" + str(self.F), "  G =\n" + str(self.G)]
        return "\n".join(rows)


# ---------------------------------------------------------------------------
# numerical
# ---------------------------------------------------------------------------

def _typical(unit: str, V0: float) -> float:
    return {"m/s": V0, "rad": 1.0, "rad/s": 1.0, "m": 1000.0, "-": 1.0}.get(unit, 1.0)


def step_sizes(values, typical, *, rel: float | None = None) -> np.ndarray:
    """Central-difference steps h_j = rel * max(|x_j|, s_j) with rel = eps^(1/3) by default.

    Parameters
    ----------
    values : array_like
        The point [SI].
    typical : array_like
        Typical magnitudes s_j [SI], so that variables that are zero at the
        point get a sensible step.
    rel : float, optional
        Relative step (default machine-eps ** (1/3), about 6e-6).
    """
    rel = EPS_STEP if rel is None else float(rel)
    h = rel * np.maximum(np.abs(np.asarray(values, dtype=float)), np.asarray(typical, dtype=float))
    # make the step exactly representable so x + h - x == h
    x = np.asarray(values, dtype=float)
    return (x + h) - x


def central_difference(fun, z0, steps) -> np.ndarray:
    """Jacobian of ``fun`` at ``z0`` by central differences, all columns in one stacked call.

    Parameters
    ----------
    fun : callable
        ``fun(Z)`` for Z of shape (k, len(z0)) returns shape (k, n).
    z0 : array_like
        The point.
    steps : array_like
        Step per variable.
    """
    z0 = np.asarray(z0, dtype=float)
    steps = np.asarray(steps, dtype=float)
    k = z0.size
    Z = np.repeat(z0[None, :], 2 * k, axis=0)
    i = np.arange(k)
    Z[2 * i, i] += steps
    Z[2 * i + 1, i] -= steps
    R = np.asarray(fun(Z))
    return ((R[0::2] - R[1::2]) / (2.0 * steps[:, None])).T


def _disturbances(form):
    return ("u_wind", "v_wind", "w_wind") if form == "full" else ("u_wind", "w_wind")


_STATE_UNITS = {f: tuple(UNITS[s] for s in states) for f, states in FORMS.items()}


def linearize(point: TrimPoint, *, form: str = "hybrid", method: str = "numerical",
              rel_step: float | None = None, backend: str = "auto") -> Jacobians:
    """F, G and L of the nonlinear model at a trim point.

    Parameters
    ----------
    point : TrimPoint
        From :func:`phugoid.nonlinear.trim.trim` (or :func:`phugoid.nonlinear.trim_point.reference_point`).
    form : str
        ``"hybrid"`` (V, gamma, q, alpha; default), ``"body"``, ``"body6"``,
        ``"hybrid6"`` or ``"full"`` (12 states).
    method : {"numerical", "analytical"}
        Central differences (any form) or Stengel's formulas (hybrid only).
    rel_step : float, optional
        Relative central-difference step (default eps^(1/3)).
    backend : {"auto", "numba", "numpy"}
        ``"numerical"``: the central differences on the compiled right-hand
        side (``"numba"``; ``"auto"`` where numba is installed and the model
        has no user callable, :mod:`phugoid.nonlinear.compiled`) or on the
        Python one (``"numpy"``); the same steps, the same Jacobians to
        rounding.

    Returns
    -------
    Jacobians
    """
    if not isinstance(point, TrimPoint):
        raise ModelError(f"linearize needs a TrimPoint (from phugoid.nonlinear.trim.trim), got {type(point).__name__}")
    model = point.model
    states = model.states(form)
    if method == "analytical":
        if form != "hybrid":
            raise ModelError(f"analytical Jacobians are Stengel's hybrid-form formulas; use form='hybrid' "
                             f"or method='numerical' (got form '{form}')")
        F, G, L = hybrid_jacobians(model, point)
    elif method == "numerical":
        F, G, L = _numerical(model, point, form, rel_step, backend)
    else:
        raise ModelError(f"method must be 'numerical' or 'analytical', got {method!r}")
    rho, _ = model.air(_alt(model, point.h))
    dist = _disturbances(form)
    return Jacobians(F=F, G=G, L=L, states=states, state_units=_STATE_UNITS[form],
                     inputs=model.inputs_for(form), input_units=model.input_units(form), disturbances=dist,
                     disturbance_units=("m/s",) * len(dist), form=form, method=method, name=model.name,
                     V0=point.V, g=model.g, rho=float(rho), point=point)


def _typicals(model, form, *, with_winds=True):
    """(s_j with 1 for speeds, which j are speeds) over (states, inputs[, winds]) of ``form`` (:func:`_typical`).

    Kept per model object: it depends only on the model's lists of states and inputs.
    """
    cache = model.__dict__.setdefault("_typ_cache", {})
    key = (form, with_winds)
    if key not in cache:
        units = [UNITS[s] for s in model.states(form)] + list(model.input_units(form)) + \
            (["m/s"] * len(_disturbances(form)) if with_winds else [])
        cache[key] = (np.array([_typical(u, 1.0) for u in units]), np.array([u == "m/s" for u in units]))
    return cache[key]


def _numerical(model, point, form, rel_step, backend):
    x0 = point.state(form)
    u0 = point.input_vector(form)
    n, m = x0.size, u0.size
    k = len(_disturbances(form))
    z0 = np.concatenate([x0, u0, np.zeros(k)])
    base, mps = _typicals(model, form)
    ha = _alt(model, point.h) if form in ("body", "hybrid") else None
    kern, P, tab, _ = resolve(model, backend, 2 * z0.size)
    if kern is not None:
        J = np.empty((1, n, n + m + k))
        if kern["jacobians"](P, tab, FORM_CODES[form], z0.reshape(1, -1), n, m, k, float(point.gamma), ha is None,
                             np.array([0.0 if ha is None else float(ha)]), base, mps, np.array([float(point.V)]),
                             EPS_STEP if rel_step is None else float(rel_step), J, np.zeros(2)):
            altitude_error(model, point.h)
        return J[0, :, :n], J[0, :, n:n + m], J[0, :, n + m:]
    typ = np.where(mps, point.V, base)
    steps = step_sizes(z0, typ, rel=rel_step)

    def fun(Z):
        X, U, W = Z[:, :n], Z[:, n:n + m], Z[:, n + m:]
        wind = stability_wind_to_earth(W, point.gamma)
        if form == "full":
            return model.f_full(X, U, wind)
        return model.f(form, X, U, wind, h=ha)

    J = central_difference(fun, z0, steps)
    return J[:, :n], J[:, n:n + m], J[:, n + m:]


def linearize_batch(model: NonlinearModel, X, U, *, form: str = "hybrid", h=None, rel_step: float | None = None,
                    backend: str = "auto"):
    """F (N, n, n) and G (N, n, m) at N points at once, by central differences.

    Parameters
    ----------
    model : NonlinearModel
    X : array_like, shape (N, n)
        States of ``form``.
    U : array_like, shape (N, m)
        Inputs (order ``model.inputs_for(form)``).
    form : str
    h : array_like, shape (N,), optional
        Altitudes of the 4-state forms [m].
    rel_step : float, optional
        Relative step (default eps^(1/3)).
    backend : {"auto", "numba", "numpy"}
        As :func:`linearize`: one compiled loop over the points, or the
        stacked Python right-hand side.
    """
    X = np.asarray(X, dtype=float)
    U = np.asarray(U, dtype=float)
    N, n = X.shape
    m = U.shape[1]
    Z0 = np.concatenate([X, U], axis=1)
    k = n + m
    rel = EPS_STEP if rel_step is None else rel_step
    kern, P, tab, _ = resolve(model, backend, 2 * k * N)
    V0 = np.abs(X[:, 0]) if form.startswith("hybrid") else np.hypot(X[:, 0], X[:, 1])
    if kern is not None:      # the steps below, in the loop
        base, mps = _typicals(model, form, with_winds=False)
        J = np.empty((N, n, k))
        H = np.zeros(1) if h is None else np.array(np.broadcast_to(np.asarray(h, dtype=float), (N,)))  # writable:
        # a read-only array is another type to numba, and would compile the loop once more
        info = np.zeros(2)
        if kern["jacobians"](P, tab, FORM_CODES[form], Z0, n, m, 0, 0.0, h is None, H, base, mps, np.array(V0),
                             float(rel), J, info):
            altitude_error(model, info[1])
        return J[:, :, :n], J[:, :, n:]
    units = [UNITS[s] for s in model.states(form)] + list(model.input_units(form))
    typ = np.array([[(v if u == "m/s" else _typical(u, 1.0)) for u in units] for v in [1.0]])
    typ = np.where(np.array(units) == "m/s", V0[:, None], typ)
    steps = (Z0 + rel * np.maximum(np.abs(Z0), typ)) - Z0
    Z = np.repeat(Z0[:, None, :], 2 * k, axis=1)
    i = np.arange(k)
    Z[:, 2 * i, i] += steps
    Z[:, 2 * i + 1, i] -= steps
    hh = None if h is None else np.asarray(h, dtype=float)[:, None]
    R = model.f(form, Z[..., :n], Z[..., n:], h=hh)
    J = ((R[:, 0::2] - R[:, 1::2]) / (2.0 * steps[:, :, None])).transpose(0, 2, 1)
    return J[:, :, :n], J[:, :, n:]


# ---------------------------------------------------------------------------
# analytical (Stengel)
# ---------------------------------------------------------------------------

def hybrid_jacobians(model: NonlinearModel, point: TrimPoint):
    """Stengel's analytic F, G, L of the hybrid equations (V, gamma, q, alpha).

    Parameters
    ----------
    model : NonlinearModel
    point : TrimPoint
        A wings-level trim point (alpha_dot = 0).

    Returns
    -------
    (F, G, L) : ndarray
        F (4, 4), G (4, m) for ``model.inputs_for("hybrid")``, L (4, 2) for
        (u_wind, w_wind).

    Notes
    -----
    Stengel (2012), with C_X_V = dC_X/dV, C_X_q = dC_X/dq, C_X_alpha = dC_X/dalpha,
    qbar = rho V^2 / 2 and C_T = T / (qbar S), thrust at alpha + i to the velocity::

        df1/dV     = [(C_T_V cos(a+i) - C_D_V) qbar S + (C_T cos(a+i) - C_D) rho V S] / m
        df1/dgamma = -g cos(gamma)
        df1/dq     = -C_D_q qbar S / m
        df1/dalpha = -(C_T sin(a+i) + C_D_alpha) qbar S / m
        df2/dV     = [(C_T_V sin(a+i) + C_L_V) qbar S + (C_T sin(a+i) + C_L) rho V S] / (m V)
                     - [(C_T sin(a+i) + C_L) qbar S - m g cos(gamma)] / (m V^2)
        df2/dgamma = g sin(gamma) / V
        df2/dq     = C_L_q qbar S / (m V)
        df2/dalpha = (C_T cos(a+i) + C_L_alpha) qbar S / (m V)
        df3/dV     = (C_m_V qbar S c + C_m rho V S c) / I_yy,  df3/dgamma = 0,
        df3/dq     = C_m_q qbar S c / I_yy,  df3/dalpha = C_m_alpha qbar S c / I_yy
        df4/dx     = (0, 0, 1, 0) - df2/dx
        df1/d(delta) = (C_T_delta cos(a+i) - C_D_delta) qbar S / m, and likewise.

    The thrust moment T * arm adds arm dT/dV and arm dT/d(throttle) to the
    third row.  Then the alpha_dot correction (module docstring).
    """
    if point.kind == "turn" or point.phi != 0.0 or point.beta != 0.0:
        raise ModelError("Stengel's hybrid Jacobians are for wings-level flight")
    V, gam, q, alpha = point.state("hybrid")
    inputs = model.inputs_for("hybrid")
    u = point.input_vector("hybrid")
    ctl = dict(zip(inputs, u))
    rho, a = model.air(_alt(model, point.h))
    ae, th = model.aero, model.thrust
    S, c, m, Iy, g = ae.S, ae.c, model.mass, model.Iy, model.g
    qbar = 0.5 * rho * V * V
    qS = qbar * S
    P = ae.longitudinal_partials(alpha, V, a, q, ctl)
    CL, CD, Cm = P["CL"], P["CD"], P["Cm"]
    thr = ctl.get("throttle", 0.0)
    T, T_V, T_t = th.partials(thr, V, rho, V / a, a=a)
    CT = T / qS
    CT_V = (T_V - CT * rho * V * S) / qS
    ai = alpha + th.incidence
    ca, sa = math.cos(ai), math.sin(ai)
    arm = th.moment_arm
    F = np.zeros((4, 4))
    F[0] = [((CT_V * ca - CD["V"]) * qS + (CT * ca - CD["C"]) * rho * V * S) / m, -g * math.cos(gam),
            -CD["q"] * qS / m, -(CT * sa + CD["alpha"]) * qS / m]
    F[1] = [((CT_V * sa + CL["V"]) * qS + (CT * sa + CL["C"]) * rho * V * S) / (m * V)
            - ((CT * sa + CL["C"]) * qS - m * g * math.cos(gam)) / (m * V * V),
            g * math.sin(gam) / V, CL["q"] * qS / (m * V), (CT * ca + CL["alpha"]) * qS / (m * V)]
    F[2] = [(Cm["V"] * qS * c + Cm["C"] * rho * V * S * c + arm * T_V) / Iy, 0.0, Cm["q"] * qS * c / Iy,
            Cm["alpha"] * qS * c / Iy]
    F[3] = np.array([0.0, 0.0, 1.0, 0.0]) - F[1]
    G = np.zeros((4, len(inputs)))
    for j, name in enumerate(inputs):
        if name == "throttle":
            CTd = T_t / qS
            G[:, j] = [CTd * ca * qS / m, CTd * sa * qS / (m * V), arm * T_t / Iy, 0.0]
        else:
            G[:, j] = [-CD[name] * qS / m, CL[name] * qS / (m * V), Cm[name] * qS * c / Iy, 0.0]
        G[3, j] = -G[1, j]
    # wind along the trim velocity (u_wind) and normal to it (w_wind), exact
    D_V = CD["V"] * qS + CD["C"] * rho * V * S
    L_V = CL["V"] * qS + CL["C"] * rho * V * S
    M_V = Cm["V"] * qS * c + Cm["C"] * rho * V * S * c
    Lw = np.zeros((4, 2))
    Lw[:, 0] = [-(T_V * ca - D_V) / m, -(T_V * sa + L_V) / (m * V), -(M_V + arm * T_V) / Iy, 0.0]
    Lw[:, 1] = [(CD["alpha"] - CL["C"]) * qS / (m * V), -(CL["alpha"] + CD["C"]) * qS / (m * V * V),
                -Cm["alpha"] * qS * c / (Iy * V), 0.0]
    Lw[3] = -Lw[1]
    # alpha_dot terms: (I - a e4^T) x_dot = F0 x + ...
    CLad, CDad, Cmad = ae.alphadot_derivatives
    k = qS * c / (2.0 * V)
    avec = np.array([-k * CDad / m, k * CLad / (m * V), k * c * Cmad / Iy, -k * CLad / (m * V)])
    Minv = np.linalg.inv(np.eye(4) - np.outer(avec, [0.0, 0.0, 0.0, 1.0]))
    return Minv @ F, Minv @ G, Minv @ Lw
