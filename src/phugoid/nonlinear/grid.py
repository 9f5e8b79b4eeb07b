"""Many trims: a grid of speeds and altitudes, and the batched Newton trim.

:func:`trim_grid` trims level flight (or a climb or descent) over a grid of
speeds and altitudes, each point started from its neighbour
(:func:`phugoid.nonlinear.trim.trim`), or all at once; :func:`trim_batch`
solves many level-flight or climb trims together by a vectorised Newton
iteration on the same weighted residual (used by the benchmark, by
``trim_grid(method="batch")`` and by the envelope sweeps).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phugoid.errors import ModelError, TrimError
from phugoid.nonlinear.compiled import resolve
from phugoid.nonlinear.model import NonlinearModel
from phugoid.nonlinear.trim import trim
from phugoid.nonlinear.trim_point import _DEG, _model, over_max_throttle
from phugoid.nonlinear.trim_solver import initial_guess

__all__ = ["TrimGrid", "trim_grid", "trim_batch"]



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
              on_error: str = "nan", tol: float = 1e-8, max_throttle: float = 1.0, on_max_throttle: str = "warn",
              **model_options) -> TrimGrid:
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
    max_throttle : float
        The most throttle a point may need [-] (as :func:`trim`; ``math.inf``: no limit).
    on_max_throttle : {"warn", "raise"}
        A point above ``max_throttle`` is kept and flagged (``"warn"``, default), or does not trim
        (``"raise"``: nan, or its TrimError with ``on_error="raise"``).
    """
    model = _model(model, condition, **model_options)
    if on_max_throttle not in ("raise", "warn"):
        raise ModelError(f"on_max_throttle must be 'raise' or 'warn', got {on_max_throttle!r}")
    limit = dict(max_throttle=max_throttle, on_max_throttle=on_max_throttle)
    Vs = np.atleast_1d(np.asarray(V, dtype=float))
    hs = np.atleast_1d(np.asarray(h, dtype=float))
    shape = (hs.size, Vs.size)
    if method == "batch":
        HH, VV = np.meshgrid(hs, Vs, indexing="ij")
        res = trim_batch(model, VV.ravel(), HH.ravel(), gamma=gamma, tol=tol, max_throttle=max_throttle)
        ok = res["converged"] & ~(res["over_max_throttle"] & (on_max_throttle == "raise"))
        if on_error == "raise" and not np.all(ok):
            k = int(np.argmin(ok))
            trim(model, V=VV.ravel()[k], h=HH.ravel()[k], gamma=gamma, tol=tol, **limit)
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
                pt = trim(model, V=Vs[j], h=hs[i], gamma=gamma, guess=guess, tol=tol, **limit)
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
    a1, t1 = initial_guess(model, V, h, gamma)
    a0, t0 = initial_guess(model, nb.V, nb.h, gamma)
    out = {n: nb.control(n) for n in nb.free if n != "alpha"}
    out["alpha"] = nb.alpha + (a1 - a0)
    if "throttle" in out and t0 > 0:
        out["throttle"] = nb.throttle * t1 / t0
    return out


def trim_batch(model: NonlinearModel, V, h, *, gamma=0.0, tol: float = 1e-8, max_iter: int = 20,
               pitch_control: str = "elevator", max_throttle: float = 1.0, backend: str = "auto") -> dict:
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
    max_throttle : float
        Throttle limit [-] (as :func:`trim`) for the ``over_max_throttle`` flags.
    backend : {"auto", "numba", "numpy"}
        One compiled loop over the conditions (``"numba"``; ``"auto"`` where
        numba is installed and the model has no user callable,
        :mod:`phugoid.nonlinear.compiled`), or the stacked Python right-hand
        side (``"numpy"``).

    Returns
    -------
    dict
        ``alpha`` [rad], ``elevator`` (the pitch control) [rad], ``throttle``
        [-], ``cost`` [g^2], ``converged`` (bool), ``over_max_throttle``
        (bool: the point needs more than ``max_throttle``; ``converged``
        does not include it), ``iterations`` (int), ``x`` (N, 4) hybrid
        states, ``u`` (N, m) inputs (order ``model.inputs_for("hybrid")``).

    Notes
    -----
    The residual is that of :func:`trim` (the weighted trim error of Stengel (2014a));
    Newton's method with a forward-difference Jacobian, all conditions
    stacked on the leading axis of one model evaluation (``"numpy"``) or
    one condition after the other in a compiled loop
    (:func:`phugoid.core.flight_loops.trims`, the Jacobian carried by
    Broyden's update between differencings), and a step halving
    when a step would raise the cost.  Points not converged after
    ``max_iter`` iterations are flagged, not raised.  The compiled loop
    stops each condition at ``tol``; ``iterations`` is then the most any
    condition took.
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
    kern, P, tab, _ = resolve(model, backend, 30 * N)
    if kern is not None:
        if model.atm_h is not None and N and not (model.atm_h[0] <= h.min() and h.max() <= model.atm_h[-1]):
            model.air(h)            # raises the ModelError naming the table (nan too)
        return _batch_compiled(model, kern, P, tab, V, h, gam, tol, max_iter, pitch_control, max_throttle, ie, it, m)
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
            "over_max_throttle": over_max_throttle(z[:, 2], max_throttle), "iterations": it_done, "x": x, "u": u}


def _batch_compiled(model, kern, P, tab, V, h, gam, tol, max_iter, pitch_control, max_throttle, ie, it, m):
    N = V.size
    wts = np.empty((N, 3))
    wts[:, 0] = 1.0 / model.g
    wts[:, 1] = V / model.g
    wts[:, 2] = model.aero.c / model.g
    lims = [(-math.radians(20), math.radians(40)), model.control_limits.get(pitch_control),
            model.control_limits.get("throttle")]
    lo = np.array([v[0] for v in lims], dtype=float)
    hi = np.array([v[1] for v in lims], dtype=float)
    Z, out, x, u = np.empty((N, 3)), np.empty((N, 8)), np.empty((N, 4)), np.empty((N, m))
    kern["trims"](P, tab, np.array(V), gam, False, h, np.zeros(m), ie, it, wts, lo, hi, float(tol),
                  int(max_iter), 1.0, False, 0.0, 0.0, np.zeros(3, dtype=bool), Z, out, x, u)
    return {"alpha": Z[:, 0], "elevator": Z[:, 1], "throttle": Z[:, 2], "cost": out[:, 7],
            "converged": out[:, 4] != 0.0, "over_max_throttle": over_max_throttle(Z[:, 2], max_throttle),
            "iterations": int(out[:, 3].max()) if N else 0, "x": x, "u": u}
