"""The backends of :mod:`phugoid.core.lsim`: which one runs, and the calls into them.

``backend="numba"`` runs the compiled kernels of :mod:`phugoid.core.lsim_kernels`
(numba imported on the first call; the compiled code cached on disk,
``cache=True``, through :func:`phugoid.core.modal.eigenvalues.numba_compile`, which
compiles in memory where no cache directory is writable); ``backend="numpy"`` runs
:mod:`phugoid.core.lsim_numpy`; ``backend="auto"`` is numba when it is installed,
else numpy.  :func:`run_prepared` (a batch) and :func:`simulate_one` (one run from
its input arrays, the path of :func:`phugoid.linear.response.simulate_linear`) take
checked arrays and report the backend that ran.
"""
from __future__ import annotations

import importlib.util
import sys

import numpy as np

from phugoid.core import lsim_kernels as _kern
from phugoid.core import lsim_numpy as _np_backend
from phugoid.core.lsim_kernels import BAD_INPUT, BAD_RESPONSE, BAD_STEP, MAX_TUPLE_STATES, OK
from phugoid.core.modal.eigenvalues import numba_compile
from phugoid.errors import DataError

__all__ = ["numba_available", "resolve_backend", "run_prepared", "simulate_one", "output_spec", "NO_OUTPUTS",
           "BACKENDS"]

#: Accepted values of ``backend``.
BACKENDS = ("auto", "numba", "numpy")

_KERNEL = None
_NUMBA = None          # None: not yet asked; then whether numba can be imported
_ZEROS: dict = {}      # (n, m) -> the zero tuples that fix the kernel's numbers of states and inputs
_ENTRIES: dict = {}    # (na, m) -> compiled single-run entry
_SINGLE_INPUT: dict = {}   # na -> the same for m = 1


def numba_available() -> bool:
    """True when numba can be imported (asked once per process, without importing it)."""
    global _NUMBA
    if _NUMBA is None:
        try:
            _NUMBA = "numba" in sys.modules or importlib.util.find_spec("numba") is not None
        except (ImportError, ValueError):      # a blocked or broken numba
            _NUMBA = False
    return _NUMBA


def resolve_backend(backend: str) -> str:
    """The backend ``"auto"`` stands for: ``"numba"`` when numba is installed, else ``"numpy"``.

    Parameters
    ----------
    backend : {"auto", "numba", "numpy"}

    Raises
    ------
    DataError
        For any other value.
    """
    if backend == "auto":
        return "numba" if (_KERNEL is not None or numba_available()) else "numpy"
    if backend == "numba" or backend == "numpy":
        return backend
    raise DataError(f"backend must be 'auto', 'numba' or 'numpy', got {backend!r}")


def _numba_kernels():
    """The compiled :func:`phugoid.core.lsim_kernels.zoh_batch` (numba imported on the first call).

    The single-run entries (:func:`_entry`) are compiled per size on first use.
    """
    global _KERNEL, _NUMBA
    if _KERNEL is None:
        try:
            from numba.cpython.unsafe.tuple import tuple_setitem
        except ImportError as exc:
            _NUMBA = False
            raise DataError("backend 'numba' needs numba: pip install 'phugoid[fast]'") from exc
        _kern.tuple_setitem = tuple_setitem          # numba's intrinsic for the pure-Python stand-in
        _KERNEL = numba_compile(_kern.zoh_batch, _kern.KERNEL_HELPERS)
    return _KERNEL


def _entry(na: int, m: int):
    """The compiled :func:`phugoid.core.lsim_kernels.single_entry` for these sizes (made once per process;
    numba's on-disk cache keeps one per size)."""
    _numba_kernels()
    e = _ENTRIES[na, m] = numba_compile(_kern.single_entry(na, m), _kern.KERNEL_HELPERS + ("zoh_single",))
    if m == 1:
        _SINGLE_INPUT[na] = e
    return e


class _Zeros(dict):
    """n -> a read-only zero initial state of n values (made once per n)."""

    def __missing__(self, n):
        z = self[n] = np.zeros(n)
        z.setflags(write=False)
        return z


_ZERO_X = _Zeros()


def _use_numba(backend: str, n: int) -> bool:
    """Whether this call runs the compiled kernels (``backend="auto"`` falls back to numpy without numba)."""
    used = resolve_backend(backend)
    if used == "numpy" or n > MAX_TUPLE_STATES:
        return False
    if _KERNEL is None:
        try:
            _numba_kernels()
        except DataError:
            if backend == "numba":
                raise
            return False
    return True


def _zeros(n: int, m: int):
    """The zero tuples that fix the kernels' numbers of (augmented) states and inputs (made once per shape)."""
    zn = _ZEROS.get((n, m))
    if zn is None:
        zn = _ZEROS[n, m] = ((0.0,) * n, (0.0,) * (n * n), (0.0,) * m, (0.0,) * (n * m))
    return zn


def _status_error(status, U, cols):
    if status == BAD_STEP:
        raise DataError("t must be increasing with a constant step (zero-order hold needs a uniform grid)")
    if status == BAD_INPUT or (status == BAD_RESPONSE and not np.isfinite(U[..., cols]).all()):
        raise DataError("u must be finite (no NaN or inf)")
    return status != BAD_RESPONSE


def run_prepared(A, B, spec, n_int, discretize, cols, U, X0, t, dt, backend):
    """Run a backend on a checked batch; returns ``(X, Y, backend that ran, finite)``.

    The arrays are those of :func:`phugoid.core.lsim_kernels.zoh_batch`
    (float64 and int64, C-contiguous, shapes as it states), already checked;
    ``n_int`` is the number of integrated outputs in ``spec``.
    :func:`zoh_response` and :func:`zoh_simulate` check and call it.
    ``finite`` is False when the response overflows.

    Raises
    ------
    DataError
        ``t`` is not uniform, an input is not finite, or the backend is unknown
        or (``"numba"``) not installed.
    """
    nb, N = U.shape[0], U.shape[1]
    n = A.shape[0]
    p = int(spec[0])
    X = np.empty((nb, N, n))
    Y = np.empty((nb, N, p))
    if _use_numba(backend, n + n_int):
        used = "numba"
        if cols.size == 0:      # no inputs: one zero input (the kernel's tuples cannot be empty); adds exact zeros
            C, D, Ci, Di, iof = _np_backend._unpack(spec, n, B.shape[1])
            spec = output_spec(C, np.zeros((p, 1)), Ci, np.zeros((n_int, 1)), iof)
            B, cols, U = np.zeros((n, 1)), _COL0, np.zeros((nb, N, 1))
        status = _KERNEL(A, B, spec, discretize, cols, U, X0, t, dt, *_zeros(n + n_int, cols.size), X, Y)
    else:
        used = "numpy"
        status, _ = _np_backend.run_batch(A, B, spec, discretize, cols, U, X0, t, dt, X, Y)
    return X, Y, used, _status_error(status, U, cols)


def output_spec(C, D, Ci, Di, iof) -> np.ndarray:
    """The outputs of :func:`zoh_response` packed for :func:`simulate_one` (a read-only array).

    Parameters
    ----------
    C, D, Ci, Di, iof : ndarray
        As :func:`zoh_response` (shapes (p, n), (p, m_all), (n_int, n),
        (n_int, m_all), (p,)).

    Returns
    -------
    ndarray
        ``[p, n_int, C, D, Ci, Di, iof]`` flattened row by row.
    """
    spec = np.concatenate([[len(C), len(Ci)], np.ravel(C), np.ravel(D), np.ravel(Ci), np.ravel(Di),
                           np.asarray(iof, dtype=float)]).astype(float)
    spec.setflags(write=False)
    return spec


_COL0 = np.zeros(1, dtype=np.int64)
_COL0.setflags(write=False)

#: The packed spec of no outputs (see :func:`output_spec`).
NO_OUTPUTS = np.zeros(2)
NO_OUTPUTS.setflags(write=False)


def simulate_one(A, B, spec, n_int, cols, srcs, x0, t, backend):
    """One response from the input samples given: the work of :func:`phugoid.linear.response.simulate_linear`.

    Parameters
    ----------
    A, B : ndarray, shape (n, n), (n, m_all)
        The continuous model (float64).
    spec : ndarray
        The outputs, packed by :func:`output_spec` (:data:`NO_OUTPUTS` for none).
    n_int : int
        The number of integrated outputs in ``spec``.
    cols : ndarray of int64, shape (m,)
        The inputs given, in increasing order (columns of ``B``).
    srcs : tuple of ndarray, shape (N,)
        Their samples [input units], float64, one array per entry of ``cols``.
    x0 : ndarray, shape (n,), or None
        Initial state (zero when None).
    t : ndarray, shape (N,)
        Sample times [s], float64, checked here to be uniform.
    backend : {"auto", "numba", "numpy"}

    Returns
    -------
    t_out : ndarray, shape (N,)
        A copy of ``t``.
    U : ndarray, shape (N, m_all)
        The inputs (``srcs`` in the columns ``cols``, zero elsewhere).
    X, Y : ndarray, shape (N, n), (N, p)
        States and outputs.
    backend : str
        The backend that ran.
    finite : bool
        False when the response overflows.

    Raises
    ------
    DataError
        Fewer than two times, a non-uniform step, a non-finite input.
    """
    n = A.shape[0]
    m = len(srcs)
    if m == 1 and (backend == "auto" or backend == "numba"):
        entry = _SINGLE_INPUT.get(n + n_int)
        if entry is not None:                               # the common case, kept short
            status, t_out, U, X, Y = entry(A, B, spec, cols, srcs[0], _ZERO_X[n] if x0 is None else x0, t)
            return t_out, U, X, Y, "numba", status == OK or _status_error(status, U, cols)
    na = n + n_int
    if ((backend == "auto" or backend == "numba") and na <= MAX_TUPLE_STATES and B.shape[1]
            and (_KERNEL is not None or _use_numba(backend, na))):
        if m == 1:
            src = srcs[0]
        elif m == 0:        # no input given: a zero one (the kernel's tuples cannot be empty); adds exact zeros
            cols, src, m = _COL0, np.zeros(t.size), 1
        else:
            src = np.stack(srcs)
        entry = _ENTRIES.get((na, m)) or _entry(na, m)
        status, t_out, U, X, Y = entry(A, B, spec, cols, src, _ZERO_X[n] if x0 is None else x0, t)
        return t_out, U, X, Y, "numba", status == OK or _status_error(status, U, cols)
    resolve_backend(backend)
    status, t_out, U, X, Y, _ = _np_backend.run_single(A, B, spec, cols, srcs, x0, t)
    return t_out, U, X, Y, "numpy", status == OK or _status_error(status, U, cols)
