"""Batched eigenvalues of 4x4 state matrices and vectorised mode naming.

Plain functions on numpy arrays (one leading index per flight condition),
used by :mod:`phugoid.envelope.sweep` to analyse a whole flight envelope at once.

Eigenvalues
-----------
:func:`eigvals4` returns the four eigenvalues of each matrix of a stack
``(N, 4, 4)``.  Backends:

``"numpy"``
    :func:`numpy.linalg.eigvals` on the stack (LAPACK ``dgeev``), about
    2.3 us per matrix.
``"numba"``
    A compiled loop: the characteristic polynomial by the Faddeev-LeVerrier
    recursion, then Bairstow's method for a real quadratic factor, started
    from the classical approximate factorisation of the quartic into its
    slow and fast pairs; about 0.2-0.4 us per matrix.  A real quadratic
    factor gives either an exactly conjugate pair or two exactly real roots,
    as LAPACK does, so the pair/real split of :func:`phugoid.linear.modes.find_modes`
    carries over.  Matrices for which the iteration does not converge are
    handed to LAPACK.  Relative agreement with LAPACK is about 1e-13 on the
    aircraft matrices of the built-in library (``tests/test_sweep.py``).
``"auto"``
    numba when it is installed and the stack has at least
    :data:`NUMBA_MIN_POINTS` matrices (the compiled kernel is cached on disk;
    a small stack never pays numba's import and cache-load time), else numpy.

Mode naming
-----------
:func:`classify_longitudinal` and :func:`classify_lateral` give each
eigenvalue a mode code (:data:`CODE_NAMES`) with exactly the rules of
:func:`phugoid.linear.modes.find_modes` (the tests check them point by point), but
over the whole stack with array operations.  Only the cases that the
eigenvalues alone cannot settle (one longitudinal pair: phugoid or short
period? two lateral pairs: which is the dutch roll?) need eigenvectors, and
these are computed for those matrices only.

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
from phugoid.errors import DataError

__all__ = ["eigvals4", "charpoly4", "classify_longitudinal", "classify_lateral",
           "CODE_NAMES", "CODE_NOTES", "NUMBA_MIN_POINTS", "numba_available",
           "SHORT_PERIOD", "PHUGOID", "APERIODIC_PH", "APERIODIC_SP", "APERIODIC_BOTH",
           "OSCILLATORY", "DUTCH_ROLL", "ROLL", "SPIRAL", "ROLL_SPIRAL", "APERIODIC_DR",
           "APERIODIC"]

#: Stacks at least this large use numba with ``backend="auto"`` (when installed).
NUMBA_MIN_POINTS = 2000

#: Same tolerance as :data:`phugoid.linear.modes.OSCILLATORY_TOL`.
OSCILLATORY_TOL = 1e-9

# mode codes ----------------------------------------------------------------
SHORT_PERIOD, PHUGOID, APERIODIC_PH, APERIODIC_SP, APERIODIC_BOTH, OSCILLATORY = 0, 1, 2, 3, 4, 5
DUTCH_ROLL, ROLL, SPIRAL, ROLL_SPIRAL, APERIODIC_DR, APERIODIC = 6, 7, 8, 9, 10, 11

#: Mode name of each code, as :func:`phugoid.linear.modes.find_modes` names it.
CODE_NAMES = {
    SHORT_PERIOD: "short_period", PHUGOID: "phugoid", APERIODIC_PH: "aperiodic",
    APERIODIC_SP: "aperiodic", APERIODIC_BOTH: "aperiodic", OSCILLATORY: "oscillatory",
    DUTCH_ROLL: "dutch_roll", ROLL: "roll", SPIRAL: "spiral", ROLL_SPIRAL: "roll_spiral",
    APERIODIC_DR: "aperiodic", APERIODIC: "aperiodic",
}

#: The note :func:`phugoid.linear.modes.find_modes` gives a mode of each code.
CODE_NOTES = {
    APERIODIC_PH: "real root: the phugoid pair has split into real roots",
    APERIODIC_SP: "real root: the short_period pair has split into real roots",
    APERIODIC_BOTH: "real root: the short_period and phugoid pair has split into real roots",
    APERIODIC_DR: "real root: the dutch roll has split into real roots",
    APERIODIC: "real root",
    ROLL_SPIRAL: "coupled roll-spiral oscillation",
}

_KERNEL = None


def numba_available() -> bool:
    """True when numba can be imported (without importing it if not yet loaded)."""
    if "numba" in sys.modules:
        return True
    import importlib.util

    return importlib.util.find_spec("numba") is not None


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
        import numba

        jit = numba.njit(cache=True, nogil=True)
        g = _kernel_py.__globals__
        if not hasattr(g["_eig_one"], "py_func"):
            g["_eig_one"] = jit(g["_eig_one"])
        _KERNEL = jit(_kernel_py)
    return _KERNEL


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


_MODES_KERNEL = None


def _numba_modes_kernel():
    global _MODES_KERNEL
    if _MODES_KERNEL is None:
        import numba

        jit = numba.njit(cache=True, nogil=True)
        g = _modes_kernel_py.__globals__
        # compile the helpers first so the kernel calls compiled code
        for name in ("_eig_one", "_det3", "_null_vector"):
            if not hasattr(g[name], "py_func"):
                g[name] = jit(g[name])
        _MODES_KERNEL = jit(_modes_kernel_py)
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


def eigvals4(A, *, backend: str = "auto") -> np.ndarray:
    """Eigenvalues of a stack of 4x4 real matrices.

    Parameters
    ----------
    A : array_like, shape (..., 4, 4)
        State matrices [1/s in consistent units].
    backend : {"auto", "numba", "numpy"}
        See the module docstring.

    Returns
    -------
    ndarray of complex, shape (..., 4)
        Eigenvalues [1/s].  With the numba backend each conjugate pair is
        stored positive imaginary part first, and a real root has an
        imaginary part of exactly 0.
    """

    A = np.asarray(A, dtype=float)
    if A.shape[-2:] != (4, 4):
        raise DataError(f"eigvals4 needs matrices of shape (..., 4, 4), got {A.shape}")
    if backend not in ("auto", "numba", "numpy"):
        raise DataError(f"unknown eigenvalue backend {backend!r}; expected 'auto', 'numba' or 'numpy'")
    lead = A.shape[:-2]
    flat = A.reshape(-1, 4, 4)
    use_numba = backend == "numba" or (backend == "auto" and flat.shape[0] >= NUMBA_MIN_POINTS
                                       and numba_available())
    if not use_numba or flat.shape[0] == 0:
        return np.linalg.eigvals(A) if flat.shape[0] else np.zeros(lead + (4,), complex)
    try:
        kern = _numba_kernel()
    except ImportError as exc:
        if backend == "numba":
            raise DataError("backend 'numba' needs numba: pip install 'phugoid[fast]'") from exc
        return np.linalg.eigvals(A)
    flat = np.ascontiguousarray(flat)
    out = np.zeros((flat.shape[0], 4), dtype=complex)
    ok = np.zeros(flat.shape[0], dtype=np.bool_)
    kern(flat, out, ok)
    bad = ~ok
    if np.any(bad):
        good_rows = np.isfinite(flat[bad]).all(axis=(1, 2))
        idx = np.flatnonzero(bad)
        if np.any(good_rows):
            out[idx[good_rows]] = np.linalg.eigvals(flat[idx[good_rows]])
        out[idx[~good_rows]] = np.nan
    return out.reshape(lead + (4,))


# ---------------------------------------------------------------------------
# mode naming
# ---------------------------------------------------------------------------
def _pairs(lam):
    """Masks: oscillatory root (either sign), its positive-imaginary member, and counts."""
    mag = np.abs(lam)
    scale = np.maximum(1.0, np.max(np.where(np.isfinite(mag), mag, 0.0), axis=-1, keepdims=True))
    osc = np.abs(lam.imag) > OSCILLATORY_TOL * scale
    upper = osc & (lam.imag > 0)
    return osc, upper, upper.sum(axis=-1)


def _eigvec_for(A, lam):
    """Right eigenvectors (N, 4) of matrices A (N, 4, 4) for eigenvalues lam (N,), by LAPACK."""
    if A.shape[0] == 0:
        return np.zeros((0, 4), complex)
    w, V = np.linalg.eig(A)
    j = np.argmin(np.abs(w - lam[:, None]), axis=-1)
    return V[np.arange(A.shape[0]), :, j]


def _rank_desc(mag, mask):
    """Rank 0 = largest magnitude among ``mask`` entries of each row (others get 99)."""
    key = np.where(mask, -mag, np.inf)
    order = np.argsort(key, axis=-1, kind="stable")
    rank = np.empty_like(order)
    np.put_along_axis(rank, order, np.arange(mag.shape[-1])[None, :].repeat(mag.shape[0], 0), axis=-1)
    return np.where(mask, rank, 99)


def classify_longitudinal(A, lam, V0) -> np.ndarray:
    """Mode codes of the eigenvalues of longitudinal models (u, w, q, theta).

    Parameters
    ----------
    A : array_like, shape (N, 4, 4)
        Stability-axis state matrices, states (u [m/s], w [m/s], q [rad/s],
        theta [rad]) (any state set in which states 0 and 1 are the speed
        and the normal velocity works).
    lam : array_like of complex, shape (N, 4)
        Their eigenvalues [1/s].
    V0 : array_like, shape (N,)
        Reference airspeed [m/s] (used only to form alpha = w/V0).

    Returns
    -------
    ndarray of int8, shape (N, 4)
        A code from :data:`CODE_NAMES` for each eigenvalue; both members of a
        pair get the pair's code.

    Notes
    -----
    :func:`phugoid.linear.modes.find_modes`: two pairs, the faster is the short
    period and the slower the phugoid; one pair, the phugoid when its
    eigenvector has |u/V0| > |alpha| (else the short period) and the real
    roots are aperiodic, from the split of the other pair; no pair, four
    aperiodic roots.
    """
    A = np.asarray(A, dtype=float)
    lam = np.asarray(lam, dtype=complex)
    N = lam.shape[0]
    codes = np.full(lam.shape, APERIODIC_BOTH, dtype=np.int8)
    osc, upper, npair = _pairs(lam)
    mag = np.abs(lam)
    # two pairs: the faster is the short period, the slower the phugoid
    # (|lambda| is the same for both members of a conjugate pair)
    two = npair >= 2
    if np.any(two):
        mu = np.where(upper[two], mag[two], np.nan)
        hi = np.nanmax(mu, axis=-1, keepdims=True)
        lo = np.nanmin(mu, axis=-1, keepdims=True)
        c = np.where(mag[two] >= hi, SHORT_PERIOD, np.where(mag[two] <= lo, PHUGOID, OSCILLATORY))
        codes[two] = np.where(osc[two], c, APERIODIC).astype(np.int8)
    one = npair == 1
    if np.any(one):
        idx = np.flatnonzero(one)
        jp = np.argmax(upper[idx], axis=-1)
        lp = lam[idx, jp]
        vec = _eigvec_for(A[idx], lp)
        V = np.asarray(V0, dtype=float).reshape(-1)
        V = V[idx] if V.size == N else np.broadcast_to(V, (N,))[idx]
        with np.errstate(divide="ignore", invalid="ignore"):
            alpha = np.abs(vec[:, 1]) / V
            ratio = np.where(alpha > 0, np.abs(vec[:, 0]) / V / np.where(alpha > 0, alpha, 1.0), np.inf)
        ok_v = np.isfinite(V) & (V > 0)
        slower = np.all(np.where(osc[idx], True, mag[idx] > np.abs(lp)[:, None]), axis=-1)
        is_ph = np.where(ok_v, ratio > 1.0, slower)
        sub = np.where(osc[idx], np.where(is_ph, PHUGOID, SHORT_PERIOD)[:, None],
                       np.where(is_ph, APERIODIC_SP, APERIODIC_PH)[:, None]).astype(np.int8)
        # find_modes: a single leftover real root carries the plain note
        nreal = (~osc[idx]).sum(axis=-1)
        sub = np.where((~osc[idx]) & (nreal[:, None] < 2), APERIODIC, sub).astype(np.int8)
        codes[idx] = sub
    return codes


def classify_lateral(A, lam, V0) -> np.ndarray:
    """Mode codes of the eigenvalues of lateral models (v, p, r, phi).

    Parameters
    ----------
    A : array_like, shape (N, 4, 4)
        Stability-axis state matrices, states (v [m/s], p [rad/s], r [rad/s],
        phi [rad]).
    lam : array_like of complex, shape (N, 4)
        Their eigenvalues [1/s].
    V0 : array_like, shape (N,)
        Reference airspeed [m/s] (beta = v/V0).

    Returns
    -------
    ndarray of int8, shape (N, 4)

    Notes
    -----
    :func:`phugoid.linear.modes.find_modes`: the pair with the largest sideslip
    content |beta| / max(|p|, |r|) is the dutch roll, any other pair a
    coupled roll-spiral oscillation; with at most one pair, the fastest real
    root is the roll mode, the slowest the spiral, others aperiodic.
    """
    A = np.asarray(A, dtype=float)
    lam = np.asarray(lam, dtype=complex)
    N = lam.shape[0]
    codes = np.full(lam.shape, APERIODIC, dtype=np.int8)
    osc, upper, npair = _pairs(lam)
    mag = np.abs(lam)
    real = ~osc
    few = npair <= 1
    if np.any(few):
        r = _rank_desc(mag[few], real[few])
        nr = real[few].sum(axis=-1)[:, None]
        c = np.where(osc[few], DUTCH_ROLL, np.where(npair[few][:, None] == 0, APERIODIC_DR, APERIODIC))
        c = np.where(real[few] & (r == 0), ROLL, c)
        c = np.where(real[few] & (r == nr - 1) & (nr >= 2), SPIRAL, c)
        codes[few] = c.astype(np.int8)
    many = ~few
    if np.any(many):
        idx = np.flatnonzero(many)
        V = np.asarray(V0, dtype=float).reshape(-1)
        V = V[idx] if V.size == N else np.broadcast_to(V, (N,))[idx]
        sub = np.where(osc[idx], ROLL_SPIRAL, APERIODIC).astype(np.int8)
        best = np.full(idx.size, -np.inf)
        best_j = np.zeros(idx.size, dtype=int)
        for j in range(4):
            m = upper[idx, j]
            if not np.any(m):
                continue
            rows = np.flatnonzero(m)
            vec = _eigvec_for(A[idx[rows]], lam[idx[rows], j])
            beta = np.abs(vec[:, 0]) / V[rows]
            rest = np.maximum(np.maximum(np.abs(vec[:, 1]), np.abs(vec[:, 2])), 1e-300)
            content = beta / rest
            better = content > best[rows]
            best[rows[better]] = content[better]
            best_j[rows[better]] = j
        dr = lam[idx, best_j]
        for j in range(4):
            is_dr = osc[idx, j] & ((lam[idx, j] == dr) | (lam[idx, j] == np.conj(dr)))
            sub[is_dr, j] = DUTCH_ROLL
        codes[idx] = sub
    return codes
