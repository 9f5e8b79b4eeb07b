"""Mode codes and vectorised mode naming of stacks of 4x4 longitudinal or lateral models.

Plain functions on numpy arrays (one leading index per flight condition).
:func:`classify_longitudinal` and :func:`classify_lateral` give each
eigenvalue a mode code (:data:`CODE_NAMES`) with exactly the rules of
:func:`phugoid.linear.modes.find_modes` (the tests check them point by point),
but over the whole stack with array operations; they work in the layout
(4, N) (:func:`codes_longitudinal`, :func:`codes_lateral`, row by row, which
numpy does fast) and :func:`classify_one` applies the same rules to one model
in Python floats.  Only the cases that the eigenvalues alone cannot settle
(one longitudinal pair: phugoid or short period? two lateral pairs: which is
the dutch roll?) need eigenvectors, and these are asked for those matrices
only: from LAPACK by default, or from the caller (the vectorised path gives
them from the adjugate, :mod:`phugoid.core.modal.adjugate`).  The same rules,
compiled together with the eigenvalues, are in :mod:`phugoid.core.modal.fused`.
Magnitudes are compared squared (the same order).
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["classify_longitudinal", "classify_lateral", "classify_one", "lapack_vector", "codes_longitudinal",
           "codes_lateral", "CODE_NAMES", "CODE_NOTES", "OSCILLATORY_TOL",
           "SHORT_PERIOD", "PHUGOID", "APERIODIC_PH", "APERIODIC_SP", "APERIODIC_BOTH",
           "OSCILLATORY", "DUTCH_ROLL", "ROLL", "SPIRAL", "ROLL_SPIRAL", "APERIODIC_DR",
           "APERIODIC"]

#: Same tolerance as :data:`phugoid.linear.modes.OSCILLATORY_TOL`.
OSCILLATORY_TOL = 1e-9

# mode codes ----------------------------------------------------------------
SHORT_PERIOD, PHUGOID, APERIODIC_PH, APERIODIC_SP, APERIODIC_BOTH, OSCILLATORY = 0, 1, 2, 3, 4, 5
DUTCH_ROLL, ROLL, SPIRAL, ROLL_SPIRAL, APERIODIC_DR, APERIODIC = 6, 7, 8, 9, 10, 11

# the codes as int8 scalars, so that numpy.where on them gives int8 arrays
(_SHORT_PERIOD, _PHUGOID, _APERIODIC_PH, _APERIODIC_SP, _APERIODIC_BOTH, _OSCILLATORY, _DUTCH_ROLL, _ROLL, _SPIRAL,
 _ROLL_SPIRAL, _APERIODIC_DR, _APERIODIC) = (np.int8(k) for k in range(12))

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


def _rows_max(a):
    return np.maximum(np.maximum(a[0], a[1]), np.maximum(a[2], a[3]))


def _masks(x, y):
    """|lambda|^2, oscillatory roots, their positive-imaginary members and the pair count; layout (4, n).

    Magnitudes are compared squared (the same order; no square roots), row by row
    (reductions along a length-4 first axis are slow in numpy).
    """
    mag = x * x
    mag += y * y
    fin = np.where(mag == np.inf, 0.0, mag)
    top = np.fmax(np.fmax(fin[0], fin[1]), np.fmax(fin[2], fin[3]))      # nan ignored
    osc = y * y > (OSCILLATORY_TOL * OSCILLATORY_TOL) * np.maximum(top, 1.0)
    upper = osc & (y > 0)
    u8 = upper.view(np.int8)
    return mag, osc, upper, u8[0] + u8[1] + u8[2] + u8[3]


def _eigvec_for(A, lam):
    """Right eigenvectors (N, 4) of matrices A (N, 4, 4) for eigenvalues lam (N,), by LAPACK."""
    if A.shape[0] == 0:
        return np.zeros((0, 4), complex)
    w, V = np.linalg.eig(A)
    j = np.argmin(np.abs(w - lam[:, None]), axis=-1)
    return V[np.arange(A.shape[0]), :, j]


def _lapack_vectors(A):
    """``vectors(rows, lam_rows)`` by LAPACK on the matrices ``A[rows]``."""
    A = np.asarray(A, dtype=float)
    return lambda rows, lam_rows: _eigvec_for(A[rows], lam_rows)


def codes_longitudinal(x, y, V, vectors) -> np.ndarray:
    """The rules of :func:`classify_longitudinal` on roots in the layout (4, n).

    Parameters
    ----------
    x, y : ndarray, shape (4, n)
        Real and imaginary parts of the eigenvalues [1/s].
    V : ndarray, shape (n,)
        Reference airspeed [m/s].
    vectors : callable
        ``vectors(cols, lam_cols)`` -> right eigenvectors (len(cols), 4) of
        the matrices ``cols`` for the complex eigenvalues ``lam_cols``.

    Returns
    -------
    ndarray of int8, shape (4, n)
    """
    mag, osc, upper, npair = _masks(x, y)
    # two pairs: the faster is the short period, the slower the phugoid
    # (|lambda| is the same for both members of a conjugate pair)
    hi = _rows_max(np.where(upper, mag, -np.inf))
    lo = -_rows_max(np.where(upper, -mag, -np.inf))
    c2 = np.where(osc, np.where(mag >= hi, _SHORT_PERIOD, np.where(mag <= lo, _PHUGOID, _OSCILLATORY)), _APERIODIC)
    # one pair: phugoid when its eigenvector has |u/V0| > |alpha|
    is_ph = np.zeros(x.shape[1], dtype=bool)
    idx = np.flatnonzero(npair == 1)
    if idx.size:
        u8 = upper.view(np.int8)
        jp = (u8[1] + 2 * u8[2] + 3 * u8[3])[idx]          # the row of the pair's upper member
        vec = vectors(idx, x[jp, idx] + 1j * y[jp, idx])
        Vi = V[idx]
        with np.errstate(divide="ignore", invalid="ignore"):
            alpha = np.abs(vec[:, 1]) / Vi
            ratio = np.where(alpha > 0, np.abs(vec[:, 0]) / Vi / np.where(alpha > 0, alpha, 1.0), np.inf)
        ok_v = np.isfinite(Vi) & (Vi > 0)
        ph = ratio > 1.0
        if not ok_v.all():                                # V0 unknown: phugoid if slower than every real root
            m1 = mag[:, idx]
            slower = np.all(osc[:, idx] | (m1 > m1[jp, np.arange(idx.size)]), axis=0)
            ph = np.where(ok_v, ph, slower)
        is_ph[idx] = ph
    # find_modes: a single leftover real root carries the plain note
    o8 = osc.view(np.int8)
    nreal = 4 - (o8[0] + o8[1] + o8[2] + o8[3])
    c1 = np.where(osc, np.where(is_ph, _PHUGOID, _SHORT_PERIOD),
                  np.where(nreal < 2, _APERIODIC, np.where(is_ph, _APERIODIC_SP, _APERIODIC_PH)))
    return np.where(npair >= 2, c2, np.where(npair == 1, c1, _APERIODIC_BOTH)).astype(np.int8)


def codes_lateral(x, y, V, vectors) -> np.ndarray:
    """The rules of :func:`classify_lateral` on roots in the layout (4, n) (see :func:`codes_longitudinal`)."""
    n = x.shape[1]
    mag, osc, upper, npair = _masks(x, y)
    # at most one pair: the fastest real root (first of equals) is the roll, the slowest (last of
    # equals) the spiral
    r = np.where(osc, -np.inf, mag)
    s = np.where(osc, np.inf, mag)
    k_roll = np.zeros(n, dtype=np.int8)
    k_spiral = np.zeros(n, dtype=np.int8)
    best_r, best_s = r[0], s[0]
    for j in (1, 2, 3):
        more = r[j] > best_r
        k_roll[more] = j
        best_r = np.where(more, r[j], best_r)
        less = s[j] <= best_s
        k_spiral[less] = j
        best_s = np.where(less, s[j], best_s)
    row = np.arange(4, dtype=np.int8)[:, None]
    c = np.where(osc, _DUTCH_ROLL, np.where(npair == 0, _APERIODIC_DR, _APERIODIC))
    c = np.where(row == k_spiral, _SPIRAL, c)
    c = np.where(row == k_roll, _ROLL, c)
    codes = np.where(npair <= 1, c, _APERIODIC).astype(np.int8)
    idx = np.flatnonzero(npair >= 2)
    if idx.size:
        # two pairs: the one with the largest sideslip content |beta| / max(|p|, |r|) is the dutch roll
        Vi = V[idx]
        best = np.full(idx.size, -np.inf)
        best_j = np.zeros(idx.size, dtype=int)
        for j in range(4):
            mj = upper[j, idx]
            if not mj.any():
                continue
            rows = np.flatnonzero(mj)
            vec = vectors(idx[rows], x[j, idx[rows]] + 1j * y[j, idx[rows]])
            beta = np.abs(vec[:, 0]) / Vi[rows]
            rest = np.maximum(np.maximum(np.abs(vec[:, 1]), np.abs(vec[:, 2])), 1e-300)
            content = beta / rest
            better = content > best[rows]
            best[rows[better]] = content[better]
            best_j[rows[better]] = j
        xd, yd = x[best_j, idx], y[best_j, idx]
        xs, ys, os_ = x[:, idx], y[:, idx], osc[:, idx]
        is_dr = os_ & (xs == xd) & ((ys == yd) | (ys == -yd))
        codes[:, idx] = np.where(is_dr, _DUTCH_ROLL, np.where(os_, _ROLL_SPIRAL, _APERIODIC))
    return codes


def _layout4(A, lam, vectors):
    lam = np.asarray(lam, dtype=complex)
    vectors = _lapack_vectors(A) if vectors is None else vectors
    return np.ascontiguousarray(lam.real.T), np.ascontiguousarray(lam.imag.T), vectors


def classify_longitudinal(A, lam, V0, *, vectors=None) -> np.ndarray:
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
    vectors : callable, optional
        ``vectors(rows, lam_rows)``: right eigenvectors, shape (len(rows), 4),
        of the matrices ``A[rows]`` for the eigenvalues ``lam_rows``; default
        LAPACK (:func:`numpy.linalg.eig` of those matrices).  ``A`` may be
        ``None`` when it is given.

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
    aperiodic roots.  Worked in the layout (4, N) by :func:`codes_longitudinal`.
    """
    x, y, vectors = _layout4(A, lam, vectors)
    V = np.broadcast_to(np.asarray(V0, dtype=float).reshape(-1), (x.shape[1],))
    return codes_longitudinal(x, y, V, vectors).T.copy()


def classify_lateral(A, lam, V0, *, vectors=None) -> np.ndarray:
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
    vectors : callable, optional
        As for :func:`classify_longitudinal`.

    Returns
    -------
    ndarray of int8, shape (N, 4)

    Notes
    -----
    :func:`phugoid.linear.modes.find_modes`: the pair with the largest sideslip
    content |beta| / max(|p|, |r|) is the dutch roll, any other pair a
    coupled roll-spiral oscillation; with at most one pair, the fastest real
    root is the roll mode, the slowest the spiral, others aperiodic.  Worked
    in the layout (4, N) by :func:`codes_lateral`.
    """
    x, y, vectors = _layout4(A, lam, vectors)
    V = np.broadcast_to(np.asarray(V0, dtype=float).reshape(-1), (x.shape[1],))
    return codes_lateral(x, y, V, vectors).T.copy()


# ---------------------------------------------------------------------------
# the same rules for one matrix, in Python floats (a few matrices: no array overhead)
# ---------------------------------------------------------------------------
def _ratio(a, b):
    """a / b for floats as numpy divides them (inf or nan instead of ZeroDivisionError)."""
    if b != 0.0:
        return a / b
    return math.nan if a == 0.0 or a != a else math.copysign(math.inf, a) * (math.copysign(1.0, b))


def _pairs_one(w):
    mag = [z.real * z.real + z.imag * z.imag for z in w]          # squared, as :func:`_masks`
    finite = [m for m in mag if m == m and m != math.inf]
    tol = (OSCILLATORY_TOL * OSCILLATORY_TOL) * max([1.0] + finite)
    osc = [z.imag * z.imag > tol for z in w]
    upper = [o and z.imag > 0 for o, z in zip(osc, w)]
    return mag, osc, upper, sum(upper)


def lapack_vector(w, vec):
    """``vector(k)`` for :func:`classify_one` from :func:`numpy.linalg.eig` output as nested lists.

    The column is the first exact match of ``w[k]``, as :func:`_eigvec_for` takes it.
    """
    def vector(k):
        j = next(i for i in range(len(w)) if w[i] == w[k])
        return [vec[i][j] for i in range(4)]
    return vector


def classify_one(w, vector, V0, axis):
    """Mode codes of one model's eigenvalues, the rules of :func:`classify_longitudinal` / :func:`classify_lateral`.

    Parameters
    ----------
    w : sequence of 4 complex
        Eigenvalues [1/s] (Python numbers).
    vector : callable
        ``vector(k)``: the 4 components of a right eigenvector for ``w[k]``
        (e.g. :func:`lapack_vector`); called only when the eigenvalues do not
        settle the names.
    V0 : float
        Reference airspeed [m/s].
    axis : {"longitudinal", "lateral"}

    Returns
    -------
    list of int
        The four codes (:data:`CODE_NAMES`), equal to the vectorised
        classifiers' (``tests/test_speed_sweep.py``).
    """
    w = [complex(z) for z in w]
    mag, osc, upper, npair = _pairs_one(w)
    if axis == "longitudinal":
        if npair >= 2:
            mu = [m for m, u in zip(mag, upper) if u]
            hi, lo = max(mu), min(mu)
            return [(SHORT_PERIOD if m >= hi else PHUGOID if m <= lo else OSCILLATORY) if o else APERIODIC
                    for m, o in zip(mag, osc)]
        if npair == 0:
            return [APERIODIC_BOTH] * 4
        jp = upper.index(True)
        lp = w[jp]
        v = vector(jp)
        if V0 == V0 and V0 != math.inf and V0 > 0:
            alpha = abs(v[1]) / V0
            is_ph = (abs(v[0]) / V0 / alpha if alpha > 0 else math.inf) > 1.0
        else:
            is_ph = all(o or m > mag[jp] for o, m in zip(osc, mag))
        nreal = osc.count(False)
        return [(PHUGOID if is_ph else SHORT_PERIOD) if o else
                (APERIODIC if nreal < 2 else APERIODIC_SP if is_ph else APERIODIC_PH) for o in osc]
    if npair <= 1:
        reals = sorted((k for k in range(4) if not osc[k]), key=lambda k: -mag[k])   # stable, as _rank_desc
        nr = len(reals)
        codes = [DUTCH_ROLL if o else (APERIODIC_DR if npair == 0 else APERIODIC) for o in osc]
        if nr:
            codes[reals[0]] = ROLL
        if nr >= 2:
            codes[reals[-1]] = SPIRAL
        return codes
    best, best_j = -math.inf, 0
    for j in range(4):
        if upper[j]:
            v = vector(j)
            content = _ratio(_ratio(abs(v[0]), V0), max(abs(v[1]), abs(v[2]), 1e-300))
            if content > best:
                best, best_j = content, j
    dr = w[best_j]
    return [(DUTCH_ROLL if z == dr or z == dr.conjugate() else ROLL_SPIRAL) if o else APERIODIC
            for z, o in zip(w, osc)]
