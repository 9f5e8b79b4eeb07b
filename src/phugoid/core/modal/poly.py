"""Eigenvalues of a stack of 4x4 matrices in vectorised numpy: characteristic polynomial and Bairstow.

Plain functions on numpy arrays, no compiled code (so no numba import, no
compile and no cache load).  The matrices come as *entries*: a list of 16
items, entry (i, j) at position 4 i + j, each ``None`` (zero in every matrix
of the stack), a float (the same in every matrix) or an array of shape (n,)
(:func:`sparse_entries`, :func:`stack_entries`), so that each step below is
one numpy operation over all n matrices and the zeros of a state matrix cost
nothing.

1. :func:`charpoly_bound`: the coefficients of det(sI - A) = s^4 + a3 s^3 +
   a2 s^2 + a1 s + a0 as sums of principal minors, expanded term by term for
   the entries that are not zero (:mod:`phugoid.core.modal.expand`), and
   beside each the sum of the absolute values of its terms, which bounds its
   rounding error.
2. :func:`quadratic_factor`: a real quadratic factor s^2 + u s + v, started
   from the classical approximate factorisation of the quartic into its slow
   and fast pairs, improved by two fixed-point sweeps of the factorisation
   identities and two Bairstow steps, all matrices at once (enough for the
   longitudinal matrices of the library); :func:`refine_factor` carries on
   with Bairstow's iteration for the others (lateral matrices: 4-12 steps).
3. :func:`factor_roots`: the other factor s^2 + p s + q by deflation (forward
   or backward, whichever is stable), the four roots from the two real
   quadratics (so a pair is exactly conjugate and a real root exactly real, as
   LAPACK gives them), and two error estimates: rounding (from the
   coefficient bounds) and truncation (from the residual of the
   factorisation), each divided by |p'(lambda)|.  A matrix whose rounding
   estimate exceeds :data:`ACCEPT_RTOL` of its largest root (a clustered or
   repeated root, a nearly defective matrix) or whose truncation estimate
   exceeds 1e-13 of it after :func:`refine_factor` goes to LAPACK
   (:func:`roots_of`).

Notes
-----
Characteristic polynomial by principal minors: Horn & Johnson, *Matrix
Analysis*, 2nd ed., sec. 1.2 (E_k(A), the sum of the k x k principal minors).
Bairstow's iteration with the quotient b and its quotient f (Press et al.,
*Numerical Recipes*, 3rd ed., sec. 9.5.6; update as in Wikipedia,
"Bairstow's method"); initial factor from s^4 + a3 s^3 + a2 s^2 + a1 s + a0 ~
(s^2 + a3 s + a2)(s^2 + (a1 a2 - a0 a3)/a2^2 s + a0/a2) (Etkin & Reid,
*Dynamics of Flight*, 3rd ed., sec. 6.2), improved by the fixed point of
a3 = u + p, a2 = v + u p + q, a1 = u q + v p, a0 = v q (solved for the fast
factor, then the slow one).  Deflation stable when the factor with the
smaller roots is divided out from the top (Wilkinson, *Rounding Errors in
Algebraic Processes*, 1963, ch. 2).  Root error to first order:
delta lambda = -delta p(lambda) / p'(lambda) (Wilkinson, ch. 2, sec. 7).
"""
from __future__ import annotations

import numpy as np

from phugoid.core.modal.expand import charpoly_function, pattern_of

__all__ = ["charpoly_bound", "quadratic_factor", "refine_factor", "factor_roots", "roots_of", "eigvals_entries",
           "entries", "sparse_entries", "stack_entries", "matrices", "ACCEPT_RTOL"]

#: A matrix is accepted when every root's rounding-error bound is below this fraction of its largest root ...
ACCEPT_RTOL = 1e-11
#: ... and the error left by the iteration (from the residual of the factorisation) below this one.
_CONVERGED_RTOL = 1e-13

_EPS = float(np.finfo(float).eps)
#: Rounding-error factor of a coefficient: its error is below _GAMMA times the sum of its |terms|.
_GAMMA = 8.0 * _EPS

def entries(A) -> np.ndarray:
    """The entry layout (16, n) of a stack of matrices (n, 4, 4) (a contiguous copy)."""
    A = np.asarray(A, dtype=float)
    return np.ascontiguousarray(A.reshape(A.shape[0], 16).T)


def sparse_entries(X) -> list:
    """The 16 entries of an entry layout (16, n): None (all zero), a float (all equal) or the row itself."""
    if not X.shape[1]:
        return [None] * 16
    const = (X == X[:, :1]).all(axis=1).tolist()
    first = X[:, 0].tolist()
    return [(None if first[k] == 0.0 else first[k]) if const[k] else X[k] for k in range(16)]


def stack_entries(A) -> list:
    """:func:`sparse_entries` of a stack of matrices (n, 4, 4)."""
    return sparse_entries(entries(A))


def matrices(ents, n, cols=None) -> np.ndarray:
    """The matrices (m, 4, 4) of entries, all n or those at ``cols``."""
    m = n if cols is None else len(cols)
    A = np.zeros((m, 16))
    for k, e in enumerate(ents):
        if e is not None:
            A[:, k] = e if e.__class__ is float or cols is None else e[cols]
    return A.reshape(m, 4, 4)


def charpoly_bound(ents, n, pattern=None):
    """Characteristic-polynomial coefficients and their rounding bounds.

    Parameters
    ----------
    ents : list of 16
        The entries (see the module docstring) [1/s in consistent units].
    n : int
        Number of matrices.
    pattern : tuple, optional
        :func:`phugoid.core.modal.expand.pattern_of` of ``ents``, if known.

    Returns
    -------
    coef : ndarray, shape (4, n)
        (a3, a2, a1, a0) of det(sI - A) = s^4 + a3 s^3 + a2 s^2 + a1 s + a0.
    bound : ndarray, shape (4, n)
        The sum of the absolute values of the terms of each coefficient (its
        rounding error is below a few machine epsilons times this).

    Notes
    -----
    Term expansion specialised to the entries that are 0 or +-1 in every
    matrix (:func:`phugoid.core.modal.expand.charpoly_function`): a
    longitudinal state matrix leaves 15 of the 64 terms.
    """
    fn = charpoly_function(pattern_of(ents) if pattern is None else pattern)
    out = fn(*(0.0 if e is None else e for e in ents))
    coef = np.empty((4, n))
    bound = np.empty((4, n))
    coef[0], coef[1], coef[2], coef[3], bound[0], bound[1], bound[2], bound[3] = out
    return coef, bound


#: Fixed-point sweeps, then Bairstow steps, every quartic takes before its roots are first tested.
_FP_SWEEPS = 2
_FIRST_STEPS = 2
#: At most this many steps in all for the quartics that carry on.
_MAX_STEPS = 40
#: Carrying on, a factor has converged when its last step was below this (relative).
_STEP_RTOL = 1e-9
#: Fewer quartics than this left untrusted after the first steps go straight to LAPACK.
_RETRY_MIN = 32


def _bairstow_steps(a3, a2, a1, a0, u, v, k):
    """k Bairstow steps for the factor s^2 + u s + v; returns (u, v, |du| + |dv|).

    The same arithmetic serves arrays (one element per matrix) and Python floats
    (:mod:`phugoid.core.modal.scalar`): ``abs`` is ``np.abs`` on arrays and stays a float on floats.
    """
    for _ in range(k):
        b1 = a3 - u
        b0 = a2 - u * b1 - v
        c = a1 - u * b0 - v * b1
        d = a0 - v * b0
        g = b1 - u
        h = b0 - v
        det = v * g * g + h * (h - u * g)
        du = (g * d - h * c) / det
        dv = ((g * u - h) * d - g * v * c) / det
        u = u - du
        v = v - dv
    return u, v, abs(du) + abs(dv)


def quadratic_factor(coef):
    """A real quadratic factor s^2 + u s + v of each quartic: the first sweeps.

    Parameters
    ----------
    coef : ndarray, shape (4, n)
        (a3, a2, a1, a0) of monic quartics.

    Returns
    -------
    u, v : ndarray, shape (n,)
        The factor after the approximate factorisation of the module Notes,
        two fixed-point sweeps and two Bairstow steps (``nan`` where it broke
        down); whether it is good enough is judged from the roots
        (:func:`factor_roots`), and :func:`refine_factor` carries on for the
        others.
    """
    a3, a2, a1, a0 = coef
    with np.errstate(all="ignore"):
        u = (a1 * a2 - a0 * a3) / (a2 * a2)
        v = a0 / a2
        for _ in range(_FP_SWEEPS):
            p = a3 - u
            q = a2 - v - u * p
            v = a0 / q
            u = (a1 - v * p) / q
        u, v, _ = _bairstow_steps(a3, a2, a1, a0, u, v, _FIRST_STEPS)
    return u, v


def refine_factor(coef, u, v):
    """More Bairstow steps, until the step falls below 1e-9 of |u| + |v| (at most 40 steps in all).

    Parameters
    ----------
    coef : ndarray, shape (4, n)
    u, v : ndarray, shape (n,)
        From :func:`quadratic_factor`.

    Returns
    -------
    u, v : ndarray, shape (n,)
    """
    U, Vv = u.copy(), v.copy()
    act = np.arange(u.size)
    c3, c2, c1, c0 = coef
    done = _FIRST_STEPS
    with np.errstate(all="ignore"):
        while act.size and done < _MAX_STEPS:
            k = 1 if done < 8 else 4
            u, v, step = _bairstow_steps(c3, c2, c1, c0, u, v, k)
            done += k
            fin = (step <= _STEP_RTOL * (np.abs(u) + np.abs(v))) | ~np.isfinite(u) | ~np.isfinite(v)
            if fin.any():
                U[act[fin]] = u[fin]
                Vv[act[fin]] = v[fin]
                keep = ~fin
                act, c3, c2, c1, c0, u, v = act[keep], c3[keep], c2[keep], c1[keep], c0[keep], u[keep], v[keep]
        U[act] = u
        Vv[act] = v
    return U, Vv


def factor_roots(coef, bound, u, v):
    """The four roots from the factor s^2 + u s + v and its cofactor, and which matrices to trust.

    Parameters
    ----------
    coef, bound : ndarray, shape (4, n)
        From :func:`charpoly_bound`.
    u, v : ndarray, shape (n,)
        From :func:`quadratic_factor` or :func:`refine_factor`.

    Returns
    -------
    x, y : ndarray, shape (4, n)
        Real and imaginary parts of the roots: each factor's pair (positive
        imaginary part first) or its two real roots (larger magnitude first).
    ok : ndarray of bool, shape (n,)
        Every root's rounding estimate is below :data:`ACCEPT_RTOL` and its
        iteration-error estimate below 1e-13 of the largest root's magnitude.

    Notes
    -----
    Error estimates E / |p'(lambda)| with E = sum_k e_k s^k, s the largest
    |lambda|, and e_k either the rounding bound of coefficient k (gamma times
    the sum of its |terms|) or the residual of the factorisation in it (the
    error the iteration leaves); p'(lambda) = f'(lambda) g(lambda) for the
    root's own factor f (|f'(lambda)| = sqrt(|disc f|)) and the other factor
    g, evaluated as g(lambda) - f(lambda), which is linear in lambda.  The
    tests are made on squares (no square roots of the magnitudes).
    """
    a3, a2, a1, a0 = coef
    n = a3.shape[0]
    with np.errstate(all="ignore"):
        p = a3 - u
        q_fwd = a2 - u * p - v
        q_bwd = a0 / v
        fwd = np.abs(v) <= np.abs(q_fwd)                 # divide out the smaller roots from the top
        q = np.where(fwd, q_fwd, q_bwd)
        PQ = np.empty((2, 2, n))                        # [u, p], [v, q]
        PQ[0, 0], PQ[0, 1], PQ[1, 0], PQ[1, 1] = u, p, v, q
        P, Q = PQ
        disc = P * P - 4.0 * Q
        adisc = np.abs(disc)
        sq = np.sqrt(adisc)
        real = disc >= 0.0
        t = -0.5 * (P + np.copysign(sq, P))
        r2 = Q / t
        r2[t == 0.0] = 0.0
        half = -0.5 * P
        x = np.empty((4, n))
        y = np.empty((4, n))
        x[0::2] = np.where(real, t, half)
        x[1::2] = np.where(real, r2, half)
        im = np.where(real, 0.0, 0.5 * sq)
        y[0::2] = im
        np.negative(im, out=y[1::2])
        y[1::2] += 0.0                                  # -0.0 -> 0.0 for the real roots
        # |p'(lambda)|^2 = |f'(lambda)|^2 |g(lambda)|^2, f the root's own factor, g the other; since
        # f(lambda) = 0, g(lambda) = +-((p - u) lambda + (q - v))
        dP = p - u
        dQ = q - v
        gr = dP * x + dQ
        gi = dP * y
        g2 = gr * gr
        g2 += gi * gi
        s2 = np.where(real, t * t, Q)                      # |lambda|^2 of the larger root of each factor
        s2 = np.maximum(s2[0], s2[1])
        s = np.sqrt(s2)
        # rounding: the coefficient bounds; truncation: the residual of the factorisation,
        # a1 - (u q + v p), a0 - v q and, deflating backward, a2 - (v + u p + q)
        Er = (((4.0 * _EPS * s + _GAMMA * bound[0]) * s + _GAMMA * bound[1]) * s + _GAMMA * bound[2]) * s
        Er += _GAMMA * bound[3]
        Et = (np.where(fwd, 0.0, np.abs(a2 - (v + u * p + q))) * s + np.abs(a1 - (u * q + v * p))) * s
        Et += np.abs(a0 - v * q)
        dmin = np.minimum(np.minimum(g2[0], g2[1]) * adisc[0], np.minimum(g2[2], g2[3]) * adisc[1]) * s2
        ok = (Er * Er <= (ACCEPT_RTOL * ACCEPT_RTOL) * dmin) & (Et * Et <= (_CONVERGED_RTOL * _CONVERGED_RTOL) * dmin)
    return x, y, ok


def roots_of(ents, n, pattern=None):
    """Eigenvalues of the matrices of entries, LAPACK where the polynomial route is not trusted.

    Parameters
    ----------
    ents : list of 16
        The entries (module docstring).
    n : int
        Number of matrices.
    pattern : tuple, optional
        :func:`phugoid.core.modal.expand.pattern_of` of ``ents``, if known.

    Returns
    -------
    x, y : ndarray, shape (4, n)
        Real and imaginary parts of the eigenvalues [1/s] (see
        :func:`factor_roots` for the order); ``nan`` for a matrix with a
        non-finite entry.
    lapack : ndarray of int
        Indices of the matrices whose eigenvalues came from
        :func:`numpy.linalg.eigvals` (the non-finite ones included).
    """
    with np.errstate(all="ignore"):                # non-finite matrices: nan, then LAPACK's verdict
        coef, bound = charpoly_bound(ents, n, pattern)
    u, v = quadratic_factor(coef)
    x, y, ok = factor_roots(coef, bound, u, v)
    bad = np.flatnonzero(~ok)
    if bad.size >= _RETRY_MIN:                     # many slow ones (e.g. lateral matrices): carry on
        cs, bs = coef[:, bad], bound[:, bad]
        us, vs = refine_factor(cs, u[bad], v[bad])
        xs, ys, oks = factor_roots(cs, bs, us, vs)
        x[:, bad], y[:, bad] = xs, ys
        bad = bad[~oks]
    if bad.size:
        A = matrices(ents, n, bad)
        fin = np.isfinite(A).all(axis=(1, 2))
        w = np.full((bad.size, 4), complex(np.nan, np.nan))
        if fin.any():
            w[fin] = np.linalg.eigvals(A[fin])
        x[:, bad] = w.real.T
        y[:, bad] = w.imag.T
    return x, y, bad


def eigvals_entries(X):
    """Eigenvalues (n, 4) of the matrices of an entry layout (16, n) (:func:`roots_of`) and the LAPACK indices."""
    x, y, bad = roots_of(sparse_entries(X), X.shape[1])
    out = np.empty((X.shape[1], 4), dtype=complex)
    out.real = x.T
    out.imag = y.T
    return out, bad
