"""Exact zero-order-hold simulation of x_dot = A x + B u, fast and batched.

The continuous system is discretised exactly for a piecewise-constant input
(zero-order hold)::

    expm([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]]
    x[k+1] = Ad x[k] + Bd u[k]
    y[k]   = C x[k] + D u[k]

which is what :func:`scipy.signal.lsim` computes with ``interp=False``.

Backends for the recursion:

``"numba"``
    A compiled loop (numba is optional, imported only when this backend is
    used; the compiled code is cached on disk, ``cache=True``, or kept in
    memory for the process where no cache directory is writable).
``"numpy"``
    Pure numpy: the samples are grouped in blocks; inside a block the
    response is one block-Toeplitz matrix product, and only the block
    initial states are stepped in Python (about 100 steps for 12001 samples).
    Exact for any matrix (no eigen-decomposition), 1-10 ms for 12001
    samples (the upper end when numpy's and scipy's OpenBLAS thread pools
    spin against each other on a small machine), and it imports neither
    numba nor scipy.signal.
``"auto"``
    numba when it is installed and the job is large (more than
    :data:`NUMBA_MIN_WORK` multiply-adds: a batch of about ten 12001-step
    runs of a 4-state model) or when the compiled kernel is already loaded
    in this process, else numpy.  A single run in a fresh process (one CLI
    call) therefore never pays numba's import, compile (about 0.4 s the
    first time) or cache-load (about 0.2 s) cost.
"""
from __future__ import annotations

import sys

import numpy as np
import scipy.linalg

from phugoid.errors import DataError

__all__ = ["zoh_discretize", "zoh_simulate", "lsim_zoh", "uniform_step",
           "numba_available", "NUMBA_MIN_WORK"]

#: Multiply-adds above which ``backend="auto"`` uses numba (when installed).
NUMBA_MIN_WORK = 2_000_000

_KERNEL = None


def numba_available() -> bool:
    """True when numba can be imported (without importing it if not yet loaded)."""
    if "numba" in sys.modules:
        return True
    import importlib.util

    return importlib.util.find_spec("numba") is not None


def uniform_step(t) -> float:
    """The constant step of a uniform time vector [s].

    Parameters
    ----------
    t : array_like
        Sample times [s], at least two, equally spaced to 1e-9 relative.

    Raises
    ------
    DataError
        If ``t`` is not uniformly spaced and increasing.
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise DataError(f"t must be a 1-D array of at least 2 times [s], got shape {t.shape}")
    d = np.diff(t)
    dt = (t[-1] - t[0]) / (t.size - 1)
    if not (np.isfinite(dt) and dt > 0) or np.max(np.abs(d - dt)) > 1e-9 * max(dt, abs(t[-1])):
        raise DataError("t must be increasing with a constant step (zero-order hold needs a uniform grid)")
    return float(dt)


def zoh_discretize(A, B, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s].
    B : array_like, shape (n, m)
        Input matrix [state units / (input unit s)].
    dt : float
        Sample period [s].

    Returns
    -------
    Ad : ndarray, shape (n, n)
        ``expm(A dt)``.
    Bd : ndarray, shape (n, m)
        ``integral_0^dt expm(A s) ds B``.

    Notes
    -----
    Van Loan's augmented-matrix form, Franklin, Powell & Workman, *Digital
    Control of Dynamic Systems*, 3rd ed., sec. 4.3.3: the exponential of
    ``[[A, B], [0, 0]] dt`` is ``[[Ad, Bd], [0, I]]``.  The same formula as
    :func:`scipy.signal.cont2discrete` with ``method="zoh"``.
    """
    A = np.asarray(A, dtype=float)
    n = A.shape[0]
    B = np.asarray(B, dtype=float).reshape(n, -1)
    m = B.shape[1]
    dt = float(dt)
    if not (np.isfinite(dt) and dt > 0):
        raise DataError(f"dt must be a positive time step [s], got {dt}")
    M = np.zeros((n + m, n + m))
    M[:n, :n] = A * dt
    M[:n, n:] = B * dt
    E = scipy.linalg.expm(M)
    return E[:n, :n].copy(), E[:n, n:].copy()


# ---------------------------------------------------------------------------
# recursion backends
# ---------------------------------------------------------------------------

def _kernel_py(Ad, Bd, U, X0, X):  # pragma: no cover - compiled by numba
    """x[b, k+1] = Ad x[b, k] + Bd u[b, k] for every batch member b."""
    nb = U.shape[0]
    N = U.shape[1]
    m = U.shape[2]
    n = Ad.shape[0]
    for b in range(nb):
        for i in range(n):
            X[b, 0, i] = X0[b, i]
        for k in range(N - 1):
            for i in range(n):
                acc = 0.0
                for j in range(n):
                    acc += Ad[i, j] * X[b, k, j]
                for j in range(m):
                    acc += Bd[i, j] * U[b, k, j]
                X[b, k + 1, i] = acc


def _numba_kernel():
    global _KERNEL
    if _KERNEL is None:
        try:
            import numba
        except ImportError as exc:  # pragma: no cover - depends on install
            raise DataError("backend 'numba' needs numba: pip install 'phugoid[fast]'") from exc
        try:
            _KERNEL = numba.njit(cache=True, nogil=True)(_kernel_py)
        except RuntimeError:
            # no writable cache directory ("no locator available"): compile in memory
            _KERNEL = numba.njit(nogil=True)(_kernel_py)
    return _KERNEL


def _apply(X, M):
    """``X @ M.T`` over the last axis, for a small ``M``, without BLAS.

    numpy's threaded BLAS on tall, thin products is no faster here and its
    spinning threads slow the next scipy call on a 2-core machine.
    """
    M = np.asarray(M)
    if M.shape[1] == 0:
        return np.zeros(X.shape[:-1] + (M.shape[0],))
    out = X[..., 0:1] * M[:, 0]
    for j in range(1, M.shape[1]):
        out = out + X[..., j:j + 1] * M[:, j]
    return out


def _outputs(X, U, C, D):
    if C is None and D is None:
        return X
    Y = X if C is None else _apply(X, C)
    if D is not None and np.any(D):
        Y = Y + _apply(U, D)
    return Y


def _run_numba(Ad, Bd, U, X0):
    nb, N, _ = U.shape
    X = np.empty((nb, N, Ad.shape[0]))
    _numba_kernel()(Ad, Bd, U, X0, X)
    return X


def _run_blocked(Ad, Bd, U, X0):
    """Pure-numpy recursion in blocks of ``L`` samples (no Python loop per sample).

    Within a block the response is a block-Toeplitz product of the inputs with
    the Markov parameters ``Ad^i Bd`` plus the free response ``Ad^k s_b`` of
    the block's initial state ``s_b``; the block initial states follow from
    ``s_{b+1} = Ad^L s_b + sum_j Ad^(L-1-j) Bd u_b[j]``, one small step per
    block.  Exact for any ``Ad`` (no eigen-decomposition), O(N L) work.
    """
    nb, N, m = U.shape
    n = Ad.shape[0]
    L = int(min(N, 128 if nb < 8 else 48))
    L = max(L, 1)
    nblk = -(-N // L)
    Up = np.zeros((nb, nblk * L, m))
    Up[:, :N] = U
    Ub = Up.reshape(nb, nblk, L * m)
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
    if nb < 8:
        # one run: numpy's C loops, not BLAS -- numpy's and scipy's OpenBLAS
        # thread pools spin against each other when calls alternate on a
        # small machine (10x slower); a batch is worth BLAS's threads
        X = np.einsum("bkj,ij->bki", Ub, T)        # forced response within each block
        G = np.einsum("bkj,ij->bki", Ub, Gm)       # (nb, nblk, n)
    else:
        X = Ub @ T.T
        G = Ub @ Gm.T
    S = np.empty((nb, nblk, n))
    s_b = np.array(X0, dtype=float)
    ALT = P[L].T
    for b in range(nblk):
        S[:, b] = s_b
        s_b = s_b @ ALT + G[:, b]
    X += np.einsum("bki,ij->bkj", S, Pf) if nb < 8 else S @ Pf
    X = X.reshape(nb, nblk * L, n)
    return X if nblk * L == N else np.ascontiguousarray(X[:, :N])


# ---------------------------------------------------------------------------
# public API
# ---------------------------------------------------------------------------

def zoh_simulate(Ad, Bd, u, x0=None, *, C=None, D=None, backend: str = "auto") -> np.ndarray:
    """Run ``x[k+1] = Ad x[k] + Bd u[k]``, ``y[k] = C x[k] + D u[k]``.

    Parameters
    ----------
    Ad : array_like, shape (n, n)
        Discrete state matrix [-].
    Bd : array_like, shape (n, m)
        Discrete input matrix [state units / input unit].
    u : array_like, shape (N, m) or (nb, N, m)
        Input samples [input units]; a batch of ``nb`` sequences when 3-D.
        ``(N,)`` is accepted for a single input.  The last sample only enters
        through ``D``.
    x0 : array_like, shape (n,) or (nb, n), optional
        Initial state [state units]; zero by default.
    C : array_like, shape (p, n), optional
        Output matrix; identity (the states) by default.
    D : array_like, shape (p, m), optional
        Feed-through matrix; zero by default.
    backend : {"auto", "numba", "numpy"}
        Recursion backend (see the module notes).

    Returns
    -------
    ndarray, shape (N, p) or (nb, N, p)
        Outputs at every sample; ``y[0] = C x0 + D u[0]``.
    """
    Ad = np.ascontiguousarray(Ad, dtype=float)
    n = Ad.shape[0]
    Bd = np.ascontiguousarray(np.asarray(Bd, dtype=float).reshape(n, -1))
    m = Bd.shape[1]
    U = np.asarray(u, dtype=float)
    if U.ndim == 1:
        if m != 1:
            raise DataError(f"u must have shape (N, {m}) for a model with {m} inputs, got {U.shape}")
        U = U[:, None]
    single = U.ndim == 2
    if single:
        U = U[None]
    if U.ndim != 3 or U.shape[2] != m:
        raise DataError(f"u must have shape (N, {m}) or (batch, N, {m}), got {np.shape(u)}")
    if not np.all(np.isfinite(U)):
        raise DataError("u must be finite (no NaN or inf)")
    nb, N, _ = U.shape
    if N < 1:
        raise DataError("u must have at least one sample")
    if x0 is None:
        X0 = np.zeros((nb, n))
    else:
        X0 = np.asarray(x0, dtype=float)
        if X0.shape == (n,):
            X0 = np.broadcast_to(X0, (nb, n))
        if X0.shape != (nb, n):
            raise DataError(f"x0 must have shape ({n},) or ({nb}, {n}), got {np.shape(x0)}")
    X0 = np.ascontiguousarray(X0)
    if C is not None:
        C = np.asarray(C, dtype=float).reshape(-1, n)
    p = n if C is None else C.shape[0]
    if D is not None:
        D = np.asarray(D, dtype=float).reshape(p, m)
    U = np.ascontiguousarray(U)

    if backend == "auto":
        work = nb * N * n * (n + m)
        big = work > NUMBA_MIN_WORK and numba_available()
        backend = "numba" if (big or _KERNEL is not None) else "numpy"
    if backend == "numba":
        X = _run_numba(Ad, Bd, U, X0)
    elif backend == "numpy":
        X = _run_blocked(Ad, Bd, U, X0)
    else:
        raise DataError(f"backend must be 'auto', 'numba' or 'numpy', got {backend!r}")
    Y = _outputs(X, U, C, D)
    return Y[0] if single else Y


def lsim_zoh(A, B, u, t, x0=None, *, C=None, D=None, backend: str = "auto") -> np.ndarray:
    """Exact ZOH response of ``x_dot = A x + B u`` on a uniform time grid.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s].
    B : array_like, shape (n, m)
        Input matrix.
    u : array_like, shape (N, m) or (nb, N, m)
        Input samples, held constant over each step [input units].
    t : array_like, shape (N,)
        Uniform sample times [s].
    x0 : array_like, shape (n,) or (nb, n), optional
        Initial state [state units].
    C, D : array_like, optional
        Output equation ``y = C x + D u`` (default: the states).
    backend : {"auto", "numba", "numpy"}
        Recursion backend.

    Returns
    -------
    ndarray, shape (N, p) or (nb, N, p)
        Outputs at the sample times.

    Notes
    -----
    Equal, to rounding, to ``scipy.signal.lsim((A, B, C, D), u, t, X0=x0,
    interp=False)``.
    """
    dt = uniform_step(t)
    N = np.asarray(t).size
    U = np.asarray(u, dtype=float)
    n_u = U.shape[1] if U.ndim == 3 else (U.shape[0] if U.ndim in (1, 2) else -1)
    if n_u != N:
        raise DataError(f"u must have {N} samples (one per time), got shape {U.shape}")
    Ad, Bd = zoh_discretize(A, B, dt)
    return zoh_simulate(Ad, Bd, U, x0, C=C, D=D, backend=backend)
