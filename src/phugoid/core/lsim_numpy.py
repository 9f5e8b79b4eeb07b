"""The numpy backend of :mod:`phugoid.core.lsim`: the compiled kernels' job in array operations.

:func:`run_single` and :func:`run_batch` take the arguments of
:func:`phugoid.core.lsim_kernels.zoh_single` and
:func:`~phugoid.core.lsim_kernels.zoh_batch` (without the zero tuples) and
give the same results, without numba and without scipy.  The arrays are
state-major (``Xs[i, k]``); the recursion ``x[k+1] = Ad x[k] + w[k]``,
``w = Bd u``, is evaluated in one of three exact ways, none of which needs an
eigen-decomposition (all hold for defective matrices):

``"steps"`` (inputs that change at a few samples only)
    Superposition of step responses.  With ``Q_j = sum_{i<j} Ad^i Bd`` (the
    response to a unit step held from sample 0) and the free response
    ``F_j = Ad^j x0``, an input that changes by ``du_c`` at the samples
    ``k_c`` gives ``x[k] = F_k + sum_c Q_{k - k_c} du_c``.  ``F`` and ``Q``
    for every ``j`` come from the doubling ``Q_{L+j} = Q_L + Ad^L Q_j``,
    ``F_{L+j} = Ad^L F_j`` (``Ad^{2L} = (Ad^L)^2``): 14 array products for
    12001 samples, then one array update per change.  Steps, pulses,
    doublets, 3-2-1-1 inputs and the Boeing 747 study's manoeuvres have 1-16
    changes.  The superposition cancels where large step responses nearly
    balance (a doublet on a state with a large steady-state gain): a bound on
    the rounding error (``eps`` times the sizes of the terms and the number
    of operations) is checked against ``1e-10`` of each state's largest
    magnitude, and the scan is used where it fails.
``"scan"`` (any input)
    The inclusive scan of the affine recursion by doubling (Hillis & Steele,
    "Data parallel algorithms", CACM 29 (1986)): with ``y[0] = x0``,
    ``y[k] = w[k-1]``, the pass ``d`` (1, 2, 4, ...) adds ``Ad^d y[k-d]`` to
    ``y[k]``; after ``log2 N`` passes ``y[k] = x[k]``.  14 products of the
    ``(n, n)`` power with the ``(n, N)`` history for 12001 samples.
``"blocked"`` (any input; used when a power ``Ad^d`` overflows)
    The samples are grouped in blocks of ``L = 128``; inside a block the
    response is one block-Toeplitz product with the Markov parameters
    ``Ad^i Bd``, and only the block initial states are stepped in Python.

Notes
-----
The exponential of the augmented matrix uses the same scaled Taylor series
as the compiled kernel (:func:`phugoid.core.lsim_kernels.expm_taylor`), here
with numpy products.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.core.lsim_helpers import BAD_INPUT, BAD_RESPONSE, BAD_STEP, OK, expm_numpy

__all__ = ["run_single", "run_batch", "expm_numpy", "STEPS_MAX_CHANGES"]

#: Inputs with at most this many changes (over all channels) use the "steps" method.
STEPS_MAX_CHANGES = 64

_EPS = np.finfo(float).eps


def _unpack(spec, n, m_all):
    """(C, D, Ci, Di, iof) from a spec packed by :func:`phugoid.core.lsim.output_spec`."""
    p, n_int = int(spec[0]), int(spec[1])
    o = np.cumsum([2, p * n, p * m_all, n_int * n, n_int * m_all, p])
    return (spec[o[0]:o[1]].reshape(p, n), spec[o[1]:o[2]].reshape(p, m_all), spec[o[2]:o[3]].reshape(n_int, n),
            spec[o[3]:o[4]].reshape(n_int, m_all), spec[o[4]:o[5]].astype(np.int64))


def _discrete(A, B, Ci, Di, cols, discretize, dt):
    """(Ad, Bd) of the augmented state ``[x, z]`` over the inputs ``cols``."""
    n = A.shape[0]
    n_int = Ci.shape[0]
    na = n + n_int
    m = cols.size
    if discretize:
        M = np.zeros((na + m, na + m))
        M[:n, :n] = A
        M[:n, na:] = B[:, cols]
        M[n:na, :n] = Ci
        M[n:na, na:] = Di[:, cols]
        M *= dt
        E = expm_numpy(M)
    else:
        E = np.eye(na + m)
        E[:n, :n] = A
        E[:n, na:] = B[:, cols]
    return E[:na, :na], E[:na, na:]


# ---------------------------------------------------------------------------
# the three methods, state-major: Xs (na, N)
# ---------------------------------------------------------------------------

def _absmax(a, axis):
    """Largest magnitude along ``axis`` without a temporary array of ``|a|``."""
    return np.maximum(a.max(axis=axis), -a.min(axis=axis))


def _steps(Ad, Bd, x0, Ur, N):
    """The "steps" method; None when there are too many changes or the rounding bound fails."""
    na = Ad.shape[0]
    dU = np.diff(Ur[:, :N - 1], axis=1, prepend=0.0)          # changes over samples 0 .. N-2
    cs, ks = np.nonzero(dU)
    if ks.size > STEPS_MAX_CHANGES:
        return None
    used = np.unique(cs)
    S = np.empty((1 + used.size, na, N))                     # S[0] = Ad^j x0, S[1 + c] = Q_j for input used[c]
    S[0, :, 0] = x0
    S[1:, :, 0] = 0.0
    if N > 1:
        S[0, :, 1] = Ad @ x0
        S[1:, :, 1] = Bd[:, used].T
    P = Ad
    L = 1
    while L + 1 < N:
        cnt = min(L, N - 1 - L)
        for c in range(S.shape[0]):
            np.matmul(P, S[c, :, 1:1 + cnt], out=S[c, :, L + 1:L + 1 + cnt])
        S[1:, :, L + 1:L + 1 + cnt] += S[1:, :, L:L + 1]
        if cnt == L:
            P = P @ P
        L += cnt
    mag = _absmax(S[0], 1)
    peak = _absmax(S[1:], 2)                                  # (used, na)
    X = S[0]                                                  # the sum, in place
    tmp = np.empty((na, N))
    col = np.searchsorted(used, cs)
    for k, c, d in zip(ks.tolist(), col.tolist(), dU[cs, ks].tolist()):
        w = tmp[:, :N - 1 - k]
        np.multiply(S[1 + c, :, 1:N - k], d, out=w)
        X[:, k + 1:] += w
        mag += abs(d) * peak[c]
    # rounding of the doubling (log2 N products) and of the sum (one term per change)
    bound = 4.0 * _EPS * (math.log2(max(N, 2)) + ks.size + 1) * mag
    with np.errstate(invalid="ignore"):
        if not np.all(bound <= 1e-10 * _absmax(X, 1)):
            return None
    return X


def _scan(Ad, Bd, x0, Ur, N):
    """The "scan" method; None when a power of ``Ad`` overflows."""
    Y = np.empty((Ad.shape[0], N))
    Y[:, 0] = x0
    np.matmul(Bd, Ur[:, :N - 1], out=Y[:, 1:])
    tmp = np.empty_like(Y)
    P = Ad
    d = 1
    while d < N:
        if not np.all(np.isfinite(P)):
            return None
        w = tmp[:, :N - d]
        np.matmul(P, Y[:, :N - d], out=w)
        Y[:, d:] += w
        d *= 2
        if d < N:
            P = P @ P
    return Y


def _blocked(Ad, Bd, x0, Ur, N):
    """The "blocked" method (block-Toeplitz products, blocks of 128 samples)."""
    n, m = Bd.shape
    L = max(min(N, 128), 1)
    nblk = -(-N // L)
    Ub = np.zeros((nblk * L, m))
    Ub[:N] = Ur.T
    Ub = Ub.reshape(nblk, L * m)
    P = np.empty((L + 1, n, n))                    # P[k] = Ad^k
    P[0] = np.eye(n)
    for k in range(1, L + 1):
        P[k] = Ad @ P[k - 1]
    H = P[:L] @ Bd                                 # H[i] = Ad^i Bd, (L, n, m)
    T = np.zeros((L, n, L, m))                     # T[k, :, j, :] = H[k-1-j], j < k
    for k in range(1, L):
        T[k, :, :k, :] = np.transpose(H[k - 1::-1], (1, 0, 2))
    T = T.reshape(L * n, L * m)
    Gm = np.transpose(H[::-1], (1, 0, 2)).reshape(n, L * m)   # [H_{L-1} ... H_0]
    Pf = np.transpose(P[:L], (2, 0, 1)).reshape(n, L * n)     # s @ Pf -> (Ad^k s)_k
    X = Ub @ T.T                                   # forced response within each block, (nblk, L n)
    G = Ub @ Gm.T                                  # (nblk, n)
    S = np.empty((nblk, n))
    s_b = np.array(x0, dtype=float)
    ALT = P[L].T
    for b in range(nblk):
        S[b] = s_b
        s_b = s_b @ ALT + G[b]
    X += S @ Pf
    return np.ascontiguousarray(X.reshape(nblk * L, n)[:N].T)


def _response(Ad, Bd, x0, Ur, N):
    """``(Xs, method)``: the state-major response to the input rows ``Ur`` (m, N) from ``x0``."""
    X = _steps(Ad, Bd, x0, Ur, N)
    if X is not None:
        return X, "steps"
    if not Ur.shape[0]:
        Ur = np.zeros((1, N))
        Bd = np.zeros((Ad.shape[0], 1))
    X = _scan(Ad, Bd, x0, Ur, N)
    if X is not None:
        return X, "scan"
    return _blocked(Ad, Bd, x0, Ur, N), "blocked"


def _outputs(Xs, Ur, cols, C, D, iof, n):
    """``Y[r] = C[r] Xs[:n] + D[r, cols] Ur + Xs[n + iof[r]]``, row by row (p, N)."""
    Y = C @ Xs[:n]
    if cols.size:
        Dc = D[:, cols]
        if np.any(Dc):
            Y += Dc @ Ur
    for r in np.flatnonzero(iof >= 0):
        Y[r] += Xs[n + iof[r]]
    return Y


def _finite(a) -> bool:
    """True when every entry is finite (one sum; the exact test only when the sum is not)."""
    return a.size == 0 or math.isfinite(np.add.reduce(a, None)) or bool(np.isfinite(a).all())


def _uniform(t, dt) -> bool:
    if t.size < 2:
        return True
    d = t[1:] - t[:-1]
    tol = 1e-9 * max(dt, abs(float(t[-1])))
    return bool(float(d.max()) - dt <= tol and dt - float(d.min()) <= tol)


def _status(Xs, Y, Ur):
    if _finite(Xs[:, -1]) and _finite(Y):
        return OK
    return BAD_INPUT if not _finite(Ur[:, -1]) else BAD_RESPONSE


# ---------------------------------------------------------------------------
# the kernels' jobs
# ---------------------------------------------------------------------------

def run_single(A, B, spec, cols, srcs, x0, t):
    """numpy version of :func:`phugoid.core.lsim_kernels.zoh_single` (without the zero tuples).

    Returns
    -------
    tuple
        ``(status, t_out, U, X, Y, method)``: as the kernel, and the method
        that ran (``"steps"``, ``"scan"`` or ``"blocked"``).
    """
    N = t.size
    n = A.shape[0]
    C, D, Ci, Di, iof = _unpack(spec, n, B.shape[1])
    t_out = np.array(t)
    Ut = np.zeros((B.shape[1], N))
    for c, v in zip(cols.tolist(), srcs):
        Ut[c] = v
    X0 = np.zeros(n + Ci.shape[0])
    if x0 is not None:
        X0[:n] = x0
    if N < 2:
        return BAD_STEP, t_out, Ut.T, np.zeros((N, n)), np.zeros((N, C.shape[0])), ""
    dt = (float(t[-1]) - float(t[0])) / (N - 1)
    if not (0.0 < dt < math.inf and _uniform(t, dt)):
        return BAD_STEP, t_out, Ut.T, np.zeros((N, n)), np.zeros((N, C.shape[0])), ""
    Ad, Bd = _discrete(A, B, Ci, Di, cols, True, dt)
    Ur = Ut[cols]
    with np.errstate(over="ignore", invalid="ignore"):
        Xs, method = _response(Ad, Bd, X0, Ur, N)
        Y = _outputs(Xs, Ur, cols, C, D, iof, n)
    return _status(Xs, Y, Ur), t_out, Ut.T, Xs[:n].T, Y.T, method


def run_batch(A, B, spec, discretize, cols, U, X0, t, dt, X, Y):
    """numpy version of :func:`phugoid.core.lsim_kernels.zoh_batch` (without the zero tuples).

    Returns
    -------
    tuple of (int, set of str)
        The status code and the methods that ran.
    """
    if not _uniform(t, dt):
        return BAD_STEP, set()
    n = A.shape[0]
    nb, N = U.shape[:2]
    C, D, Ci, Di, iof = _unpack(spec, n, B.shape[1])
    Ad, Bd = _discrete(A, B, Ci, Di, cols, discretize, dt)
    x0a = np.zeros(Ad.shape[0])
    status, methods = OK, set()
    with np.errstate(over="ignore", invalid="ignore"):
        for b in range(nb):
            Ur = np.ascontiguousarray(U[b][:, cols].T)
            x0a[:n] = X0[b]
            Xs, method = _response(Ad, Bd, x0a, Ur, N)
            Yb = _outputs(Xs, Ur, cols, C, D, iof, n)
            X[b] = Xs[:n].T
            Y[b] = Yb.T
            methods.add(method)
            status = max(status, _status(Xs, Yb, Ur))
    return status, methods
