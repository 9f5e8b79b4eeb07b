"""Time responses of linear models: :func:`simulate_linear` (results as :class:`~phugoid.linear.timehistory.TimeHistory`).

The response is exact for inputs held constant over each sample (zero-order
hold, :mod:`phugoid.core.lsim`).  Besides the model's states it gives derived
outputs (flight-path angle, normal load factor at the c.g. and at a point
ahead of it, altitude change) and accepts wind disturbances as extra inputs
(Stengel's ``L`` matrix).
"""
from __future__ import annotations

import math
import weakref

import numpy as np

from phugoid.core.lsim import NO_OUTPUTS, output_spec, simulate_one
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

_COLS: dict = {}        # tuple of input columns -> the same as a read-only int array (made once)
_DEFAULTS: dict = {}    # id(model) -> (weak reference, {(nz_x, gamma0): default outputs}), see _default_spec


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


def _default_outputs(model: LinearModel, Ba, nz_x, gamma0: float) -> tuple[tuple[str, ...], list]:
    """The default output names and their specs (as :func:`_derived` gives them, for the input columns ``Ba``)."""
    if model.axes == "lateral":
        cands = ("n_y",)
    else:
        cands = ("alpha", "theta", "gamma", "n_z", "n_z_x", "h")
    names, specs = [], []
    for name in cands:
        if name in model.states or (name == "n_z_x" and nz_x is None):
            continue
        try:
            specs.append(_derived(model, model.A, Ba, name, nz_x=nz_x, gamma0=gamma0))
        except ModelError:
            continue
        names.append(name)
    return tuple(names), specs


def _inputs(model: LinearModel, inputs, N: int):
    """(names, units, B, active columns, sources) for the model's inputs and the wind inputs given.

    ``B`` has one column per name (the model's ``B``, read-only, then the
    wind columns); ``sources`` one float array of N samples per active
    column, in the order of the columns (a scalar is held).
    """
    names = model.inputs
    if not inputs:
        return names, model.input_units, model.B, _cols(()), ()
    try:
        if len(inputs) == 1:                # the common case, kept short: one of the model's inputs
            (key, val), = inputs.items()
            cols = (names.index(key),)
            v = np.asarray(val, dtype=float)
            if v.shape != (N,):
                v = _samples(key, v, N)
            active = _COLS.get(cols)
            return names, model.input_units, model.B, _cols(cols) if active is None else active, (v,)
        given = sorted((names.index(key), key, val) for key, val in inputs.items())
        return (names, model.input_units, model.B, _cols(tuple(g[0] for g in given)),
                tuple(_samples(key, val, N) for _, key, val in given))
    except ValueError:                      # a wind input, or an unknown one
        pass
    units = model.input_units
    extra = []
    for key in inputs:
        if key in names:
            continue
        if key not in WIND_INPUTS:
            have = ", ".join(list(model.inputs) + list(WIND_INPUTS)) or "none"
            raise ModelError(f"model has no input '{key}' (inputs: {have})")
        names += (key,)
        units += (WIND_INPUTS[key],)
        extra.append(_wind_column(model, key))
    B = np.column_stack([model.B] + extra)
    B.setflags(write=False)                 # as the model's: one compiled kernel for both
    given = sorted((names.index(key), key, val) for key, val in inputs.items())
    return (names, units, B, _cols(tuple(g[0] for g in given)),
            tuple(_samples(key, val, N) for _, key, val in given))


def _samples(key: str, val, N: int) -> np.ndarray:
    """One input's N samples as a float array (a scalar is held)."""
    v = np.asarray(val, dtype=float)
    if v.shape != (N,):
        if v.ndim:
            raise DataError(f"input '{key}' must have {N} samples (one per time), got shape {v.shape}")
        v = np.full(N, float(v))
    return v


def _cols(cols: tuple) -> np.ndarray:
    """The input columns as a read-only int array, made once per tuple of columns."""
    a = _COLS.get(cols)
    if a is None:
        a = _COLS[cols] = np.array(cols, dtype=np.int64)
        a.setflags(write=False)
    return a


def _default_spec(model: LinearModel, B, nz_x, gamma0: float):
    """(names, units, packed spec, number of integrals) of the default outputs.

    Worked out once per model object and (nz_x, gamma0) when ``B`` is the
    model's own (no wind inputs), and kept while the model lives: they depend
    on the model's matrices only, which a LinearModel never changes.
    """
    if B is not model.B:
        names, specs = _default_outputs(model, B, nz_x, gamma0)
        return _spec_of(names, specs, model.n_states, B.shape[1])
    key = id(model)
    entry = _DEFAULTS.get(key)
    if entry is None or entry[0]() is not model:
        entry = _DEFAULTS[key] = (weakref.ref(model, lambda _, k=key: _DEFAULTS.pop(k, None)), {})
    got = entry[1].get((nz_x, gamma0))
    if got is None:
        names, specs = _default_outputs(model, B, nz_x, gamma0)
        got = entry[1][nz_x, gamma0] = _spec_of(names, specs, model.n_states, B.shape[1])
    return got


def _spec_of(names, specs, n: int, m_all: int):
    units = tuple([DERIVED_OUTPUTS[o] for o in names])
    if not specs:
        return names, units, NO_OUTPUTS, 0
    spec = _output_spec(specs, n, m_all)
    return names, units, spec, int(spec[1])


def _output_spec(specs, n: int, m_all: int) -> np.ndarray:
    """The derived outputs' rows packed for :func:`phugoid.core.lsim.simulate_one`."""
    p = len(specs)
    ints = [r for r in range(p) if specs[r][0] != "lin"]
    C = np.zeros((p, n))
    D = np.zeros((p, m_all))
    iof = np.full(p, -1)
    for r, (kind, c, d) in enumerate(specs):
        if kind == "lin":
            C[r] = c
            D[r] = d
    iof[ints] = np.arange(len(ints))
    Ci = np.array([specs[r][1] for r in ints]).reshape(len(ints), n)
    Di = np.array([specs[r][2] for r in ints]).reshape(len(ints), m_all)
    return output_spec(C, D, Ci, Di, iof)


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
        ``"auto"``: numba when it is installed, else numpy (see
        :mod:`phugoid.core.lsim`); the one that ran is the result's
        ``backend``.
    name : str, optional
        Label of the result; the model's name by default.

    Returns
    -------
    TimeHistory

    Notes
    -----
    Zero-order hold: ``x[k+1] = Ad x[k] + Bd u[k]`` with ``[Ad, Bd]`` from
    ``expm([[A, B], [0, 0]] dt)``, as :func:`scipy.signal.lsim` with
    ``interp=False``; the model is discretised once per call, for the
    inputs given (the others are zero), by :func:`phugoid.core.lsim.simulate_one`.
    The rows of the default outputs are worked out once per model object
    (and ``nz_x``, ``gamma0``) and kept while it lives.  Derived outputs
    (perturbations from trim):

    * ``gamma = theta - alpha`` (stability axes), or the state itself;
    * ``n_z = (V0 / g) gamma_dot - sin(gamma0) gamma`` [g], the change of the
      load factor normal to the flight path, positive in a pull-up
      (Stengel, Stengel (2014a): ``n_z = (V_N/g)(q - alpha_dot)``), with
      ``gamma_dot`` from the model's own rows, so a step in elevator gives a
      jump in ``n_z``;
    * ``n_z_x = n_z + (x / g) q_dot`` at ``x`` metres ahead of the c.g.;
    * ``h``: ``h_dot = V0 cos(gamma0) gamma + sin(gamma0) u``, integrated
      exactly as a state of the discretised system (augmented matrix);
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
    if t.ndim != 1 or t.shape[0] < 2:
        raise DataError(f"t must be a 1-D array of at least 2 times [s], got shape {t.shape}")
    names, units, B, active, srcs = _inputs(model, inputs, t.shape[0])
    x_init = None if x0 is None else _initial_state(model, x0)

    # outputs: y = C x + D u (+ an integral z, z_dot = Ci x + Di u)
    if outputs is None:
        out_names, out_units, spec, n_int = _default_spec(model, B, nz_x, float(gamma0))
    elif outputs:
        out_names = tuple(outputs)
        specs = [_derived(model, model.A, B, o, nz_x=nz_x, gamma0=float(gamma0)) for o in out_names]
        allnames = model.states + out_names + names
        if len(set(allnames)) != len(allnames):
            raise DataError(f"TimeHistory names must be unique, got {', '.join(allnames)}")
        out_units = tuple([DERIVED_OUTPUTS[o] for o in out_names])
        spec = _output_spec(specs, model.n_states, B.shape[1])
        n_int = int(spec[1])
    else:
        out_names = out_units = ()
        spec, n_int = NO_OUTPUTS, 0

    try:
        t, U, X, Y, used, finite = simulate_one(model.A, B, spec, n_int, active, srcs, x_init, t, backend)
    except DataError:
        bad = [names[j] for j, v in zip(active.tolist(), srcs) if not np.all(np.isfinite(v))]
        if bad:
            raise DataError(f"input '{bad[0]}' must be finite (no NaN or inf)") from None
        raise
    if not finite:
        bad = [not np.all(np.isfinite(a)) for a in (*X.T, *Y.T)]
        what = (model.states + out_names)[bad.index(True)] if any(bad) else model.states[0]
        raise ModelError(f"the response of {what} overflows (not finite): the input or initial condition is too "
                         f"large for the model")
    return TimeHistory.from_owned(t, X, Y, U, model.states, model.state_units, out_names, out_units, names, units,
                                  model.name if name is None else name, float(model.V0),
                                  {"nz_x": nz_x, "gamma0": float(gamma0)}, used)


def _initial_state(model: LinearModel, x0) -> np.ndarray:
    """x0 as a read-only array of the model's n states [state units] (from an array or a dict by name)."""
    n = model.n_states
    if isinstance(x0, dict):
        x_init = np.zeros(n)
        for key, val in x0.items():
            x_init[model.state_index(key)] = float(val)
    else:
        x_init = np.array(x0, dtype=float).reshape(-1)
        if x_init.shape != (n,):
            raise DataError(f"x0 must have {n} values (states {', '.join(model.states)}), got {x_init.size}")
    if not np.all(np.isfinite(x_init)):
        raise DataError(f"x0 must be finite (no NaN or inf): {dict(zip(model.states, x_init.tolist()))}")
    x_init.setflags(write=False)            # as the zero state the kernel gets otherwise: one compiled kernel
    return x_init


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
