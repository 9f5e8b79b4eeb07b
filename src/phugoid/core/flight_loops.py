"""Loops over the nonlinear right-hand side: fixed-step RK4, many states, Jacobians, trim (numba-compilable).

Plain functions of the parameter and table vectors of
:mod:`phugoid.core.flight_rhs` (which holds the equations and their sources),
written so that numba compiles them to one loop each
(:func:`kernels`); without numba the same functions run as Python.

* :func:`rk4`: the classical fourth-order Runge-Kutta method with a fixed
  step, the inputs and the wind held over each sample interval
  (Press et al., *Numerical Recipes*, 3rd ed., eq. 17.1.3; Stengel (2014b),
  "Numerical integration"), also returning the state derivative at each
  sample (the first stage of the next step);
* :func:`rhs_rows`: the derivative at many states at once;
* :func:`jacobians`: central differences
  [f(z + h_j e_j) - f(z - h_j e_j)] / (2 h_j) over states, inputs and
  (one point) the wind along the trim stability axes (Stengel (2014b),
  "Numerical estimation of the Jacobian matrix"), for one or many points;
* :func:`trims`: straight-flight trim of the hybrid equations,
  V_dot = gamma_dot = q_dot = 0 weighted into g (the trim-error cost of
  Stengel (2014a), "Flight conditions for steady, level flight"), by
  Newton's method with a forward-difference Jacobian carried by Broyden's
  update, the step halved while it raises the cost and clipped to the
  bounds, from the small-angle
  estimate of :func:`phugoid.nonlinear.trim_solver.initial_guess`; one or
  many conditions.

Few entry points on purpose: numba re-optimises the right-hand side it links
into each compiled loop, a few seconds per loop on a first run.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.core import flight_rhs
from phugoid.core.flight_rhs import (ALPHA_REF, CL_AL, GRAV, HELPERS, HYBRID, HYBRID6, MASS, NAUX, RHS_ID, T_INC,
                                     U_LON, rhs)
from phugoid.core.modal.eigenvalues import numba_compile

__all__ = ["rk4", "rhs_rows", "jacobians", "trims", "kernels", "STALE", "NONFINITE", "WORK_ROWS"]

#: status of a kernel compiled (and cached by numba) against another version of the right-hand side
STALE = -1000
#: status of :func:`rk4` when the state leaves the finite numbers
NONFINITE = 2
#: rows of the trim work array (its width: max(NAUX, number of inputs))
WORK_ROWS = 16
#: relative forward-difference step of the trim Newton iteration (as the batch trim before it)
TRIM_STEP = 1e-7
#: the single trim's Newton iteration goes on below ``tol`` until the residual is this fraction of it
#: (or stops falling): about 1e-11 g, a few 1e-13 rad in the angles
POLISH = 1e-3


def rk4(P, tab, form, t, X0, U, W, wind, use_ref, h, n_sub, X, XD, info, rhs_id):
    """Fixed-step RK4 from X0 over the samples t, inputs U[k] and wind W[k] held on [t_k, t_k+1).

    ``X`` (N, n) receives the states, ``XD`` (N, n) the derivative at each
    sample with that sample's inputs; ``W`` may have one row (a constant
    wind, or none).  Returns 0, or the status of a failed right-hand side
    with ``info[0]`` the sample and ``info[1]`` the altitude [m] at which it
    failed, or :data:`NONFINITE` with ``info[0]`` the first sample whose
    state is not finite (the rest of ``X`` is then undefined); :data:`STALE` when compiled against another
    :mod:`phugoid.core.flight_rhs` (``rhs_id``, see :func:`kernels`).
    """
    if rhs_id != RHS_ID:
        return STALE
    N = t.size
    n = X0.size
    aux = np.empty(NAUX)
    x = X0.copy()
    xt = np.empty(n)
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    for i in range(n):
        X[0, i] = x[i]
    for k in range(N - 1):
        hs = (t[k + 1] - t[k]) / n_sub
        hh = 0.5 * hs
        h6 = hs / 6.0
        u = U[k]
        w = W[k if W.shape[0] > 1 else 0]
        for s in range(n_sub):
            st = rhs(P, tab, form, x, u, w, wind, use_ref, h, k1, aux)
            if st != 0:
                return _fail(form, x, h, k, st, info)
            if s == 0:
                for i in range(n):
                    XD[k, i] = k1[i]
            for i in range(n):
                xt[i] = x[i] + hh * k1[i]
            st = rhs(P, tab, form, xt, u, w, wind, use_ref, h, k2, aux)
            if st != 0:
                return _fail(form, xt, h, k, st, info)
            for i in range(n):
                xt[i] = x[i] + hh * k2[i]
            st = rhs(P, tab, form, xt, u, w, wind, use_ref, h, k3, aux)
            if st != 0:
                return _fail(form, xt, h, k, st, info)
            for i in range(n):
                xt[i] = x[i] + hs * k3[i]
            st = rhs(P, tab, form, xt, u, w, wind, use_ref, h, k4, aux)
            if st != 0:
                return _fail(form, xt, h, k, st, info)
            for i in range(n):
                x[i] = x[i] + h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        finite = True
        for i in range(n):
            X[k + 1, i] = x[i]
            finite = finite and math.isfinite(x[i])
        if not finite:
            info[0] = k + 1
            info[1] = math.nan
            return NONFINITE
    st = rhs(P, tab, form, x, U[N - 1], W[N - 1 if W.shape[0] > 1 else 0], wind, use_ref, h, k1, aux)
    if st != 0:
        return _fail(form, x, h, N - 1, st, info)
    for i in range(n):
        XD[N - 1, i] = k1[i]
    return 0


def _fail(form, x, h, k, st, info):
    info[0] = k
    if form == 1 or form == 4:
        info[1] = -x[5]
    elif form == 3:
        info[1] = x[5]
    else:
        info[1] = h
    return st


def rhs_rows(P, tab, form, X, U, W, wind, use_ref, H, OUT, info, rhs_id):
    """OUT[k] = f(X[k], U[k], W[k]) at altitude H[k] (4-state forms); status and ``info`` as :func:`rk4`.

    ``U``, ``W`` and ``H`` may have one row (the same for every state).
    """
    if rhs_id != RHS_ID:
        return STALE
    n = X.shape[1]
    out = np.empty(n)
    aux = np.empty(NAUX)
    one_u, one_w, one_h = U.shape[0] == 1, W.shape[0] == 1, H.shape[0] == 1
    for k in range(X.shape[0]):
        st = rhs(P, tab, form, X[k], U[0 if one_u else k], W[0 if one_w else k], wind, use_ref, H[0 if one_h else k],
                 out, aux)
        if st != 0:
            return _fail(form, X[k], H[k], k, st, info)
        for i in range(n):
            OUT[k, i] = out[i]
    return 0


def _jac_one(P, tab, form, z0, n, m, nw, cg, sg, use_ref, h, steps, J, xb, ub, w, fp, fm, aux):
    """Central-difference Jacobian J (n, n + m + nw) at z0 = (x, u[, wind along the stability axes]).

    ``xb`` (n,), ``ub`` (m,) and ``w`` (2 or 3,) are work arrays; one variable is moved at a time.
    """
    wind = nw > 0
    for i in range(n):
        xb[i] = z0[i]
    for i in range(m):
        ub[i] = z0[n + i]
    for i in range(w.size):
        w[i] = 0.0
    for j in range(n + m + nw):
        for sgn in range(2):
            v = z0[j] + steps[j] if sgn == 0 else z0[j] - steps[j]
            if j < n:
                xb[j] = v
            elif j < n + m:
                ub[j - n] = v
            else:           # phugoid.core.eom.stability_wind_to_earth of the one wind component moved
                uw = v if j == n + m else 0.0
                ww = v if j == n + m + nw - 1 else 0.0
                w[0] = uw * cg + ww * sg
                if nw == 3:
                    w[1] = v if j == n + m + 1 else 0.0
                w[nw - 1] = -uw * sg + ww * cg
            st = rhs(P, tab, form, xb, ub, w, wind, use_ref, h, fp if sgn == 0 else fm, aux)
            if st != 0:
                return st
        if j < n:
            xb[j] = z0[j]
        elif j < n + m:
            ub[j - n] = z0[j]
        for i in range(n):
            J[i, j] = (fp[i] - fm[i]) / (2.0 * steps[j])
    return 0


def jacobians(P, tab, form, Z0, n, m, nw, gamma, use_ref, H, typ, mps, V0, rel, J, info, rhs_id):
    """Central-difference Jacobians J[k] (n, n + m + nw) at Z0[k] = (x, u[, wind along the stability axes]).

    Steps h_j = rel max(|z_j|, s_j), exact as (z_j + h_j) - z_j
    (:func:`phugoid.nonlinear.linearize.step_sizes`), with s_j = ``typ[j]``, or the
    point's speed ``V0[k]`` where ``mps[j]`` (a speed).  The wind columns (``nw`` of
    them, one point) are winds along the stability axes of a path at ``gamma``.
    ``H`` and ``V0`` may have one row.  Returns 0, the failed status with ``info``
    (row, altitude [m]), or :data:`STALE`.
    """
    if rhs_id != RHS_ID:
        return STALE
    nz = n + m + nw
    xb = np.empty(n)
    ub = np.empty(max(m, 1))
    w = np.zeros(max(nw, 2))
    fp = np.empty(n)
    fm = np.empty(n)
    aux = np.empty(NAUX)
    steps = np.empty(nz)
    cg = math.cos(gamma)
    sg = math.sin(gamma)
    for k in range(Z0.shape[0]):
        z = Z0[k]
        v0 = V0[k if V0.shape[0] > 1 else 0]
        for j in range(nz):
            hj = rel * max(abs(z[j]), v0 if mps[j] else typ[j])
            steps[j] = (z[j] + hj) - z[j]
        hk = H[k if H.shape[0] > 1 else 0]
        st = _jac_one(P, tab, form, z, n, m, nw, cg, sg, use_ref, hk, steps, J[k], xb, ub, w, fp, fm, aux)
        if st != 0:
            info[0] = k
            info[1] = hk
            return st
    return 0


# ---------------------------------------------------------------------------
# trim of straight flight (hybrid equations)
# ---------------------------------------------------------------------------

def _guess(P, tab, V, gam, use_ref, h, n_load, clip, thr_lo, thr_hi, out, wk):
    """Small-angle (alpha [rad], throttle [-]) of :func:`phugoid.nonlinear.trim_solver.initial_guess`.

    C_L = n W cos(gamma) / (qbar S) from the build-up's lift slope (5 /rad
    without one), T = qbar S C_D + W sin(gamma); with ``clip`` alpha within
    [-0.3, 0.6] rad and the throttle within its limits (the single trim), else
    unclipped (the batch trim).  The coefficients are those of :func:`rhs` in
    level flight at q = 0, no control deflected, throttle 1; ``wk``: the
    work array (:data:`WORK_ROWS`, max(:data:`NAUX`, m)).
    """
    x, u, f, aux = wk[0], wk[1], wk[2], wk[12]
    for i in range(u.size):
        u[i] = 0.0
    it = int(P[U_LON + 3])
    if it >= 0:
        u[it] = 1.0
    x[0] = V
    x[1] = 0.0
    x[2] = 0.0
    x[3] = P[ALPHA_REF]
    rhs(P, tab, HYBRID, x, u, x, False, use_ref, h, f, aux)
    per, L0, qS = aux[0], aux[2], aux[7]
    W = P[MASS] * P[GRAV]
    CLa = P[CL_AL] if P[CL_AL] != 0.0 else 5.0
    alpha = P[ALPHA_REF] + (n_load * W * math.cos(gam) / qS - L0 / qS) / CLa
    if clip:
        alpha = min(max(alpha, -0.3), 0.6)
    x[3] = alpha
    rhs(P, tab, HYBRID, x, u, x, False, use_ref, h, f, aux)
    T = aux[1] + W * math.sin(gam)
    if clip:
        thr = T / per if per != 0.0 else 0.0
        hi = thr_hi if math.isfinite(thr_hi) else thr + 1
        thr = min(max(thr, thr_lo), hi)
    else:
        thr = T / per
    out[0] = alpha
    out[1] = thr


def _trim_resid(P, tab, V, gam, use_ref, h, ubase, iz1, iz2, z, wts, x, u, f, r, aux):
    x[0] = V
    x[1] = gam
    x[2] = 0.0
    x[3] = z[0]
    for i in range(ubase.size):
        u[i] = ubase[i]
    u[iz1] = z[1]
    u[iz2] = z[2]
    st = rhs(P, tab, HYBRID, x, u, x, False, use_ref, h, f, aux)
    for i in range(3):
        r[i] = f[i] * wts[i]
    return st


def _solve3(A, dz):
    """dz = J^-1 b for A = [J | b] (3 x 4, overwritten), partial pivoting; False if J is singular."""
    for c in range(3):
        p = c
        for i in range(c + 1, 3):
            if abs(A[i, c]) > abs(A[p, c]):
                p = i
        if not (abs(A[p, c]) > 0.0) or not math.isfinite(A[p, c]):
            return False
        if p != c:
            for j in range(4):
                A[c, j], A[p, j] = A[p, j], A[c, j]
        for i in range(c + 1, 3):
            f = A[i, c] / A[c, c]
            for j in range(c, 4):
                A[i, j] -= f * A[c, j]
    for i in range(2, -1, -1):
        s = A[i, 3]
        for j in range(i + 1, 3):
            s -= A[i, j] * dz[j]
        dz[i] = s / A[i, i]
    return True


def _newton(P, tab, V, gam, use_ref, h, ubase, iz1, iz2, z, wts, lo, hi, tol, max_iter, polish, out, wk,
            load_factor):
    """Newton trim of (alpha, u[iz1], u[iz2]) in straight flight; ``z`` (3,) the start, updated.

    Returns the residual evaluations outside the Jacobian (as scipy counts
    ``nfev``); ``out`` = (r_V, r_gamma, r_q [g], iterations, converged,
    n_z = (L + T sin(alpha + i)) / W [-] when ``load_factor``, else nan).  Iterates while
    max |r| >= tol, then on while the cost falls until max |r| < ``polish`` tol
    (``polish`` = 1: stop at tol).  ``wk``: the work array of :func:`_guess`.

    Notes
    -----
    The Jacobian is by forward differences (step :data:`TRIM_STEP` max(1, |z_j|)) at the
    start, then carried by Broyden's update J += (dr - J dz) dz^T / (dz^T dz) (Press et
    al., *Numerical Recipes*, 3rd ed., sec. 9.7) while each step at least quarters the
    residual (a sixteenth of the cost); after a poorer step, or a step that fails, it is
    differenced afresh.
    """
    x, u, f, r, rn, rj, dz, zn, zj = wk[0], wk[1], wk[2], wk[3], wk[4], wk[5], wk[6], wk[7], wk[8]
    A = wk[9:12]
    aux = wk[12]
    Jm = wk[13:16]
    nfev = 1
    st = _trim_resid(P, tab, V, gam, use_ref, h, ubase, iz1, iz2, z, wts, x, u, f, r, aux)
    its = 0
    fresh = True
    while st == 0 and its < max_iter:
        cost = r[0] * r[0] + r[1] * r[1] + r[2] * r[2]
        mx = max(abs(r[0]), abs(r[1]), abs(r[2]))
        if not math.isfinite(cost) or mx < polish * tol:
            break
        differenced = fresh
        if fresh:
            for j in range(3):
                for i in range(3):
                    zj[i] = z[i]
                dzj = TRIM_STEP * max(1.0, abs(z[j]))
                zj[j] = z[j] + dzj
                if _trim_resid(P, tab, V, gam, use_ref, h, ubase, iz1, iz2, zj, wts, x, u, f, rj, aux) != 0:
                    st = -1
                    break
                for i in range(3):
                    Jm[i, j] = (rj[i] - r[i]) / dzj
            fresh = False
        for i in range(3):
            for j in range(3):
                A[i, j] = Jm[i, j]
            A[i, 3] = -r[i]
        if st != 0:
            break
        if not _solve3(A, dz):
            if differenced:
                break
            fresh = True
            continue
        lam = 1.0
        cn = 0.0
        for _ in range(8):
            for i in range(3):
                zn[i] = min(max(z[i] + lam * dz[i], lo[i]), hi[i])
            nfev += 1
            if _trim_resid(P, tab, V, gam, use_ref, h, ubase, iz1, iz2, zn, wts, x, u, f, rn, aux) != 0:
                cn = math.inf
            else:
                cn = rn[0] * rn[0] + rn[1] * rn[1] + rn[2] * rn[2]
            if cn <= cost:
                break
            lam *= 0.5
        if not math.isfinite(cn) or (mx < tol and not (cn < cost)):    # failed, or below tol and no longer falling
            if differenced:
                break
            fresh = True            # perhaps only the carried Jacobian: difference it and try again
            continue
        ss = 0.0
        for i in range(3):
            zj[i] = zn[i] - z[i]
            ss += zj[i] * zj[i]
        if ss > 0.0:                # Broyden's update with dz = zj, dr = rn - r
            for i in range(3):
                e = rn[i] - r[i] - (Jm[i, 0] * zj[0] + Jm[i, 1] * zj[1] + Jm[i, 2] * zj[2])
                for j in range(3):
                    Jm[i, j] += e * zj[j] / ss
        fresh = not (cn <= 0.0625 * cost)
        its += 1
        for i in range(3):
            z[i] = zn[i]
            r[i] = rn[i]
    out[0] = r[0]
    out[1] = r[1]
    out[2] = r[2]
    out[3] = its
    out[4] = 1.0 if max(abs(r[0]), abs(r[1]), abs(r[2])) < tol else 0.0
    out[5] = math.nan
    if load_factor:
        _trim_resid(P, tab, V, gam, use_ref, h, ubase, iz1, iz2, z, wts, x, u, f, rn, aux)
        out[5] = (aux[2] + aux[0] * math.sin(z[0] + P[T_INC])) / (P[MASS] * P[GRAV])
    return nfev


def trims(P, tab, V, gam, use_ref, H, ubase, iz1, iz2, WTS, lo, hi, tol, max_iter, polish, clip, thr_lo, thr_hi,
          given, Z, OUT, XO, UO, rhs_id):
    """Straight-flight trims of conditions k at V[k] [m/s], gam[k] [rad], altitude H[k] [m] (or the reference air).

    Unknowns z = (alpha, u[iz1], u[iz2]), the other inputs ``ubase``; ``Z[k]`` holds the start
    where ``given`` (else :func:`_guess`: alpha, the throttle where it is free, 0), clipped to
    the bounds with ``clip`` (and the guess then as the single trim's), and on exit the
    solution.  :func:`_newton` with ``polish``; ``OUT[k]`` = (r_V, r_gamma, r_q [g], Newton
    iterations, converged, n_z [-], residual evaluations, cost [g^2]); ``XO[k]`` the hybrid
    state (V, gamma, 0, alpha) and ``UO[k]`` the inputs of the solution.  ``H`` may have one
    row.  Returns 0 or :data:`STALE`.
    """
    if rhs_id != RHS_ID:
        return STALE
    g2 = np.empty(2)
    out = np.empty(6)
    wk = np.empty((WORK_ROWS, max(NAUX, ubase.size)))
    ith = int(P[U_LON + 3])
    for k in range(V.size):
        hk = H[k if H.shape[0] > 1 else 0]
        _guess(P, tab, V[k], gam[k], use_ref, hk, 1.0, clip, thr_lo, thr_hi, g2, wk)
        z = Z[k]
        start = (g2[0], g2[1] if iz1 == ith else 0.0, g2[1] if iz2 == ith else 0.0)
        for j in range(3):
            if not given[j]:
                z[j] = start[j]
            if clip:
                z[j] = min(max(z[j], lo[j]), hi[j])
        nfev = _newton(P, tab, V[k], gam[k], use_ref, hk, ubase, iz1, iz2, z, WTS[k], lo, hi, tol, max_iter,
                       polish, out, wk, clip)
        for j in range(6):
            OUT[k, j] = out[j]
        OUT[k, 6] = nfev
        OUT[k, 7] = out[0] * out[0] + out[1] * out[1] + out[2] * out[2]
        XO[k, 0] = V[k]
        XO[k, 1] = gam[k]
        XO[k, 2] = 0.0
        XO[k, 3] = z[0]
        for j in range(ubase.size):
            UO[k, j] = ubase[j]
        UO[k, iz1] = z[1]
        UO[k, iz2] = z[2]
    return 0


# ---------------------------------------------------------------------------
# compilation
# ---------------------------------------------------------------------------

_KERNELS = {}
_LOOPS = ("rk4", "rhs_rows", "jacobians", "trims")
_LOOP_HELPERS = ("rhs", "_fail", "_jac_one", "_trim_resid", "_solve3", "_guess", "_newton")


class _Fresh:
    """A compiled loop called with the identity of the right-hand side it must have been compiled with.

    numba's disk cache of a function is invalidated by a change of that function's own source file
    only; these loops inline :func:`phugoid.core.flight_rhs.rhs` from another file, so a cached loop
    can hold an older right-hand side.  Each loop compares the ``RHS_ID`` frozen into it with the
    current one and returns :data:`STALE` when they differ; then it is compiled afresh (its cache
    rewritten) and called again.
    """

    __slots__ = ("fn",)

    def __init__(self, fn):
        self.fn = fn

    def __call__(self, *args):
        st = self.fn(*args, RHS_ID)
        if st == STALE and hasattr(self.fn, "recompile"):
            self.fn.recompile()
            st = self.fn(*args, RHS_ID)
        return st


def kernels(backend: str = "numba"):
    """The loop kernels (and ``"rhs"``) by name: numba-compiled (``"numba"``, cached on disk) or the Python
    functions; the loops are called without their last argument ``rhs_id`` (:class:`_Fresh` adds it).

    Raises
    ------
    ImportError
        ``"numba"`` without numba installed.
    """
    if backend != "numba":
        out = {name: _Fresh(globals()[name]) for name in _LOOPS}
        out["rhs"] = flight_rhs.rhs
        return out
    if not _KERNELS:
        numba_compile(flight_rhs.rhs, helpers=HELPERS)     # the equations, once, shared by every loop
        out = {}
        for name in _LOOPS:
            fn = globals()[name]
            out[name] = _Fresh(numba_compile(getattr(fn, "py_func", fn), helpers=_LOOP_HELPERS))
        out["rhs"] = globals()["rhs"]       # compiled, put in place above
        _KERNELS.update(out)
    return _KERNELS
