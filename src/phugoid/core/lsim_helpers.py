"""Leaf functions of the zero-order-hold kernels (:mod:`phugoid.core.lsim_kernels`): they call no other kernel.

Plain Python on numpy arrays that numba compiles with the kernels (``cache=True``,
through :func:`phugoid.core.modal.eigenvalues.numba_compile`) and that also run as
they are: the exponential of the augmented matrix (:func:`expm_taylor`, and
:func:`expm_numpy` for the numpy backend), the check of the time step
(:func:`uniform_ok`), the output rows (:func:`outputs_into`) and the status codes.

Notes
-----
Scaling and squaring with a Taylor polynomial: ``expm(M) = (T_K(M / 2^s))^(2^s)``
with ``||M / 2^s||_1 <= 1/2`` and the series summed until a term no longer
changes the sum (Moler & Van Loan, "Nineteen dubious ways to compute the
exponential of a matrix, twenty-five years later", SIAM Review 45 (2003),
methods 1 and 3; the truncation error after the term ``K`` is below that term
when the scaled norm is at most 1/2).  It holds for any matrix, defective ones
included (no eigen-decomposition).
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["expm_taylor", "expm_numpy", "uniform_ok", "outputs_into", "status_of",
           "OK", "BAD_STEP", "BAD_INPUT", "BAD_RESPONSE"]

#: Status codes of the kernels (the larger the worse).
OK, BAD_RESPONSE, BAD_INPUT, BAD_STEP = 0, 1, 2, 3


def expm_taylor(M, E, W):
    """``E = expm(M)`` by scaling and squaring of the Taylor series (see the module Notes).

    Parameters
    ----------
    M : ndarray, shape (q, q)
        The matrix [-] (``A dt``).
    E : ndarray, shape (q, q)
        Output.
    W : ndarray, shape (2, q, q)
        Work space.
    """
    q = M.shape[0]
    norm = 0.0
    for j in range(q):
        s = 0.0
        for i in range(q):
            s += abs(M[i, j])
        norm = max(norm, s)
    sq = 0
    if norm > 0.5:
        sq = int(math.ceil(math.log2(norm / 0.5)))
    scale = 0.5 ** sq
    cur = 0
    for i in range(q):
        for j in range(q):
            W[0, i, j] = 1.0 if i == j else 0.0
            E[i, j] = 1.0 if i == j else 0.0
    for k in range(1, 40):
        c = scale / k
        changed = False
        for i in range(q):
            for j in range(q):
                s = 0.0
                for l in range(q):
                    s += W[cur, i, l] * M[l, j]
                s *= c
                W[1 - cur, i, j] = s
                e = E[i, j] + s
                if e != E[i, j]:
                    changed = True
                E[i, j] = e
        cur = 1 - cur
        if not changed:
            break
    for _ in range(sq):
        for i in range(q):
            for j in range(q):
                s = 0.0
                for l in range(q):
                    s += E[i, l] * E[l, j]
                W[0, i, j] = s
        for i in range(q):
            for j in range(q):
                E[i, j] = W[0, i, j]


def expm_numpy(M) -> np.ndarray:
    """``expm(M)`` by scaling and squaring of the Taylor series, in numpy.

    Parameters
    ----------
    M : ndarray, shape (q, q)
        The matrix [-].

    Notes
    -----
    The algorithm of :func:`expm_taylor` (see the module Notes), with numpy products.
    """
    M = np.asarray(M, dtype=float)
    q = M.shape[0]
    norm = float(np.abs(M).sum(axis=0).max()) if q else 0.0
    sq = int(math.ceil(math.log2(norm / 0.5))) if norm > 0.5 else 0
    Ms = M * 0.5 ** sq
    E = np.eye(q)
    term = np.eye(q)
    for k in range(1, 40):
        term = (term @ Ms) * (1.0 / k)
        nxt = E + term
        if np.array_equal(nxt, E):
            break
        E = nxt
    for _ in range(sq):
        E = E @ E
    return E


def uniform_ok(t, dt):
    """Whether ``|t[k+1] - t[k] - dt| <= 1e-9 max(dt, |t[-1]|)`` for every k, as
    :func:`phugoid.core.lsim.uniform_step` (NaN fails); true for an empty ``t``."""
    if t.size == 0:
        return True
    tol = 1e-9 * max(dt, abs(t[t.size - 1]))
    ok = True
    for k in range(t.size - 1):
        ok &= abs(t[k + 1] - t[k] - dt) <= tol      # no early exit: the loop vectorises
    return ok


def outputs_into(Xs, Ut, cols, spec, n, Ys):
    """``Ys[r] = C[r] Xs[:n] + D[r] Ut + Xs[n + iof[r]]`` row by row (``C``, ``D``, ``iof`` from ``spec``).

    Returns whether every output is finite.
    """
    p = Ys.shape[0]
    m = cols.size
    N = Xs.shape[1]
    m_all = Ut.shape[0]
    n_int = Xs.shape[0] - n
    oD = 2 + p * n
    oI = oD + p * m_all + n_int * n + n_int * m_all
    ok = True
    for r in range(p):
        zr = int(spec[oI + r])
        if zr >= 0:
            for k in range(N):
                Ys[r, k] = Xs[n + zr, k]
        else:
            for k in range(N):
                Ys[r, k] = 0.0
        for j in range(n):
            a = spec[2 + r * n + j]
            if a != 0.0:
                for k in range(N):
                    Ys[r, k] += a * Xs[j, k]
        for c in range(m):
            a = spec[oD + r * m_all + cols[c]]
            if a != 0.0:
                row = cols[c]
                for k in range(N):
                    Ys[r, k] += a * Ut[row, k]
        for k in range(N):
            ok &= abs(Ys[r, k]) < np.inf
    return ok


def status_of(finite, Ut, cols, k):
    """:data:`OK`; else :data:`BAD_INPUT` when an input of sample ``k`` is not finite, or :data:`BAD_RESPONSE`."""
    if finite:
        return OK
    for c in range(cols.size):
        if not math.isfinite(Ut[cols[c], k]):
            return BAD_INPUT
    return BAD_RESPONSE
