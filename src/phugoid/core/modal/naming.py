"""Mode codes and vectorised mode naming of stacks of 4x4 longitudinal or lateral models.

Plain functions on numpy arrays (one leading index per flight condition).
:func:`classify_longitudinal` and :func:`classify_lateral` give each
eigenvalue a mode code (:data:`CODE_NAMES`) with exactly the rules of
:func:`phugoid.linear.modes.find_modes` (the tests check them point by point),
but over the whole stack with array operations.  Only the cases that the
eigenvalues alone cannot settle (one longitudinal pair: phugoid or short
period? two lateral pairs: which is the dutch roll?) need eigenvectors, and
these are computed (by LAPACK) for those matrices only.  The same rules,
compiled together with the eigenvalues, are in :mod:`phugoid.core.modal.fused`.
"""
from __future__ import annotations

import numpy as np

__all__ = ["classify_longitudinal", "classify_lateral", "CODE_NAMES", "CODE_NOTES", "OSCILLATORY_TOL",
           "SHORT_PERIOD", "PHUGOID", "APERIODIC_PH", "APERIODIC_SP", "APERIODIC_BOTH",
           "OSCILLATORY", "DUTCH_ROLL", "ROLL", "SPIRAL", "ROLL_SPIRAL", "APERIODIC_DR",
           "APERIODIC"]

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
