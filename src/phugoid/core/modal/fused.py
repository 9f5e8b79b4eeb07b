"""Eigenvalues and mode codes of a stack of 4x4 models in one pass (:func:`modes4`).

Plain functions on numpy arrays (one leading index per flight condition), used
by :mod:`phugoid.envelope.sweep` to analyse a whole flight envelope at once.
Which path runs (``backend``):

``"auto"`` (the default)
    Fewer than :data:`~phugoid.core.modal.eigenvalues.POLY_MIN_POINTS`
    matrices: matrix by matrix in Python floats, the algorithms of
    ``"poly"`` transcribed to scalars (:mod:`phugoid.core.modal.scalar`) and
    the naming rules of :func:`~phugoid.core.modal.naming.classify_one`, so
    no array overhead; LAPACK (:func:`numpy.linalg.eig`) for a matrix the
    polynomial route does not vouch for.  More: ``"poly"``.
``"poly"``
    Vectorised numpy in chunks of :data:`~phugoid.core.modal.eigenvalues.POLY_CHUNK`
    matrices: eigenvalues by :mod:`phugoid.core.modal.poly` (characteristic
    polynomial and Bairstow, LAPACK for the matrices it does not trust), then
    the same classifiers with the eigenvectors they need from the adjugate of
    A - lambda I (:mod:`phugoid.core.modal.adjugate`; LAPACK's for the
    matrices whose eigenvalues came from LAPACK), in the layout (4, n)
    (:func:`modes_of`, which the sweep calls directly on each chunk's matrix
    entries).  No compiled code, so no numba import, compile or cache load.
``"numpy"``
    :func:`eigvals4` by LAPACK, then the classifiers with LAPACK eigenvectors.
``"compiled"`` (and ``"auto"`` whenever it is built)
    The C loop of :mod:`phugoid.core.modal.compiled` (``_cmodes.c``, built by ``pip install``
    where a C compiler is present): the algorithm of ``"poly"`` matrix by matrix, its
    characteristic polynomial by principal minors with their rounding bounds, the same initial
    factor, Bairstow steps and trust test (LAPACK for a matrix it cannot vouch for), and the
    naming rules as integer codes; no import or JIT cost (about a millisecond to load).
``"numba"``
    One compiled loop takes each matrix through the Bairstow eigenvalue kernel
    of :mod:`phugoid.core.modal.eigenvalues`, the naming rules of
    :mod:`phugoid.core.modal.naming` (the codes are written as their integer
    values) and, where the naming needs them, the eigenvectors from the
    adjugate of A - lambda I.

Every path gives the same mode codes, and eigenvalues equal to LAPACK's to
about 1e-13 of the largest, 1e-15 on aircraft matrices (``tests/test_speed_sweep.py``,
``tests/test_sweep.py``).

Notes
-----
Since (A - lambda I) adj(A - lambda I) = det(A - lambda I) I = 0, every
column of the adjugate is a right eigenvector for lambda or zero; for a simple
eigenvalue the adjugate has rank one, and the column of largest norm is taken.
"""
from __future__ import annotations

import math

import numpy as np
from phugoid.core.modal import compiled, poly
from phugoid.core.modal.adjugate import adjugate_vectors
from phugoid.core.modal.expand import pattern_of
from phugoid.core.modal.eigenvalues import POLY_CHUNK, POLY_MIN_POINTS, _eig_one, eigvals4, numba_compile
from phugoid.core.modal.scalar import adjugate_vector_one, eig_one
from phugoid.core.modal.naming import (APERIODIC, classify_lateral, classify_longitudinal, classify_one,
                                       codes_lateral, codes_longitudinal, lapack_vector)
from phugoid.errors import DataError

__all__ = ["modes4", "modes_of", "modes_one"]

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


def _modes_numba(A, V, axis, classify):
    kern = _numba_modes_kernel()
    lam = np.zeros((A.shape[0], 4), dtype=complex)
    codes = np.zeros((A.shape[0], 4), dtype=np.int8)
    ok = np.zeros(A.shape[0], dtype=np.bool_)
    kern(A, V, 0 if axis == "longitudinal" else 1, lam, codes, ok)
    return _lapack_rest(A, V, lam, codes, ok, classify)


def _modes_compiled(A, V, axis, classify):
    """The C loop of :mod:`phugoid.core.modal.compiled` (the numba kernel's arithmetic), LAPACK for the rest."""
    lam, codes, ok = compiled.modes_compiled(A, V, axis)
    return _lapack_rest(A, V, lam, codes, ok, classify)


def _lapack_rest(A, V, lam, codes, ok, classify):
    """LAPACK eigenvalues and the classifiers for the matrices a compiled loop left (``~ok``)."""
    if ok.all():
        return lam, codes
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


def _modes_scalar(A, V, axis):
    """Matrix by matrix in Python floats (:func:`modes_one`)."""
    lam, codes = [], []
    for a, V0 in zip(A.reshape(A.shape[0], 16).tolist(), V.tolist()):
        w, c = modes_one(a, V0, axis)
        lam.append(w)
        codes.append(c)
    return np.array(lam, dtype=complex), np.array(codes, dtype=np.int8)


def _modes_poly(A, V, axis, chunk=POLY_CHUNK):
    N = A.shape[0]
    lam = np.empty((N, 4), dtype=complex)
    codes = np.empty((N, 4), dtype=np.int8)
    for s0 in range(0, N, chunk):
        sl = slice(s0, min(N, s0 + chunk))
        x, y, c = modes_of(poly.stack_entries(A[sl]), sl.stop - s0, V[sl], axis)
        lam.real[sl] = x.T
        lam.imag[sl] = y.T
        codes[sl] = c.T
    return lam, codes


def modes_of(ents, n, V, axis):
    """Eigenvalues and mode codes of n matrices given as entries, by the ``"poly"`` path.

    Parameters
    ----------
    ents : list of 16
        Matrix entries, position 4 i + j = entry (i, j): None (zero in every
        matrix), a float (the same in every matrix) or an array (n,)
        (:func:`phugoid.core.modal.poly.sparse_entries`) [SI].
    n : int
        Number of matrices.
    V : array_like, shape (n,) or scalar
        Airspeed [m/s].
    axis : {"longitudinal", "lateral"}

    Returns
    -------
    x, y : ndarray, shape (4, n)
        Real and imaginary parts of the eigenvalues [1/s].
    codes : ndarray of int8, shape (4, n)
        Non-finite matrices: ``nan`` eigenvalues, code ``APERIODIC``.
    """
    pattern = pattern_of(ents)
    V = np.broadcast_to(np.asarray(V, dtype=float), (n,))
    x, y, lapack = poly.roots_of(ents, n, pattern)
    rules = codes_longitudinal if axis == "longitudinal" else codes_lateral
    need = (0, 1) if axis == "longitudinal" else (0, 1, 2)             # the components the rules read
    trusted = None
    if lapack.size:
        trusted = np.ones(n, dtype=bool)
        trusted[lapack] = False

    def vectors(cols, lam_cols):
        if trusted is None or trusted[cols].all():
            return adjugate_vectors(ents, lam_cols, need, cols, pattern)
        out = np.empty((cols.size, 4), dtype=complex)
        t = trusted[cols]
        out[t] = adjugate_vectors(ents, lam_cols[t], need, cols[t], pattern)
        A = poly.matrices(ents, n, cols[~t])
        w, vecs = np.linalg.eig(A)
        j = np.argmin(np.abs(w - lam_cols[~t][:, None]), axis=-1)
        out[~t] = vecs[np.arange(A.shape[0]), :, j]
        return out

    if lapack.size and not np.isfinite(x[:, lapack]).all():
        fin = np.flatnonzero(np.isfinite(x).all(axis=0))
        codes = np.full((4, n), APERIODIC, dtype=np.int8)
        codes[:, fin] = rules(x[:, fin], y[:, fin], V[fin], lambda c, l: vectors(fin[c], l))
        return x, y, codes
    return x, y, rules(x, y, V, vectors)


def modes_one(a, V0, axis):
    """Eigenvalues and codes of one matrix (16 floats, row by row) in Python floats; LAPACK if needed.

    Returns
    -------
    lam : list of 4 complex
    codes : list of 4 int
    """
    if not all(map(math.isfinite, a)):
        return [complex(math.nan, math.nan)] * 4, [APERIODIC] * 4
    need = (0, 1) if axis == "longitudinal" else (0, 1, 2)             # the components the rules read
    w = eig_one(a)
    if w is None:
        ww, vv = np.linalg.eig(np.array(a).reshape(4, 4))
        w = [complex(z) for z in ww.tolist()]
        vector = lapack_vector(w, vv.tolist())
    else:
        def vector(k):
            return adjugate_vector_one(a, w[k], need)
    return w, classify_one(w, vector, V0, axis)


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
    backend : {"auto", "poly", "numpy", "numba", "compiled"}
        See the module docstring: ``"auto"`` is the C kernel when it is built, else LAPACK below
        :data:`~phugoid.core.modal.eigenvalues.POLY_MIN_POINTS` matrices and
        ``"poly"`` (vectorised numpy) from there; ``"numba"`` one compiled
        loop; ``"numpy"`` LAPACK values and vectors.

    Returns
    -------
    lam : ndarray of complex, shape (N, 4)
        Eigenvalues [1/s]; each conjugate pair exactly conjugate, a real root
        exactly real.  With ``"auto"``, ``"poly"`` and ``"numba"`` a matrix
        with a non-finite entry gets ``nan`` eigenvalues (code ``APERIODIC``);
        ``"numpy"`` passes it to LAPACK, which refuses it.
    codes : ndarray of int8, shape (N, 4)
        Mode codes (:data:`CODE_NAMES`).
    """

    if axis not in ("longitudinal", "lateral"):
        raise DataError(f"axis must be 'longitudinal' or 'lateral', got {axis!r}")
    if backend not in ("auto", "poly", "numba", "numpy", "compiled"):
        raise DataError(f"unknown eigenvalue backend {backend!r}; expected 'auto', 'poly', 'numba', 'numpy' "
                        "or 'compiled'")
    A = np.ascontiguousarray(A, dtype=float)
    if A.ndim != 3 or A.shape[1:] != (4, 4):
        raise DataError(f"modes4 needs matrices of shape (N, 4, 4), got {A.shape}")
    N = A.shape[0]
    V = np.asarray(V0, dtype=float)
    if V.shape != (N,):
        V = np.ascontiguousarray(np.broadcast_to(V, (N,)))
    classify = classify_longitudinal if axis == "longitudinal" else classify_lateral
    if N == 0:
        return np.zeros((0, 4), dtype=complex), np.zeros((0, 4), dtype=np.int8)
    if backend == "numba":
        try:
            return _modes_numba(A, V, axis, classify)
        except ImportError as exc:
            raise DataError("backend 'numba' needs numba: pip install 'phugoid[fast]'") from exc
    if backend == "compiled" or (backend == "auto" and compiled.available()):
        try:
            return _modes_compiled(A, V, axis, classify)
        except ImportError as exc:
            raise DataError("backend 'compiled' needs the C kernel built at install: reinstall phugoid "
                            "with a C compiler present (pip install -e . builds it)") from exc
    if backend == "numpy":
        lam = eigvals4(A, backend="numpy")
        return lam, classify(A, lam, V)
    if backend == "auto" and N < POLY_MIN_POINTS:
        return _modes_scalar(A, V, axis)
    return _modes_poly(A, V, axis)
