"""Exact zero-order-hold simulation of x_dot = A x + B u, fast and batched.

The continuous system is discretised exactly for a piecewise-constant input
(zero-order hold)::

    expm([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]]
    x[k+1] = Ad x[k] + Bd u[k]
    y[k]   = C x[k] + D u[k]

which is what :func:`scipy.signal.lsim` computes with ``interp=False``.
Outputs may also be integrals ``z_dot = Ci x + Di u`` (an altitude from the
flight-path angle): they are added to the augmented matrix, whose exponential
gives their exact step ``z[k+1] = z[k] + Ri x[k] + Si u[k]``.

Backends (``backend=``, see :mod:`phugoid.core.lsim_backends`):

``"numba"``
    One compiled call does the discretisation, the response, the outputs and
    the checks (:mod:`phugoid.core.lsim_kernels`); numba is optional (``pip
    install 'phugoid[fast]'``), imported on the first call, and the compiled
    code is cached on disk (``cache=True``; in memory for the process where
    no cache directory is writable).  Long stretches of constant input are
    filled by doubling, the rest stepped.
``"numpy"``
    Array operations (:mod:`phugoid.core.lsim_numpy`): superposed step
    responses for inputs with a few changes, else a doubling scan; it imports
    neither numba nor scipy.
``"auto"``
    numba when it is installed, else numpy.  The first call in a process
    then pays numba's import and the load of the cached kernel (about
    0.3-0.5 s; a compile of a few seconds the very first time for a new
    number of states and inputs).  A model with more than
    :data:`~phugoid.core.lsim_kernels.MAX_TUPLE_STATES` states (with the
    integrated outputs) runs numpy.

:func:`zoh_response` reports the backend that ran.
"""
from __future__ import annotations

import numpy as np

from phugoid.core.lsim_backends import (BACKENDS, NO_OUTPUTS, numba_available, output_spec, resolve_backend,
                                        run_prepared, simulate_one)
from phugoid.core.lsim_helpers import expm_numpy
from phugoid.errors import DataError

__all__ = ["zoh_discretize", "zoh_simulate", "lsim_zoh", "zoh_response", "uniform_step", "step_of",
           "numba_available", "resolve_backend", "run_prepared", "simulate_one", "output_spec", "NO_OUTPUTS",
           "BACKENDS"]


def uniform_step(t) -> float:
    """The constant step of a uniform time vector [s].

    Parameters
    ----------
    t : array_like
        Sample times [s], at least two, equally spaced to 1e-9 relative
        (of the larger of the step and the last time).

    Raises
    ------
    DataError
        If ``t`` is not uniformly spaced and increasing.
    """
    t = np.asarray(t, dtype=float)
    dt = step_of(t)
    d = t[1:] - t[:-1]
    tol = 1e-9 * max(dt, abs(float(t[-1])))
    if not (float(d.max()) - dt <= tol and dt - float(d.min()) <= tol):
        raise DataError("t must be increasing with a constant step (zero-order hold needs a uniform grid)")
    return dt


def step_of(t: np.ndarray) -> float:
    """The step ``(t[-1] - t[0]) / (N - 1)`` of a time vector [s], checked positive.

    Parameters
    ----------
    t : ndarray, shape (N,)
        Sample times [s], ``N >= 2``.  Only the ends are read: the uniformity
        of the step is checked by :func:`uniform_step`, or by the backends of
        :func:`zoh_response` as they run.

    Raises
    ------
    DataError
        ``t`` is not 1-D with at least two times, or the step is not positive and finite.
    """
    if t.ndim != 1 or t.size < 2:
        raise DataError(f"t must be a 1-D array of at least 2 times [s], got shape {t.shape}")
    dt = (float(t[-1]) - float(t[0])) / (t.size - 1)
    if not (dt > 0 and dt < float("inf")):
        raise DataError("t must be increasing with a constant step (zero-order hold needs a uniform grid)")
    return dt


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
    :func:`scipy.signal.cont2discrete` with ``method="zoh"``; the exponential
    by scaled Taylor series (:func:`phugoid.core.lsim_helpers.expm_numpy`).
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
    E = expm_numpy(M)
    return E[:n, :n].copy(), E[:n, n:].copy()


# ---------------------------------------------------------------------------
# the engine
# ---------------------------------------------------------------------------


def _matrix(a, shape, what):
    """``a`` as a C-contiguous float64 array of ``shape`` (a new array when it must be converted)."""
    a = np.ascontiguousarray(a, dtype=float)
    if a.shape != shape:
        try:
            a = a.reshape(shape)
        except ValueError:
            raise DataError(f"{what} must have shape {shape}, got {a.shape}") from None
    return a


def _initial(x0, nb, n):
    if x0 is None:
        return np.zeros((nb, n))
    X0 = np.asarray(x0, dtype=float)
    if X0.shape == (n,):
        X0 = np.broadcast_to(X0, (nb, n))
    if X0.shape != (nb, n):
        raise DataError(f"x0 must have shape ({n},) or ({nb}, {n}), got {np.shape(x0)}")
    return np.ascontiguousarray(X0)


def zoh_response(A, B, u, t, x0=None, *, cols=None, C=None, D=None, Ci=None, Di=None, iof=None,
                 backend: str = "auto"):
    """States and outputs of ``x_dot = A x + B u`` on a uniform grid, and the backend that ran.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s].
    B : array_like, shape (n, m_all)
        Input matrix.
    u : array_like, shape (N, m_all) or (nb, N, m_all)
        Input samples, held over each step [input units].
    t : array_like, shape (N,)
        Uniform sample times [s].
    x0 : array_like, shape (n,) or (nb, n), optional
        Initial state; zero by default.
    cols : sequence of int, optional
        The inputs that act: columns of ``u``, ``B``, ``D`` and ``Di``; the
        other columns are not read (inputs known to be zero).  All by default.
    C, D : array_like, shape (p, n), (p, m_all), optional
        Output rows ``y = C x + D u``; no outputs by default.
    Ci, Di : array_like, shape (n_int, n), (n_int, m_all), optional
        Integrated quantities ``z_dot = Ci x + Di u``, ``z(0) = 0``.
    iof : sequence of int, shape (p,), optional
        For each output, the integrated quantity added to it (or -1).
    backend : {"auto", "numba", "numpy"}

    Returns
    -------
    X : ndarray, shape (N, n) or (nb, N, n)
        States at the sample times (new arrays, owned by the caller).
    Y : ndarray, shape (N, p) or (nb, N, p)
        Outputs.
    backend : str
        ``"numba"`` or ``"numpy"``: the backend that ran.
    finite : bool
        False when the response overflows (some entry of ``X`` or ``Y`` is
        not finite; the caller names the variable).

    Raises
    ------
    DataError
        Bad shapes, a non-uniform ``t``, non-finite inputs.
    """
    t = np.ascontiguousarray(t, dtype=float)
    dt = step_of(t)
    N = t.size
    A = np.array(A, dtype=float)
    n = A.shape[0] if A.ndim == 2 else -1
    if A.shape != (n, n):
        raise DataError(f"A must be square, got shape {A.shape}")
    U = np.asarray(u, dtype=float)
    single = U.ndim <= 2
    U3 = U.reshape(1, -1, 1) if U.ndim == 1 else (U[None] if single else U)
    if U3.ndim != 3 or U3.shape[1] != N:
        raise DataError(f"u must have {N} samples (one per time), got shape {np.shape(u)}")
    U3 = np.ascontiguousarray(U3)
    nb, _, m_all = U3.shape
    cols = np.arange(m_all, dtype=np.int64) if cols is None else np.array(cols, dtype=np.int64).reshape(-1)
    if cols.size and not (0 <= cols.min() and cols.max() < m_all):
        raise DataError(f"cols must index the {m_all} columns of u, got {cols.tolist()}")
    B = _matrix(B, (n, m_all), "B")
    Ci = np.zeros((0, n)) if Ci is None else _matrix(Ci, (np.size(Ci) // max(n, 1), n), "Ci")
    n_int = Ci.shape[0]
    Di = np.zeros((n_int, m_all)) if Di is None else _matrix(Di, (n_int, m_all), "Di")
    C = np.zeros((0, n)) if C is None else _matrix(C, (np.size(C) // max(n, 1), n), "C")
    p = C.shape[0]
    D = np.zeros((p, m_all)) if D is None else _matrix(D, (p, m_all), "D")
    iof = np.full(p, -1, dtype=np.int64) if iof is None else np.array(iof, dtype=np.int64).reshape(p)
    if iof.size and iof.max() >= n_int:
        raise DataError(f"iof must name one of the {n_int} integrated outputs or -1, got {iof.tolist()}")
    X0 = _initial(x0, nb, n)
    X, Y, used, finite = run_prepared(A, B, output_spec(C, D, Ci, Di, iof), n_int, True, cols, U3, X0, t, dt,
                                      backend)
    return (X[0], Y[0], used, finite) if single else (X, Y, used, finite)


# ---------------------------------------------------------------------------
# the matrix-level API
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
    Ad = np.asarray(Ad, dtype=float)
    n = Ad.shape[0]
    Bd = np.asarray(Bd, dtype=float).reshape(n, -1)
    m = Bd.shape[1]
    U = np.asarray(u, dtype=float)
    if U.ndim == 1:
        if m != 1:
            raise DataError(f"u must have shape (N, {m}) for a model with {m} inputs, got {U.shape}")
        U = U[:, None]
    single = U.ndim == 2
    U3 = U[None] if single else U
    if U3.ndim != 3 or U3.shape[2] != m:
        raise DataError(f"u must have shape (N, {m}) or (batch, N, {m}), got {np.shape(u)}")
    nb, N, _ = U3.shape
    if N < 1:
        raise DataError("u must have at least one sample")
    U3 = np.ascontiguousarray(U3)
    X0 = _initial(x0, nb, n)
    if C is None and D is None:
        Cm = np.zeros((0, n))
    else:
        Cm = np.eye(n) if C is None else _matrix(C, (np.size(C) // max(n, 1), n), "C")
    p = Cm.shape[0]
    Dm = np.zeros((p, m)) if D is None else _matrix(D, (p, m), "D")
    spec = output_spec(Cm, Dm, np.zeros((0, n)), np.zeros((0, m)), np.full(p, -1))
    X, Y, _, _ = run_prepared(np.array(Ad), np.array(Bd), spec, 0, False, np.arange(m, dtype=np.int64), U3, X0,
                              np.zeros(0), 1.0, backend)
    out = X if p == 0 else Y
    return out[0] if single else out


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
    t = np.asarray(t, dtype=float)
    N = t.size
    U = np.asarray(u, dtype=float)
    n_u = U.shape[1] if U.ndim == 3 else (U.shape[0] if U.ndim in (1, 2) else -1)
    if n_u != N:
        raise DataError(f"u must have {N} samples (one per time), got shape {U.shape}")
    A = np.asarray(A, dtype=float)
    n = A.shape[0]
    m = np.asarray(B).size // max(n, 1)
    if U.ndim == 1:
        U = U[:, None]
    if U.shape[-1] != m:
        raise DataError(f"u must have shape (N, {m}) or (batch, N, {m}), got {np.shape(u)}")
    if C is None and D is not None:
        C = np.eye(n)
    X, Y, _, _ = zoh_response(A, B, U, t, x0, C=C, D=D, backend=backend)
    return X if C is None else Y
