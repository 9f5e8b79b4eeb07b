"""Nonlinear simulation: integrate the equations of motion from a trim point.

:func:`simulate_nonlinear` trims the :class:`~phugoid.nonlinear.model.NonlinearModel`
(:func:`phugoid.nonlinear.trim.trim`), integrates the state equations of
:mod:`phugoid.core.eom` with scipy's ``solve_ivp`` or a fixed-step RK4, and
returns a :class:`~phugoid.linear.response.TimeHistory` of perturbations from
the trim with the same column names as the linear responses.
"""
from __future__ import annotations

import math
import time

import numpy as np

from phugoid.core import eom
from phugoid.errors import DataError, ModelError
from phugoid.linear.response import input_samples
from phugoid.linear.timehistory import TimeHistory
from phugoid.nonlinear.aero import LAT_AERO_CONTROLS, LON_AERO_CONTROLS
from phugoid.nonlinear.model import FORMS, METHODS, UNITS, NonlinearModel, nonlinear_model
from phugoid.nonlinear.trim import trim
from phugoid.nonlinear.trim_point import TrimPoint


_WIND_KEYS = ("u_wind", "v_wind", "w_wind", "alpha_wind", "beta_wind")


def _derived_abs(model, form, X, U, Wd, g, ha=None):
    """Absolute V, alpha, beta, theta, gamma, h, n_z for states X (N, n)."""
    cols = {}
    if form.startswith("hybrid"):
        V, gam, al = X[:, 0], X[:, 1], X[:, 3]
        cols.update(V=V, alpha=al, theta=gam + al, gamma=gam)
        if form == "hybrid6":
            cols["h"] = X[:, 5]
    elif form.startswith("body"):
        u, w, th = X[:, 0], X[:, 1], X[:, 3]
        V, al = np.hypot(u, w), np.arctan2(w, u)
        cols.update(V=V, alpha=al, theta=th, gamma=th - al)
        if form == "body6":
            cols["h"] = -X[:, 5]
    else:
        u, v, w = X[:, 0], X[:, 1], X[:, 2]
        V = np.sqrt(u * u + v * v + w * w)
        xd, yd, zd = eom.earth_velocity(u, v, w, X[:, 9], X[:, 10], X[:, 11])
        cols.update(V=V, alpha=np.arctan2(w, u), beta=np.arcsin(v / V), theta=X[:, 10],
                    gamma=np.arcsin(np.clip(-zd / V, -1, 1)), h=-X[:, 5])
    # normal load factor: n_z = (V gamma_dot + g cos(gamma)) / g (Stengel (2014a)), from the equations
    if form != "full":
        Xd = model.f(form, X, U, Wd, h=ha)
        if form.startswith("hybrid"):
            gd = Xd[:, 1]
        else:
            u, w = X[:, 0], X[:, 1]
            ad = (u * Xd[:, 1] - w * Xd[:, 0]) / (u * u + w * w)
            gd = Xd[:, 3] - ad  # gamma_dot = theta_dot - alpha_dot (states u, w, q, theta)
        cols["n_z"] = (cols["V"] * gd + g * np.cos(cols["gamma"])) / g
    else:
        Xd = model.f_full(X, U, Wd)
        # specific force along -z of the stability axes (plane of symmetry), in g
        u, v, w = X[:, 0], X[:, 1], X[:, 2]
        H = eom.body_to_earth(X[:, 9], X[:, 10], X[:, 11])
        ax = Xd[:, 0] - X[:, 8] * v + X[:, 7] * w - g * H[:, 2, 0]
        az = Xd[:, 2] - X[:, 7] * u + X[:, 6] * v - g * H[:, 2, 2]
        al = cols["alpha"]
        cols["n_z"] = -(az * np.cos(al) - ax * np.sin(al)) / g
    return cols


_POSITIONS = {"body6": (4, 5), "hybrid6": (4, 5), "full": (3, 4, 5, 11)}


def _nominal(model, form, Xtrim, Utrim, t, point, ha):
    """The trim trajectory: constant dynamic states, positions (and heading) moving with the trim rates."""
    N = t.size
    Xn = np.repeat(Xtrim[None, :], N, axis=0)
    if form not in _POSITIONS:
        return Xn
    tt = t - t[0]
    xd = model.f(form, Xtrim, Utrim, h=ha if form in ("body", "hybrid") else None)
    idx = _POSITIONS[form]
    if form == "full" and point.turn_rate != 0.0:
        w = point.turn_rate
        vx, vy = xd[3], xd[4]
        s_, c_ = np.sin(w * tt), np.cos(w * tt)
        Xn[:, 3] = Xtrim[3] + (vx * s_ + vy * (c_ - 1.0)) / w
        Xn[:, 4] = Xtrim[4] + (vx * (1.0 - c_) + vy * s_) / w
        Xn[:, 5] = Xtrim[5] + xd[5] * tt
        Xn[:, 11] = Xtrim[11] + w * tt
        return Xn
    for i in idx:
        Xn[:, i] = Xtrim[i] + xd[i] * tt
    return Xn


def _as_history(name, model, form, t, X, Xtrim, U, Utrim, inputs_names, Wd_hist, wind_names, wind_vals, point, meta,
                ha=None):
    states = FORMS[form]
    g = model.g
    Xn = _nominal(model, form, Xtrim, Utrim, t, point, ha)
    dX = X - Xn
    Wd = None
    if Wd_hist is not None:
        Wd = eom.stability_wind_to_earth(Wd_hist, point.gamma)
    der = _derived_abs(model, form, X, U, Wd, g, ha)
    der0 = _derived_abs(model, form, Xn, np.repeat(Utrim[None, :], t.size, axis=0), None, g, ha)
    out_names = [k for k in ("V", "alpha", "beta", "theta", "gamma", "n_z", "h") if k in der and k not in states]
    meta["absolute_states"] = X
    outs = np.column_stack([der[k] - der0[k] for k in out_names]) if out_names else np.zeros((t.size, 0))
    out_units = tuple("g" if k == "n_z" else UNITS[k] for k in out_names)
    in_vals = [U[:, j] - Utrim[j] for j in range(len(inputs_names))] + list(wind_vals)
    in_names = tuple(inputs_names) + tuple(wind_names)
    in_units = tuple("-" if n == "throttle" else ("rad" if n in LON_AERO_CONTROLS + LAT_AERO_CONTROLS
                                                  or n.endswith("_wind") and n[0] in "ab" else "m/s")
                     for n in in_names)

    return TimeHistory(t=t, states=dX, outputs=outs, inputs=np.column_stack(in_vals) if in_vals else
                       np.zeros((t.size, 0)), state_names=states, state_units=tuple(UNITS[s] for s in states),
                       output_names=tuple(out_names), output_units=out_units, input_names=in_names,
                       input_units=in_units, name=name, V0=float(point.V), meta=meta)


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
                       max_segments: int = 400, **model_options):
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
    from scipy.integrate import solve_ivp


    if method not in METHODS:
        raise ModelError(f"unknown integration method '{method}'; expected one of {', '.join(METHODS)}")
    if form not in FORMS:
        raise ModelError(f"unknown form '{form}'; expected one of {', '.join(FORMS)}")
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

    def rhs(x, u, w):
        return model.f(form, x, u, w, h=ha)

    scale = np.array([{"m/s": point.V, "rad": 1.0, "rad/s": 1.0, "m": max(point.V, abs(point.h))}[UNITS[s]]
                      for s in states])
    atol_v = rtol * scale if atol is None else atol
    t0 = time.perf_counter()

    def integrate():
        nfev = 0
        if method == "RK4":
            dt = np.diff(t)
            n_sub = 1 if max_step is None else max(1, int(math.ceil(float(np.max(dt)) / max_step - 1e-9)))
            segs = [(U[k], None if Wearth is None else Wearth[k]) for k in range(N - 1)]
            X, nfev = _rk4(rhs, t, X0, segs, n_sub)
        else:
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
            else:
                def lookup(tt):
                    k = min(max(int(np.searchsorted(t, tt, side="right")) - 1, 0), N - 1)
                    return k

                if callables:
                    def fun(tt, xx):
                        k = lookup(tt)
                        u = U[k].copy()
                        for key, f in callables.items():
                            if key in names:
                                u[names.index(key)] = u_trim[names.index(key)] + float(f(tt))
                        ww = None if Wearth is None else Wearth[k]
                        return rhs(xx, u, ww)
                else:
                    def fun(tt, xx):
                        k = lookup(tt)
                        return rhs(xx, U[k], None if Wearth is None else Wearth[k])
                sol = solve_ivp(fun, (t[0], t[-1]), X0, t_eval=t, **kw)
                if not sol.success:
                    raise ModelError(f"integration failed at t = {sol.t[-1]:.4g} s: {sol.message}")
                nfev = sol.nfev
                X = sol.y.T
        return X, nfev

    with np.errstate(all="ignore"):     # a state that leaves the finite numbers is refused below
        X, nfev = integrate()
    bad = ~np.all(np.isfinite(X), axis=1)
    if np.any(bad):
        k = int(np.argmax(bad))
        raise ModelError(f"{model.source or model.name}, condition '{model.condition_name}': the nonlinear "
                         f"simulation left the finite numbers at t = {t[k]:.4g} s (inputs or initial "
                         f"state far outside what the model can fly)")
    wall = time.perf_counter() - t0
    meta = {"trim": point, "method": method, "form": form, "nfev": int(nfev), "wall_time_s": wall,
            "real_time_factor": (t[-1] - t[0]) / wall if wall > 0 else math.inf, "nonlinear": True,
            "gamma0": point.gamma}
    return _as_history(name or f"{model.name} nonlinear ({method})", model, form, t, X, x_trim, U, u_trim, names,
                       Wd if has_wind else None, wind_given, wind_vals, point, meta, ha=ha)
