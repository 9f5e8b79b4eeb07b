"""Eigenvalue sensitivities from left and right eigenvectors.

Notes
-----
For a simple eigenvalue lambda of A with right eigenvector v (A v = lambda v)
and left eigenvector w (w^H A = lambda w^H),

    d lambda / d p = w^H (dA/dp) v / (w^H v)

(Wilkinson, *The Algebraic Eigenvalue Problem*, 1965, ch. 2, perturbation theory);
in particular the eigenvalue-sensitivity matrix is
d lambda / d A_ij = conj(w_i) v_j / (w^H v).  For a pair lambda = sigma + j omega_d,
omega_n = |lambda| and zeta = -sigma/omega_n give

    d omega_n = Re(conj(lambda) d lambda) / omega_n,
    d zeta    = -d sigma / omega_n + sigma d omega_n / omega_n^2,

and for a real root the time constant tau = -1/lambda gives
d tau = d lambda / lambda^2.
"""
from __future__ import annotations

import numpy as np
import scipy.linalg

__all__ = ["eigen_triplet", "eigenvalue_derivative", "entry_sensitivity", "modal_derivatives"]


def eigen_triplet(A, lam):
    """Eigenvalue of ``A`` nearest ``lam`` with its right and left eigenvectors.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s].
    lam : complex
        Approximate eigenvalue [1/s].

    Returns
    -------
    (lam, v, w) : (complex, ndarray, ndarray)
        ``A v = lam v`` and ``w^H A = lam w^H``.
    """
    vals, wl, vr = scipy.linalg.eig(np.asarray(A, dtype=float), left=True, right=True)
    i = int(np.argmin(np.abs(vals - lam)))
    return complex(vals[i]), vr[:, i], wl[:, i]


def eigenvalue_derivative(A, dA, lam):
    """d lambda for a perturbation ``dA`` of ``A``, for the eigenvalue nearest ``lam``.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s].
    dA : array_like, shape (n, n) or (k, n, n)
        Derivative(s) of A with respect to the parameter(s) [1/s per unit p].
    lam : complex
        The eigenvalue (or a close approximation) [1/s].

    Returns
    -------
    complex or ndarray of complex
        d lambda / d p [1/s per unit p], one per matrix in ``dA``.
    """
    lam, v, w = eigen_triplet(A, lam)
    dA = np.asarray(dA, dtype=float)
    num = np.einsum("i,...ij,j->...", w.conj(), dA, v)
    return num / (w.conj() @ v)


def entry_sensitivity(A, lam):
    """Matrix S with S[i, j] = d lambda / d A[i, j] = conj(w_i) v_j / (w^H v) [-]."""
    lam, v, w = eigen_triplet(A, lam)
    return np.outer(w.conj(), v) / (w.conj() @ v)


def modal_derivatives(lam, dlam):
    """d omega_n, d zeta (complex pair) or d tau (real root) from d lambda.

    Parameters
    ----------
    lam : complex
        Eigenvalue [1/s].
    dlam : complex or ndarray
        d lambda [1/s per unit p].

    Returns
    -------
    dict
        ``"dwn"`` [rad/s per unit p] and ``"dzeta"`` [per unit p] when
        ``lam`` is complex, else ``"dtau"`` [s per unit p]; the others are nan.
    """
    lam = complex(lam)
    dlam = np.asarray(dlam, dtype=complex)
    nan = np.full(dlam.shape, np.nan)
    if abs(lam.imag) > 0:
        wn = abs(lam)
        dwn = (np.conj(lam) * dlam).real / wn
        dzeta = -dlam.real / wn + lam.real * dwn / wn ** 2
        return {"dwn": dwn, "dzeta": dzeta, "dtau": nan}
    if lam == 0:        # a neutral root has no time constant, nor a derivative of it
        return {"dwn": nan, "dzeta": nan, "dtau": nan.copy()}
    with np.errstate(over="ignore", invalid="ignore"):
        return {"dwn": nan, "dzeta": nan, "dtau": (dlam / lam ** 2).real}
