"""Eigenvalues of a stack of 4x4 state matrices: LAPACK, vectorised numpy, or a compiled Bairstow kernel.

Plain functions on numpy arrays (one leading index per flight condition).
:func:`eigvals4` returns the four eigenvalues of each matrix of a stack
``(N, 4, 4)``.  Backends:

``"numpy"``
    :func:`numpy.linalg.eigvals` on the stack (LAPACK ``dgeev``), about
    2-3 us per matrix.
``"poly"``
    Vectorised numpy (:mod:`phugoid.core.modal.poly`): the characteristic
    polynomial by principal minors and Bairstow's iteration for a real
    quadratic factor, all matrices of a chunk of :data:`POLY_CHUNK` at once,
    about 0.3 us per longitudinal state matrix and 0.7 us per lateral one
    (more iterations); a matrix whose roots it cannot vouch
    for (rounding estimate above 1e-11 or iteration error above 1e-13 of the
    largest root: clustered or repeated roots, nearly defective matrices, no
    convergence) goes to LAPACK.  No compiled code.
``"numba"``
    A compiled loop: the characteristic polynomial by the Faddeev-LeVerrier
    recursion (:func:`charpoly4`), then Bairstow's method for a real
    quadratic factor, started from the classical approximate factorisation of
    the quartic into its slow and fast pairs; about 0.2-0.4 us per matrix,
    after numba's import (0.15-0.3 s, about 50 MiB) and the load of the
    kernel from numba's on-disk cache.  Matrices for which the iteration does
    not converge are handed to LAPACK.
``"auto"``
    ``"numpy"`` below :data:`POLY_MIN_POINTS` matrices (one LAPACK call is
    then cheaper than the fixed cost of the vectorised steps), ``"poly"``
    from there.  numba is never imported.

With ``"poly"`` and ``"numba"`` a real quadratic factor gives either an
exactly conjugate pair or two exactly real roots, as LAPACK does, so the
pair/real split of :func:`phugoid.linear.modes.find_modes` carries over;
relative agreement with LAPACK is about 1e-14 on the aircraft matrices of the
built-in library (``tests/test_speed_sweep.py``, ``tests/test_sweep.py``).

The single-matrix kernel ``_eig_one`` is shared with the one-pass
eigenvalue-and-naming kernel of :mod:`phugoid.core.modal.fused`.

Notes
-----
Faddeev-LeVerrier: M_1 = A, c_{n-1} = -tr A; M_k = A (M_{k-1} + c_{n-k+1} I),
c_{n-k} = -tr(M_k)/k (Gantmacher, *The Theory of Matrices*, vol. 1, ch. IV
sec. 5).  Bairstow's iteration for a factor x^2 + u x + v of a polynomial,
with the quotient b and its quotient f (Press et al., *Numerical Recipes*,
3rd ed., sec. 9.5.6; the update in the form given by Wikipedia, "Bairstow's
method").  Initial factor: the slow pair of the approximate factorisation
s^4 + a3 s^3 + a2 s^2 + a1 s + a0 ~ (s^2 + a3 s + a2)(s^2 + (a1 a2 - a0 a3)/a2^2 s + a0/a2)
(Etkin & Reid, *Dynamics of Flight*, 3rd ed., sec. 6.2; McRuer, Ashkenas &
Graham, *Aircraft Dynamics and Automatic Control*, 1973, sec. 7.2).
"""
from __future__ import annotations

import math
import sys

import numpy as np
from phugoid.core.modal import poly
from phugoid.errors import DataError

__all__ = ["eigvals4", "charpoly4", "POLY_MIN_POINTS", "POLY_CHUNK", "numba_available", "numba_compile"]

#: Stacks at least this large use the vectorised ``"poly"`` path with ``backend="auto"`` (smaller: LAPACK
#: in :func:`eigvals4`, the scalar path in :func:`phugoid.core.modal.fused.modes4`).
POLY_MIN_POINTS = 16
#: Matrices per vectorised pass of the ``"poly"`` path (bounds its work arrays to a few MiB).
POLY_CHUNK = 4096

_KERNEL = None
_COMPILED = {}


def numba_available() -> bool:
    """True when numba can be imported (without importing it if not yet loaded)."""
    if "numba" in sys.modules:
        return True
    import importlib.util

    return importlib.util.find_spec("numba") is not None


def numba_compile(fn, helpers=()):
    """Compile ``fn`` with numba (``njit``, cached on disk), after the helpers it calls.

    Parameters
    ----------
    fn : function
        Pure-Python kernel.
    helpers : sequence of str
        Names of the functions ``fn`` calls as globals of its module; each is
        compiled once per process (kernels of different modules that share a
        helper share its compiled version) and put in ``fn``'s globals.

    Raises
    ------
    ImportError
        numba is not installed.
    """
    g = fn.__globals__
    for name in helpers:
        py = getattr(g[name], "py_func", g[name])
        if py not in _COMPILED:
            _COMPILED[py] = _njit_cached(py)
        g[name] = _COMPILED[py]
    return _njit_cached(fn)


def _njit_cached(fn):
    """``numba.njit(cache=True, nogil=True)(fn)``, uncached where no cache directory is writable.

    numba keeps the compiled code in ``NUMBA_CACHE_DIR`` when that is set, else
    in ``__pycache__`` next to the source or, when that is read-only, in the
    user's cache directory; where none can be written it refuses
    ``cache=True`` with a ``RuntimeError`` ("no locator available").  Then the
    function is compiled in memory, once per process, with the same result.

    Raises
    ------
    ImportError
        numba is not installed.
    """
    import numba

    try:
        return numba.njit(cache=True, nogil=True)(fn)
    except RuntimeError:
        return numba.njit(nogil=True)(fn)



# ---------------------------------------------------------------------------
# characteristic polynomial
# ---------------------------------------------------------------------------
def charpoly4(A) -> np.ndarray:
    """Coefficients (a3, a2, a1, a0) of det(sI - A) = s^4 + a3 s^3 + a2 s^2 + a1 s + a0.

    Parameters
    ----------
    A : array_like, shape (..., 4, 4)
        State matrices [1/s in consistent units].

    Returns
    -------
    ndarray, shape (..., 4)

    Notes
    -----
    Faddeev-LeVerrier recursion (see the module Notes).
    """
    A = np.asarray(A, dtype=float)
    eye = np.eye(4)
    M = A
    coef = []
    c = -np.trace(M, axis1=-2, axis2=-1)
    coef.append(c)
    for k in range(2, 5):
        M = A @ (M + c[..., None, None] * eye)
        c = -np.trace(M, axis1=-2, axis2=-1) / k
        coef.append(c)
    return np.stack(coef, axis=-1)


# ---------------------------------------------------------------------------
# compiled kernel (pure Python source, compiled by numba on first use)
# ---------------------------------------------------------------------------
def _eig_one(A, k, out, ok, M, T, coef):  # pragma: no cover - compiled by numba
    """Eigenvalues of A[k] into out[0, :]; ok[0] False when Bairstow fails (M, T, coef: work arrays)."""
    if True:
        # Faddeev-LeVerrier
        for i in range(4):
            for j in range(4):
                M[i, j] = A[k, i, j]
        c = -(M[0, 0] + M[1, 1] + M[2, 2] + M[3, 3])
        coef[0] = c
        for step in range(1, 4):
            for i in range(4):
                M[i, i] += c
            tr = 0.0
            for i in range(4):
                for j in range(4):
                    s = 0.0
                    for m in range(4):
                        s += A[k, i, m] * M[m, j]
                    T[i, j] = s
            for i in range(4):
                tr += T[i, i]
                for j in range(4):
                    M[i, j] = T[i, j]
            c = -tr / (step + 1)
            coef[step] = c
        a3, a2, a1, a0 = coef[0], coef[1], coef[2], coef[3]
        if not (math.isfinite(a3) and math.isfinite(a2) and math.isfinite(a1) and math.isfinite(a0)):
            ok[0] = False
            return
        # initial slow factor x^2 + u x + v
        if a2 != 0.0:
            u = (a1 * a2 - a0 * a3) / (a2 * a2)
            v = a0 / a2
        else:
            u = 0.0
            v = 0.0
        conv = False
        extra = -1
        for it in range(80):
            b1 = a3 - u
            b0 = a2 - u * b1 - v
            cc = a1 - u * b0 - v * b1
            d = a0 - v * b0
            g = b1 - u
            h = b0 - v
            det = v * g * g + h * (h - u * g)
            if det == 0.0 or not math.isfinite(det):
                if cc == 0.0 and d == 0.0:
                    conv = True
                break
            du = (-h * cc + g * d) / det
            dv = (-g * v * cc + (g * u - h) * d) / det
            u -= du
            v -= dv
            if extra >= 0:
                extra += 1
                if extra >= 2:
                    conv = True
                    break
            elif abs(du) + abs(dv) <= 1e-11 * (abs(u) + abs(v)) or (du == 0.0 and dv == 0.0):
                extra = 0
        if not (conv and math.isfinite(u) and math.isfinite(v)):
            ok[0] = False
            return
        p = a3 - u
        q = a2 - u * p - v
        ok[0] = True
        for slot in range(2):
            P = u if slot == 0 else p
            Q = v if slot == 0 else q
            j = 2 * slot
            disc = P * P - 4.0 * Q
            if disc >= 0.0:
                sq = math.sqrt(disc)
                r1 = -0.5 * (P + math.copysign(sq, P))
                r2 = Q / r1 if r1 != 0.0 else 0.0
                if abs(r1) < abs(r2):
                    r1, r2 = r2, r1
                out[0, j] = r1
                out[0, j + 1] = r2
            else:
                im = 0.5 * math.sqrt(-disc)
                out[0, j] = complex(-0.5 * P, im)
                out[0, j + 1] = complex(-0.5 * P, -im)


def _kernel_py(A, out, ok):  # pragma: no cover - compiled by numba
    N = A.shape[0]
    row = np.empty((1, 4), dtype=np.complex128)
    one = np.empty(1, dtype=np.bool_)
    M = np.empty((4, 4))
    T = np.empty((4, 4))
    coef = np.empty(4)
    for k in range(N):
        _eig_one(A, k, row, one, M, T, coef)
        ok[k] = one[0]
        if one[0]:
            for i in range(4):
                out[k, i] = row[0, i]


def _numba_kernel():
    global _KERNEL
    if _KERNEL is None:
        _KERNEL = numba_compile(_kernel_py, helpers=("_eig_one",))
    return _KERNEL


def eigvals4(A, *, backend: str = "auto") -> np.ndarray:
    """Eigenvalues of a stack of 4x4 real matrices.

    Parameters
    ----------
    A : array_like, shape (..., 4, 4)
        State matrices [1/s in consistent units].
    backend : {"auto", "poly", "numpy", "numba"}
        See the module docstring.

    Returns
    -------
    ndarray of complex, shape (..., 4)
        Eigenvalues [1/s].  With the ``"poly"`` and ``"numba"`` backends each
        conjugate pair is stored positive imaginary part first, a real root
        has an imaginary part of exactly 0, and a matrix with a non-finite
        entry gets ``nan`` eigenvalues (``"numpy"`` passes it to LAPACK, which
        refuses it).
    """

    A = np.asarray(A, dtype=float)
    if A.ndim < 2 or A.shape[-2:] != (4, 4):
        raise DataError(f"eigvals4 needs matrices of shape (..., 4, 4), got {A.shape}")
    if backend not in ("auto", "poly", "numba", "numpy"):
        raise DataError(f"unknown eigenvalue backend {backend!r}; expected 'auto', 'poly', 'numba' or 'numpy'")
    lead = A.shape[:-2]
    flat = A.reshape(-1, 4, 4)
    N = flat.shape[0]
    if N == 0:
        return np.zeros(lead + (4,), complex)
    if backend == "numpy" or (backend == "auto" and N < POLY_MIN_POINTS):
        return np.linalg.eigvals(A)
    if backend == "numba":
        try:
            kern = _numba_kernel()
        except ImportError as exc:
            raise DataError("backend 'numba' needs numba: pip install 'phugoid[fast]'") from exc
        flat = np.ascontiguousarray(flat)
        out = np.zeros((N, 4), dtype=complex)
        ok = np.zeros(N, dtype=np.bool_)
        kern(flat, out, ok)
        bad = ~ok
        if np.any(bad):
            good_rows = np.isfinite(flat[bad]).all(axis=(1, 2))
            idx = np.flatnonzero(bad)
            if np.any(good_rows):
                out[idx[good_rows]] = np.linalg.eigvals(flat[idx[good_rows]])
            out[idx[~good_rows]] = np.nan
        return out.reshape(lead + (4,))
    out = np.empty((N, 4), dtype=complex)
    for s0 in range(0, N, POLY_CHUNK):
        sl = slice(s0, min(N, s0 + POLY_CHUNK))
        x, y, _ = poly.roots_of(poly.stack_entries(flat[sl]), sl.stop - s0)
        out.real[sl] = x.T
        out.imag[sl] = y.T
    return out.reshape(lead + (4,))
