"""Nonlinear simulation: integrate the equations of motion from a trim point.

:func:`simulate_nonlinear` trims the :class:`~phugoid.nonlinear.model.NonlinearModel`
(:func:`phugoid.nonlinear.trim.trim`), integrates the state equations of
:mod:`phugoid.core.eom` with scipy's ``solve_ivp`` or a fixed-step RK4, and
returns a :class:`~phugoid.linear.response.TimeHistory` of perturbations from
the trim with the same column names as the linear responses
(:mod:`phugoid.nonlinear.history`).

The right-hand side is compiled where it can be (:mod:`phugoid.nonlinear.compiled`:
the equations in ``core.flight_rhs``, the fixed-step RK4 loop in ``core.flight_loops``,
numba): RK4 then runs entirely in the compiled loop, the inputs sampled per step; the
adaptive solvers call the compiled right-hand side.  A model with a user callable runs on the
Python right-hand side, and ``meta["backend"]``, ``meta["backend_note"]`` say which ran and why.
"""
from __future__ import annotations

import math
import time

import numpy as np

from phugoid.core import eom
from phugoid.core.flight_loops import NONFINITE
from phugoid.core.flight_rhs import NAUX
from phugoid.errors import DataError, ModelError
from phugoid.linear.response import input_samples
from phugoid.nonlinear.compiled import FORM_CODES, altitude_error, resolve
from phugoid.nonlinear.history import as_history
from phugoid.nonlinear.model import FORMS, METHODS, UNITS, NonlinearModel, nonlinear_model
from phugoid.nonlinear.trim import trim
from phugoid.nonlinear.trim_point import TrimPoint


_WIND_KEYS = ("u_wind", "v_wind", "w_wind", "alpha_wind", "beta_wind")


def _rk4(fun, t, X0, Useg, n_sub):
    N = t.size
    X = np.empty((N, X0.size))
    X[0] = X0
    x = X0.copy()
    nfev = 0
    for k in range(N - 1):
        h = (t[k + 1] - t[k]) / n_sub
        u, w = Useg[k]
        for _ in range(n_sub):
            k1 = fun(x, u, w)
            k2 = fun(x + 0.5 * h * k1, u, w)
            k3 = fun(x + 0.5 * h * k2, u, w)
            k4 = fun(x + h * k3, u, w)
            x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            nfev += 4
        X[k + 1] = x
    return X, nfev


def simulate_nonlinear(aircraft, condition=None, t=None, inputs: dict | None = None, *, method: str = "RK45",
                       form: str = "body6", x0: dict | None = None, gamma: float = 0.0, rtol: float = 1e-8,
                       atol: float | None = None, max_step: float | None = None, name: str | None = None,
                       max_segments: int = 400, backend: str = "auto", **model_options):
    """Nonlinear time response from a trim point, as perturbations from the trim.

    Parameters
    ----------
    aircraft : Aircraft or NonlinearModel
        The aircraft (a model is built from ``condition`` with
        ``model_options``, see :func:`nonlinear_model`) or a ready model.
    condition : str, FlightCondition or TrimPoint, optional
        The condition to trim at (level flight, or a climb at ``gamma``), or
        a trim point from :func:`phugoid.nonlinear.trim.trim` to start from.
    t : array_like, shape (N,)
        Sample times [s], increasing (uniform for ``method="RK4"``).
    inputs : dict, optional
        Input perturbations from trim by name: model inputs of ``form``
        (``"elevator"`` [rad], ``"throttle"`` [-] ...) and wind along the trim
        stability axes (``"u_wind"``, ``"w_wind"``, ``"v_wind"`` [m/s],
        ``"alpha_wind"``, ``"beta_wind"`` [rad]); each an array of N samples
        (held over each step, as :func:`phugoid.linear.response.simulate_linear`), a
        scalar, or a callable ``f(t) -> value``.
    method : str
        ``"RK45"`` (default), ``"DOP853"``, ``"LSODA"``, ``"BDF"``, ``"Radau"``,
        ``"RK23"`` (scipy ``solve_ivp``) or ``"RK4"`` (classical fixed step).
    form : str
        ``"body6"`` (default: u, w, q, theta, x, z with the atmosphere varying
        with altitude), ``"body"``, ``"hybrid"``, ``"hybrid6"`` or ``"full"``.
    x0 : dict, optional
        Initial perturbations of states of ``form`` by name [SI].
    gamma : float
        Flight-path angle of the trim [rad] when ``condition`` is not a TrimPoint.
    rtol, atol : float
        solve_ivp tolerances; ``atol`` defaults to ``rtol`` times a typical size per state.
    max_step : float, optional
        Largest step [s] (solve_ivp), or RK4 substep (default the sample interval).
    name : str, optional
        Label of the result.
    max_segments : int
        Piecewise integration between input changes up to this many segments
        (exact handling of step inputs); beyond, one integration with the
        held inputs looked up at each evaluation.
    backend : {"auto", "numba", "numpy"}
        The compiled right-hand side and RK4 loop (``"numba"``), the Python
        right-hand side (``"numpy"``), or the compiled one where numba is
        installed and the model has no user callable (``"auto"``); see
        :mod:`phugoid.nonlinear.compiled`.

    Returns
    -------
    TimeHistory
        States of ``form`` and outputs (V, alpha, theta, gamma, n_z [g], h, as
        the form allows) as perturbations from the trim trajectory (positions
        and, in a turn, heading move with their trim rates); ``meta`` has the trim
        point (``meta["trim"]``), ``method``, ``nfev``, ``wall_time_s`` and
        ``real_time_factor`` (simulated over wall-clock time).

    Raises
    ------
    ModelError
        Unknown form, method or input name; DataError for malformed inputs.
    TrimError
        The condition does not trim.
    """
    if method not in METHODS:
        raise ModelError(f"unknown integration method '{method}'; expected one of {', '.join(METHODS)}")
    if form not in FORMS:
        raise ModelError(f"unknown form '{form}'; expected one of {', '.join(FORMS)}")
    if backend not in ("auto", "numba", "numpy"):
        raise ModelError(f"unknown backend {backend!r}; expected one of auto, numba, numpy")
    if isinstance(condition, TrimPoint):
        point = condition
        model = point.model
    else:
        model = aircraft if isinstance(aircraft, NonlinearModel) else nonlinear_model(aircraft, condition,
                                                                                       **model_options)
        point = trim(model, gamma=gamma)
    if t is None:
        raise DataError("simulate_nonlinear needs the sample times t [s]")
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or np.any(np.diff(t) <= 0) or not np.all(np.isfinite(t)):
        raise DataError("t must be a 1-D strictly increasing array of at least 2 finite times [s]")
    N = t.size
    names = model.inputs_for(form)
    u_trim = point.input_vector(form)
    x_trim = point.state(form)
    inputs = dict(inputs or {})

    wind_keys = ("u_wind", "v_wind", "w_wind") if form == "full" else ("u_wind", "w_wind")
    U = np.repeat(u_trim[None, :], N, axis=0)
    Wd = np.zeros((N, len(wind_keys)))
    wind_given, wind_vals = [], []
    callables = {}
    for key, val in inputs.items():
        if key not in names and key not in _WIND_KEYS:
            raise ModelError(f"model {model.name} ({form}) has no input '{key}' "
                             f"(inputs: {', '.join(names + _WIND_KEYS)})")
        if callable(val):
            callables[key] = val
            val = np.array([float(val(tt)) for tt in t])
        v = input_samples(key, val, N)
        if key in names:
            U[:, names.index(key)] += v
            continue
        wind_given.append(key)
        wind_vals.append(v)
        if key in ("alpha_wind", "beta_wind"):
            k2 = "w_wind" if key == "alpha_wind" else "v_wind"
            v = v * point.V
        else:
            k2 = key
        if k2 not in wind_keys:
            raise ModelError(f"wind input '{key}' needs form='full'")
        Wd[:, wind_keys.index(k2)] += v
    has_wind = bool(wind_given)
    X0 = x_trim.copy()
    states = FORMS[form]
    for key, val in dict(x0 or {}).items():
        if key not in states:
            raise ModelError(f"x0: form '{form}' has no state '{key}' (states: {', '.join(states)})")
        v = float(val)
        unit = UNITS.get(key, "")
        limit = {"m/s": point.V, "rad": math.pi / 2, "rad/s": 2 * math.pi}.get(unit)
        if not math.isfinite(v) or (limit is not None and abs(v) >= limit):
            shown = f"{limit:.4g} {unit}" if limit is not None else "a finite number"
            raise ModelError(f"{model.source or model.name}, condition '{model.condition_name}': x0 {key} = "
                             f"{v:.4g} {unit}: a starting perturbation must be smaller than {shown} (the trim "
                             f"airspeed, 90 deg, or one turn per second)")
        X0[states.index(key)] += v
    Wearth = eom.stability_wind_to_earth(Wd, point.gamma) if has_wind else None
    ha = None if form not in ("body", "hybrid") else (None if point.h == model.h_ref else point.h)
    n_sub = 1 if max_step is None else max(1, int(math.ceil(float(np.max(np.diff(t))) / max_step - 1e-9)))
    kern, P, tab, note = resolve(model, backend, (4 * n_sub if method == "RK4" else 6) * (N - 1))
    n = X0.size
    if kern is not None:
        fcode, use_ref, hval = FORM_CODES[form], ha is None, 0.0 if ha is None else float(ha)
        W = np.ascontiguousarray(Wearth) if has_wind else np.zeros((1, len(wind_keys)))
        f_one, f_many = kern["rhs"], kern["rhs_rows"]
        aux = np.empty(NAUX)

        def rhs(x, u, w, wind=has_wind):
            out = np.empty(n)
            if f_one(P, tab, fcode, np.ascontiguousarray(x), u, W[0] if w is None else w, wind, use_ref, hval, out,
                     aux):
                altitude_error(model, -x[5] if form in ("body6", "full") else (x[5] if form == "hybrid6" else ha))
            return out

        def rows(Xr, Ur, Wr, wind):
            Xr = np.ascontiguousarray(Xr)
            out = np.empty_like(Xr)
            info = np.zeros(2)
            if f_many(P, tab, fcode, Xr, Ur, Wr, wind, use_ref, np.full(1, hval), out, info):
                altitude_error(model, info[1])
            return out
    else:
        def rhs(x, u, w):
            return model.f(form, x, u, w, h=ha)

        def rows(Xr, Ur, Wr, wind):
            return model.f(form, Xr, Ur, Wr if wind else None, h=ha)

        W = Wearth

    scale = np.array([{"m/s": point.V, "rad": 1.0, "rad/s": 1.0, "m": max(point.V, abs(point.h))}[UNITS[s]]
                      for s in states])
    atol_v = rtol * scale if atol is None else atol
    t0 = time.perf_counter()

    def integrate():
        if method == "RK4":
            if kern is not None:
                # column-major: the derived outputs and perturbations then read contiguous columns
                X, Xd, info = np.empty((N, n), order="F"), np.empty((N, n), order="F"), np.zeros(2)
                st = kern["rk4"](P, tab, fcode, np.array(t), X0, U, W, has_wind, use_ref, hval, n_sub, X, Xd, info)
                if st == NONFINITE:
                    X[int(info[0]):] = np.nan      # refused below, at the first of these samples
                elif st:
                    altitude_error(model, info[1])
                return X, Xd, 4 * n_sub * (N - 1)
            segs = [(U[k], None if Wearth is None else Wearth[k]) for k in range(N - 1)]
            X, nfev = _rk4(rhs, t, X0, segs, n_sub)
            return X, None, nfev
        X, nfev = _adaptive(rhs, t, X0, U, Wd, Wearth, has_wind, callables, names, u_trim, method, rtol, atol_v,
                            max_step, max_segments)
        return X, None, nfev

    with np.errstate(all="ignore"):     # a state that leaves the finite numbers is refused below
        X, Xd, nfev = integrate()
    wall = time.perf_counter() - t0
    bad = ~np.all(np.isfinite(X), axis=1) if (Xd is None or np.isnan(X[-1, 0])) else None
    if bad is not None and np.any(bad):
        k = int(np.argmax(bad))
        raise ModelError(f"{model.source or model.name}, condition '{model.condition_name}': the nonlinear "
                         f"simulation left the finite numbers at t = {t[k]:.4g} s (inputs or initial "
                         f"state far outside what the model can fly)")
    if Xd is None:
        Xd = rows(X, U, W, has_wind)
    meta = {"trim": point, "method": method, "form": form, "nfev": int(nfev), "wall_time_s": wall,
            "real_time_factor": (t[-1] - t[0]) / wall if wall > 0 else math.inf, "nonlinear": True,
            "gamma0": point.gamma, "backend": "numpy" if kern is None else "numba", "backend_note": note}
    xd_trim = rhs(x_trim, u_trim, None, False) if kern is not None else model.f(form, x_trim, u_trim, h=ha)

    def f_nominal(Xr):      # still air, trim inputs
        if kern is not None:
            return rows(Xr, u_trim[None, :], np.zeros((1, W.shape[1])), False)
        return rows(Xr, np.repeat(u_trim[None, :], Xr.shape[0], axis=0), None, False)

    return as_history(name or f"{model.name} nonlinear ({method})", model, form, t, X, Xd, x_trim, xd_trim, U,
                      u_trim, names, wind_given, wind_vals, point, meta, f_nominal)


def _adaptive(rhs, t, X0, U, Wd, Wearth, has_wind, callables, names, u_trim, method, rtol, atol_v, max_step,
              max_segments):
    """scipy ``solve_ivp``: piecewise between input changes, or with the held inputs looked up."""
    from scipy.integrate import solve_ivp

    N = t.size
    nfev = 0
    change = np.ones(N, dtype=bool)
    if N > 1:
        change[1:] = np.any(U[1:] != U[:-1], axis=1)
        if has_wind:
            change[1:] |= np.any(Wd[1:] != Wd[:-1], axis=1)
    if callables:
        change[:] = False
    change[0] = True
    starts = np.flatnonzero(change)
    X = np.empty((N, X0.size))
    x = X0
    kw = dict(method=method, rtol=rtol, atol=atol_v)
    if max_step is not None:
        kw["max_step"] = max_step
    if len(starts) <= max_segments and not callables:
        bounds = list(starts) + [N - 1]
        for i, k0 in enumerate(starts):
            k1 = bounds[i + 1]
            if k1 == k0:
                X[k0] = x
                continue
            u, w = U[k0], (None if Wearth is None else Wearth[k0])
            sol = solve_ivp(lambda tt, xx: rhs(xx, u, w), (t[k0], t[k1]), x, t_eval=t[k0:k1 + 1], **kw)
            if not sol.success:
                raise ModelError(f"integration failed at t = {sol.t[-1]:.4g} s: {sol.message}")
            nfev += sol.nfev
            X[k0:k1 + 1] = sol.y.T
            x = sol.y[:, -1]
        return X, nfev

    def lookup(tt):
        return min(max(int(np.searchsorted(t, tt, side="right")) - 1, 0), N - 1)

    if callables:
        def fun(tt, xx):
            k = lookup(tt)
            u = U[k].copy()
            for key, f in callables.items():
                if key in names:
                    u[names.index(key)] = u_trim[names.index(key)] + float(f(tt))
            return rhs(xx, u, None if Wearth is None else Wearth[k])
    else:
        def fun(tt, xx):
            k = lookup(tt)
            return rhs(xx, U[k], None if Wearth is None else Wearth[k])
    sol = solve_ivp(fun, (t[0], t[-1]), X0, t_eval=t, **kw)
    if not sol.success:
        raise ModelError(f"integration failed at t = {sol.t[-1]:.4g} s: {sol.message}")
    return sol.y.T, sol.nfev
