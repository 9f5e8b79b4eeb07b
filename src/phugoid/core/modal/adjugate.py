"""Right eigenvectors of a stack of 4x4 matrices from the adjugate of A - lambda I, in vectorised numpy.

Plain functions on numpy arrays: :func:`adjugate_vectors` gives, for each
matrix of a stack and one of its eigenvalues, a right eigenvector, with a
fixed number of numpy operations over the whole stack (no LAPACK call, no
compiled code).  The mode naming of :mod:`phugoid.core.modal.naming` uses it
for the matrices whose eigenvalues alone do not settle the names.

Notes
-----
Since (A - lambda I) adj(A - lambda I) = det(A - lambda I) I = 0, every column
of the adjugate is a right eigenvector for lambda or zero; for a simple
eigenvalue the adjugate has rank one, adj = x y^T with x and y the right and
left eigenvectors, and the column of largest norm is taken (Horn & Johnson,
*Matrix Analysis*, 2nd ed., sec. 0.8.2).  The 3x3 minors are expanded
term by term (:mod:`phugoid.core.modal.expand`).  The numba kernel of
:mod:`phugoid.core.modal.fused` takes the same column.
"""
from __future__ import annotations

import numpy as np

from phugoid.core.modal.expand import cofactor_function, pattern_of

__all__ = ["adjugate_vectors"]

_CELLS = {r: tuple((i, j) for j in range(4) for i in r) for r in ((0, 1), (0, 1, 2), (0, 1, 2, 3))}

def adjugate_vectors(ents, lam, rows=(0, 1, 2, 3), cols=None, pattern=None) -> np.ndarray:
    """Right eigenvectors from the largest column of adj(A - lambda I).

    Parameters
    ----------
    ents : list of 16
        Matrix entries, position 4 i + j = entry (i, j), each None, a float or
        an array (:func:`phugoid.core.modal.poly.sparse_entries`).
    lam : array_like of complex, shape (m,)
        One eigenvalue of each matrix [1/s].
    rows : sequence of int
        The components wanted (others are returned as 0).  The column is
        chosen by the norm of these components only: all nonzero columns are
        multiples of the same eigenvector (adj = x y^T), so the choice is the
        same as by the full norm whenever these components do not all vanish.
    cols : array of int, optional
        The matrices of the stack (m of them) the eigenvalues belong to;
        default all.
    pattern : tuple, optional
        :func:`phugoid.core.modal.expand.pattern_of` of ``ents``, if known.

    Returns
    -------
    ndarray of complex, shape (m, 4)
        A right eigenvector of each matrix for its ``lam`` (not normalised;
        zero if the adjugate vanishes, i.e. for a multiple eigenvalue).

    Notes
    -----
    The minors are expanded term by term for the entries that are 0 or +-1
    in every matrix of the stack (:func:`phugoid.core.modal.expand.cofactor_function`).
    """
    lam = np.asarray(lam, dtype=complex)
    m = lam.shape[0]
    out = np.zeros((m, 4), dtype=complex)
    if m == 0:
        return out
    fn = cofactor_function(pattern_of(ents) if pattern is None else pattern, _CELLS[tuple(rows)])
    M = [0.0 if e is None else e if (cols is None or e.__class__ is float) else e[cols] for e in ents]
    for k in (0, 5, 10, 15):
        M[k] = M[k] - lam
    vals = fn(*M)
    k = len(rows)
    cof = np.empty((k, 4, m), dtype=complex)                       # (component, column j, matrix)
    for n_, z in enumerate(vals):
        cof[n_ % k, n_ // k] = z
    norm = cof[0].real * cof[0].real
    norm += cof[0].imag * cof[0].imag
    for c in cof[1:]:
        norm += c.real * c.real
        norm += c.imag * c.imag
    pick = np.argmax(norm, axis=0) * m + np.arange(m)             # the first column of largest norm
    for n_, i in enumerate(rows):
        out[:, i] = cof[n_].reshape(-1)[pick]
    return out
