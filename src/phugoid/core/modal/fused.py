"""Eigenvalues and mode codes of a stack of 4x4 models in one pass (:func:`modes4`).

Plain functions on numpy arrays (one leading index per flight condition), used
by :mod:`phugoid.envelope.sweep` to analyse a whole flight envelope at once.
With the numba backend one compiled loop takes each matrix through the
Bairstow eigenvalue kernel of :mod:`phugoid.core.modal.eigenvalues`, the
naming rules of :mod:`phugoid.core.modal.naming` (the codes are written as
their integer values) and, where the naming needs them, the eigenvectors from
the adjugate of A - lambda I; with numpy, :func:`eigvals4` then
:func:`classify_longitudinal` / :func:`classify_lateral`.

Notes
-----
Since (A - lambda I) adj(A - lambda I) = det(A - lambda I) I = 0, every
column of the adjugate is a right eigenvector for lambda or zero; for a simple
eigenvalue the adjugate has rank one, and the column of largest norm is taken.
"""
from __future__ import annotations

import math

import numpy as np
from phugoid.core.modal.eigenvalues import (NUMBA_MIN_POINTS, _eig_one, eigvals4, numba_available,
                                            numba_compile)
from phugoid.core.modal.naming import APERIODIC, classify_lateral, classify_longitudinal
from phugoid.errors import DataError

__all__ = ["modes4"]

_MODES_KERNEL = None


def _det3(a00, a01, a02, a10, a11, a12, a20, a21, a22):  # pragma: no cover - compiled by numba
    return a00 * (a11 * a22 - a12 * a21) - a01 * (a10 * a22 - a12 * a20) + a02 * (a10 * a21 - a11 * a20)


def _null_vector(A, k, lam, vec, M, cand, rows, cols):  # pragma: no cover - compiled by numba
    """vec <- the largest column of adj(A[k] - lam I): a right eigenvector for lam (others: work arrays)."""
    for i in range(4):
        for j in range(4):
            M[i, j] = A[k, i, j]
        M[i, i] -= lam
    best = -1.0
    for j in range(4):
        n = 0
        for r in range(4):
            if r != j:
                rows[n] = r
                n += 1
        norm = 0.0
        for i in range(4):
            n = 0
            for c in range(4):
                if c != i:
                    cols[n] = c
                    n += 1
            d = _det3(M[rows[0], cols[0]], M[rows[0], cols[1]], M[rows[0], cols[2]],
                      M[rows[1], cols[0]], M[rows[1], cols[1]], M[rows[1], cols[2]],
                      M[rows[2], cols[0]], M[rows[2], cols[1]], M[rows[2], cols[2]])
            if (i + j) % 2 == 1:
                d = -d
            cand[i] = d
            norm += d.real * d.real + d.imag * d.imag
        if norm > best:
            best = norm
            for i in range(4):
                vec[i] = cand[i]


def _modes_kernel_py(A, V, axis, lam, codes, ok):  # pragma: no cover - compiled by numba
    """Eigenvalues (Bairstow) and mode codes of each 4x4 matrix; axis 0 longitudinal, 1 lateral."""
    N = A.shape[0]
    one = np.empty(1, dtype=np.bool_)
    row = np.empty((1, 4), dtype=np.complex128)
    vec = np.empty(4, dtype=np.complex128)
    vec2 = np.empty(4, dtype=np.complex128)
    M = np.empty((4, 4))
    T = np.empty((4, 4))
    coef = np.empty(4)
    Mc = np.empty((4, 4), dtype=np.complex128)
    cand = np.empty(4, dtype=np.complex128)
    rows = np.empty(3, dtype=np.int64)
    cols = np.empty(3, dtype=np.int64)
    for k in range(N):
        _eig_one(A, k, row, one, M, T, coef)
        ok[k] = one[0]
        if not one[0]:
            continue
        scale = 1.0
        for i in range(4):
            lam[k, i] = row[0, i]
            m = abs(row[0, i])
            if m > scale:
                scale = m
        tol = 1e-9 * scale
        npair = 0
        iu0 = -1
        iu1 = -1
        for i in range(4):
            z = row[0, i]
            if abs(z.imag) > tol and z.imag > 0:
                npair += 1
                if iu0 < 0:
                    iu0 = i
                else:
                    iu1 = i
        if axis == 0:
            if npair == 2:
                hi = max(abs(row[0, iu0]), abs(row[0, iu1]))
                for i in range(4):
                    codes[k, i] = 0 if abs(row[0, i]) >= hi else 1
            elif npair == 0:
                for i in range(4):
                    codes[k, i] = 4
            else:
                z = row[0, iu0]
                _null_vector(A, k, z, vec, Mc, cand, rows, cols)
                au = abs(vec[0])
                aw = abs(vec[1])
                v0 = V[k]
                if math.isfinite(v0) and v0 > 0:
                    is_ph = (au > aw) if aw > 0 else True
                else:
                    is_ph = True
                    for i in range(4):
                        if abs(row[0, i].imag) <= tol and not (abs(row[0, i]) > abs(z)):
                            is_ph = False
                for i in range(4):
                    if abs(row[0, i].imag) > tol:
                        codes[k, i] = 1 if is_ph else 0
                    else:
                        codes[k, i] = 3 if is_ph else 2
        else:
            if npair <= 1:
                hi = -1.0
                lo = np.inf
                ihi = -1
                ilo = -1
                nreal = 0
                for i in range(4):
                    if abs(row[0, i].imag) <= tol:
                        nreal += 1
                        m = abs(row[0, i])
                        if m > hi:
                            hi = m
                            ihi = i
                        if m <= lo:
                            lo = m
                            ilo = i
                for i in range(4):
                    if abs(row[0, i].imag) > tol:
                        codes[k, i] = 6
                    elif i == ihi:
                        codes[k, i] = 7
                    elif i == ilo and nreal >= 2:
                        codes[k, i] = 8
                    else:
                        codes[k, i] = 11 if npair == 1 else 10
            else:
                v0 = V[k]
                _null_vector(A, k, row[0, iu0], vec, Mc, cand, rows, cols)
                _null_vector(A, k, row[0, iu1], vec2, Mc, cand, rows, cols)
                c0 = (abs(vec[0]) / v0) / max(max(abs(vec[1]), abs(vec[2])), 1e-300)
                c1 = (abs(vec2[0]) / v0) / max(max(abs(vec2[1]), abs(vec2[2])), 1e-300)
                dr = row[0, iu0] if c0 >= c1 else row[0, iu1]
                for i in range(4):
                    z = row[0, i]
                    if abs(z.imag) <= tol:
                        codes[k, i] = 11
                    elif z == dr or z == dr.conjugate():
                        codes[k, i] = 6
                    else:
                        codes[k, i] = 9


def _numba_modes_kernel():
    global _MODES_KERNEL
    if _MODES_KERNEL is None:
        # compile the helpers first so the kernel calls compiled code
        _MODES_KERNEL = numba_compile(_modes_kernel_py, helpers=("_eig_one", "_det3", "_null_vector"))
    return _MODES_KERNEL


def modes4(A, V0, *, axis: str, backend: str = "auto"):
    """Eigenvalues and mode codes of a stack of 4x4 models in one pass.

    Parameters
    ----------
    A : array_like, shape (N, 4, 4)
        Stability-axis matrices, states (u, w, q, theta) for
        ``axis="longitudinal"`` and (v, p, r, phi) for ``"lateral"`` [SI].
    V0 : array_like, shape (N,)
        Airspeed [m/s].
    axis : {"longitudinal", "lateral"}
    backend : {"auto", "numba", "numpy"}
        ``"numba"``: one compiled loop (eigenvalues by Bairstow, naming, and
        the eigenvectors the naming needs from the adjugate of A - lambda I);
        ``"numpy"``: :func:`eigvals4` then :func:`classify_longitudinal` /
        :func:`classify_lateral` (LAPACK eigenvectors); ``"auto"`` as in
        :func:`eigvals4`.

    Returns
    -------
    lam : ndarray of complex, shape (N, 4)
        Eigenvalues [1/s].
    codes : ndarray of int8, shape (N, 4)
        Mode codes (:data:`CODE_NAMES`).
    """

    if axis not in ("longitudinal", "lateral"):
        raise DataError(f"axis must be 'longitudinal' or 'lateral', got {axis!r}")
    A = np.ascontiguousarray(A, dtype=float)
    if A.ndim != 3 or A.shape[1:] != (4, 4):
        raise DataError(f"modes4 needs matrices of shape (N, 4, 4), got {A.shape}")
    V = np.ascontiguousarray(np.broadcast_to(np.asarray(V0, dtype=float), (A.shape[0],)))
    use_numba = backend == "numba" or (backend == "auto" and A.shape[0] >= NUMBA_MIN_POINTS
                                       and numba_available())
    classify = classify_longitudinal if axis == "longitudinal" else classify_lateral
    if backend not in ("auto", "numba", "numpy"):
        raise DataError(f"unknown eigenvalue backend {backend!r}; expected 'auto', 'numba' or 'numpy'")
    if use_numba and A.shape[0]:
        try:
            kern = _numba_modes_kernel()
        except ImportError as exc:
            if backend == "numba":
                raise DataError("backend 'numba' needs numba: pip install 'phugoid[fast]'") from exc
            kern = None
        if kern is not None:
            lam = np.zeros((A.shape[0], 4), dtype=complex)
            codes = np.zeros((A.shape[0], 4), dtype=np.int8)
            ok = np.zeros(A.shape[0], dtype=np.bool_)
            kern(A, V, 0 if axis == "longitudinal" else 1, lam, codes, ok)
            bad = np.flatnonzero(~ok)
            if bad.size:
                fin = np.isfinite(A[bad]).all(axis=(1, 2))
                good = bad[fin]
                if good.size:
                    lam[good] = np.linalg.eigvals(A[good])
                    codes[good] = classify(A[good], lam[good], V[good])
                lam[bad[~fin]] = np.nan
                codes[bad[~fin]] = APERIODIC
            return lam, codes
    lam = eigvals4(A, backend="numpy")
    return lam, classify(A, lam, V)
