"""Time responses of linear models: :func:`simulate_linear` (results as :class:`~phugoid.linear.timehistory.TimeHistory`).

The response is exact for inputs held constant over each sample (zero-order
hold, :mod:`phugoid.core.lsim`).  Besides the model's states it gives derived
outputs (flight-path angle, normal load factor at the c.g. and at a point
ahead of it, altitude change) and accepts wind disturbances as extra inputs
(Stengel's ``L`` matrix).
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.core.lsim import lsim_zoh, uniform_step
from phugoid.errors import DataError, ModelError
from phugoid.linear.model import LinearModel
from phugoid.linear.timehistory import TimeHistory

__all__ = ["simulate_linear", "initial_condition_responses", "WIND_INPUTS", "DERIVED_OUTPUTS"]

#: Wind disturbance inputs and their SI units.
WIND_INPUTS: dict[str, str] = {
    "u_wind": "m/s",        # axial wind, along the stability x axis (positive forward)
    "w_wind": "m/s",        # normal wind, along the stability z axis (positive down)
    "alpha_wind": "rad",    # w_wind / V0
    "v_wind": "m/s",        # lateral wind, along the y axis (positive right)
    "beta_wind": "rad",     # v_wind / V0
}

#: Derived outputs and their units.
DERIVED_OUTPUTS: dict[str, str] = {
    "gamma": "rad",         # flight-path angle change
    "n_z": "g",             # normal load factor change at the c.g., positive up (pull-up)
    "n_z_x": "g",           # the same at the point nz_x ahead of the c.g.
    "h": "m",               # altitude change
    "n_y": "g",             # lateral load factor change at the c.g., positive right
    "alpha": "rad",         # when the model's state is w
    "theta": "rad",         # when the model's states are gamma and alpha
}

def _idx(model: LinearModel, *names):
    for n in names:
        if n in model.states:
            return model.states.index(n)
    return None


def _need_V0(model: LinearModel, what: str) -> float:
    V0 = float(model.V0)
    if not (np.isfinite(V0) and V0 > 0):
        raise ModelError(f"{what} needs the model's reference airspeed V0 [m/s], which is not set")
    return V0


def _wind_column(model: LinearModel, name: str) -> np.ndarray:
    """Column of Stengel's L matrix for one wind input.

    The aerodynamic forces see the motion relative to the air, so a wind
    component enters exactly like minus the matching state: ``L[:, u_wind] =
    -A[:, u]``, ``L[:, alpha_wind] = -A[:, alpha]`` (Stengel (2012): df/dV_wind =
    -df/dV, df/dalpha_wind = -df/dalpha).
    """
    A = model.A
    i_u = _idx(model, "u", "V")
    i_a, i_w = _idx(model, "alpha"), _idx(model, "w")
    i_b, i_v = _idx(model, "beta"), _idx(model, "v")
    if name == "u_wind" and i_u is not None:
        return -A[:, i_u]
    if name == "alpha_wind":
        if i_a is not None:
            return -A[:, i_a]
        if i_w is not None:
            return -A[:, i_w] * _need_V0(model, "alpha_wind")
    if name == "w_wind":
        if i_w is not None:
            return -A[:, i_w]
        if i_a is not None:
            return -A[:, i_a] / _need_V0(model, "w_wind")
    if name == "beta_wind":
        if i_b is not None:
            return -A[:, i_b]
        if i_v is not None:
            return -A[:, i_v] * _need_V0(model, "beta_wind")
    if name == "v_wind":
        if i_v is not None:
            return -A[:, i_v]
        if i_b is not None:
            return -A[:, i_b] / _need_V0(model, "v_wind")
    raise ModelError(f"wind input '{name}' does not apply to a model with states {', '.join(model.states)}")


def _rate_row(Aa, Ba, c):
    """(c A, c B): the row giving d/dt (c x) = c A x + c B u."""
    return c @ Aa, c @ Ba


def _derived(model: LinearModel, Aa, Ba, name: str, *, nz_x, gamma0):
    """Return ('lin', c, d) for y = c x + d u, or ('int', c, d) for y_dot = c x + d u."""
    n = model.n_states
    e = np.eye(n)
    g = float(model.g)
    i_u = _idx(model, "u", "V")
    i_a, i_w = _idx(model, "alpha"), _idx(model, "w")
    i_q, i_th, i_ga = _idx(model, "q"), _idx(model, "theta"), _idx(model, "gamma")
    zero_d = np.zeros(Ba.shape[1])

    def alpha_row():
        if i_a is not None:
            return e[i_a]
        if i_w is not None:
            return e[i_w] / _need_V0(model, "alpha from w")
        return None

    def gamma_row():
        if i_ga is not None:
            return e[i_ga]
        ar = alpha_row()
        if i_th is not None and ar is not None:
            return e[i_th] - ar
        return None

    if name == "alpha":
        c = alpha_row()
        if c is not None:
            return "lin", c, zero_d
    elif name == "theta":
        if i_th is not None:
            return "lin", e[i_th], zero_d
        ar = alpha_row()
        if i_ga is not None and ar is not None:
            return "lin", e[i_ga] + ar, zero_d
    elif name == "gamma":
        c = gamma_row()
        if c is not None:
            return "lin", c, zero_d
    elif name in ("n_z", "n_z_x"):
        c = gamma_row()
        if c is not None:
            V0 = _need_V0(model, "n_z")
            cg, dg = _rate_row(Aa, Ba, c)
            # Stengel (Stengel (2014a)): n_z = (V_N / g) d(gamma)/dt, plus the
            # gravity term -sin(gamma0) d(gamma) off level flight
            c_nz = V0 / g * cg - math.sin(gamma0) * c
            d_nz = V0 / g * dg
            if name == "n_z":
                return "lin", c_nz, d_nz
            if nz_x is None:
                raise ModelError("output 'n_z_x' needs nz_x, the distance of the point ahead of the c.g. [m]")
            if i_q is None:
                raise ModelError("output 'n_z_x' needs the pitch rate q among the states")
            cq, dq = _rate_row(Aa, Ba, e[i_q])
            # a point x ahead of the c.g. accelerates upward by x q_dot more
            return "lin", c_nz + float(nz_x) / g * cq, d_nz + float(nz_x) / g * dq
    elif name == "h":
        c = gamma_row()
        if c is not None:
            V0 = _need_V0(model, "h")
            # h_dot = V sin(gamma): d(h)_dot = V0 cos(gamma0) d(gamma) + sin(gamma0) d(V)
            ch = V0 * math.cos(gamma0) * c
            if i_u is not None and gamma0 != 0.0:
                ch = ch + math.sin(gamma0) * e[i_u]
            return "int", ch, zero_d
    elif name == "n_y":
        i_b, i_v, i_r, i_phi = _idx(model, "beta"), _idx(model, "v"), _idx(model, "r"), _idx(model, "phi")
        if i_r is not None and i_phi is not None and (i_b is not None or i_v is not None):
            V0 = _need_V0(model, "n_y")
            cb = e[i_b] if i_b is not None else e[i_v] / V0
            cbd, dbd = _rate_row(Aa, Ba, cb)
            # side specific force: a_y = V (beta_dot + r) - g phi (level flight)
            return "lin", V0 / g * (cbd + e[i_r]) - e[i_phi], V0 / g * dbd
    else:
        raise ModelError(f"unknown output '{name}': expected one of {', '.join(DERIVED_OUTPUTS)}")
    raise ModelError(f"output '{name}' cannot be derived from states {', '.join(model.states)}")


def _default_outputs(model: LinearModel, nz_x) -> tuple[str, ...]:
    if model.axes == "lateral":
        cands = ("n_y",)
    else:
        cands = ("alpha", "theta", "gamma", "n_z", "n_z_x", "h")
    out = []
    for name in cands:
        if name in model.states or (name == "n_z_x" and nz_x is None):
            continue
        try:
            _derived(model, model.A, model.B, name, nz_x=nz_x, gamma0=0.0)
        except ModelError:
            continue
        out.append(name)
    return tuple(out)


# ---------------------------------------------------------------------------
# simulation
# ---------------------------------------------------------------------------

def simulate_linear(model: LinearModel, t, inputs: dict | None = None, *, x0=None,
                    outputs: tuple[str, ...] | None = None, nz_x: float | None = None,
                    gamma0: float = 0.0, backend: str = "auto", name: str | None = None) -> TimeHistory:
    """Exact zero-order-hold response of a linear model.

    Parameters
    ----------
    model : LinearModel
        The model (SI units, radians).
    t : array_like, shape (N,)
        Uniform sample times [s].
    inputs : dict of str to array_like, optional
        Input histories by name, each of shape (N,) or a scalar (held) [SI,
        rad]: any of ``model.inputs`` (e.g. ``"elevator"`` [rad]) and the
        wind disturbances of :data:`WIND_INPUTS` (``"u_wind"`` [m/s],
        ``"alpha_wind"`` [rad], ...).  Missing model inputs are zero.
    x0 : array_like or dict, optional
        Initial state [state units]: an array of ``n`` values or a dict by
        state name (the rest zero).
    outputs : tuple of str, optional
        Derived outputs (:data:`DERIVED_OUTPUTS`); by default all that the
        model's states allow (``gamma``, ``n_z``, ``h`` for a longitudinal
        model; ``n_z_x`` too when ``nz_x`` is given).
    nz_x : float, optional
        Distance of the point for ``n_z_x`` ahead of the c.g. [m] (e.g. the
        pilot station).
    gamma0 : float
        Trim flight-path angle [rad], for the gravity term of ``n_z`` and the
        speed term of ``h``; 0 for level flight.
    backend : {"auto", "numba", "numpy"}
        See :mod:`phugoid.core.lsim`.
    name : str, optional
        Label of the result; the model's name by default.

    Returns
    -------
    TimeHistory

    Notes
    -----
    Zero-order hold: ``x[k+1] = Ad x[k] + Bd u[k]`` with ``[Ad, Bd]`` from
    ``expm([[A, B], [0, 0]] dt)``, as :func:`scipy.signal.lsim` with
    ``interp=False``.  Derived outputs (perturbations from trim):

    * ``gamma = theta - alpha`` (stability axes), or the state itself;
    * ``n_z = (V0 / g) gamma_dot - sin(gamma0) gamma`` [g], the change of the
      load factor normal to the flight path, positive in a pull-up
      (Stengel, Stengel (2014a): ``n_z = (V_N/g)(q - alpha_dot)``), with
      ``gamma_dot`` from the model's own rows, so a step in elevator gives a
      jump in ``n_z``;
    * ``n_z_x = n_z + (x / g) q_dot`` at ``x`` metres ahead of the c.g.;
    * ``h``: ``h_dot = V0 cos(gamma0) gamma + sin(gamma0) u``, integrated
      exactly by adding it as a state of the discretised system;
    * ``n_y = (V0 / g)(beta_dot + r) - phi`` [g] (lateral, level flight).

    Wind inputs follow Stengel's disturbance matrix (Stengel (2012), Stengel (2014b)):
    the aerodynamic forces see the air-relative motion, ``L[:, u_wind] =
    -A[:, u]`` and ``L[:, alpha_wind] = -A[:, alpha]``; ``u_wind`` is the
    wind along the stability x axis (positive forward: a tailwind gust lowers
    the airspeed), ``alpha_wind = w_wind / V0`` with ``w_wind`` positive down
    (a downdraft lowers the angle of attack).  Quasi-steady: the rate
    derivatives see the inertial rates.
    """
    if not isinstance(model, LinearModel):
        raise ModelError(f"model must be a LinearModel, got {type(model).__name__}")
    t = np.asarray(t, dtype=float)
    uniform_step(t)
    N = t.size
    n = model.n_states
    inputs = dict(inputs or {})

    # inputs: the model's, then any wind inputs given
    names = list(model.inputs)
    units = list(model.input_units)
    cols = [model.B[:, j] for j in range(model.B.shape[1])]
    for key in inputs:
        if key in names:
            continue
        if key in WIND_INPUTS:
            names.append(key)
            units.append(WIND_INPUTS[key])
            cols.append(_wind_column(model, key))
        else:
            have = ", ".join(list(model.inputs) + list(WIND_INPUTS)) or "none"
            raise ModelError(f"model has no input '{key}' (inputs: {have})")
    Ba = np.column_stack(cols) if cols else np.zeros((n, 0))
    U = np.zeros((N, len(names)))
    for key, val in inputs.items():
        U[:, names.index(key)] = input_samples(key, val, N)

    # initial state
    if x0 is None:
        x_init = np.zeros(n)
    elif isinstance(x0, dict):
        x_init = np.zeros(n)
        for key, val in x0.items():
            x_init[model.state_index(key)] = float(val)
    else:
        x_init = np.asarray(x0, dtype=float).reshape(-1)
        if x_init.shape != (n,):
            raise DataError(f"x0 must have {n} values (states {', '.join(model.states)}), got {x_init.size}")

    # outputs
    out_names = _default_outputs(model, nz_x) if outputs is None else tuple(outputs)
    specs = [_derived(model, model.A, Ba, o, nz_x=nz_x, gamma0=float(gamma0)) for o in out_names]
    n_int = sum(1 for s in specs if s[0] == "int")
    Aa = np.zeros((n + n_int, n + n_int))
    Aa[:n, :n] = model.A
    Baug = np.zeros((n + n_int, Ba.shape[1]))
    Baug[:n] = Ba
    C = np.zeros((n + len(specs), n + n_int))
    D = np.zeros((n + len(specs), Ba.shape[1]))
    C[:n, :n] = np.eye(n)
    k_int = n
    for r, (kind, c, d) in enumerate(specs):
        if kind == "lin":
            C[n + r, :n] = c
            D[n + r] = d
        else:
            Aa[k_int, :n] = c
            Baug[k_int] = d
            C[n + r, k_int] = 1.0
            k_int += 1
    xa0 = np.concatenate([x_init, np.zeros(n_int)])
    if not np.all(np.isfinite(x_init)):
        raise DataError(f"x0 must be finite (no NaN or inf): {dict(zip(model.states, x_init.tolist()))}")
    with np.errstate(over="ignore", invalid="ignore"):
        Y = lsim_zoh(Aa, Baug, U, t, xa0, C=C, D=D if np.any(D) else None, backend=backend)
    if not np.all(np.isfinite(Y)):
        col = int(np.argmax(~np.all(np.isfinite(Y), axis=0)))
        what = (model.states + tuple(out_names))[col]
        raise ModelError(f"the response of {what} overflows (not finite): the input or initial condition is too "
                         f"large for the model")

    return TimeHistory(
        t=t, states=Y[:, :n], outputs=Y[:, n:], inputs=U,
        state_names=model.states, state_units=model.state_units,
        output_names=out_names, output_units=tuple(DERIVED_OUTPUTS[o] for o in out_names),
        input_names=tuple(names), input_units=tuple(units),
        name=model.name if name is None else name, V0=float(model.V0),
        meta={"nz_x": nz_x, "gamma0": float(gamma0)})


def initial_condition_responses(model: LinearModel, t, *, magnitudes: dict | None = None,
                                outputs: tuple[str, ...] | None = None,
                                backend: str = "auto") -> tuple[TimeHistory, ...]:
    """Free responses to a unit initial value of each state in turn.

    Parameters
    ----------
    model : LinearModel
        The model.
    t : array_like
        Uniform sample times [s] (Stengel uses 0-6 s for the short period and
        0-100 s for the phugoid).
    magnitudes : dict of str to float, optional
        Initial value per state [state units]; 1 (SI) for a state not listed.
    outputs : tuple of str, optional
        Derived outputs, as in :func:`simulate_linear`.
    backend : str
        Recursion backend.

    Returns
    -------
    tuple of TimeHistory
        One per state, named ``"<model> x0: <state>=<value> <unit>"``.

    Notes
    -----
    Stengel, MAE 331 (Stengel (2012) and Stengel (2014a)), "4th-order initial-condition
    responses of business jet at two time scales": four initial conditions
    ``V(0), gamma(0), q(0), alpha(0)``.
    """
    magnitudes = dict(magnitudes or {})
    for key in magnitudes:
        model.state_index(key)
    res = []
    for s, unit in zip(model.states, model.state_units):
        v = float(magnitudes.get(s, 1.0))
        res.append(simulate_linear(model, t, x0={s: v}, outputs=outputs, backend=backend,
                                   name=f"{model.name} x0: {s}={v:g} {unit}".strip()))
    return tuple(res)


def input_samples(key: str, val, N: int) -> np.ndarray:
    """One input as N finite samples: a scalar is held constant; errors name the input.

    Parameters
    ----------
    key : str
        Input name (for the message).
    val : float or array_like, shape (N,)
        Value(s) in SI units and radians.
    N : int
        Number of time samples.
    """
    v = np.asarray(val, dtype=float)
    if v.ndim == 0:
        v = np.full(N, float(v))
    if v.shape != (N,):
        raise DataError(f"input '{key}' must have {N} samples (one per time), got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise DataError(f"input '{key}' must be finite (no NaN or inf)")
    return v
